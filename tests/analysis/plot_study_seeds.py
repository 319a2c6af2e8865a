#!/usr/bin/python3
"""Seed pooling of scripts/plot_study.py on a synthetic study whose answers are worked by hand.

Usage: /usr/bin/python3 plot_study_seeds.py SCRIPTS_DIR WORK_DIR   (prints checks; exit 1 on a failure)

The study: mu = 0.1, kappa = 0, 0.2, 0.4, seeds 1 and 2 (six runs), as `softpack sweep` writes it
when it sweeps Particles/Seed (a `seed` column, runs/soft_fraction=K/friction_coefficient=M/seed=S).
  phi, seed 1: 0.80, 0.84, 0.88 -> slope 0.2, intercept 0.80, R2 = 1
  phi, seed 2: 0.81, 0.83, 0.87 -> slope 0.15, intercept 0.806667, R2 = 27/28 (residuals
               1/300, -2/300, 1/300: SS_res = 6/90000, SS_tot = 168/90000)
  pooled fit:  slope 0.175 +- 0.025, intercept 0.803333 +- 0.003333, R2 0.982143 +- 1/56
               (with two seeds the standard error is half their difference)
  points:      phi(kappa = 0) = 0.805 +- 0.005
Cells (cos 2(theta_c - theta_sigma) = +-1: theta_sigma = theta_c or theta_c + pi/2), kappa = 0.4:
  seed 1: (n 3, cos -1, mixed) x 2, (4, +1, hard), (7, +1, soft)            S = 0
  seed 2: (3, -1, hard), (3, +1, soft), (5, +1, mixed), (6, -1, hard)       S = 0
  by order:       3: (-1 + 0)/2 = -0.5 +- 0.5, 2 cells, fraction 0.5 +- 0
                  4: only seed 1 has one: S = 1 (no s.e.), 0.5 cells, fraction 0.125 +- 0.125
                  5: only seed 2: S = 1;  6+: (1 - 1)/2 = 0 +- 1
  by composition: hard (1, -1) -> 0 +- 1; mixed (-1, 1) -> 0 +- 1; soft (1, 1) -> 1 +- 0
The kappa = 0 runs have a cells.csv without n_soft_corners (written before the split existed)
and no soft body: all their cells count as hard. kappa = 0.2: one hard triangle, cos +1.
"""
import math
import os
import shutil
import sys

scripts, work = sys.argv[1], sys.argv[2]
sys.path.insert(0, scripts)
import plot_study  # noqa: E402

n_failed = 0


def check(what, value, expected, tol=1e-9):
    """expected None: value must be null (None or NaN)."""
    global n_failed
    if expected is None:
        ok = value is None or (isinstance(value, float) and math.isnan(value))
        value = math.nan
    else:
        ok = value is not None and abs(value - expected) <= tol
    n_failed += not ok
    shown = f"{'null':>12s}" if expected is None and ok else f"{value:12.6f}"
    print(f"{what:<52s} {shown}  {'ok' if ok else 'FAILED'}")


study = os.path.join(work, "seed_study")
shutil.rmtree(study, ignore_errors=True)
os.makedirs(study)
phi = {(0.0, 1): 0.80, (0.2, 1): 0.84, (0.4, 1): 0.88, (0.0, 2): 0.81, (0.2, 2): 0.83, (0.4, 2): 0.87}
half = math.pi / 2
cells = {  # (order, cos, n_soft_corners)
    (0.4, 1): [(3, -1, 1), (3, -1, 2), (4, 1, 0), (7, 1, 7)],
    (0.4, 2): [(3, -1, 0), (3, 1, 3), (5, 1, 2), (6, -1, 0)],
    (0.2, 1): [(3, 1, 0)], (0.2, 2): [(3, 1, 0)],
    (0.0, 1): [(3, 1, 0), (4, -1, 0)], (0.0, 2): [(3, 1, 0), (5, 1, 0)],
}
rows = []
for (kappa, seed), p in sorted(phi.items()):
    run = f"soft_fraction={kappa:g}/friction_coefficient=0.1/seed={seed}"
    d = os.path.join(study, "runs", run)
    os.makedirs(d)
    old = kappa == 0
    with open(os.path.join(d, "cells.csv"), "w") as f:
        f.write("cell,order,area,x,y,sigma_xx,sigma_yy,sigma_xy,h,h_hat,theta_c,theta_sigma"
                + ("" if old else ",n_soft_corners") + "\n")
        for k, (n, c, soft) in enumerate(cells[(kappa, seed)]):
            ts = 1.0 if c > 0 else 1.0 + half
            f.write(f"{k},{n},1,0,0,1,1,0,0.1,1,1.0,{ts!r}" + ("" if old else f",{soft}") + "\n")
    s = sum(c for _, c, _ in cells[(kappa, seed)]) / len(cells[(kappa, seed)])
    n_soft = 0 if kappa == 0 else 4
    rows.append(f"{kappa:g},0.1,{seed},{run},0,{p},4,0.1,40,{n_soft},{s},{len(cells[(kappa, seed)])},true")
