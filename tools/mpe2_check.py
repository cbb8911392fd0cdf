#!/usr/bin/env python3
"""Opt-in interoperability check of coral's MPE port against the real MPE2 (not run by CI).

  /usr/bin/python3 tools/mpe2_check.py --coral BUILD/coral --peer PATH [--scenario NAME|all ...]
      [--episodes K] [--seed-offset S] [--variant LABEL ...] [--out-dir DIR] [--no-replay]
      [--reference FILE ...] [--numpy-simd libm|native] [--mpe2-git HASH] [--verbose]
  /usr/bin/python3 tools/mpe2_check.py --list [--scenario NAME ...]

It records fresh MPE2 episodes of every scenario, variant and option combination with the one
recorder, tools/mpe2_episodes.py (its load_peer(), record(), episodes() and dumps(): format
"mpe2-reference/2", see that file's docstring), runs `coral mpe replay` on each file and compares
coral's numbers with MPE2's bit for bit.

PATH (colon separated) must reach the package folders of MPE2 (mpe2/), PettingZoo (pettingzoo/)
and Gymnasium (gymnasium/), taken from their public repositories (`git archive HEAD mpe2 | tar -x
-C DIR/MPE2`, pettingzoo and gymnasium likewise); nothing of MPE2 is copied into this repository.
Tested: MPE2 git dbd68d2 (mpe2 1.1.0), PettingZoo 761353e (1.27.0.dev0), Gymnasium 3f0476a
(1.4.0), with Debian bookworm's /usr/bin/python3 3.11.2, numpy 1.24.2, scipy 1.10.1 and
python3-cloudpickle (farama-notifications is optional); pygame (rendering only) is replaced by a
stand-in when it cannot be imported. E.g. (2026-12-25, a 2-core AVX-512 VM, about 90 s):

  /usr/bin/python3 tools/mpe2_check.py --coral build/coral --episodes 8 \\
      --peer PEERS/MPE2:PEERS/PettingZoo:PEERS/Gymnasium   # PEERS: where they were fetched

gave "SUMMARY: 824 of 824 episodes equal bit for bit in 12 scenarios (2942274 numbers compared)"
(103 variants x 8 seeds; --seed-offset 100: 824 of 824, 2949829 numbers); with --numpy-simd
native 131 of 344 episodes of simple_formation, simple_tag, simple_world_comm differ (last bit).

numpy's AVX-512 loops: the peer is loaded with mpe2_episodes.load_peer(), which (with the default
--numpy-simd libm) sets NPY_DISABLE_CPU_FEATURES to the AVX-512 features before numpy is imported
(this tool imports no numpy before that), so MPE2's np.exp / sin / cos / arctan2 are glibc's on
every x86-64 machine, as coral's std:: calls; --numpy-simd native keeps the CPU's dispatch (on a
CPU with AVX-512, simple_formation's rewards and simple_tag's / simple_world_comm's out-of-bounds
penalty then differ from coral in the last bit).

What is run. --scenario NAME (repeatable; simple_tag or simple_tag_v3; "all", the default, is
the twelve; "spread" and "simple", the old tool's names, are simple_spread_v3 and simple_v3).
Per scenario, every variant of the reference set of tools/mpe2_episodes.py (episodes(): default,
continuous, crowded, continuous_wide and its option combinations, with their params and start /
wide / curriculum_stage options but NOT their seeds) and the extra combinations of EXTRA below
(team sizes, neighbours, curriculum, terminate_on_success, local_ratio, continuous actions in
[-0.25, 1.25) that PettingZoo clips, max_cycles 1 and 40, zero-sized teams); variants with the same
params and options are run once (the later labels are listed as aliases). Each variant runs K
fresh episodes (--episodes, default 4), seeds S..S+K-1 (--seed-offset S, default 0), actions from
np.random.default_rng(1000 + seed) as the recorder draws them. --variant LABEL restricts to those
labels; --list prints the variants and stops. benchmark_data (fills infos only, which the format
does not record) and dynamic_rescaling (render() only) are left at False.

What is compared. For each episode: the number of steps; reset_obs; per step t, obs (float32
values as float64), rewards, terminations, truncations and state_after (agent_pos, agent_vel,
agent_c, landmark_pos, memory: goals, keys, holdings, treasure types / alive, simple_line's
direction); also env and agents. Floats by float64 bits (so -0.0 != 0.0), ints and booleans by
type and value (3 vs 3.0 differs); a field of the reference missing in coral's output is a
mismatch. The inputs (initial_state, actions, collect_treasure's draws) and coral's extra outputs
(u, collisions, agents_alive_after) are not compared. "numbers" counts the compared leaves.

Report: per variant a line (episodes equal / compared, numbers), per mismatching episode its
mismatch count, the fields involved and the first mismatch (field, step t, agent index and name,
MPE2's and coral's values, with float.hex), per scenario a line with what the episodes exercised
(mpe2_episodes' counters: contacts, catches, pickups, terminations, clipped actions, ...), then a
table (scenario, episodes, equal, numbers) and a summary line. A scenario whose replay says
"... is not built yet" is reported as not built and skipped (not a mismatch). Without --out-dir
the files are written to a temporary folder and only those of mismatching episodes are kept (its
path is printed); with --out-dir every recording (NAME.json) and replay (NAME.coral.json) is kept.
--no-replay records only (needs --out-dir to keep anything).

--reference FILE (repeatable) re-records a recorded file from what it says (params, seed, action
seed, wide, start, curriculum stage) and checks that the recording is byte for byte the file (the
versions field excepted, said so, when the peer's differ), then (unless --no-replay) replays the
file through coral and compares it as above. Both formats: "mpe2-reference/2" (data/mpe/*_v*.json,
re-recorded with mpe2_episodes.record) and the first, simple_spread-only format
"mpe2-simple_spread_v3-reference/1" / "mpe2-simple_v3-reference/1" of data/mpe/spread_*.json and
simple_seed1.json (record_v1 below, kept for them; its u and collisions are compared too).
--episodes 0 checks only the --reference files.

Exit status: 0 every episode equal, 1 some mismatch (or a coral replay that fails on a built
scenario), 2 usage or setup error (no coral binary, the peer does not import, a recording fails)
when no mismatch was found.

Python API kept for other tools: load_peer(path) (mpe2_episodes.load_peer's peer namespace, so
numpy's AVX-512 loops are off unless numpy_simd="native", plus .spread and .simple, the
simple_spread_v3 and simple_v3 modules; raises ImportError, also when numpy was already imported
with AVX-512 on, e.g. by importing pygame first) and install_pygame_stand_in() (mpe2_episodes'
stand-in).
"""
import argparse
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time

