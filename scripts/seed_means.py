"""Means over the seeds of a study's runs (scripts/plot_shear_study.py, plot_biaxial_study.py)."""
import glob
import json
import math
import os


def mean_se(values):
    """Mean, standard error and count of the finite values (the error NaN with fewer than two)."""
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return float("nan"), float("nan"), 0
    m = sum(v) / len(v)
    se = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v)) if len(v) > 1 else float("nan")
    return m, se, len(v)


def runs_by_soft_fraction(study):
    """The finished runs under STUDY/runs/<seed>/<soft fraction> as {kappa: [(dir, summary)]}, and the
    directories of those not finished (no summary.json), relative to the study."""
    runs, missing = {}, []
    for d in sorted(glob.glob(os.path.join(study, "runs", "*", "*"))):
        s = os.path.join(d, "summary.json")
        if not os.path.exists(s):
            missing.append(os.path.relpath(d, study))
            continue
        kappa = float(os.path.basename(d).split("=")[1])  # the run directory names the value
        runs.setdefault(kappa, []).append((d, json.load(open(s))))
    return runs, missing


def seed_table(runs, measures):
    """The markdown table of a study: per soft fraction (rows) the mean ± standard error over the seeds
    of each (name, summary key) of MEASURES; its lines (header first) and {(kappa, name): (mean, se)}."""
    lines = ["| kappa (seeds) | " + " | ".join(m for m, _ in measures) + " |", "|---|" + "---|" * len(measures)]
    table = {}
    for k in sorted(runs):
        cells = []
        for name, key in measures:
            m, se, _ = mean_se([s.get(key) for _, s in runs[k]])
            table[(k, name)] = (m, se)
            cells.append(f"{m:.4f} ± {se:.4f}" if math.isfinite(se) else f"{m:.4f}")
        lines.append(f"| {k:g} ({len(runs[k])}) | " + " | ".join(cells) + " |")
    return lines, table
