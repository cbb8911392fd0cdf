#!/usr/bin/env python3
"""Opt-in interoperability check of coral's MPE port against the real MPE2 (not run by CI).

  tools/mpe2_check.py --coral BUILD/coral --peer PYTHONPATH [--episodes K] [--scenario spread|simple]
                      [--out-dir DIR] [--reference FILE ...] [--no-replay]

PYTHONPATH (colon-separated) must reach MPE2's, PettingZoo's and Gymnasium's sources (MPE2 1.1.0
git dbd68d2, PettingZoo 1.27, Gymnasium 1.4 tested), fetched from their public repositories; with
Debian's python3-numpy, python3-typing-extensions and python3-cloudpickle. Nothing of MPE2 is
copied into this repository. pygame (rendering only: MPE2 builds an off-screen Surface and a Font
in SimpleEnv.__init__ and never draws unless render() is called) is replaced by a stand-in when
it cannot be imported. Tested setup: Debian bookworm's /usr/bin/python3 (3.11.2, numpy 1.24.2) with
`apt-get install python3-cloudpickle` (farama-notifications is optional: its import is guarded);
the package folders of MPE2 dbd68d2 (1.1.0), PettingZoo 761353e (1.27.0.dev0) and Gymnasium
3f0476a (1.4.0), each taken from a clone with `git archive HEAD mpe2 | tar -x -C DIR/MPE2` (and
pettingzoo, gymnasium likewise); then --peer DIR/MPE2:DIR/PettingZoo:DIR/Gymnasium.

For each episode it runs MPE2's parallel_env with random actions, records it in the reference
format of data/mpe/*.json (MPE.md) — the same keys in the same order; u, collisions and state_after
read from the unwrapped world after each step — then runs `coral mpe replay` on the file and
compares every number bit for bit (float64 bits, so -0.0 ≠ 0.0; ints and bools by type and value),
reporting the first mismatch of each episode (field, step, agent, both values) and a count.

simple_spread_v3 (default): seeds 0..K-1 for each N in {1, 2, 3, 5, 8} and each action kind
(discrete, continuous): local_ratio cycles through 0.5, 0.0, 1.0, 0.3 with the seed; odd seeds
start crowded (MPE2's reset positions of the agents × 0.2, so that contact forces and collisions
are exercised); continuous seeds ≡ 2 (mod 3) draw actions in [-0.25, 1.25) (MPE2 clips them).
Actions: np.random.default_rng(1000 + seed), integers(0, 5) or random(5, float32) per agent.
local_ratio 1.0 shows the sign of a zero reward: MPE2's local term is `rew = 0; rew -= 1.0 * hit`
for each other agent (so +0.0 without collisions) and its global term global · (1 − 1.0) is −0.0.

--scenario simple records simple_v3 (one agent, one landmark; params without local_ratio; the
file's "env" is "simple_v3", which coral mpe replay reads to pick the scenario) for seeds 0..K-1
and each action kind.

--reference FILE re-records a reference file from its params, seed and action_rng and checks that
the recording is byte-for-byte the file (the versions field excepted if the peer's differ).
Exit status: 0 all equal, 1 some mismatch, 2 usage or setup error.
"""
import argparse
import json
import math
import os
import platform
import re
import struct
import subprocess
import sys
import tempfile
import types

FORMAT = "mpe2-simple_spread_v3-reference/1"
NOTES = ("Arrays are in agent order agent_0..agent_{N-1} (landmarks landmark 0..N-1). All numbers are "
         "exact: floats are written with Python repr (shortest round-trip float64); *_hex fields "
         "repeat the initial state as float.hex(). obs values are float32 (already rounded) written "
         "as float64. state_after / u are float64 from the unwrapped world after the step. rewards "
         "are float64. Replay needs only initial_state + actions.")
LOCAL_RATIOS = (0.5, 0.0, 1.0, 0.3)
SIZES = (1, 2, 3, 5, 8)
CROWD = 0.2


