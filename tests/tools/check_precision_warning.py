#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""ladle-solve warns, once and even with --quiet, when a case takes the experimental
mixed-precision pair terms (issue 18: their validation gate is not passed), and not otherwise.

  check_precision_warning.py LADLE_MESH LADLE_SOLVE SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile

mesh, solve, source = sys.argv[1:4]
case = open(os.path.join(source, "data", "cases", "seed-high-speed.toml")).read()
case = case.replace('file = "../molds/', f'file = "{source}/data/molds/')
failures = []
with tempfile.TemporaryDirectory() as tmp:
    for precision in ("double", "mixed"):
        text = case.replace('output = "../../out/seed-high-speed"', f'output = "{tmp}/{precision}"')
        text = text.replace("[solver]\n", f'[solver]\npair_precision = "{precision}"\n')
        path = os.path.join(tmp, precision + ".toml")
        open(path, "w").write(text)
        env = dict(os.environ, OMP_NUM_THREADS="1")
        subprocess.run([mesh, "--quiet", path], check=True, env=env, capture_output=True)
        p = subprocess.run([solve, "--quiet", "--end-time", "0.0003", path], env=env, capture_output=True, text=True)
        if p.returncode != 0:
            failures.append(f"{precision}: exit {p.returncode}: {p.stderr.strip()}")
            continue
        lines = [l for l in p.stderr.splitlines() if "pair_precision" in l]
        want = 1 if precision == "mixed" else 0
        if len(lines) != want or (want and not lines[0].startswith(f"ladle-solve: warning: {path}: ")):
            failures.append(f"{precision}: expected {want} warning line naming the case, got:\n{p.stderr}")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("precision warning: as expected")
