#!/usr/bin/python3
"""step-8: pressure against packing fraction and against volumetric strain along the cycles.

Usage: plot.py OUT.png STEP8.csv [OTHER.csv]   (the CSV files step-8 writes:
step,cycle,branch,pressure_over_sigma0,phi,volumetric_strain); the first cycle of OTHER.csv, a
run of the same packing at another strain rate, is drawn in black in the right panel.
"""
import csv
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, path = sys.argv[1:3]
other = sys.argv[3] if len(sys.argv) > 3 else None


def read_segments(path):
    """Consecutive rows of one (cycle, branch) form a segment."""
    segments = []
    for r in csv.DictReader(open(path)):
        key = (int(float(r["cycle"])), r["branch"])
        if not segments or segments[-1][0] != key:
            segments.append((key, []))
        segments[-1][1].append((float(r["phi"]), float(r["pressure_over_sigma0"]), float(r["volumetric_strain"])))
    # Strain from the jammed state at the end of the first compression.
    eps0 = [s for (c, b), s in segments if b == "compression"][-1][-1][2]
    return segments, eps0


segments, eps0 = read_segments(path)

fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.4))
for (cycle, branch), pts in segments:
    p = np.array(pts)
    if branch == "compression":
        style = dict(color="0.6", lw=1, label="compression from the gas")
    elif branch == "hold":
        style = dict(color="k", lw=1.5, label="hold at σ₀ until jammed")
    else:
        style = dict(color="C%d" % (cycle - 1), lw=1.2, ls="-" if branch == "unloading" else "--",
                     label="cycle %d, %s" % (cycle, branch))
    a.plot(p[:, 0], p[:, 1], **style)
    if branch != "compression":
        b.plot(1e3 * (p[:, 2] - eps0), p[:, 1], **style)
    else:
        loaded = p[:, 1] > 0.02
        b.plot(1e3 * (p[loaded, 2] - eps0), p[loaded, 1], **style)
# Both panels show the cycles and the end of the compression.
phis = np.array([q[0] for (c, br), pts in segments if br != "compression" for q in pts])
a.set_xlim(phis.min() - 0.04, phis.max() + 0.01)
if other:
    first = True
    segs, e0 = read_segments(other)
    for (cycle, branch), pts in segs:
        if cycle == 1 and branch in ("unloading", "reloading"):
            p = np.array(pts)
            b.plot(1e3 * (p[:, 2] - e0), p[:, 1], color="k", lw=0.8, ls="-" if branch == "unloading" else "--",
                   label="cycle 1 of %s" % other if first else None)
            first = False
    b.legend(fontsize=7, loc="upper left")
a.set_xlabel("φ")
a.set_ylabel("P / σ₀  (mean wall pressure)")
a.set_title("pressure and packing fraction")
a.legend(fontsize=7, loc="upper left")
a.set_ylim(0, 1.08)
b.set_xlabel("volumetric strain ln(A_J / A) × 10³  (A_J: area when first jammed)")
b.set_ylabel("P / σ₀")
b.set_title("the loops: area = work per cycle")
cycling = np.array([q[2] for (c, br), pts in segments if br != "compression" for q in pts])
lo, hi = 1e3 * (cycling.min() - eps0), 1e3 * (cycling.max() - eps0)
b.set_xlim(lo - 0.5 * (hi - lo), hi + 0.1 * (hi - lo))
b.set_ylim(0, 1.08)
for ax in (a, b):
    ax.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=110)
