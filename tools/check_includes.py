#!/usr/bin/env python3
"""Checks the module dependency rule of DESIGN.md: a module includes only itself and the
modules it may use. Prints every offending include; exits 1 if there is any."""
import pathlib
import re
import sys

ALLOWED = {
    "core": set(),
    "rl": {"core"},
    "envs": {"rl", "core"},
    "policy": {"core"},
    "algos": {"rl", "envs", "policy", "core"},
    "viz": {"core"},
    "acl": {"core"},
    "platform": {"acl", "core"},
    "net": {"core"},
    "transport": {"platform", "acl", "net", "core"},
    "robots": {"platform", "acl", "policy", "core"},
    "web": {"platform", "acl", "net", "core"},
    "python": {"rl", "envs", "policy", "acl", "viz", "core"},
    "apps": None,  # everything
    "bench": None,
    "tools": None,
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
bad = []
for module, allowed in ALLOWED.items():
    if allowed is None or not (root / module).is_dir():
        continue
    for path in (root / module).rglob("*"):
        if path.suffix not in (".h", ".cc"):
            continue
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if m and m.group(1) in ALLOWED and m.group(1) != module and m.group(1) not in allowed:
                bad.append(f"{path.relative_to(root)}:{number}: {module}/ may not include {m.group(1)}/")
for line in bad:
    print(line)
print(f"module dependencies: {len(bad)} violation(s)")
sys.exit(1 if bad else 0)
