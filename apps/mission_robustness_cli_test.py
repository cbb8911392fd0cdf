#!/usr/bin/env python3
"""CLI test of `coral demo --mqtt` when the robots' hosts are slow: a robot process stopped
(SIGSTOP) for 2 s while the team waits on the landmarks, then resumed, and 20 missions with two
CPU hogs running — every mission must succeed (the robots hold their landmarks until the broker
has every inform, robot_agent.h). argv: CORAL_BINARY DATA_DIR."""
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

from cli_support import SANITIZER, children  # noqa: E402
from mosquitto_support import Broker

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
DATA = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


def robot_process(demo_pid, robot):
    """The pid of the `coral robot --robot ROBOT` child of the demo, read from /proc."""
    for pid, args in children(demo_pid):
        if b"robot" in args and b"--robot" in args and args[args.index(b"--robot") + 1] == str(robot).encode():
            return pid
    return None


class MissionRobustness(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.broker = Broker()
        cls.dir = tempfile.TemporaryDirectory(prefix="coral-robust-")
        cls.policies = []
        for task in ("landmarks", "stations"):
            path = os.path.join(cls.dir.name, task + ".json")
            r = subprocess.run([CORAL, "arena", "import-table", os.path.join(DATA, "table5_1.csv"), "--task", task,
                                "--out", path], capture_output=True, text=True, timeout=60)
            assert r.returncode == 0, r.stderr
            cls.policies += ["--policy-" + task, path]

    @classmethod
    def tearDownClass(cls):
        cls.broker.close()
        cls.dir.cleanup()

    def demo(self, *extra):
        return [CORAL, "demo", "--mqtt", self.broker.url, *self.policies, "--out", self.dir.name, *extra]

    def test_a_robot_stalled_while_the_team_waits_does_not_wreck_the_mission(self):
        proc = subprocess.Popen(self.demo("--speed", "2", "--seed", "1"), stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        lines, stalled = [], None
        waiting = set()
        for line in proc.stdout:  # The timeline, a line as each entry happens.
            lines.append(line)
            m = re.search(r"state\s+(robot\d)\s+WAIT", line)
            if m:
                waiting.add(m.group(1))
            if stalled is None and waiting == {"robot0", "robot1"}:
                pid = robot_process(proc.pid, 1)
                self.assertIsNotNone(pid, "robot1's process")
                os.kill(pid, signal.SIGSTOP)  # A Raspberry Pi that stops answering …
                stalled = time.monotonic()
                timer = threading.Timer(2.0, os.kill, (pid, signal.SIGCONT))  # … for 2 s.
                timer.start()
        proc.wait(timeout=120)
        err = proc.stderr.read()
        proc.stdout.close()
        proc.stderr.close()
        out = "".join(lines)
        self.assertIsNotNone(stalled, "the team never waited on the landmarks:\n" + out[-3000:])
        self.assertEqual(proc.returncode, 0, out[-3000:] + err[-2000:])
        self.assertIn("mission succeeded", out)
        # robot0 informed and held its landmark until the stations task came.
        self.assertRegex(out, r"robot0 -> broker  inform")
        self.assertRegex(out, r"robot1 -> broker  inform")

    def test_twenty_missions_with_two_cpu_hogs(self):
        # Under ThreadSanitizer every process runs 5 to 15 times slower: at 4 times real speed
        # beside two hogs its robots act on fixes far older than any real robot's, which no
        # policy survives. There the point is the races, so 6 missions at real speed.
        seeds, speed = (range(6), "1") if SANITIZER == "thread" else (range(20), "4")
        hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
        try:
            failures = []
            for seed in seeds:
                r = subprocess.run(self.demo("--speed", speed, "--seed", str(seed), "--quiet"), capture_output=True,
                                   text=True, timeout=300)
                if r.returncode != 0 or "mission succeeded" not in r.stdout:
                    failures.append((seed, r.stdout[-1500:] + r.stderr[-1500:]))
            self.assertEqual(failures, [])
        finally:
            for h in hogs:
                h.kill()
                h.wait()


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
