#!/usr/bin/python3
"""The biaxial study (doc/study/biaxial/study.prm, issue 15): table and figure.

Usage: /usr/bin/python3 scripts/plot_biaxial_study.py [STUDY_DIR]   (default doc/study/biaxial)
Reads every finished run under STUDY_DIR/runs (summary.json: the peak q/p, the steady means over
the second half of the axial strain, the dilatancy; biaxial.csv: the curves) and writes
STUDY_DIR/biaxial_study.md (per soft fraction: mean ± standard error over the seeds of the peak
q/p, the steady q/p, sigma_yy/sigma0, phi, z, n and S, S of the jammed state before the loading, the
steady dilatancy rate -d eps_v/d eps_yy, and the number of seeds) and STUDY_DIR/biaxial_study.png
((a) q/p, (b) eps_v, (c) S against eps_yy, each run a thin line, the seeds' mean per kappa a thick
one; (d) S at jamming and steady against kappa). Runs still missing are listed, not guessed.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_biaxial import columns as curves  # noqa: E402  (biaxial.csv as named columns)
from seed_means import runs_by_soft_fraction, seed_table  # noqa: E402

study = sys.argv[1] if len(sys.argv) > 1 else "doc/study/biaxial"
measures = [("peak q/p", "biaxial_peak_q_over_p"), ("steady q/p", "biaxial_steady_q_over_p"),
            ("sigma_yy/sigma0", "biaxial_steady_stress_yy_over_sigma0"), ("phi", "biaxial_steady_phi"),
            ("z", "biaxial_steady_z"), ("n", "biaxial_steady_mean_cell_order"),
            ("S", "biaxial_steady_coaxiality_S"), ("S at eps = 0 (jammed)", "S_jammed"),
            ("-d eps_v/d eps_yy", "biaxial_steady_dilatancy_rate")]




runs, missing = runs_by_soft_fraction(study)
for kappa in runs:
    for d, summ in runs[kappa]:
        start = curves(os.path.join(d, "biaxial.csv"))["coaxiality_S"]  # the first row: the jammed state
        summ["S_jammed"] = float(start[0]) if len(start) else float("nan")
if not runs:
    sys.exit(f"plot_biaxial_study.py: no finished run under {study}/runs")

kappas = sorted(runs)
first = runs[kappas[0]][0][1]
target = first["biaxial_axial_strain_reached"]
scene = (f"N = {first['n_particles']}, mu = {first['friction_coefficient']:g}, "
         f"I = {first['biaxial_inertial_number']:g}, sigma_xx = sigma0")
lines = [f"Biaxial test between walls to eps_yy = {target:.3g} (steady: eps_yy in [{target / 2:.3g}, {target:.3g}]), "
         f"{scene}; mean ± standard error over the seeds (their number in brackets). Made by "
         f"scripts/plot_biaxial_study.py from {study}/runs.", ""]
rows, table = seed_table(runs, measures)
lines += rows
if missing:
    lines += ["", "Not finished: " + ", ".join(missing)]
with open(os.path.join(study, "biaxial_study.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))

fig, ax = plt.subplots(1, 4, figsize=(16, 3.8))
colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
grid = np.linspace(0, target, 101)
for a, column, label in [(ax[0], "q_over_p", r"$q/p = \sin\phi_m$"),
                         (ax[1], "volumetric_strain", r"$\varepsilon_v$ (compression > 0)"),
                         (ax[2], "coaxiality_S", "co-axiality S")]:
    for c, k in zip(colours, kappas):
        ys = []
        for d, _ in runs[k]:
            cv = curves(os.path.join(d, "biaxial.csv"))
            ok = np.isfinite(cv[column])
            a.plot(cv["axial_strain"][ok], cv[column][ok], color=c, lw=0.5, alpha=0.5)
            ys.append(np.interp(grid, cv["axial_strain"][ok], cv[column][ok]))
        a.plot(grid, np.mean(ys, axis=0), color=c, lw=2, label=rf"$\kappa$ = {k:g}")
    a.set_xlabel(r"axial strain $\varepsilon_{yy}$")
    a.set_ylabel(label)
ax[0].legend()
ax[2].axhline(0, color="grey", lw=0.8)
for name, marker in [("S at eps = 0 (jammed)", "s"), ("S", "o")]:
    m = [table[(k, name)][0] for k in kappas]
    e = [table[(k, name)][1] if math.isfinite(table[(k, name)][1]) else 0 for k in kappas]
    ax[3].errorbar(kappas, m, yerr=e, marker=marker, capsize=3,
                   label="jammed (start)" if name != "S" else "steady under load")
ax[3].axhline(0, color="grey", lw=0.8)
ax[3].set_xlabel(r"soft fraction $\kappa$")
ax[3].set_ylabel("co-axiality S")
ax[3].legend()
fig.suptitle(f"Biaxial test of hard-soft mixtures: {scene} (thick: mean over the seeds; error bars: s.e.)")
fig.tight_layout()
out = os.path.join(study, "biaxial_study.png")
fig.savefig(out, dpi=110)
print("wrote", out)
