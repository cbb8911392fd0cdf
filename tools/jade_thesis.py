#!/usr/bin/env python3
"""Opt-in check and benchmark (not run by CI): the thesis' own JADE broker with coral robots.

    tools/jade_thesis.py JADE_JAR THESIS_CLASSES [--build build] [--seconds 75] [--count 200]
                         [--only thesis,restart,killed,broker,federation,df,cnp]

JADE_JAR is a jade.jar built from JADE's public source (4.6.5 tested, EnFlexIT/JADE);
THESIS_CLASSES the thesis author's agents compiled against it (the public repository
multi-agent-system-with-reinforcement-learning, folder MAS_RL/MainContainer/src: agents.broker,
agents.robot, behaviours.*; `javac -cp jade.jar -d classes $(find MAS_RL/MainContainer/src -name
'*.java')`). Nothing of either is copied into this repository.

Parts (--only picks some): thesis — three runs of SECONDS each, one JADE main container (HTTP
MTP on 127.0.0.1) with the thesis' broker `b:agents.broker`, unmodified: with the thesis' two JADE
robots; with two coral robots (`coral robot --jade-df … --simulated`, each on a platform of its
own with its ACC, registered in JADE's DF); mixed, one of each. Reported per run: the informs, the
time of the 4th (two full cycles) from the broker's start, the cycle times, and the coral robots
left in JADE's DF after they leave (none). restart — JADE restarted under a registered coral
robot: the time until it is in JADE's DF again. killed — a coral robot killed (SIGKILL) after the
first cycle: what the thesis' broker does in the next 40 s. broker — `coral demo --broker-df`:
coral's broker runs the mission with the thesis' JADE robots, mixed, and coral robots in JADE's
DF. federation — `coral platform main --federate`: searches with max-depth 0 and 1 in either DF,
and coral's broker with --search-depth 1 over both. df — DF search and register round trips
(p50/p99): JADE's DFService (tools/jade/DfProbe.java) against coral's DF and JADE's,
bench/remote_df_bench against JADE's DF and coral's. cnp — one Contract Net round with 8
responders: coral's fleet broker and JADE's ContractNetInitiator (tools/jade/CnpInitiator.java),
each with 8 JADE ContractNetResponders (tools/jade/CnpResponder.java) and 8 coral robots
(`--contract-net`). The Java probes are compiled into temporary folders.
Exit status 1 when a check of a part fails (a run with fewer than 4 informs, a coral robot left
registered, a probe or mission that fails, a search that misses a robot)."""
import argparse
import json
import math
import os
import re
import socket
import subprocess
import sys
import tempfile
import threading
import time


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Jade:
    """A JADE main container whose stdout lines are time-stamped as they come."""

    def __init__(self, jar, classes, agents, port):
        self.url = f"http://127.0.0.1:{port}/acc"
        self.port = free_port()  # its IMTP: other containers join there
        command = ["java", "-cp", f"{jar}:{classes}", "jade.Boot", "-platform-id", "jadeplat", "-port",
                   str(self.port), "-mtps", f"jade.mtp.http.MessageTransportProtocol({self.url})",
                   "-jade_core_messaging_MessageManager_enablemultipledelivery", "false"]
        if agents:
            command += ["-agents", agents]
        self.proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.lines = []
        self.lock = threading.Lock()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            with self.lock:
                self.lines.append((time.monotonic(), line.rstrip("\n")))

    def first(self, text):
        with self.lock:
            return next((t for t, line in self.lines if text in line), None)

    def times(self, text):
        with self.lock:
            return [t for t, line in self.lines if text in line]

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def wait_for(condition, timeout):
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            return False
        time.sleep(0.05)
    return True