_TOOLS = os.path.dirname(os.path.abspath(__file__))
if _TOOLS not in sys.path:
    sys.path.insert(0, _TOOLS)
import mpe2_episodes as recorder  # noqa: E402  (imports no numpy: load_peer sets its environment)

SCENARIOS = recorder.SCENARIOS
ALIASES = {"spread": "simple_spread_v3", "simple": "simple_v3"}
C = {"continuous_actions": True}


def install_pygame_stand_in():
    """MPE2's simple_env imports pygame, builds a Surface and a freetype Font in __init__ and
    calls pygame.quit() in close(); nothing else of pygame runs unless render() is called. True
    when the stand-in was installed (pygame not importable)."""
    return recorder._pygame_stand_in()


def load_peer(peer_path, mpe2_git=None, numpy_simd="libm"):
    """The recorder's peer (np, modules, versions, pygame_stand_in) plus spread and simple, the
    simple_spread_v3 and simple_v3 modules. Raises ImportError when the peer cannot be loaded."""
    try:
        peer = recorder.load_peer(peer_path, mpe2_git, numpy_simd)
    except recorder.SetupError as e:
        raise ImportError(str(e)) from e
    peer.spread = peer.modules["simple_spread_v3"]
    peer.simple = peer.modules["simple_v3"]
    return peer


# ----------------------------------------------------------------------------------------------
# Variants

def _x(env, label, params=None, **opts):
    return {"env": env, "label": label, "params": params or {}, "options": opts}


