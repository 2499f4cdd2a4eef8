#!/usr/bin/env python3
"""Writes docs/validation.md and docs/validation/*.png from ladle-validate's output folder.

usage: validation_report.py OUT_DIR REFDATA_DIR DOCS_DIR
"""
import datetime
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def kept_sections(path, written):
    """The numbered sections of the existing docs/validation.md that this script does not write
    (the CI-size ones kept by hand, e.g. section 8, hot metal), verbatim and in their order."""
    if not os.path.exists(path):
        return []
    numbers = {line.split(".")[0] for line in written if line.startswith("## ") and line[3:4].isdigit()}
    kept, keep = [], False
    with open(path) as f:
        for line in f.read().split("\n"):
            if line.startswith("## "):
                keep = line[3:4].isdigit() and line.split(".")[0] not in numbers
            if keep:
                kept.append(line)
    return kept


def in_section_order(md):
    """The lines with the numbered sections ("## 8. ...") in the order of their numbers, and
    what precedes the first of them in front: a section kept by hand (e.g. section 10) takes
    its number's place among those this script writes."""
    head, sections = [], []
    for line in md:
        if line.startswith("## ") and line[3:4].isdigit():
            sections.append((int(line[3:].split(".")[0]), []))
        (sections[-1][1] if sections else head).append(line)
    sections.sort(key=lambda s: s[0])  # stable: one number's parts keep their order
    return head + [line for _, lines in sections for line in lines]


def fluidity_section(v):
    """Section 9: the head-fed fluidity channel (issue 20) at the case's dx, against Flemings."""
    keys = sorted((k for k in v if k.startswith("fluidity_")), key=lambda k: v[k]["superheat"])
    if not keys:
        return []
    md = ["## 9. Fluidity, head-fed, at the case's dx (issue 20; `scripts/validate`)", "",
          "`data/cases/validation/fluidity-2d.toml` as in section 8, at the resolution of this run",
          "(section 8 has the CI test's, at twice the case's dx). Flemings' t_f = (A/S) rho (kappa L +",
          "c dT) / (h (T_l - T_0)); the wall's bound is the same with T_pour for T_l, below which no",
          "flow can stop.", "",
          "| superheat | dx | flow length | stop | Flemings' t_f | stop against t_f | the wall's bound | held metal | stopped |",
          "|---|---|---|---|---|---|---|---|---|"]
    for k in keys:
        r = v[k]
        md.append(f"| {r['superheat']:.0f} K | {r['dx']*1e3:g} mm | {r['length']*1e3:.0f} mm | {r['stop_time']:.2f} s | "
                  f"{r['flemings_time']:.3f} s | {100*(r['stop_time']/r['flemings_time']-1):+.0f} % | "
                  f"{r['bound_time']:.3f} s | {100*r['held_share']:.0f} % | {'yes' if r['stopped'] else '**no**'} |")
    md += ["", "One path of a chaotic pour, not a figure to quote from one run: the same solver built for AVX2",
           "(only its sums' order differs) gave 531, 569 and 613 mm on 2026-12-25 (section 11). A pour",
           "that stops on the guard is listed at the top and left out of the table.", ""]
    return md


def shifting_section(v, to_ms):
    """Section 7: particle shifting against the defaults, case by case."""
    pairs = [k for k in sorted(v) if k.endswith("_shifting") and k[: -len("_shifting")] in v]
    if not pairs:
        return []
    md = ["## 7. Particle shifting, an option (issue 16)", "",
          "`[solver] shifting = \"fickian\"` (docs/architecture.md; Lind et al. 2012 with Skillen et",
          "al.'s coefficient A = 2) against the same run without it, free slip, in the same",
          "`scripts/validate` run as sections 1 to 4.", "",
          "| case | figure | without | with shifting |", "|---|---|---|---|"]
    for k in pairs:
        a, b = v[k[: -len("_shifting")]], v[k]
        name = k[: -len("_shifting")]
        if name.startswith("still_water"):
            for label, key in (("max speed / sqrt(gH), end", "max_speed_ratio"),
                               ("max speed / sqrt(gH), window", "window_max_speed_ratio"),
                               ("worst pressure error", "worst_pressure_error")):
                md.append(f"| {name} | {label} | {100*a[key]:.3f} % | {100*b[key]:.3f} % |")
        else:
            for label, f in (("RMS aligned, PySPH / Lethe",
                              lambda r: f"{100*r['aligned_pysph']['rms']:.1f} % / {100*r['aligned_lethe']['rms']:.1f} %"),
                             ("RMS unshifted, PySPH / Lethe",
                              lambda r: f"{100*r['rms_pysph']:.1f} % / {100*r['rms_lethe']:.1f} %"),
                             ("shift (PySPH)", lambda r: f"{r['aligned_pysph']['shift']*to_ms:.1f} ms"),
                             ("dZ/dT", lambda r: f"{r['aligned_pysph']['slope']:.3f}")):
                md.append(f"| {name} | {label} | {f(a)} | {f(b)} |")
        md.append(f"| {name} | leaks; wall time | {a['leaks']}; {a['wall_seconds']:.0f} s | "
                  f"{b['leaks']}; {b['wall_seconds']:.0f} s |")
    md += ["", "The shift is proportional to each particle's speed, so in still water it does next to",
           "nothing, and it cannot give the still start of section 1. It stays off by default: the",
           "issue asks for it only where it wins on the low-speed seed fill's pores, the dam-break",
           "front and still water together, and the seed fill has not been measured with it yet.", ""]
    return md


