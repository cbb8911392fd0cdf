#!/usr/bin/env python3
"""End-to-end tests of `coral acl ...`: runs the built binary. argv: CORAL_BINARY DATA_DIR."""
import json
import os
import subprocess
import sys
import unittest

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
