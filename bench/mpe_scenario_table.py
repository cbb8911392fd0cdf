#!/usr/bin/env python3
"""One row of bench/run.d/mpe_scenarios.sh's table from its runs on stdin ("LABEL JSON" lines:
mpe2, 1:1, 1024:1, 1024:2), the best run of each label kept."""
import json
import sys


def main():
    name = sys.argv[1]
    best = {}
    for line in sys.stdin:
        label, _, text = line.strip().partition(" ")
        if not text:
            continue
        run = json.loads(text)
        if label not in best or run["agent_steps_per_s"] > best[label]["agent_steps_per_s"]:
            best[label] = run
    agents = best["1:1"]["agents"]
    mpe2 = best.get("mpe2", {}).get("agent_steps_per_s")
    one, many, two = (best[k]["agent_steps_per_s"] for k in ("1:1", "1024:1", "1024:2"))
    ratio = f"{one / mpe2:,.0f}×" if mpe2 else "–"
    shown = f"{mpe2:,.0f}" if mpe2 else "–"
    print(f"| {name} | {agents} | {shown} | {one:,.0f} | {ratio} | {many:,.0f} | {two:,.0f} | "
          f"{two / many:.2f}× |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