with open(os.path.join(study, "sweep.csv"), "w") as f:
    f.write("soft_fraction,friction_coefficient,seed,run,exit_code,phi,z,eta,n_particles,n_soft,coaxiality_S,"
            "n_cells,jammed\n" + "\n".join(rows) + "\n")

s = plot_study.Study(study, os.path.join(work, "seed_study_figures"))
os.makedirs(s.out, exist_ok=True)
print("# pooled points")
check("  runs", len(s.all_runs), 6)
check("  (kappa, mu) points", len(s.runs), 3)
p0 = next(p for p in s.runs if p["kappa"] == 0)
check("  phi(kappa = 0): mean over seeds", p0["phi"], 0.805)
check("  phi(kappa = 0): standard error", s.seed_se(p0, "phi"), 0.005)
check("  seeds at kappa = 0", p0["n_seeds"], 2)

print("# fig03: phi(kappa) fitted per seed")
s.fig03()
f = s.trends["phi_vs_kappa"]["per_mu"]["0.1"]
check("  slope", f["slope"], 0.175)
check("  slope s.e.", f["slope_se"], 0.025)
check("  intercept", f["intercept"], (0.80 + (0.81 + 0.83 + 0.87) / 3 - 0.15 * 0.2) / 2)
check("  intercept s.e.", f["intercept_se"], 0.01 / 3)
check("  R2", f["R2"], (1 + 27 / 28) / 2)
check("  R2 s.e.", f["R2_se"], 1 / 56)
check("  seed 2 alone: slope", f["per_seed"]["2"]["slope"], 0.15)
check("  seeds fitted", f["n_seeds"], 2)

print("# one seed: the plain least-squares line, no s.e.")
one = plot_study.seed_linear_fit([0, 0.2, 0.4], [0.81, 0.83, 0.87], [None] * 3)
check("  slope", one["slope"], 0.15)
check("  R2", one["R2"], 27 / 28)
check("  slope s.e. is null", one["slope_se"], None)

print("# fig18: S by order and composition, kappa = 0.4, mean +- s.e. over seeds")
s.fig18()
t = s.trends["coaxiality_S_split"]
o, c = t["order"]["0.1"]["0.4"], t["composition"]["0.1"]["0.4"]
check("  n = 3: S", o["3"]["S"], -0.5)
check("  n = 3: S s.e.", o["3"]["S_se"], 0.5)
check("  n = 3: cells", o["3"]["n_cells"], 2)
check("  n = 3: fraction", o["3"]["fraction"], 0.5)
check("  n = 3: fraction s.e.", o["3"]["fraction_se"], 0)
check("  n = 4: S (seed 1 only)", o["4"]["S"], 1)
check("  n = 4: S s.e. is null", o["4"]["S_se"], None)
check("  n = 4: fraction", o["4"]["fraction"], 0.125)
check("  n = 4: fraction s.e.", o["4"]["fraction_se"], 0.125)
check("  n = 5: S (seed 2 only)", o["5"]["S"], 1)
check("  n = 6+: S", o["6+"]["S"], 0)
check("  n = 6+: S s.e.", o["6+"]["S_se"], 1)
check("  hard: S", c["hard"]["S"], 0)
check("  hard: S s.e.", c["hard"]["S_se"], 1)
check("  mixed: S", c["mixed"]["S"], 0)
check("  soft: S", c["soft"]["S"], 1)
check("  soft: S s.e.", c["soft"]["S_se"], 0)
k0 = t["composition"]["0.1"]["0"]
check("  kappa = 0, no n_soft_corners column: hard cells", k0["hard"]["n_cells"], 2)
check("  kappa = 0: hard S (1 - 1 and 1 + 1)/2 per seed", k0["hard"]["S"], 0.5)
check("  every run: |sum n_k S_k / n - S|", t["max_abs_count_weighted_minus_S"], 0, 1e-12)
check("  figures written (fig03, fig18)", len(s.written), 2)

print("all checks passed" if not n_failed else "SOME CHECKS FAILED")
sys.exit(1 if n_failed else 0)