def search_text(coral, df, url, service, depth):
    """The names in df's answer to a search for `service` with max-depth `depth` (coral acl send)."""
    r = subprocess.run([coral, "acl", "send", "--to", f"{df},{url}", "--protocol", "fipa-request", "--language",
                        "fipa-sl0", "--ontology", "FIPA-Agent-Management", "--timeout", "20", "--content",
                        f"((action (agent-identifier :name {df}) (search (df-agent-description :services "
                        f"(set (service-description :type {service}))) (search-constraints :max-results -1 "
                        f":max-depth {depth}))))"], capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise SystemExit(f"{df} did not answer a search: " + r.stderr)
    names = re.findall(r":name ([\w-]+@[\w-]+) :addresses", r.stdout.replace('\\"', '"'))
    return sorted({n for n in names if not n.startswith(("df@", "sender@"))})  # the answer's own AIDs


def coral_robots_in_df(coral, url):
    """The coral robots (robotK@coral) in JADE's DF at `url`."""
    return [n for n in search_text(coral, "df@jadeplat", url, "robot", 0) if n.endswith("@coral")]


def run(name, jade_agents, coral_robots, args):
    coral = os.path.join(args.build, "coral")
    jade = Jade(args.jade_jar, args.thesis_classes, jade_agents, free_port())
    robots = []
    try:
        if not wait_for(lambda: jade.first("Agent container Main-Container") is not None, 60):
            raise SystemExit("JADE did not start: " + "\n".join(line for _, line in jade.lines[-20:]))
        for k in coral_robots:
            robots.append(subprocess.Popen(
                [coral, "robot", "--jade-df", f"df@jadeplat,{jade.url}", "--http", f"127.0.0.1:{free_port()}",
                 "--robot", str(k), "--simulated"], stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                stderr=subprocess.PIPE, text=True))
        start = jade.first("Broker Agent b starting")
        wait_for(lambda: len(jade.times("received -> 'INFORM'")) >= 4 or time.monotonic() - start > args.seconds,
                 args.seconds + 5)
        informs = [t - start for t in jade.times("received -> 'INFORM'")]
        left = []
        for r in robots:
            r.stdin.close()  # the robot leaves: it deregisters from JADE's DF
            r.wait(timeout=30)
        if robots:
            left = coral_robots_in_df(coral, jade.url)
    finally:
        for r in robots:
            if r.poll() is None:
                r.kill()
        jade.stop()
    done = [informs[i] for i in range(1, len(informs), 2)]  # each cycle ends with its second inform
    cycles = [b - a for a, b in zip(done, done[1:])]
    fourth = f"{informs[3]:.1f} s" if len(informs) >= 4 else "never"
    print(f"| {name} | {len(informs)} | {fourth} | {', '.join(f'{c:.1f} s' for c in cycles) or '-'} | "
          f"{', '.join(left) or 'none'} |")
    return len(informs) >= 4 and not left


def restart(args):
    """A coral robot registered in JADE's DF; JADE stopped and started again on the same ACC."""
    coral = os.path.join(args.build, "coral")
    port = free_port()
    jade = Jade(args.jade_jar, args.thesis_classes, "", port)
    robot = None
    try:
        wait_for(lambda: jade.first("Agent container Main-Container") is not None, 60)
        robot = subprocess.Popen([coral, "robot", "--jade-df", f"df@jadeplat,{jade.url}", "--http",
                                  f"127.0.0.1:{free_port()}", "--simulated"], stdin=subprocess.PIPE,
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, text=True)
        first = wait_for(lambda: coral_robots_in_df(coral, jade.url) == ["robot0@coral"], 30)
        jade.stop()
        jade = Jade(args.jade_jar, args.thesis_classes, "", port)
        wait_for(lambda: jade.first("Agent container Main-Container") is not None, 60)
        ready = jade.first("Agent container Main-Container")
        again = wait_for(lambda: coral_robots_in_df(coral, jade.url) == ["robot0@coral"], 30)
        took = time.monotonic() - ready
    finally:
        if robot:
            robot.stdin.close()
            robot.wait(timeout=30)
        jade.stop()
    ok = first and again and took <= 10
    print(f"\nJADE restarted under a registered coral robot: in its DF again {took:.1f} s after JADE was ready"
          f" — {'ok' if ok else 'FAILED'}")
    return ok


def probe_java(args, classes, df_name, df_url):
    """DfProbe (JADE's DFService) in a JADE platform of its own, probeplat, against df_name at
    df_url."""
    jade_url = f"http://127.0.0.1:{free_port()}/acc"
    r = subprocess.run(
        ["java", "-cp", f"{args.jade_jar}:{classes}", "jade.Boot", "-platform-id", "probeplat", "-port",
         str(free_port()), "-mtps", f"jade.mtp.http.MessageTransportProtocol({jade_url})", "-agents",
         f"probe:DfProbe({df_name},{df_url},{args.count})"],
        capture_output=True, text=True, timeout=300)
    line = next((x for x in r.stdout.splitlines() if x.startswith("{")), None)
    result = json.loads(line) if line else {"error": "no answer: " + r.stdout[-500:]}
    return result, jade_url


def probe_coral(args, df_name, df_url):
    """bench/remote_df_bench (a coral agent) against df_name at df_url."""
    r = subprocess.run([os.path.join(args.build, "bench", "remote_df_bench"), df_name, df_url, str(args.count)],
                       capture_output=True, text=True, timeout=300)
    line = next((x for x in r.stdout.splitlines() if x.startswith("{")), None)
    return json.loads(line) if line else {"error": "no answer: " + r.stderr[-500:]}


class CoralMain:
    """`coral platform main --http` on a free port."""

    def __init__(self, args):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}/acc"
        self.proc = subprocess.Popen([os.path.join(args.build, "coral"), "platform", "main", "--http",
                                      f"127.0.0.1:{self.port}"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True)
        self.proc.stdout.readline()  # "ready platform coral …"

    def stop(self):
        self.proc.stdin.write("quit\n")
        self.proc.stdin.close()
        self.proc.wait(timeout=20)


def df_round_trips(args):
    """DF register, search and deregister round trips, each side against each DF, same run; and
    JADE's DFService finding itself in coral's DF with its JADE address."""
    here = os.path.dirname(os.path.abspath(__file__))
    rows, ok = [], True
    with tempfile.TemporaryDirectory() as classes:
        subprocess.run(["javac", "-nowarn", "-cp", args.jade_jar, "-d", classes,
                        os.path.join(here, "jade", "DfProbe.java")], check=True)
        coral_main = CoralMain(args)
        jade = Jade(args.jade_jar, args.thesis_classes, "", free_port())
        try:
            wait_for(lambda: jade.first("Agent container Main-Container") is not None, 60)
            java_coral, jade_url = probe_java(args, classes, "df@coral", coral_main.url)
            ok = java_coral.get("found") == [f"probe@probeplat {jade_url}"] and java_coral.get("after_deregister") == []
            rows.append(("JADE agent → coral's DF", java_coral["p50_us"], java_coral["p99_us"],
                         java_coral["register_p50_us"], java_coral["register_p99_us"]))
            coral_jade = probe_coral(args, "df@jadeplat", jade.url)
            ok = ok and coral_jade.get("found_self") and coral_jade.get("failed") == 0
            rows.append(("coral agent → JADE's DF", coral_jade["search_p50_us"], coral_jade["search_p99_us"],
                         coral_jade["register_p50_us"], coral_jade["register_p99_us"]))
            java_java, _ = probe_java(args, classes, "df@jadeplat", jade.url)
            rows.append(("JADE agent → JADE's DF (another JADE platform)", java_java["p50_us"], java_java["p99_us"],
                         java_java["register_p50_us"], java_java["register_p99_us"]))
            coral_coral = probe_coral(args, "df@coral", coral_main.url)
            rows.append(("coral agent → coral's DF (another coral platform)", coral_coral["search_p50_us"],
                         coral_coral["search_p99_us"], coral_coral["register_p50_us"],
                         coral_coral["register_p99_us"]))
        finally:
            jade.stop()
            coral_main.stop()
    print(f"\nDF round trips over the HTTP MTP ({args.count} of each, one at a time; µs):")
    print("| from → DF | search p50 | search p99 | register p50 | register p99 |")
    print("|---|---|---|---|---|")
    for name, *figures in rows:
        print(f"| {name} | " + " | ".join(f"{f:,}".replace(",", " ") for f in map(int, figures)) + " |")
    print(f"JADE's DFService in coral's DF: found itself as {java_coral.get('found')}, "
          f"none after deregistering — {'ok' if ok else 'FAILED'}")
    return ok


def coral_broker(name, jade_agents, coral_robots, args):
    """`coral demo --broker-df`: coral's broker runs the mission with the robots of JADE's DF."""
    coral = os.path.join(args.build, "coral")
    jade = Jade(args.jade_jar, args.thesis_classes, jade_agents, free_port())
    robots = []
    try:
        wait_for(lambda: jade.first("Agent container Main-Container") is not None, 60)
        for k in coral_robots:
            robots.append(subprocess.Popen(
                [coral, "robot", "--jade-df", f"df@jadeplat,{jade.url}", "--http", f"127.0.0.1:{free_port()}",
                 "--robot", str(k), "--simulated"], stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL, text=True))
        r = subprocess.run([coral, "demo", "--broker-df", f"df@jadeplat,{jade.url}", "--http",
                            f"127.0.0.1:{free_port()}"], capture_output=True, text=True, timeout=180)
        brokers = search_text(coral, "df@jadeplat", jade.url, "broker", 0)
    finally:
        for p in robots:
            p.stdin.close()
            p.wait(timeout=30)
        jade.stop()

    def last(task):
        times = [float(m.group(1)) for m in re.finditer(rf"^\s*([\d.]+) s  {task}: \S+ inform", r.stdout, re.M)]
        return f"{max(times):.1f} s" if len(times) == 2 else "-"
    result = re.search(r"^mission (succeeded|FAILED): (.*)$", r.stdout, re.M)
    ok = r.returncode == 0 and "broker@coral-broker" not in brokers
    print(f"| {name} | {result.group(1) if result else 'no result'} ({result.group(2) if result else r.stderr[-200:]}) "
          f"| {last('landmarks')} | {last('stations')} | {'no' if 'broker@coral-broker' not in brokers else 'YES'} |")
    return ok


def killed(args):
    """The thesis' broker with two coral robots, one killed (SIGKILL: it cannot deregister) after
    the first cycle: what the broker does next."""
    coral = os.path.join(args.build, "coral")
    jade = Jade(args.jade_jar, args.thesis_classes, "b:agents.broker", free_port())
    robots = []
    try:
        wait_for(lambda: jade.first("Agent container Main-Container") is not None, 60)
        for k in (0, 1):
            robots.append(subprocess.Popen(
                [coral, "robot", "--jade-df", f"df@jadeplat,{jade.url}", "--http", f"127.0.0.1:{free_port()}",
                 "--robot", str(k), "--simulated"], stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL, text=True))
        first_cycle = wait_for(lambda: len(jade.times("received -> 'INFORM'")) >= 2, 60)
        robots[1].kill()
        killed_at = time.monotonic()
        time.sleep(40)  # watching the broker, not synchronizing: what it does in the next 40 s
        informs = [t for t in jade.times("received -> 'INFORM'") if t > killed_at]
        requests = [t for t in jade.times("send a request to robot1@coral") if t > killed_at]
        with jade.lock:
            failures = [line for t, line in jade.lines if t > killed_at and "FAILURE" in line.upper()]
        alive = jade.proc.poll() is None
    finally:
        for p in robots:
            if p.poll() is None:
                p.stdin.close()
                p.wait(timeout=30)
        jade.stop()
    print(f"\nA coral robot killed after the first cycle: in the next 40 s the broker sent robot1 "
          f"{len(requests)} request(s), got {len(informs)} inform(s) (robot0's), JADE printed "
          f"{len(failures)} failure line(s); JADE and its broker {'still running' if alive else 'DEAD'}")
    return first_cycle and alive


def grid(n):
    """The stations and landmarks of coral's arena for n >= 5 robots (envs::arena_for)."""
    columns = math.ceil(math.sqrt(n))
    rows = (n + columns - 1) // columns
    x0, y0 = (400 - ((columns - 1) * 40 + 20)) // 2, (400 - ((rows - 1) * 40 + 20)) // 2
    stations = [(x0 + (k % columns) * 40, y0 + (k // columns) * 40) for k in range(n)]
    return stations, [(x + 20, y + 20) for x, y in stations]


def contract_net(args, n=8):
    """One Contract Net round, n robots at the stations of coral's arena for n, the n landmarks as
    goals: coral's fleet broker (`coral demo --task any --broker-df`) and JADE's
    ContractNetInitiator (tools/jade/CnpInitiator.java), each with n JADE ContractNetResponders
    (tools/jade/CnpResponder.java) and with n coral robots (`coral robot --jade-df
    --contract-net --simulated`), all registered in one JADE platform's DF."""
    coral = os.path.join(args.build, "coral")
    here = os.path.dirname(os.path.abspath(__file__))
    stations, landmarks = grid(n)
    rows = []
    with tempfile.TemporaryDirectory() as classes:
        subprocess.run(["javac", "-nowarn", "-Xlint:-unchecked", "-cp", args.jade_jar, "-d", classes,
                        os.path.join(here, "jade", "CnpResponder.java"),
                        os.path.join(here, "jade", "CnpInitiator.java")], check=True, capture_output=True)
        cp = f"{classes}:{args.thesis_classes}"
        for initiator in ("coral", "JADE"):
            for responders in ("JADE", "coral"):
                agents = ";".join(f"r{k}:CnpResponder({x},{y})" for k, (x, y) in enumerate(stations)) \
                    if responders == "JADE" else ""
                jade = Jade(args.jade_jar, cp, agents, free_port())
                robots = []
                try:
                    wait_for(lambda: jade.first("Agent container Main-Container") is not None, 60)
                    if responders == "coral":
                        for k in range(n):
                            robots.append(subprocess.Popen(
                                [coral, "robot", "--jade-df", f"df@jadeplat,{jade.url}", "--http",
                                 f"127.0.0.1:{free_port()}", "--robot", str(k), "--robots", str(n), "--simulated",
                                 "--contract-net"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, text=True))
                        for r in robots:
                            r.stdout.readline()  # ready
                    if initiator == "coral":
                        r = subprocess.run([coral, "demo", "--task", "any", "--robots", str(n), "--broker-df",
                                            f"df@jadeplat,{jade.url}", "--http", f"127.0.0.1:{free_port()}"],
                                           capture_output=True, text=True, timeout=300)
                        m = re.search(r"^\s*([\d.]+) s  round 1: (\d+) goals, (\d+) proposed.*awarded in ([\d.]+) s",
                                      r.stdout, re.M)
                        done = re.search(r"^mission succeeded: .* \(([\d.]+) s\)$", r.stdout, re.M)
                        ok = m is not None and done is not None and int(m.group(3)) == n
                        rows.append((initiator, responders, int(m.group(3)) if m else 0,
                                     1000 * float(m.group(4)) if m else None,
                                     1000 * float(done.group(1)) if done else None, ok,
                                     "" if ok else r.stdout[-400:] + r.stderr[-400:]))
                    else:
                        goals = "+".join(f"{x}_{y}" for x, y in landmarks)
                        b = subprocess.run(
                            ["java", "-cp", f"{args.jade_jar}:{classes}", "jade.Boot", "-container", "-host",
                             "127.0.0.1", "-port", str(jade.port), "-agents",
                             f"b:CnpInitiator(df@jadeplat,{jade.url},{n},{goals})"],
                            capture_output=True, text=True, timeout=300)
                        line = next((x for x in b.stdout.splitlines() if x.startswith("{")), None)
                        res = json.loads(line) if line else {"error": b.stdout[-400:]}
                        ok = res.get("informs") == n and res.get("proposals") == n
                        rows.append((initiator, responders, res.get("proposals", 0), res.get("round_ms"),
                                     res.get("all_informed_ms"), ok, "" if ok else json.dumps(res)))
                finally:
                    for r in robots:
                        r.stdin.close()
                        r.wait(timeout=30)
                    jade.stop()
    print(f"\nOne Contract Net round, {n} robots at the stations of coral's arena for {n}, its {n} landmarks "
          "as goals (ms; the round: cfp to acceptances; all informed: cfp to the last inform, which includes "
          "the drive):")
    print("| initiator | responders | proposals | round | all informed | ok |")
    print("|---|---|---|---|---|---|")
    good = True
    for initiator, responders, proposals, round_ms, informed_ms, ok, why in rows:
        fmt = lambda v: "-" if v is None else f"{v:.1f}"
        print(f"| {initiator} | {n} {responders} | {proposals} | {fmt(round_ms)} | {fmt(informed_ms)} | "
              f"{'ok' if ok else 'FAILED ' + why} |")
        good = good and ok
    return good


def federation(args):
    """coral's DF federated both ways with JADE's (`coral platform main --federate`): the thesis'
    two JADE robots in JADE's DF, a coral robot in coral's; a search with max-depth 1 in either DF
    finds all three, and coral's broker (`--search-depth 1`) runs the mission with the three."""
    coral = os.path.join(args.build, "coral")
    jade = Jade(args.jade_jar, args.thesis_classes, "r1:agents.robot;r2:agents.robot", free_port())
    port = free_port()
    url = f"http://127.0.0.1:{port}/acc"
    main = robot = None
    try:
        wait_for(lambda: jade.first("Agent container Main-Container") is not None, 60)
        main = subprocess.Popen([coral, "platform", "main", "--name", "coralplat", "--http", f"127.0.0.1:{port}",
                                 "--federate", f"df@jadeplat,{jade.url}"], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        main.stdout.readline()  # ready
        robot = subprocess.Popen([coral, "robot", "--jade-df", f"df@coralplat,{url}", "--http",
                                  f"127.0.0.1:{free_port()}", "--robot", "0", "--simulated"], stdin=subprocess.PIPE,
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, text=True)
        wait_for(lambda: search_text(coral, "df@coralplat", url, "robot", 0) == ["robot0@coral"], 30)
        everyone = ["r1@jadeplat", "r2@jadeplat", "robot0@coral"]
        rows = []
        for df, at in (("df@jadeplat", jade.url), ("df@coralplat", url)):
            for depth in (0, 1):
                t0 = time.monotonic()
                found = search_text(coral, df, at, "robot", depth)
                rows.append((df, depth, found, time.monotonic() - t0))
        demo = subprocess.run([coral, "demo", "--broker-df", f"df@coralplat,{url}", "--search-depth", "1", "--robots",
                               "3", "--http", f"127.0.0.1:{free_port()}"], capture_output=True, text=True, timeout=180)
        result = re.search(r"^mission (succeeded|FAILED): (.*)$", demo.stdout, re.M)
    finally:
        if robot:
            robot.stdin.close()
            robot.wait(timeout=30)
        if main:
            main.stdin.write("quit\n")
            main.stdin.close()
            main.wait(timeout=30)
        jade.stop()
    print("\ncoral's DF federated both ways with JADE's (coral platform main --federate): robots of type robot found")
    print("| DF searched | max-depth | found | answered in (s, with coral acl send's start) |")
    print("|---|---|---|---|")
    for df, depth, found, took in rows:
        print(f"| {df} | {depth} | {', '.join(found) or 'none'} | {took:.2f} |")
    print(f"coral's broker with --search-depth 1 in coral's DF, 3 robots: "
          f"{result.group(1) + ' (' + result.group(2) + ')' if result else 'no result: ' + demo.stderr[-300:]}")
    ok = rows[1][2] == everyone and rows[3][2] == everyone and rows[0][2] == ["r1@jadeplat", "r2@jadeplat"] \
        and rows[2][2] == ["robot0@coral"] and demo.returncode == 0
    return ok


PARTS = ["thesis", "restart", "killed", "broker", "federation", "df", "cnp"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("jade_jar")
    p.add_argument("thesis_classes")
    p.add_argument("--build", default="build")
    p.add_argument("--seconds", type=float, default=75.0)
    p.add_argument("--count", type=int, default=200, help="DF round trips of each kind")
    p.add_argument("--only", default="", help=f"some of the parts, comma-separated: {','.join(PARTS)}")
    args = p.parse_args()
    parts = args.only.split(",") if args.only else PARTS
    unknown = [p for p in parts if p not in PARTS]
    if unknown:
        p.error(f"--only: unknown part {unknown[0]!r} (give some of {','.join(PARTS)})")
    ok = True
    if "thesis" in parts:
        print(f"The thesis' broker (agents.broker) in JADE, {args.seconds:.0f} s per run; times from the broker's start.")
        print("| robots | informs | 4th inform (two cycles) | cycle times | coral robots left in JADE's DF |")
        print("|---|---|---|---|---|")
        ok = run("JADE's two (agents.robot)", "r1:agents.robot;r2:agents.robot;b:agents.broker", [], args) and ok
        ok = run("two coral robots (--simulated)", "b:agents.broker", [0, 1], args) and ok
        ok = run("mixed: one JADE, one coral", "r1:agents.robot;b:agents.broker", [1], args) and ok
    if "restart" in parts:
        ok = restart(args) and ok
    if "killed" in parts:
        ok = killed(args) and ok
    if "broker" in parts:
        print("\ncoral's broker (coral demo --broker-df) with the robots of JADE's DF:")
        print("| robots | mission | landmarks informed | stations informed | broker left in JADE's DF |")
        print("|---|---|---|---|---|")
        ok = coral_broker("the thesis' two JADE robots (agents.robot)", "r1:agents.robot;r2:agents.robot", [],
                          args) and ok
        ok = coral_broker("mixed: one JADE, one coral", "r1:agents.robot", [1], args) and ok
        ok = coral_broker("two coral robots (--jade-df)", "", [0, 1], args) and ok
    if "federation" in parts:
        ok = federation(args) and ok
    if "df" in parts:
        ok = df_round_trips(args) and ok
    if "cnp" in parts:
        ok = contract_net(args) and ok
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
