#!/usr/bin/python3
"""The paper's study figures (Figs. 3-18) from a `softpack sweep` directory.

Usage: /usr/bin/python3 scripts/plot_study.py STUDY_DIR [--out FIGDIR]

Reads STUDY_DIR/sweep.csv (one row per finished run) and, for each run,
STUDY_DIR/runs/soft_fraction=K/friction_coefficient=M[/seed=S]/{analysis.json, cells.csv,
quadrons.csv, final.h5} (the directory named in sweep.csv's `run` column). Writes into FIGDIR
(default STUDY_DIR/figures) the figures below as PNG and PDF, and trends.json: the fitted trends
that doc/study.md quotes, with yes/no `checks` of the paper's statements. Runs that are missing
(a sweep not finished yet; the expected grid is Sweep/Entries of a *.prm in STUDY_DIR, following
includes, with its seeds if it sweeps Particles/Seed, else the paper's 5 x 4) or failed are listed on
stdout and in trends.json; the figures show what exists. N (n_particles) is in every title.
Markers are per mu; in the all-run scatters the colour is kappa.

  fig02  the packing of the highest kappa at the lowest mu (the paper's kappa = 0.4, mu = 0.01;
         first seed): every body filled by its pressure p = -tr(sigma_p)/2 over sigma_0 (Love's
         sum over its contacts, sum (x_c - x_p).f_c / (2 A_p)), soft bodies drawn from their
         deformed FE boundary nodes, and a close-up of the centre            final.h5
  fig03  (a) phi(kappa), (b) z(kappa) per mu, dashed least-squares lines, with the hard-disc
         literature values the paper quotes at kappa = 0, mu -> 0 (phi_RCP = 0.842, z = 4)  sweep.csv
  fig04  (a) phi vs z, (b) dphi vs dz against the mu = 10 run of the same kappa  sweep.csv
  fig05  mean sphericity O(kappa > 0), error bars: its std over the soft bodies  sweep.csv
  fig07  close-ups (central window of ~250 particles) for the lowest and highest kappa > 0 at
         mu = 0.01 and 10: hard discs, soft bodies (deformed boundary nodes), and the cell
         polygons coloured by order, rebuilt from final.h5's contact points and quadrons.csv
         (each quadron's r joins two of its particle's contact points: the cell's side); without
         final.h5 the panel shows the cell centroids of cells.csv coloured by order
  fig08  z vs n for all runs with Euler's z = 2n/(n-2)                         sweep.csv
  fig09  n(kappa) per mu, dashed least-squares lines                            sweep.csv
  fig10  eta vs n with the paper's eta = 0.0612 n - 0.2127 and our fit          sweep.csv
  fig11  phi' vs A_c/A_g with the paper's phi' = -0.150 x + 0.957 and our fit   sweep.csv
  fig12  P(n) per run (panel per mu, colour per kappa, log y) with the max-entropy laws
                                                                                analysis.json
  fig13  PDF of u = A_q/mean A_q per run (histogram, log y) with the Gamma fit
         P(u) = a^a/G(a) u^(a-1) e^(-a u) of analysis.json                      quadrons.csv
  fig14  alpha(kappa), error bars: 95 % CI                                      sweep.csv
  fig15  PDF of h-hat per run (panel per kappa, marker per mu, log y) with each run's Weibull
         fit P = (m/v)(h/v)^(m-1) e^(-(h/v)^m) and, dashed, the fit pooled over mu  cells.csv
  fig16  m(kappa), v(kappa), error bars: 95 % CI                                sweep.csv
  fig17  normalised joint PDF P(theta_c, theta_sigma)/(P(theta_c)P(theta_sigma)), cells pooled
         over mu per kappa and over all runs (12 x 12 bins, fewer for small samples)  cells.csv
  fig18  (a) S(kappa) per mu, error bars: standard error of cos 2(theta_c - theta_sigma)
         over the run's cells (the paper shows none), dashed least-squares lines; (b) S over the
         cells of order n = 3, 4, 5, 6+ and (c) over the cells whose corner particles are all hard,
         mixed, all soft (colour per group, marker per mu); (d) cells per run and how exactly the
         groups recombine to S; (e), (f) the fraction of the cells in each group  cells.csv
         (composition needs its n_soft_corners column, or a run without soft bodies)

Seeds: where a (kappa, mu) has several runs (the sweep sweeps Particles/Seed, column `seed` of
sweep.csv), every point is the mean over them and its error bar the standard error over them
(instead of the per-run error bar named above), every fitted slope, intercept and R2 is fitted
per seed and given as the mean and standard error over seeds (`slope_se`, ... in trends.json;
`per_seed` holds the fits), PDFs and joint PDFs pool the seeds' cells and quadrons, P(n) is the
mean over seeds, and fig07 draws the first seed. One seed per point: as before, *_se null.

Needs Debian's python3 (numpy, matplotlib; h5py for fig02 and fig07 from final.h5).
"""
import argparse
import csv
import json
import math
import os
import sys
import warnings

import matplotlib

matplotlib.use("Agg")
warnings.filterwarnings("ignore", message=".*converting a masked element to nan.*")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PatchCollection, PolyCollection
from matplotlib.patches import Circle

PAPER_KAPPA = [0.0, 0.05, 0.1, 0.2, 0.4]
PAPER_MU = [0.01, 0.1, 0.5, 10.0]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
MU_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]


# ----------------------------------------------------------------------------------------------
# reading
# ----------------------------------------------------------------------------------------------
def number(text):
    text = text.strip()
    if text == "":
        return math.nan
    if text in ("true", "false"):
        return text == "true"
    try:
        return float(text)
    except ValueError:
        return text


def read_csv_columns(path, names):
    """Columns of a CSV file by name, as float arrays (empty arrays if the file is absent)."""
    if not os.path.exists(path):
        return {n: np.array([]) for n in names}
    with open(path) as f:
        header = f.readline().strip().split(",")
        idx = [header.index(n) for n in names]
        rows = [line.split(",") for line in f if line.strip()]
    return {n: np.array([float(r[k]) for r in rows]) for n, k in zip(names, idx)}


