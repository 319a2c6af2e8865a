#!/usr/bin/python3
"""Single-grain curves: φ(P/E) per run, error against the finest implicit run, and the chart.
Usage: plot_single_grain.py RUNS_DIR OUT.csv OUT.png

Errors are taken at each run's own load steps against the reference interpolated there (the
reference has 160 load steps; interpolating a 40-step curve instead would add its own error where
φ rises steeply, ≈ 2e-3 near P/E = 0.02). Columns: the largest error over P/E ∈ (0, 1], over
[0.1, 0.3] (around the study's σ₀/E = 0.2), the signed error at the load step nearest P/E = 0.2,
the mean; µs per body-step for explicit runs (wall time / steps: one body)."""
import json, os, re, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

runs_dir, out_csv, out_png = sys.argv[1:4]
reference = "q2_r3_b2_selective_reduced_implicit_n160"
runs = {}
for tag in sorted(os.listdir(runs_dir)):
    d = os.path.join(runs_dir, tag)
    if not os.path.isdir(d):
        continue
    if not os.path.exists(os.path.join(d, "summary.json")):
        print(f"{tag}: no summary.json (the run stopped), left out")
        continue
    runs[tag] = (np.loadtxt(os.path.join(d, "single_grain.csv"), delimiter=",", skiprows=1),
                 json.load(open(os.path.join(d, "summary.json"))))
ref = runs[reference][0]


def family(tag):
    """uniform Qp, boundary-refined Qp, or the default explicit run with one knob turned."""
    m = re.match(r"q(\d)_r(\d)(_b(\d))?_", tag)
    if tag.startswith("q2_r2_selective_reduced_explicit_"):
        return "knob"
    return f"Q{m.group(1)} " + ("boundary-refined" if m.group(3) else "uniform")


def errors(curve):
    c = curve[(curve[:, 0] > 0) & (curve[:, 0] <= ref[-1, 0])]
    e = c[:, 1] - np.interp(c[:, 0], ref[:, 0], ref[:, 1])
    band = (c[:, 0] >= 0.1) & (c[:, 0] <= 0.3)
    at = np.abs(c[:, 0] - 0.2).argmin()
    return np.abs(e).max(), np.abs(e[band]).max(), e[at], np.abs(e).mean()


rows = []
with open(out_csv, "w") as out:
    out.write("run,family,solver,n_nodes,wall_seconds,steps,us_per_body_step,max_phi_error,"
              "max_phi_error_0.1_0.3,phi_error_at_0.2,mean_phi_error,area_ratio_at_end,P_over_E_at_end\n")
    for tag, (curve, summary) in runs.items():
        solver = summary.get("solver", "explicit")
        e_max, e_band, e_02, e_mean = errors(curve)
        us = 1e6 * summary["wall_seconds"] / summary["steps"] if solver == "explicit" else float("nan")
        rows.append((tag, family(tag), solver, summary["n_nodes"], us, e_max, e_band))
        out.write(f"{tag},{family(tag)},{solver},{summary['n_nodes']},{summary['wall_seconds']:.3f},{summary['steps']},"
                  f"{us:.2f},{e_max:.5f},{e_band:.5f},{e_02:+.5f},{e_mean:.5f},{curve[-1, 2]:.6f},{curve[-1, 0]:.6f}\n")

fig, (a, b, c) = plt.subplots(1, 3, figsize=(16, 4.6))
for tag, (curve, summary) in runs.items():
    if tag in (reference, "q2_r1_selective_reduced_implicit", "q2_r0_b2_selective_reduced_implicit",
               "q2_r1_b1_selective_reduced_implicit", "q2_r1_b2_selective_reduced_implicit"):
        a.plot(curve[:, 0], curve[:, 1], ".-", ms=3, lw=1, label=f"{tag.replace('_selective_reduced', '')} ({summary['n_nodes']} nodes)")
a.axhline(np.pi / 4, color="gray", lw=0.5)
a.set_xlabel("P / E"); a.set_ylabel("φ = A / L²"); a.set_title("one soft disc, ν = 0.495, four walls")
a.legend(fontsize=7)
styles = {}
for i, fam in enumerate(sorted({r[1] for r in rows})):
    styles[fam] = dict(color=f"C{i}", marker="s" if "boundary" in fam else "^" if fam == "knob" else "o")
for tag, fam, solver, nodes, us, e_max, e_band in rows:
    if tag.startswith(reference):
        continue
    st = styles[fam]
    filled = solver == "implicit"
    b.loglog(nodes, e_max, st["marker"], color=st["color"], mfc=st["color"] if filled else "none", ms=6)
    if solver == "explicit":
        c.loglog(us, e_max, st["marker"], color=st["color"], mfc="none", ms=6)
        c.annotate(tag.replace("_selective_reduced_explicit", "").replace("q2_r2_", ""), (us, e_max), fontsize=5)
    else:
        b.annotate(tag.replace("_selective_reduced_implicit", ""), (nodes, e_max), fontsize=5)
for fam, st in styles.items():
    b.plot([], [], st["marker"], color=st["color"], label=fam if fam != "knob" else "Q2 r2 explicit, one knob turned")
b.plot([], [], "o", color="gray", mfc="none", label="open: explicit; filled: implicit")
for ax in (b, c):
    ax.axhline(2e-3, color="gray", lw=0.6, ls="--")
    ax.set_ylabel("max |φ − φ_ref| over P/E ∈ (0, 1]")
b.axvline(130, color="gray", lw=0.6, ls=":")
b.legend(fontsize=6)
b.set_xlabel("nodes per body"); b.set_title("error against nodes (dashed: 2e-3; dotted: 130 nodes)", fontsize=9)
c.set_xlabel("µs per body-step (explicit, one thread, this machine)")
c.set_title(f"error against cost; reference {reference.replace('_selective_reduced', '')}", fontsize=9)
fig.tight_layout(); fig.savefig(out_png, dpi=130)
print(open(out_csv).read())