def install_pygame_stand_in():
    """MPE2's simple_env imports pygame, builds a Surface and a freetype Font in __init__ and
    calls pygame.quit() in close(); nothing else of pygame runs unless render() is called."""
    try:
        import pygame  # noqa: F401
        return False
    except ImportError:
        pass

    class Surface:
        def __init__(self, size, *args, **kwargs):
            self._size = tuple(size)

        def get_size(self):
            return self._size

    class Font:
        def __init__(self, *args, **kwargs):
            pass

    stand_in = types.ModuleType("pygame")
    stand_in.Surface = Surface
    stand_in.quit = lambda: None  # SimpleEnv.close()
    freetype = types.ModuleType("pygame.freetype")
    freetype.init = lambda: None
    freetype.Font = Font
    stand_in.freetype = freetype
    sys.modules["pygame"] = stand_in
    sys.modules["pygame.freetype"] = freetype
    return True


def load_peer(peer_path, mpe2_git=None):
    for p in reversed([p for p in peer_path.split(os.pathsep) if p]):
        sys.path.insert(0, os.path.abspath(p))
    stand_in = install_pygame_stand_in()
    import gymnasium
    import mpe2
    import numpy
    import pettingzoo
    from mpe2 import simple_spread_v3, simple_v3
    from pettingzoo.utils.env_logger import EnvLogger
    EnvLogger.suppress_output()  # the clipping warnings of out-of-range continuous actions
    mpe2_dir = os.path.dirname(os.path.dirname(os.path.abspath(mpe2.__file__)))
    try:
        git = subprocess.run(["git", "-C", mpe2_dir, "rev-parse", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip() or None
    except (OSError, subprocess.CalledProcessError):
        git = None
    git = mpe2_git or git
    versions = {"mpe2": mpe2.__version__, "mpe2_git": git, "pettingzoo": pettingzoo.__version__,
                "gymnasium": gymnasium.__version__, "numpy": numpy.__version__,
                "python": platform.python_version()}
    return types.SimpleNamespace(np=numpy, spread=simple_spread_v3, simple=simple_v3,
                                 versions=versions, pygame_stand_in=stand_in)


def pairs(arrays):
    return [[float(x) for x in a] for a in arrays]


def hex_pairs(rows):
    return [[float.hex(x) for x in r] for r in rows]


def record(peer, scenario, n, continuous, local_ratio, seed, action_seed, crowd=False, wide=False):
    """One MPE2 episode through the parallel API, as a reference-format dict."""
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
            a.state.p_pos = a.state.p_pos * CROWD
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
    ap = pairs(a.state.p_pos for a in wa)
    av = pairs(a.state.p_vel for a in wa)
    lp = pairs(l.state.p_pos for l in world.landmarks)
    out = {"format": FORMAT if scenario == "spread" else "mpe2-simple_v3-reference/1",
           "notes": NOTES, "env": name, "versions": peer.versions, "params": params, "seed": seed,
           "action_rng": action_rng, "agents": agents, "constants": constants}
    if crowd:
        out["initial_state_note"] = (f"MPE2's reset state for this seed with every agent position "
                                     f"multiplied by {CROWD} (float64), set before the first step")
    out["initial_state"] = {"agent_pos": ap, "agent_vel": av, "landmark_pos": lp,
                            "agent_pos_hex": hex_pairs(ap), "agent_vel_hex": hex_pairs(av),
                            "landmark_pos_hex": hex_pairs(lp)}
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
            "t": t, "actions": written, "u": pairs(a.action.u for a in wa),
            "obs": [[float(x) for x in obs[a]] for a in agents],
            "rewards": [float(rewards[a]) for a in agents], "collisions": collisions,
            "terminations": [bool(terms[a]) for a in agents],
            "truncations": [bool(truncs[a]) for a in agents],
            "agents_alive_after": list(env.agents),
            "state_after": {"agent_pos": pairs(a.state.p_pos for a in wa),
                            "agent_vel": pairs(a.state.p_vel for a in wa)}})
    out["steps"] = steps
    env.close()
    return out


def dumps(d):
    return json.dumps(d, separators=(",", ":"))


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


def walk(ref, got, path, found):
    """Appends (path, ref value, coral value) for every leaf that differs."""
    if isinstance(ref, dict) and isinstance(got, dict):
        for k in ref:
            if k in got:
                walk(ref[k], got[k], path + [k], found)
            else:
                found.append((path + [k], ref[k], "<missing>"))
    elif isinstance(ref, list) and isinstance(got, list):
        if len(ref) != len(got):
            found.append((path + ["len"], len(ref), len(got)))
        for i, (r, g) in enumerate(zip(ref, got)):
            walk(r, g, path + [i], found)
    elif not same(ref, got):
        found.append((path, ref, got))


