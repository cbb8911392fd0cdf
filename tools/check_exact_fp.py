#!/usr/bin/env python3
"""The MPE units stay exact whatever the flags elsewhere (ctest mpe_exact_fp).

  check_exact_fp.py CXX SOURCE_DIR "OPTION;OPTION…" FILE.cc…

Compiles each FILE with hostile flags first (-O3 -ffast-math -march=haswell -ffp-contract=fast,
as a user's CMAKE_CXX_FLAGS could put them) and the units' own options after them, as CMake
orders them, and checks that the object has no fused multiply-add instruction. As a control, the
same compile without the units' options must fail on envs/mpe/exact_fp.h's #error, so the check
sees what it claims to see."""
import os
import re
import subprocess
import sys
import tempfile

HOSTILE = ["-O3", "-ffast-math", "-march=haswell", "-ffp-contract=fast"]
FMA = re.compile(r"\bv?f(n?)m(add|sub)[0-9]{3}[sp][sd]\b")


def main():
    cxx, source_dir, options = sys.argv[1], sys.argv[2], sys.argv[3].split(";")
    files = sys.argv[4:]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in files:
            path = os.path.join(source_dir, name)
            obj = os.path.join(tmp, os.path.basename(name) + ".o")
            base = [cxx, "-std=c++20", "-I", source_dir, "-c", path, "-o", obj]
            control = subprocess.run(base[:1] + HOSTILE + base[1:], capture_output=True, text=True)
            if control.returncode == 0 or "without -ffast-math" not in control.stderr:
                failures.append(f"{name}: compiled with -ffast-math and without its options")
            built = subprocess.run(base[:1] + HOSTILE + options + base[1:], capture_output=True,
                                   text=True)
            if built.returncode != 0:
                failures.append(f"{name}: does not compile: {built.stderr[-2000:]}")
                continue
            listing = subprocess.run(["objdump", "-d", "--no-show-raw-insn", obj],
                                     capture_output=True, text=True, check=True).stdout
            fused = sorted({m.group(0) for m in FMA.finditer(listing)})
            if fused:
                failures.append(f"{name}: fused multiply-adds {fused} in the object")
            print(f"{name}: exact (no FMA under {' '.join(HOSTILE)} + {' '.join(options)})")
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