# Combinations beyond the reference set's, per scenario (start: "crowd" = agents' reset positions
# x 0.2, "on_targets" = where the scenario counts success; wide: continuous actions in
# [-0.25, 1.25), clipped by PettingZoo).
EXTRA = [
    _x("simple_v3", "max_cycles1", {"max_cycles": 1}),
    _x("simple_v3", "continuous_wide_cycles40", {**C, "max_cycles": 40}, wide=True),
    _x("simple_spread_v3", "N1", {"N": 1}),
    # local_ratio 1.0: the sign of a zero reward (+0.0 local, -0.0 global)
    _x("simple_spread_v3", "N5_lr1.0_crowded", {"N": 5, "local_ratio": 1.0}, start="crowd"),
    _x("simple_spread_v3", "N8_lr0.0_continuous_wide_crowded", {"N": 8, "local_ratio": 0.0, **C},
       start="crowd", wide=True),
    _x("simple_spread_v3", "N5_nbr2xNone_continuous", {"N": 5, "num_agent_neighbors": 2, **C}),
    _x("simple_spread_v3", "N5_nbrNonex1_crowded", {"N": 5, "num_landmark_neighbors": 1},
       start="crowd"),
    _x("simple_spread_v3", "curriculum_set1_continuous_wide_crowded", {"curriculum": True, **C},
       start="crowd", wide=True, curriculum_stage=1),
    _x("simple_spread_v3", "N2_terminate_continuous_wide_on_targets",
       {"N": 2, "terminate_on_success": True, **C}, start="on_targets", wide=True),
    _x("simple_spread_v3", "N1_terminate_cycles40_crowded",
       {"N": 1, "terminate_on_success": True, "max_cycles": 40}, start="crowd"),
    _x("simple_tag_v3", "good3_adv1_obs0_crowded",
       {"num_good": 3, "num_adversaries": 1, "num_obstacles": 0}, start="crowd"),
    _x("simple_tag_v3", "good2_adv2_obs1_continuous_wide_crowded",
       {"num_good": 2, "num_adversaries": 2, "num_obstacles": 1, **C}, start="crowd", wide=True),
    _x("simple_tag_v3", "good0_adv2", {"num_good": 0, "num_adversaries": 2}),
    _x("simple_tag_v3", "good2_adv0_crowded", {"num_good": 2, "num_adversaries": 0},
       start="crowd"),
    _x("simple_tag_v3", "nbr1xNone_continuous", {"num_agent_neighbors": 1, **C}),
    _x("simple_tag_v3", "nbrNonex5_padded_crowded", {"num_landmark_neighbors": 5}, start="crowd"),
    _x("simple_tag_v3", "curriculum_set2_continuous_wide", {"curriculum": True, **C}, wide=True,
       curriculum_stage=2),
    _x("simple_tag_v3", "terminate_cycles40_crowded",
       {"terminate_on_success": True, "max_cycles": 40}, start="crowd"),
    _x("simple_world_comm_v3", "good1_adv1_obs0_food1_forest0_continuous_wide_crowded",
       {"num_good": 1, "num_adversaries": 1, "num_obstacles": 0, "num_food": 1, "num_forests": 0,
        **C}, start="crowd", wide=True),
    _x("simple_world_comm_v3", "good4_adv2_obs3_food4_forest3_crowded",
       {"num_good": 4, "num_adversaries": 2, "num_obstacles": 3, "num_food": 4, "num_forests": 3},
       start="crowd"),
    _x("simple_world_comm_v3", "adv0", {"num_adversaries": 0}),
    _x("simple_world_comm_v3", "cycles40_continuous", {"max_cycles": 40, **C}),
    _x("simple_push_v3", "cycles40_continuous_wide_crowded", {"max_cycles": 40, **C},
       start="crowd", wide=True),
    _x("simple_adversary_v3", "N1", {"N": 1}),
    _x("simple_adversary_v3", "N4_continuous_wide_crowded", {"N": 4, **C}, start="crowd",
       wide=True),
    _x("simple_adversary_v3", "N3_nbr1xNone_crowded", {"N": 3, "num_agent_neighbors": 1},
       start="crowd"),
    _x("simple_adversary_v3", "nbrNonex3_padded_continuous", {"num_landmark_neighbors": 3, **C}),
    _x("simple_crypto_v3", "cycles40_continuous_wide", {"max_cycles": 40, **C}, wide=True),
    _x("simple_reference_v3", "lr0.0", {"local_ratio": 0.0}),
    _x("simple_reference_v3", "lr1.0_continuous_wide", {"local_ratio": 1.0, **C}, wide=True),
    _x("simple_reference_v3", "lr0.3_cycles40_continuous",
       {"local_ratio": 0.3, "max_cycles": 40, **C}),
    _x("simple_speaker_listener_v4", "cycles40_continuous_wide", {"max_cycles": 40, **C},
       wide=True),
    _x("collect_treasure_v1", "c1_d1_t1_on_targets",
       {"num_collectors": 1, "num_deposits": 1, "num_treasures": 1}, start="on_targets"),
    _x("collect_treasure_v1", "c2_d1_t3_continuous_wide_on_targets",
       {"num_collectors": 2, "num_deposits": 1, "num_treasures": 3, **C}, start="on_targets",
       wide=True),
    _x("collect_treasure_v1", "c4_d3_t2_cycles40_crowded",
       {"num_collectors": 4, "num_deposits": 3, "num_treasures": 2, "max_cycles": 40},
       start="crowd"),
    _x("simple_formation_v1", "N1", {"N": 1}),
    _x("simple_formation_v1", "N2_crowded", {"N": 2}, start="crowd"),
    _x("simple_formation_v1", "N8_continuous_wide_crowded", {"N": 8, **C}, start="crowd",
       wide=True),
    _x("simple_formation_v1", "terminate_continuous_on_targets",
       {"terminate_on_success": True, **C}, start="on_targets"),
    _x("simple_line_v1", "N2", {"N": 2}),
    _x("simple_line_v1", "N8_continuous_wide_crowded", {"N": 8, **C}, start="crowd", wide=True),
    _x("simple_line_v1", "terminate_continuous_wide_on_targets",
       {"terminate_on_success": True, **C}, start="on_targets", wide=True),
]


def variants(chosen):
    """Per scenario in `chosen`, the reference set's variants (seeds dropped) then EXTRA's, each
    {"env", "label", "params", "options", "aliases"}; identical (params, options) run once."""
    out = {env: [] for env in chosen}
    keyed = {}
    listed = [dict(e, source="set") for e in recorder.episodes()] + \
        [dict(e, source="extra") for e in EXTRA]
    for e in listed:
        if e["env"] not in out:
            continue
        key = (e["env"], json.dumps(e["params"], sort_keys=True),
               json.dumps(e["options"], sort_keys=True))
        if key in keyed:
            keyed[key]["aliases"].append(e["label"])
            continue
        v = {"env": e["env"], "label": e["label"], "params": e["params"],
             "options": e["options"], "source": e["source"], "aliases": []}
        keyed[key] = v
        out[e["env"]].append(v)
    return out


