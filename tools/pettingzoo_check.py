#!/usr/bin/env python3
"""Opt-in check of coral.mpe against PettingZoo's own test suite (not run by CI; issue 27).

  /usr/bin/python3 tools/pettingzoo_check.py PEER_PATH [--build BUILD] [--module NAME ...]
                                             [--cycles N] [--defaults-only] [--json]

PEER_PATH (colon separated) must reach the package folders of PettingZoo (pettingzoo/) and
Gymnasium (gymnasium/), e.g. the roots of their source trees:
PEERS/PettingZoo:PEERS/Gymnasium (PEERS: where they were fetched). BUILD (default: the repository's
build/) is the build folder whose python/ holds the package coral. With pettingzoo and gymnasium
importable, coral's environments subclass their base classes and use gymnasium's spaces, so
PettingZoo's tests see them as they see MPE2's. Debian's /usr/bin/python3 (numpy, pygame) runs
it; "human" rendering opens its window on SDL's dummy driver unless SDL_VIDEODRIVER is set.

For every coral.mpe module (or those of --module) and every option combination of
python/tests/mpe_cases.py (the defaults and the options that change shapes; --defaults-only: the
defaults), it runs PettingZoo's
- api_test(env(**options), num_cycles=N)                      (N: --cycles, default 200)
- parallel_api_test(parallel_env(**options), num_cycles=N)
- seed_test(lambda: env(**options), N) and parallel_seed_test(lambda: parallel_env(**options), N)
- max_cycles_test(a module whose parallel_env and env take the options; not with
  terminate_on_success=True, whose random episodes may end before max_cycles)
- render_test(lambda render_mode: env(render_mode=render_mode, **options))   ("human" and
  "rgb_array", the metadata's render_modes)
- state_test(env(**options), parallel_env(**options))
and prints one line per test: "ok", "ok (warned: ...)" with the distinct warnings PettingZoo
raised, "FAIL: <error>" or "skip: <why>" (a scenario whose C++ port is not built yet), then a
table per module. Exit status: 0 when nothing failed, 1 otherwise, 2 on a usage or setup error
(PEER_PATH does not import pettingzoo and gymnasium, or BUILD has no coral).
"""
import argparse
import json
import os
import sys
import traceback
import types
import warnings

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
TESTS = ("api_test", "parallel_api_test", "seed_test", "parallel_seed_test", "max_cycles_test",
         "render_test", "state_test")


# Why max_cycles_test does not run with terminate_on_success=True.
EARLY_END = ("max_cycles_test requires every episode to last max_cycles, and with "
             "terminate_on_success a random episode may succeed first (MPE2's own simple_tag_v3 "
             "with curriculum=True, terminate_on_success=True fails it about 1 time in 10)")


class SetupError(Exception):
    pass


