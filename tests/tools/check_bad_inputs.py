#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs the bad-input corpus (tests/data/bad, see make_corpus.py) through the three programs.

  check_bad_inputs.py LADLE_MESH LADLE_SOLVE LADLE_POST CORPUS_DIR [NAME ...]

Each case folder is copied to a temporary folder and its program run on the copy's case.toml
(absolute path); a folder with a mesh_first.toml has ladle-mesh run on that first. Checked: the exit code, that stderr is exactly the one expected line (@DIR@ is
the copy's folder, @MEM@ the physical memory in GB, "%.3g"), and that a refused input (exit
code != 0) left no new file or folder behind, that an accepted one (exit code 0: a repair with a
warning) wrote its output, and that no run left a *.tmp.* file.
"""
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor


def snapshot(root):
    found = set()
    for dirpath, dirnames, filenames in os.walk(root):
        for n in dirnames + filenames:
            found.add(os.path.relpath(os.path.join(dirpath, n), root))
    return found


def physical_memory_gb():
    return "%.3g" % (os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE") / 1e9)


def run_case(programs, corpus, tmp_root, row):
    name, program, code, expected = row
    work = os.path.join(tmp_root, name)
    shutil.copytree(os.path.join(corpus, name), work, symlinks=True)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    # A case that needs an earlier stage's output (a mesh of other settings) carries the
    # case that makes it: meshed first, before the snapshot of what exists.
    mesh_first = os.path.join(work, "mesh_first.toml")
    if os.path.exists(mesh_first):
        m = subprocess.run([programs["ladle-mesh"], mesh_first], cwd=work, env=env, stdin=subprocess.DEVNULL,
                           capture_output=True, text=True, timeout=60)
        if m.returncode != 0:
            return [f"{name}: ladle-mesh on mesh_first.toml failed: {m.stderr.strip()}"]
    before = snapshot(work)
    try:
        p = subprocess.run([programs[program], os.path.join(work, "case.toml")], cwd=work, env=env,
                           stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return [f"{name}: {program} ran for more than 60 s"]
    want = expected.replace("@DIR@", work).replace("@MEM@", physical_memory_gb())
    problems = []
    if p.returncode != int(code):
        problems.append(f"exit code {p.returncode}, expected {code}")
    got = p.stderr.rstrip("\n")
    if got != want:
        problems.append(f"stderr differs\n    expected: {want}\n    got:      " + got.replace("\n", "\n              "))
    after = snapshot(work)
    tmp = sorted(f for f in after if ".tmp." in os.path.basename(f))
    if tmp:
        problems.append("left temporary files: " + ", ".join(tmp))
    if int(code) != 0 and after - before:
        problems.append("left new output: " + ", ".join(sorted(after - before)))
    if int(code) == 0 and not after - before:
        problems.append("exit code 0 (a repair, not a refusal) but wrote no output")
    return [f"{name} ({program}): {q}" for q in problems]


def main(argv):
    if len(argv) < 5:
        print(__doc__, file=sys.stderr)
        return 2
    programs = {p: os.path.abspath(a) for p, a in zip(("ladle-mesh", "ladle-solve", "ladle-post"), argv[1:4])}
    corpus = os.path.abspath(argv[4])
    only = set(argv[5:])
    rows = []
    with open(os.path.join(corpus, "expected.tsv"), encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            fields = line.split("\t")
            if len(fields) != 4 or fields[1] not in programs:
                print(f"expected.tsv: bad line: {line}", file=sys.stderr)
                return 2
            if not only or fields[0] in only:
                rows.append(fields)
    listed = {r[0] for r in rows}
    if not only:
        unlisted = sorted(e for e in os.listdir(corpus) if os.path.isdir(os.path.join(corpus, e)) and e not in listed)
        if unlisted:
            print("corpus folders missing from expected.tsv: " + ", ".join(unlisted), file=sys.stderr)
            return 1
    with tempfile.TemporaryDirectory(prefix="ladle-bad-") as tmp_root:
        with ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda r: run_case(programs, corpus, tmp_root, r), rows))
    failures = [msg for res in results for msg in res]
    for msg in failures:
        print("FAIL " + msg)
    failed = sum(1 for res in results if res)
    print(f"{len(rows) - failed} of {len(rows)} bad inputs give their expected error")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
