#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A fill killed with SIGKILL at a random moment and resumed writes the same files, bit for bit,
as one never stopped (issue 7).

  check_resume.py LADLE_MESH LADLE_SOLVE SOURCE_DIR [SEED] [--ranks N MPIEXEC]

The case is the seed high-speed fill at dx = 2 mm to 0.1 s (inlet active throughout) with a
checkpoint every 0.01 s of simulated time. A reference run goes to the end; a second run is
killed (SIGKILL) at a random moment after its first checkpoint that holds a bubble (past the
reference's first closed bubble), resumed with --resume, killed again, resumed again to the
end. Compared: every particles_*.vtp, particles.pvd, log.csv,
leaks.csv and bubbles.csv (the run traps air beside the jet by 0.06 s), and the air let out
through an orifice vent (a 1 mm opening in the left wall, where the left pore closes) in
run_summary.json. The seed is printed so that a failure can be repeated.

With --ranks N (an MPI build) every run is `MPIEXEC -n N ladle-solve`, the kill goes to the
whole process group (mpirun and its ranks), the ranks balance by particle count (the same
decompositions on every run), and the checkpoint cut short is one rank's part.
"""
import filecmp
import glob
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time


def make_case(source_dir, work, name, ranks=0):
    src = os.path.join(source_dir, "data", "cases", "seed-high-speed.toml")
    out = []
    for line in open(src):
        if line.startswith("output ="):
            line = f'output = "{os.path.join(work, name)}"\n'
        elif line.startswith("file ="):
            line = f'file = "{os.path.join(source_dir, "data", "molds", "seed_mold.stl")}"\n'
        elif line.startswith("dx ="):
            line = "dx = 2\n"
        elif line.startswith("end_time ="):
            line = "end_time = 0.1\n"
        out.append(line)
    out.append("\n[[vent]]\nname = \"left orifice\"\nmin = [-52, 10, -1]\nmax = [-49, 40, 11]\narea = \"1 mm\"\n")
    out.append("\n[checkpoint]\nwall_interval = 0\ntime_interval = 0.01\n")
    if ranks:
        out.append('\n[parallel]\nbalance = "particle_count"\nrebalance_interval = 50\n')
    path = os.path.join(work, name + ".toml")
    open(path, "w").writelines(out)
    return path


def checkpoints(run_dir):
    return sorted(glob.glob(os.path.join(run_dir, "checkpoint_*.state")))


def checkpoint_step(path):
    return int(re.match(r"checkpoint_(\d+)", os.path.basename(path)).group(1))


def first_bubble_step(ref_dir):
    """The step of the reference run's first logged time at or after its first closed bubble."""
    with open(os.path.join(ref_dir, "bubbles.csv")) as f:
        closed = [float(l.split(",")[0]) for l in f if l[:1].isdigit() and l.rstrip().endswith("closed")]
    if not closed:
        return None
    with open(os.path.join(ref_dir, "log.csv")) as f:
        rows = [l.split(",") for l in f if l[:1].isdigit()]
    return next((int(r[1]) for r in rows if float(r[0]) >= closed[0]), None)


def session_members(sid):
    """The processes of session `sid` (mpirun puts each rank in a process group of its own, so
    a kill of mpirun's group would leave the ranks running)."""
    members = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    zombie = f.read().rsplit(")", 1)[1].split()[0] == "Z"  # dead, not yet reaped
                if not zombie and os.getsid(int(entry)) == sid:
                    members.append(int(entry))
            except (OSError, IndexError):
                pass
    return members


def kill_session(sid):
    """SIGKILL to every process of the session; returns when none is left."""
    while members := session_members(sid):
        for pid in members:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.01)


def killed_run(cmd, run_dir, rng, env, min_step):
    """Starts cmd, waits for a checkpoint newer than those present and of step `min_step` or
    later, kills it with SIGKILL after a random delay. Returns True if it was killed, False if it
    finished first."""
    before = set(checkpoints(run_dir))
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    while p.poll() is None and not [c for c in set(checkpoints(run_dir)) - before if checkpoint_step(c) >= min_step]:
        time.sleep(0.005)
    time.sleep(rng.uniform(0.0, 0.4))
    if p.poll() is not None:
        return False
    kill_session(p.pid)  # mpirun and its ranks too
    p.wait()
    return True