def describe(path):
    """'steps[t=4].obs agent 2 [7]' from ['steps', 3, 'obs', 2, 7]."""
    if path and path[0] == "steps" and len(path) > 2 and isinstance(path[1], int):
        field, rest = path[2], path[3:]
        where = f"step t={path[1] + 1} {field}"
    else:
        field, rest = path[0], path[1:]
        where = str(field)
    per_agent = field in ("u", "obs", "rewards", "collisions", "terminations", "truncations",
                          "reset_obs", "actions")
    if field == "state_after" or field == "initial_state":
        if rest:
            where += f".{rest[0]}"
            rest = rest[1:]
        per_agent = True
    if per_agent and rest and isinstance(rest[0], int):
        where += f" agent {rest[0]}"
        rest = rest[1:]
    if rest:
        where += " " + "".join(f"[{r}]" for r in rest)
    return where


COMPARED = ("t", "u", "obs", "rewards", "collisions", "terminations", "truncations",
            "agents_alive_after", "state_after")


def compare(ref, got):
    """Returns (mismatches, fields of the reference absent from coral's output)."""
    found, absent = [], set()
    walk(ref["reset_obs"], got.get("reset_obs"), ["reset_obs"], found)
    gsteps = got.get("steps", [])
    if len(gsteps) != len(ref["steps"]):
        found.append((["steps", "len"], len(ref["steps"]), len(gsteps)))
    for i, (rs, gs) in enumerate(zip(ref["steps"], gsteps)):
        for k in COMPARED:
            if k not in gs:
                absent.add(k)
                continue
            walk(rs[k], gs[k], ["steps", i, k], found)
    return found, sorted(absent)


def replay(coral, path, work):
    out = os.path.join(work, os.path.basename(path)[:-5] + ".coral.json")
    p = subprocess.run([coral, "mpe", "replay", path, "--out", out], capture_output=True, text=True)
    if p.returncode != 0:
        return None, (p.stderr or p.stdout).strip()
    with open(out) as f:
        return json.load(f), None


def episodes(scenario, k):
    if scenario == "simple":
        for continuous in (False, True):
            for seed in range(k):
                yield dict(n=1, continuous=continuous, local_ratio=None, seed=seed,
                           crowd=False, wide=continuous and seed % 3 == 2)
        return
    for n in SIZES:
        for continuous in (False, True):
            for seed in range(k):
                yield dict(n=n, continuous=continuous, local_ratio=LOCAL_RATIOS[seed % 4],
                           seed=seed, crowd=seed % 2 == 1, wide=continuous and seed % 3 == 2)


def label(scenario, e):
    s = "simple" if scenario == "simple" else "spread"
    s += f"_N{e['n']}_seed{e['seed']}_{'cont' if e['continuous'] else 'disc'}"
    if e["local_ratio"] is not None:
        s += f"_lr{e['local_ratio']}"
    if e["crowd"]:
        s += "_crowd"
    if e["wide"]:
        s += "_wide"
    return s


