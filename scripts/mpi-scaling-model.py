#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Weak scaling of ladle-solve on MPI ranks, on paper (issue 19), from scripts/bench-mpi's
measurements in its folder (default out/bench-mpi):

  t_p      s per fluid particle-step, one rank, one thread (the 3D dam break)
  f_2..8   halo copies per own particle for 2, 4 and 8 subdomains (measured), and for an
           interior box of n particles (26 neighbours) f = (1 + 2 w / n^(1/3))^3 - 1, with the
           halo width w = 2h / dx = 2.6
  alpha    one-way latency of a small message, beta the bandwidth of 8 MB ones (ping-pong)
  t_cell   s per cavity cell of one air detection (every rank runs the whole detection)

Per step, for n = 10 M / 64 fluid particles a rank (weak scaling: the same n on every P):
  compute   t_p n (1 + (1 - r) f)             the copies are the rates' sources only (since
            2026-12-22): they cost the step's other phases, r being the rates' share of it
  halo      2 (neighbours + P) alpha + f n 144 B / beta      alltoall counts and the copies
  migrate   (neighbours + P) alpha (the movers are few)
  reduce    12 reductions x ceil(log2 P) x alpha (dt, diagnostics, stop flags, Shepard sums)
  air       every 100 steps: the gather of every particle (32 B) and the whole detection
            (8 cavity cells a particle at dx/2 in a full mold) on every rank
and the efficiency is compute(1) / the sum. Prints a table; measured figures are in
docs/performance.md with their date and commit.

  mpi-scaling-model.py [FOLDER]
"""
import csv
import glob
import json
import math
import os
import sys

folder = sys.argv[1] if len(sys.argv) > 1 else "out/bench-mpi"
one = json.load(open(os.path.join(folder, "summary-1_rank,_1_thread.json")))
t_p = one["wall_seconds"] / (one["steps"] * one["fluid_particles"])
ph = one["phase_seconds"]
rates_share = ph["rates"] / one["wall_seconds"]
# The bench's cavity: its cells at dx/2 (the tank of data/molds/dam_break_tank.stl, mm).
dx = 2.5e-3
cells = (343.9e-3 * 143.875e-3 * 57.15e-3) / (dx / 2) ** 3
detections = max(1, one["steps"] // 100)
t_cell = ph.get("air_detect", 0.0) / detections / cells
rows = list(csv.DictReader(open(os.path.join(folder, "pingpong.csv"))))
alpha = float(rows[0]["one_way_latency_us"]) * 1e-6
beta = float(rows[-1]["bandwidth_MB_s"]) * 1e6
measured = {}
for path in glob.glob(os.path.join(folder, "summary-halo-*.json")):
    p = int(path.rsplit("-", 1)[1].split(".")[0])
    measured[p] = json.load(open(path))["mpi"]["halo_copies_per_own_particle"]
print(f"inputs: t_p = {t_p * 1e6:.3f} us per particle-step (1 rank, 1 thread), t_cell = {t_cell * 1e9:.1f} ns per "
      f"cavity cell and detection, rates {100 * rates_share:.0f} % of the step, alpha = {alpha * 1e6:.2f} us, beta = {beta / 1e9:.2f} GB/s; measured halo "
      + ", ".join(f"{p}: {measured[p]:.3f}" for p in sorted(measured)))

n = 10e6 / 64
w = 2.6
interior = (1 + 2 * w / n ** (1 / 3)) ** 3 - 1


def halo_fraction(p):
    # An RCB box of P = 2^k has a cut on min(k, 6) of its six faces (interior from 64 on); a
    # face's share of the interior halo is about a sixth.
    k = int(round(math.log2(p))) if p > 1 else 0
    return interior * min(k, 6) / 6


def step(p, with_air):
    f = halo_fraction(p)
    neighbours = min(26, 3 ** min(int(round(math.log2(p))), 3) - 1) if p > 1 else 0
    comp = t_p * n * (1 + (1 - rates_share) * f)
    halo = (2 * (neighbours + p) * alpha + f * n * 144 / beta) if p > 1 else 0.0
    migrate = (neighbours + p) * alpha if p > 1 else 0.0
    reduce = 12 * math.ceil(math.log2(p)) * alpha if p > 1 else 0.0
    air = 0.0
    if with_air:
        air = (32 * n * p / beta if p > 1 else 0.0) / 100 + 8 * n * p * t_cell / 100
    return comp, halo, migrate, reduce, air


base = step(1, False)[0]
print(f"n = {n:.0f} fluid particles a rank; interior halo fraction {interior:.3f}")
print("ranks  particles  halo   compute_s  exchange_s  air_s   efficiency  efficiency_with_air")
for p in (1, 2, 4, 8, 16, 32, 64):
    comp, halo, migrate, reduce, air = step(p, True)
    e = base / (comp + halo + migrate + reduce)
    e_air = base * (1 + 8 * n * t_cell / 100 / base) / (comp + halo + migrate + reduce + air)
    print(f"{p:5d}  {n * p / 1e6:8.2f} M  {halo_fraction(p):.3f}  {comp:9.4f}  {halo + migrate + reduce:10.5f}  "
          f"{air:6.4f}  {100 * e:9.1f} %  {100 * e_air:9.1f} %")