def filtered_peaks(ts, ps):
    """The first impact's peak of sensor 2's signal after a moving average over one period of its
    own acoustic ringing (the median spacing of the signal's maxima over the 0.4 after its first
    rise above 0.3, the window of the raw peak), and over 0.04 t sqrt(g/H) (7 ms at H = 0.3 m).
    Returns (period, peak over the period, peak over 0.04)."""
    start = next((k for k, p in enumerate(ps) if p >= 0.3), None)
    if start is None or start + 2 >= len(ps):
        return None
    end = start
    while end < len(ts) and ts[end] < ts[start] + 0.4:
        end += 1
    maxima = [k for k in range(start + 1, min(end, len(ps) - 1)) if ps[k] > ps[k - 1] and ps[k] >= ps[k + 1]]
    gaps = sorted(ts[b] - ts[a] for a, b in zip(maxima, maxima[1:]))
    if not gaps:
        return None
    period = gaps[len(gaps) // 2]
    step = ts[start + 1] - ts[start]
    def peak(width):
        n = max(1, round(width / step))
        best = 0.0
        for k in range(len(ps) - n):
            centre = ts[k] + 0.5 * n * step
            if ts[start] <= centre < ts[start] + 0.4:
                best = max(best, sum(ps[k:k + n]) / n)
        return best
    return period, peak(period), peak(0.04)


def lobovsky_prose(lob, out):
    """Section 4's paragraph, from its figures and sensor 2's curves in `out`."""
    if not lob:
        return []
    inside = [(w, r) for w, _, r in lob if r["ref_band_low"] <= r["peak_pressure"] <= r["ref_band_high"]]
    dt = max(abs(r["peak_time"] - r["ref_peak_time"]) for _, _, r in lob)
    face = [r["peak_pressure"] for _, _, r in lob]
    early = [(w, r) for w, _, r in lob if abs(r["peak_time"] - r["ref_peak_time"]) > 0.05]
    on_time = [r for _, _, r in lob if abs(r["peak_time"] - r["ref_peak_time"]) <= 0.05]
    dt = max((abs(r["peak_time"] - r["ref_peak_time"]) for r in on_time), default=0.0)
    text = [(f"The first impact comes within {dt:.3f} t sqrt(g/H) of the experiment's in "
             f"{len(on_time)} of {len(lob)} runs" if on_time else "No run has its first impact on time")
            + ("; " + ", ".join(f"{w} at {r['dx']*1e3:g} mm is {r['peak_time'] - r['ref_peak_time']:+.3f} off"
                                for w, r in early)
               + ": the surge reaches the wall early there, as the dam-break front runs ahead at finer dx"
               " (section 2), and its tip strikes with a spike." if early else "."),
            f"Its amplitude at sensor 2 ranges over {min(face):.2f} to {max(face):.2f} rho g H against the band's "
            f"[{lob[0][2]['ref_band_low']:.2f}, {lob[0][2]['ref_band_high']:.2f}]:",
            ("inside the band in " + ", ".join(f"{w} at {r['dx']*1e3:g} mm" for w, r in inside) + "."
             if inside else "outside the band in every run: **a fail**."),
            "Averaging over the 4.5 mm face lowers the peak by "
            f"{min(100 * (1 - r['peak_pressure'] / r['point_peak']) for _, _, r in lob if r.get('point_peak')):.0f} to "
            f"{max(100 * (1 - r['peak_pressure'] / r['point_peak']) for _, _, r in lob if r.get('point_peak')):.0f} % "
            "against the centre point: little, since the Shepard sum already spans 2h = 2.6 dx, more than the face.",
            "Weakly compressible SPH puts an acoustic spike on a wall hit, of the order of rho c0 times",
            "the speed of the water that stops, which the experiment's percentiles over repeats do not",
            "show."]
    filtered = []
    for w, fine, r in lob:
        name = f"lobovsky_{w}" + ("_fine" if fine else "")
        ((ts, ps),) = columns(os.path.join(out, name + ".csv"), [(0, 1)])
        f = filtered_peaks(ts, ps)
        if f:
            filtered.append((w, r, f, (ts, ps)))
    if filtered:
        w, r, _, (ts, ps) = filtered[0]
        near = [p for t, p in zip(ts, ps) if abs(t - r["peak_time"]) <= 0.05]
        text += [f"Sensor 2's signal rings after the hit: within 0.05 t sqrt(g/H) of its peak ({w}, {r['dx']*1e3:g} mm)",
                 f"it swings between {min(near):.2f} and {max(near):.2f} about a mean of {sum(near)/len(near):.2f}, the acoustic",
                 "ringing of the weakly compressible water (c0 = 20 sqrt(gH) here); the experiment's median",
                 "is smooth."]
        band = (lob[0][2]["ref_band_low"], lob[0][2]["ref_band_high"])
        met = [(w, r) for w, r, f, _ in filtered if band[0] <= f[1] <= band[1]]
        text += ["**A pressure filter** (computed here from the stored curves): a moving average over one",
                 "period of the ringing (the median spacing of the signal's maxima after the first rise,",
                 "the simulation's own time scale, not one fitted to the experiment) gives peaks of "
                 + ", ".join(f"{f[1]:.2f} ({w}, {r['dx']*1e3:g} mm, period {f[0]:.3f})" for w, r, f, _ in filtered) + ";",
                 "a wider one of 0.04 t sqrt(g/H) (7 ms) "
                 + ", ".join(f"{f[2]:.2f}" for _, _, f, _ in filtered) + ", in the same order.",
                 ("The band is met after the ringing's filter by " + ", ".join(f"{w} at {r['dx']*1e3:g} mm" for w, r in met) + "."
                  if met else "**No run meets the band even filtered**: the spikes are not the ringing alone."),
                 "delta-SPH's diffusion in the momentum equation, the issue's other remedy, is not built."]
    return text + [""]


def still_start_prose(v):
    """Section 1's paragraph on the relaxed packing, from the figures of both packings."""
    rows = [(k, v[k], v.get(k + "_relaxed")) for k in
            (f"still_water_{d}d_{w}" for d in (2, 3) for w in ("free_slip", "no_slip")) if k in v]
    if not any(r for _, _, r in rows):
        return []
    met = [k for k, _, r in rows if r and r["window_max_speed_ratio"] <= 0.005]
    def span(dim, which):
        vals = [100 * (r if which else l)["window_max_speed_ratio"] for k, l, r in rows
                if r and k.startswith(f"still_water_{dim}d")]
        return f"{min(vals):.2f} to {max(vals):.2f} %" if vals else "n/a"
    broken = [k for k, _, r in rows if r and r["max_speed_ratio"] >= 0.01]
    text = ["**The relaxed start does not give the still start.** Issue 16 expected the hops to come",
            "from the square lattice. The largest speed in the window, relaxed against lattice:",
            f"2D {span(2, True)} against {span(2, False)}; 3D {span(3, True)} against {span(3, False)};",
            ("the 0.5 % target is met from the relaxed packing by " + ", ".join(k.replace("still_water_", "") for k in met)
             + " only" if met else "the 0.5 % target is met by no run from the relaxed packing")
            + ("; from the lattice by " + ", ".join(f"{k.replace('still_water_', '')} ({100*l['window_max_speed_ratio']:.2f} %)"
                                                  for k, l, _ in rows if l["window_max_speed_ratio"] <= 0.005) + "."
               if any(l["window_max_speed_ratio"] <= 0.005 for _, l, _ in rows) else "."),
            "In 2D at full resolution the relaxed packing lowers the window's speed without reaching",
            "0.5 %; at CI size (dx = 4 mm) it did not lower it, and neither did a start that damped every",
            "velocity over the first 0.2 to 0.3 s (an experiment, 2026-12-17, the code of commit aafa4e9",
            "with an experiment's loop and D = 0.1 h^2 for the relaxation: window 0.70 to 1.15 % from",
            "either packing with the damping, 0.72 to 1.29 % without it)."]
    if broken:
        text += ["**In 3D the relaxed packing is worse than the lattice** ("
                 + ", ".join(k.replace("still_water_", "") for k in broken) + " end above 1 % of sqrt(gH),",
                 "the verdict's limit). **Why** (an experiment, 2026-12-18, the solver of commit 39e6617",
                 "with the jitter and the sweeps as variables, 3D free slip, dx = 4 mm): in 3D the simple",
                 "cubic lattice is the stillest start there is, and the window's speed grows with the",
                 "disorder a start leaves. The largest speed in the window: the lattice 0.43 %; jittered",
                 "by up to 0.05 dx, then relaxed, 0.96 %; jittered by 0.2 dx (the option), then relaxed,",
                 "3.20 %; jittered by 0.2 dx and not relaxed, 4.69 %. The shift drives grad C down about a",
                 "hundredfold but leaves the particles off their sites (the nearest neighbour at 0.944 dx",
                 "in the median after the 0.2 dx jitter and the relaxation, 0.985 dx after 0.05 dx, 1 dx on",
                 "the lattice), and a packing whose colour gradient vanishes is not one whose SPH pressure",
                 "forces balance: the fastest particles are a slow circulation through the lower middle",
                 "of the tank (one particle travels 24 mm, 6 dx, in 0.6 s), which speeds up through the",
                 "window (1.0 % of sqrt(gH) at 0.41 s, 2.8 % at 0.59 s). So the 3D lattice's pass rests on",
                 "the symmetry of a perfect lattice in a box, which a filling mold never has; and in 2D,",
                 "where the square lattice rearranges by itself, the relaxed packing helps. What a still",
                 "start from a disordered packing needs is a packing in which the SPH forces themselves",
                 "balance. A damped start is such a relaxation, and it does not get there in 0.3 s: the",
                 "relaxed 3D tank with every velocity damped (time constant 0.02 s) until 0.3 s falls to",
                 "0.20 % of sqrt(gH) while damped, then speeds up again as the circulation comes back,",
                 "to a window maximum of 1.19 % and 1.04 % at the end (the same experiment; in 2D at CI",
                 "size it did not help, above)."]
    wend = [(k, v[k + "_relaxed_wendland"]) for k, _, _ in rows if k + "_relaxed_wendland" in v]
    if wend:
        ok = [k for k, r in wend if r["window_max_speed_ratio"] <= 0.005]
        spans = {dim: [100 * r["window_max_speed_ratio"] for k, r in wend if k.startswith(f"still_water_{dim}d")]
                 for dim in (2, 3)}
        text += ["**The still start comes with the Wendland C2 kernel** (`kernel = \"wendland_c2\"`, `h_ratio = 1.4`,",
                 "the relaxed packing; issue 16, 2026-12-25). The largest speed in the window: 2D "
                 + (f"{min(spans[2]):.2f} to {max(spans[2]):.2f} %" if spans[2] else "n/a") + ", 3D "
                 + (f"{min(spans[3]):.2f} to {max(spans[3]):.2f} %" if spans[3] else "n/a")
                 + " (settled 1.2 s: at 0.6 s the 3D tank still rings from the start);",
                 ("the 0.5 % target is met by every run" if len(ok) == len(wend) else
                  "the 0.5 % target is met by " + ", ".join(k.replace("still_water_", "") for k in ok)) + ".",
                 "The cubic spline's hops are a packing that rearranges under its own forces; Wendland C2 has",
                 "no pairing instability (Dehnen & Aly 2012), and at h = 1.4 dx its packing holds. The",
                 "kernel is an option: the seed paper's cubic spline at h = 1.3 dx stays the default, because",
                 "every other figure of this page and docs/seed-reproduction.md is of it, and the fluidity",
                 "pour at dx = 1 mm stops on the instability guard with Wendland C2 at 1.4 dx: the air's pull on",
                 "the stream's fragments, which only no pull at all lets it survive (2026-12-25)."]
    else:
        text += ["The lattice stays the default; a still start is open."]
    return text + [""]


def read_csv(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            rows.append(line.strip().split(","))
    return rows[0], rows[1:]


def columns(path, pairs):
    _, rows = read_csv(path)
    out = []
    for cx, cy in pairs:
        xs, ys = [], []
        for r in rows:
            if len(r) > cy and r[cx] != "" and r[cy] != "":
                xs.append(float(r[cx]))
                ys.append(float(r[cy]))
        out.append((xs, ys))
    return out


def front_rms(T, Z, ref, shift=0.0):
    """Relative RMS of the simulated front Z(T - shift) against reference points (T, z), 0 < T <= 3."""
    def at(t):
        if t <= T[0]:
            return Z[0]
        for k in range(1, len(T)):
            if T[k] >= t:
                return Z[k - 1] + (Z[k] - Z[k - 1]) * (t - T[k - 1]) / (T[k] - T[k - 1])
        return Z[-1]
    e = [((at(t - shift) - z) / z) ** 2 for t, z in ref if 0 < t <= 3]
    return math.sqrt(sum(e) / len(e))


def save_figure(figs, name):
    """Saves the current figure as docs/validation/NAME.png; returns its Markdown line."""
    plt.tight_layout(); plt.savefig(os.path.join(figs, name + ".png"), dpi=110); plt.close()
    return f"![{name.replace('_', ' ')}](validation/{name}.png)"


def run_date(out):
    """The day ladle-validate wrote its results."""
    stamp = os.path.getmtime(os.path.join(out, "validation.json"))
    return datetime.datetime.fromtimestamp(stamp, datetime.timezone.utc).date().isoformat()


def run_commit(out):
    """The commit ladle-validate ran from: scripts/validate writes it to OUT_DIR/run_commit.txt
    before the runs (marked when the sources differed from it); "unknown" without that file."""
    try:
        with open(os.path.join(out, "run_commit.txt")) as f:
            return f.read().strip() or "unknown"
    except OSError:
        return "unknown"


def aligned_summary(v, to_ms):
    """One paragraph from the aligned figures of the four dam-break runs."""
    named = [(f"{d}D {w} against {'PySPH' if k == 'aligned_pysph' else 'Lethe'}", v[f"dam_break_{d}d_{w}"][k])
             for d in (2, 3) for w in ("free_slip", "no_slip") for k in ("aligned_pysph", "aligned_lethe")]
    al = [a for _, a in named]
    rms = [100 * a["rms"] for a in al]
    ratio = [(a["slope"] / a["slope_experiment"], name) for name, a in named if a["slope_experiment"] > 0]
    shift = [a["shift"] * to_ms for a in al]
    text = (f"After the alignment the RMS over the later points is {min(rms):.1f} % to {max(rms):.1f} %, and the "
            f"front's speed over 1.5 <= T <= 3 is {min(ratio)[0]:.3f} to {max(ratio)[0]:.3f} times the experiments'. "
            f"The shifts are {min(shift):.1f} to {max(shift):.1f} ms: the simulated front reaches Z/a = 1.2 that much "
            "before the experiment's, the lag a release that takes a finite time gives (below).")
    slowest, fastest = min(ratio), max(ratio)
    for r, name in (slowest, fastest):
        if abs(r - 1) > 0.08:
            text += (f" **Narrow:** {name}, the front's speed is {r:.3f} times the experiment's, inside the 10 % "
                     "bound by less than 2 points (the no-slip fronts run slower than Lethe's digitisation).")
    return text


def verdict(ok):
    return "pass" if ok else "**FAIL**"


def main():
    out, refdata, docs = sys.argv[1:4]
    figs = os.path.join(docs, "validation")
    os.makedirs(figs, exist_ok=True)
    v = json.load(open(os.path.join(out, "validation.json")))
    quick = bool(v.pop("quick", False))
    # Scenarios that stopped (ladle-validate records the reason) leave their sections' rows out.
    stopped = {k: v.pop(k)["error"] for k in list(v) if isinstance(v[k], dict) and "error" in v[k]}
    md = ["# Validation", "",
          "Written by `scripts/validate` from `ladle-validate` (tests/validation/scenarios.cpp); the same",
          "scenarios run at coarser resolution as GoogleTests in `scripts/test`. Reference data are the",
          "experiments in `data/refdata/` (see its README for provenance) and analytic solutions.",
          "Cubic spline kernel, h = 1.3 dx, Morris laminar viscosity, density diffusion delta = 0.1,",
          "hydrostatic ghost pressure, unless stated. Every case is run with both wall options.",
          "The same tanks as case files through the CAD pipeline (ladle-mesh, ladle-solve) are in",
          "`data/cases/validation/` (still water 2D/3D, dam break 2D/3D, the inverted cup of air 2D, the impacts of section 6).", ""]
    minutes = sum(r["wall_seconds"] for r in v.values() if isinstance(r, dict) and "wall_seconds" in r) / 60
    if quick:
        md += ["**These figures come from `scripts/validate --quick`, the CI resolutions** (the dx column",
               f"says which; this run took {minutes:.0f} min), not from the full-resolution run",
               "(`scripts/validate`).", ""]
    else:
        md += [f"These figures come from the full-resolution run (`scripts/validate`; this run took {minutes:.0f} min",
               "of solver time on this machine, see Cost at the end); the dx column says which resolution. The",
               "GoogleTests of `scripts/test` run the same scenarios at the coarser CI resolutions of `--quick`.", ""]

    md += [f"Sections 1 to 4: run on {run_date(out)} at commit {run_commit(out)}.", ""]
    if stopped:
        md += ["**Did not run through** (left out of the tables below; **FAIL**):", ""]
        md += [f"- `{k}`: {why}" for k, why in sorted(stopped.items())] + [""]

    md += ["## 1. Still water in a tank", "",
           "Target: time-averaged pressure within 2 % of rho g (H - z) in every depth bin below the top 3 dx;",
           "speeds below 1 % of sqrt(g H); no particle through a wall. H is the settled free surface:",
           "the height where the fluid's colour function is 1/2, measured on five verticals across the",
           "middle of the tank and averaged over the same window as the pressure (the last 30 % of the",
           "run). The error against the fill height is shown beside it. Max speed is at the end of the",
           "run (the verdict); the window column is the largest speed of any particle in the window.",
           "The still start (issue 16) asks for more: at most 0.5 % of sqrt(gH) at every instant of",
           "the window, i.e. the window column, from a relaxed initial packing",
           "(`initial_packing = \"relaxed\"`, docs/architecture.md); both packings are run.", "",
           "| case | packing | dx | fill height | settled surface | worst pressure error | (against the fill height) | "
           "max speed / sqrt(gH) | (window) | leaks | verdict | still start (window <= 0.5 %) |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for dim in (2, 3):
        for wall in ("free_slip", "no_slip"):
            for packing in ("lattice", "relaxed", "relaxed_wendland"):
                k = f"still_water_{dim}d_{wall}" + ("" if packing == "lattice" else "_" + packing)
                if k not in v:
                    continue
                r = v[k]
                ok = r["worst_pressure_error"] < 0.02 and r["max_speed_ratio"] < 0.01 and r["leaks"] == 0
                still = r["window_max_speed_ratio"] <= 0.005
                sink = (r["depth"] - r["settled_surface"]) / r["dx"]
                relax = (f" ({r['relax_sweeps']} sweeps, {r['relax_seconds']:.1f} s)"
                         if packing != "lattice" and r.get("relax_sweeps") else "")
                label = ("relaxed, Wendland C2 at h = 1.4 dx, " + f"{r['t_end']:g} s" if packing == "relaxed_wendland"
                         else packing)
                md.append(f"| {dim}D {wall} | {label}{relax} | {r['dx']*1e3:g} mm | {r['depth']*1e3:g} mm | {abs(sink):.2f} dx {'below' if sink >= 0 else 'above'} | "
                          f"{100*r['worst_pressure_error']:.2f} % | {100*r['worst_pressure_error_fill_height']:.2f} % | "
                          f"{100*r['max_speed_ratio']:.3f} % | {100*r['window_max_speed_ratio']:.3f} % | "
                          f"{r['leaks']} | {verdict(ok)} | {verdict(still)} |")
    plt.figure(figsize=(5, 4))
    for dim, style in ((2, "o"), (3, "s")):
        (zs, ps), (ze, pe) = columns(os.path.join(out, f"still_water_{dim}d_free_slip.csv"), [(0, 1), (2, 3)])
        plt.plot(ps, zs, style, ms=3, label=f"SPH {dim}D")
        plt.plot(pe, ze, "k-", lw=1)
    plt.xlabel("pressure (Pa)"); plt.ylabel("z (m)"); plt.legend(); plt.title("Still water: p vs rho g (H - z)")
    md += ["", save_figure(figs, "still_water"), "",
           "Why the settled surface: the tank starts as a square lattice, which weakly compressible",
           "SPH does not keep; the particles rearrange into another packing (their density is fixed by",
           "the pressure through the equation of state, so the packing, not the density, changes) and",
           "the surface ends a few hundredths of dx off the fill height: below it in 2D, above it in 3D.",
           "The pressure is the weight of the water above, so it follows the surface where it is:",
           "against the fill height the 2D bins just below the top 3 dx read about 1.4 Pa low (2 to",
           "2.5 % at dx = 2 mm, where that depth holds 50 Pa), against the measured surface they are",
           "within the figures above. The CI test also requires the surface within dx/5 of the fill",
           "height, so that a tank that loses or gains height cannot pass by moving H.",
           "The speeds come from particles that move into new places in the packing now and then,",
           "in small groups, anywhere in the tank (the mean speed stays near 0.1 % of sqrt(gH)); the",
           "window column shows their size. **In 2D the end speed passes by chance, not by margin**:",
           "at some instant of the last 30 % of the run a particle moves at 1.3 to 1.4 % of sqrt(gH)",
           "in both 2D tanks, and which rearrangement is under way at the end time depends on the",
           "rounding of the sums: the 2D no-slip tank ended at 1.24 % (FAIL) in the run of",
           "2026-12-13 23:00 and at 0.50 % in that of 2026-12-14, with the same physics but a rate",
           "loop that adds its pairs in another order (the packed SIMD loop, written in between). The",
           "hops do not grow with time (2D, dx = 2 mm, settled 2.5 s instead of 1.5 s: end speeds",
           "0.35 % / 0.97 %, window 2.1 % / 0.96 %, pressure 1.31 % / 1.39 %, free / no slip; measured",
           "2026-12-13).", ""] + still_start_prose(v)

    md += ["## 2. Dam break, Martin & Moyce (1952)", "",
           "Square column a = 57.15 mm, height 2a, in a tank 6a long. Surge front Z/a against",
           "T = t sqrt(2g/a), up to T = 3, against two digitisations of the experiment (PySPH and Lethe).",
           "The front is the furthest point at height dx above the floor where the colour function",
           "reaches 1/2 (ladle-post's wet rule).", "",
           "**The time origin is set at one event, not by a fit** (issue 16): the simulated front is",
           "shifted in time so that it passes each digitisation's first point above Z/a = 1.2 at that",
           "point's T (PySPH's T = 0.832, Z/a = 1.217; Lethe's T = 0.84, Z/a = 1.23). Target: the",
           "relative RMS of Z/a over the later points up to T = 3 at most 5 % against both. So that one",
           "aligned point cannot carry a front of the wrong speed, the verdict also asks for the front's",
           "speed dZ/dT (least squares over 1.5 <= T <= 3) within 10 % of each digitisation's (our",
           "addition). The unshifted RMS and the shift (in ms for a = 57.15 mm) stand beside it.", "",
           "| case | dx | RMS unshifted, PySPH / Lethe | shift | RMS aligned, PySPH / Lethe | dZ/dT: SPH / PySPH / Lethe | leaks | verdict |",
           "|---|---|---|---|---|---|---|---|"]
    to_ms = 1e3 / math.sqrt(2 * 9.81 / 0.05715)
    for dim in (2, 3):
        for wall in ("free_slip", "no_slip"):
            r = v[f"dam_break_{dim}d_{wall}"]
            ap, al = r["aligned_pysph"], r["aligned_lethe"]
            speed_ok = all(a["reached"] and abs(a["slope"] / a["slope_experiment"] - 1) <= 0.10 for a in (ap, al))
            ok = ap["rms"] <= 0.05 and al["rms"] <= 0.05 and speed_ok and r["leaks"] == 0
            md.append(f"| {dim}D {wall} | a/{round(0.05715/r['dx'])} | {100*r['rms_pysph']:.1f} % / "
                      f"{100*r['rms_lethe']:.1f} % | {ap['shift']*to_ms:.1f} / {al['shift']*to_ms:.1f} ms | "
                      f"{100*ap['rms']:.1f} % / {100*al['rms']:.1f} % | {ap['slope']:.3f} / "
                      f"{ap['slope_experiment']:.3f} / {al['slope_experiment']:.3f} | {r['leaks']} | {verdict(ok)} |")
    _, py = read_csv(os.path.join(refdata, "dambreak/martin_moyce_1952_surge_front_pysph.csv"))
    _, le = read_csv(os.path.join(refdata, "dambreak/martin_moyce_1952_surge_front_lethe.csv"))
    py = [(float(r[2]), float(r[3])) for r in py if abs(float(r[1]) - 0.05715) < 1e-6]
    le = [(float(r[0]), float(r[1])) for r in le]
    plt.figure(figsize=(5, 4))
    offsets = []
    for dim in (2, 3):
        for wall in ("free_slip", "no_slip"):
            ((T, Z),) = columns(os.path.join(out, f"dam_break_{dim}d_{wall}.csv"), [(0, 1)])
            plt.plot(T, Z, "-", label=f"SPH {dim}D {wall}")
            # Diagnostic only (the verdict above uses no shift): the clock offset that fits best.
            shift = min((front_rms(T, Z, py, k / 1000) + front_rms(T, Z, le, k / 1000), k / 1000) for k in range(0, 600, 5))[1]
            offsets.append((dim, wall, shift, front_rms(T, Z, py, shift), front_rms(T, Z, le, shift)))
    plt.plot([t for t, _ in py], [z for _, z in py], "ko", label="M&M (PySPH digit.)")
    plt.plot([t for t, _ in le], [z for _, z in le], "k^", label="M&M (Lethe digit.)")
    plt.xlim(0, 3.2); plt.ylim(1, 4.5); plt.xlabel("T = t sqrt(2g/a)"); plt.ylabel("Z / a"); plt.legend(fontsize=7)
    md += ["", save_figure(figs, "dam_break"), "",
           aligned_summary(v, to_ms), "",
           "Unshifted, the simulated surge runs ahead of the experiment from the start, and the lead",
           "does not shrink with resolution: at the CI resolutions (2D a/16, 3D a/8) the 2D free-slip",
           "RMS was 11.3 % / 9.4 % and the 3D one 5.2 % / 4.0 % (2026-12-14), at full resolution more.",
           "Finer particles have less numerical dissipation and move closer to the inviscid front,",
           "which is faster than the experiment's. The best-fitting clock offset, a diagnostic only:", "",
           "| case | best offset dT | (t, for a = 57.15 mm) | RMS vs PySPH | RMS vs Lethe |", "|---|---|---|---|---|"]
    for dim, wall, shift, rp, rl in offsets:
        md.append(f"| {dim}D {wall} | {shift:.3f} | {1e3 * shift / math.sqrt(2 * 9.81 / 0.05715):.0f} ms | "
                  f"{100 * rp:.1f} % | {100 * rl:.1f} % |")
    md += ["", "A constant lag of about 10 to 15 ms is what a release that takes a finite time gives;",
           "dam-break experiments are known to lag models early on for that reason, and SPH fronts",
           "running ahead of the measured ones are a common finding (Jonsson et al. 2015, Engineering 7(5),",
           "a parameter study of weakly compressible SPH on the SPHERIC wet-bed dam break:",
           "\"a tendency of the wave front to be ahead of the experimental results\"; resolution and",
           "artificial viscosity moved it most). A time shift fitted to the data would pass any model",
           "with the right front speed, so the verdict above sets the origin at one event instead and",
           "checks the speed after it.", ""]

    md += ["## 3. Plane Poiseuille flow (Morris et al. 1997)", "",
           "Periodic 2D channel L = 1 mm, nu = 1e-6 m2/s, body force F = 1e-4 m/s2, no-slip ghost walls.",
           "Steady profile u = F y (L - y) / (2 nu) (target: L2 error at most 2 %) and the start-up against",
           "the series solution of Morris et al. (1997) at t = 0.01, 0.02, 0.05, 0.1 L^2/nu.", "",
           "| laminar term | dx | steady L2 | worst start-up L2 | verdict |", "|---|---|---|---|---|"]
    for m in ("morris", "strain_rate"):
        r = v[f"poiseuille_{m}"]
        md.append(f"| {m} | L/{round(1e-3/r['dx'])} | {100*r['l2_error']:.2f} % | {100*r['startup_worst_l2']:.2f} % | "
                  f"{verdict(r['l2_error'] <= 0.02)} |")
    plt.figure(figsize=(5, 4))
    for m in ("morris", "strain_rate"):
        (ys, us), (ye, ue) = columns(os.path.join(out, f"poiseuille_{m}.csv"), [(0, 1), (2, 3)])
        plt.plot(ys, us, "o-" if m == "morris" else "s--", ms=3, label=f"SPH {m}")
    plt.plot(ye, ue, "k-", label="exact")
    plt.xlabel("y (m)"); plt.ylabel("u (m/s)"); plt.legend()
    md += ["", save_figure(figs, "poiseuille"), "",
           "The paper's strain-rate form of the laminar term shows odd-even row decoupling (two nested",
           "first derivatives); this is why Morris is the default.", ""]

    md += ["## 4. Impact pressure, Lobovsky et al. (2014), H = 300 mm, sensor 2", "",
           "Tank 1.61 m x 0.6 m, column 0.6 m x 0.3 m. Each sensor reads the average over its face",
           "(a segment of the far wall 4.5 mm long, centred at its height; 9 points) of the fluid's",
           "Shepard pressure h inside the wall, as the transducer integrates over its face. First",
           "impact peak at sensor 2 (15 mm) against the experimental median and its 2.5 %-97.5 % band,",
           "at two resolutions, the finer H/100. The centre point alone (the sample of earlier runs)",
           "and sensors 1 (3 mm) and 3 (30 mm) are reported beside it; only sensor 2's",
           "statistics are in data/refdata.", "",
           "| wall | dx | peak p/(rho g H), face | (centre point) | at t sqrt(g/H) | median peak | at | band | verdict | sensor 1 | sensor 3 |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    lob = [(wall, fine, v[f"lobovsky_{wall}" + ("_fine" if fine else "")])
           for wall in ("free_slip", "no_slip") for fine in (False, True)
           if f"lobovsky_{wall}" + ("_fine" if fine else "") in v]
    for wall, fine, r in lob:
        ok = r["ref_band_low"] <= r["peak_pressure"] <= r["ref_band_high"]
        md.append(f"| {wall} | {r['dx']*1e3:g} mm | {r['peak_pressure']:.2f} | {r.get('point_peak', float('nan')):.2f} | "
                  f"{r['peak_time']:.3f} | {r['ref_peak_median']:.2f} | {r['ref_peak_time']:.3f} | "
                  f"[{r['ref_band_low']:.2f}, {r['ref_band_high']:.2f}] | "
                  f"{'inside band' if ok else '**outside band**'} | {r.get('peak_sensor1', float('nan')):.2f} | "
                  f"{r.get('peak_sensor3', float('nan')):.2f} |")
    plt.figure(figsize=(6, 3.5))
    _, rows = read_csv(os.path.join(refdata, "dambreak/lobovsky_2014_H300_sensor2_pressure_percentiles.csv"))
    t = [float(r[0]) for r in rows]
    plt.fill_between(t, [float(r[1]) for r in rows], [float(r[3]) for r in rows], color="0.85", label="exp. 2.5-97.5 %")
    plt.plot(t, [float(r[2]) for r in rows], "k-", lw=1, label="exp. median")
    for wall, fine, r in lob:
        name = f"lobovsky_{wall}" + ("_fine" if fine else "")
        ((ts, ps),) = columns(os.path.join(out, name + ".csv"), [(0, 1)])
        plt.plot(ts, ps, "-", lw=1, label=f"SPH {wall}, dx {r['dx']*1e3:g} mm")
    plt.xlim(2.0, 3.0); plt.xlabel("t sqrt(g/H)"); plt.ylabel("p / (rho g H)"); plt.legend(fontsize=7)
    md += ["", save_figure(figs, "lobovsky"), ""] + lobovsky_prose(lob, out)

    # Section 5 comes from the CI-size air tests (tests/air/), not from ladle-validate.
    md += ['## 5. Entrapped air (issue 15; CI size, tests/air/ and tests/validation/test_inverted_cup.cpp, 2026-12-17, commit a4d15e1)',
           '',
           'The air model of docs/architecture.md ("Entrapped air") against p A and Boyle. These run in',
           '`scripts/test`; their figures are printed by the tests.',
           '',
           '| test | figure | target | verdict |',
           '|---|---|---|---|',
           "| flat water surface under a bubble at +10 kPa, 2D (dx = 2 mm) | push on the water −0.09 % off p A, sideways 0.9 % (the test's cavity grid is 0.6 mm off the box) | 2 % | pass |",
           '| the same in 3D (dx = 5 mm) | −0.55 % off p A | 2 % | pass |',
           '| a bubble at p_atm; one below it | no push (< 1e-9 N/m); a pull | sign | pass |',
           "| closed 2D box (40 x 60 mm, dx = 1 mm) filled from below at 0.5 m/s, no vent, κ = 1.4 | the air's volume within 1.05 % of ladle-post's dry volume of the cavity (an independent measure) up to a gauge of 20.7 kPa; the air mass kept exactly; p = p_atm (V0/V)^κ by construction | 2 % | pass |",
           '| the same, κ = 1 | within 1.01 %, up to 20.4 kPa | 2 % | pass |',
           "| the level in that box, at the instant the gauge passes 20 kPa | 0.28 mm (κ = 1.4) and 1.63 mm (κ = 1) below the liquid's volume sum m/ρ over the width | dx | κ = 1.4 pass; κ = 1 **fail** (0.84 mm before commit f0a4b2d); see below |",
           '| air above still water in a closed 2D tank (dx = 4 mm, c0 = 10 m/s) for 1 s | gauge within 557 Pa of p_atm (the air layer is 5 dx thin: its volume reads within 0.4 %) | below ρ g H = 981 Pa | pass |',
           "| orifice vent, Eq. (A5), 2026-12-18: the air over still water at +1 kPa (2D, dx = 4 mm), the water held, emptying through 1 mm per metre of depth | a quarter of the gauge left at half Bernoulli's emptying time: 249.6 Pa against 250.0 | 1 % | pass |",
           "| the closed box above through an orifice of 0.4 mm per metre, 0.06 to 0.1 s | the gauge at which the air leaves as fast as the metal takes its room, 3 449 Pa (mean of sqrt), against Bernoulli's 3 374 Pa at the bubble's measured dV/dt with ISO 5167-3's expansibility (+2.2 %; +3.1 % in the sanitizer build, whose arithmetic moves the ringing's phase in the window); it rings up to 4.8 kPa on the way | 5 % | pass |",
           '| inverted cup: 80 x 60 mm of air under 95 mm of water in a 2D tank (`data/cases/validation/inverted-cup-2d.toml`, dx = 3 mm, κ = 1, p_atm = 3 kPa so that the head compresses it by 20 %), 1.5 s, the last 30 % averaged | the volume −0.33 % from Boyle with the head measured between the levels (the air gave up 20.5 %); the level inside the cup +0.02 dx from where that volume puts it; air mass kept to 1e-15 | 2 %; dx | pass |',
           '',
           "- The issue asks for the pressure against p_atm (V0/V)^κ with V from the inlet's volume less",
           "  the liquid's compression. Against that volume the model's gauge pressure runs up to 10 % to",
           '  50 % low in the closed box, because the SPH column under pressure packs closer than its m/ρ',
           '  says (its level ends 0.3 to 1.6 mm below m/ρ over the width, read at one instant): the model',
           '  measures the air the particles leave, which is what a pore is in the run. So the check here',
           "  is against ladle-post's dry volume, an independent measure of the same air. The packing is a",
           "  weakly compressible SPH matter, not the air model's, and it is left open.",
           '- The inverted cup runs at 3 kPa of atmosphere: at 101 kPa the 0.9 kPa head would take under',
           '  1 % of the air, inside the 2 % tolerance of any model, with air or without. Its walls are',
           "  12 mm thick: walls thinner than the Type II ghosts' depth (2h) let one face's ghosts reach",
           "  the fluid beyond the other (ladle-mesh warns of such walls: at dx = 5 mm this cup gives \"27 ghosts sit in a mold wall thinner than the ghost layers (2h = 13 mm)\").",
           '- Since commit 45b8daa the validation tanks of sections 1 to 4 are open at the top (a vent over',
           '  the lid, as in the experiments), so their air stays at p_atm; the figures above them predate',
           '  the air model and were not rerun.', ""]

    # Section 6 comes from the impact tests (tests/validation/test_impacts.cpp), not from ladle-validate.
    md += ['## 6. Impacts at the sound speed "auto" chooses (issue 16; tests/validation/test_impacts.cpp, 2026-12-17, commit 072b826)',
           '',
           '`[fluid] sound_speed = "auto"` (the default, docs/architecture.md) takes ten times the fastest',
           'speed the case can reach. Two impact cases leave it to "auto", with the guard at its default',
           '30 % and a vent in their lids. The test runs them at 1 thread; the ladle-solve rows are the',
           'same cases through ladle-mesh and ladle-solve at 2 threads.',
           '',
           '| case | c0 (auto) | run | max density deviation | leaks | wall contacts; deepest | verdict |',
           '|---|---|---|---|---|---|---|',
           '| `impact-2d`: tank 4L x 2.7L, column L x 2L, L = 50 mm, dx = 2 mm, to 0.8 s (t sqrt(g/2L) = 7.9) | 19.9 m/s (10 x 2 sqrt(g 2L) = 10 x 1.98 m/s) | ran through; the run-up reached 134.8 mm of the 135 mm ceiling at the far wall | 27.4 % | 0 | 66 (ladle-solve: 85); 0.0029 dx (ladle-solve: 2.3 µm, 0.0012 dx) | pass, with a margin of 2.6 points |',
           '| the same at 13.9 m/s (7 x 1.98 m/s, where a user\'s dam breaks stopped) | — | the guard tripped at t = 0.2125 s in the ceiling\'s corner; its message asked for "a higher [fluid] sound_speed, at least 28.2 m/s" (the corner jet reached 2.82 m/s) | 29.9 % (the step before) | 0 | — | the test\'s control: auto is what lets it through |',
           "| `obstacle-3d`: SPHERIC benchmark 2's tank with its box at 1:10 (322 x 100 x 100 mm), dx = 5 mm, 5 500 fluid particles; the test to 0.25 s, ladle-solve to 0.6 s | 14.7 m/s (10 x 2 sqrt(g 0.055 m)) | ran through: the box (about 0.13 s), the far wall (about 0.17 s; 36.6 mm up it by 0.25 s), the wave's return | 11.1 % (to 0.25 s) | 0 | 34 to 0.25 s, 255 to 0.6 s (7 245 steps, 250 s); 0.0071 dx, 0.0079 dx (39.7 µm) | pass |",
           '',
           '- The 2D case passes with little margin: its corner jet runs at 1.42 times the collapse speed,',
           "  so ten times that speed is Mach 0.14 there, not 0.1. The rule is the issue's (and the",
           "  field's) ten times; a case that trips the guard gets the message above, which names the speed",
           '  it saw.',
           '- The composite wall held on these impacts: the deepest contact crossed the surface by under',
           "  1 % of dx, against the guard's leak limit of dx. So no change of the wall was made.",
           "- The 3D casting (`data/cases/casting-3d.toml`, dx = 3 mm, its set c0 = 40 m/s; auto would",
           "  choose 17.3 m/s), where the sprue's stream lands: to t = 0.806 s of its 0.963 s fill (stopped",
           "  there to leave the machine to the other runs; 43 559 steps), 3 862 wall contacts, the deepest",
           "  20.7 µm (0.0069 dx), 0 leaks. The whole fill made 6 699 contacts in the run that measured the air\x27s cost (commit a38d4ff).",
           "  Its fastest particle reached 3.72 m/s (log.csv), 2.15 times the rule's 1.73 m/s (the gate's",
           "  1 m/s and a 0.1 m fall): the splash where the stream lands outruns the energy bound, so",
           "  \"auto\" would leave Mach 0.21 there. The casting keeps its 40 m/s.",
           "- The obstacle case is a robustness check, not a validation against MARIN's gauges (their data",
           '  are not in `data/refdata/`).', ""]

    md += shifting_section(v, to_ms)
    fluidity = fluidity_section(v)
    md += kept_sections(os.path.join(docs, "validation.md"), md + fluidity)
    md = in_section_order(md + fluidity)

    md += ["## Cost", "", "| run | steps | wall time |", "|---|---|---|"]
    for k in sorted(v):
        md.append(f"| {k} | {v[k]['steps']} | {v[k]['wall_seconds']:.0f} s |")
    md.append("")
    with open(os.path.join(docs, "validation.md"), "w") as f:
        f.write("\n".join(md) + "\n")


if __name__ == "__main__":
    main()