def csv_header(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return f.readline().strip().split(",")


def prm_entries(path, seen=None):
    """The value of Sweep/Entries in a prm file, following `include` lines (last one wins)."""
    seen = seen or set()
    if path in seen or not os.path.exists(path):
        return None
    seen.add(path)
    value, section = None, []
    for line in open(path):
        line = line.split("#")[0].strip()
        if line.startswith("include "):
            inc = line[len("include "):].strip()
            v = prm_entries(inc if os.path.isabs(inc) else os.path.join(os.path.dirname(path), inc), seen)
            if v is None and not os.path.isabs(inc):
                v = prm_entries(inc, seen)
            value = v if v is not None else value
        elif line.startswith("subsection "):
            section.append(line[len("subsection "):].strip())
        elif line == "end" and section:
            section.pop()
        elif line.startswith("set ") and section == ["Sweep"]:
            key, _, val = line[4:].partition("=")
            if key.strip() == "Entries":
                value = val.strip()
    return value


def expected_grid(study_dir):
    """(kappas, mus) the sweep should have: from a prm in STUDY_DIR, else the paper's grid."""
    for name in sorted(os.listdir(study_dir)):
        if not name.endswith(".prm"):
            continue
        entries = prm_entries(os.path.join(study_dir, name))
        if not entries:
            continue
        grid = {}
        for item in entries.split(";"):
            key, _, vals = item.partition(":")
            grid[key.strip()] = [float(v) for v in vals.split(",") if v.strip()]
        kap = grid.get("Particles/Soft fraction")
        mu = grid.get("Contact/Friction coefficient")
        seeds = grid.get("Particles/Seed")
        if kap or mu:
            return kap or [], mu or [], name, seeds
    return PAPER_KAPPA, PAPER_MU, None, None


# Frictionless hard discs jam at random close packing, phi_RCP ~ 0.842 with z = 4 (the values the
# paper quotes, from Desmond & Weeks 2009, Vagberg et al. 2016, Azema et al. 2018, van der Meer
# et al. 2024); frictional discs as mu -> inf approach the isostatic z = d + 1 = 3.
RCP_PHI = 0.842


def load_study(study_dir):
    runs, failed = [], []
    table = os.path.join(study_dir, "sweep.csv")
    if os.path.exists(table):
        with open(table) as f:
            reader = csv.DictReader(f)
            for row in reader:
                r = {k: number(v) for k, v in row.items()}
                r["run"] = row["run"]
                r["dir"] = os.path.join(study_dir, "runs", row["run"])
                r["kappa"] = float(row["soft_fraction"])
                r["mu"] = float(row["friction_coefficient"])
                if r.get("exit_code", 0) != 0 or not isinstance(r.get("phi"), float) or math.isnan(r["phi"]):
                    failed.append(f"{row['run']} (exit code {row.get('exit_code')})")
                    continue
                if r.get("jammed") is False:
                    failed.append(f"{row['run']} (finished but not jammed: drawn anyway)")
                aj = os.path.join(r["dir"], "analysis.json")
                r["analysis"] = json.load(open(aj)) if os.path.exists(aj) else None
                seed = r.get("seed")  # a column of its own where the sweep sweeps Particles/Seed
                r["seed"] = seed if isinstance(seed, float) and math.isfinite(seed) else None
                runs.append(r)
    return runs, failed


def standard_error(values):
    """Standard error of the mean of the finite values (NaN for fewer than two)."""
    v = np.asarray([x for x in values if isinstance(x, (int, float)) and not isinstance(x, bool)], float)
    v = v[np.isfinite(v)]
    return float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else math.nan


def pool_seeds(runs):
    """One point per (kappa, mu): every number the mean over its runs (its seeds), with
    point["se"][key] the standard error over them (NaN for one run), point["seeds"] the runs,
    point["n_seeds"] their number. A point of one run is that run (se all NaN)."""
    groups = {}
    for r in runs:
        groups.setdefault((r["kappa"], r["mu"]), []).append(r)
    points = []
    for (kappa, mu), rs in sorted(groups.items()):
        rs = sorted(rs, key=lambda r: (r["seed"] is None, r["seed"] or 0, r["run"]))
        p = dict(rs[0])
        p["seeds"], p["n_seeds"], p["se"] = rs, len(rs), {}
        if len(rs) > 1:
            p["run"] = f"soft_fraction={kappa:g}/friction_coefficient={mu:g}"
        keys = [k for k in rs[0] if k not in ("seeds", "n_seeds", "se", "kappa", "mu", "seed")]
        for key in keys:
            vals = [r.get(key) for r in rs]
            if all(isinstance(v, bool) for v in vals):
                p[key] = all(vals)
            elif all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
                v = np.asarray(vals, float)
                p[key] = float(np.nanmean(v)) if np.isfinite(v).any() else math.nan
                p["se"][key] = standard_error(vals)
        points.append(p)
    return points


# ----------------------------------------------------------------------------------------------
# small statistics
# ----------------------------------------------------------------------------------------------
def seed_linear_fit(x, y, seeds):
    """A least-squares line through (x, y), fitted per seed where the points come from several
    seeds: slope, intercept and R2 are then the mean over the seeds' fits, with _se their standard
    error over seeds (None for one seed), per_seed the fits themselves; n_points is the fewest
    points a seed's fit had. With one seed (or none swept) it is linear_fit plus n_seeds = 1."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    keys = [None if s is None else float(s) for s in seeds]
    distinct = sorted({k for k in keys if k is not None})
    if len(distinct) <= 1:
        f = linear_fit(x, y)
        if f:
            f.update({"slope_se": None, "intercept_se": None, "R2_se": None, "n_seeds": 1})
        return f
    per_seed = {}
    for sd in distinct:
        m = np.array([k == sd for k in keys])
        f = linear_fit(x[m], y[m])
        if f:
            per_seed[f"{sd:g}"] = f
    if not per_seed:
        return None
    out = {}
    for key in ("slope", "intercept", "R2"):
        v = np.array([f[key] for f in per_seed.values()], float)
        out[key] = float(np.nanmean(v)) if np.isfinite(v).any() else math.nan
        se = standard_error(v)
        out[key + "_se"] = se if math.isfinite(se) else None
    out["n_points"] = min(f["n_points"] for f in per_seed.values())
    out["n_seeds"] = len(per_seed)
    out["per_seed"] = per_seed
    return out


def fit_label(f, digits=3):
    """'slope ± se' for a legend or title."""
    def pm(key):
        v, e = f[key], f.get(key + "_se")
        return f"{v:.{digits}f}" + (f" ± {e:.{digits}f}" if e is not None and math.isfinite(e) else "")
    return pm("slope"), pm("intercept"), pm("R2")


def linear_fit(x, y):
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if len(x) < 2 or np.ptp(x) == 0:
        return None
    slope, intercept = np.polyfit(x, y, 1)
    res = y - (slope * x + intercept)
    ss = np.sum((y - y.mean()) ** 2)
    r2 = 1 - np.sum(res ** 2) / ss if ss > 0 else math.nan
    return {"slope": float(slope), "intercept": float(intercept), "R2": float(r2), "n_points": int(len(x))}


def legend(ax, **kw):
    """ax.legend, only where something has a label (a panel of a sweep not finished may have none)."""
    if kw.get("handles") or ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def gamma_pdf(u, alpha):
    return np.exp(alpha * math.log(alpha) - math.lgamma(alpha) + (alpha - 1) * np.log(u) - alpha * u)


def weibull_pdf(x, m, v):
    return (m / v) * (x / v) ** (m - 1) * np.exp(-((x / v) ** m))


def weibull_mle(x):
    """(m, v) by maximum likelihood, as source/statistics/weibull_fit.cc (x > 0 only)."""
    x = np.asarray(x, float)
    x = x[x > 0]
    if len(x) < 3:
        return None
    s = x / x.max()
    ls = np.log(s)

    def g(m):
        t = s ** m
        return np.sum(t * ls) / np.sum(t) - 1 / m - ls.mean()

    lo, hi = 1e-3, 1.0
    while g(hi) < 0 and hi < 1e3:
        hi *= 2
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(mid) < 0 else (lo, mid)
    m = 0.5 * (lo + hi)
    v = np.mean(x ** m) ** (1 / m)
    return float(m), float(v)


def joint_orientation_pdf(tc, ts, n_bins=12):
    """N n_ab / (n_a n_b) on [0, pi)^2, as source/analysis/cell_stress.cc."""
    a = np.clip((np.asarray(tc) / math.pi * n_bins).astype(int), 0, n_bins - 1)
    b = np.clip((np.asarray(ts) / math.pi * n_bins).astype(int), 0, n_bins - 1)
    h = np.zeros((n_bins, n_bins))
    np.add.at(h, (a, b), 1)
    na, nb = h.sum(1), h.sum(0)
    with np.errstate(divide="ignore", invalid="ignore"):
        p = len(a) * h / np.outer(na, nb)
    return np.nan_to_num(p)


# ----------------------------------------------------------------------------------------------
# figures
# ----------------------------------------------------------------------------------------------
class Study:
    def __init__(self, study_dir, out):
        self.dir, self.out = study_dir, out
        # all_runs: every finished run; runs: one point per (kappa, mu), its seeds pooled
        self.all_runs, self.failed = load_study(study_dir)
        self.runs = pool_seeds(self.all_runs)
        self.seeded = any(p["n_seeds"] > 1 for p in self.runs)
        kap, mu, self.prm, seeds = expected_grid(study_dir)
        self.expected_kappa = sorted(set(kap) | {r["kappa"] for r in self.runs})
        self.expected_mu = sorted(set(mu) | {r["mu"] for r in self.runs})
        if seeds:
            have = {(r["kappa"], r["mu"], r["seed"]) for r in self.all_runs}
            self.missing = [f"soft_fraction={k:g}/friction_coefficient={m:g}/seed={sd:g}"
                            for k in self.expected_kappa for m in self.expected_mu for sd in seeds
                            if (k, m, sd) not in have]
        else:
            have = {(r["kappa"], r["mu"]) for r in self.runs}
            self.missing = [f"soft_fraction={k:g}/friction_coefficient={m:g}"
                            for k in self.expected_kappa for m in self.expected_mu if (k, m) not in have]
        self.n_seeds = sorted({p["n_seeds"] for p in self.runs})
        self.mus = sorted({r["mu"] for r in self.runs})
        self.kappas = sorted({r["kappa"] for r in self.runs})
        ns = sorted({int(r["n_particles"]) for r in self.runs})
        self.N = ns[0] if len(ns) == 1 else ns
        self.N_text = f"N = {self.N}" if len(ns) == 1 else "N = " + ", ".join(map(str, ns))
        self.written = []
        self.notes = {}
        self.trends = {}

    # helpers -------------------------------------------------------------------------------
    def mu_style(self, mu):
        k = self.expected_mu.index(mu) if mu in self.expected_mu else 0
        return dict(marker=MARKERS[k % len(MARKERS)], color=MU_COLOURS[k % len(MU_COLOURS)],
                    label=f"μ = {mu:g}")

    def kappa_colour(self, kappa):
        ks = self.expected_kappa
        return plt.cm.viridis(0.85 * ks.index(kappa) / max(1, len(ks) - 1)) if kappa in ks else "k"

    def series(self, mu, key, kappa_min=-1.0):
        rs = sorted([r for r in self.runs if r["mu"] == mu and r["kappa"] > kappa_min], key=lambda r: r["kappa"])
        return np.array([r["kappa"] for r in rs]), np.array([float(r.get(key, math.nan)) for r in rs]), rs

    def value(self, r, key):
        v = r.get(key, math.nan)
        return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else math.nan

    @staticmethod
    def seed_se(p, key):
        """Standard error over a point's seeds (NaN for one seed)."""
        return p.get("se", {}).get(key, math.nan)

    def fit_points(self, points, xkey, ykey):
        """x, y, seed of every run behind the points, for seed_linear_fit."""
        x, y, sd = [], [], []
        for p in points:
            for r in p.get("seeds", [p]):
                x.append(xkey(r) if callable(xkey) else self.value(r, xkey))
                y.append(ykey(r) if callable(ykey) else self.value(r, ykey))
                sd.append(r.get("seed"))
        return x, y, sd

    def seed_text(self):
        return ("seeds per (κ, μ): " + ", ".join(map(str, self.n_seeds)) +
                "; points and error bars: mean ± standard error over seeds") if self.seeded else ""

    def save(self, fig, name, title):
        if self.seeded:
            title += "\n" + self.seed_text()
        fig.suptitle(f"{title}  ({self.N_text})", fontsize=10)
        fig.tight_layout()
        for ext in ("png", "pdf"):
            fig.savefig(os.path.join(self.out, f"{name}.{ext}"), dpi=150)
        plt.close(fig)
        self.written.append(name)

    def per_mu_vs_kappa(self, ax, key, err=None, kappa_min=-1.0, fit=False):
        fits = {}
        for mu in self.mus:
            k, y, rs = self.series(mu, key, kappa_min)
            ok = np.isfinite(y)
            if not ok.any():
                continue
            st = self.mu_style(mu)
            yerr = None
            if any(r["n_seeds"] > 1 for r in rs):  # several seeds: the standard error over them
                e = np.array([self.seed_se(r, key) for r in rs])
                yerr = np.vstack([e, e])
            elif err is not None:
                yerr = err(rs)
            ax.errorbar(k[ok], y[ok], yerr=None if yerr is None else yerr[:, ok], ls="none" if fit else "-",
                        lw=1, capsize=3, mfc="none" if fit else st["color"], **st)
            if fit:
                f = seed_linear_fit(*self.fit_points(rs, "kappa", key))
                if f:
                    xs = np.array([min(k), max(k)])
                    ax.plot(xs, f["slope"] * xs + f["intercept"], "--", color=st["color"], lw=1)
                    fits[f"{mu:g}"] = f
        ax.set_xlabel("κ")
        ax.set_xlim(-0.02, max(self.kappas + [0.0]) * 1.06 + 0.02)
        legend(ax, fontsize=7)
        return fits

    # fig02 ---------------------------------------------------------------------------------
    def fig02(self):
        import h5py
        ks, ms = [k for k in self.kappas if k > 0] or self.kappas, self.mus
        want_k, want_mu = (0.4 if 0.4 in ks else max(ks)), (0.01 if 0.01 in ms else min(ms))
        cands = sorted((r for r in self.all_runs if r["kappa"] == want_k and r["mu"] == want_mu
                        and os.path.exists(os.path.join(r["dir"], "final.h5"))),
                       key=lambda r: (r["seed"] is None, r["seed"] or 0))
        if not cands:
            self.notes["fig02"] = f"not drawn: no final.h5 for kappa = {want_k:g}, mu = {want_mu:g}"
            return
        r = cands[0]
        with h5py.File(os.path.join(r["dir"], "final.h5"), "r") as f:
            def ds(g, n):
                return f[g][n][: f[g].attrs[n + "_size"]]

            dom = f["domain"][:]
            x, y, rad, soft, area = (ds("bodies", k) for k in ("x", "y", "radius", "soft", "area"))
            ci, cj, cx, cy, fx, fy = (ds("contacts", k) for k in ("i", "j", "x", "y", "fx", "fy"))
            nodes = (ds("soft_nodes", "body"), ds("soft_nodes", "x"), ds("soft_nodes", "y"),
                     ds("soft_nodes", "boundary")) if "soft_nodes" in f else None
        sigma0 = self.value(r, "confining_pressure")
        if not (isinstance(sigma0, float) and sigma0 > 0):
            sigma0 = 0.5 * (self.value(r, "stress_xx") + self.value(r, "stress_yy"))
        # Love's particle stress, compression positive: the force on j is +f (f by i on j), on i -f.
        n = len(x)
        work = np.zeros(n)
        for a, b, px, py, gx, gy in zip(ci, cj, cx, cy, fx, fy):
            work[a] -= (px - x[a]) * (-gx) + (py - y[a]) * (-gy)
            if b >= 0:
                work[b] -= (px - x[b]) * gx + (py - y[b]) * gy
        pressure = work / (2 * area) / sigma0
        vmax = float(np.percentile(pressure[pressure > 0], 99)) if (pressure > 0).any() else 1.0
        cmap, norm = plt.get_cmap("viridis"), matplotlib.colors.Normalize(0, vmax)
        polys = {}
        if nodes is not None:
            body, nx, ny, boundary = nodes
            for b in np.unique(body):
                idx = np.nonzero(body == b)[0]
                polys[int(b)] = np.column_stack([nx[idx[boundary]], ny[idx[boundary]]])
        L = min(dom[1] - dom[0], dom[3] - dom[2])
        side = L * math.sqrt(min(1.0, 120.0 / n))  # the close-up: about 120 bodies
        cxm, cym = 0.5 * (dom[0] + dom[1]), 0.5 * (dom[2] + dom[3])
        fig, axs = plt.subplots(1, 2, figsize=(11, 5.6), gridspec_kw={"width_ratios": [1, 1]})
        for ax, zoom in zip(axs, (False, True)):
            colour = [cmap(norm(p)) if p > 0 else (1, 1, 1, 1) for p in pressure]
            hard = [k for k in range(n) if not soft[k]]
            ax.add_collection(PatchCollection([Circle((x[k], y[k]), rad[k]) for k in hard],
                                              facecolor=[colour[k] for k in hard], edgecolor="0.25",
                                              lw=0.4 if zoom else 0.1))
            sk = [k for k in range(n) if soft[k] and k in polys]
            ax.add_collection(PolyCollection([polys[k] for k in sk], facecolors=[colour[k] for k in sk],
                                             edgecolors="darkred", lw=1.0 if zoom else 0.3))
            ax.plot([dom[0], dom[1], dom[1], dom[0], dom[0]], [dom[2], dom[2], dom[3], dom[3], dom[2]], "k-", lw=1)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            if zoom:
                ax.set_xlim(cxm - side / 2, cxm + side / 2)
                ax.set_ylim(cym - side / 2, cym + side / 2)
                ax.set_title("close-up of the centre (about 120 bodies)", fontsize=9)
            else:
                pad = 0.01 * L
                ax.set_xlim(dom[0] - pad, dom[1] + pad)
                ax.set_ylim(dom[2] - pad, dom[3] + pad)
                ax.add_patch(matplotlib.patches.Rectangle((cxm - side / 2, cym - side / 2), side, side, fill=False,
                                                          ec="red", lw=1))
                ax.set_title(f"κ = {r['kappa']:g}, μ = {r['mu']:g}"
                             + (f", seed {r['seed']:g}" if r["seed"] is not None else "")
                             + f": φ = {self.value(r, 'phi'):.4f}, z̄ = {self.value(r, 'z'):.3f}", fontsize=9)
        sm = plt.cm.ScalarMappable(cmap=cmap, norm=norm)
        fig.subplots_adjust(left=0.01, right=0.9, top=0.88, bottom=0.02, wspace=0.04)
        cb = fig.colorbar(sm, cax=fig.add_axes([0.915, 0.15, 0.015, 0.65]))
        cb.set_label("body pressure p / σ₀ (white: no load-bearing contact)")
        fig.suptitle(f"Fig. 2: a jammed packing, bodies coloured by their pressure; soft bodies (red outline) "
                     f"drawn from their FE boundary nodes  ({self.N_text})", fontsize=10)
        for ext in ("png", "pdf"):
            fig.savefig(os.path.join(self.out, f"fig02_packing.{ext}"), dpi=170)
        plt.close(fig)
        self.written.append("fig02_packing")
        # Love: the bodies' stresses sum to the box's, so sum A_p p_p / A_box is the mean wall
        # stress (a check of the sum above: 1 to the force balance of the jammed state).
        box_area = (dom[1] - dom[0]) * (dom[3] - dom[2])
        mean_wall = 0.5 * (self.value(r, "wall_stress_xx") + self.value(r, "wall_stress_yy"))
        self.trends["fig02"] = {"run": r["run"], "mean_body_pressure_over_sigma0": float(np.mean(pressure)),
                                "love_sum_over_mean_wall_stress": float(np.sum(area * pressure) * sigma0 / box_area / mean_wall),
                                "colour_scale_max": vmax}

    # fig03 ---------------------------------------------------------------------------------
    def fig03(self):
        fig, axs = plt.subplots(1, 2, figsize=(8, 3.4))
        fp = self.per_mu_vs_kappa(axs[0], "phi", fit=True)
        axs[0].set_ylabel("φ")
        axs[0].set_title("(a)", loc="left", fontsize=9)
        fz = self.per_mu_vs_kappa(axs[1], "z", fit=True)
        axs[1].set_ylabel("z̄ (rattler-free)")
        axs[1].set_title("(b)", loc="left", fontsize=9)
        # The hard-disc values the paper quotes at kappa = 0 for mu -> 0 (random close packing of
        # frictionless discs, isostatic z = 4) and the frictional isostatic limit z = 3 (mu -> inf).
        for ax, vals in ((axs[0], [(RCP_PHI, "φ_RCP ≈ 0.842 (μ → 0)")]),
                         (axs[1], [(4.0, "z_iso = 4 (μ → 0)"), (3.0, "z_iso = 3 (μ → ∞)")])):
            for v, label in vals:
                ax.plot([0], [v], marker="*", ms=11, color="k", ls="none", zorder=5, label=label)
            legend(ax, fontsize=7)
        self.trends["phi_vs_kappa"] = self.slope_summary(fp)
        self.trends["z_vs_kappa"] = self.slope_summary(fz)
        self.save(fig, "fig03_phi_z_vs_kappa", "Fig. 3: φ(κ), z̄(κ); dashed: least-squares lines; "
                  "★: hard-disc literature values")

    @staticmethod
    def slope_summary(fits):
        if not fits:
            return {"per_mu": {}}
        slopes = np.array([f["slope"] for f in fits.values()])
        return {"per_mu": fits, "mean_slope": float(slopes.mean()),
                "std_slope_across_mu": float(slopes.std(ddof=1)) if len(slopes) > 1 else None,
                "intercept_with_increasing_mu": Study.direction([fits[k]["intercept"] for k in fits])}

    @staticmethod
    def direction(values):
        """'falls', 'rises' or 'mixed' along a sequence (None if fewer than two values)."""
        d = np.diff(np.asarray(values, float))
        if len(d) == 0:
            return None
        return "falls" if np.all(d < 0) else "rises" if np.all(d > 0) else "mixed"

    # fig04 ---------------------------------------------------------------------------------
    def fig04(self):
        fig, axs = plt.subplots(1, 2, figsize=(8, 3.4))
        ref = {r["kappa"]: r for r in self.runs if r["mu"] == 10.0}
        ref_seed = {(r["kappa"], r["seed"]): r for r in self.all_runs if r["mu"] == 10.0}
        handles = self.scatter_all(axs[0], "z", "phi")

        def run_delta(r):  # against the mu = 10 run of the same kappa and seed, else that kappa's mean
            q = ref_seed.get((r["kappa"], r["seed"]), ref[r["kappa"]])
            return r["z"] - q["z"], r["phi"] - q["phi"]

        delta, delta_se, triples = {}, {}, []
        for p in self.runs:
            if p["kappa"] not in ref:
                continue
            dd = np.array([run_delta(r) for r in p["seeds"]])
            delta[p["run"]] = tuple(dd.mean(0))
            delta_se[p["run"]] = (standard_error(dd[:, 0]), standard_error(dd[:, 1]))
            if p["mu"] != 10.0:
                triples += [(*run_delta(r), r["seed"]) for r in p["seeds"]]
        self.scatter_all(axs[1], None, None, points=delta, errors=delta_se)
        d = np.array([delta[r["run"]] for r in self.runs if r["run"] in delta and r["mu"] != 10.0]).reshape(-1, 2)
        axs[0].set_xlabel("z̄")
        axs[0].set_ylabel("φ")
        axs[0].set_title("(a)", loc="left", fontsize=9)
        legend(axs[0], handles=handles, fontsize=6, ncol=2)
        axs[1].set_xlabel("Δz̄ = z̄ − z̄(μ=10)")
        axs[1].set_ylabel("Δφ = φ − φ(μ=10)")
        axs[1].set_title("(b) at the same κ", loc="left", fontsize=9)
        if not ref:
            axs[1].text(0.5, 0.5, "no μ = 10 run yet", transform=axs[1].transAxes, ha="center")
        f = seed_linear_fit(*zip(*triples)) if triples else None
        self.trends["delta_phi_vs_delta_z"] = {"fit_all_mu_below_10": f,
                                               "points": {k: list(v) for k, v in delta.items()}}
        self.save(fig, "fig04_phi_vs_z", "Fig. 4: φ against z̄, and Δφ against Δz̄")

    # fig05 ---------------------------------------------------------------------------------
    def fig05(self):
        fig, ax = plt.subplots(figsize=(4.5, 3.4))

        def err(rs):
            e = np.array([self.value(r, "std_sphericity") for r in rs])
            return np.vstack([e, e])

        self.per_mu_vs_kappa(ax, "mean_sphericity", err=err, kappa_min=0.0)
        ax.set_ylabel("Ō (mean sphericity of soft particles)")
        t = {}
        for mu in self.mus:
            k, o, rs = self.series(mu, "mean_sphericity", 0.0)
            ok = np.isfinite(o)
            if ok.sum() >= 1:
                t[f"{mu:g}"] = {"kappa": k[ok].tolist(), "O": o[ok].tolist(),
                                "O_se_over_seeds": [self.seed_se(r, "mean_sphericity") for r, g in zip(rs, ok) if g],
                                "with_increasing_kappa": self.direction(o[ok]),
                                "fit": seed_linear_fit(*self.fit_points([r for r, g in zip(rs, ok) if g],
                                                                        "kappa", "mean_sphericity"))}
        self.trends["sphericity_vs_kappa"] = t
        self.save(fig, "fig05_sphericity_vs_kappa", "Fig. 5: Ō(κ); error bars: std over soft particles")

    # fig07 ---------------------------------------------------------------------------------
    def fig07(self):
        ks = [k for k in self.kappas if k > 0]
        if not ks:
            ks = self.kappas
        picks_k = sorted({ks[0], ks[-1]})
        picks_mu = sorted({m for m in (0.01, 10.0) if m in self.mus} or set(self.mus[:1] + self.mus[-1:]))
        fig, axs = plt.subplots(len(picks_mu), len(picks_k), figsize=(3.3 * len(picks_k) + 1.4, 3.3 * len(picks_mu) + 1.8),
                                squeeze=False)
        orders_seen = set()
        how = set()
        for i, mu in enumerate(picks_mu):
            for j, kappa in enumerate(picks_k):
                ax = axs[i][j]
                r = next((r for r in self.runs if r["mu"] == mu and r["kappa"] == kappa), None)
                ax.set_title(f"κ = {kappa:g}, μ = {mu:g}", fontsize=9)
                ax.set_aspect("equal")
                ax.set_xticks([])
                ax.set_yticks([])
                if r is None:
                    ax.text(0.5, 0.5, "missing", transform=ax.transAxes, ha="center")
                    continue
                how.add(self.draw_cells(ax, r, orders_seen))
        cmap, norm, lo, hi = self.order_colours()
        sm = plt.cm.ScalarMappable(cmap=cmap, norm=norm)
        fig.subplots_adjust(bottom=1.1 / fig.get_figheight(), top=1 - 0.7 / fig.get_figheight(), left=0.02,
                            right=0.84, wspace=0.05, hspace=0.15)
        cb = fig.colorbar(sm, cax=fig.add_axes([0.87, 0.25, 0.03, 0.5]), ticks=range(lo, hi + 1))
        cb.set_label(f"cell order n ({hi}: n ≥ {hi})")
        fig.suptitle(f"Fig. 7: close-up of the cells, coloured by order\n({self.N_text}; central window of "
                     f"about 250 particles)", fontsize=9)
        caption = ("Cells: polygons of their contact points, rebuilt from final.h5 (contact points) and "
                   "quadrons.csv (each quadron's side r between two contacts); black lines: the cell sides, "
                   "i.e. the contact network through the contact points. Hard discs grey, soft bodies wheat "
                   "(deformed boundary nodes); particles in no cell (rattlers, chains) white."
                   if "polygons" in how else "")
        if "centroids" in how:
            caption += (" " if caption else "") + ("Panels marked 'centroids': no final.h5, the cell centroids "
                                                    "(mean of their contact points, cells.csv) coloured by order.")
        self.notes["fig07"] = caption
        import textwrap
        fig.text(0.02, 0.01, "\n".join(textwrap.wrap(caption, int(14 * fig.get_figwidth()))), fontsize=6, va="bottom")
        for ext in ("png", "pdf"):
            fig.savefig(os.path.join(self.out, f"fig07_cells.{ext}"), dpi=170)
        plt.close(fig)
        self.written.append("fig07_cells")

    @staticmethod
    def order_colours():
        lo, hi = 3, 10
        cmap = matplotlib.colors.ListedColormap(["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple",
                                                 "tab:brown", "tab:pink", "tab:olive"])
        norm = matplotlib.colors.BoundaryNorm(np.arange(lo - 0.5, hi + 1.5), cmap.N)
        return cmap, norm, lo, hi

    def draw_cells(self, ax, r, orders_seen):
        cmap, norm, lo, hi = self.order_colours()
        d = r["dir"]
        cells = read_csv_columns(os.path.join(d, "cells.csv"), ["cell", "order", "x", "y"])
        h5 = os.path.join(d, "final.h5")
        try:
            import h5py
        except ImportError:
            h5py = None
        box = None
        if os.path.exists(h5) and h5py is not None:
            with h5py.File(h5, "r") as f:
                def ds(g, n):
                    return f[g][n][: f[g].attrs[n + "_size"]]

                dom = f["domain"][:]
                x, y, rad, soft = ds("bodies", "x"), ds("bodies", "y"), ds("bodies", "radius"), ds("bodies", "soft")
                ci, cj, cx, cy = ds("contacts", "i"), ds("contacts", "j"), ds("contacts", "x"), ds("contacts", "y")
                nodes = None
                if "soft_nodes" in f:
                    nodes = (ds("soft_nodes", "body"), ds("soft_nodes", "x"), ds("soft_nodes", "y"),
                             ds("soft_nodes", "boundary"))
            n = len(x)
            L = min(dom[1] - dom[0], dom[3] - dom[2])
            side = L * math.sqrt(min(1.0, 250.0 / n))  # about 250 particles in view
            cxm, cym = 0.5 * (dom[0] + dom[1]), 0.5 * (dom[2] + dom[3])
            box = (cxm - side / 2, cxm + side / 2, cym - side / 2, cym + side / 2)
            q = read_csv_columns(os.path.join(d, "quadrons.csv"), ["particle", "cell", "rx", "ry"])
            in_network = set(q["particle"].astype(int).tolist())
            # particles
            discs = [Circle((x[k], y[k]), rad[k]) for k in range(n) if not soft[k]]
            dcol = ["0.75" if k in in_network else "white" for k in range(n) if not soft[k]]
            ax.add_collection(PatchCollection(discs, facecolor=dcol, edgecolor="0.3", lw=0.3, zorder=1))
            if nodes is not None:
                body, nx, ny, boundary = nodes
                polys, pcol = [], []
                for b in np.unique(body):
                    idx = np.nonzero(body == b)[0]
                    bi = idx[boundary[boundary < len(idx)]]
                    polys.append(np.column_stack([nx[bi], ny[bi]]))
                    pcol.append("wheat" if b in in_network else "oldlace")
                ax.add_collection(PolyCollection(polys, facecolors=pcol, edgecolors="saddlebrown", lw=0.5, zorder=1))
            # cell polygons: each quadron's contact pair (q_k, q_k+1 with q_k+1 - q_k = r) and rho_c
            by_particle = {}
            for k in range(len(ci)):
                for p in (ci[k], cj[k]):
                    if p >= 0:
                        by_particle.setdefault(int(p), []).append(k)
            centre = {int(c): (xx, yy) for c, xx, yy in zip(cells["cell"], cells["x"], cells["y"])}
            order = {int(c): int(o) for c, o in zip(cells["cell"], cells["order"])}
            step = {}  # cell -> {contact a: contact b}, the cell's sides q_a -> q_b anticlockwise
            for g, c, rx, ry in zip(q["particle"].astype(int), q["cell"].astype(int), q["rx"], q["ry"]):
                ks = np.array(by_particle.get(g, []), dtype=int)
                if len(ks) < 2 or c not in centre:
                    continue
                pts = np.column_stack([cx[ks], cy[ks]])
                diff = pts[None, :, :] - pts[:, None, :] - np.array([rx, ry])
                err = np.hypot(diff[..., 0], diff[..., 1])
                a, b = np.unravel_index(np.argmin(err), err.shape)
                if err[a, b] <= 1e-6 * max(math.hypot(rx, ry), 1e-30):
                    step.setdefault(c, []).append((int(ks[a]), int(ks[b])))
            polys, pcols, n_fan = [], [], 0
            for c, sides in step.items():
                nxt = dict(sides)
                chain, k = [sides[0][0]], nxt.get(sides[0][0])
                while k is not None and k != chain[0] and len(chain) <= len(sides):
                    chain.append(k)
                    k = nxt.get(k)
                colour = cmap(norm(min(order[c], hi)))
                orders_seen.add(order[c])
                if len(nxt) == len(sides) and k == chain[0] and len(chain) == len(sides):
                    polys.append(np.column_stack([cx[chain], cy[chain]]))
                    pcols.append(colour)
                else:  # a contact point met twice: draw the cell as its fan of triangles from rho_c
                    n_fan += 1
                    for a, b in sides:
                        polys.append(np.array([[cx[a], cy[a]], [cx[b], cy[b]], centre[c]]))
                        pcols.append(colour)
            ax.add_collection(PolyCollection(polys, facecolors=pcols, edgecolors="k", linewidths=0.4,
                                             alpha=0.85, zorder=2))
            ax.set_xlim(box[0], box[1])
            ax.set_ylim(box[2], box[3])
            return "polygons"
        if not len(cells["x"]):
            ax.text(0.5, 0.5, "no cells.csv", transform=ax.transAxes, ha="center")
            return "nothing"
        ax.scatter(cells["x"], cells["y"], c=np.minimum(cells["order"], hi), cmap=cmap, norm=norm, s=12)
        ax.set_title(ax.get_title() + " (centroids: no final.h5)", fontsize=7)
        ax.autoscale()
        return "centroids"

    # fig08 - fig11 ---------------------------------------------------------------------------
    def scatter_all(self, ax, xkey, ykey, points=None, errors=None):
        """All runs: marker per mu, colour per kappa; points = {run: (x, y)} overrides the keys
        (errors = {run: (x_se, y_se)} its error bars). Several seeds: mean ± s.e. over them."""
        from matplotlib.lines import Line2D
        for r in self.runs:
            xy = points.get(r["run"]) if points is not None else (self.value(r, xkey), self.value(r, ykey))
            if xy is None:
                continue
            st = self.mu_style(r["mu"])
            ax.plot(*xy, ls="none", marker=st["marker"], color=self.kappa_colour(r["kappa"]), mec="k", mew=0.4)
            if r["n_seeds"] > 1:
                e = errors.get(r["run"]) if errors is not None else (self.seed_se(r, xkey), self.seed_se(r, ykey))
                if e is not None:
                    ax.errorbar(*xy, xerr=e[0], yerr=e[1], ls="none", color=self.kappa_colour(r["kappa"]),
                                lw=0.7, capsize=2)
        handles = [Line2D([], [], ls="none", marker=self.mu_style(m)["marker"], color="w", mec="k", label=f"μ = {m:g}")
                   for m in self.mus]
        handles += [Line2D([], [], ls="none", marker="o", color=self.kappa_colour(k), label=f"κ = {k:g}")
                    for k in self.kappas]
        return handles

    def fig08(self):
        fig, ax = plt.subplots(figsize=(4.5, 3.4))
        handles = self.scatter_all(ax, "mean_cell_order", "z")
        nb = np.array([self.value(r, "mean_cell_order") for r in self.runs])
        lo = np.nanmin(nb) if np.isfinite(nb).any() else 3.5
        hi = np.nanmax(nb) if np.isfinite(nb).any() else 6
        n = np.linspace(max(3.0, lo - 0.2), hi + 0.2, 200)
        handles += ax.plot(n, 2 * n / (n - 2), "k-", lw=1, label="Euler: z̄ = 2n̄/(n̄−2)")
        ax.set_xlabel("n̄ (mean cell order)")
        ax.set_ylabel("z̄")
        legend(ax, handles=handles, fontsize=6, ncol=2, loc="lower left")
        res = np.array([self.value(r, "euler_residual") for r in self.runs])
        res = res[np.isfinite(res)]
        if len(res):
            self.trends["euler_residual"] = {"mean": float(res.mean()), "max_abs": float(np.abs(res).max()),
                                             "N_to_minus_half": float(np.mean([r["n_particles"] for r in self.runs]) ** -0.5)}
            ax.text(0.97, 0.97, f"residual z̄ − 2n̄/(n̄−2): mean {res.mean():+.3f}, max |.| {np.abs(res).max():.3f}",
                    transform=ax.transAxes, ha="right", va="top", fontsize=6)
        self.save(fig, "fig08_z_vs_n", "Fig. 8: z̄ against n̄")

    def fig09(self):
        fig, ax = plt.subplots(figsize=(4.5, 3.4))
        fits = self.per_mu_vs_kappa(ax, "mean_cell_order", fit=True)
        ax.set_ylabel("n̄ (mean cell order)")
        self.trends["n_vs_kappa"] = self.slope_summary(fits)
        inc = []
        for k in self.kappas:
            rs = sorted([r for r in self.runs if r["kappa"] == k], key=lambda r: r["mu"])
            if len(rs) > 1:
                inc.append(bool(np.all(np.diff([r["mean_cell_order"] for r in rs]) > 0)))
        self.trends["n_vs_kappa"]["n_rises_with_mu_at_every_kappa"] = all(inc) if inc else None
        self.save(fig, "fig09_n_vs_kappa", "Fig. 9: n̄(κ); dashed: least-squares lines")

    def fig10(self):
        fig, ax = plt.subplots(figsize=(4.5, 3.4))
        handles = self.scatter_all(ax, "mean_cell_order", "eta")
        nb = np.array([self.value(r, "mean_cell_order") for r in self.runs])
        eta = np.array([self.value(r, "eta") for r in self.runs])
        n = np.linspace(np.nanmin(nb) - 0.2, np.nanmax(nb) + 0.2, 10) if np.isfinite(nb).any() else np.linspace(3.5, 6, 10)
        handles += ax.plot(n, 0.0612 * n - 0.2127, "k-", lw=1, label="paper: η = 0.0612 n̄ − 0.2127")
        f = seed_linear_fit(*self.fit_points(self.runs, "mean_cell_order", "eta"))
        if f:
            sl, ic, r2 = fit_label(f, 4)
            text = (f"fit: η = {f['slope']:.4f} n̄ {f['intercept']:+.4f} (R² = {f['R2']:.3f})" if f["n_seeds"] == 1
                    else f"fit: η = ({sl}) n̄ + ({ic}) (R² = {r2})")
            handles += ax.plot(n, f["slope"] * n + f["intercept"], "k--", lw=0.8, label=text)
        ok = np.isfinite(nb) & np.isfinite(eta)
        self.trends["eta_vs_n"] = {"fit": f, "paper": {"slope": 0.0612, "intercept": -0.2127},
                                   "rms_from_paper_line": float(np.sqrt(np.mean((eta[ok] - (0.0612 * nb[ok] - 0.2127)) ** 2)))
                                   if ok.any() else None}
        ax.set_xlabel("n̄ (mean cell order)")
        ax.set_ylabel("η (rattler fraction)")
        legend(ax, handles=handles, fontsize=6, ncol=2)
        self.save(fig, "fig10_eta_vs_n", "Fig. 10: η against n̄")

    def fig11(self):
        fig, ax = plt.subplots(figsize=(4.5, 3.4))
        key = "mean_cell_area_over_mean_particle_area"
        handles = self.scatter_all(ax, key, "phi_prime")
        x = np.array([self.value(r, key) for r in self.runs])
        y = np.array([self.value(r, "phi_prime") for r in self.runs])
        xs = np.linspace(np.nanmin(x) * 0.9, np.nanmax(x) * 1.05, 10) if np.isfinite(x).any() else np.linspace(0.5, 2, 10)
        handles += ax.plot(xs, -0.150 * xs + 0.957, "k-", lw=1, label="paper: φ' = −0.150 x + 0.957 (R² = 0.883)")
        f = seed_linear_fit(*self.fit_points(self.runs, key, "phi_prime"))
        if f:
            sl, ic, r2 = fit_label(f)
            text = (f"fit: φ' = {f['slope']:.3f} x {f['intercept']:+.3f} (R² = {f['R2']:.3f})" if f["n_seeds"] == 1
                    else f"fit: φ' = ({sl}) x + ({ic}) (R² = {r2})")
            handles += ax.plot(xs, f["slope"] * xs + f["intercept"], "k--", lw=0.8, label=text)
        self.trends["phi_prime_vs_cell_area"] = {"fit": f, "paper": {"slope": -0.150, "intercept": 0.957, "R2": 0.883}}
        ax.set_xlabel(r"$x = \bar{A}_c / \bar{A}_g$")
        ax.set_ylabel("φ' = (1 − η) φ")
        legend(ax, handles=handles, fontsize=6, ncol=2)
        self.save(fig, "fig11_phi_prime_vs_cell_area", "Fig. 11: φ' against mean cell area / mean particle area")

    # fig12 - fig16 ---------------------------------------------------------------------------
    def mu_panels(self, ylog=True):
        n = max(1, len(self.mus))
        cols = min(n, 2 if n == 4 else n)
        rows = math.ceil(n / cols)
        fig, axs = plt.subplots(rows, cols, figsize=(3.8 * cols, 3.0 * rows), squeeze=False)
        for ax in axs.flat[n:]:
            ax.set_visible(False)
        return fig, list(axs.flat[:n])

    @staticmethod
    def mean_distribution(p, key):
        """[(n, P(n))] of analysis.json, averaged over the point's seeds (0 where a seed has no n)."""
        ds = [r["analysis"][key] for r in p.get("seeds", [p]) if r.get("analysis")]
        ns = sorted({int(k) for d in ds for k in d})
        return [(n, float(np.mean([d.get(str(n), 0.0) for d in ds]))) for n in ns]

    def seed_column(self, p, file, name):
        """A column of each of the point's runs' file, concatenated over its seeds."""
        parts = [read_csv_columns(os.path.join(r["dir"], file), [name])[name] for r in p.get("seeds", [p])]
        return np.concatenate(parts) if parts else np.array([])

    def fig12(self):
        fig, axs = self.mu_panels()
        for ax, mu in zip(axs, self.mus):
            for r in sorted([r for r in self.runs if r["mu"] == mu and r["analysis"]], key=lambda r: r["kappa"]):
                c = self.kappa_colour(r["kappa"])
                cod = self.mean_distribution(r, "cell_order_distribution")
                me = self.mean_distribution(r, "max_entropy_distribution")
                ax.plot(*zip(*cod), "o", color=c, ms=4, mfc="none", label=f"κ = {r['kappa']:g}")
                ax.plot(*zip(*me), "-", color=c, lw=1)
            ax.set_yscale("log")
            ax.set_title(f"μ = {mu:g}", fontsize=9)
            ax.set_xlabel("n")
            ax.set_ylabel("P(n)")
            legend(ax, fontsize=6)
        self.save(fig, "fig12_cell_order_distributions", "Fig. 12: P(n) (symbols); lines: max entropy")

    def fig13(self):
        fig, axs = self.mu_panels()
        for ax, mu in zip(axs, self.mus):
            for r in sorted([r for r in self.runs if r["mu"] == mu], key=lambda r: r["kappa"]):
                u = self.seed_column(r, "quadrons.csv", "u")
                if len(u) < 5:
                    continue
                c = self.kappa_colour(r["kappa"])
                nb = int(np.clip(np.sqrt(len(u)), 8, 40))
                h, e = np.histogram(u, bins=nb, range=(0, max(4.0, u.max())), density=True)
                mid = 0.5 * (e[1:] + e[:-1])
                ax.plot(mid[h > 0], h[h > 0], "o", ms=3, mfc="none", color=c, label=f"κ = {r['kappa']:g}")
                al = self.value(r, "gamma_alpha")
                if np.isfinite(al):
                    x = np.linspace(0.01, mid.max(), 200)
                    ax.plot(x, gamma_pdf(x, al), "-", color=c, lw=1)
            ax.set_yscale("log")
            ax.set_ylim(bottom=1e-3)
            ax.set_title(f"μ = {mu:g}", fontsize=9)
            ax.set_xlabel(r"$u = A_q / \bar{A}_q$")
            ax.set_ylabel("P(u)")
            legend(ax, fontsize=6)
        self.save(fig, "fig13_quadron_area_pdfs", "Fig. 13: PDF of u (symbols); lines: Γ fits")

    def ci_err(self, key):
        def err(rs):
            v = np.array([self.value(r, key) for r in rs])
            lo = np.array([self.value(r, key + "_ci_low") for r in rs])
            hi = np.array([self.value(r, key + "_ci_high") for r in rs])
            return np.vstack([v - lo, hi - v])
        return err

    def fig14(self):
        fig, ax = plt.subplots(figsize=(4.5, 3.4))
        self.per_mu_vs_kappa(ax, "gamma_alpha", err=self.ci_err("gamma_alpha"))
        ax.set_ylabel("α (Γ fit of u)")
        self.trends["gamma_alpha"] = {f"{mu:g}": dict(zip([f"{k:g}" for k in self.series(mu, "gamma_alpha")[0]],
                                                           self.series(mu, "gamma_alpha")[1].tolist()))
                                      for mu in self.mus}
        self.save(fig, "fig14_gamma_alpha_vs_kappa", "Fig. 14: α(κ); error bars: 95 % CI")

    def fig15(self):
        ks = self.kappas
        n = max(1, len(ks))
        cols = min(n, 3)
        rows = math.ceil(n / cols)
        fig, axs = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.0 * rows), squeeze=False)
        for ax in list(axs.flat)[n:]:
            ax.set_visible(False)
        pooled = {}
        for ax, kappa in zip(axs.flat, ks):
            allh = []
            for r in sorted([r for r in self.runs if r["kappa"] == kappa], key=lambda r: r["mu"]):
                h = self.seed_column(r, "cells.csv", "h_hat")
                h = h[h > 0]
                if len(h) < 5:
                    continue
                allh += list(h)
                st = self.mu_style(r["mu"])
                nb = int(np.clip(np.sqrt(len(h)), 6, 30))
                hist, e = np.histogram(h, bins=nb, range=(0, max(3.5, h.max())), density=True)
                mid = 0.5 * (e[1:] + e[:-1])
                ax.plot(mid[hist > 0], hist[hist > 0], ls="none", ms=3, mfc="none", marker=st["marker"],
                        color=st["color"], label=st["label"])
                m, v = self.value(r, "weibull_m"), self.value(r, "weibull_v")
                if np.isfinite(m):
                    x = np.linspace(0.01, mid.max(), 200)
                    ax.plot(x, weibull_pdf(x, m, v), "-", color=st["color"], lw=0.8)
            fit = weibull_mle(allh)
            if fit:
                x = np.linspace(0.01, 3.5, 200)
                ax.plot(x, weibull_pdf(x, *fit), "k--", lw=1, label=f"pooled: m={fit[0]:.2f}, v={fit[1]:.2f}")
                pooled[f"{kappa:g}"] = {"m": fit[0], "v": fit[1], "n_cells": len(allh)}
            ax.set_yscale("log")
            ax.set_ylim(bottom=1e-3)
            ax.set_title(f"κ = {kappa:g}", fontsize=9)
            ax.set_xlabel("ĥ = h / h̄")
            ax.set_ylabel("P(ĥ)")
            legend(ax, fontsize=6)
        self.pooled_weibull = pooled
        self.save(fig, "fig15_h_hat_pdfs", "Fig. 15: PDF of ĥ (symbols); lines: Weibull fits per run, dashed: pooled over μ")

    def fig16(self):
        fig, axs = plt.subplots(1, 2, figsize=(8, 3.4))
        self.per_mu_vs_kappa(axs[0], "weibull_m", err=self.ci_err("weibull_m"))
        axs[0].set_ylabel("m (Weibull shape)")
        self.per_mu_vs_kappa(axs[1], "weibull_v", err=self.ci_err("weibull_v"))
        axs[1].set_ylabel("v (Weibull scale)")
        t = {}
        for key in ("weibull_m", "weibull_v"):
            v = np.array([self.value(r, key) for r in self.runs])
            w = np.array([self.value(r, key + "_ci_high") - self.value(r, key + "_ci_low") for r in self.runs])
            ok = np.isfinite(v)
            if ok.any():
                t[key[8:]] = {"mean": float(v[ok].mean()), "std_across_runs": float(v[ok].std(ddof=1)) if ok.sum() > 1 else None,
                              "cv": float(v[ok].std(ddof=1) / v[ok].mean()) if ok.sum() > 1 else None,
                              "min": float(v[ok].min()), "max": float(v[ok].max()),
                              "mean_ci_width": float(np.nanmean(w[ok])),
                              "fit_vs_kappa": seed_linear_fit(*self.fit_points([r for r, g in zip(self.runs, ok) if g],
                                                                               "kappa", key))}
        t["pooled_over_mu_per_kappa"] = getattr(self, "pooled_weibull", {})
        # h-hat has mean 1 by construction, so a Weibull fit has v close to 1/Gamma(1 + 1/m): v follows m
        m = np.array([self.value(r, "weibull_m") for r in self.runs])
        m = m[np.isfinite(m)]
        if len(m):
            t["v_implied_by_m_if_mean_is_1"] = {"note": "mean of h-hat is 1, so v = 1/Gamma(1+1/m) up to the fit",
                                                "values": [1 / math.gamma(1 + 1 / x) for x in m]}
        self.trends["weibull_collapse"] = t
        self.save(fig, "fig16_weibull_m_v_vs_kappa", "Fig. 16: Weibull m(κ), v(κ); error bars: 95 % CI")

    # fig17, fig18 -------------------------------------------------------------------------
    def fig17(self):
        ks = self.kappas
        n = len(ks) + 1
        cols = min(n, 3)
        rows = math.ceil(n / cols)
        fig, axs = plt.subplots(rows, cols, figsize=(3.3 * cols + 0.8, 3.0 * rows + 0.4), squeeze=False,
                                constrained_layout=True)
        for ax in list(axs.flat)[n:]:
            ax.set_visible(False)
        groups = [(f"κ = {k:g}, all μ", [r for r in self.runs if r["kappa"] == k]) for k in ks]
        groups.append(("all runs", self.runs))
        vmax = 0
        data = []
        for title, rs in groups:
            tc, ts = [], []
            for r in rs:
                tc += list(self.seed_column(r, "cells.csv", "theta_c"))
                ts += list(self.seed_column(r, "cells.csv", "theta_sigma"))
            # 12 x 12 bins as softpack analyse, fewer for small samples (about 10 cells per bin row)
            n_bins = int(np.clip(math.sqrt(len(tc) / 10), 4, 12))
            p = joint_orientation_pdf(tc, ts, n_bins) if tc else np.zeros((12, 12))
            s = float(np.mean(np.cos(2 * (np.array(tc) - np.array(ts))))) if tc else math.nan
            data.append((title, p, s, len(tc)))
            vmax = max(vmax, np.percentile(p, 99))
        for ax, (title, p, s, nc) in zip(axs.flat, data):
            im = ax.imshow(p.T, origin="lower", extent=[0, 180, 0, 180], cmap="viridis", vmin=0, vmax=vmax)
            ax.plot([0, 180], [0, 180], "w:", lw=0.6)
            ax.set_title(f"{title}: {nc} cells, {p.shape[0]}² bins, S = {s:.2f}", fontsize=7)
            ax.set_xlabel(r"$\theta^c$ (degrees)")
            ax.set_ylabel(r"$\theta^\sigma$ (degrees)")
            ax.set_xticks([0, 45, 90, 135, 180])
            ax.set_yticks([0, 45, 90, 135, 180])
        fig.colorbar(im, ax=list(axs.flat)[:n], shrink=0.8,
                     label=r"$P(\theta^c, \theta^\sigma) / (P(\theta^c) P(\theta^\sigma))$")
        fig.suptitle(f"Fig. 17: normalised joint PDF of $\\theta^c$ and $\\theta^\\sigma$, cells pooled over runs  ({self.N_text})", fontsize=10)
        for ext in ("png", "pdf"):
            fig.savefig(os.path.join(self.out, f"fig17_orientation_joint_pdf.{ext}"), dpi=150)
        plt.close(fig)
        self.written.append("fig17_orientation_joint_pdf")
        self.trends["joint_pdf_pooled_S"] = {t: s for t, _, s, _ in data}

    # The co-axiality split (SPEC §8, §9): S over the cells of one order, or of one composition
    # of their corner particles, from a run's cells.csv (theta_c, theta_sigma, order and, written
    # since the split exists, n_soft_corners; a run without that column has composition only if
    # it has no soft body: all its cells are hard).
    ORDER_GROUPS = ["3", "4", "5", "6+"]
    COMPOSITION_GROUPS = ["hard", "mixed", "soft"]
    GROUP_COLOURS = {"3": "tab:blue", "4": "tab:orange", "5": "tab:green", "6+": "tab:red",
                     "hard": "0.25", "mixed": "tab:purple", "soft": "tab:olive"}

    def run_split(self, r):
        """{group: (n_cells, S, standard error over cells)} by order and by composition (None if
        unknown) of one run, and the run's n_cells."""
        cache = self.__dict__.setdefault("_split_cache", {})
        if r["dir"] not in cache:
            cache[r["dir"]] = self._run_split(r)
        return cache[r["dir"]]

    def _run_split(self, r):
        path = os.path.join(r["dir"], "cells.csv")
        header = csv_header(path)
        if not header:
            return None, None, 0
        c = read_csv_columns(path, ["order", "theta_c", "theta_sigma"])
        x = np.cos(2 * (c["theta_c"] - c["theta_sigma"]))
        order = c["order"].astype(int)
        if "n_soft_corners" in header:
            ns = read_csv_columns(path, ["n_soft_corners"])["n_soft_corners"].astype(int)
            comp = np.where(ns == 0, "hard", np.where(ns == order, "soft", "mixed"))
        elif self.value(r, "n_soft") == 0:
            comp = np.full(len(x), "hard")
        else:
            comp = None

        def group(mask):
            n = int(mask.sum())
            return (n, float(x[mask].mean()) if n else math.nan,
                    float(x[mask].std(ddof=1) / math.sqrt(n)) if n > 1 else math.nan)

        by_order = {g: group(order >= 6 if g == "6+" else order == int(g)) for g in self.ORDER_GROUPS}
        by_comp = {g: group(comp == g) for g in self.COMPOSITION_GROUPS} if comp is not None else None
        return by_order, by_comp, len(x)

    def split_point(self, p, which):
        """{group: dict(S, S_se, n_cells, fraction, fraction_se)} of a (kappa, mu) point: one run's
        S with its standard error over cells, or with several seeds the mean and standard error
        over them (of S, of the count and of the fraction of the run's cells)."""
        per_seed = []
        for r in p.get("seeds", [p]):
            o, k, n = self.run_split(r)
            d = o if which == "order" else k
            if d is not None and n:
                per_seed.append((d, n))
        if not per_seed:
            return None
        out = {}
        for g in (self.ORDER_GROUPS if which == "order" else self.COMPOSITION_GROUPS):
            s = [d[g][1] for d, _ in per_seed]
            cnt = [d[g][0] for d, _ in per_seed]
            frac = [d[g][0] / n for d, n in per_seed]
            if len(per_seed) == 1:
                se, frac_se = per_seed[0][0][g][2], math.nan
            else:
                se, frac_se = standard_error(s), standard_error(frac)
            finite = [v for v in s if math.isfinite(v)]
            out[g] = {"S": float(np.mean(finite)) if finite else math.nan, "S_se": se,
                      "n_cells": float(np.mean(cnt)), "fraction": float(np.mean(frac)), "fraction_se": frac_se,
                      "n_seeds_with_cells": len(finite)}
        return out

    def fig18(self):
        fig, axs = plt.subplots(2, 3, figsize=(12.5, 6.6))
        ax = axs[0][0]

        def se(rs):  # one seed: standard error of <cos 2(theta_c - theta_sigma)> over the run's cells
            e = []
            for r in rs:
                c = read_csv_columns(os.path.join(r["dir"], "cells.csv"), ["theta_c", "theta_sigma"])
                x = np.cos(2 * (c["theta_c"] - c["theta_sigma"]))
                e.append(x.std(ddof=1) / math.sqrt(len(x)) if len(x) > 1 else math.nan)
            return np.vstack([e, e])

        fits = self.per_mu_vs_kappa(ax, "coaxiality_S", err=se, fit=True)
        ax.axhline(0, color="0.5", lw=0.5)
        ax.set_ylabel(r"$S = \langle \cos 2(\theta^c - \theta^\sigma) \rangle$")
        ax.set_title("(a) all cells; dashed: least-squares lines", loc="left", fontsize=8)
        s = np.array([self.value(r, "coaxiality_S") for r in self.runs])
        self.trends["coaxiality_S"] = {"all_positive": bool(np.all(s[np.isfinite(s)] > 0)),
                                       "min": float(np.nanmin(s)), "max": float(np.nanmax(s)),
                                       "fit_all_runs_vs_kappa": seed_linear_fit(*self.fit_points(self.runs, "kappa",
                                                                                                  "coaxiality_S")),
                                       **self.slope_summary(fits)}
        # (b), (c): S of each group against kappa, one line per (group, mu), colour per group,
        # marker per mu, the mu slightly apart along kappa; (e), (f): the fraction of cells in it.
        dk = 0.004 * max(self.kappas + [0.1]) / 0.4
        split_trends = {}
        for col, which, groups, title in ((1, "order", self.ORDER_GROUPS, "by cell order n"),
                                          (2, "composition", self.COMPOSITION_GROUPS, "by corner particles")):
            axs_s, axs_f = axs[0][col], axs[1][col]
            t = {}
            for im, mu in enumerate(self.mus):
                rs = sorted([r for r in self.runs if r["mu"] == mu], key=lambda r: r["kappa"])
                pts = [(r["kappa"], self.split_point(r, which)) for r in rs]
                pts = [(k, d) for k, d in pts if d is not None]
                if not pts:
                    continue
                t[f"{mu:g}"] = {f"{k:g}": d for k, d in pts}
                st = self.mu_style(mu)
                off = (im - (len(self.mus) - 1) / 2) * dk
                for g in groups:
                    k = np.array([k for k, _ in pts]) + off
                    for a, key, ekey in ((axs_s, "S", "S_se"), (axs_f, "fraction", "fraction_se")):
                        y = np.array([d[g][key] for _, d in pts])
                        e = np.array([d[g][ekey] for _, d in pts])
                        ok = np.isfinite(y)
                        if ok.any():
                            a.errorbar(k[ok], y[ok], yerr=np.where(np.isfinite(e[ok]), e[ok], 0), ls="-", lw=0.7,
                                       marker=st["marker"], ms=3.5, mfc="none", capsize=2,
                                       color=self.GROUP_COLOURS[g])
            split_trends[which] = t
            from matplotlib.lines import Line2D
            handles = [Line2D([], [], color=self.GROUP_COLOURS[g], lw=1.5,
                              label=(f"n = {g}" if which == "order" else f"{g} corners" if g != "mixed" else "mixed"))
                       for g in groups]
            handles += [Line2D([], [], ls="none", marker=self.mu_style(m)["marker"], color="k", mfc="none",
                               label=f"μ = {m:g}") for m in self.mus]
            axs_s.axhline(0, color="0.5", lw=0.5)
            axs_s.set_ylabel(r"$S$ over the group's cells")
            axs_s.set_title(f"({'b' if col == 1 else 'c'}) S {title}", loc="left", fontsize=8)
            axs_f.set_ylabel("fraction of the run's cells")
            axs_f.set_title(f"({'e' if col == 1 else 'f'}) cells {title}", loc="left", fontsize=8)
            for a in (axs_s, axs_f):
                a.set_xlabel("κ")
                a.set_xlim(-0.02, max(self.kappas + [0.0]) * 1.06 + 0.02)
            legend(axs_s, handles=handles, fontsize=6, ncol=2)
        # (d): how well the groups add up: sum_k f_k S_k (by order) against the run's S
        ax = axs[1][0]
        worst = 0.0
        for p in self.runs:
            for r in p.get("seeds", [p]):
                for which in ("order", "composition"):
                    o, k, n = self.run_split(r)
                    d = o if which == "order" else k
                    if d is None or not n:
                        continue
                    total = sum(v[0] * v[1] for v in d.values() if v[0]) / n
                    worst = max(worst, abs(total - self.value(r, "coaxiality_S")))
        for mu in self.mus:
            st = self.mu_style(mu)
            rs = sorted([r for r in self.runs if r["mu"] == mu], key=lambda r: r["kappa"])
            k = np.array([r["kappa"] for r in rs])
            n = np.array([self.value(r, "n_cells") for r in rs])
            e = np.array([self.seed_se(r, "n_cells") for r in rs])
            ax.errorbar(k, n, yerr=np.where(np.isfinite(e), e, 0), ls="-", lw=1, capsize=2, **st)
        ax.set_xlabel("κ")
        ax.set_ylabel("cells per run")
        ax.set_title(f"(d) cells; Σ_groups n_k S_k / n vs S: max |Δ| = {worst:.1e}", loc="left", fontsize=8)
        legend(ax, fontsize=6)
        self.trends["coaxiality_S_split"] = {
            "note": "S over the cells of one order (6+: n >= 6) or composition (corner particles all hard, "
                    "both, all soft) from cells.csv; per mu and kappa: S, S_se (one seed: standard error "
                    "over cells; several: over seeds), n_cells, fraction of the run's cells",
            "max_abs_count_weighted_minus_S": worst, **split_trends}
        self.save(fig, "fig18_coaxiality_vs_kappa",
                  "Fig. 18: S(κ), in all cells and split by cell order and by corner particles; "
                  "error bars: standard error over cells")

    def checks(self):
        """The paper's statements as yes/no on this data (None where the data cannot say)."""
        t = self.trends

        def per_mu(key, test):
            fits = t.get(key, {}).get("per_mu", {})
            vals = [test(f) for f in fits.values() if f and f["n_points"] >= 3]
            return all(vals) if vals else None

        c = {
            "phi_linear_in_kappa_R2_over_0.9": per_mu("phi_vs_kappa", lambda f: f["R2"] > 0.9),
            "z_linear_in_kappa_R2_over_0.9": per_mu("z_vs_kappa", lambda f: f["R2"] > 0.9),
            "phi_rises_with_kappa": per_mu("phi_vs_kappa", lambda f: f["slope"] > 0),
            "z_rises_with_kappa": per_mu("z_vs_kappa", lambda f: f["slope"] > 0),
            "phi_falls_with_mu": t.get("phi_vs_kappa", {}).get("intercept_with_increasing_mu") == "falls"
            if t.get("phi_vs_kappa", {}).get("intercept_with_increasing_mu") else None,
            "n_falls_with_kappa": per_mu("n_vs_kappa", lambda f: f["slope"] < 0),
            "n_rises_with_mu_at_every_kappa": t.get("n_vs_kappa", {}).get("n_rises_with_mu_at_every_kappa"),
            "S_positive_in_every_run": t.get("coaxiality_S", {}).get("all_positive"),
            "S_falls_with_kappa": per_mu("coaxiality_S", lambda f: f["slope"] < 0),
        }
        o = [v["with_increasing_kappa"] for v in t.get("sphericity_vs_kappa", {}).values() if v["with_increasing_kappa"]]
        c["O_falls_with_kappa_for_every_mu"] = all(d == "falls" for d in o) if o else None
        w = t.get("weibull_collapse", {})
        for k in ("m", "v"):
            c[f"weibull_{k}_spread_across_runs_under_10_percent"] = (w[k]["cv"] < 0.1) if w.get(k, {}).get("cv") is not None else None
        return c

    def run(self):
        os.makedirs(self.out, exist_ok=True)
        for name in ("fig02", "fig03", "fig04", "fig05", "fig07", "fig08", "fig09", "fig10", "fig11", "fig12",
                     "fig13", "fig14", "fig15", "fig16", "fig17", "fig18"):
            try:
                getattr(self, name)()
            except Exception as e:  # one figure's failure must not stop the others
                plt.close("all")
                print(f"plot_study: {name} not drawn: {type(e).__name__}: {e}", file=sys.stderr)
                self.notes[name] = f"not drawn: {type(e).__name__}: {e}"
        walls = [self.value(r, "run_wall_seconds") for r in self.all_runs]
        out = {"study_dir": os.path.normpath(self.dir), "N": self.N, "n_runs": len(self.all_runs),
               "n_points": len(self.runs), "seeds_per_point": {r["run"]: r["n_seeds"] for r in self.runs},
               "runs": [r["run"] for r in self.all_runs], "missing": self.missing, "failed": self.failed,
               "mean_run_wall_seconds": float(np.nanmean(walls)) if walls else None,
               "run_wall_seconds": {r["run"]: self.value(r, "run_wall_seconds") for r in self.all_runs},
               "notes": self.notes, "checks": self.checks(), **self.trends}
        with open(os.path.join(self.out, "trends.json"), "w") as f:
            json.dump(rounded(out), f, indent=2, default=lambda o: None)
        return out


