#!/usr/bin/python3
"""Figure of a biaxial test (Compression/Loading protocol = biaxial compression; Debian python3:
numpy, matplotlib).

Usage: /usr/bin/python3 scripts/plot_biaxial.py DIR [DIR2 ...]
Reads DIR/biaxial.csv and DIR/summary.json and writes DIR/biaxial.png: the mobilised friction
q/p = sin phi_m (its peak marked, the steady-state mean over the second half of the axial strain
and its standard error as a band), the volumetric strain eps_v (compression positive; its most
contracted state marked) and the rattler-free z against the axial strain eps_yy. Several DIRs
(e.g. several soft fractions) share one figure, written into the first DIR.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_shear import columns  # noqa: E402,F401  (a CSV as named columns; plot_biaxial_study imports it from here)


def label_of(summary):
    n, soft = summary.get("n_particles"), summary.get("n_soft") or 0
    return f"N = {n}, {soft} soft, I = {summary.get('biaxial_inertial_number', float('nan')):g}"


def main(directories):
    fig, (ax_q, ax_v, ax_z) = plt.subplots(3, 1, figsize=(5, 8), sharex=True)
    for directory in directories:
        c = columns(f"{directory}/biaxial.csv")
        s = json.load(open(f"{directory}/summary.json"))
        e = c["axial_strain"]
        (line,) = ax_q.plot(e, c["q_over_p"], lw=0.8, label=label_of(s))
        colour = line.get_color()
        if s.get("biaxial_peak_q_over_p") is not None:
            ax_q.plot([s["biaxial_peak_axial_strain"]], [s["biaxial_peak_q_over_p"]], "o", color=colour, ms=4)
        mean, se = s.get("biaxial_steady_q_over_p"), s.get("biaxial_steady_q_over_p_se")
        if mean is not None and e.size:
            x = [0.5 * e.max(), e.max()]
            ax_q.plot(x, [mean, mean], color=colour, lw=1.5)
            if se is not None and not math.isnan(se):
                ax_q.fill_between(x, mean - se, mean + se, color=colour, alpha=0.25)
        ax_v.plot(e, c["volumetric_strain"], lw=0.8, color=colour)
        if s.get("biaxial_max_contraction") is not None:
            ax_v.plot([s["biaxial_max_contraction_axial_strain"]], [s["biaxial_max_contraction"]], "o", color=colour, ms=4)
        ax_z.plot(e, c["z"], lw=0.8, color=colour)
    ax_q.set_ylabel(r"$q/p = \sin\phi_m$")
    ax_v.set_ylabel(r"$\varepsilon_v$ (compression > 0)")
    ax_v.axhline(0, color="0.6", lw=0.5)
    ax_z.set_ylabel(r"$\bar z$ (rattler-free)")
    ax_z.set_xlabel(r"axial strain $\varepsilon_{yy} = 1 - H/H_0$")
    ax_q.legend(fontsize=8)
    fig.tight_layout()
    out = f"{directories[0]}/biaxial.png"
    fig.savefig(out, dpi=150)
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
