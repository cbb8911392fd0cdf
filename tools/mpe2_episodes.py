#!/usr/bin/env python3
"""Records reference episodes of the real MPE2, all twelve scenarios (format mpe2-reference/2).

  /usr/bin/python3 tools/mpe2_episodes.py --peer PATH --out-dir DIR [--scenario NAME ...]
  /usr/bin/python3 tools/mpe2_episodes.py --list [--scenario NAME ...]
  /usr/bin/python3 tools/mpe2_episodes.py --peer PATH --verify FILE ...

PATH (colon separated) must reach the package folders of MPE2 (mpe2/), PettingZoo (pettingzoo/)
and Gymnasium (gymnasium/), taken from their public repositories; nothing of MPE2 is copied into
this repository. Tested: MPE2 git dbd68d2 (mpe2 1.1.0), PettingZoo 761353e (1.27.0.dev0),
Gymnasium 3f0476a (1.4.0), with Debian bookworm's /usr/bin/python3 3.11.2, numpy 1.24.2,
scipy 1.10.1 (simple_formation and simple_line use scipy.optimize.linear_sum_assignment),
python3-cloudpickle; pygame (rendering only) is replaced by a stand-in when it cannot be imported.
Exit status: 0 done, 1 a --verify mismatch, 2 usage or setup error (e.g. PATH does not import mpe2).

`--scenario NAME` (repeatable; with or without the version suffix, e.g. simple_tag or
simple_tag_v3) restricts the set; `--list` prints the file names without running anything;
`--mpe2-git HASH` is written into versions.mpe2_git (default: `git rev-parse HEAD` in the
peer's MPE2 folder; when that is not a git work tree, the tested commit dbd68d2..., said so in
the output);
`--verify FILE` re-runs each file's episode in MPE2 from the file alone (see "Verification").
The same set recorded twice is byte-identical.

numpy's AVX-512 loops. On a CPU with AVX-512, numpy 1.24 computes float64 exp, log, log1p, sin,
cos and arctan2 of arrays AND of scalars with SIMD code of its own (AVX512F / Intel SVML loops),
which differs from glibc's libm in the last bit for 20-65 % of arguments;
without AVX-512 the same numpy calls glibc. So, by default, this tool sets
NPY_DISABLE_CPU_FEATURES="AVX512F AVX512CD AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL" before
importing numpy (and refuses to run if numpy was already imported with any AVX-512 feature on): the
files are then the same on every x86-64 machine, and those functions are glibc's exp, log1p, sin,
cos and atan2 (what std:: calls in C++ with glibc). `--numpy-simd native` keeps the machine's
dispatch instead (the files then depend on the CPU). versions.numpy_avx512 says which was used.
What uses them: np.exp in simple_tag's / simple_world_comm's out-of-bounds penalty (|x| >= 1),
np.arctan2 / np.cos / np.sin in simple_formation's reward (every step), np.cos / np.sin in
simple_line's reset (its result is recorded as memory.direction), np.logaddexp (contact forces:
numpy's own scalar code over glibc exp/log1p in both modes).

## The format "mpe2-reference/2"

One JSON object per file, on one line (json separators "," and ":"), keys in this order. Floats are
written with Python's repr (shortest text that reads back as the same float64); ints as ints,
booleans as booleans. Every array of agents is in MPE2's agent order (world.agents), every array of
landmarks in world.landmarks order.

- "format": "mpe2-reference/2".
- "env": MPE2's metadata name: simple_v3, simple_spread_v3, simple_tag_v3, simple_world_comm_v3,
  simple_push_v3, simple_adversary_v3, simple_crypto_v3, simple_reference_v3,
  simple_speaker_listener_v4, collect_treasure_v1, simple_formation_v1, simple_line_v1.
- "params": every keyword of the scenario's raw_env constructor (read with inspect.signature, in
  its order) except render_mode, with the value passed, defaults included; the episode ran
  `<env>.parallel_env(**params)`. E.g. simple_tag_v3: {"num_good":1,"num_adversaries":3,
  "num_obstacles":2,"max_cycles":25,"continuous_actions":false,"dynamic_rescaling":false,
  "benchmark_data":false,"curriculum":false,"terminate_on_success":false,
  "num_agent_neighbors":null,"num_landmark_neighbors":null}.
- "curriculum_stage": only when params.curriculum is true: the stage in force at the reset, read
  back with env.unwrapped.curriculum_stage after env.unwrapped.set_curriculum_stage(requested)
  (simple_spread: stage 0 has no collision penalty; simple_tag: the reset sets the prey's
  max_speed = 1.3 * f and accel = 4.0 * f, float64, f = 0.5, 0.75, 1.0 for stages 0, 1, 2).
  In MPE2 dbd68d2 it is always 0: BaseScenario defines curriculum_stage as a property whose setter
  does nothing, so the scenarios' `self.curriculum_stage = ...` (in __init__, set_ and
  advance_curriculum) are lost and the getter returns 0; when the requested stage differs, the
  notes say so. (simple_tag with curriculum: prey max_speed 0.65, accel 2.0, always.)
- "seed": the seed of env.reset(seed=...).
- "action_rng": how the actions were drawn: a numpy Generator np.random.default_rng(1000 + seed)
  (action seed written in the text); per step, per agent in agent order: Discrete(n):
  int(rng.integers(0, n)); Box(w): rng.random(w, dtype=float32), or for a "wide" episode
  rng.random(w, float32) * float32(1.5) - float32(0.25) (float32 arithmetic), values in
  [-0.25, 1.25) that PettingZoo's ClipOutOfBoundsWrapper clips to [0, 1] (np.clip, float32) before
  MPE2 sees them (the file has the values before clipping).
- "versions": {"mpe2", "mpe2_git", "pettingzoo", "gymnasium", "numpy", "scipy", "python",
  "numpy_avx512"}.
- "notes": what is exact and how the start state was made ("Start: ..."; see Start states).
- "agents": agent names; "landmarks": names of world.landmarks (every non-agent entity: in
  simple_world_comm obstacles, then food, then forests; in collect_treasure the treasures);
  "dim_c": world.dim_c.
- "action_spaces": per agent {"discrete": n} or {"box": w} (Box(0, 1, (w,), float32)).
- "observation_sizes": per agent, the length of its observation.
- "initial_state": the state the first step starts from: {"agent_pos": [[x, y] per agent],
  "agent_vel": [[vx, vy]], "agent_c": [[c_0 .. c_{dim_c-1}] per agent], "landmark_pos": [[x, y]],
  "memory": {...}}, then "agent_pos_hex", "agent_vel_hex", "landmark_pos_hex": the same numbers as
  float.hex() text. Landmark velocities are zero throughout (checked) and are not written.
- "reset_obs": each agent's observation of the initial state (env.unwrapped.observe, which casts
  to float32), float32 values written as float64.
- "steps": one object per parallel step, until the episode ends (truncation at max_cycles, or
  termination when terminate_on_success fires; then the file has fewer steps), each
  {"t": 1, 2, ..., "actions": [per agent an int, or a list of w float32 values written as
  float64], "draws": (collect_treasure_v1 only) [every number world.np_random returned during the
  step's post_step, in call order, flattened: uniform(-b, b, 2) gives 2 floats, uniform() 1 float,
  integers(..) 1 int], "obs": [[...] per agent, float32 as float64], "rewards": [per agent, the
  parallel API's float64], "terminations": [bool], "truncations": [bool], "state_after": {
  "agent_pos", "agent_vel", "agent_c", "landmark_pos", "memory"} read from the unwrapped world
  after the step}.

agent_c: the state's comm vector: float64 zeros for silent agents and at reset; a discrete comm
action k gives a float64 one-hot; in continuous mode it IS the (clipped) float32 slice of the
action (MPE2 stores action[mdim:] without a cast and adds the Python float 0.0 "noise", which
keeps float32), so those agent_c numbers are float32 values.

## memory: what the reset drew besides positions (ints as ints, floats as floats)
- simple_v3, simple_spread_v3, simple_tag_v3, simple_world_comm_v3, simple_formation_v1: {}.
- simple_speaker_listener_v4: {"goal": [index in world.landmarks of the speaker's goal_b]}.
- simple_reference_v3: {"goal": [index of agents[0].goal_b, index of agents[1].goal_b]}.
- simple_push_v3, simple_adversary_v3: {"goal": [index of the goal landmark (all agents' goal_a)]}.
- simple_crypto_v3: {"goal": [index of the goal landmark], "key": [index k of the landmark whose
  color array is agents[2].key (the same object)]}.
- collect_treasure_v1: {"holding": [per collector the treasure type it holds, -1 for None],
  "type": [per treasure its type], "alive": [per treasure 1 or 0]}.
- simple_line_v1: {"direction": [dx, dy]}: the final `direction` of reset_world (after its loop
  that turns theta by np.radians(5) until landmark 1 is inside the square), read from the frame
  of reset_world with sys.settrace. The recorder checks that landmarks[0].p_pos + i * ideal_sep *
  direction (ideal_sep = 1.25 / (N - 1), 0.0 for N = 1) is bit for bit each of the scenario's
  _expected_positions.
The recorded positions and memory are everything a replay needs from the reset: a port uses its
own RNG for resets and takes the reference's initial_state, so it needs no PCG64.

## Start states (the notes' "Start: ..." sentence)
- reset: MPE2's reset state for the seed.
- crowd: after the reset every agent's p_pos is replaced by p_pos * 0.2 (float64; landmarks
  unchanged; for contacts, collisions, catches).
- on targets: after the reset the agents are put where the scenario counts success, so that
  terminate_on_success fires (the first step never moves anyone: positions integrate the old,
  zero, velocity): simple_spread: agent i on landmark i (for i < N); simple_formation: agent i at
  landmark + 0.5 (cos(a + 2 pi i / N), sin(..)) with a = atan2 of agent 0's offset from the
  landmark (Python math, float64); simple_line: agent i at the scenario's _expected_positions[i];
  collect_treasure (which has no success test): collector i on treasure i mod num_treasures, so
  that the first step picks up treasures and the second respawns them.
reset_obs is observed after the modification.

## collect_treasure_v1's draws
ExtendedWorld.np_random is a deep copy of the env's generator taken at the start of reset_world,
before the reset's own draws: the respawns of post_step replay the reset's random stream from its
beginning. After each reset the recorder replaces world._np_random by a proxy around that
generator that forwards uniform / integers and logs what they return; a step's "draws" are the
numbers of its post_step, in order (per dead treasure: uniform() <= respawn_prob 1.0, then
uniform(-0.95, 0.95, 2) for its position, integers(0, num_deposits) for its type). A port replays
them instead of drawing.

## Verification
`--verify FILE` rebuilds the file's env, resets it with a different seed, overwrites the world
from initial_state and memory (goals and the colors the reset derives from them, treasure types,
holdings, _expected_positions, ...), replays the actions with the recorded draws, and compares
every obs, reward, flag and state_after bit for bit: the file alone determines the episode.

## Behaviour of MPE2 (dbd68d2) and numpy 1.24 that these files pin down (found while recording)
- Parallel rewards are 0 + r (PettingZoo sums the AEC rewards into a defaultdict(int); the earlier
  sub-steps contribute the int 0 of _clear_rewards), so a reward of -0.0 comes out as +0.0.
- Contact forces act between every pair of colliding entities, agents before landmarks, pairs
  (a, b) with a < b; landmarks get none (immovable). Max speed: |v| = sqrt(vx^2 + vy^2);
  if |v| > max_speed: v = (v / |v|) * max_speed.
- Continuous: u = (a2 - a1, a4 - a3) in float32 (the action's dtype), widened, then times the
  agent's accel (5.0 when None); the comm state is the float32 action slice itself.
- simple_world_comm's reset draws positions for every world.landmarks entry (obstacles, food,
  forests) and then draws the food and the forests again: the second draws stand.
- collect_treasure: a picked-up treasure moves to (-999, -999), alive False; its observation slot
  is zeros and sorts last (key 1e6); it respawns in the NEXT step's post_step; pickups loop over
  treasures, then collectors in order (first match wins), before deposits; rewards are computed
  after post_step.
- Sums: np.sum of a 1-D float64 array is sequential from +0.0 for n < 8 and 8-way pairwise for
  n >= 8; np.mean(list of positions, axis=0) adds row by row, then divides by n; Python's sum()
  (simple_adversary, simple_reference's global reward) adds left to right from int 0 (Python
  3.11; 3.12 made sum() of floats compensated). np.linalg.norm of a 2-vector equals
  sqrt(x0*x0 + x1*x1) here (checked on 200 000 vectors; numpy's dot goes to OpenBLAS).
- np.argsort (partial observability) is numpy 1.24's introsort, which insertion-sorts up to 16
  elements: equal distances keep index order (checked; from 17 elements on they need not).
- simple_formation / simple_line: scipy's linear_sum_assignment on the distance matrix, then
  -mean(clip(d, 0, 2)); simple_line's targets are fixed at the reset (memory.direction).

## Python API (for tools/mpe2_check.py)
load_peer(path) imports the peer; record(env_name, params, seed, variant_options) returns one
episode as the dict written to a file (params: constructor overrides, the rest are the defaults;
variant_options: {"start": None | "crowd" | "on_targets", "crowd": 0.2, "wide": bool,
"curriculum_stage": int, "action_seed": int}); episodes() is the table of the written set;
dumps() the exact text of a file.
"""
import argparse
import importlib
import inspect
import json
import math
import os
import platform
import subprocess
import sys
import types
import warnings