def select(names):
    if not names or "all" in names:
        return list(SCENARIOS)
    return recorder._select([ALIASES.get(n, n) for n in names])  # raises SetupError


# ----------------------------------------------------------------------------------------------
# The first, simple_spread-only format (data/mpe/spread_*.json, simple_seed1.json)

FORMAT_V1 = "mpe2-simple_spread_v3-reference/1"
FORMAT_V1_SIMPLE = "mpe2-simple_v3-reference/1"
NOTES_V1 = ("Arrays are in agent order agent_0..agent_{N-1} (landmarks landmark 0..N-1). All "
            "numbers are exact: floats are written with Python repr (shortest round-trip "
            "float64); *_hex fields repeat the initial state as float.hex(). obs values are "
            "float32 (already rounded) written as float64. state_after / u are float64 from the "
            "unwrapped world after the step. rewards are float64. Replay needs only initial_state "
            "+ actions.")
VERSIONS_V1 = ("mpe2", "mpe2_git", "pettingzoo", "gymnasium", "numpy", "python")


def _pairs(arrays):
    return [[float(x) for x in a] for a in arrays]


def _hex_pairs(rows):
    return [[float.hex(x) for x in r] for r in rows]


def record_v1(peer, scenario, n, continuous, local_ratio, seed, action_seed, crowd=False,
              wide=False):
    """One MPE2 episode in the first format (scenario "spread" or "simple"); only to re-record
    its files (--reference)."""
    np = peer.np
    if scenario == "spread":
        env = peer.spread.parallel_env(N=n, local_ratio=local_ratio, max_cycles=25,
                                       continuous_actions=continuous)
        params = {"N": n, "local_ratio": local_ratio, "max_cycles": 25,
                  "continuous_actions": continuous, "api": "parallel_env"}
        name = "simple_spread_v3"
    else:
        env = peer.simple.parallel_env(max_cycles=25, continuous_actions=continuous)
        params = {"N": 1, "max_cycles": 25, "continuous_actions": continuous, "api": "parallel_env"}
        name = "simple_v3"
    obs, _ = env.reset(seed=seed)
    raw = env.unwrapped
    world = raw.world
    agents = list(env.agents)
    wa = world.agents
    if crowd:
        for a in wa:
            a.state.p_pos = a.state.p_pos * recorder.CROWD
        obs = {name_: raw.observe(name_) for name_ in agents}
    rng = np.random.default_rng(action_seed)
    if continuous:
        action_rng = (f"np.random.default_rng({action_seed}) "
                      + ("random(5, float32)*1.5-0.25 (float32)" if wide else "random(5, float32)")
                      + " per agent")
    else:
        action_rng = f"np.random.default_rng({action_seed}) integers(0,5) per agent"
    space = env.action_space(agents[0])
    a0 = wa[0]
    constants = {
        "dim_p": world.dim_p, "dim_c": world.dim_c, "dt": world.dt, "damping": world.damping,
        "contact_force": world.contact_force, "contact_margin": world.contact_margin,
        "agent_size": a0.size, "landmark_size": world.landmarks[0].size, "agent_mass": a0.mass,
        "agent_max_speed": a0.max_speed, "agent_accel": a0.accel, "sensitivity_used": 5.0,
        "agent_silent": a0.silent, "agent_u_noise": a0.u_noise,
        "landmark_collide": world.landmarks[0].collide,
        "landmark_movable": world.landmarks[0].movable,
        "obs_dim": int(env.observation_space(agents[0]).shape[0]), "obs_dtype": "float32",
        "action_space": str(space)}
    if scenario == "simple":
        constants["agent_collide"] = a0.collide
    ap = _pairs(a.state.p_pos for a in wa)
    av = _pairs(a.state.p_vel for a in wa)
    lp = _pairs(x.state.p_pos for x in world.landmarks)
    out = {"format": FORMAT_V1 if scenario == "spread" else FORMAT_V1_SIMPLE,
           "notes": NOTES_V1, "env": name,
           "versions": {k: peer.versions[k] for k in VERSIONS_V1}, "params": params,
           "seed": seed, "action_rng": action_rng, "agents": agents, "constants": constants}
    if crowd:
        out["initial_state_note"] = (f"MPE2's reset state for this seed with every agent position "
                                     f"multiplied by {recorder.CROWD} (float64), set before the "
                                     f"first step")
    out["initial_state"] = {"agent_pos": ap, "agent_vel": av, "landmark_pos": lp,
                            "agent_pos_hex": _hex_pairs(ap), "agent_vel_hex": _hex_pairs(av),
                            "landmark_pos_hex": _hex_pairs(lp)}
    out["reset_obs"] = [[float(x) for x in obs[a]] for a in agents]
    steps = []
    scenario_obj = raw.scenario
    t = 0
    while env.agents:
        t += 1
        if continuous:
            acts = {}
            for a in agents:
                x = rng.random(5, dtype=np.float32)
                if wide:
                    x = x * np.float32(1.5) - np.float32(0.25)
                acts[a] = x
            written = [[float(v) for v in acts[a]] for a in agents]
        else:
            acts = {a: int(rng.integers(0, 5)) for a in agents}
            written = [acts[a] for a in agents]
        obs, rewards, terms, truncs, _ = env.step(acts)
        if scenario == "spread":
            collisions = [sum(1 for o in wa if o is not a and scenario_obj.is_collision(o, a))
                          for a in wa]
        else:
            collisions = [0 for _ in wa]  # one agent, nothing to collide with (collide False)
        steps.append({
            "t": t, "actions": written, "u": _pairs(a.action.u for a in wa),
            "obs": [[float(x) for x in obs[a]] for a in agents],
            "rewards": [float(rewards[a]) for a in agents], "collisions": collisions,
            "terminations": [bool(terms[a]) for a in agents],
            "truncations": [bool(truncs[a]) for a in agents],
            "agents_alive_after": list(env.agents),
            "state_after": {"agent_pos": _pairs(a.state.p_pos for a in wa),
                            "agent_vel": _pairs(a.state.p_vel for a in wa)}})
    out["steps"] = steps
    env.close()
    return out


