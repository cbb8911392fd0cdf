#!/usr/bin/env python3
"""CLI test of `coral robot --jade-df` and `coral demo --broker-df` (issue 29): the thesis' robot
agent on a platform of its own with an ACC, registered in another platform's DF over the HTTP
MTP, answering the request cycle of the thesis' broker — agree, drive to its landmark, inform "Job
is done!", back to its station; refuse while busy — and deregistered when it leaves; coral's
broker (and the fleet's, by Contract Net with `--contract-net` robots) running its mission with
the robots it finds in that remote DF. The other platform here is a
`coral platform main --http`, whose DF and stdin requests speak FIPA as JADE's do;
tools/jade_thesis.sh runs the thesis' own JADE broker against coral robots (opt-in, it needs JADE).
Every wait is for a line or a DF answer, with a deadline. argv: CORAL_BINARY DATA_DIR."""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

from mosquitto_support import free_port, wait_until
from platform_cli_test import Coral

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
JOB = "Send you a FIPA_REQUEST"  # what the thesis' broker asks


def df_search(acc, platform="jadeplat"):
    """The robot services in the DF of the platform at `acc`, as (name, address) pairs."""
    r = subprocess.run([CORAL, "acl", "send", "--to", f"df@{platform},{acc}", "--protocol", "fipa-request",
                        "--language", "fipa-sl0", "--ontology", "FIPA-Agent-Management", "--content",
                        f"((action (agent-identifier :name df@{platform}) (search (df-agent-description "
                        ":services (set (service-description :type robot))) (search-constraints :max-results -1))))"],
                       capture_output=True, text=True, timeout=30)
    assert r.returncode == 0, r.stderr
    return re.findall(r":name (robot\d@coral) :addresses \(sequence (\S+?)\)", r.stdout.replace('\\"', '"'))