def check_reference(peer, path):
    with open(path) as f:
        raw_text = f.read()
    ref = json.loads(raw_text)
    m = re.match(r"np\.random\.default_rng\((\d+)\)", ref["action_rng"])
    p = ref["params"]
    scenario = "simple" if ref.get("env") == "simple_v3" else "spread"
    rec = record(peer, scenario, p["N"], p["continuous_actions"], p.get("local_ratio"), ref["seed"],
                 int(m.group(1)), crowd="initial_state_note" in ref, wide="*1.5" in ref["action_rng"])
    if rec["versions"] != ref["versions"]:
        print(f"  note: versions differ: file {json.dumps(ref['versions'])}, "
              f"peer {json.dumps(rec['versions'])}; compared with the file's")
        rec["versions"] = ref["versions"]
    text = dumps(rec)
    if text == raw_text:
        print(f"  {path}: re-recorded byte for byte ({len(text)} bytes)")
        return True
    found = []
    walk(ref, json.loads(text), [], found)
    print(f"  {path}: re-recording DIFFERS ({len(found)} leaves)")
    for fp, r, g in found[:5]:
        print(f"    {fp}: file {show(r)} vs MPE2 now {show(g)}")
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--coral", help="the coral binary (BUILD/coral)")
    ap.add_argument("--peer", required=True, help="PYTHONPATH reaching MPE2, PettingZoo, Gymnasium")
    ap.add_argument("--episodes", type=int, default=4, help="seeds per (N, action kind) (default 4)")
    ap.add_argument("--scenario", choices=("spread", "simple"), default="spread")
    ap.add_argument("--out-dir", help="keep the recordings and coral's replays here")
    ap.add_argument("--reference", action="append", default=[],
                    help="re-record this reference file and check it byte for byte (repeatable)")
    ap.add_argument("--no-replay", action="store_true", help="record only")
    ap.add_argument("--mpe2-git", help="MPE2's commit, for the versions field when the peer's "
                    "source is not a git work tree (default: git rev-parse there, else null)")
    args = ap.parse_args()
    if not args.no_replay and not (args.coral and os.access(args.coral, os.X_OK)):
        print(f"no coral binary: {args.coral} (build it, or --no-replay)", file=sys.stderr)
        return 2
    try:
        peer = load_peer(args.peer, args.mpe2_git)
    except ImportError as e:
        print(f"cannot import MPE2 from --peer {args.peer}: {e}", file=sys.stderr)
        return 2
    print(f"MPE2 peer: {json.dumps(peer.versions)}"
          + ("; pygame replaced by a stand-in (no rendering)" if peer.pygame_stand_in else ""))
    ok = True
    if args.reference:
        print("Reference files re-recorded from MPE2:")
        for path in args.reference:
            ok = check_reference(peer, path) and ok
    work = args.out_dir or tempfile.mkdtemp(prefix="mpe2-check-")
    os.makedirs(work, exist_ok=True)
    total = equal = 0
    numbers = 0
    absent_all = set()
    for e in episodes(args.scenario, args.episodes):
        name = label(args.scenario, e)
        rec = record(peer, args.scenario, e["n"], e["continuous"], e["local_ratio"], e["seed"],
                     1000 + e["seed"], crowd=e["crowd"], wide=e["wide"])
        path = os.path.join(work, name + ".json")
        with open(path, "w") as f:
            f.write(dumps(rec))
        collisions = sum(sum(s["collisions"]) for s in rec["steps"])
        if args.no_replay:
            print(f"  recorded {path} ({len(rec['steps'])} steps, {collisions} agent-collisions)")
            continue
        total += 1
        got, err = replay(args.coral, path, work)
        if got is None:
            ok = False
            print(f"  {name}: coral mpe replay failed: {err}")
            continue
        found, absent = compare(rec, got)
        absent_all.update(absent)
        numbers += count_numbers(rec)
        if not found:
            equal += 1
            print(f"  {name}: equal ({len(rec['steps'])} steps, {collisions} agent-collisions)")
        else:
            ok = False
            fp, r, g = found[0]
            fields = sorted({str(p[2] if p[0] == "steps" and len(p) > 2 else p[0])
                             for p, _, _ in found})
            zeros = all(isinstance(a, float) and isinstance(b, float) and a == 0 and b == 0
                        for _, a, b in found)
            print(f"  {name}: {len(found)} MISMATCHES (fields: {', '.join(fields)}"
                  + ("; all +0.0 against -0.0, the sign of zero only" if zeros else "")
                  + f"); first: {describe(fp)}: MPE2 {show(r)} vs coral {show(g)}")
    if not args.no_replay:
        print(f"{equal} of {total} episodes equal bit for bit ({numbers} numbers compared); "
              f"recordings in {work}")
        if absent_all:
            print(f"not in coral's replay output, so not compared: {', '.join(sorted(absent_all))}")
    return 0 if ok else 1


def count_numbers(rec):
    n = [0]

    def go(x):
        if isinstance(x, list):
            for y in x:
                go(y)
        elif isinstance(x, dict):
            for y in x.values():
                go(y)
        elif isinstance(x, (int, float)):
            n[0] += 1
    go(rec["reset_obs"])
    for s in rec["steps"]:
        for k in COMPARED:
            if k != "agents_alive_after":
                go(s[k])
    return n[0]


if __name__ == "__main__":
    sys.exit(main())
