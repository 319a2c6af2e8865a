#!/usr/bin/python3
"""step-6: P(f/<f>) of one or more networks on a log scale, with the fitted exponential tails.

Usage: plot.py OUT.png STEP6.csv LABEL [STEP6.csv LABEL ...]   (CSV files written by step-6)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
fig, ax = plt.subplots(figsize=(6.5, 4.5))
pairs = sys.argv[2:]
for k, (path, label) in enumerate(zip(pairs[0::2], pairs[1::2])):
    rows = list(csv.DictReader(open(path)))
    mid = [0.5 * (float(r["x_low"]) + float(r["x_high"])) for r in rows]
    pdf = [float(r["pdf"]) for r in rows]
    colour = "C%d" % k
    ax.semilogy([m for m, p in zip(mid, pdf) if p > 0], [p for p in pdf if p > 0], "o", ms=4,
                color=colour, label=label)
    fit = [(m, float(r["tail_fit_pdf"])) for m, r in zip(mid, rows) if r["tail_fit_pdf"]]
    ax.semilogy([m for m, _ in fit], [f for _, f in fit], "-", color=colour, lw=1.2,
                label=label + ": exponential fit, f/<f> > 1")
ax.set_xlabel(r"$f/\langle f\rangle$ (grain-grain normal forces)")
ax.set_ylabel(r"$P(f/\langle f\rangle)$")
ax.set_ylim(5e-4, 2)
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=110)
