"""The robot's process built for a Raspberry Pi (issue 26; `make test-arm64`, after `make
robot-arm64`): BUILD_ARM64/coral-robot is an aarch64 executable that needs no OpenCV, Qt, GDAL or
cairo and runs under qemu-aarch64-static (called directly: no binfmt handler is needed); its
Debian package coral-robot_VERSION_arm64.deb names its arm64 dependencies and installs into a
scratch root; and missions succeed in which every robot process is that binary under qemu, joined
to this machine's x86-64 main container over a real Mosquitto: the thesis' two robots with its
MAAC policies, and four robots with the shared goal-assigned policy.

Usage: python3 apps/robot_arm64_test.py BUILD/coral BUILD_ARM64"""
import os
import re
import sys
import tempfile
import unittest

from cli_support import dpkg_install, sh
from mosquitto_support import Broker

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
ARM64 = sys.argv[2] if len(sys.argv) > 2 else "build-arm64"
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
ROBOT = os.path.join(os.path.abspath(ARM64), "coral-robot")
QEMU = "qemu-aarch64-static"


class Arm64Robot(unittest.TestCase):
    def test_the_binary_is_aarch64_lean_and_runs_under_qemu(self):
        self.assertIn("AArch64", sh("readelf", "-h", ROBOT).stdout)
        needed = re.findall(r"\(NEEDED\).*\[(.*)\]", sh("readelf", "-d", ROBOT).stdout)
        self.assertIn("libpaho-mqttpp3.so.1", needed)
        self.assertEqual([n for n in needed if re.search(r"opencv|libqt|gdal|cairo", n, re.I)], [], needed)
        r = sh(QEMU, ROBOT, "--version")
        self.assertEqual((r.returncode, r.stdout.strip()), (0, "coral 0.1.0"), r.stderr)
        r = sh(QEMU, ROBOT, "robot", "--help")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("--mqtt", r.stdout)
        r = sh(QEMU, ROBOT, "robot", "--mqtt", "tcp://127.0.0.1:1", "--robot", "two")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--robot", r.stderr)

    def test_the_package_installs_into_a_scratch_root(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = sh(os.path.join(ROOT, "scripts", "robot-package"), ARM64, tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            deb = r.stdout.strip()
            self.assertRegex(os.path.basename(deb), r"^coral-robot_\d+\.\d+\.\d+_arm64\.deb$")
            info = sh("dpkg-deb", "--field", deb, "Architecture", "Depends").stdout
            self.assertIn("Architecture: arm64", info)
            self.assertIn("libpaho-mqttpp3-1", info)
            self.assertIsNone(re.search(r"opencv|libqt|gdal|cairo", info, re.I), info)
            root = os.path.join(tmp, "root")
            # The scratch root is this machine's architecture; a Pi's dpkg needs no force.
            r = dpkg_install(deb, root, "architecture")
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            for f in ("usr/bin/coral-robot", "etc/coral/robot.conf", "lib/systemd/system/coral-robot.service"):
                self.assertTrue(os.path.isfile(os.path.join(root, f)), f)
            r = sh(QEMU, os.path.join(root, "usr/bin/coral-robot"), "--version")
            self.assertEqual(r.stdout.strip(), "coral 0.1.0", r.stderr)

    def test_missions_whose_robot_processes_are_arm64(self):
        broker = Broker()
        try:
            for extra, robots in (([], 2), (["--robots", "4"], 4)):
                with tempfile.TemporaryDirectory() as out:
                    r = sh(CORAL, "demo", "--mqtt", broker.url, "--speed", "2", "--seed", "0", "--out", out,
                           "--robot-command", f"{QEMU} {ROBOT}", *extra)
                    self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-2000:])
                    self.assertIn(f"(started by {QEMU} {ROBOT})", r.stdout)
                    self.assertIn("mission succeeded", r.stdout)
                    for k in range(robots):
                        self.assertIn(f"mqtt   container robot{k} joined: robot{k}@coral", r.stdout)
                    actions = int(re.search(r"(\d+) actions", r.stdout).group(1))
                    self.assertGreater(actions, 20)  # counted by the arm64 processes, reported as they left
        finally:
            broker.close()


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
