"""CLI test of `coral demo --task any` (issue 16): the fleet's goals allocated by Contract Net and
driven to with the built-in goal-assigned policy — in one process in virtual time with a robot
killed, and with every robot agent a `coral robot` process over a real Mosquitto broker, where
the kill is a SIGKILL of the robot's process; bad options are named (exit 2)."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

from cli_support import SANITIZER
from mosquitto_support import Broker

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
DATA = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


def run(*args, timeout=600):
    return subprocess.run([CORAL, *args], capture_output=True, text=True, timeout=timeout)


def rounds(stdout):
    """The allocation rounds the timeline printed: (round, awards as {robot: goal})."""
    out = []
    for m in re.finditer(r"allocation round (\d+): .*?;(.*)", stdout):
        out.append((int(m.group(1)), dict((r, int(g)) for r, g in re.findall(r"(robot\d+)→goal(\d+)", m.group(2)))))
    return out


def last_to_arrive(robots, goals, seed):
    """The robot that reaches its goal last when nobody is killed (one process, virtual time),
    and when: a robot sure to carry a goal, and to be on its way until then."""
    with tempfile.TemporaryDirectory() as out:
        r = run("demo", "--task", "any", "--robots", str(robots), "--goals", str(goals), "--speed", "0", "--seed",
                str(seed), "--out", out)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr
    arrivals = [(float(t), robot) for t, robot in re.findall(r"([\d.]+) s  state  (robot\d+)  HOLDING", r.stdout)]
    assert len(arrivals) == goals, r.stdout[-2000:]
    return max(arrivals)


class FleetDemoTest(unittest.TestCase):
    def assert_taken_over(self, stdout, victim):
        found = rounds(stdout)
        first = found[0][1]
        self.assertIn(victim, first, stdout[-3000:])
        later = {}
        for _, awards in found[1:]:
            later.update(awards)
        self.assertIn(first[victim], later.values(), stdout[-3000:])  # its goal, offered again, taken
        self.assertNotIn(victim, later)

    def test_a_killed_robots_goal_is_taken_over_in_virtual_time(self):
        arrival, victim = last_to_arrive(10, 8, 4)
        self.assertGreater(arrival, 1.0)
        other = "robot9" if victim != "robot9" else "robot8"  # killed too, early
        with tempfile.TemporaryDirectory() as out:
            r = run("demo", "--task", "any", "--robots", "10", "--goals", "8", "--speed", "0", "--seed", "4",
                    "--kill", f"{victim}@{arrival / 2:.2f}", "--kill", f"{other}@0.6", "--out", out)
            self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-2000:])
            self.assertIn("mission succeeded", r.stdout)
            self.assertIn("every goal reached: 8 goals", r.stdout)
            for text in ("broker -> robot0,robot1,robot2", "cfp [fipa-contract-net]", "-> broker  propose",
                         "broker -> robot", "accept-proposal", "-> broker  inform [fipa-contract-net]",
                         f"{victim}  KILLED", f"{other}  KILLED", "0 contacts", "ams -> broker  inform [fipa-subscribe]"):
                self.assertIn(text, r.stdout)
            first = rounds(r.stdout)[0][1]
            self.assertEqual(len(first), 8)  # every goal awarded, each to a different robot
            self.assertEqual(len(set(first.values())), 8)
            self.assert_taken_over(r.stdout, victim)
            self.assertGreater(os.path.getsize(os.path.join(out, "mission.png")), 5000)

    def test_sixteen_robot_processes_over_mqtt_with_a_kill(self):
        # Under ThreadSanitizer (5 to 15 times slower) 16 robot processes on this machine read
        # their camera's datagrams too late to have a fresh fix when the first call for
        # proposals comes: there 8 robot processes at real speed, the same checks.
        robots, goals, speed = (8, 6, "1") if SANITIZER == "thread" else (16, 12, "2")
        arrival, victim = last_to_arrive(robots, goals, 2)
        self.assertGreater(arrival, 1.0)
        broker = Broker()
        try:
            with tempfile.TemporaryDirectory() as out:
                # The victim's process is killed (SIGKILL) half way to its goal.
                r = run("demo", "--task", "any", "--robots", str(robots), "--goals", str(goals), "--mqtt",
                        broker.url, "--speed", speed, "--seed", "2", "--kill", f"{victim}@{arrival / 2:.2f}",
                        "--out", out)
                self.assertEqual(r.returncode, 0, r.stdout[-4000:] + r.stderr[-2000:])
                self.assertIn("mission succeeded", r.stdout)
                for text in ("robot containers in their own processes", f"mqtt   container robot{robots - 1} joined",
                             f"{victim}  KILLED", "0 contacts", f"every goal reached: {goals} goals"):
                    self.assertIn(text, r.stdout)
                self.assertIn(f"allocation round 1: {goals} goals, {robots} proposed, 0 refused, 0 silent", r.stdout)
                self.assertEqual(len(rounds(r.stdout)[0][1]), goals)
                self.assert_taken_over(r.stdout, victim)
                actions = int(re.search(r"(\d+) actions", r.stdout).group(1))
                self.assertGreater(actions, 100)  # counted by the robot processes that left
        finally:
            broker.close()

    def test_bad_options_are_named(self):
        with tempfile.TemporaryDirectory() as out:
            cases = [
                (("--task", "any", "--robots", "4", "--goals", "5"), "5 goals for 4 robots"),
                (("--task", "any", "--robots", "4", "--kill", "robot4@1"), "there is no robot 4"),
                (("--task", "any", "--robots", "4", "--kill", "robot1"), "no '@'"),
                (("--task", "any", "--robots", "4", "--kill", "robot1@soon"), "is not a time"),
                (("--robots", "12", "--policy", "maac"), "keep at most 4 robots apart"),
                (("--robots", "5", "--policy", "maac"), "give --policy shared"),
                (("--robots", "5", "--policy", "bold"), "--policy"),
                (("--robots", "40", "--camera", "vision"), "robots apart by their LED colours, not 40"),
                (("--task", "any", "--policy", "shared"), "give --policy-fleet"),
                (("--robots", "2", "--policy-fleet", os.path.join(DATA, "policies", "fleet_assigned.json"),
                  "--policy", "maac"), "the goal-assigned policy drives --task any or --policy shared"),
                (("--goals", "2"), "give --task any"),
                (("--task", "fleet",), "--task"),
                (("--task", "any", "--robots", "65"), "--robots"),
            ]
            for args, text in cases:
                r = run("demo", "--speed", "0", "--out", out, *args)
                self.assertEqual(r.returncode, 2, (args, r.stdout[-500:], r.stderr))
                self.assertIn(text, r.stderr, args)
            # coral robot, the fleet's robot process: its options are checked before it joins.
            policy = os.path.join(DATA, "policies", "fleet_assigned.json")
            robot = ("robot", "--mqtt", "tcp://127.0.0.1:1", "--sphero-udp", "127.0.0.1:9", "--policy-fleet", policy)
            shared = ("robot", "--mqtt", "tcp://127.0.0.1:1", "--sphero-udp", "127.0.0.1:9", "--policy-shared",
                      policy)
            for args, text in [((*robot, "--robot", "0"), "--policy-fleet needs --robots"),
                               ((*robot, "--robot", "4", "--robots", "4"), "robot 4 is not one of the team's 4"),
                               ((*robot, "--robot", "0", "--robots", "4", "--policy-landmarks", policy),
                                "give one of the thesis' two policies, --policy-fleet or --policy-shared"),
                               ((*shared, "--robot", "0"), "--policy-shared needs --robots"),
                               ((*shared, "--robot", "0", "--robots", "4", "--policy-fleet", policy),
                                "give one of the thesis' two policies")]:
                r = run(*args)
                self.assertEqual(r.returncode, 2, (args, r.stderr))
                self.assertIn(text, r.stderr)
            # A policy file that is not the fleet's: named, exit 1.
            bad = os.path.join(out, "bad.json")
            with open(bad, "w") as f:
                f.write('{"format": "coral-policy", "version": 1, "kind": "shared-actor", '
                        '"env": {"name": "simple_spread_v3", "config": {}}, "body": {}}')
            r = run("demo", "--task", "any", "--robots", "2", "--speed", "0", "--policy-fleet", bad, "--out", out)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("bad.json", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
