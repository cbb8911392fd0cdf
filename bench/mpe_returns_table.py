#!/usr/bin/env python3
"""Every MPE scenario's returns per role under random, no-op and scripted policies (coral), beside
MPE2's own random returns: the table of bench/RESULTS.md.

  python3 bench/mpe_returns_table.py BUILD [--episodes K] [--mpe2 FILE.jsonl] [NAME ...]

`BUILD/coral mpe play --scenario NAME --policy P --episodes K --seed 0 --json` for P in random,
noop, scripted and, in scenarios with several roles, scripted:ROLE (that role scripted, the others
random); FILE.jsonl is bench/mpe2_scenario_returns.py's output (one line per scenario), read for
the MPE2 column. Prints a markdown table: mean return per agent per episode, per role.
"""
import argparse
import json
import subprocess
import sys

SCENARIOS = ["simple_v3", "simple_spread_v3", "simple_speaker_listener_v4", "simple_reference_v3",
             "simple_crypto_v3", "simple_push_v3", "simple_adversary_v3", "simple_tag_v3",
             "simple_world_comm_v3", "collect_treasure_v1", "simple_formation_v1",
             "simple_line_v1"]


def play(build, name, policy, episodes):
    out = subprocess.run([f"{build}/coral", "mpe", "play", "--scenario", name, "--policy", policy,
                          "--episodes", str(episodes), "--seed", "0", "--json"],
                         capture_output=True, text=True, check=True).stdout
    line = json.loads(out)
    if "returns" in line:
        return line["returns"]
    return {"agent": line["mean_return"]}  # simple_spread's own report


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--episodes", type=int, default=20000)
    parser.add_argument("--mpe2")
    parser.add_argument("names", nargs="*")
    args = parser.parse_intermixed_args()
    mpe2 = {}
    if args.mpe2:
        for line in open(args.mpe2):
            if line.strip():
                d = json.loads(line)
                mpe2[d["scenario"]] = d
    print("| scenario | role | scripted | role scripted, others random | random | MPE2 random "
          "| no-op |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for name in args.names or SCENARIOS:
        runs = {p: play(args.build, name, p, args.episodes) for p in ("random", "noop", "scripted")}
        roles = sorted(runs["random"])
        for role in roles:
            team = (play(args.build, name, f"scripted:{role}", args.episodes)[role]
                    if len(roles) > 1 else None)
            theirs = mpe2.get(name, {}).get("returns", {}).get(role)
            cells = [runs["scripted"][role], team, runs["random"][role], theirs, runs["noop"][role]]
            text = [f"{c:.2f}" if c is not None else "–" for c in cells]
            print(f"| {name} | {role} | " + " | ".join(text) + " |")
    if mpe2:
        episodes = {d["episodes"] for d in mpe2.values()}
        print(f"\nMPE2: {', '.join(map(str, sorted(episodes)))} episodes per scenario; coral: "
              f"{args.episodes}.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