def dumps_v1(d):
    return json.dumps(d, separators=(",", ":"))


# ----------------------------------------------------------------------------------------------
# Comparison

INPUTS = ("actions", "draws")  # a step's inputs: what coral reads, not what it computes
PER_AGENT = ("u", "obs", "rewards", "collisions", "terminations", "truncations", "reset_obs",
             "actions", "agent_pos", "agent_vel", "agent_c")


def bits(x):
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def same(a, b):
    if isinstance(a, bool) or isinstance(b, bool):
        return type(a) is type(b) and a == b
    if isinstance(a, int) and isinstance(b, int):
        return a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if isinstance(a, int) != isinstance(b, int):
            return False  # 3 vs 3.0: an int where MPE2 writes a float, or the reverse
        return bits(float(a)) == bits(float(b)) or (math.isnan(a) and math.isnan(b))
    return a == b


def show(x):
    if isinstance(x, float):
        return f"{x!r} ({float.hex(x)})"
    return json.dumps(x)


def walk(ref, got, path, found, count):
    """Appends (path, ref value, coral value) for every leaf that differs; count[0] += leaves."""
    if isinstance(ref, dict):
        if not isinstance(got, dict):
            found.append((path, ref, got))
            return
        for k in ref:
            if k in got:
                walk(ref[k], got[k], path + [k], found, count)
            else:
                found.append((path + [k], ref[k], "<missing>"))
    elif isinstance(ref, list):
        if not isinstance(got, list):
            found.append((path, ref, got))
            return
        if len(ref) != len(got):
            found.append((path + ["len"], len(ref), len(got)))
        for i, (r, g) in enumerate(zip(ref, got)):
            walk(r, g, path + [i], found, count)
    else:
        if isinstance(ref, (int, float)):
            count[0] += 1
        if not same(ref, got):
            found.append((path, ref, got))


def compare(ref, got):
    """(mismatches [(path, MPE2's value, coral's value)], numbers compared) of coral's replay
    `got` against the recording `ref`, either format."""
    found, count = [], [0]
    for k in ("env", "agents"):
        walk(ref[k], got.get(k, "<missing>"), [k], found, [0])
    walk(ref["reset_obs"], got.get("reset_obs", "<missing>"), ["reset_obs"], found, count)
    gsteps = got.get("steps", [])
    if not isinstance(gsteps, list) or len(gsteps) != len(ref["steps"]):
        found.append((["steps", "len"], len(ref["steps"]),
                      len(gsteps) if isinstance(gsteps, list) else gsteps))
        gsteps = gsteps if isinstance(gsteps, list) else []
    for i, (rs, gs) in enumerate(zip(ref["steps"], gsteps)):
        for k in rs:
            if k in INPUTS:
                continue
            if k not in gs:
                found.append((["steps", i, k], rs[k], "<missing>"))
                continue
            walk(rs[k], gs[k], ["steps", i, k], found, count)
    return found, count[0]


def describe(path, ref):
    """'step t=4 state_after.agent_pos agent 2 (adversary_2) [1]' from
    ['steps', 3, 'state_after', 'agent_pos', 2, 1]."""
    agents = ref.get("agents", [])
    landmarks = ref.get("landmarks", [])
    if path == ["steps", "len"]:
        return "number of steps"
    if path and path[0] == "steps" and len(path) > 2 and isinstance(path[1], int):
        t = ref["steps"][path[1]].get("t", path[1] + 1)
        where, rest = f"step t={t} {path[2]}", path[3:]
        field = path[2]
    else:
        where, rest, field = str(path[0]), path[1:], path[0]
    if field in ("state_after", "initial_state") and rest:
        field = rest[0]
        where += f".{field}"
        rest = rest[1:]
        if field == "memory" and rest:
            where += f".{rest[0]}"
            rest = rest[1:]
    if rest and isinstance(rest[0], int):
        if field in PER_AGENT:
            i = rest[0]
            where += f" agent {i}" + (f" ({agents[i]})" if i < len(agents) else "")
            rest = rest[1:]
        elif field == "landmark_pos":
            i = rest[0]
            where += f" landmark {i}" + (f" ({landmarks[i]})" if i < len(landmarks) else "")
            rest = rest[1:]
    if rest:
        where += " " + "".join(f"[{r}]" for r in rest)
    return where


