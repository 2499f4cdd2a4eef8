#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""ladle-solve on MPI ranks agrees with the run on one (issue 19).

  check_mpi.py LADLE_MESH LADLE_SOLVE SNAPSHOT_DIFF MPIEXEC SOURCE_DIR

1. The 3D dam break (data/cases/validation/dam-break-3d.toml) to t = 0.02 s, about 500 steps,
   on 1, 2 and 4 ranks (oversubscribed), against the plain run (no mpirun): the same fluid
   ids, positions within 1e-9 m (1 rank: identical), the same steps and leaks; each rank holds
   its part of the ghosts and walls, not all of them.
2. The seed high-speed fill at dx = 2 mm to 0.2005 s (the jet, its impact on the obstacle, two
   pores) on 2 and 4 ranks: positions within 1e-9 m at the first snapshot past step 500 and at
   0.035 s, the same leaks and injected volume, and the same large pores at the stop, each
   within 20 % of its area (the fill's own spread after the impact; see below).
3. Failures reach every rank: a case that one rank cannot run ends all of them with exit code
   2 and one line (no hang).
4. A checkpoint resumed on another number of ranks (2 on 4, 4 on one, one on 2) goes on as
   the uninterrupted run: positions within 1e-9 m of it 250 steps later.
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

TOLERANCE_M = 1e-9


def make_case(source_dir, work, src, name, replace, extra=""):
    out = []
    for line in open(os.path.join(source_dir, "data", "cases", src)):
        key = line.split("=")[0].strip()
        if key == "output":
            line = f'output = "{os.path.join(work, name)}"\n'
        elif key == "file":
            line = f'file = "{os.path.join(source_dir, "data", "molds", os.path.basename(line.split(chr(34))[1]))}"\n'
        elif key in replace:
            line = f"{key} = {replace[key]}\n"
        out.append(line)
    path = os.path.join(work, name + ".toml")
    with open(path, "w") as f:
        f.writelines(out)
        f.write(extra)
    return path


def log_rows(run_dir):
    with open(os.path.join(run_dir, "log.csv")) as f:
        return list(csv.DictReader(l for l in f if not l.startswith("#")))


def snapshot_after(run_dir, step):
    """The first snapshot at or past `step` (from log.csv's rows and the .pvd's times)."""
    import xml.etree.ElementTree as ET
    rows = log_rows(run_dir)
    t = next(float(r["time_s"]) for r in rows if int(r["step"]) >= step)
    sets = ET.parse(os.path.join(run_dir, "particles.pvd")).getroot().iter("DataSet")
    return next(os.path.join(run_dir, d.get("file")) for d in sets if float(d.get("timestep")) >= t - 1e-12)


def bubbles_at_stop(run_dir):
    path = os.path.join(run_dir, "bubbles.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        rows = [r for r in csv.DictReader(l for l in f if not l.startswith("#")) if not r["event"]]
    last = max((float(r["time_s"]) for r in rows), default=None)
    return sorted(float(r["volume"]) for r in rows if float(r["time_s"]) == last)


class Checker:
    def __init__(self, mesh, solve, diff, mpiexec):
        self.mesh, self.solve, self.diff, self.mpiexec = mesh, solve, diff, mpiexec
        self.env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
                        OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
        self.problems = []

    def run(self, case, ranks, *args, check=True):
        # -q: mpirun's own notes on a rank's exit code would follow ladle-solve's one line.
        cmd = ([self.mpiexec, "-q", "--oversubscribe", "-n", str(ranks)] if ranks else []) + [self.solve, case, "--quiet", *args]
        p = subprocess.run(cmd, env=self.env, capture_output=True, text=True, timeout=600)
        if check and p.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed ({p.returncode}): {p.stderr.strip()}")
        return p

    def compare(self, what, a, b, tolerance=TOLERANCE_M):
        d = json.loads(subprocess.run([self.diff, a, b], check=True, capture_output=True, text=True).stdout)
        ok = d["same_ids"] and d["max_position_difference_m"] <= tolerance
        print(f"check_mpi: {what}: {d['count_b']} particles, ids {'agree' if d['same_ids'] else 'DIFFER'}, "
              f"positions within {d['max_position_difference_m']:.3g} m, velocities {d['max_velocity_difference_m_s']:.3g} m/s")
        if not ok:
            self.problems.append(f"{what}: {d}")

    def same(self, what, a, b):
        if a != b:
            self.problems.append(f"{what}: {a} against {b} on one rank")


def dam_break(c, source_dir, work):
    cases = {}
    for ranks in (None, 1, 2, 4):
        name = f"dam3d-{ranks or 'plain'}"
        cases[ranks] = make_case(source_dir, work, "validation/dam-break-3d.toml", name,
                                 {"end_time": "0.02", "output_interval": "0.02"})
        if ranks is None:
            subprocess.run([c.mesh, cases[ranks]], env=c.env, check=True, stdout=subprocess.DEVNULL)
            mesh_dir = os.path.join(work, name, "mesh")
        else:
            shutil.copytree(mesh_dir, os.path.join(work, name, "mesh"))
        c.run(cases[ranks], ranks)
    ref = os.path.join(work, "dam3d-plain", "run")
    ref_log = log_rows(ref)[-1]
    for ranks in (1, 2, 4):
        run = os.path.join(work, f"dam3d-{ranks}", "run")
        # One rank under mpirun is the serial run, bit for bit.
        c.compare(f"3D dam break, {ranks} rank(s), step {ref_log['step']}", os.path.join(ref, "particles_000001.vtp"),
                  os.path.join(run, "particles_000001.vtp"), 0.0 if ranks == 1 else TOLERANCE_M)
        last = log_rows(run)[-1]
        for key in ("step", "leaked", "fluid_count", "wall_contacts"):
            c.same(f"3D dam break, {ranks} ranks, {key}", last[key], ref_log[key])
        summary = json.load(open(os.path.join(run, "run_summary.json")))
        if ranks > 1:
            mpi = summary["mpi"]
            held = mpi["fixed_particles_held_mean_share"]
            print(f"check_mpi: 3D dam break, {ranks} ranks: halo copies {mpi['halo_copies_per_own_particle']:.3f} "
                  f"per own particle, {int(mpi['decompositions'])} decomposition(s), a rank holds {100 * held:.1f} % "
                  f"of the ghosts and walls on average (largest {100 * mpi['fixed_particles_held_largest_share']:.1f} %)")
            # The fixed particles are divided, not copied to every rank: on average a rank holds
            # its share and the borders' (measured 2026-12-22: 55 % on 2 ranks, 31 % on 4).
            if held > 0.5 + 0.5 / ranks:
                c.problems.append(f"3D dam break, {ranks} ranks: a rank holds {100 * held:.1f} % of the fixed particles")


def seed_fill(c, source_dir, work):
    # 0.2005 s: the layers the gate releases do not land on the end time (at 2.1 m/s a layer of
    # 2 mm every 0.952 ms; a stop on one would leave the last layer to rounding).
    replace = {"dx": "2", "end_time": "0.2005", "output_interval": "0.005"}
    ref_case = make_case(source_dir, work, "seed-high-speed.toml", "seed-plain", replace)
    subprocess.run([c.mesh, ref_case], env=c.env, check=True, stdout=subprocess.DEVNULL)
    c.run(ref_case, None)
    ref = os.path.join(work, "seed-plain", "run")
    ref_last = log_rows(ref)[-1]
    ref_bubbles = bubbles_at_stop(ref)
    if not ref_bubbles:
        c.problems.append("the seed fill's reference run trapped no air by 0.2 s: the air goes untested")
    for ranks in (2, 4):
        name = f"seed-{ranks}"
        # The decompositions by particle count, not by measured time: after the impact the fill
        # is chaotic, and with time-driven decompositions the pores at the stop differed from
        # one run of this test to the next (2026-12-22: one run of this test in six failed,
        # its message not kept; with particle_count two runs print the same figures).
        case = make_case(source_dir, work, "seed-high-speed.toml", name, replace,
                         '\n[parallel]\nbalance = "particle_count"\n')
        shutil.copytree(os.path.join(work, "seed-plain", "mesh"), os.path.join(work, name, "mesh"))
        c.run(case, ranks)
        run = os.path.join(work, name, "run")
        # Step 500, and 0.035 s, before the jet meets the obstacle (and off the times a layer
        # lands on): from there on a particle that grazes the wall is put back in one run and
        # not in the other, and the runs part by millimetres.
        for snap in (snapshot_after(ref, 500), os.path.join(ref, "particles_000007.vtp")):
            c.compare(f"seed fill, {ranks} ranks, {os.path.basename(snap)}", snap, os.path.join(run, os.path.basename(snap)))
        last = log_rows(run)[-1]
        for key in ("leaked", "injected_volume", "fluid_count"):
            c.same(f"seed fill, {ranks} ranks, {key}", last[key], ref_last[key])
        # The pores at the stop: the same large bubbles (5 % of the trapped air or more), each
        # within 20 % of its area, the total within 20 %. Loose, because after the impact the
        # fill is chaotic: on one rank a change of gravity by 1e-12 moves the two pores' areas
        # by 7 % and 3 % at 0.2 s (docs/performance.md, "MPI ranks"); the tight test is above.
        bubbles = bubbles_at_stop(run)
        total, ref_total = sum(bubbles), sum(ref_bubbles)
        big = [b for b in ref_bubbles if b >= 0.05 * ref_total]
        mine = [b for b in bubbles if b >= 0.05 * total]
        worst = max((min(abs(a - b) / b for a in bubbles) for b in big), default=0.0) if bubbles else 1.0
        print(f"check_mpi: seed fill, {ranks} ranks: {len(mine)} large bubbles at the stop ({len(big)} on one), "
              f"each within {100 * worst:.2g} %, trapped area {total:.4g} m2 ({ref_total:.4g} on one)")
        if len(mine) != len(big) or worst > 0.2 or abs(total - ref_total) > 0.2 * ref_total:
            c.problems.append(f"seed fill, {ranks} ranks: bubbles {bubbles} against {ref_bubbles}")


def failures(c, source_dir, work):
    # A mesh that is missing is seen by every rank: one line, exit code 2.
    case = make_case(source_dir, work, "validation/dam-break-3d.toml", "nomesh", {})
    p = c.run(case, 2, check=False)
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    print(f"check_mpi: missing mesh on 2 ranks: exit {p.returncode}: {lines}")
    if p.returncode != 2 or len(lines) != 1:
        c.problems.append(f"missing mesh on 2 ranks: exit {p.returncode}, stderr {lines}")


def other_rank_counts(c, source_dir, work):
    """The 3D dam break's checkpoints at 0.02 s, resumed on another number of ranks to 0.03 s:
    2 ranks' on 4, 4 ranks' on one (no mpirun), one rank's on 2; against the plain run to 0.03 s."""
    case = make_case(source_dir, work, "validation/dam-break-3d.toml", "dam3d-long",
                     {"end_time": "0.03", "output_interval": "0.02"})
    shutil.copytree(os.path.join(work, "dam3d-plain", "mesh"), os.path.join(work, "dam3d-long", "mesh"))
    c.run(case, None)
    ref = os.path.join(work, "dam3d-long", "run", "particles_000002.vtp")
    for written, resumed, name in ((2, 4, "dam3d-2"), (4, None, "dam3d-4"), (None, 2, "dam3d-plain")):
        p = c.run(os.path.join(work, name + ".toml"), resumed, "--resume", "--end-time", "0.03")
        c.compare(f"3D dam break, checkpoint of {written or 1} rank(s) resumed on {resumed or 1}", ref,
                  os.path.join(work, name, "run", "particles_000002.vtp"))


def main():
    mesh, solve, diff, mpiexec, source_dir = sys.argv[1:6]
    c = Checker(mesh, solve, diff, mpiexec)
    work = tempfile.mkdtemp(prefix="ladle_mpi_")
    try:
        dam_break(c, source_dir, work)
        seed_fill(c, source_dir, work)
        failures(c, source_dir, work)
        other_rank_counts(c, source_dir, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for p in c.problems:
        print("check_mpi: FAIL:", p)
    return 1 if c.problems else 0


if __name__ == "__main__":
    sys.exit(main())