class RobotInJadeDirectory(unittest.TestCase):
    def setUp(self):
        self.procs = []

    def tearDown(self):
        for p in self.procs:
            p.quit()

    def start(self, *args, command="platform"):
        p = Coral(*args, command=command)
        self.procs.append(p)
        return p

    def test_the_thesis_request_cycle_over_http(self):
        pm, pr = free_port(), free_port()
        acc = f"http://127.0.0.1:{pm}/acc"
        main = self.start("main", "--name", "jadeplat", "--http", f"127.0.0.1:{pm}")
        main.expect(r"^ready platform jadeplat")
        robot = self.start("--jade-df", f"df@jadeplat,{acc}", "--http", f"127.0.0.1:{pr}", "--simulated",
                           "--robot", "1", command="robot")
        robot.expect(r'"kind":"ready"')
        # The remote DF holds robot1 with the address of its own ACC.
        wait_until(lambda: df_search(acc) != [], what="robot1 in the remote DF")
        self.assertEqual(df_search(acc), [("robot1@coral", f"http://127.0.0.1:{pr}/acc")])
        target = f"robot1@coral,http://127.0.0.1:{pr}/acc"
        for cycle in range(2):
            n = main.n + 1 if hasattr(main, "n") else 1
            main.n = n
            start = len(robot.lines)
            main.send(f"request {target} {JOB}")
            robot.expect(r'"state":"TO_LOCATION"', start=start)
            main.n += 1
            main.send(f"request {target} {JOB}")  # while it drives: busy
            self.assertRegex(main.expect(rf"^result {n + 1} (\S+) (.*)$").group(0),
                             rf"^result {n + 1} refuse busy: the robot is (TO_LOCATION|WAIT)")
            self.assertEqual(main.expect(rf"^result {n} (\S+) (.*)$", timeout=60).groups(),
                             ("inform", "Job is done!"))
            robot.expect(r'"state":"TO_STATION"', start=start)
            robot.expect(r'"state":"IDLE","time', start=start)
        robot.quit()
        self.assertEqual(robot.proc.returncode, 0)
        self.assertRegex(robot.lines[-1], r'"kind":"stats"')
        self.assertIn('"collisions":0', robot.lines[-1])
        self.assertIn("robot1: deregistered from df@jadeplat", robot.proc.stderr.read())
        self.assertEqual(df_search(acc), [])

    def broker_df_mission(self, robot_args, demo_args):
        """Two coral robots registered in `coral platform main --http`'s DF, and `coral demo
        --broker-df` running the mission with them; returns the demo's stdout."""
        pm = free_port()
        acc = f"http://127.0.0.1:{pm}/acc"
        main = self.start("main", "--name", "jadeplat", "--http", f"127.0.0.1:{pm}")
        main.expect(r"^ready platform jadeplat")
        robots = [self.start("--jade-df", f"df@jadeplat,{acc}", "--http", f"127.0.0.1:{free_port()}", "--simulated",
                             "--robot", str(k), *robot_args, command="robot") for k in (0, 1)]
        for r in robots:
            r.expect(r'"kind":"ready"')
        demo = subprocess.run([CORAL, "demo", "--broker-df", f"df@jadeplat,{acc}", "--http",
                               f"127.0.0.1:{free_port()}", *demo_args], capture_output=True, text=True, timeout=240)
        self.assertEqual(demo.returncode, 0, demo.stdout + demo.stderr)
        self.assertRegex(demo.stdout, r"found 2 robots in df@jadeplat: robot0@coral, robot1@coral")
        self.assertRegex(demo.stdout, r"registered with df@jadeplat")
        self.assertRegex(demo.stdout, r"deregistered from df@jadeplat")
        for r in robots:
            r.quit()
            self.assertEqual(r.proc.returncode, 0)
            self.assertIn('"collisions":0', r.lines[-1])
        return demo.stdout

    def test_coral_broker_runs_the_mission_with_the_robots_of_a_remote_directory(self):
        out = self.broker_df_mission((), ())
        for task in ("landmarks", "stations"):
            for robot in ("robot0@coral", "robot1@coral"):
                self.assertRegex(out, rf"{task}: {robot} agree")
                self.assertRegex(out, rf"{task}: {robot} inform Job is done!")
        self.assertRegex(out, r"mission succeeded: every task done")

    def test_coral_fleet_broker_runs_contract_net_with_the_robots_of_a_remote_directory(self):
        out = self.broker_df_mission(("--contract-net", "--robots", "2"), ("--task", "any"))
        round_line = re.search(r"round 1: 2 goals, 2 proposed, 0 refused, 0 silent; awarded in \S+ s: (.*)", out)
        self.assertIsNotNone(round_line, out)
        # Robot k stands at station k; the thesis' allocation gives each its nearer landmark.
        self.assertRegex(round_line.group(1), r"^robot[01] → goal [01] \(\d+\.\d\), robot[01] → goal [01]")
        self.assertRegex(out, r"mission succeeded: every goal reached: 2 goals, 1 allocation round")

    def test_a_broker_finds_robots_in_both_directories_of_a_federation(self):
        pa, pb = free_port(), free_port()
        acc_a, acc_b = f"http://127.0.0.1:{pa}/acc", f"http://127.0.0.1:{pb}/acc"
        a = self.start("main", "--name", "A", "--http", f"127.0.0.1:{pa}", "--federate", f"df@B,{acc_b}")
        a.expect(r"^ready platform A")
        b = self.start("main", "--name", "B", "--http", f"127.0.0.1:{pb}", "--federate", f"df@A,{acc_a}")
        b.expect(r"^ready platform B")
        # A registered its DF in B's once B was up (it looks again every 3 s), B in A's at once.
        a.expect(r"^event federation registered with df@B", timeout=30)
        b.expect(r"^event federation registered with df@A", timeout=30)
        robots = [self.start("--jade-df", f"df@{p},{acc}", "--http", f"127.0.0.1:{free_port()}", "--simulated",
                             "--robot", str(k), command="robot") for k, (p, acc) in enumerate([("A", acc_a), ("B", acc_b)])]
        for r in robots:
            r.expect(r'"kind":"ready"')
        wait_until(lambda: df_search(acc_a, "A") != [] and df_search(acc_b, "B") != [], what="a robot in each DF")
        self.assertEqual([n for n, _ in df_search(acc_a, "A")], ["robot0@coral"])  # max-depth 0: A's own
        demo = subprocess.run([CORAL, "demo", "--broker-df", f"df@A,{acc_a}", "--search-depth", "1", "--http",
                               f"127.0.0.1:{free_port()}"], capture_output=True, text=True, timeout=240)
        self.assertEqual(demo.returncode, 0, demo.stdout + demo.stderr)
        self.assertIn("found 2 robots in df@A: robot0@coral, robot1@coral", demo.stdout)
        self.assertIn("mission succeeded: every task done", demo.stdout)
        for r in robots:
            r.quit()
        a.quit()  # while B is up: A's DF leaves B's directory
        a.expect(r"^event federation deregistered from df@B")
        b.quit()

    def test_only_the_permitted_platform_commands_the_robot(self):
        with tempfile.TemporaryDirectory() as tmp:
            audit = os.path.join(tmp, "audit.jsonl")
            rules = os.path.join(tmp, "permissions.json")
            with open(rules, "w") as f:
                json.dump({"default": "deny", "audit": {"file": audit, "to": ["robot*"]},
                           "rules": [{"name": "broker-drives", "from": ["platform:jadeplat"],
                                      "performatives": ["request"], "to": ["robot*"]}]}, f)
            pm, pr = free_port(), free_port()
            acc = f"http://127.0.0.1:{pm}/acc"
            main = self.start("main", "--name", "jadeplat", "--http", f"127.0.0.1:{pm}")
            main.expect(r"^ready platform jadeplat")
            robot = self.start("--jade-df", f"df@jadeplat,{acc}", "--http", f"127.0.0.1:{pr}", "--simulated",
                               "--permissions", rules, command="robot")
            robot.expect(r'"kind":"ready"')
            target = f"robot0@coral,http://127.0.0.1:{pr}/acc"
            # Another platform (coral acl send's own) is refused, naming why; the robot never moves.
            r = subprocess.run([CORAL, "acl", "send", "--to", target, "--content", JOB], capture_output=True,
                               text=True, timeout=30)
            self.assertTrue(r.stdout.startswith("(refuse :sender (agent-identifier :name robot0@coral"), r.stdout)
            self.assertIn("(unauthorised \\\"no rule lets sender@coral-cli send request to robot0\\\")", r.stdout)
            self.assertFalse(any('"state":"TO_LOCATION"' in line for line in robot.lines))
            # The broker's platform commands it; the order is in the audit file.
            self.assertEqual(main.request(target, JOB, timeout=60).groups(), ("inform", "Job is done!"))
            robot.quit()
            # Permitted: the broker's request and the answers to the robot's own DF requests.
            self.assertRegex(robot.proc.stderr.read(), r"robot0: permitted \d+ messages, refused 1\n")
            with open(audit) as f:
                lines = [json.loads(line) for line in f]
            self.assertEqual([(x["sender"], x["performative"], x["receiver"], x["rule"]) for x in lines],
                             [("cli@jadeplat", "request", "robot0", "broker-drives")])
            bad = os.path.join(tmp, "bad.json")
            with open(bad, "w") as f:
                f.write('{"rules": [{"from": ["host:x"], "performatives": ["*"], "to": ["*"]}]}')
            r = subprocess.run([CORAL, "robot", "--jade-df", f"df@jadeplat,{acc}", "--http", "127.0.0.1:9",
                                "--simulated", "--permissions", bad], capture_output=True, text=True, timeout=30)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn('rules[0].from holds "host:x"', r.stderr)

    def test_bad_options_are_named(self):
        cases = [
            ((), "give --mqtt (join a coral platform) or --jade-df"),
            (("--jade-df", "df@jadeplat"), "has no ACC URL after the name"),
            (("--jade-df", "nobody,http://127.0.0.1:1/acc"), "does not start with NAME@PLATFORM"),
            (("--jade-df", "df@j,ftp://x/acc"), "is not an http://HOST:PORT/PATH or https:// URL"),
            (("--jade-df", "df@j,http://127.0.0.1:1/acc", "--simulated"), "--jade-df needs --http HOST:PORT"),
            (("--jade-df", "df@j,http://127.0.0.1:1/acc", "--http", "127.0.0.1:9"), "or --simulated"),
            (("--jade-df", "df@j,http://127.0.0.1:1/acc", "--http", "127.0.0.1:9", "--simulated", "--sphero-udp",
              "127.0.0.1:9"), "no --sphero-udp"),
            (("--jade-df", "df@j,http://127.0.0.1:1/acc", "--mqtt", "tcp://127.0.0.1:1", "--http", "127.0.0.1:9"),
             "not both"),
            (("--mqtt", "tcp://127.0.0.1:1"), "give --sphero-udp"),
            (("--mqtt", "tcp://127.0.0.1:1", "--contract-net"), "--contract-net goes with --jade-df"),
            (("--jade-df", "df@j,http://127.0.0.1:1/acc", "--http", "127.0.0.1:9", "--sphero-udp", "127.0.0.1:9",
              "--contract-net"), "--contract-net with --sphero-udp needs --robots"),
        ]
        for args, text in cases:
            r = subprocess.run([CORAL, "robot", *args], capture_output=True, text=True, timeout=30)
            self.assertEqual(r.returncode, 2, (args, r.stdout, r.stderr))
            self.assertIn(text, r.stderr, args)
        demo_cases = [
            (("--broker-df", "df@j,http://127.0.0.1:1/acc"), "--broker-df needs --http HOST:PORT"),
            (("--http", "127.0.0.1:9"), "--http is the ACC of --broker-df's platform"),
            (("--broker-df", "df@j,http://127.0.0.1:1/acc", "--http", "127.0.0.1:9", "--mqtt", "tcp://127.0.0.1:1"),
             "robots are the remote directory's: leave out --mqtt"),
            (("--broker-df", "df@j,http://127.0.0.1:1/acc", "--http", "127.0.0.1:9", "--goals", "1"),
             "--goals are the fleet's: give --task any"),
            (("--broker-df", "nobody", "--http", "127.0.0.1:9"), "does not start with NAME@PLATFORM"),
            (("--search-depth", "1"), "--search-depth is --broker-df's"),
        ]
        for args, text in demo_cases:
            r = subprocess.run([CORAL, "demo", *args], capture_output=True, text=True, timeout=30)
            self.assertEqual(r.returncode, 2, (args, r.stdout, r.stderr))
            self.assertIn(text, r.stderr, args)
        r = subprocess.run([CORAL, "platform", "main", "--federate", "df@j,http://127.0.0.1:1/acc"],
                           capture_output=True, text=True, timeout=30)
        self.assertEqual(r.returncode, 2, (r.stdout, r.stderr))
        self.assertIn("--federate needs --http HOST:PORT", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
