"""What every `apps/*_cli_test.py` shares: the coral binary and the data folder from argv, and a
runner that fails the test with coral's stderr when a command that should succeed does not."""
import os
import subprocess
import sys
import unittest

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"
DATA = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
# The sanitizer of the build under test ("address", "thread" or ""; apps/CMakeLists.txt sets it).
SANITIZER = os.environ.get("CORAL_SANITIZER", "")


def coral(*args, check=True, timeout=600, input=None):
    """Runs `coral ARGS`; with `check`, a non-zero exit status fails with coral's stderr."""
    proc = subprocess.run([CORAL, *args], capture_output=True, text=True, timeout=timeout, input=input)
    if check and proc.returncode != 0:
        raise AssertionError(f"coral {' '.join(args)} exited {proc.returncode}: {proc.stderr}")
    return proc


def sh(*args, timeout=600):
    """Runs a program (not coral) and returns its result, output captured as text."""
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout)


def dpkg_install(deb, root, *force):
    """Installs the package `deb` with dpkg into `root`, an empty scratch root made here: a dpkg
    database and nothing else, so the dependencies are not there (--force-depends; they are
    checked by reading them). `force`: further dpkg --force- options. Returns dpkg's result."""
    for d in ("var/lib/dpkg/info", "var/lib/dpkg/updates"):
        os.makedirs(os.path.join(root, d))
    open(os.path.join(root, "var/lib/dpkg/status"), "w").close()
    return sh("dpkg", f"--root={root}", "--force-depends", "--force-script-chrootless",
              *(f"--force-{f}" for f in force), "-i", deb)


def children(parent):
    """(pid, argv as bytes) of every process whose parent is `parent`, read from /proc."""
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                args = f.read().split(b"\0")
        except OSError:
            continue
        if ppid == parent:
            yield int(entry), args


def main():
    """unittest.main without coral's own arguments."""
    unittest.main(argv=[sys.argv[0], "-v"])
