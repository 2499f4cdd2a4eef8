#!/usr/bin/env python3
"""scripts/validation_compare.py: the gate passes a run against itself and a move under the
limit, and fails a share moved past it, a new leak, a missing scenario, a scenario that stopped
in one run only, and broken input (2)."""
import copy
import json
import os
import subprocess
import sys
import tempfile

script = sys.argv[1]
reference = {
    "quick": True,
    "still_water_2d_free_slip": {"leaks": 0, "max_speed_ratio": 0.00557, "window_max_speed_ratio": 0.01286,
                                 "worst_pressure_error": 0.0153, "settled_surface": 0.0998, "steps": 100},
    "dam_break_2d_no_slip": {"leaks": 0, "rms_pysph": 0.093,
                             "aligned_pysph": {"rms": 0.015, "shift": 0.13, "slope": 1.30, "reached": True}},
}


def run(candidate, points=None):
    with tempfile.TemporaryDirectory() as d:
        a, b = os.path.join(d, "a.json"), os.path.join(d, "b.json")
        json.dump(reference, open(a, "w"))
        if isinstance(candidate, str):
            open(b, "w").write(candidate)
        else:
            json.dump(candidate, open(b, "w"))
        cmd = [sys.executable, script, a, b] + (["--points", str(points)] if points else [])
        r = subprocess.run(cmd, capture_output=True, text=True)
        return r.returncode, r.stdout + r.stderr


failures = []


def expect(name, candidate, code, points=None, needle=None):
    rc, out = run(candidate, points)
    if rc != code or (needle and needle not in out):
        failures.append(f"{name}: exit {rc} (expected {code}){'' if not needle else ', wanted ' + repr(needle)}\n{out}")


expect("the same run", reference, 0, needle="largest move of a share is 0.000 points")
moved = copy.deepcopy(reference)
moved["still_water_2d_free_slip"]["max_speed_ratio"] = 0.00734  # the CI-size move: 0.177 points
expect("a share moved 0.18 points", moved, 1, needle="+0.177 points")
expect("the same move under a 0.2-point gate", moved, 0, points=0.2)
nested = copy.deepcopy(reference)
nested["dam_break_2d_no_slip"]["aligned_pysph"]["rms"] = 0.0165
expect("an aligned RMS moved 0.15 points", nested, 1, needle="aligned_pysph.rms")
relative = copy.deepcopy(reference)
relative["still_water_2d_free_slip"]["settled_surface"] = 0.0999  # a length: reported, not gated
expect("a surface moved 0.1 %", relative, 0, needle="+0.100 %")
leak = copy.deepcopy(reference)
leak["dam_break_2d_no_slip"]["leaks"] = 1
expect("a leak", leak, 1)
missing = copy.deepcopy(reference)
del missing["dam_break_2d_no_slip"]
expect("a scenario missing", missing, 1, needle="only in one run")
stopped = copy.deepcopy(reference)
stopped["dam_break_2d_no_slip"] = {"error": "instability at step 9"}
expect("a scenario that stopped", stopped, 1, needle="did not run through: candidate")
expect("broken JSON", "{not json", 2, needle="b.json")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("validation_compare: all cases as expected")