FORMAT = "mpe2-reference/2"
SCENARIOS = ("simple_v3", "simple_spread_v3", "simple_tag_v3", "simple_world_comm_v3",
             "simple_push_v3", "simple_adversary_v3", "simple_crypto_v3", "simple_reference_v3",
             "simple_speaker_listener_v4", "collect_treasure_v1", "simple_formation_v1",
             "simple_line_v1")
AVX512 = ("AVX512F", "AVX512CD", "AVX512_SKX", "AVX512_CLX", "AVX512_CNL", "AVX512_ICL")
CROWD = 0.2
MPE2_GIT = "dbd68d2aca701f00b98087dd53c2541573897e24"  # the tested commit (see the docstring)

_PEER = None


class SetupError(Exception):
    pass


# ----------------------------------------------------------------------------------------------
# Loading the peer

def _pygame_stand_in():
    """simple_env imports pygame and pygame.freetype, builds a Surface and a Font in __init__ and
    calls pygame.quit() in close(); nothing else of pygame runs unless render() is called."""
    try:
        importlib.import_module("pygame")
        return False
    except ImportError:
        pass
    pg = types.ModuleType("pygame")
    ft = types.ModuleType("pygame.freetype")

    class Surface:
        def __init__(self, size, *args, **kwargs):
            self._size = tuple(size)

        def get_size(self):
            return self._size

    class Font:
        def __init__(self, *args, **kwargs):
            pass

    pg.Surface = Surface
    pg.quit = lambda: None
    ft.init = lambda: None
    ft.Font = Font
    pg.freetype = ft
    sys.modules["pygame"] = pg
    sys.modules["pygame.freetype"] = ft
    return True


