#!/usr/bin/python3
"""step-7: phi(P/E) of the single grain for each law, and each Gent law's phi minus neo-Hookean's.

Usage: plot.py OUT.png STEP7.csv   (the CSV file step-7 writes: law,P_over_E,phi,area_ratio)
"""
import csv
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, path = sys.argv[1:3]
curves = {}
for r in csv.DictReader(open(path)):
    curves.setdefault(r["law"], []).append((float(r["P_over_E"]), float(r["phi"])))
curves = {law: np.array(rows) for law, rows in curves.items()}
nh = curves["neo-Hookean"]

fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
for k, (law, c) in enumerate(curves.items()):
    style = dict(ls="--", marker="", lw=1, color="k") if "1e+06" in law else dict(marker=".", ms=4, lw=1, color="C%d" % k)
    a.plot(c[:, 0], c[:, 1], label=law + (" (the check)" if "1e+06" in law else ""), **style)
    b.plot(nh[1:, 0], np.interp(nh[1:, 0], c[:, 0], c[:, 1]) - nh[1:, 1], label=law, **style)
a.axhline(np.pi / 4, color="gray", lw=0.5)
a.set_xlabel("P / E")
a.set_ylabel("φ = A / L²")
a.set_title("one soft disc in four walls, ν = 0.495")
a.legend(fontsize=8)
b.set_xlabel("P / E")
b.set_ylabel("φ − φ(neo-Hookean) at equal P")
b.set_title("the Gent laws against neo-Hookean")
b.axhline(0, color="gray", lw=0.5)
b.legend(fontsize=8)
for ax in (a, b):
    ax.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=110)
