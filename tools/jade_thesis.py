#!/usr/bin/env python3
"""Opt-in check and benchmark (not run by CI): the thesis' own JADE broker with coral robots.

    tools/jade_thesis.py JADE_JAR THESIS_CLASSES [--build build] [--seconds 75]

JADE_JAR is a jade.jar built from JADE's public source (4.6.5 tested, EnFlexIT/JADE);
THESIS_CLASSES the thesis author's agents compiled against it (the public repository
multi-agent-system-with-reinforcement-learning, folder MAS_RL/MainContainer/src: agents.broker,
agents.robot, behaviours.*; `javac -cp jade.jar -d classes $(find MAS_RL/MainContainer/src -name
'*.java')`). Nothing of either is copied into this repository.

Three runs of SECONDS each, one JADE main container (HTTP MTP on 127.0.0.1) with the thesis'
broker `b:agents.broker`, unmodified: with the thesis' two JADE robots; with two coral robots
(`coral robot --jade-df … --simulated`, each on a platform of its own with its ACC, registered in
JADE's DF); mixed, one of each. The broker finds two robots in its DF, sends each a request, and
prints "received -> 'INFORM'" for each inform. Reported per run: the informs, the time of the 4th
(two full cycles) from the broker's start, and the cycle times (from one cycle's last inform to
the next's). After the coral robots leave, JADE's DF is searched: it must hold none of them.
Then JADE restarted under a registered coral robot: the time from JADE's new main container being
ready until the robot is in its DF again (the robot looks itself up every 3 s). Then JADE's own
DFService against coral's DF (tools/jade/DfProbe.java, compiled into a temporary
folder): a JADE agent registers with `coral platform main --http`'s DF, finds itself there with
its JADE address, times 200 searches (p50/p99) and deregisters.
Exit status 1 when a run has fewer than 4 informs, a coral robot stays registered, or the probe
fails."""
import argparse
import json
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
        command = ["java", "-cp", f"{jar}:{classes}", "jade.Boot", "-platform-id", "jadeplat", "-port",
                   str(free_port()), "-mtps", f"jade.mtp.http.MessageTransportProtocol({self.url})",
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


def coral_robots_in_df(coral, url):
    r = subprocess.run([coral, "acl", "send", "--to", f"df@jadeplat,{url}", "--protocol", "fipa-request",
                        "--language", "fipa-sl0", "--ontology", "FIPA-Agent-Management", "--content",
                        "((action (agent-identifier :name df@jadeplat) (search (df-agent-description :services "
                        "(set (service-description :type robot))) (search-constraints :max-results -1))))"],
                       capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        raise SystemExit("JADE's DF did not answer a search: " + r.stderr)
    return sorted(set(re.findall(r"(robot\d@coral)", r.stdout)))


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


def df_probe(args):
    """JADE's DFService against coral's DF; prints the probe's figures."""
    coral = os.path.join(args.build, "coral")
    here = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as classes:
        subprocess.run(["javac", "-nowarn", "-cp", args.jade_jar, "-d", classes,
                        os.path.join(here, "jade", "DfProbe.java")], check=True)
        port, jade_port = free_port(), free_port()
        main = subprocess.Popen([coral, "platform", "main", "--http", f"127.0.0.1:{port}"], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        try:
            main.stdout.readline()  # "ready platform coral …"
            jade_url = f"http://127.0.0.1:{jade_port}/acc"
            r = subprocess.run(
                ["java", "-cp", f"{args.jade_jar}:{classes}", "jade.Boot", "-platform-id", "jadeplat", "-port",
                 str(free_port()), "-mtps", f"jade.mtp.http.MessageTransportProtocol({jade_url})", "-agents",
                 f"probe:DfProbe(df@coral,http://127.0.0.1:{port}/acc,200)"],
                capture_output=True, text=True, timeout=120)
        finally:
            main.stdin.write("quit\n")
            main.stdin.close()
            main.wait(timeout=20)
    line = next((x for x in r.stdout.splitlines() if x.startswith("{")), None)
    result = json.loads(line) if line else {"error": "no answer: " + r.stdout[-500:]}
    ok = result.get("found") == [f"probe@jadeplat {jade_url}"] and result.get("after_deregister") == []
    print(f"\nJADE's DFService.register/search/deregister against coral's DF: {json.dumps(result)}"
          f" — {'ok' if ok else 'FAILED'}")
    return ok


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("jade_jar")
    p.add_argument("thesis_classes")
    p.add_argument("--build", default="build")
    p.add_argument("--seconds", type=float, default=75.0)
    args = p.parse_args()
    print(f"The thesis' broker (agents.broker) in JADE, {args.seconds:.0f} s per run; times from the broker's start.")
    print("| robots | informs | 4th inform (two cycles) | cycle times | coral robots left in JADE's DF |")
    print("|---|---|---|---|---|")
    ok = run("JADE's two (agents.robot)", "r1:agents.robot;r2:agents.robot;b:agents.broker", [], args)
    ok = run("two coral robots (--simulated)", "b:agents.broker", [0, 1], args) and ok
    ok = run("mixed: one JADE, one coral", "r1:agents.robot;b:agents.broker", [1], args) and ok
    ok = restart(args) and ok
    ok = df_probe(args) and ok
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
