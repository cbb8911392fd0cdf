"""CLI test of the robot's Debian package (issue 26): scripts/robot-package builds
coral-robot_VERSION_ARCH.deb from the build; it holds the robot's process, its configuration (a
conffile) and a systemd unit that `systemd-analyze verify` passes; it depends on the packages of
the libraries the binary needs, none of them OpenCV, Qt, GDAL or cairo; it installs into a scratch
root with dpkg; and the installed binary, started as the unit starts it (`robot --service` with
the options of robot.conf, here aimed at a real Mosquitto on 127.0.0.1), joins and leaves on
SIGTERM."""
import os
import re
import shlex
import signal
import subprocess
import sys
import tempfile
import threading
import unittest

from cli_support import dpkg_install, sh
from mosquitto_support import Broker, free_port

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
BUILD = os.path.dirname(os.path.abspath(CORAL))
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def first_line(proc, what, timeout=60):
    """The first line `proc` prints; a test failure with its stderr if it prints none within
    `timeout` or leaves (the process is killed first, so that its stderr ends)."""
    lines = []
    reader = threading.Thread(target=lambda: lines.append(proc.stdout.readline()), daemon=True)
    reader.start()
    reader.join(timeout)
    if lines and lines[0]:
        return lines[0]
    proc.kill()
    raise AssertionError(f"{what}: no line within {timeout} s: {proc.stderr.read()}")


class RobotPackageTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        r = sh(os.path.join(ROOT, "scripts", "robot-package"), BUILD, cls.tmp.name)
        assert r.returncode == 0, r.stderr
        cls.deb = r.stdout.strip()
        cls.root = os.path.join(cls.tmp.name, "root")
        r = dpkg_install(cls.deb, cls.root)
        assert r.returncode == 0, r.stdout + r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_package_names_what_it_needs(self):
        self.assertRegex(os.path.basename(self.deb), r"^coral-robot_\d+\.\d+\.\d+_amd64\.deb$")
        info = sh("dpkg-deb", "--field", self.deb, "Depends", "Architecture").stdout
        self.assertIn("Architecture: amd64", info)
        self.assertIn("libpaho-mqttpp3-1", info)
        self.assertIn("libssl3", info)
        self.assertIsNone(re.search(r"opencv|libqt|gdal|cairo", info, re.I), info)
        r = sh("dpkg", f"--root={self.root}", "--status", "coral-robot")
        self.assertIn("Status: install ok installed", r.stdout)
        self.assertIn("/etc/coral/robot.conf", r.stdout)  # Conffiles:

    def test_the_installed_files_and_the_unit(self):
        for f in ("usr/bin/coral-robot", "etc/coral/robot.conf", "lib/systemd/system/coral-robot.service",
                  "usr/share/coral/fleet_assigned.json"):
            self.assertTrue(os.path.isfile(os.path.join(self.root, f)), f)
        r = sh(os.path.join(self.root, "usr/bin/coral-robot"), "--version")
        self.assertEqual(r.stdout.strip(), "coral 0.1.0")
        # systemd-analyze verify checks the unit and that its binary and environment file exist:
        # the unit with its paths in the scratch root.
        with open(os.path.join(self.root, "lib/systemd/system/coral-robot.service")) as f:
            unit = f.read()
        self.assertIn("ExecStart=/usr/bin/coral-robot robot --service $CORAL_ROBOT_OPTIONS", unit)
        rooted = unit.replace("/usr/bin/", self.root + "/usr/bin/").replace("/etc/coral/", self.root + "/etc/coral/")
        path = os.path.join(self.tmp.name, "coral-robot.service")
        with open(path, "w") as f:
            f.write(rooted)
        r = sh("systemd-analyze", "verify", path)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        with open(path, "w") as f:
            f.write(rooted.replace(self.root + "/usr/bin/coral-robot", self.root + "/usr/bin/coral-robot-missing"))
        r = sh("systemd-analyze", "verify", path)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("coral-robot-missing", r.stderr)

    def test_the_service_joins_and_leaves_on_sigterm(self):
        with open(os.path.join(self.root, "etc/coral/robot.conf")) as f:
            options = re.search(r'^CORAL_ROBOT_OPTIONS="([^"]*)"', f.read(), re.M).group(1)
        broker = Broker()
        main = subprocess.Popen([CORAL, "platform", "main", "--mqtt", broker.url], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            line = first_line(main, "platform main")  # the main container is up
            self.assertTrue(line.startswith("ready platform coral"), line)
            args = shlex.split(options.replace("tcp://coral-main.local:1883", broker.url).replace(
                "/usr/share/coral/", self.root + "/usr/share/coral/")) + ["--camera-port", str(free_port())]
            robot = subprocess.Popen([os.path.join(self.root, "usr/bin/coral-robot"), "robot", "--service", *args],
                                     stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True)
            try:
                first = first_line(robot, "coral-robot")  # "ready" comes before any state line
                self.assertIn('"kind":"ready"', first)
                self.assertIsNone(robot.poll())  # stdin is /dev/null: a service stays
                robot.send_signal(signal.SIGTERM)
                out, err = robot.communicate(timeout=30)
                self.assertEqual(robot.returncode, 0, err)
                self.assertIn('"kind":"stats"', out)
            finally:
                if robot.poll() is None:
                    robot.kill()
                    robot.communicate()
        finally:
            main.kill()
            main.communicate()
            broker.close()


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
