#!/usr/bin/env python3
"""CLI tests of `coral platform main|join` (issue 6), with a private Mosquitto broker.

argv[1] = the coral binary, argv[2] = the data dir. Every test starts its own broker on
127.0.0.1 on a free port (own config and persistence in a temp dir) and stops it by PID.
Nothing waits by sleeping: each step waits for a line on a process's output, with a deadline.
"""
import re
import subprocess
import sys
import threading
import time
import unittest
import urllib.error
import urllib.request

from mosquitto_support import DEADLINE, Broker, free_port, wait_until

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"


class Coral:
    """A `coral platform …` process (or another coral command's); stdout lines are collected by a
    reader thread."""

    def __init__(self, *args, command="platform", binary=CORAL):
        self.proc = subprocess.Popen([binary, command, *args], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.lines = []
        self.cv = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            with self.cv:
                self.lines.append(line.rstrip("\n"))
                self.cv.notify_all()

    def expect(self, pattern, timeout=DEADLINE, start=0):
        """Waits for a line matching `pattern`; returns its match."""
        regex = re.compile(pattern)
        end = time.monotonic() + timeout
        with self.cv:
            while True:
                for line in self.lines[start:]:
                    m = regex.search(line)
                    if m:
                        return m
                left = end - time.monotonic()
                if left <= 0 or (self.proc.poll() is not None and not self.cv.wait(0.2)):
                    if left <= 0 or self.proc.poll() is not None:
                        err = self.proc.stderr.read() if self.proc.poll() is not None else ""
                        raise AssertionError(f"no line matching {pattern!r}; output: "
                                             f"{self.lines} {err}")
                self.cv.wait(min(left, 0.5))

    def send(self, line):
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()

    def request(self, target, content, timeout=DEADLINE):
        with self.cv:
            start = len(self.lines)
            self.n = getattr(self, "n", 0) + 1
        self.send(f"request {target} {content}")
        return self.expect(rf"^result {self.n} (\S+) ?(.*)$", timeout, start)

    def agents(self):
        with self.cv:
            start = len(self.lines)
        self.send("agents")
        return self.expect(r"^agents", start=start).string

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait(timeout=20)

    def quit(self):
        if self.proc.poll() is None:
            try:
                self.send("quit")
            except BrokenPipeError:
                pass
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


class PlatformCliTest(unittest.TestCase):
    def setUp(self):
        self.procs = []
        self.broker = None

    def tearDown(self):
        for p in self.procs:
            p.quit()
        if self.broker:
            self.broker.close()

    def coral(self, *args):
        p = Coral(*args)
        self.procs.append(p)
        return p

    def three_processes(self, broker):
        main = self.coral("main", "--mqtt", broker.url, "--name", "P")
        main.expect(r"^ready platform P container Main-Container")
        c1 = self.coral("join", "--mqtt", broker.url, "--platform", "P", "--container", "c1",
                        "--agent", "echo1")
        c1.expect(r"^ready platform P container c1")
        main.expect(r"container c1 joined: echo1@P")
        c2 = self.coral("join", "--mqtt", broker.url, "--platform", "P", "--container", "c2",
                        "--agent", "echo2")
        c2.expect(r"^ready platform P container c2")
        main.expect(r"container c2 joined: .*echo2@P")
        return main, c1, c2

    def test_an_acc_beyond_loopback_says_it_is_unauthenticated(self):
        port = free_port()
        p = Coral("main", "--http", f"0.0.0.0:{port}")
        self.procs.append(p)
        p.expect(r"^ready platform coral")
        p.quit()
        err = p.proc.stderr.read()
        self.assertIn(f"the ACC at http://0.0.0.0:{port}/acc is plain HTTP and unauthenticated", err)
        q = Coral("main", "--http", f"127.0.0.1:{free_port()}")
        self.procs.append(q)
        q.expect(r"^ready platform coral")
        q.quit()
        self.assertNotIn("unauthenticated", q.proc.stderr.read())

    def test_request_protocol_across_three_processes(self):
        self.broker = Broker()
        main, c1, c2 = self.three_processes(self.broker)
        m = c2.request("echo1", "hello from c2")
        self.assertEqual(m.groups(), ("inform", "hello from c2"))
        m = c1.request("echo2@P", "and back")
        self.assertEqual(m.groups(), ("inform", "and back"))
        self.assertEqual(c1.request("ping", "ping").groups(), ("inform", "pong"))
        self.assertEqual(c1.request("ping", "hello").groups()[0], "refuse")
        self.assertEqual(main.request("echo2", "from main").groups(), ("inform", "from main"))
        self.assertEqual(c2.request("nobody", "x").groups()[0], "failure")
        listing = main.agents()
        self.assertIn("echo1@P:c1", listing)
        self.assertIn("echo2@P:c2", listing)
        self.assertIn("ping@P:Main-Container", listing)

    def test_killed_container_is_deregistered(self):
        self.broker = Broker()
        main, c1, c2 = self.three_processes(self.broker)
        self.assertEqual(c2.request("echo1", "alive?").groups(), ("inform", "alive?"))
        c1.kill()
        main.expect(r"container c1 left: deregistered .*echo1@P")
        self.assertNotIn("echo1@P", main.agents())
        act = c2.request("echo1", "anyone?").group(1)
        self.assertIn(act, ("failure", "timeout"))
        self.assertEqual(c2.request("echo2", "still here").groups(), ("inform", "still here"))

    def test_broker_restart_loses_no_message(self):
        self.broker = Broker()
        main, c1, c2 = self.three_processes(self.broker)
        self.assertEqual(c2.request("echo1", "before").groups(), ("inform", "before"))
        self.broker.stop()
        c2.expect(r"connection to the broker lost")
        start = len(c2.lines)
        c2.n += 1
        number = c2.n
        c2.send("request echo1 during-the-outage")
        self.broker.start()
        m = c2.expect(rf"^result {number} (\S+) ?(.*)$", start=start)
        self.assertEqual(m.groups(), ("inform", "during-the-outage"))
        self.assertEqual(c1.request("echo2", "after").groups(), ("inform", "after"))

    def test_ams_kill_reaches_another_process(self):
        self.broker = Broker()
        main, c1, c2 = self.three_processes(self.broker)
        kill = ("((action (agent-identifier :name ams@P) (kill-agent :agent "
                "(agent-identifier :name echo1@P))))")
        self.assertEqual(c2.request("ams", kill).group(1), "inform")
        c1.expect(r"the AMS ordered kill-agent for echo1@P")
        main.expect(r"container c1 no longer hosts echo1@P: deregistered")
        self.assertNotIn("echo1@P", main.agents())
        self.assertNotIn("echo1@P", c1.agents())
        self.assertIn(c2.request("echo1", "anyone?").group(1), ("failure", "timeout"))
        self.assertEqual(c2.request("ping", "ping").groups(), ("inform", "pong"))

    def test_tls_broker_with_ca_file(self):
        self.broker = Broker(tls=True)
        main = self.coral("main", "--mqtt", self.broker.url, "--name", "P", "--ca-file",
                          self.broker.ca_file)
        main.expect(r"^ready platform P container Main-Container")
        c1 = self.coral("join", "--mqtt", self.broker.url, "--platform", "P", "--container",
                        "c1", "--agent", "echo1", "--ca-file", self.broker.ca_file)
        c1.expect(r"^ready platform P container c1")
        self.assertEqual(c1.request("ping", "ping").groups(), ("inform", "pong"))
        self.assertEqual(main.request("echo1", "over tls").groups(), ("inform", "over tls"))
        # Without the CA the broker's certificate is not trusted: a clear refusal, exit 1.
        untrusted = subprocess.run([CORAL, "platform", "join", "--mqtt", self.broker.url,
                                    "--platform", "P", "--container", "c2"],
                                   capture_output=True, text=True, timeout=60)
        self.assertEqual(untrusted.returncode, 1, untrusted.stderr)
        self.assertIn("refused container c2", untrusted.stderr)
        self.assertIn("certificate verify failed", untrusted.stderr)

    def test_unauthenticated_container_is_refused(self):
        self.broker = Broker(users={"main": "m-pass", "c1": "c1-pass"})
        main = self.coral("main", "--mqtt", self.broker.url, "--name", "P", "--user", "main",
                          "--password", "m-pass")
        main.expect(r"^ready")
        bad = subprocess.run([CORAL, "platform", "join", "--mqtt", self.broker.url, "--platform",
                              "P", "--container", "c1", "--user", "c1", "--password", "wrong"],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(bad.returncode, 1, bad.stderr)
        self.assertIn("refused container c1", bad.stderr)
        anon = subprocess.run([CORAL, "platform", "join", "--mqtt", self.broker.url,
                               "--platform", "P", "--container", "c1"],
                              capture_output=True, text=True, timeout=60)
        self.assertEqual(anon.returncode, 1, anon.stderr)
        good = self.coral("join", "--mqtt", self.broker.url, "--platform", "P", "--container",
                          "c1", "--user", "c1", "--password", "c1-pass", "--agent", "e")
        good.expect(r"^ready")
        self.assertEqual(good.request("ping", "ping").groups(), ("inform", "pong"))

    def test_http_between_two_platforms_and_malformed_bodies(self):
        pa, pb = free_port(), free_port()
        a = self.coral("main", "--name", "A", "--http", f"127.0.0.1:{pa}")
        a.expect(r"^ready platform A")
        b = self.coral("main", "--name", "B", "--http", f"127.0.0.1:{pb}", "--agent", "echo")
        b.expect(r"^ready platform B .*http http://127.0.0.1:%d/acc" % pb)
        target = f"ping@B,http://127.0.0.1:{pb}/acc"
        self.assertEqual(a.request(target, "ping").groups(), ("inform", "pong"))
        self.assertEqual(a.request(f"echo@B,http://127.0.0.1:{pb}/acc", "over http").groups(),
                         ("inform", "over http"))
        for content_type, body, status in [
                ("text/plain", b"hello", 415),
                ('multipart/mixed ; boundary="q"', b"garbage", 400),
                ('multipart/mixed ; boundary="q"', b"--q\r\n\r\n<envelope>\r\n--q--\r\n", 400),
                ('multipart/mixed', b"--q\r\n", 415)]:
            req = urllib.request.Request(f"http://127.0.0.1:{pb}/acc", data=body,
                                         headers={"Content-Type": content_type})
            with self.assertRaises(urllib.error.HTTPError) as e:
                urllib.request.urlopen(req, timeout=10)
            self.assertEqual(e.exception.code, status)
        self.assertEqual(a.request(target, "ping").groups(), ("inform", "pong"))

    def test_wrong_arguments_exit_2(self):
        for args in (["main", "--http", "nope"], ["main", "--mqtt", "http://x"],
                     ["join", "--mqtt", "tcp://127.0.0.1:1", "--platform", "P"],
                     ["join", "--mqtt", "tcp://127.0.0.1:1", "--platform", "P", "--container",
                      "a/b"],
                     ["main", "--agent", "x:unknown-type"]):
            r = subprocess.run([CORAL, "platform", *args], capture_output=True, text=True,
                               timeout=60)
            self.assertEqual(r.returncode, 2, f"{args}: {r.stderr}")
            self.assertIn("error", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
