"""Where the tests find the repository's data and the build's coral binary (ctest sets
CORAL_DATA_DIR and CORAL_BUILD_DIR; by hand they default to the repository's data/ and build/),
and the package itself (PYTHONPATH=build/python)."""
import os
import pathlib
import subprocess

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

    def run(*args):
        return subprocess.run([str(binary), *map(str, args)], check=True, capture_output=True,
                              text=True, timeout=600)

    return run
