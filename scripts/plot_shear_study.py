#!/usr/bin/python3
"""The shear study (doc/study/shear/study.prm, issue 15 item 5): table and figure.

Usage: /usr/bin/python3 scripts/plot_shear_study.py [STUDY_DIR]   (default doc/study/shear)
Reads every finished run under STUDY_DIR/runs (summary.json: the steady means over the second half
of the shear strain; shear.csv: the curves) and writes STUDY_DIR/shear_study.md (per soft fraction:
mean ± standard error over the seeds of the steady mu_eff = <tau>/<sigma_n>, sigma_n/sigma0, phi,
z, n and S, S of the jammed state before the shear, and the number of seeds) and STUDY_DIR/shear_study.png ((a) mu_eff, (b) phi, (c) S
against kappa, error bars the standard error over the seeds; (d) S against gamma, each run a thin
line, the seeds' mean per kappa a thick one). Runs still missing are listed, not guessed.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_shear import columns as curves  # noqa: E402  (shear.csv as named columns)
from seed_means import runs_by_soft_fraction, seed_table  # noqa: E402

study = sys.argv[1] if len(sys.argv) > 1 else "doc/study/shear"
measures = [("mu_eff", "shear_steady_mu_eff"), ("sigma_n/sigma0", "shear_steady_normal_stress_over_sigma0"),
            ("phi", "shear_steady_phi"), ("z", "shear_steady_z"), ("n", "shear_steady_mean_cell_order"),
            ("S", "shear_steady_coaxiality_S"), ("S at gamma = 0 (jammed)", "S_jammed")]




runs, missing = runs_by_soft_fraction(study)
for kappa in runs:
    for d, summ in runs[kappa]:
        start = curves(os.path.join(d, "shear.csv"))["coaxiality_S"]  # the first row: the jammed state
        summ["S_jammed"] = float(start[0]) if len(start) else float("nan")
if not runs:
    sys.exit(f"plot_shear_study.py: no finished run under {study}/runs")

kappas = sorted(runs)
first = runs[kappas[0]][0][1]
gamma = first["shear_strain_reached"]
scene = (f"N = {first['n_particles']}, mu = {first['friction_coefficient']:g}, I = {first['shear_inertial_number']:g}, "
         f"sigma_n = {first['shear_normal_stress']:g} Pa")
lines = [f"Steady state of simple shear (gamma in [{gamma / 2:.3g}, {gamma:.3g}]), {scene}, periodic cell; mean ± "
         f"standard error over the seeds (their number in brackets). Made by scripts/plot_shear_study.py from "
         f"{study}/runs.", ""]
rows, table = seed_table(runs, measures)
lines += rows
if missing:
    lines += ["", "Not finished: " + ", ".join(missing)]
with open(os.path.join(study, "shear_study.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))

fig, ax = plt.subplots(1, 4, figsize=(16, 3.8))
for a, name, label in [(ax[0], "mu_eff", r"steady $\mu_{eff} = \langle\tau\rangle/\langle\sigma_n\rangle$"),
                       (ax[1], "phi", r"steady $\phi$"), (ax[2], "S", "steady co-axiality S")]:
    m = [table[(k, name)][0] for k in kappas]
    e = [table[(k, name)][1] if math.isfinite(table[(k, name)][1]) else 0 for k in kappas]
    a.errorbar(kappas, m, yerr=e, marker="o", capsize=3)
    a.set_xlabel(r"soft fraction $\kappa$")
    a.set_ylabel(label)
ax[2].axhline(0, color="grey", lw=0.8)
colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
for c, k in zip(colours, kappas):
    grid = np.linspace(0, gamma, 101)
    ys = []
    for d, _ in runs[k]:
        cv = curves(os.path.join(d, "shear.csv"))
        ok = np.isfinite(cv["coaxiality_S"])
        ax[3].plot(cv["shear_strain"][ok], cv["coaxiality_S"][ok], color=c, lw=0.5, alpha=0.5)
        ys.append(np.interp(grid, cv["shear_strain"][ok], cv["coaxiality_S"][ok]))
    ax[3].plot(grid, np.mean(ys, axis=0), color=c, lw=2, label=rf"$\kappa$ = {k:g}")
ax[3].axhline(0, color="grey", lw=0.8)
ax[3].set_xlabel(r"shear strain $\gamma$")
ax[3].set_ylabel("S")
ax[3].legend()
fig.suptitle(f"Simple shear of hard-soft mixtures: {scene} (error bars: s.e. over the seeds)")
fig.tight_layout()
out = os.path.join(study, "shear_study.png")
fig.savefig(out, dpi=110)
print("wrote", out)
