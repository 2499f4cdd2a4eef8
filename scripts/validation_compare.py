#!/usr/bin/env python3
"""Compares two ladle-validate results (validation.json) figure by figure: issue 18's precision
gate, and any change that should move no validation figure.

usage: validation_compare.py REFERENCE.json CANDIDATE.json [--points P] [--label-a A] [--label-b B]

Prints a markdown table of every figure that docs/validation.md reports, the reference's and the
candidate's values and how far it moved, then one verdict line. Figures that are shares (errors,
speeds over sqrt(gH), RMS, held shares) move in percentage points; the others (surfaces, peak
pressures in rho g H, lengths, times) move as a share of the reference's value, in per cent.
Exit 0 when every share moves by less than P points (0.1, the issue's gate), 1 when one does
not, 2 on bad input. A scenario present in one file only, or one that did not run through in one run only, is listed
and fails the gate.
"""
import argparse
import json
import math
import sys

# Keys whose values are shares (0.01 = 1 %): compared in percentage points.
SHARES = {"worst_pressure_error", "worst_pressure_error_fill_height", "max_speed_ratio",
          "window_max_speed_ratio", "rms_lethe", "rms_pysph", "l2_error", "startup_worst_l2",
          "held_share", "aligned_pysph.rms", "aligned_lethe.rms"}
# Keys that are figures of the report but not shares: compared relative to the reference.
RELATIVE = {"settled_surface", "peak_pressure", "peak_sensor1", "peak_sensor3", "point_peak",
            "peak_time", "length", "stop_time", "aligned_pysph.shift", "aligned_lethe.shift",
            "aligned_pysph.slope", "aligned_lethe.slope"}
# Counts that must not change: a leak is a failure whatever the precision.
COUNTS = {"leaks"}


def figures(result):
    """The compared figures of one scenario, as {key: value}, nested keys joined by '.'."""
    out = {}
    for key, value in result.items():
        if isinstance(value, dict):
            for sub, v in value.items():
                name = f"{key}.{sub}"
                if name in SHARES or name in RELATIVE:
                    out[name] = v
        elif key in SHARES or key in RELATIVE or key in COUNTS:
            out[key] = value
    return out


def load(path):
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        print(f"validation_compare: {path}: {e}", file=sys.stderr)
        sys.exit(2)
    if not isinstance(data, dict):
        print(f"validation_compare: {path}: expected a JSON object of scenarios", file=sys.stderr)
        sys.exit(2)
    return {k: v for k, v in data.items() if isinstance(v, dict)}


def compare(a, b, points):
    """Rows of (scenario, figure, a, b, move, unit, ok) and the gate's verdict."""
    rows, passed = [], True
    for scenario in sorted(set(a) | set(b)):
        if scenario not in a or scenario not in b:
            rows.append((scenario, "(only in one run)", "", "", "", "", False))
            passed = False
            continue
        stopped = [label for label, run in (("reference", a), ("candidate", b)) if "error" in run[scenario]]
        if stopped:  # a scenario that did not run through has no figures: a difference in itself
            both = len(stopped) == 2
            rows.append((scenario, f"(did not run through: {' and '.join(stopped)})", "", "", "", "", both))
            passed &= both
            continue
        fa, fb = figures(a[scenario]), figures(b[scenario])
        for key in sorted(set(fa) & set(fb)):
            va, vb = fa[key], fb[key]
            if not all(isinstance(x, (int, float)) and math.isfinite(x) for x in (va, vb)):
                rows.append((scenario, key, va, vb, "", "", False))
                passed = False
            elif key in COUNTS:
                ok = va == vb
                rows.append((scenario, key, va, vb, vb - va, "", ok))
                passed &= ok
            elif key in SHARES:
                move = 100.0 * (vb - va)
                ok = abs(move) < points
                rows.append((scenario, key, va, vb, move, "points", ok))
                passed &= ok
            else:
                move = 100.0 * (vb - va) / abs(va) if va else float("inf") if vb else 0.0
                rows.append((scenario, key, va, vb, move, "%", True))
    return rows, passed


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("reference")
    p.add_argument("candidate")
    p.add_argument("--points", type=float, default=0.1, help="the gate, in percentage points")
    p.add_argument("--label-a", default="reference")
    p.add_argument("--label-b", default="candidate")
    args = p.parse_args()
    rows, passed = compare(load(args.reference), load(args.candidate), args.points)
    print(f"| scenario | figure | {args.label_a} | {args.label_b} | move | |")
    print("|---|---|---|---|---|---|")

    def fmt(x):
        return f"{x:.6g}" if isinstance(x, float) else str(x)

    for scenario, key, va, vb, move, unit, ok in rows:
        mv = f"{move:+.3f} {unit}".strip() if isinstance(move, (int, float)) else ""
        print(f"| {scenario} | {key} | {fmt(va)} | {fmt(vb)} | {mv} | {'' if ok else '**over**'} |")
    worst = max((abs(r[4]) for r in rows if r[5] == "points"), default=0.0)
    print(f"\n{'passed' if passed else 'not passed'}: the largest move of a share is {worst:.3f} points "
          f"(gate {args.points:g})")
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
