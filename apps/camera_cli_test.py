"""CLI test of `coral camera render|track|calibrate` (issue 18): rendered footage tracked back to
its truth, datagrams on the wire (legacy, v1 signed with the camera key), a clean stop on SIGINT,
calibration from points and from ArUco markers, bad files named; and `coral demo --camera vision`."""
import csv
import hashlib
import hmac
import json
import os
import re
import signal
import socket
import struct
import subprocess
import tempfile
import unittest

from cli_support import CORAL, DATA, coral, main


def free_udp_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def render(folder, *extra):
    coral("camera", "render", "--out", folder, *extra)
    return os.path.join(folder, "video.avi"), os.path.join(folder, "calibration.json"), os.path.join(folder, "truth.csv")


def apply(h, u, v):
    x = h[0][0] * u + h[0][1] * v + h[0][2]
    y = h[1][0] * u + h[1][1] * v + h[1][2]
    w = h[2][0] * u + h[2][1] * v + h[2][2]
    return x / w, y / w


def inverse(h):
    a, b, c = h[0]
    d, e, f = h[1]
    g, i, k = h[2]
    det = a * (e * k - f * i) - b * (d * k - f * g) + c * (d * i - e * g)
    return [[(e * k - f * i) / det, (c * i - b * k) / det, (b * f - c * e) / det],
            [(f * g - d * k) / det, (a * k - c * g) / det, (c * d - a * f) / det],
            [(d * i - e * g) / det, (b * g - a * i) / det, (a * e - b * d) / det]]


class CameraTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.clip = os.path.join(cls.tmp.name, "clip")
        cls.video, cls.calibration, cls.truth = render(
            cls.clip, "--robots", "2", "--seconds", "6", "--seed", "4", "--pose", "oblique", "--noise", "high",
            "--motion", "cross")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_render_writes_video_calibration_and_truth(self):
        self.assertGreater(os.path.getsize(self.video), 10000)
        with open(self.video, "rb") as f:
            head = f.read(12)
        self.assertEqual(head[:4], b"RIFF")
        self.assertEqual(head[8:12], b"AVI ")
        with open(self.truth) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 180 * 2)
        self.assertEqual(list(rows[0].keys()), ["frame", "robot", "x", "y", "detected"])
        self.assertTrue(any(r["detected"] == "0" for r in rows))  # the hand hid a robot
        with open(self.calibration) as f:
            c = json.load(f)
        self.assertEqual(c["format"], "coral-camera-calibration")
        self.assertEqual(c["image"], {"width": 640, "height": 480})

    def test_track_recovers_the_truth(self):
        out = os.path.join(self.tmp.name, "fixes.csv")
        r = coral("camera", "track", "--video", self.video, "--calibration", self.calibration, "--csv", out,
                  "--truth", self.truth, "--json")
        summary = json.loads(r.stdout.strip().splitlines()[-1])
        self.assertEqual(summary["status"], "done")
        self.assertEqual(summary["frames"], 180)
        score = summary["score"]
        self.assertLessEqual(score["mean_error"], 2.0)
        self.assertLessEqual(score["p95_error"], 5.0)
        self.assertEqual(score["swaps"], 0)
        self.assertGreater(score["hidden"], 0)
        self.assertEqual(score["hidden_detected"], 0)
        with open(out) as f:
            rows = list(csv.reader(f))
        self.assertEqual(rows[0], ["frame", "robot", "x", "y", "detected"])
        self.assertEqual(len(rows), 1 + 180 * 2)
        for row in rows[1:]:
            self.assertEqual(len(row), 5)
            if row[4] == "0":
                self.assertEqual(row[2:4], ["", ""])  # never a made-up position

    def receive_datagrams(self, *args):
        port = free_udp_port()
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 22)
            s.bind(("127.0.0.1", port))
            s.settimeout(5)
            coral("camera", "track", "--video", self.video, "--calibration", self.calibration,
                  "--address", "127.0.0.1", "--port", str(port), "--max-frames", "60", *args)
            datagrams = []
            s.settimeout(0.5)
            try:
                while True:
                    datagrams.append(s.recv(4096))
            except socket.timeout:
                pass
        return datagrams

    def test_broadcast_v1_signed_with_the_camera_key(self):
        key_path = os.path.join(self.tmp.name, "camera.key")
        with open(key_path, "w") as f:
            f.write("a camera key of the lab, long enough\n")
        datagrams = self.receive_datagrams("--broadcast", "v1", "--camera-key", key_path)
        self.assertEqual(len(datagrams), 60)
        key = b"a camera key of the lab, long enough"
        sequences = []
        for d in datagrams:
            self.assertEqual(d[:4], b"CRCM")
            version, flags, count, sequence = struct.unpack(">BBHI", d[4:12])
            self.assertEqual((version, flags, count), (1, 1, 2))
            self.assertEqual(len(d), 20 + 20 * 2 + 32)
            self.assertTrue(hmac.compare_digest(hmac.new(key, d[:-32], hashlib.sha256).digest(), d[-32:]))
            sequences.append(sequence)
            for k in range(2):
                rid, status, _, x, y, heading, sigma = struct.unpack(">HBBffff", d[20 + 20 * k:40 + 20 * k])
                self.assertEqual(rid, k)
                if status == 0:
                    self.assertTrue(-20 < x < 420 and -20 < y < 420)
        self.assertEqual(sequences, list(range(1, 61)))

    def test_broadcast_legacy(self):
        datagrams = self.receive_datagrams("--broadcast", "legacy")
        self.assertEqual(len(datagrams), 60)
        for d in datagrams:
            self.assertEqual(len(d), 23)
            text = d.decode()
            for field in (text[2:11], text[14:23]):
                self.assertRegex(field, r"^(\d{4},\d{4}|eeee,eeee)$")

    def test_legacy_cannot_be_signed(self):
        key_path = os.path.join(self.tmp.name, "k2.key")
        with open(key_path, "w") as f:
            f.write("0123456789abcdef0123\n")
        r = coral("camera", "track", "--video", self.video, "--broadcast", "legacy", "--camera-key", key_path,
                  check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--camera-key", r.stderr)

    def test_sigint_stops_cleanly(self):
        folder = os.path.join(self.tmp.name, "long")
        video, calibration, _ = render(folder, "--robots", "2", "--seconds", "20", "--noise", "none")
        out = os.path.join(folder, "fixes.csv")
        proc = subprocess.Popen([CORAL, "camera", "track", "--video", video, "--calibration", calibration,
                                 "--csv", out, "--realtime"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True)
        first = proc.stdout.readline()  # printed once tracking has started
        self.assertIn("tracking", first)
        proc.send_signal(signal.SIGINT)
        rest, err = proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, 0, err)
        self.assertIn("stopped:", rest)
        with open(out) as f:
            rows = list(csv.reader(f))
        frames = (len(rows) - 1) // 2
        self.assertEqual(len(rows), 1 + 2 * frames)  # whole frames only
        self.assertLess(frames, 600)
        for row in rows[1:]:
            self.assertEqual(len(row), 5)

    def test_calibrate_from_points_recovers_the_homography(self):
        with open(self.calibration) as f:
            c = json.load(f)
        # Pixels of known arena points through the rendered camera (undistorted: no lens given).
        to_image = inverse(c["homography"])
        arena = [(0, 0), (400, 0), (400, 400), (0, 400), (200, 120), (90, 310)]
        pixels = [apply(to_image, x, y) for x, y in arena]
        points = ";".join(f"{u:.3f},{v:.3f}={x},{y}" for (u, v), (x, y) in zip(pixels, arena))
        out = os.path.join(self.tmp.name, "points.json")
        r = coral("camera", "calibrate", "--image", self.video, "--points", points, "--out", out, "--json")
        self.assertLess(json.loads(r.stdout)["rms_error"], 0.5)
        with open(out) as f:
            fitted = json.load(f)["homography"]
        for x in range(0, 401, 50):
            for y in range(0, 401, 50):
                u, v = apply(to_image, x, y)
                fx, fy = apply(fitted, u, v)
                self.assertLess(((fx - x) ** 2 + (fy - y) ** 2) ** 0.5, 0.5)

    def test_calibrate_from_aruco_markers(self):
        out = os.path.join(self.tmp.name, "aruco.json")
        r = coral("camera", "calibrate", "--image", self.video, "--aruco", "rendered", "--lens", self.calibration,
                  "--out", out, "--json")
        self.assertEqual(json.loads(r.stdout)["points"], 4)
        r = coral("camera", "track", "--video", self.video, "--calibration", out, "--truth", self.truth, "--json")
        score = json.loads(r.stdout.strip().splitlines()[-1])["score"]
        self.assertLessEqual(score["mean_error"], 2.0)
        self.assertEqual(score["swaps"], 0)

    def test_a_file_that_is_not_a_video_gets_coral_s_line_only(self):
        # OpenCV opens files with one back-end (robots/vision/video_source.h): none of the others
        # it has is tried, so none prints its warnings, and coral's error is all there is.
        bad_video = os.path.join(self.tmp.name, "garbage.avi")
        with open(bad_video, "w") as f:
            f.write("this is not a video either\n")
        r = coral("camera", "track", "--video", bad_video, check=False)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
        self.assertRegex(r.stderr, "^coral: error: " + re.escape(bad_video) +
                         r": cannot be read as a video \(give a .*\)\n$")
        r = coral("camera", "calibrate", "--image", bad_video, "--points", "0,0=0,0;1,0=1,0;1,1=1,1;0,1=0,1",
                  check=False)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(r.stderr, f"coral: error: {bad_video}: cannot be read as an image (PNG, JPEG, …) or a "
                                   "video (give a picture the camera took)\n")
        self.assertEqual(r.stdout, "")

    def test_bad_files_are_named(self):
        bad_video = os.path.join(self.tmp.name, "notavideo.avi")
        with open(bad_video, "w") as f:
            f.write("this is not a video\n")
        r = coral("camera", "track", "--video", bad_video, check=False)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("notavideo.avi", r.stderr)
        bad_json = os.path.join(self.tmp.name, "broken.json")
        with open(bad_json, "w") as f:
            f.write("{not json")
        r = coral("camera", "track", "--video", self.video, "--calibration", bad_json, check=False)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("broken.json", r.stderr)
        no_field = os.path.join(self.tmp.name, "nohomography.json")
        with open(no_field, "w") as f:
            json.dump({"format": "coral-camera-calibration", "version": 1, "image": {"width": 640, "height": 480}}, f)
        r = coral("camera", "track", "--video", self.video, "--calibration", no_field, check=False)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("nohomography.json", r.stderr)
        self.assertIn("homography", r.stderr)
        wrong_size = os.path.join(self.tmp.name, "small.json")
        with open(self.calibration) as f:
            c = json.load(f)
        c["image"] = {"width": 320, "height": 240}
        with open(wrong_size, "w") as f:
            json.dump(c, f)
        r = coral("camera", "track", "--video", self.video, "--calibration", wrong_size, check=False)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("small.json", r.stderr)
        r = coral("camera", "calibrate", "--image", bad_video, "--points", "0,0=0,0;1,0=1,0;1,1=1,1;0,1=0,1",
                  check=False)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("notavideo.avi", r.stderr)
        r = coral("camera", "calibrate", "--image", self.video, "--points", "0,0=0,0;1,0=1,0;1,1=1,1", check=False)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("--points", r.stderr)
        r = coral("camera", "render", "--out", os.path.join(self.tmp.name, "x"), "--colors", "red,mauve",
                  check=False)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("mauve", r.stderr)


class DemoVisionTest(unittest.TestCase):
    def test_mission_with_the_tracker_in_the_loop(self):
        with tempfile.TemporaryDirectory() as out:
            for task in ("landmarks", "stations"):
                coral("arena", "import-table", os.path.join(DATA, "table5_1.csv"), "--task", task,
                      "--out", os.path.join(out, task + ".json"))
            r = coral("demo", "--camera", "vision", "--noise", "low", "--speed", "0", "--seed", "2", "--quiet",
                      "--out", out, "--policy-landmarks", os.path.join(out, "landmarks.json"),
                      "--policy-stations", os.path.join(out, "stations.json"), check=False)
            self.assertEqual(r.returncode, 0, r.stdout[-2000:] + r.stderr)
            self.assertIn("mission succeeded", r.stdout)
            self.assertIn("camera vision", r.stdout)
            self.assertRegex(r.stdout, r"tracker: \d+ fixes, mean error [01]\.\d+ units")
            self.assertIn("(0 reported detected)", r.stdout)


if __name__ == "__main__":
    main()
