#!/usr/bin/env python3
"""End-to-end tests of `coral sphero encode|decode`. argv: CORAL_BINARY DATA_DIR."""
import json
import os
import re
import subprocess
import sys
import unittest

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
DATA = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


def coral(*args):
    return subprocess.run([CORAL, *args], capture_output=True, text=True, timeout=60)


def words_for_call(call):
    """The `coral sphero encode` words of one SDK call of the golden file."""
    name, inner = re.match(r"^(\w+)\((.*)\)$", call).groups()
    args = [str(int(a.strip(), 0)) for a in inner.split(",") if a.strip() and not a.strip().startswith("'")]
    table = {"ping": ["ping"], "version": ["version"], "roll": ["roll", *args], "stop": ["stop"],
             "setHeading": ["heading", *args], "setBackLed": ["backled", *args],
             "getPowerState": ["power-state"], "sleep": ["sleep", *args]}
    if name == "color":
        assert inner == "'red'", call
        return ["rgb", "255", "0", "0", "0"]  # flag 0 must go out as 1, as the SDK sends it
    return table[name]


class Encode(unittest.TestCase):
    def test_every_golden_packet(self):
        golden = json.load(open(os.path.join(DATA, "sphero_golden.json")))
        for v in golden["vectors"]:
            with self.subTest(call=v["call"]):
                proc = coral("sphero", "encode", *words_for_call(v["call"]), "--seq", str(v["seq"]))
                self.assertEqual(proc.returncode, 0, proc.stderr)
                self.assertEqual(proc.stdout.strip(), v["packet"])

    def test_defaults_and_options(self):
        self.assertEqual(coral("sphero", "encode", "ping").stdout.strip(), "FF FF 00 01 00 01 FD")
        self.assertEqual(coral("sphero", "encode", "ping", "--sop2", "FE").stdout.strip(), "FF FE 00 01 00 01 FD")
        self.assertEqual(coral("sphero", "encode", "version", "--seq", "1").stdout.strip(), "FF FF 00 02 01 01 FB")
        self.assertEqual(coral("sphero", "encode", "raw", "02", "30", "14", "00", "5A", "01").stdout.strip(),
                         coral("sphero", "encode", "roll", "20", "90").stdout.strip())
        out = json.loads(coral("sphero", "encode", "raw-motors", "1", "200", "2", "200", "--json").stdout)
        self.assertEqual((out["did"], out["cid"], out["data"]), (2, 0x33, "01 C8 02 C8"))
        self.assertEqual(coral("sphero", "encode", "stabilization", "0").stdout.split()[2:7], ["02", "02", "00", "02", "00"])
        self.assertEqual(coral("sphero", "encode", "rotation-rate", "200").stdout.split()[6], "C8")
        self.assertEqual(coral("sphero", "encode", "inactivity-timeout", "600").stdout.split()[6:8], ["02", "58"])

    def test_wrong_arguments_exit_2(self):
        for args in (["roll", "20"], ["roll", "256", "0"], ["heading", "360"], ["fly"], ["rgb", "1", "2", "x"],
                     ["ping", "--sop2", "12"], ["ping", "--seq", "256"], ["raw", "02"]):
            with self.subTest(args=args):
                proc = coral("sphero", "encode", *args)
                self.assertEqual(proc.returncode, 2, proc.stdout)
                self.assertIn("error", proc.stderr)


class Decode(unittest.TestCase):
    def test_golden_responses(self):
        text = coral("sphero", "decode", "FF FF 00 05 01 F9", "FF FE 01 00 02 02 FA").stdout.splitlines()
        self.assertEqual(text[0], "response seq 5: OK (0x00), no data")
        self.assertIn("power notification", text[1])
        out = [json.loads(line) for line in coral("sphero", "decode", "--json", "FFFF000501F9FFFE01000202FA").stdout.splitlines()]
        self.assertEqual(out[0], {"kind": "response", "seq": 5, "mrsp": 0, "code": "OK", "data": ""})
        self.assertEqual(out[1]["payload"], {"state": "OK"})

    def test_power_state_payload(self):
        data = [1, 2, 0x01, 0xA4, 0, 5, 0, 60]  # 4.20 V
        body = [0, 9, len(data) + 1] + data
        packet = [0xFF, 0xFF] + body + [~sum(body) & 0xFF]
        hexed = " ".join(f"{b:02X}" for b in packet)
        out = json.loads(coral("sphero", "decode", "--json", "--as", "power-state", hexed).stdout)
        self.assertEqual(out["payload"]["battery_volts"], 4.2)
        self.assertEqual(out["payload"]["state"], "OK")

    def test_malformed_exit_1_with_reason(self):
        cases = {"FF FF 00 05 01 F8": "checksum", "FF FF 00 05 03 F9": "DLEN", "FF FF 00": "too short",
                 "12 FF 00 05 01 F9": "SOP1", "FF 77 00 05 01 F9": "SOP2", "FF FF 0G": "hex",
                 "FF FF 00 05 01 F9 FF": "too short"}
        for hexed, reason in cases.items():
            with self.subTest(hexed=hexed):
                proc = coral("sphero", "decode", hexed)
                self.assertEqual(proc.returncode, 1, proc.stdout)
                self.assertIn(reason, proc.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