def main():
    args = sys.argv[1:]
    ranks, launcher = 0, []
    if "--ranks" in args:
        at = args.index("--ranks")
        ranks = int(args[at + 1])
        launcher = [args[at + 2], "--oversubscribe", "-n", str(ranks)]
        del args[at:at + 3]
    mesh, solve, source_dir = args[:3]
    seed = int(args[3]) if len(args) > 3 else random.randrange(1 << 30)
    print(f"check_resume: seed {seed}" + (f", {ranks} MPI ranks" if ranks else ""))
    rng = random.Random(seed)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    solve_cmd = launcher + [solve]
    work = tempfile.mkdtemp(prefix="ladle_resume_")
    try:
        ref_case = make_case(source_dir, work, "reference", ranks)
        subprocess.run([mesh, ref_case], env=env, check=True, stdout=subprocess.DEVNULL)
        subprocess.run(solve_cmd + [ref_case, "--quiet"], env=env, check=True, stdout=subprocess.DEVNULL)
        # The kills come after a checkpoint that holds a bubble, so that its state is resumed.
        ref_dir = os.path.join(work, "reference", "run")
        min_step = first_bubble_step(ref_dir)
        if min_step is None:
            print("check_resume: the reference run has no bubble: the air's state goes untested")
            return 1
        case = make_case(source_dir, work, "killed", ranks)
        shutil.copytree(os.path.join(work, "reference", "mesh"), os.path.join(work, "killed", "mesh"))
        run_dir = os.path.join(work, "killed", "run")
        os.makedirs(run_dir)
        kills = 0
        cmd = solve_cmd + [case, "--quiet"]
        for attempt in range(2):
            if killed_run(cmd, run_dir, rng, env, min_step):
                kills += 1
                print(f"check_resume: killed (SIGKILL) with {[os.path.basename(c) for c in checkpoints(run_dir)]}")
            cmd = solve_cmd + [case, "--quiet", "--resume"]
            if kills == 0:
                break  # finished before a kill: nothing to resume
        if kills == 0:
            print("check_resume: the run finished before it could be killed")
            return 1
        # A checkpoint cut short (a kill or a full disk while writing it) must be detected and
        # the older one used.
        present = checkpoints(run_dir)
        truncated = len(present) == 2 * max(ranks, 1)
        if truncated:
            os.truncate(present[-1], os.path.getsize(present[-1]) // 2)
        # [post] keys are ladle-post's: changing them must not refuse the checkpoints.
        with open(case) as f:
            text = f.read()
        post_keys = 'views = "back"\ncritical_gate_velocity = "0.7 m/s"\n'
        text = text.replace("[post]\n", "[post]\n" + post_keys) if "[post]\n" in text else text + "\n[post]\n" + post_keys
        with open(case, "w") as f:
            f.write(text)
        p = subprocess.run(solve_cmd + [case, "--resume"], env=env, capture_output=True, text=True)
        if p.returncode != 0:
            print("check_resume: the resumed run failed:", p.stderr)
            return 1
        if truncated and "is unusable (truncated" not in p.stderr:
            print("check_resume: the truncated checkpoint was not reported:", p.stderr)
            return 1
        names = sorted(os.path.basename(f) for f in glob.glob(os.path.join(ref_dir, "particles_*.vtp")))
        names += ["particles.pvd", "log.csv", "leaks.csv", "bubbles.csv"]
        with open(os.path.join(ref_dir, "bubbles.csv")) as f:
            bubble_rows = [l for l in f if l[:1].isdigit()]  # not empty: first_bubble_step found one
        # The run must let air out through the orifice, so that its state is compared too.
        orifice = [json.load(open(os.path.join(d, "run_summary.json")))["air"]["orifice_vented_air_mass_kg"]
                   for d in (ref_dir, run_dir)]
        if orifice[0] <= 0:
            print("check_resume: no air left through the orifice vent: its state goes untested")
            return 1
        if orifice[0] != orifice[1]:
            print(f"check_resume: air let out through the orifice {orifice[1]} kg, reference {orifice[0]} kg")
            return 1
        problems = [n for n in names if not os.path.exists(os.path.join(run_dir, n))
                    or not filecmp.cmp(os.path.join(ref_dir, n), os.path.join(run_dir, n), shallow=False)]
        extra = sorted(set(os.path.basename(f) for f in glob.glob(os.path.join(run_dir, "particles_*.vtp"))) -
                       set(names))
        leftovers = [f for f in os.listdir(run_dir) if ".tmp." in f]
        if problems or extra or leftovers:
            print("check_resume: differ from the reference:", problems, "extra:", extra, "temporaries:", leftovers)
            return 1
        # run_summary.json's air: the same after the resume, and the bubbles of bubbles.csv's last
        # snapshot (the stop), with the trapped air their sum.
        summaries = []
        for d in (ref_dir, run_dir):
            with open(os.path.join(d, "run_summary.json")) as f:
                summaries.append(json.load(f).get("air"))
        if summaries[0] is None or summaries[0] != summaries[1]:
            print("check_resume: run_summary.json's air is missing or differs after the resume:", summaries)
            return 1
        air = summaries[0]
        last_time = max(float(l.split(",")[0]) for l in bubble_rows)
        at_stop = {int(l.split(",")[1]): float(l.split(",")[4]) for l in bubble_rows
                   if float(l.split(",")[0]) == last_time and l.rstrip("\n").split(",")[8] == ""}
        in_summary = {b["id"]: b["air_mass_kg"] for b in air["bubbles"]}
        if set(at_stop) != set(in_summary) or any(abs(at_stop[i] - in_summary[i]) > 1e-8 * max(1.0, abs(at_stop[i]))
                                                  for i in at_stop) or \
                abs(air["trapped_air_mass_kg"] - sum(in_summary.values())) > 1e-15:
            print("check_resume: run_summary.json's bubbles differ from bubbles.csv at the stop:", in_summary, at_stop)
            return 1
        print(f"check_resume: {len(names)} files identical after {kills} kill(s) and resume; "
              f"{orifice[0]:.3g} kg/m of air let out through the orifice")
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