def _avx512_on():
    """numpy's dispatch targets with AVX-512 that this CPU has and numpy will use."""
    from numpy.core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    return [k for k in __cpu_dispatch__ if k.startswith("AVX512") and __cpu_features__.get(k)]


def load_peer(peer_path=None, mpe2_git=None, numpy_simd="libm"):
    """Imports MPE2 (and PettingZoo, Gymnasium, numpy) from peer_path; returns the peer namespace
    that record() uses (also kept as the module's default). Raises SetupError."""
    global _PEER
    if numpy_simd not in ("libm", "native"):
        raise SetupError(f"--numpy-simd must be libm or native, not {numpy_simd}")
    if numpy_simd == "libm" and "numpy" not in sys.modules:
        given = os.environ.get("NPY_DISABLE_CPU_FEATURES", "").replace(",", " ").split()
        os.environ["NPY_DISABLE_CPU_FEATURES"] = " ".join(
            given + [f for f in AVX512 if f not in given])
    for p in reversed([p for p in (peer_path or "").split(os.pathsep) if p]):
        sys.path.insert(0, os.path.abspath(p))
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    stand_in = _pygame_stand_in()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # numpy: features absent from this build's dispatch
            import numpy
        import scipy
        import gymnasium
        import pettingzoo
        import mpe2
        from pettingzoo.utils.env_logger import EnvLogger
        modules = {name: importlib.import_module(f"mpe2.{name}") for name in SCENARIOS}
    except ImportError as e:
        raise SetupError(f"cannot import MPE2 / PettingZoo / Gymnasium from --peer "
                         f"{peer_path!r}: {e}") from e
    on = _avx512_on()
    if numpy_simd == "libm" and on:
        raise SetupError("numpy was imported before load_peer with AVX-512 loops enabled "
                         f"({', '.join(on)}): set NPY_DISABLE_CPU_FEATURES=\"{' '.join(AVX512)}\" "
                         "before importing numpy, or use numpy_simd='native'")
    EnvLogger.suppress_output()  # the clipping warnings of out-of-range continuous actions
    mpe2_dir = os.path.dirname(os.path.dirname(os.path.abspath(mpe2.__file__)))
    git = None
    try:
        git = subprocess.run(["git", "-C", mpe2_dir, "rev-parse", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip() or None
    except (OSError, subprocess.CalledProcessError):
        pass
    versions = {"mpe2": mpe2.__version__, "mpe2_git": mpe2_git or git,
                "pettingzoo": pettingzoo.__version__, "gymnasium": gymnasium.__version__,
                "numpy": numpy.__version__, "scipy": scipy.__version__,
                "python": platform.python_version(),
                "numpy_avx512": ("enabled: " + " ".join(on)) if on else "disabled"}
    _PEER = types.SimpleNamespace(np=numpy, modules=modules, versions=versions,
                                  pygame_stand_in=stand_in)
    return _PEER


def _peer(peer):
    if peer is not None:
        return peer
    if _PEER is None:
        return load_peer()
    return _PEER


# ----------------------------------------------------------------------------------------------
# Helpers

def full_params(module, overrides):
    """Every keyword of the scenario's raw_env constructor but render_mode, in signature order,
    with the override or the default."""
    out = {}
    for name, p in inspect.signature(module.raw_env).parameters.items():
        if name == "render_mode" or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        out[name] = overrides.get(name, p.default)
    unknown = sorted(set(overrides) - set(out))
    if unknown:
        raise SetupError(f"unknown parameter(s) {unknown}; known: {list(out)}")
    return out


def _floats(v):
    return [float(x) for x in v]


def _rows(arrays):
    return [_floats(a) for a in arrays]


def _hex(rows):
    return [[float.hex(x) for x in r] for r in rows]


def _index(items, obj):
    found = [i for i, x in enumerate(items) if x is obj]
    if len(found) != 1:
        raise AssertionError(f"{obj!r} found {len(found)} times")
    return found[0]


class DrawLog:
    """Stands for world._np_random: forwards uniform / integers and logs what they return."""

    def __init__(self, gen):
        self.gen = gen
        self.log = []

    def uniform(self, *args, **kwargs):
        r = self.gen.uniform(*args, **kwargs)
        self.log.extend(float(x) for x in (r.ravel() if hasattr(r, "ravel") else [r]))
        return r

    def integers(self, *args, **kwargs):
        r = self.gen.integers(*args, **kwargs)
        self.log.extend(int(x) for x in (r.ravel() if hasattr(r, "ravel") else [r]))
        return r


class DrawReplay:
    """Stands for world._np_random in --verify: returns a file's recorded draws."""

    def __init__(self, np):
        self.np = np
        self.queue = []

    def _take(self, n, kind):
        if len(self.queue) < n:
            raise AssertionError("post_step wants more draws than the file recorded")
        out, self.queue = self.queue[:n], self.queue[n:]
        if not all(isinstance(x, kind) and not isinstance(x, bool) for x in out):
            raise AssertionError(f"recorded draws {out} are not all {kind.__name__}")
        return out

    @staticmethod
    def _count(size):
        return size if isinstance(size, int) else math.prod(size)

    def uniform(self, low=0.0, high=1.0, size=None):
        if size is None:
            return self._take(1, float)[0]
        return self.np.array(self._take(self._count(size), float), dtype=self.np.float64)

    def integers(self, low, high=None, size=None, dtype=None, endpoint=False):
        if size is None:
            return self.np.int64(self._take(1, int)[0])
        return self.np.array(self._take(self._count(size), int), dtype=self.np.int64)


def _memory(env_name, world, scen, extra):
    ag, lm = world.agents, world.landmarks
    if env_name == "simple_speaker_listener_v4":
        return {"goal": [_index(lm, ag[0].goal_b)]}
    if env_name == "simple_reference_v3":
        return {"goal": [_index(lm, ag[0].goal_b), _index(lm, ag[1].goal_b)]}
    if env_name in ("simple_push_v3", "simple_adversary_v3", "simple_crypto_v3"):
        goal = ag[0].goal_a
        assert all(a.goal_a is goal for a in ag)
        mem = {"goal": [_index(lm, goal)]}
        if env_name == "simple_crypto_v3":
            mem["key"] = [_index([x.color for x in lm], ag[2].key)]
        return mem
    if env_name == "collect_treasure_v1":
        return {"holding": [-1 if a.holding is None else int(a.holding) for a in ag if a.collector],
                "type": [int(x.type) for x in lm], "alive": [1 if x.alive else 0 for x in lm]}
    if env_name == "simple_line_v1":
        return {"direction": _floats(extra["direction"])}
    return {}


def _state(world, memory, hexes=False):
    s = {"agent_pos": _rows(a.state.p_pos for a in world.agents),
         "agent_vel": _rows(a.state.p_vel for a in world.agents),
         "agent_c": _rows(a.state.c for a in world.agents),
         "landmark_pos": _rows(x.state.p_pos for x in world.landmarks),
         "memory": memory}
    for x in world.landmarks:
        assert not x.movable and not x.state.p_vel.any(), f"landmark {x.name} moves"
    if hexes:
        for k in ("agent_pos", "agent_vel", "landmark_pos"):
            s[k + "_hex"] = _hex(s[k])
    return s


def _ideal_sep(n):
    return 1.25 / (n - 1) if n > 1 else 0.0


def _line_direction(np, world, scen, captured):
    """The final `direction` local of simple_line's reset_world; checked against the scenario's
    expected positions."""
    if "direction" not in captured:
        raise AssertionError("simple_line reset_world returned without a `direction` local")
    d = np.array(captured["direction"], dtype=np.float64)
    l0 = world.landmarks[0].state.p_pos
    sep = _ideal_sep(len(world.agents))
    exp = scen._expected_positions
    assert len(exp) == len(world.agents)
    for i, e in enumerate(exp):
        mine = l0 + i * sep * d
        if not (mine.dtype == e.dtype and mine.tobytes() == e.tobytes()):
            raise AssertionError(f"simple_line: l0 + {i}*ideal_sep*direction = {mine!r} is not "
                                 f"_expected_positions[{i}] = {e!r}")
    return d


def _reset_traced(env, seed, code):
    """env.reset(seed), returning the locals of the frame of `code` when it returns."""
    captured = {}

    def local(frame, event, arg):
        if event == "return":
            captured.update(frame.f_locals)
        return local

    def tracer(frame, event, arg):
        return local if (event == "call" and frame.f_code is code) else None

    old = sys.gettrace()
    sys.settrace(tracer)
    try:
        out = env.reset(seed=seed)
    finally:
        sys.settrace(old)
    return out, captured


def _space(space):
    if hasattr(space, "n"):
        return {"discrete": int(space.n)}
    assert len(space.shape) == 1
    assert float(space.low.min()) == 0.0 and float(space.high.max()) == 1.0
    return {"box": int(space.shape[0])}


def _place_on_targets(np, env_name, world, scen):
    ag, lm = world.agents, world.landmarks
    if env_name == "simple_spread_v3":
        for a, x in zip(ag, lm):
            a.state.p_pos = x.state.p_pos.copy()
    elif env_name == "simple_formation_v1":
        c = lm[0].state.p_pos
        off = ag[0].state.p_pos - c
        a0 = math.atan2(float(off[1]), float(off[0]))
        n = len(ag)
        for i, a in enumerate(ag):
            t = a0 + 2 * math.pi * i / n
            a.state.p_pos = c + np.array([0.5 * math.cos(t), 0.5 * math.sin(t)])
    elif env_name == "simple_line_v1":
        for a, e in zip(ag, scen._expected_positions):
            a.state.p_pos = e.copy()
    elif env_name == "collect_treasure_v1":
        for i, a in enumerate([a for a in ag if a.collector]):
            a.state.p_pos = lm[i % len(lm)].state.p_pos.copy()
    else:
        raise SetupError(f"no on_targets start for {env_name}")


def _start_note(opts, seed):
    s = opts.get("start")
    if s is None:
        return f"Start: MPE2's reset state for seed {seed}."
    if s == "crowd":
        return (f"Start: MPE2's reset state for seed {seed} with every agent position multiplied "
                f"by {opts.get('crowd', CROWD)!r} (float64; landmarks unchanged) before the "
                f"first step.")
    if s == "on_targets":
        return (f"Start: MPE2's reset state for seed {seed} with the agents placed on their "
                f"targets (see the format's Start states) before the first step.")
    raise SetupError(f"unknown start {s!r}")


NOTES = ("All numbers are exact: floats are Python repr (shortest round-trip float64), *_hex "
         "repeat the initial state as float.hex(); obs are float32 values written as float64; "
         "agent_c of a non-silent agent in continuous mode holds float32 values (the clipped "
         "action slice); state_after is float64 read from the unwrapped world after the step; "
         "rewards are the parallel API's float64. A replay needs params, initial_state (with "
         "memory), the actions and, for collect_treasure_v1, the draws.")


def _actions_text(opts, continuous, wide):
    seed = opts["action_seed"]
    if not continuous:
        return f"np.random.default_rng({seed}) integers(0,n) per agent in agent order (Discrete(n))"
    how = ("random(w, float32)*float32(1.5)-float32(0.25) (float32; clipped to [0,1] by "
           "PettingZoo)") if wide else "random(w, float32)"
    return f"np.random.default_rng({seed}) {how} per agent in agent order (Box(w))"


# ----------------------------------------------------------------------------------------------
# Recording

def record(env_name, params=None, seed=0, variant_options=None, peer=None, stats=None):
    """One MPE2 episode through the parallel API, as the format's dict. If stats is a dict, it
    receives counts of what the episode exercised."""
    peer = _peer(peer)
    np = peer.np
    if env_name not in peer.modules:
        raise SetupError(f"unknown env {env_name}; known: {', '.join(SCENARIOS)}")
    opts = {"start": None, "crowd": CROWD, "wide": False, "curriculum_stage": None,
            "action_seed": 1000 + seed}
    opts.update(variant_options or {})
    module = peer.modules[env_name]
    p = full_params(module, params or {})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = module.parallel_env(**p)
    raw = env.unwrapped
    assert raw.metadata["name"] == env_name, raw.metadata["name"]
    scen = raw.scenario
    stage = None
    notes = NOTES
    if p.get("curriculum"):
        asked = opts["curriculum_stage"] or 0
        raw.set_curriculum_stage(asked)
        stage = int(raw.curriculum_stage)
        if stage != asked:
            notes += (f" set_curriculum_stage({asked}) was called before the reset, but MPE2 "
                      f"ignores it (BaseScenario.curriculum_stage has a no-op setter): the stage "
                      f"in force is {stage}.")
    if env_name == "simple_line_v1":
        (_, _), captured = _reset_traced(env, seed, type(scen).reset_world.__code__)
    else:
        env.reset(seed=seed)
        captured = {}
    world = raw.world
    extra = {}
    if env_name == "simple_line_v1":
        extra["direction"] = _line_direction(np, world, scen, captured)
    draws = None
    if env_name == "collect_treasure_v1":
        draws = DrawLog(world._np_random)
        world._np_random = draws  # bypasses the setter, which would deep-copy
    if opts["start"] == "crowd":
        for a in world.agents:
            a.state.p_pos = a.state.p_pos * opts["crowd"]
    elif opts["start"] == "on_targets":
        _place_on_targets(np, env_name, world, scen)
    elif opts["start"] is not None:
        raise SetupError(f"unknown start {opts['start']!r}")
    agents = list(env.agents)
    assert agents == [a.name for a in world.agents]
    continuous = bool(p["continuous_actions"])
    wide = bool(opts["wide"])
    if wide and not continuous:
        raise SetupError("wide actions need continuous_actions")
    spaces = [_space(env.action_space(a)) for a in agents]
    out = {"format": FORMAT, "env": env_name, "params": p}
    if p.get("curriculum"):
        out["curriculum_stage"] = stage
    out["seed"] = seed
    out["action_rng"] = _actions_text(opts, continuous, wide)
    out["versions"] = peer.versions
    out["notes"] = notes + " " + _start_note(opts, seed)
    out["agents"] = agents
    out["landmarks"] = [x.name for x in world.landmarks]
    out["dim_c"] = int(world.dim_c)
    out["action_spaces"] = spaces
    out["observation_sizes"] = [int(env.observation_space(a).shape[0]) for a in agents]
    out["initial_state"] = _state(world, _memory(env_name, world, scen, extra), hexes=True)
    reset_obs = [raw.observe(a) for a in agents]
    assert all(o.dtype == np.float32 and o.shape == (n,)
               for o, n in zip(reset_obs, out["observation_sizes"]))
    out["reset_obs"] = [_floats(o) for o in reset_obs]
    rng = np.random.default_rng(opts["action_seed"])
    counter = Exercise(env_name, world, scen, np) if stats is not None else None
    steps = []
    t = 0
    while env.agents:
        t += 1
        acts, written = {}, []
        for a, sp in zip(agents, spaces):
            if "discrete" in sp:
                acts[a] = int(rng.integers(0, sp["discrete"]))
                written.append(acts[a])
            else:
                x = rng.random(sp["box"], dtype=np.float32)
                if wide:
                    x = x * np.float32(1.5) - np.float32(0.25)
                acts[a] = x
                written.append(_floats(x))
        if draws is not None:
            draws.log = []
        obs, rewards, terms, truncs, _ = env.step(acts)
        step = {"t": t, "actions": written}
        if draws is not None:
            step["draws"] = draws.log
        step["obs"] = [_floats(obs[a]) for a in agents]
        step["rewards"] = [float(rewards[a]) for a in agents]
        step["terminations"] = [bool(terms[a]) for a in agents]
        step["truncations"] = [bool(truncs[a]) for a in agents]
        step["state_after"] = _state(world, _memory(env_name, world, scen, extra))
        steps.append(step)
        if counter is not None:
            counter.step(step, acts)
    out["steps"] = steps
    env.close()
    if counter is not None:
        stats.update(counter.result(out))
    return out


def dumps(d):
    return json.dumps(d, separators=(",", ":"), allow_nan=False)


# ----------------------------------------------------------------------------------------------
# What an episode exercised (printed, not written)

class Exercise:
    def __init__(self, env_name, world, scen, np):
        self.env, self.world, self.scen, self.np = env_name, world, scen, np
        self.c = {}
        self.prev_mem = _memory(env_name, world, scen, {"direction": []}) \
            if env_name == "collect_treasure_v1" else None
        self.prev_order = None

    def add(self, key, n=1):
        if n:
            self.c[key] = self.c.get(key, 0) + n

    @staticmethod
    def touch(a, b):
        d = a.state.p_pos - b.state.p_pos
        return math.sqrt(float(d[0]) * float(d[0]) + float(d[1]) * float(d[1])) < a.size + b.size

    def step(self, step, acts):
        w, np = self.world, self.np
        ents = w.agents + w.landmarks
        contact = any(self.touch(a, b) for i, a in enumerate(ents) for b in ents[i + 1:]
                      if a.collide and b.collide and (a.movable or b.movable))
        self.add("contact_steps", contact)
        self.add("comm_steps", any(a.state.c.any() for a in w.agents))
        self.add("clipped_actions", sum(1 for x in acts.values() if isinstance(x, np.ndarray)
                                        and ((x < 0).any() or (x > 1).any())))
        self.add("speed_clamp_steps", any(
            a.max_speed is not None and abs(math.hypot(*a.state.p_vel) - a.max_speed)
            <= 1e-12 * a.max_speed for a in w.agents))
        if any(step["terminations"]):
            self.c["terminated_at"] = step["t"]
        self.add("draws", len(step.get("draws", [])))
        ag = w.agents
        if self.env == "simple_spread_v3":
            self.add("collision_steps", any(self.touch(a, b) for i, a in enumerate(ag)
                                            for b in ag[i + 1:]))
        if self.env in ("simple_tag_v3", "simple_world_comm_v3"):
            good = [a for a in ag if not a.adversary]
            adv = [a for a in ag if a.adversary]
            self.add("catch_steps", any(self.touch(g, a) for g in good for a in adv))
            self.add("bound_penalty_steps", any(abs(float(x)) >= 0.9 for g in good
                                                for x in g.state.p_pos))
            self.add("bound_exp_steps", any(abs(float(x)) >= 1.0 for g in good
                                            for x in g.state.p_pos))
            if self.env == "simple_world_comm_v3":
                self.add("food_steps", any(self.touch(g, f) for g in good for f in w.food))
                self.add("forest_steps", any(self.touch(a, f) for a in ag for f in w.forests))
        if self.env == "simple_push_v3":
            self.add("push_contact_steps", self.touch(ag[0], ag[1]))
        if self.env == "collect_treasure_v1":
            mem = step["state_after"]["memory"]
            cols = [a for a in ag if a.collector]
            self.add("collector_overlap_steps", any(self.touch(a, b) for i, a in enumerate(cols)
                                                    for b in cols[i + 1:]))
            self.add("pickups", sum(1 for x, y in zip(self.prev_mem["alive"], mem["alive"])
                                    if x == 1 and y == 0))
            self.add("respawns", sum(1 for x, y in zip(self.prev_mem["alive"], mem["alive"])
                                     if x == 0 and y == 1))
            self.add("deposits", sum(1 for x, y in zip(self.prev_mem["holding"],
                                                       mem["holding"]) if x >= 0 and y == -1))
            self.add("draw_steps", bool(step.get("draws")))
            self.prev_mem = mem
        nbr = getattr(self.scen, "num_agent_neighbors", None), \
            getattr(self.scen, "num_landmark_neighbors", None)
        if nbr != (None, None):
            from mpe2._mpe_utils.partial_observability import nearest_entities
            order = []
            for a in ag:
                others = [o for o in ag if o is not a]
                order.append([id(x) for x in nearest_entities(a, others, nbr[0] or len(others))])
                order.append([id(x) for x in nearest_entities(a, w.landmarks,
                                                              nbr[1] or len(w.landmarks))])
            self.add("neighbour_order_changes", self.prev_order is not None
                     and order != self.prev_order)
            self.prev_order = order

    def result(self, rec):
        r = {"steps": len(rec["steps"])}
        r.update(self.c)
        return r


# ----------------------------------------------------------------------------------------------
# The written set

def _e(env, label, seed, params=None, **opts):
    return {"env": env, "label": label, "seed": seed, "params": params or {}, "options": opts}


# Seeds other than the plan's (default 0, continuous 1, crowded 2, continuous_wide 3), chosen by
# scanning seeds 0..199 (600 for collect_treasure) for an episode that exercises what the variant
# is for; with the plan's seed it exercised (almost) nothing:
RESEEDED = {
    ("simple_spread_v3", "crowded"): 129,  # seed 2: 1 step with a collision; 129: 6
    ("simple_world_comm_v3", "crowded"): 67,  # seed 2: no food touched; 67: food, catches, |x|>=1
    ("simple_push_v3", "crowded"): 38,  # seed 2: the two agents never touch; 38: 6 steps
    ("collect_treasure_v1", "default"): 15,  # seed 0: no pickup; 15: 4 pickups, 1 deposit
    ("collect_treasure_v1", "continuous"): 69,  # seed 1: 1 respawn only; 69: pickup + deposit
    ("collect_treasure_v1", "crowded"): 100,  # seed 2: no pickup; 100: 2 pickups, 1 deposit
    ("collect_treasure_v1", "continuous_wide"): 40,  # seed 3: no pickup; 40: 4 pickups
}


def episodes():
    """The reference set: dicts of env, label, seed, params (overrides), options, file."""
    C = {"continuous_actions": True}
    out = []
    for env in SCENARIOS:
        seed = {k: RESEEDED.get((env, k), s) for k, s in
                (("default", 0), ("continuous", 1), ("crowded", 2), ("continuous_wide", 3))}
        out.append(_e(env, "default", seed["default"]))
        out.append(_e(env, "continuous", seed["continuous"], C))
        if env not in ("simple_v3", "simple_crypto_v3", "simple_reference_v3",
                       "simple_speaker_listener_v4"):
            out.append(_e(env, "crowded", seed["crowded"], start="crowd"))
        out.append(_e(env, "continuous_wide", seed["continuous_wide"], C, wide=True))
    out += [
        _e("simple_v3", "max_cycles10", 4, {"max_cycles": 10}),
        _e("simple_spread_v3", "N4_lr0.3_nbr2x2", 4,
           {"N": 4, "local_ratio": 0.3, "num_agent_neighbors": 2, "num_landmark_neighbors": 2}),
        # more neighbours asked for than there are: zero padding
        _e("simple_spread_v3", "N2_nbr3x3_padded", 5,
           {"N": 2, "num_agent_neighbors": 3, "num_landmark_neighbors": 3}),
        # seed 23: 5 steps with collisions (their penalty is off at stage 0)
        _e("simple_spread_v3", "curriculum0_crowded", 23, {"curriculum": True}, start="crowd",
           curriculum_stage=0),
        # no seed in 0..199 (N = 3) or 0..399 (N = 2) terminates, crowded; N = 1 seed 13
        # terminates at t = 17; terminate_on_targets (N = 3) terminates at t = 1
        _e("simple_spread_v3", "N1_terminate_crowded", 13, {"N": 1, "terminate_on_success": True},
           start="crowd"),
        _e("simple_spread_v3", "terminate_on_targets", 7, {"terminate_on_success": True},
           start="on_targets"),
        _e("simple_tag_v3", "good2_adv4_obs3_nbr3x1", 4,
           {"num_good": 2, "num_adversaries": 4, "num_obstacles": 3, "num_agent_neighbors": 3,
            "num_landmark_neighbors": 1}),
        # seed 146: the prey is caught at t = 20 (many seeds catch it at t = 1 already); the
        # stage asked for, 1, is ignored by MPE2 (see curriculum_stage)
        _e("simple_tag_v3", "curriculum_set1_terminate_crowded", 146,
           {"curriculum": True, "terminate_on_success": True}, start="crowd", curriculum_stage=1),
        _e("simple_adversary_v3", "N3_nbr2x2", 4,
           {"N": 3, "num_agent_neighbors": 2, "num_landmark_neighbors": 2}),
        # seed 247: food, forest, catches and |x| >= 1 (seed 4: no agent in the forest)
        _e("simple_world_comm_v3", "good3_adv3_obs2_food3_forest1", 247,
           {"num_good": 3, "num_adversaries": 3, "num_obstacles": 2, "num_food": 3,
            "num_forests": 1}),
        # seed 59: 2 pickups (seed 4: none)
        _e("collect_treasure_v1", "c3_d3_t4", 59,
           {"num_collectors": 3, "num_deposits": 3, "num_treasures": 4}),
        # random actions pick up at most 2 treasures in 60 steps at 3/3/4 (seeds 0..599): the
        # collectors start on treasures; seed 155: 4 pickups, 4 respawns, 2 deposits
        _e("collect_treasure_v1", "c3_d3_t4_cycles60_on_targets", 155,
           {"num_collectors": 3, "num_deposits": 3, "num_treasures": 4, "max_cycles": 60},
           start="on_targets"),
        # An agent that says nothing (an all-zero word): MPE2's rewards skip it.
        _e("simple_crypto_v3", "continuous_wide_eve_silent", 154, C, wide=True),
        _e("simple_crypto_v3", "continuous_wide_bob_silent", 176, C, wide=True),
        # success (every agent within 0.05 of its target) is out of reach of random actions
        _e("simple_formation_v1", "N6_terminate", 4, {"N": 6, "terminate_on_success": True}),
        _e("simple_formation_v1", "N6_terminate_on_targets", 5,
           {"N": 6, "terminate_on_success": True}, start="on_targets"),
        _e("simple_line_v1", "N3", 4, {"N": 3}),
        _e("simple_line_v1", "N1", 5, {"N": 1}),
        _e("simple_line_v1", "terminate_on_targets", 6, {"terminate_on_success": True},
           start="on_targets"),
    ]
    order = {name: i for i, name in enumerate(SCENARIOS)}
    out.sort(key=lambda e: order[e["env"]])  # stable: per scenario, in the order above
    for e in out:
        e["file"] = f"{e['env']}_{e['label']}_seed{e['seed']}.json"
    return out


EXPECT = {
    ("simple_spread_v3", "crowded"): ("collision_steps",),
    ("simple_spread_v3", "curriculum0_crowded"): ("collision_steps",),
    ("simple_tag_v3", "crowded"): ("catch_steps",),
    ("simple_tag_v3", "good2_adv4_obs3_nbr3x1"): ("bound_exp_steps",),
    ("simple_tag_v3", "curriculum_set1_terminate_crowded"): ("terminated_at", "catch_steps"),
    ("simple_world_comm_v3", "crowded"): ("food_steps", "catch_steps"),
    ("simple_world_comm_v3", "good3_adv3_obs2_food3_forest1"): ("food_steps", "forest_steps"),
    ("simple_push_v3", "crowded"): ("push_contact_steps",),
    ("simple_spread_v3", "N1_terminate_crowded"): ("terminated_at",),
    ("collect_treasure_v1", "crowded"): ("collector_overlap_steps",),
    ("collect_treasure_v1", "c3_d3_t4_cycles60_on_targets"): ("deposits",),
}


def expected(e):
    """What an episode of the set must exercise (a stats key that must be nonzero)."""
    env, label = e["env"], e["label"]
    out = list(EXPECT.get((env, label), ()))
    if e["options"].get("wide"):
        out.append("clipped_actions")
    if env == "collect_treasure_v1":
        out += ["pickups", "draws"]
    if "crowded" in label and e["params"].get("N") != 1 and env in (
            "simple_spread_v3", "simple_tag_v3", "simple_world_comm_v3", "simple_push_v3",
            "simple_formation_v1", "simple_line_v1"):
        out.append("contact_steps")
    if "on_targets" in label and env != "collect_treasure_v1":
        out.append("terminated_at")
    if env in ("simple_world_comm_v3", "simple_crypto_v3", "simple_reference_v3",
               "simple_speaker_listener_v4"):
        out.append("comm_steps")
    if "nbr" in label:
        out.append("neighbour_order_changes")
    return out


def _select(names):
    if not names:
        return list(SCENARIOS)
    picked = []
    for n in names:
        hits = [s for s in SCENARIOS if s == n or s.rsplit("_", 1)[0] == n]
        if not hits:
            raise SetupError(f"unknown scenario {n!r}; known: {', '.join(SCENARIOS)}")
        picked += [h for h in hits if h not in picked]
    return picked


# ----------------------------------------------------------------------------------------------
# --verify: the file alone determines the episode

def _colors_from_memory(np, env_name, world, mem):
    """Sets what the reset derives from its draws beyond positions (goals, colors, types)."""
    ag, lm = world.agents, world.landmarks
    if env_name == "simple_speaker_listener_v4":
        ag[0].goal_a, ag[0].goal_b = ag[1], lm[mem["goal"][0]]
        ag[1].color = ag[0].goal_b.color + np.array([0.45, 0.45, 0.45])
    elif env_name == "simple_reference_v3":
        ag[0].goal_a, ag[0].goal_b = ag[1], lm[mem["goal"][0]]
        ag[1].goal_a, ag[1].goal_b = ag[0], lm[mem["goal"][1]]
        for a in ag:
            a.goal_a.color = a.goal_b.color
    elif env_name == "simple_push_v3":
        goal = lm[mem["goal"][0]]
        for a in ag:
            a.goal_a = goal
            a.color = np.array([0.75, 0.25, 0.25]) if a.adversary else np.array([0.25, 0.25, 0.25])
            if not a.adversary:
                a.color[goal.index + 1] += 0.5
    elif env_name == "simple_adversary_v3":
        for a in ag:
            a.goal_a = lm[mem["goal"][0]]
    elif env_name == "simple_crypto_v3":
        goal = lm[mem["goal"][0]]
        for a in ag:
            a.goal_a = goal
        ag[1].color = goal.color
        ag[2].key = lm[mem["key"][0]].color
    elif env_name == "collect_treasure_v1":
        cols = [a for a in ag if a.collector]
        for a, h in zip(cols, mem["holding"]):
            a.holding = None if h < 0 else h
        for x, ty, al in zip(lm, mem["type"], mem["alive"]):
            x.type, x.alive = ty, bool(al)
            x.color = world.treasure_colors[ty].copy()


def verify(path, peer=None):
    """Re-runs a file's episode in MPE2 from the file's content alone; returns mismatches."""
    peer = _peer(peer)
    np = peer.np
    with open(path) as f:
        ref = json.load(f)
    env_name, p = ref["env"], ref["params"]
    module = peer.modules[env_name]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = module.parallel_env(**p)
    raw = env.unwrapped
    if p.get("curriculum"):
        raw.set_curriculum_stage(ref["curriculum_stage"])
    env.reset(seed=ref["seed"] + 7919)  # a different reset: everything must come from the file
    world, scen = raw.world, raw.scenario
    init = ref["initial_state"]
    mem = init["memory"]
    for a, pos, vel, c in zip(world.agents, init["agent_pos"], init["agent_vel"], init["agent_c"]):
        a.state.p_pos = np.array(pos, dtype=np.float64)
        a.state.p_vel = np.array(vel, dtype=np.float64)
        a.state.c = np.array(c, dtype=np.float64)
    for x, pos in zip(world.landmarks, init["landmark_pos"]):
        x.state.p_pos = np.array(pos, dtype=np.float64)
    _colors_from_memory(np, env_name, world, mem)
    if env_name == "simple_line_v1":
        d = np.array(mem["direction"], dtype=np.float64)
        sep = _ideal_sep(len(world.agents))
        scen._expected_positions = [world.landmarks[0].state.p_pos + i * sep * d
                                    for i in range(len(world.agents))]
    replay = None
    if env_name == "collect_treasure_v1":
        replay = DrawReplay(np)
        world._np_random = replay
    agents = ref["agents"]
    found = []

    def cmp(what, a, b):
        if dumps(a) != dumps(b):
            found.append(what)

    cmp("reset_obs", ref["reset_obs"], [_floats(raw.observe(a)) for a in agents])
    n = 0
    while env.agents:
        if n >= len(ref["steps"]):
            found.append("more steps than the file")
            break
        s = ref["steps"][n]
        n += 1
        acts = {}
        for a, sp, x in zip(agents, ref["action_spaces"], s["actions"]):
            acts[a] = x if "discrete" in sp else np.array(x, dtype=np.float32)
        if replay is not None:
            replay.queue = list(s["draws"])
        obs, rewards, terms, truncs, _ = env.step(acts)
        if replay is not None and replay.queue:
            found.append(f"t={n} draws left over")
        cmp(f"t={n} obs", s["obs"], [_floats(obs[a]) for a in agents])
        cmp(f"t={n} rewards", s["rewards"], [float(rewards[a]) for a in agents])
        cmp(f"t={n} terminations", s["terminations"], [bool(terms[a]) for a in agents])
        cmp(f"t={n} truncations", s["truncations"], [bool(truncs[a]) for a in agents])
        mem_now = _memory(env_name, world, scen, {"direction": mem.get("direction", [])})
        cmp(f"t={n} state_after", s["state_after"], _state(world, mem_now))
    if n != len(ref["steps"]):
        found.append(f"episode ended after {n} of {len(ref['steps'])} steps")
    env.close()
    return found


# ----------------------------------------------------------------------------------------------

def _show_stats(st):
    keys = [k for k in st if k != "steps"]
    return f"{st['steps']} steps" + "".join(f", {k} {st[k]}" for k in keys)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--peer", help="colon-separated path reaching mpe2/, pettingzoo/, gymnasium/")
    ap.add_argument("--out-dir", help="write the reference files here")
    ap.add_argument("--scenario", action="append", default=[], help="only this scenario "
                    "(repeatable; e.g. simple_tag or simple_tag_v3)")
    ap.add_argument("--list", action="store_true", help="print the file names and stop")
    ap.add_argument("--verify", nargs="+", metavar="FILE", help="re-run these files' episodes in "
                    "MPE2 from the files alone and compare bit for bit")
    ap.add_argument("--mpe2-git", help=f"MPE2's commit for versions.mpe2_git when the peer is not "
                    f"a git work tree (default: git rev-parse there, else {MPE2_GIT[:7]}, the "
                    f"tested commit)")
    ap.add_argument("--numpy-simd", choices=("libm", "native"), default="libm",
                    help="libm (default): numpy's AVX-512 loops off; native: as the CPU has them")
    args = ap.parse_args(argv)
    try:
        chosen = _select(args.scenario)
        todo = [e for e in episodes() if e["env"] in chosen]
        if args.list:
            for e in todo:
                print(e["file"])
            return 0
        if not args.peer:
            raise SetupError("--peer PATH is needed (or --list)")
        if not args.out_dir and not args.verify:
            raise SetupError("nothing to do: give --out-dir DIR and/or --verify FILE ...")
        peer = load_peer(args.peer, args.mpe2_git, args.numpy_simd)
        assumed = peer.versions["mpe2_git"] is None
        if assumed:
            peer.versions["mpe2_git"] = MPE2_GIT
    except SetupError as e:
        print(f"mpe2_episodes: {e}", file=sys.stderr)
        return 2
    print(f"MPE2 peer: {json.dumps(peer.versions)}"
          + ("; pygame replaced by a stand-in" if peer.pygame_stand_in else ""))
    if assumed:
        print(f"  (the peer's MPE2 is not a git work tree: mpe2_git {MPE2_GIT[:7]}, the tested "
              f"commit, assumed; --mpe2-git to say otherwise)")
    ok = True
    if args.out_dir:
        os.makedirs(args.out_dir, exist_ok=True)
        total = 0
        for e in todo:
            st = {}
            rec = record(e["env"], e["params"], e["seed"], e["options"], peer=peer, stats=st)
            text = dumps(rec)
            path = os.path.join(args.out_dir, e["file"])
            with open(path, "w") as f:
                f.write(text)
            total += len(text)
            missing = [k for k in expected(e) if not st.get(k)]
            print(f"  {e['file']}: {len(text)} bytes; {_show_stats(st)}"
                  + (f"; EXERCISES NO {', '.join(missing)} (change its seed?)" if missing else ""))
        print(f"{len(todo)} files, {total} bytes, in {args.out_dir}")
    for path in args.verify or []:
        try:
            found = verify(path, peer)
        except (AssertionError, KeyError, ValueError, IndexError, TypeError) as e:
            found = [f"replay failed: {type(e).__name__}: {e}"]
        ok = ok and not found
        print(f"  verify {path}: " + ("equal" if not found else
                                      f"{len(found)} MISMATCHES: {', '.join(found[:6])}"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
