#!/usr/bin/env python3
"""End-to-end tests of `coral acl ...`: runs the built binary. argv: CORAL_BINARY DATA_DIR."""
import json
import os
import socket
import subprocess
import sys
import unittest

from jade_like import JadeLikePlatform

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
DATA = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


def coral(args, stdin=b""):
    return subprocess.run([CORAL, *args], input=stdin, capture_output=True, timeout=120)


def jade_acl():
    with open(os.path.join(DATA, "jade_http_mtp_inform.txt"), "rb") as f:
        capture = f.read()
    start = capture.index(b"Content-Type: application/text\n\n") + len(b"Content-Type: application/text\n\n")
    end = capture.index(b"\n--f3aae424c3aa4d0e414db3b1276d5cc--", start)
    return capture[start:end]


class AclParse(unittest.TestCase):
    def test_normalizes_the_jade_capture(self):
        proc = coral(["acl", "parse"], jade_acl())
        self.assertEqual(proc.returncode, 0, proc.stderr)
        out = proc.stdout.decode()
        self.assertTrue(out.startswith("(inform :sender (agent-identifier :name ping0@TestPlatform"), out)
        self.assertIn(':content "pong"', out)
        # Normalized output parses to itself.
        again = coral(["acl", "parse"], proc.stdout)
        self.assertEqual(again.stdout, proc.stdout)

    def test_several_messages_as_json(self):
        proc = coral(["acl", "parse", "--json"], b'(AGREE :conversation-id c1)\n(inform :content #3"a\\")\n')
        self.assertEqual(proc.returncode, 0, proc.stderr)
        lines = [json.loads(line) for line in proc.stdout.decode().splitlines()]
        self.assertEqual(len(lines), 2)
        self.assertEqual(lines[0], {"performative": "agree", "conversation_id": "c1"})
        self.assertEqual(lines[1]["content"], 'a\\"')

    def test_malformed_input_names_the_byte_offset(self):
        proc = coral(["acl", "parse"], b"(inform)\n(inform :content #10\"abc)")
        self.assertEqual(proc.returncode, 1)
        self.assertEqual(proc.stdout.decode(), "(inform)\n")
        err = proc.stderr.decode()
        self.assertIn("message 2", err)
        self.assertIn("byte offset 26", err)
        self.assertIn("declares 10 bytes", err)

    def test_hostile_inputs_fail_cleanly(self):
        cases = [b"(" * 100000, b"(inform :content \"\xff\")", b"\x00", b")", b"(inform :content \"abc"]
        for data in cases:
            proc = coral(["acl", "parse"], data)
            self.assertEqual(proc.returncode, 1, data[:20])
            self.assertIn(b"byte offset", proc.stderr)

    def test_empty_input_and_bad_arguments(self):
        self.assertEqual(coral(["acl", "parse"], b"  \n").returncode, 1)
        self.assertEqual(coral(["acl", "parse", "--bogus"]).returncode, 2)
        self.assertEqual(coral(["acl"]).returncode, 2)


class AclSend(unittest.TestCase):
    """`coral acl send` against a platform that speaks exactly as JADE does, and against coral."""

    def setUp(self):
        self.jade = JadeLikePlatform("jadeplat")

    def tearDown(self):
        self.jade.close()

    def test_ping_gets_pong(self):
        proc = coral(["acl", "send", "--to", f"ping@jadeplat,{self.jade.url}", "--content", "ping",
                      "--protocol", "fipa-request", "--json"])
        self.assertEqual(proc.returncode, 0, proc.stderr)
        reply = json.loads(proc.stdout)
        self.assertEqual(reply["performative"], "inform")
        self.assertEqual(reply["content"], "pong")
        self.assertEqual(reply["sender"]["name"], "ping@jadeplat")
        # JADE's client sent the absolute form and got a 200 it could read.
        self.assertEqual(self.jade.replies_answered, ["HTTP/1.1 200 OK"])
        sent = self.jade.received[0]
        self.assertRegex(sent, r"^\(request ")
        self.assertRegex(sent, r":addresses \(sequence http://127\.0\.0\.1:\d+/acc\)")
        self.assertIn(":protocol fipa-request", sent)

    def test_df_search_gets_the_result_as_text(self):
        proc = coral(["acl", "send", "--to", f"df@jadeplat,{self.jade.url}", "--language", "fipa-sl0",
                      "--ontology", "FIPA-Agent-Management", "--protocol", "fipa-request", "--content",
                      "((action (agent-identifier :name df@jadeplat) (search (df-agent-description) "
                      "(search-constraints :max-results -1))))"])
        self.assertEqual(proc.returncode, 0, proc.stderr)
        self.assertTrue(proc.stdout.decode().startswith("(inform :sender (agent-identifier :name df@jadeplat"))
        self.assertIn(b"service-description :name ping@jadeplat :type PingAgent", proc.stdout)
        sent = self.jade.received[0]
        self.assertIn(":language fipa-sl0", sent)
        self.assertIn(":ontology FIPA-Agent-Management", sent)

    def test_no_reply_and_unreachable_exit_1_naming_why(self):
        proc = coral(["acl", "send", "--to", f"nobody@jadeplat,{self.jade.url}", "--timeout", "0.5"])
        self.assertEqual(proc.returncode, 1)
        self.assertIn(b"no reply from nobody@jadeplat within 0.5 s", proc.stderr)
        self.jade.close()
        dead = self.jade.url
        # Held bound but not listening, so nothing else (our own ACC) can be given the port.
        held = socket.socket()
        held.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # past TIME_WAIT, not a listener
        held.bind(("127.0.0.1", int(dead.rsplit(":", 1)[1].split("/")[0])))
        self.addCleanup(held.close)
        proc = coral(["acl", "send", "--to", f"ping@jadeplat,{dead}", "--content", "ping"])
        self.assertEqual(proc.returncode, 1)
        self.assertIn(b"(failure ", proc.stdout)
        self.assertIn(b"Connection refused", proc.stderr)

    def test_bad_arguments_exit_2(self):
        for args in (["--to", "ping"], ["--to", "ping@jadeplat"], ["--to", "ping@j,ftp://x"],
                     ["--to", f"ping@jadeplat,{self.jade.url}", "--performative", "shout"],
                     ["--to", f"ping@jadeplat,{self.jade.url}", "--timeout", "0"],
                     ["--to", f"ping@jadeplat,{self.jade.url}", "--http", "nope"], []):
            proc = coral(["acl", "send", *args])
            self.assertEqual(proc.returncode, 2, (args, proc.stderr))
            self.assertIn(b"error", proc.stderr)


class AclBench(unittest.TestCase):
    def test_bench_reports_throughput(self):
        proc = coral(["acl", "bench", "--seconds", "0.05", "--json"])
        self.assertEqual(proc.returncode, 0, proc.stderr)
        out = json.loads(proc.stdout)
        self.assertGreater(out["parses_per_second"], 1000)
        self.assertGreater(out["serializations_per_second"], 1000)
        self.assertEqual(coral(["acl", "bench", "--seconds", "0"]).returncode, 2)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
