"""Where the tests find the repository's data and the build's coral binary (ctest sets
CORAL_DATA_DIR and CORAL_BUILD_DIR; by hand they default to the repository's data/ and build/),
and the package itself (PYTHONPATH=build/python). With the module of an ASan build, the session
ends with LeakSanitizer's check of coral's own allocations (pytest_sessionfinish below)."""
import ctypes
import os
import pathlib
import re
import subprocess
import sys
import tempfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("CORAL_DATA_DIR", ROOT / "data"))
BUILD = pathlib.Path(os.environ.get("CORAL_BUILD_DIR", ROOT / "build"))


@pytest.fixture(scope="session")
def data_dir():
    return DATA


@pytest.fixture(scope="session")
def coral_cli():
    """Runs the coral binary of the build (what wrote the policy files the tests load)."""
    binary = BUILD / "coral"
    assert binary.exists(), f"{binary} is missing: build it with `make build`"

    # The interpreter's own leak check at exit is off under ASan (python/CMakeLists.txt); the
    # binary, an instrumented program, checks its own as usual.
    env = dict(os.environ)
    if INTERPRETER_ONLY_LSAN_OPTION in env.get("LSAN_OPTIONS", ""):
        env["LSAN_OPTIONS"] = env["LSAN_OPTIONS"].replace(INTERPRETER_ONLY_LSAN_OPTION, "")

    def run(*args):
        return subprocess.run([str(binary), *map(str, args)], check=True, capture_output=True,
                              text=True, timeout=600, env=env)

    return run


# What python/CMakeLists.txt appends to LSAN_OPTIONS for the Python suites of an ASan build.
INTERPRETER_ONLY_LSAN_OPTION = ":leak_check_at_exit=0"


def coral_leaks():
    """LeakSanitizer's report of the memory that nothing points to now, kept to the leaks whose
    allocation went through coral's code (a frame in the compiled module or in the repository's
    sources): one text block per leak; none when coral lost nothing."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile(mode="w+") as report:
        os.dup2(report.fileno(), 2)  # LeakSanitizer writes its report to file descriptor 2
        try:
            # The ASan runtime is loaded first (LD_PRELOAD), so its entry points are global.
            ctypes.CDLL(None).__lsan_do_recoverable_leak_check()
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        report.seek(0)
        blocks = report.read().split("\n\n")
    ours = (f"{ROOT}/", "/_coral.cpython")
    return [block for block in blocks if re.match(r"(Direct|Indirect) leak of", block)
            and any(mark in block for mark in ours)]


def pytest_sessionfinish(session, exitstatus):
    """With the module of an ASan build (coral._coral.sanitizer == "address"), LeakSanitizer looks
    for lost memory at the end of the session, while the interpreter still holds everything it
    uses, and the session fails if coral's code allocated some of it (the leaks are printed).

    The interpreter's own check at exit is off for these suites (python/CMakeLists.txt): Python
    leaves memory behind at exit by design. Even before, its memory is not all where LeakSanitizer
    looks (the frames of the running functions live in pages of Python's own), so the report is
    kept to coral's allocations. With PYTHONMALLOC=malloc, as ctest runs the suites, every Python
    object is in LeakSanitizer's sight."""
    try:
        from coral import _coral
    except ImportError:
        return
    if getattr(_coral, "sanitizer", "") != "address":
        return
    leaks = coral_leaks()
    if leaks:
        sys.stderr.write("LeakSanitizer: memory coral allocated and lost during the session:\n\n" +
                         "\n\n".join(leaks) + "\n")
        session.exitstatus = pytest.ExitCode.TESTS_FAILED
