#!/usr/bin/python3
"""Issue 13's chart: the single grain's error in phi against nodes and against cost, per family.

Usage: plot_single_grain_chart.py [CSV] [OUT.png]
  CSV     bench/results/single_grain_convergence.csv (bench/single_grain_convergence.sh and
          bench/face_contacts_single_grain.sh write its rows; no run here)
  OUT.png doc/figures/single_grain_chart.png

Four panels: the largest |error in phi| over P/E in (0, 1] and |error| at P/E = 0.2, each
against nodes per body (explicit and implicit runs) and against the explicit run's microseconds
per body-step (the implicit rows have no step). Colour: the family (uniform Q1-Q4, boundary-
refined Q1-Q4); filled: explicit, open: implicit; contact integration: circles the node law,
triangles and diamonds along the faces (4 and 8 Gauss points). The reference (the finest
implicit run, error 0) and the knob rows (penalty, damping, tolerance variants) are left out.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

src = sys.argv[1] if len(sys.argv) > 1 else "bench/results/single_grain_convergence.csv"
out = sys.argv[2] if len(sys.argv) > 2 else "doc/figures/single_grain_chart.png"

rows = []
for r in csv.DictReader(open(src)):
    if r["family"] == "knob" or "_kn1e1" in r["run"] or float(r["max_phi_error"]) == 0:
        continue
    contact = "faces 8" if r["run"].endswith("_faces8") else "faces 4" if r["run"].endswith("_faces4") else "nodes"
    degree = r["run"][:2].upper()  # q1..q4
    refined = "boundary-refined" in r["family"]
    rows.append({
        "run": r["run"], "family": f"{degree} {'boundary-refined' if refined else 'uniform'}",
        "explicit": r["solver"] == "explicit", "contact": contact, "nodes": int(r["n_nodes"]),
        "us": float(r["us_per_body_step"]), "max": abs(float(r["max_phi_error"])),
        "at02": abs(float(r["phi_error_at_0.2"])),
    })

families = sorted({r["family"] for r in rows})
colours = dict(zip(families, plt.cm.tab10.colors))
markers = {"nodes": "o", "faces 4": "^", "faces 8": "D"}

fig, axes = plt.subplots(2, 2, figsize=(11, 8.5), constrained_layout=True)
for col, (key, label) in enumerate([("max", "largest |Δφ| over P/E ∈ (0, 1]"), ("at02", "|Δφ| at P/E = 0.2")]):
    for row, (xkey, xlabel) in enumerate([("nodes", "nodes per body"), ("us", "µs per body-step (explicit)")]):
        ax = axes[row][col]
        for r in rows:
            if math.isnan(r[xkey]) or r[key] <= 0:
                continue
            c = colours[r["family"]]
            ax.scatter(r[xkey], max(r[key], 1e-5), marker=markers[r["contact"]], s=46,
                       facecolors=c if r["explicit"] else "none", edgecolors=c, linewidths=1.3, zorder=3)
            if r["explicit"] and "_r0_b2_" in r["run"]:  # the packing template: nodes against faces
                dy = {"nodes": -9, "faces 4": 3, "faces 8": 3}[r["contact"]]
                ax.annotate(r["contact"], (r[xkey], r[key]), fontsize=7, xytext=(5, dy), textcoords="offset points")
        ax.set_xscale("log"), ax.set_yscale("log")
        ax.set_xlabel(xlabel), ax.set_ylabel(label)
        ax.axhline(2e-3 if key == "max" else 1e-3, color="grey", lw=0.8, ls="--")
        ax.grid(True, which="both", alpha=0.3)
handles = [plt.Line2D([], [], ls="", marker="s", color=colours[f], label=f) for f in families]
handles += [plt.Line2D([], [], ls="", marker=m, color="k", mfc="none", label=f"contacts: {k}") for k, m in markers.items()]
handles += [plt.Line2D([], [], ls="", marker="o", color="k", label="explicit (filled)"),
            plt.Line2D([], [], ls="", marker="o", color="k", mfc="none", label="implicit (open)"),
            plt.Line2D([], [], color="grey", ls="--", label="issue 13's goal")]
axes[0][1].legend(handles=handles, fontsize=7, loc="upper right")
fig.suptitle("Single grain against the converged curve (Q2, 3 + 2 refinements, implicit): error against nodes and cost")
fig.savefig(out, dpi=110)
print(f"{len(rows)} runs drawn into {out}")
