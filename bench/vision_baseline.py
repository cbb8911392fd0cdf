#!/usr/bin/env python3
"""The straightforward LED tracker in Python with OpenCV (Debian's python3-opencv), as a user
would write it first: every frame to HSV, cv2.inRange per robot colour, cv2.findContours, the
largest contour's centroid, undistorted and through the homography of calibration.json. One core
(cv2.setNumThreads(1)); frames decoded into memory first, as for coral's tracker.

Usage: vision_baseline.py CLIP_DIR ROBOTS [SECONDS]  (a folder of coral camera render)"""
import csv
import json
import math
import sys
import time

import cv2
import numpy as np

PALETTE = [(0, 255, 0), (255, 0, 0), (0, 64, 255), (255, 255, 0), (255, 0, 255), (0, 255, 255), (255, 128, 0),
           (128, 0, 255)]  # robots/vision/led_color.cc, RGB


def hue(rgb):
    r, g, b = rgb
    mx, mn = max(rgb), min(rgb)
    d = mx - mn
    if mx == r:
        h = 60 * (g - b) / d
    elif mx == g:
        h = 120 + 60 * (b - r) / d
    else:
        h = 240 + 60 * (r - g) / d
    return h % 360


def main():
    folder, robots = sys.argv[1], int(sys.argv[2])
    seconds = float(sys.argv[3]) if len(sys.argv) > 3 else 2.0
    cv2.setNumThreads(1)
    with open(f"{folder}/calibration.json") as f:
        c = json.load(f)
    h = np.array(c["homography"], dtype=np.float64)
    k = np.array(c["camera_matrix"], dtype=np.float64) if "camera_matrix" in c else None
    dist = np.array(c["distortion"], dtype=np.float64) if "distortion" in c else None
    video = cv2.VideoCapture(f"{folder}/video.avi")
    frames = []
    while True:
        ok, frame = video.read()
        if not ok:
            break
        frames.append(frame)
    hues = [hue(PALETTE[r]) / 2 for r in range(robots)]

    def track(frame):
        hsv = cv2.cvtColor(frame, cv2.COLOR_BGR2HSV)
        fixes = []
        for hh in hues:
            lo, hi = hh - 7, hh + 7
            mask = cv2.inRange(hsv, (max(lo, 0), 102, 70), (min(hi, 179), 255, 255))
            if lo < 0:
                mask |= cv2.inRange(hsv, (180 + lo, 102, 70), (179, 255, 255))
            if hi > 179:
                mask |= cv2.inRange(hsv, (0, 102, 70), (hi - 180, 255, 255))
            contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
            best, centre = 0, None
            for contour in contours:
                m = cv2.moments(contour)
                if m["m00"] > best:
                    best, centre = m["m00"], (m["m10"] / m["m00"], m["m01"] / m["m00"])
            if best < 4:
                fixes.append(None)
                continue
            p = np.array([[centre]], dtype=np.float64)
            if k is not None:
                p = cv2.undistortPoints(p, k, dist, P=k)
            fixes.append(tuple(cv2.perspectiveTransform(p, h)[0][0]))
        return fixes

    count, start = 0, time.perf_counter()
    while True:
        for frame in frames:
            track(frame)
        count += len(frames)
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            break
    truth = {}
    with open(f"{folder}/truth.csv") as f:
        for row in csv.DictReader(f):
            truth[(int(row["frame"]), int(row["robot"]))] = (float(row["x"]), float(row["y"]), row["detected"] == "1")
    errors, hidden_detected = [], 0
    for index, frame in enumerate(frames):
        for robot, fix in enumerate(track(frame)):
            x, y, visible = truth[(index, robot)]
            if fix is None:
                continue
            if not visible:
                hidden_detected += 1
                continue
            errors.append(math.hypot(fix[0] - x, fix[1] - y))
    errors.sort()
    mean = sum(errors) / len(errors) if errors else 0
    p95 = errors[max(0, math.ceil(0.95 * len(errors)) - 1)] if errors else 0
    print(f"python baseline {folder}: {frames[0].shape[1]}x{frames[0].shape[0]}, {robots} robots: "
          f"{count / elapsed:.0f} fps; mean {mean:.2f}, p95 {p95:.2f} units, {hidden_detected} hidden robot-frames "
          f"reported detected")


if __name__ == "__main__":
    main()
