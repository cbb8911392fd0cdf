#!/usr/bin/env python3
"""The table of bench/run.d/mpe.sh: reads lines "KIND JSON" (KIND mpe2, or ENVS:THREADS for a
coral run) on stdin, keeps each kind's best run and prints one markdown row per runner for
N = argv[1]."""
import json
import sys

n = sys.argv[1]
best = {}
for line in sys.stdin:
    kind, text = line.split(" ", 1)
    result = json.loads(text)
    if kind not in best or result["agent_steps_per_s"] > best[kind]["agent_steps_per_s"]:
        best[kind] = result
mpe2 = best.get("mpe2")
base = mpe2["agent_steps_per_s"] if mpe2 else None


def row(runner, result, scaling=""):
    if base:
        ratio = f"{result['agent_steps_per_s'] / base:,.0f}×" if runner == "coral" else "1×"
    else:
        ratio = "–"
    print(f"| {n} | {runner} | {result.get('envs', 1)} | {result.get('threads', 1)} | "
          f"{result['agent_steps_per_s']:,.0f} | {result['env_steps_per_s']:,.0f} | {ratio} | "
          f"{scaling} |")


if mpe2:
    row("MPE2 (Python)", mpe2)
else:
    print(f"| {n} | MPE2 (Python) | 1 | 1 | skipped | skipped | – | |")
for kind in sorted((k for k in best if k != "mpe2"), key=lambda k: tuple(map(int, k.split(":")))):
    envs, threads = kind.split(":")
    scaling = ""
    if threads != "1" and f"{envs}:1" in best:
        scaling = f"{best[kind]['agent_steps_per_s'] / best[envs + ':1']['agent_steps_per_s']:.2f}×"
    row("coral", best[kind], scaling)