def summarize(found, ref):
    fp, r, g = found[0]
    fields = sorted({".".join(str(p) for p in fp[2:4] if not isinstance(p, int))
                     if fp[0] == "steps" and len(fp) > 2 else str(fp[0]) for fp, _, _ in found})
    zeros = all(isinstance(a, float) and isinstance(b, float) and a == 0 and b == 0
                for _, a, b in found)
    steps = sorted({ref["steps"][p[1]]["t"] for p, _, _ in found
                    if p[0] == "steps" and len(p) > 1 and isinstance(p[1], int)})
    return (f"{len(found)} MISMATCHES (fields: {', '.join(fields)}"
            + (f"; steps {steps[0]}..{steps[-1]}" if steps else "")
            + ("; all +0.0 against -0.0, the sign of zero only" if zeros else "")
            + f"); first: {describe(fp, ref)}: MPE2 {show(r)} vs coral {show(g)}")


NOT_BUILT = "is not built yet"


def replay(coral, path, out):
    p = subprocess.run([coral, "mpe", "replay", path, "--out", out], capture_output=True, text=True)
    if p.returncode != 0:
        return None, (p.stderr or p.stdout).strip() or f"exit status {p.returncode}"
    with open(out) as f:
        return json.load(f), None


# ----------------------------------------------------------------------------------------------
# --reference

def _options_v2(ref):
    """The recorder's variant options that a mpe2-reference/2 file was recorded with."""
    m = re.match(r"np\.random\.default_rng\((\d+)\)", ref["action_rng"])
    if not m:
        raise ValueError(f"action_rng {ref['action_rng']!r} names no action seed")
    opts = {"action_seed": int(m.group(1)), "wide": "float32(1.5)" in ref["action_rng"]}
    notes = ref.get("notes", "")
    crowd = re.search(r"multiplied by ([0-9.e+-]+) \(float64", notes)
    if crowd:
        opts.update(start="crowd", crowd=float(crowd.group(1)))
    elif "placed on their targets" in notes:
        opts["start"] = "on_targets"
    asked = re.search(r"set_curriculum_stage\((\d+)\)", notes)
    if asked:
        opts["curriculum_stage"] = int(asked.group(1))
    elif ref.get("curriculum_stage") is not None:
        opts["curriculum_stage"] = ref["curriculum_stage"]
    return opts


def check_reference(peer, path, coral, work, keep_all):
    """Re-records the file; with coral, replays it too. True when both agree."""
    with open(path) as f:
        raw_text = f.read()
    ref = json.loads(raw_text)
    fmt = ref.get("format")
    if fmt == recorder.FORMAT:
        rec = recorder.record(ref["env"], ref["params"], ref["seed"], _options_v2(ref), peer=peer)
        dump = recorder.dumps
    elif fmt in (FORMAT_V1, FORMAT_V1_SIMPLE):
        m = re.match(r"np\.random\.default_rng\((\d+)\)", ref["action_rng"])
        p = ref["params"]
        scenario = "simple" if ref.get("env") == "simple_v3" else "spread"
        rec = record_v1(peer, scenario, p["N"], p["continuous_actions"], p.get("local_ratio"),
                        ref["seed"], int(m.group(1)), crowd="initial_state_note" in ref,
                        wide="*1.5" in ref["action_rng"])
        dump = dumps_v1
    else:
        print(f"  {path}: unknown format {fmt!r}")
        return False
    if rec["versions"] != ref["versions"]:
        print(f"  note: versions differ: file {json.dumps(ref['versions'])}, "
              f"peer {json.dumps(rec['versions'])}; compared with the file's")
        rec["versions"] = ref["versions"]
    text = dump(rec)
    ok = text == raw_text
    if ok:
        print(f"  {path}: re-recorded byte for byte ({len(text)} bytes)")
    else:
        found = []
        walk(ref, json.loads(text), [], found, [0])
        print(f"  {path}: re-recording DIFFERS ({len(found)} leaves)")
        for fp, r, g in found[:5]:
            print(f"    {fp}: file {show(r)} vs MPE2 now {show(g)}")
    if coral:
        out = os.path.join(work, os.path.basename(path)[:-5] + ".coral.json")
        got, err = replay(coral, path, out)
        if got is None:
            if NOT_BUILT in err:
                print(f"  {path}: not compared: {err.splitlines()[-1]}")
                return ok
            print(f"  {path}: coral mpe replay FAILED: {err}")
            return False
        found, numbers = compare(ref, got)
        print(f"  {path}: coral's replay " + (f"equal ({numbers} numbers)" if not found
                                               else summarize(found, ref)))
        ok = ok and not found
        if not found and not keep_all:
            os.remove(out)
    return ok


