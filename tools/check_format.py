#!/usr/bin/env python3
"""The C++ sources as .clang-format says: lists every *.h and *.cc outside build folders and runs
clang-format on them. `check_format.py ROOT` prints the files that are not formatted and exits 1
if there is any (a test of `make test`); `check_format.py ROOT --fix` formats them in place (what
`make format` runs)."""
import pathlib
import shutil
import subprocess
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else ".").resolve()
fix = "--fix" in sys.argv
tool = shutil.which("clang-format") or shutil.which("clang-format-14")
if not tool:
    print("clang-format is not installed (scripts/setup installs it)", file=sys.stderr)
    sys.exit(1)
files = sorted(str(p) for p in root.rglob("*") if p.suffix in (".h", ".cc") and p.is_file()
               and not any(part.startswith("build") or part in (".git", "node_modules")
                           for part in p.relative_to(root).parts[:-1]))
if fix:
    subprocess.run([tool, "-i", *files], check=True)
    sys.exit(0)
# One run over every file; each place to change is reported as "FILE:LINE:COL: error: …".
report = subprocess.run([tool, "--dry-run", "--Werror", *files], capture_output=True, text=True).stderr
bad = sorted({str(pathlib.Path(line.split(":", 1)[0]).relative_to(root))
              for line in report.splitlines() if ": error: " in line and line.split(":", 1)[0] in files})
for f in bad:
    print(f"{f}: not formatted as .clang-format says")
if bad:
    print(f"{len(bad)} of {len(files)} files not formatted; run `make format`", file=sys.stderr)
sys.exit(1 if bad else 0)
