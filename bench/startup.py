#!/usr/bin/env python3
"""Start-up time and peak resident memory of coral's commands (issue 26), side by side with a
baseline binary in the same run: by default coral-vision beside coral, which links what every
command linked before the split (OpenCV and all it pulls in); give another (e.g. a coral built
from an earlier commit) as the second argument. Each command runs REPEATS times, interleaved
(coral, baseline, coral, …); per command: median wall time and median peak RSS (ru_maxrss of
that one child, os.wait4), and their ratio. Also `import coral` in Python (the module links no
OpenCV either way).
Usage: bench/startup.py BUILD [BASELINE] [REPEATS]"""
import os
import re
import statistics
import subprocess
import sys
import time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
coral = os.path.join(build, "coral")
baseline = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] else os.path.join(build, "coral-vision")
repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 20
MESSAGE = b"(inform :sender (agent-identifier :name a@p) :receiver (set (agent-identifier :name b@p)) :content \"hello\")\n"


def once(argv, stdin):
    start = time.perf_counter()
    p = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    p.stdin.write(stdin)
    p.stdin.close()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(argv)} exited {p.returncode}")
    return wall, usage.ru_maxrss / 1024.0


def measure(args, stdin=b""):
    runs = {coral: [], baseline: []}
    for _ in range(repeats):
        for binary in (coral, baseline):
            runs[binary].append(once([binary, *args], stdin))
    return {b: (statistics.median(w for w, _ in r) * 1000, statistics.median(m for _, m in r)) for b, r in runs.items()}


def subcommands():
    text = subprocess.run([coral, "--help"], capture_output=True, text=True, check=True).stdout
    top = re.findall(r"^  ([a-z]+) ", text.split("Subcommands:")[1], re.M)
    out = []
    for name in top:
        sub = subprocess.run([coral, name, "--help"], capture_output=True, text=True).stdout
        inner = re.findall(r"^  ([a-z-]+) ", sub.split("Subcommands:")[1], re.M) if "Subcommands:" in sub else []
        out += [[name, s, "--help"] for s in inner] or [[name, "--help"]]
    return out


cases = [(["--version"], b""), (["acl", "parse"], MESSAGE)] + [(c, b"") for c in subcommands()]
print(f"coral: {coral}; baseline: {baseline}; median of {repeats} runs each, interleaved\n")
print("| command | coral ms | baseline ms | ratio | coral peak RSS MB | baseline peak RSS MB |")
print("|---|---:|---:|---:|---:|---:|")
for args, stdin in cases:
    m = measure(args, stdin)
    (cw, cm), (bw, bm) = m[coral], m[baseline]
    print(f"| coral {' '.join(args)} | {cw:.1f} | {bw:.1f} | {bw / cw:.1f}× | {cm:.1f} | {bm:.1f} |", flush=True)

python = "/usr/bin/python3"
env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
imports = []
for _ in range(repeats):
    start = time.perf_counter()
    subprocess.run([python, "-c", "import coral"], env=env, check=True)
    imports.append((time.perf_counter() - start) * 1000)
print(f"\n`{python} -c 'import coral'`: {statistics.median(imports):.1f} ms (median of {repeats})")