def load(peer_path, build):
    """Imports pettingzoo and gymnasium from peer_path, then coral from build; the coral.mpe
    package and mpe_cases (python/tests)."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    for path in reversed([p for p in peer_path.split(os.pathsep) if p]):
        sys.path.insert(0, os.path.abspath(path))
    try:
        import gymnasium  # noqa: F401
        import pettingzoo  # noqa: F401
        import pettingzoo.test  # noqa: F401
    except ImportError as error:
        raise SetupError(f"cannot import pettingzoo and gymnasium from {peer_path!r}: {error}")
    package = os.path.join(os.path.abspath(build), "python")
    if not os.path.isdir(os.path.join(package, "coral")):
        raise SetupError(f"{package} has no package coral: build it (the _coral target) first")
    sys.path.insert(0, package)
    sys.path.insert(0, os.path.join(ROOT, "python", "tests"))
    import coral.mpe  # noqa: E402 (after pettingzoo and gymnasium are importable)
    from coral import _api, spaces
    if not (_api.PETTINGZOO and _api.GYMNASIUM and spaces.GYMNASIUM):
        raise SetupError("coral did not pick up pettingzoo and gymnasium (is another coral "
                         "first on the path?)")
    import mpe_cases
    return coral.mpe, mpe_cases


def runs(module, options, cycles):
    """(test name, function running it) for one module and option combination."""
    from pettingzoo.test import (api_test, max_cycles_test, parallel_api_test, parallel_seed_test,
                                 render_test, seed_test, state_test)

    def env(**more):
        return module.env(**{**options, **more})

    def parallel_env(**more):
        return module.parallel_env(**{**options, **more})

    as_module = types.SimpleNamespace(env=env, parallel_env=parallel_env)
    return [
        ("api_test", lambda: api_test(env(), num_cycles=cycles)),
        ("parallel_api_test", lambda: parallel_api_test(parallel_env(), num_cycles=cycles)),
        ("seed_test", lambda: seed_test(env, num_cycles=cycles)),
        ("parallel_seed_test", lambda: parallel_seed_test(parallel_env, num_cycles=cycles)),
        ("max_cycles_test", lambda: max_cycles_test(as_module)),
        ("render_test", lambda: render_test(lambda render_mode=None: env(render_mode=render_mode))),
        ("state_test", lambda: state_test(env(), parallel_env())),
    ]


def attempt(check):
    """("ok" | "FAIL", detail, warnings) of running check()."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            with open(os.devnull, "w") as quiet:  # PettingZoo's tests print their progress
                saved, sys.stdout = sys.stdout, quiet
                try:
                    check()
                finally:
                    sys.stdout = saved
            outcome, detail = "ok", ""
        except Exception as error:  # noqa: BLE001 (every failure of a foreign test is reported)
            outcome = "FAIL"
            detail = f"{type(error).__name__}: {error}\n{traceback.format_exc(limit=-3)}"
    seen = sorted({str(w.message).splitlines()[0] for w in caught})
    return outcome, detail, seen


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("peer", help="PYTHONPATH of PettingZoo and Gymnasium (colon separated)")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"),
                        help="the build folder (its python/ has coral)")
    parser.add_argument("--module", action="append", default=[],
                        help="a coral.mpe module (repeatable; default: all)")
    parser.add_argument("--cycles", type=int, default=200, help="num_cycles of the tests")
    parser.add_argument("--defaults-only", action="store_true",
                        help="only each module's default options")
    parser.add_argument("--json", action="store_true", help="one JSON line per test instead")
    args = parser.parse_args()
    try:
        mpe, cases = load(args.peer, args.build)
    except SetupError as error:
        print(f"pettingzoo_check: {error}", file=sys.stderr)
        return 2
    modules = args.module or list(cases.MPE2_SPACES)
    unknown = [m for m in modules if m not in cases.MPE2_SPACES]
    if unknown:
        print(f"pettingzoo_check: no module {unknown[0]!r}; coral.mpe's: "
              f"{', '.join(cases.MPE2_SPACES)}", file=sys.stderr)
        return 2
    table = {m: {t: [0, 0, 0] for t in TESTS} for m in modules}  # passed, failed, skipped
    failures = 0
    for name in modules:
        module = getattr(mpe, name)
        combos = [options for options, _, _ in cases.MPE2_SPACES[name]]
        for options in combos[:1] if args.defaults_only else combos:
            label = cases.case_id((name, options))
            built = cases.built(name)
            for test, check in runs(module, options, args.cycles):
                if not built:
                    outcome, detail, seen = "skip", "coral's C++ port is not built yet", []
                elif test == "max_cycles_test" and options.get("terminate_on_success"):
                    outcome, detail, seen = "skip", EARLY_END, []
                else:
                    outcome, detail, seen = attempt(check)
                column = {"ok": 0, "FAIL": 1, "skip": 2}[outcome]
                table[name][test][column] += 1
                failures += outcome == "FAIL"
                if args.json:
                    print(json.dumps({"case": label, "test": test, "outcome": outcome,
                                      "detail": detail, "warnings": seen}), flush=True)
                    continue
                line = f"{outcome:4} {label} {test}"
                if outcome == "ok" and seen:
                    line += f" (warned: {'; '.join(seen)})"
                elif outcome != "ok":
                    line += f": {detail}"
                print(line, flush=True)
    if not args.json:
        print("\nmodule                        " + " ".join(f"{t:>18}" for t in TESTS))
        for name in modules:
            cells = []
            for test in TESTS:
                passed, failed, skipped = table[name][test]
                cells.append(f"{passed} ok" + (f" {failed} FAIL" if failed else "")
                             + (f" {skipped} skip" if skipped else ""))
            print(f"{name:30}" + " ".join(f"{c:>18}" for c in cells))
        print(f"pettingzoo_check: {failures} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
