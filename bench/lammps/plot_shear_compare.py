#!/usr/bin/python3
"""Figure of softpack's and LAMMPS' simple shear side by side (bench/shear_lammps_compare.py's runs;
Debian python3: matplotlib).

Usage: /usr/bin/python3 bench/lammps/plot_shear_compare.py OUT.png [--seed 1] [--inertial 0.01,0.1]
Reads bench/results/tmp/shear_lammps/{softpack_..._g2_seedS/shear.csv, lammps_..._g2_seedS/shear.txt}
and draws mu_eff = tau/sigma_n and phi against the shear strain, each a running mean over 0.05 of
strain (softpack's rows are the values every 0.01 of strain, LAMMPS' every 100 steps; the running
mean makes the two comparable by eye), with the steady means of bench/results/shear_lammps_compare.csv
over [1, 2] (all seeds) as horizontal lines.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORK = os.path.join(ROOT, "bench", "results", "tmp", "shear_lammps")


def running(g, v, width=0.05):
    out, j, s = [], 0, 0.0
    for i in range(len(g)):
        s += v[i]
        while g[i] - g[j] > width:
            s -= v[j]
            j += 1
        out.append(s / (i - j + 1))
    return out


def softpack(I, seed):
    with open(os.path.join(WORK, f"softpack_N1000_mu0.4_I{I:g}_g2_seed{seed}", "shear.csv")) as f:
        r = list(csv.DictReader(f))
    return ([float(x["shear_strain"]) for x in r], [float(x["mu_eff"]) for x in r], [float(x["phi"]) for x in r])


def lammps(I, seed):
    g, mu, phi = [], [], []
    with open(os.path.join(WORK, f"lammps_N1000_mu0.4_I{I:g}_g2_seed{seed}", "shear.txt")) as f:
        for line in f:
            if line.startswith("#"):
                continue
            v = line.split()
            g.append(float(v[1]))
            mu.append(float(v[6]))
            phi.append(float(v[7]))
    return g, mu, phi


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    seed = int(sys.argv[sys.argv.index("--seed") + 1]) if "--seed" in sys.argv else 1
    Is = ([float(v) for v in sys.argv[sys.argv.index("--inertial") + 1].split(",")] if "--inertial" in sys.argv
          else [0.01, 0.1])
    rows = list(csv.DictReader(open(os.path.join(ROOT, "bench", "results", "shear_lammps_compare.csv"))))
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    colours = ["tab:blue", "tab:red", "tab:green"]
    for I, c in zip(Is, colours):
        for code, data, style in (("softpack", softpack(I, seed), "-"), ("LAMMPS", lammps(I, seed), "--")):
            g, mu, phi = data
            ax[0].plot(g, running(g, mu), style, color=c, lw=1, label=f"{code}, I = {I:g}")
            ax[1].plot(g, running(g, phi), style, color=c, lw=1)
            for k, name in ((0, "mu_eff"), (1, "phi")):
                v = [float(r[name]) for r in rows if r["code"] == code.lower() and float(r["I"]) == I
                     and r["window"] == "1..2"]
                if v:
                    ax[k].hlines(sum(v) / len(v), 1, 2, colors=c, linestyles=style, lw=2)
    ax[0].set_ylabel("μ_eff = τ/σ_n (running mean over 0.05)")
    ax[1].set_ylabel("φ (running mean over 0.05)")
    for a in ax:
        a.set_xlabel("shear strain γ")
    ax[0].legend(fontsize=8)
    fig.suptitle(f"N = 1000 hard discs, μ_p = 0.4: seed {seed} (thick lines: means over [1, 2] of all seeds)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
