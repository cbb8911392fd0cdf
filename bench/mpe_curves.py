#!/usr/bin/env python3
"""Learning curves of `coral mpe train` run folders as one markdown table: the mean per-agent
training return (sampled actions, averaged over the updates of each window) at fixed fractions of
each run's environment steps, with the run's wall time and its greedy evaluation when a file
DIR/eval.json (the JSON line of `coral mpe eval`) is there.
Usage: bench/mpe_curves.py LABEL=DIR [LABEL=DIR ...]"""
import csv
import json
import os
import sys

POINTS = [0.1, 0.25, 0.5, 0.75, 1.0]


def window_mean(rows, fraction, width=0.02):
    end = int(len(rows) * fraction)
    start = max(0, end - max(1, int(len(rows) * width)))
    chunk = rows[start:end]
    return sum(float(r["mean_return"]) for r in chunk) / len(chunk)


print("| run | steps | " + " | ".join(f"at {int(p * 100)} %" for p in POINTS) +
      " | wall s | greedy eval (occupied) |")
print("|---|---:|" + "---:|" * len(POINTS) + "---:|---:|")
for arg in sys.argv[1:]:
    label, folder = arg.split("=", 1)
    rows = list(csv.DictReader(open(os.path.join(folder, "metrics.csv"))))
    summary = json.load(open(os.path.join(folder, "summary.json")))
    evaluation = os.path.join(folder, "eval.json")
    greedy = "–"
    if os.path.exists(evaluation):
        e = json.load(open(evaluation))
        greedy = f"{e['mean_return']:.2f} ({100 * e['occupied']:.1f} %)"
    steps = int(rows[-1]["env_steps"])
    cells = " | ".join(f"{window_mean(rows, p):.2f}" for p in POINTS)
    print(f"| {label} | {steps / 1e6:.1f} M | {cells} | {summary['seconds']:.0f} | {greedy} |")