# ----------------------------------------------------------------------------------------------

def _exercised(total):
    keys = [k for k in total if k != "steps"]
    return ", ".join(f"{k} {total[k]}" for k in sorted(keys)) or "nothing counted"


def run_scenario(env, vs, args, peer, work, keep_all):
    """Records and compares; returns {"episodes", "equal", "numbers", "not_built", "errors",
    "mismatched": [...]}."""
    seeds = range(args.seed_offset, args.seed_offset + args.episodes)
    res = {"episodes": 0, "equal": 0, "numbers": 0, "not_built": None, "errors": 0,
           "mismatched": [], "steps": 0}
    totals = {}
    print(f"{env}: {len(vs)} variants x {args.episodes} seeds "
          f"{args.seed_offset}..{args.seed_offset + args.episodes - 1}")
    t0 = time.time()
    for v in vs:
        v_eq = v_n = v_num = 0
        for seed in seeds:
            name = f"{env}_{v['label']}_seed{seed}"
            st = {}
            try:
                rec = recorder.record(env, v["params"], seed, v["options"], peer=peer, stats=st)
            except Exception as e:  # noqa: BLE001 (a failing recording is reported, not fatal)
                res["errors"] += 1
                print(f"  {name}: RECORDING FAILED: {type(e).__name__}: {e}")
                continue
            for k, n in st.items():
                if k == "terminated_at":
                    k, n = "terminated", 1
                totals[k] = totals.get(k, 0) + n
            path = os.path.join(work, name + ".json")
            with open(path, "w") as f:
                f.write(recorder.dumps(rec))
            if args.no_replay:
                v_n += 1
                continue
            out = os.path.join(work, name + ".coral.json")
            got, err = replay(args.coral, path, out)
            if got is None and NOT_BUILT in err:
                res["not_built"] = err.splitlines()[-1]
                print(f"  not built: {res['not_built']}; skipped")
                os.remove(path)
                return res
            res["episodes"] += 1
            v_n += 1
            if got is None:
                res["mismatched"].append(name)
                print(f"  {name}: coral mpe replay FAILED: {err}")
                continue
            found, numbers = compare(rec, got)
            res["numbers"] += numbers
            v_num += numbers
            res["steps"] += len(rec["steps"])
            if not found:
                res["equal"] += 1
                v_eq += 1
                if args.verbose:
                    print(f"  {name}: equal ({len(rec['steps'])} steps, {numbers} numbers; "
                          f"{_exercised(st)})")
                if not keep_all:
                    os.remove(path)
                    os.remove(out)
            else:
                res["mismatched"].append(name)
                print(f"  {name}: {summarize(found, rec)}")
        aliases = f" (= {', '.join(v['aliases'])})" if v["aliases"] else ""
        if args.no_replay:
            print(f"  {v['label']}{aliases}: {v_n} recorded")
        else:
            print(f"  {v['label']}{aliases}: {v_eq}/{v_n} equal, {v_num} numbers")
    if args.no_replay:
        print(f"  {env}: recorded; exercised: {_exercised(totals)}")
    else:
        print(f"  {env}: {res['equal']}/{res['episodes']} episodes equal, {res['numbers']} "
              f"numbers, {res['steps']} steps, {time.time() - t0:.0f} s; exercised: "
              f"{_exercised(totals)}")
    return res


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="See the module docstring for what is compared.")
    ap.add_argument("--coral", help="the coral binary (BUILD/coral)")
    ap.add_argument("--peer", help="colon-separated path reaching mpe2/, pettingzoo/, gymnasium/")
    ap.add_argument("--scenario", action="append", default=[],
                    help="NAME (simple_tag or simple_tag_v3; spread, simple) or all (default); "
                    "repeatable")
    ap.add_argument("--episodes", type=int, default=4,
                    help="fresh episodes per scenario per variant (default 4; 0: only --reference)")
    ap.add_argument("--seed-offset", type=int, default=0, help="first seed (default 0)")
    ap.add_argument("--variant", action="append", default=[],
                    help="only variants with this label (repeatable; see --list)")
    ap.add_argument("--list", action="store_true", help="print the variants and stop")
    ap.add_argument("--out-dir", help="keep every recording and coral's replay here")
    ap.add_argument("--reference", action="append", default=[],
                    help="re-record this reference file, check it byte for byte and replay it "
                    "(repeatable)")
    ap.add_argument("--no-replay", action="store_true", help="record only")
    ap.add_argument("--mpe2-git", help="MPE2's commit, for the versions field when the peer's "
                    "source is not a git work tree (default: git rev-parse there, else "
                    f"{recorder.MPE2_GIT[:7]}, the tested commit)")
    ap.add_argument("--numpy-simd", choices=("libm", "native"), default="libm",
                    help="libm (default): numpy's AVX-512 loops off, as the recorder; native: as "
                    "the CPU has them")
    ap.add_argument("--verbose", action="store_true", help="a line for every equal episode too")
    args = ap.parse_args(argv)
    if args.episodes < 0:
        ap.error("--episodes must be >= 0")
    try:
        chosen = select(args.scenario)
    except recorder.SetupError as e:
        print(f"mpe2_check: {e}; or all (the default), spread, simple", file=sys.stderr)
        return 2
    table = variants(chosen)
    if args.variant:
        known = {v["label"] for vs in table.values() for v in vs} | \
            {a for vs in table.values() for v in vs for a in v["aliases"]}
        unknown = [x for x in args.variant if x not in known]
        if unknown:
            print(f"mpe2_check: unknown variant(s) {unknown}; see --list", file=sys.stderr)
            return 2
        table = {env: [v for v in vs if v["label"] in args.variant
                       or set(v["aliases"]) & set(args.variant)] for env, vs in table.items()}
        table = {env: vs for env, vs in table.items() if vs}
    if args.list:
        for env, vs in table.items():
            for v in vs:
                print(f"{env} {v['label']} ({v['source']}) params {json.dumps(v['params'])} "
                      f"options {json.dumps(v['options'])}"
                      + (f" aliases {', '.join(v['aliases'])}" if v["aliases"] else ""))
        return 0
    if not args.peer:
        print("mpe2_check: --peer PATH is needed (or --list)", file=sys.stderr)
        return 2
    if not args.no_replay and not (args.coral and os.access(args.coral, os.X_OK)):
        print(f"mpe2_check: no coral binary: {args.coral} (give --coral BUILD/coral, or "
              f"--no-replay)", file=sys.stderr)
        return 2
    try:
        peer = load_peer(args.peer, args.mpe2_git, args.numpy_simd)
    except ImportError as e:
        print(f"mpe2_check: cannot import MPE2 from --peer {args.peer}: {e}", file=sys.stderr)
        return 2
    assumed = peer.versions["mpe2_git"] is None
    if assumed:
        peer.versions["mpe2_git"] = recorder.MPE2_GIT
    print(f"MPE2 peer: {json.dumps(peer.versions)}"
          + ("; pygame replaced by a stand-in (no rendering)" if peer.pygame_stand_in else ""))
    if assumed:
        print(f"  (the peer's MPE2 is not a git work tree: mpe2_git {recorder.MPE2_GIT[:7]}, the "
              f"tested commit, assumed; --mpe2-git to say otherwise)")
    keep_all = bool(args.out_dir)
    work = args.out_dir or tempfile.mkdtemp(prefix="mpe2-check-")
    os.makedirs(work, exist_ok=True)
    coral = None if args.no_replay else args.coral
    ok, setup_error = True, False
    if args.reference:
        print("Reference files re-recorded from MPE2" + (" and replayed by coral:" if coral
                                                         else ":"))
        for path in args.reference:
            try:
                ok = check_reference(peer, path, coral, work, keep_all) and ok
            except (OSError, ValueError, KeyError, TypeError, AssertionError,
                    recorder.SetupError) as e:
                setup_error = True
                print(f"  {path}: cannot re-record: {type(e).__name__}: {e}")
    results = {}
    if args.episodes:
        for env, vs in table.items():
            results[env] = run_scenario(env, vs, args, peer, work, keep_all)
    errors = sum(r["errors"] for r in results.values())
    setup_error = setup_error or errors > 0
    mismatched = [n for r in results.values() for n in r["mismatched"]]
    ok = ok and not mismatched
    if results and not args.no_replay:
        w = max(len(env) for env in results)
        print(f"\n{'scenario':<{w}}  {'episodes':>8}  {'equal':>8}  {'numbers':>10}")
        for env, r in results.items():
            if r["not_built"]:
                print(f"{env:<{w}}  not built ({r['not_built']})")
            else:
                print(f"{env:<{w}}  {r['episodes']:>8}  {r['equal']:>8}  {r['numbers']:>10}"
                      + (f"  {r['errors']} recordings failed" if r["errors"] else ""))
        built = [r for r in results.values() if not r["not_built"]]
        not_built = [env for env, r in results.items() if r["not_built"]]
        n_eq = sum(r["equal"] for r in built)
        n_ep = sum(r["episodes"] for r in built)
        n_num = sum(r["numbers"] for r in built)
        print(f"SUMMARY: {n_eq} of {n_ep} episodes equal bit for bit in {len(built)} scenarios "
              f"({n_num} numbers compared)"
              + (f"; not built: {', '.join(not_built)}" if not_built else "")
              + (f"; {errors} recordings failed" if errors else "")
              + (f"; MISMATCHES in {len(mismatched)} episodes" if mismatched else ""))
    if keep_all:
        print(f"recordings and replays in {work}")
    elif mismatched or (not args.no_replay and any(os.scandir(work))):
        print(f"the mismatching episodes' recordings and replays are kept in {work}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    if not ok:
        return 1
    return 2 if setup_error else 0


if __name__ == "__main__":
    sys.exit(main())
