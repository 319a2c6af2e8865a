#!/usr/bin/python3
"""Figures of a `softpack analyse` output directory (Debian python3: numpy, matplotlib).

Usage: /usr/bin/python3 scripts/plot_analysis.py DIR [DIR2 ...]
Writes DIR/cell_order_distribution.png (COD with the max-entropy line), DIR/quadron_pdf.png
(PDF of u = A_q/mean A_q with its Gamma fit), DIR/h_hat_pdf.png (PDF of h-hat with its Weibull
fit) and DIR/orientation_joint_pdf.png (P(theta_c, theta_sigma)/(P(theta_c) P(theta_sigma)),
titled with S and, where analysis.json has them, S by cell order and by corner composition
with the number of cells in each).
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def column(path, name):
    with open(path) as f:
        header = f.readline().strip().split(",")
        k = header.index(name)
        return np.array([float(line.split(",")[k]) for line in f if line.strip()])


def plot(directory):
    a = json.load(open(f"{directory}/analysis.json"))

    cod = {int(k): v for k, v in a["cell_order_distribution"].items()}
    me = {int(k): v for k, v in a["max_entropy_distribution"].items()}
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.bar(list(cod), list(cod.values()), color="0.7", label="cells")
    ax.plot(list(me), list(me.values()), "k-o", ms=3, label="max entropy")
    ax.set_xlabel("cell order n")
    ax.set_ylabel("P(n)")
    ax.set_title(f"n̄ = {a['mean_cell_order']:.3f}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{directory}/cell_order_distribution.png", dpi=150)

    u = column(f"{directory}/quadrons.csv", "u")
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.hist(u, bins=40, density=True, color="0.7", label="quadrons")
    alpha = a["gamma_alpha"]
    if alpha is not None:
        x = np.linspace(1e-3, u.max(), 200)
        ax.plot(x, np.exp(alpha * math.log(alpha) - math.lgamma(alpha) + (alpha - 1) * np.log(x) - alpha * x),
                "k-", label=f"Γ, α = {alpha:.2f}")
    ax.set_xlabel("u = A_q / Ā_q")
    ax.set_ylabel("P(u)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{directory}/quadron_pdf.png", dpi=150)

    h = column(f"{directory}/cells.csv", "h_hat")
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.hist(h, bins=40, density=True, color="0.7", label="cells")
    m, v = a["weibull_m"], a["weibull_v"]
    if m is not None:
        x = np.linspace(1e-3, h.max(), 200)
        ax.plot(x, (m / v) * (x / v) ** (m - 1) * np.exp(-((x / v) ** m)), "k-",
                label=f"Weibull, m = {m:.2f}, v = {v:.2f}")
    ax.set_xlabel("ĥ = h / h̄")
    ax.set_ylabel("P(ĥ)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{directory}/h_hat_pdf.png", dpi=150)

    tc = column(f"{directory}/orientation_joint_pdf.csv", "theta_c")
    ts = column(f"{directory}/orientation_joint_pdf.csv", "theta_sigma")
    p = column(f"{directory}/orientation_joint_pdf.csv", "normalised_pdf")
    n = int(round(math.sqrt(len(p))))
    fig, ax = plt.subplots(figsize=(4, 3.4))
    im = ax.imshow(p.reshape(n, n).T, origin="lower", extent=[0, 180, 0, 180], cmap="viridis")
    fig.colorbar(im, ax=ax)
    ax.set_xlabel("θ^c (degrees)")
    ax.set_ylabel("θ^σ (degrees)")
    title = f"S = {a['coaxiality_S']:.3f}"

    def split(key):  # "3: 0.12 (410)" per group; an empty group shows "-"
        s, n = a.get(f"coaxiality_S_{key}"), a.get(f"coaxiality_S_{key}_counts")
        if not s or not n:
            return None
        return ", ".join(f"{g}: {'-' if s[g] is None else format(s[g], '.2f')} ({n[g]})" for g in s)

    by_order, by_comp = split("by_order"), split("by_composition")
    if by_order:  # analysis.json of softpack since the co-axiality split (SPEC §8)
        title += f"\nby order n: {by_order}\nby corners: {by_comp}"
    ax.set_title(title, fontsize=10 if not by_order else 6)
    fig.tight_layout()
    fig.savefig(f"{directory}/orientation_joint_pdf.png", dpi=150)
    plt.close("all")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for d in sys.argv[1:]:
        plot(d)
        print(f"wrote the figures into {d}/")