def rounded(x, digits=6):
    """Floats to `digits` significant digits, for a readable trends.json."""
    if isinstance(x, float):
        return None if not math.isfinite(x) else float(f"{x:.{digits}g}")
    if isinstance(x, dict):
        return {k: rounded(v, digits) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [rounded(v, digits) for v in x]
    if isinstance(x, np.generic):
        return rounded(x.item(), digits)
    return x


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("study_dir")
    p.add_argument("--out", default=None, help="figure directory (default STUDY_DIR/figures)")
    a = p.parse_args()
    s = Study(a.study_dir, a.out or os.path.join(a.study_dir, "figures"))
    if not s.runs:
        sys.exit(f"plot_study: no finished run in {a.study_dir}/sweep.csv")
    s.run()
    print(f"plot_study: {len(s.all_runs)} runs ({s.N_text}"
          f"{'; ' + str(len(s.runs)) + ' (kappa, mu) points, seeds pooled' if s.seeded else ''}); wrote {len(s.written)} figures (PNG + PDF) "
          f"and trends.json into {s.out}")
    if s.missing:
        print(f"plot_study: {len(s.missing)} runs missing (not finished yet):\n  " + "\n  ".join(s.missing))
    if s.failed:
        print("plot_study: failed or unjammed runs:\n  " + "\n  ".join(s.failed))


if __name__ == "__main__":
    main()
