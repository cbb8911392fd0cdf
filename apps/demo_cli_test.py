"""CLI test of `coral demo`: the whole mission in virtual time (speed 0), with MAAC trained by the
command and with loaded policy files; bad options and bad policy files give clear errors."""
import os
import re
import socket
import struct
import subprocess
import sys
import tempfile
import time
import unittest

from cli_support import children
from mosquitto_support import Broker, free_port

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
DATA = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")


def run(*args):
    return subprocess.run([CORAL, *args], capture_output=True, text=True, timeout=600)


class DemoTest(unittest.TestCase):
    def test_trained_mission_succeeds_in_virtual_time(self):
        with tempfile.TemporaryDirectory() as out:
            r = run("demo", "--speed", "0", "--seed", "0", "--out", out)
            self.assertEqual(r.returncode, 0, r.stdout[-2000:] + r.stderr)
            self.assertIn("mission succeeded", r.stdout)
            for text in ("broker -> robot0  request", "robot1 -> broker  agree", "robot0  WAIT", "robot1  TO_STATION",
                         "-> df  request", "0 contacts"):
                self.assertIn(text, r.stdout)
            self.assertGreater(os.path.getsize(os.path.join(out, "mission.png")), 5000)

    def test_teams_the_maac_policies_cannot_keep_apart_drive_the_shared_policy(self):
        """Issue 34: from 3 robots on the thesis' mission drives the shared goal-assigned policy
        behind the shield by default, with the thesis' conversation and state machine; MAAC is
        refused from 5 robots on, naming the option that works."""
        with tempfile.TemporaryDirectory() as out:
            r = run("demo", "--robots", "8", "--speed", "0", "--seed", "1", "--out", out)
            self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr)
            self.assertIn("8 robots, shared goal-assigned policy behind the shield", r.stdout)
            self.assertIn("mission succeeded", r.stdout)
            for text in ("broker -> robot7  request", "robot7 -> broker  agree", "robot7 -> broker  inform",
                         "robot3  WAIT", "robot5  INFORM", "robot6  TO_STATION", " 0 contacts"):
                self.assertIn(text, r.stdout)
            self.assertNotIn("MAAC", r.stdout)  # nothing trained
            r = run("demo", "--robots", "6", "--policy", "maac", "--speed", "0", "--out", out)
            self.assertEqual(r.returncode, 2)
            self.assertIn("keep at most 4 robots apart, not 6: give --policy shared", r.stderr)

    def test_eight_robot_processes_over_mqtt_with_the_shared_policy(self):
        broker = Broker()
        try:
            with tempfile.TemporaryDirectory() as out:
                r = run("demo", "--robots", "8", "--mqtt", broker.url, "--speed", "4", "--seed", "0", "--out", out)
                self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-2000:])
                self.assertIn("mission succeeded", r.stdout)
                for text in ("mqtt   container robot7 joined: robot7@coral", "robot7 -> broker  inform",
                             "robot0  TO_STATION", " 0 contacts"):
                    self.assertIn(text, r.stdout)
                actions = int(re.search(r"(\d+) actions", r.stdout).group(1))
                self.assertGreater(actions, 8 * 10)  # counted by the robot processes
        finally:
            broker.close()

    def test_camera_key_signs_and_verifies_every_frame(self):
        """Issue 19: with --camera-key the simulated camera signs its frames and the robots take
        only frames that verify; a key file that is too short is named."""
        with tempfile.TemporaryDirectory() as out:
            for task in ("landmarks", "stations"):
                r = run("arena", "import-table", os.path.join(DATA, "table5_1.csv"), "--task", task,
                        "--out", os.path.join(out, task + ".json"))
                self.assertEqual(r.returncode, 0, r.stderr)
            key = os.path.join(out, "camera.key")
            with open(key, "w") as f:
                f.write("a shared key for the camera and robots\n")
            r = run("demo", "--speed", "0", "--seed", "1", "--quiet", "--out", out, "--camera-key", key,
                    "--policy-landmarks", os.path.join(out, "landmarks.json"),
                    "--policy-stations", os.path.join(out, "stations.json"))
            self.assertEqual(r.returncode, 0, r.stdout[-2000:] + r.stderr)
            self.assertIn("mission succeeded", r.stdout)
            self.assertIn("0 malformed and 0 inauthentic datagrams", r.stdout)
            with open(key, "w") as f:
                f.write("short\n")
            r = run("demo", "--speed", "0", "--quiet", "--out", out, "--camera-key", key,
                    "--policy-landmarks", os.path.join(out, "landmarks.json"),
                    "--policy-stations", os.path.join(out, "stations.json"))
            self.assertEqual(r.returncode, 1, r.stdout[-2000:] + r.stderr)
            self.assertIn("camera.key", r.stderr)
            self.assertIn("too short", r.stderr)

    def test_loaded_table_policies_with_camera_noise(self):
        with tempfile.TemporaryDirectory() as out:
            for task in ("landmarks", "stations"):
                r = run("arena", "import-table", os.path.join(DATA, "table5_1.csv"), "--task", task,
                        "--out", os.path.join(out, task + ".json"))
                self.assertEqual(r.returncode, 0, r.stderr)
            r = run("demo", "--speed", "0", "--noise", "low", "--seed", "3", "--quiet", "--out", out,
                    "--policy-landmarks", os.path.join(out, "landmarks.json"),
                    "--policy-stations", os.path.join(out, "stations.json"))
            self.assertEqual(r.returncode, 0, r.stdout[-2000:] + r.stderr)
            self.assertIn("mission succeeded", r.stdout)
            self.assertNotIn("broker -> robot0", r.stdout)  # --quiet: no timeline

    def test_bad_input(self):
        with tempfile.TemporaryDirectory() as out:
            bad = os.path.join(out, "bad.json")
            with open(bad, "w") as f:
                f.write("{not json")
            r = run("demo", "--speed", "0", "--policy-landmarks", bad, "--policy-stations", bad, "--out", out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("bad.json", r.stderr)
            # coral robot (what demo --mqtt starts per robot): the same clear errors.
            r = run("robot", "--mqtt", "tcp://127.0.0.1:1", "--robot", "0", "--policy-landmarks", bad,
                    "--policy-stations", bad, "--sphero-udp", "127.0.0.1:9")
            self.assertEqual(r.returncode, 1)
            self.assertIn("bad.json", r.stderr)
            r = run("robot", "--mqtt", "tcp://127.0.0.1:1", "--robot", "0", "--policy-landmarks", bad,
                    "--policy-stations", bad)
            self.assertEqual(r.returncode, 2)
            self.assertIn("--sphero-udp", r.stderr)
        r = run("demo", "--noise", "loud")
        self.assertEqual(r.returncode, 2)
        r = run("demo", "--mqtt", "tcp://127.0.0.1:1883", "--speed", "0")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--speed > 0", r.stderr)

    def test_robot_containers_in_their_own_processes_over_mqtt(self):
        broker = Broker()
        try:
            with tempfile.TemporaryDirectory() as out:
                # The robot processes' program named (--robot-command), as for the arm64 build.
                robot = os.path.join(os.path.dirname(os.path.abspath(CORAL)), "coral-robot")
                r = run("demo", "--mqtt", broker.url, "--speed", "2", "--seed", "0", "--out", out,
                        "--robot-command", robot)
                self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-2000:])
                self.assertIn("mission succeeded", r.stdout)
                for text in ("robot containers in their own processes", "mqtt   container robot0 joined: robot0@coral",
                             "mqtt   container robot1 joined: robot1@coral", "robot0 -> df  request",
                             "broker -> robot1  request", "robot0 -> broker  agree", "robot1 -> broker  inform",
                             "robot0  WAIT", "robot1  TO_STATION", "0 contacts"):
                    self.assertIn(text, r.stdout)
                actions = int(re.search(r"(\d+) actions", r.stdout).group(1))
                self.assertGreater(actions, 20)  # counted by the robot processes, reported when they left
                self.assertGreater(os.path.getsize(os.path.join(out, "mission.png")), 5000)
                # A program that cannot be run: said, and the mission ends with exit 1.
                r = run("demo", "--mqtt", broker.url, "--speed", "4", "--out", out, "--robot-command",
                        "/no/such/robot --flag", "--episodes", "10")
                self.assertEqual(r.returncode, 1, r.stdout[-2000:])
                self.assertIn("cannot run /no/such/robot", r.stderr)
        finally:
            broker.close()
        r = run("demo", "--robot-command", "coral-robot")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--mqtt", r.stderr)
        # A broker that is not there: a clear error, exit 1.
        with tempfile.TemporaryDirectory() as out:
            r = run("demo", "--mqtt", f"tcp://127.0.0.1:{free_port()}", "--speed", "4", "--episodes", "10",
                    "--out", out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("MQTT broker", r.stderr)

    def test_spoofed_camera_frames_are_ignored_and_counted_by_the_robot_processes(self):
        """Issue 19, over real UDP and MQTT: while `coral demo --mqtt --camera-key` runs, a host
        without the key sends the robot processes legacy frames and v1 frames with a made-up tag
        (every robot placed at a wall); the robots ignore them, the mission succeeds, and the
        processes report what they ignored."""
        broker = Broker()
        try:
            with tempfile.TemporaryDirectory() as out:
                key = os.path.join(out, "camera.key")
                with open(key, "w") as f:
                    f.write("a shared key for the camera and robots\n")
                demo = subprocess.Popen([CORAL, "demo", "--mqtt", broker.url, "--speed", "2", "--seed", "0",
                                         "--camera-key", key, "--quiet", "--out", out],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                ports, sent = set(), 0
                legacy = b"G:0001,0001 R:0400,0400"
                sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                seq = 1 << 30
                while demo.poll() is None:
                    ports |= camera_ports(demo.pid)
                    header = b"CRCM" + struct.pack(">BBHIq", 1, 1, 2, seq, time.monotonic_ns())
                    robots = b"".join(struct.pack(">HBBffff", i, 0, 0, 1.0, 1.0, 0.0, 1.0) for i in range(2))
                    forged = header + robots + os.urandom(32)
                    seq += 1
                    for port in ports:
                        for datagram in (legacy, forged):
                            sock.sendto(datagram, ("127.0.0.1", port))
                            sent += 1
                    time.sleep(0.02)  # the attacker's pace, not a synchronization
                stdout, stderr = demo.communicate(timeout=60)
                sock.close()
                self.assertEqual(demo.returncode, 0, stdout[-3000:] + stderr[-2000:])
                self.assertTrue(ports, "no robot process with a camera port was seen")
                self.assertGreater(sent, 20)
                self.assertIn("mission succeeded", stdout)
                self.assertIn("0 contacts", stdout)
                ignored = int(re.search(r"(\d+) inauthentic datagrams", stdout).group(1))
                self.assertGreater(ignored, 10, stdout[-2000:])
        finally:
            broker.close()


def camera_ports(parent):
    """The --camera-port of every `coral robot` child of `parent`, read from /proc."""
    return {int(args[args.index(b"--camera-port") + 1])
            for _, args in children(parent) if b"--camera-port" in args}


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
