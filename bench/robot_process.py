#!/usr/bin/env python3
"""The robot's own process (issue 26): `coral demo --mqtt URL` (the thesis' two-robot mission; or
--robots N) with each robot agent a coral-robot process, on a Mosquitto broker started here
(127.0.0.1, a free port). Sampled from /proc every 20 ms: each robot process's peak resident
memory (VmHWM), its private memory (USS) and the CPU seconds it used (utime + stime, the last
sample before it left), per simulated minute of the mission. `--robot-command` starts the robot
processes with another program (demo's option of that name), e.g. the arm64 build's under qemu:
`--robot-command "qemu-aarch64-static build-arm64/coral-robot"`; then the figures are qemu's
process, the emulator and its translated code included (qemu is not a Pi).
Usage: bench/robot_process.py BUILD [--robots N] [--runs K] [--speed S] [--robot-command CMD]"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "apps"))
from mosquitto_support import Broker  # noqa: E402

TICK = os.sysconf("SC_CLK_TCK")


def read(path):
    try:
        with open(path) as f:
            return f.read()
    except (FileNotFoundError, ProcessLookupError, PermissionError):
        return ""


def descendants(pid):
    out = []
    for c in read(f"/proc/{pid}/task/{pid}/children").split():
        out += [int(c)] + descendants(int(c))
    return out


def sample(pid):
    """(name, VmHWM kB, private kB, cpu s) of a process, or None once it is gone."""
    status = read(f"/proc/{pid}/status")
    stat = read(f"/proc/{pid}/stat")
    if not status or not stat:
        return None
    name = re.search(r"^Name:\s+(\S+)", status, re.M).group(1)
    hwm = re.search(r"^VmHWM:\s+(\d+)", status, re.M)
    private = sum(int(v) for v in re.findall(r"^Private_(?:Clean|Dirty):\s+(\d+)", read(f"/proc/{pid}/smaps_rollup"), re.M))
    fields = stat.rsplit(")", 1)[1].split()
    cpu = (int(fields[11]) + int(fields[12])) / TICK
    return name, int(hwm.group(1)) if hwm else 0, private, cpu


def run(command, name):
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines, robots = [], {}
    reader = threading.Thread(target=lambda: lines.extend(process.stdout))
    reader.start()
    while process.poll() is None:
        for pid in descendants(process.pid):
            s = sample(pid)
            if s and s[0].startswith(name):
                old = robots.get(pid, (0, 0, 0))
                robots[pid] = (max(old[0], s[1]), max(old[1], s[2]), max(old[2], s[3]))
        time.sleep(0.02)
    reader.join()
    return "".join(lines), robots


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--robots", type=int, default=2)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--speed", type=float, default=4)
    parser.add_argument("--robot-command", default="")
    args = parser.parse_args()
    # The robot processes' name in /proc (at most 15 characters): coral-robot's, or the program's.
    name = os.path.basename(args.robot_command.split()[0])[:15] if args.robot_command else "coral-robot"
    extra = ["--robot-command", args.robot_command] if args.robot_command else []
    coral = os.path.join(args.build, "coral")
    print("| robots | runs | succeeded | robot process peak RSS p50 (MB) | max (MB) | private p50 (MB) | "
          "CPU s per simulated minute p50 |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    broker = Broker()
    ok, rss, private, cpu = 0, [], [], []
    try:
        for k in range(args.runs):
            text, robots = run([coral, "demo", "--robots", str(args.robots), "--mqtt", broker.url, "--speed",
                                str(args.speed), "--seed", str(k), "--quiet", "--out", "/tmp/robot_process_bench", *extra],
                                name)
            sim = re.search(r"simulated ([\d.]+) s in", text)
            ok += "mission succeeded" in text
            if "mission succeeded" not in text:
                sys.stderr.write(text[-1500:])
            for hwm, uss, seconds in robots.values():
                rss.append(hwm / 1024)
                private.append(uss / 1024)
                if sim:
                    cpu.append(seconds / (float(sim.group(1)) / 60))
    finally:
        broker.close()
    print(f"| {args.robots} | {args.runs} | {ok} | {statistics.median(rss):.1f} | {max(rss):.1f} | "
          f"{statistics.median(private):.1f} | {statistics.median(cpu):.2f} |")


if __name__ == "__main__":
    main()
