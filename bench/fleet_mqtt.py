"""The fleet over MQTT (issue 16): `coral demo --task any --mqtt URL` with every robot agent a
`coral robot` process, on a Mosquitto broker started here (127.0.0.1, a free port). Per run: the
outcome, the allocation round's time (cfp to the last acceptance, on the platform clock, real time
at --speed 1), the mission's wall time; sampled from /proc every 50 ms: the demo process's peak
threads and resident memory, and each robot process's peak resident memory. And, for the same
fleets in one process in virtual time, the demo's peak threads and memory.

Usage: python3 bench/fleet_mqtt.py BUILD_DIR [--robots N…] [--runs K]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "apps"))
from mosquitto_support import Broker  # noqa: E402


def status(pid):
    out = {}
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                key, _, value = line.partition(":")
                out[key] = value.split()
    except (FileNotFoundError, ProcessLookupError):
        pass
    return out


def private_kb(pid):
    """The process's own memory (USS: private clean + dirty pages, /proc/PID/smaps_rollup), kB."""
    total = 0
    try:
        with open(f"/proc/{pid}/smaps_rollup") as f:
            for line in f:
                if line.startswith(("Private_Clean:", "Private_Dirty:")):
                    total += int(line.split()[1])
    except (FileNotFoundError, ProcessLookupError, PermissionError):
        pass
    return total


def children(pid):
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            return [int(p) for p in f.read().split()]
    except (FileNotFoundError, ProcessLookupError):
        return []


def measure(command):
    """Runs `command`, sampling it and its children; returns (stdout, threads, rss_kb, child_rss,
    child_uss) with each child's peak resident and peak private memory (kB)."""
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    threads = rss = 0
    child_rss, child_uss = {}, {}
    lines = []
    reader = threading.Thread(target=lambda: lines.extend(process.stdout))
    reader.start()
    while process.poll() is None:
        s = status(process.pid)
        if "Threads" in s:
            threads = max(threads, int(s["Threads"][0]))
            rss = max(rss, int(s.get("VmHWM", ["0"])[0]))
        for c in children(process.pid):
            cs = status(c)
            if "VmHWM" in cs:
                child_rss[c] = max(child_rss.get(c, 0), int(cs["VmHWM"][0]))
                child_uss[c] = max(child_uss.get(c, 0), private_kb(c))
        time.sleep(0.05)
    reader.join()
    return "".join(lines), threads, rss, child_rss, child_uss


def parse(text):
    ok = "mission succeeded" in text
    wall = re.search(r"simulated ([\d.]+) s in ([\d.]+) s of wall time", text)
    rnd = re.search(r"round 1 (\d+) goals → (\d+) awarded \(cost [\d.]+, ([\d.]+) s\)", text)
    return ok, (float(wall.group(2)) if wall else float("nan")), (float(rnd.group(3)) if rnd else float("nan"))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--robots", type=int, nargs="+", default=[16, 64])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    coral = os.path.join(args.build, "coral")
    print("| robots = goals | where | runs | succeeded | round p50 (ms) | round min–max (ms) | mission wall s (p50) "
          "| demo peak threads | demo peak RSS (MB) | robot process RSS p50 (MB) | robot process private p50 (MB) |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as out:
        for n in args.robots:
            text, threads, rss, _, _ = measure([coral, "demo", "--task", "any", "--robots", str(n), "--speed", "0",
                                             "--seed", "1", "--quiet", "--out", out])
            ok, wall, _ = parse(text)
            print(f"| {n} | one process, virtual time | 1 | {int(ok)} | – | – | {wall:.2f} | {threads} | "
                  f"{rss / 1024:.1f} | – | – |", flush=True)
            broker = Broker()
            try:
                results, robot_rss, robot_uss, demo_threads, demo_rss = [], [], [], 0, 0
                for k in range(args.runs):
                    text, threads, rss, child_rss, child_uss = measure(
                        [coral, "demo", "--task", "any", "--robots", str(n), "--mqtt", broker.url, "--speed", "1",
                         "--seed", str(k + 1), "--quiet", "--out", out])
                    results.append(parse(text))
                    robot_rss += [v / 1024 for v in child_rss.values()]
                    robot_uss += [v / 1024 for v in child_uss.values()]
                    demo_threads, demo_rss = max(demo_threads, threads), max(demo_rss, rss)
                    if not results[-1][0]:
                        sys.stderr.write(text[-1500:])
            finally:
                broker.close()
            rounds = [1000 * r[2] for r in results if r[2] == r[2]]
            walls = [r[1] for r in results if r[1] == r[1]]
            print(f"| {n} | {n} robot processes over MQTT | {len(results)} | {sum(r[0] for r in results)} | "
                  f"{statistics.median(rounds):.1f} | {min(rounds):.1f}–{max(rounds):.1f} | "
                  f"{statistics.median(walls):.1f} | {demo_threads} | {demo_rss / 1024:.1f} | "
                  f"{statistics.median(robot_rss):.1f} | {statistics.median(robot_uss):.1f} |", flush=True)


if __name__ == "__main__":
    main()
