"""CLI test of the three executables (issue 26, apps/main.cc): coral links no OpenCV, Qt or GDAL;
coral-robot, the robot's own process, links none of them nor cairo (read from each binary's
NEEDED entries); coral runs the camera commands and `demo --camera vision` in coral-vision and
`robot` in coral-robot, and names the executable when it is not beside it."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
HERE = os.path.dirname(os.path.abspath(CORAL))
HEAVY = re.compile(r"lib(opencv|Qt|gdal|hdf5|gst|avcodec)", re.IGNORECASE)


def needed(binary):
    out = subprocess.run(["readelf", "-d", binary], capture_output=True, text=True, check=True).stdout
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)


def run(binary, *args):
    return subprocess.run([binary, *args], capture_output=True, text=True, timeout=120)


class ExecutablesTest(unittest.TestCase):
    def test_what_each_executable_links(self):
        robot = needed(os.path.join(HERE, "coral-robot"))
        self.assertIn("libpaho-mqttpp3.so.1", robot)  # the platform's MQTT link
        self.assertEqual([lib for lib in robot if HEAVY.search(lib) or "cairo" in lib], [], robot)
        coral = needed(CORAL)
        self.assertEqual([lib for lib in coral if HEAVY.search(lib)], [], coral)
        vision = needed(os.path.join(HERE, "coral-vision"))
        self.assertTrue(any("opencv_videoio" in lib for lib in vision), vision)

    def test_commands_of_the_other_executables_run_from_coral(self):
        r = run(CORAL, "--help")
        self.assertEqual(r.returncode, 0)
        for command in ("camera", "robot", "demo", "acl"):
            self.assertRegex(r.stdout, rf"\n  {command} ")
        r = run(CORAL, "camera", "track", "--help")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("--video", r.stdout)
        r = run(CORAL, "--log-level", "warn", "robot", "--help")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("--policy-shared", r.stdout)
        r = run(CORAL, "robot", "--robot", "0")  # coral-robot's own argument errors, exit 2
        self.assertEqual(r.returncode, 2)
        self.assertIn("give --mqtt (join a coral platform) or --jade-df", r.stderr)

    def test_a_missing_executable_is_named(self):
        with tempfile.TemporaryDirectory() as folder:
            alone = os.path.join(folder, "coral")
            shutil.copy(CORAL, alone)
            for args, executable in ((("camera", "track", "--help"), "coral-vision"),
                                     (("demo", "--camera", "vision", "--speed", "0"), "coral-vision"),
                                     (("robot", "--help"), "coral-robot")):
                r = run(alone, *args)
                self.assertEqual(r.returncode, 1, args)
                self.assertIn(os.path.join(folder, executable), r.stderr)
                self.assertIn("No such file or directory", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
