#!/usr/bin/env python3
"""Checks that the repository stands alone: no source, script, build file or doc refers to files
outside it (a folder beside the checkout, a machine's absolute paths, CMake paths above the
project). Prints every offending line as FILE:LINE: TEXT; exits 1 if there is any."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
SKIP_DIRS = {".git", "data", "node_modules"}
SUFFIXES = {".h", ".cc", ".py", ".sh", ".txt", ".md", ".cmake", ".json", ".js", ".html", ".java", ""}
# Built from pieces so that this file does not match itself.
OUTSIDE = re.compile("|".join([
    r"\.\./" + "shared",                 # the spec folder beside a developer's checkout
    # the same folder named without the ../ (a help text pointing at a file a clone lacks)
    r"(?<![\w/.-])" + "shared" + r"/(data|SPEC|FIPA|DESIGN|MPE|STYLE|README)",
    r"(?<![\w.])/" + r"work/",           # a developer machine's absolute paths
    r"PROJECT_SOURCE_DIR\}/\.\.(/|\")",  # CMake reaching above the project
    r"CMAKE_SOURCE_DIR\}/\.\.(/|\")",
]))


def candidates():
    for path in root.rglob("*"):
        rel = path.relative_to(root)
        if any(part in SKIP_DIRS or part.startswith("build") for part in rel.parts[:-1]):
            continue
        if rel.parts == (".git",):  # a git worktree's .git is a file naming the main checkout
            continue
        if path.is_file() and (path.suffix in SUFFIXES or path.name in {"Makefile", "run", "setup", "demo"}):
            yield path, rel


bad = []
for path, rel in candidates():
    try:
        text = path.read_text(encoding="utf-8")
    except (UnicodeDecodeError, OSError):
        continue
    for number, line in enumerate(text.splitlines(), 1):
        if OUTSIDE.search(line):
            bad.append(f"{rel}:{number}: {line.strip()}")
for line in bad:
    print(line)
if bad:
    print(f"{len(bad)} reference(s) to files outside the repository; copy what is needed into data/",
          file=sys.stderr)
sys.exit(1 if bad else 0)
