#!/usr/bin/env python3
"""Do packings converge with the soft bodies' resolution? (issue 13, item 4)

Jammed states of N = 1000 packings at kappa = 0.4, mu in {0.1, 10}, seeds 1..3, with the soft bodies
at several discretisations (Soft bodies: Element degree, Refinements, Boundary refinements), all else
prm/isotropic_compression.prm. Per scene and measure (phi, z, eta, O mean and sd, n, alpha, m, S):
mean [min, max] over the seeds for each resolution, and whether each mean lies within the seed range
of the finest resolution present. Also steps, wall time and ms per step. Writes
bench/results/packing_convergence.csv (one row per run) and .md (the table doc/validation.md shows;
packing_convergence_kappaK.md for another --kappa).

Today's 89-node bodies (q2_r1_b0) under the default protocol are the runs protocol_seed_spread.py
made as "0.4": where this script has no run of its own for them, it reads those.

Resumable: a run with a summary.json and an analysis.json is not run again; a killed run resumes
from its checkpoint. Runs RUNS at a time, one thread each.
Usage: bench/packing_convergence.py [--runs 2] [--seeds 3] [--mus 0.1,10] [--kappa 0.4] [--only q2_r0_b2,...]
                                   [--softpack EXE] [--report]
"""
import argparse, os, sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seed_runs  # noqa: E402

root = seed_runs.ROOT
ap = argparse.ArgumentParser()
ap.add_argument("--runs", type=int, default=2)
ap.add_argument("--seeds", type=int, default=3)
ap.add_argument("--mus", default="0.1,10")
ap.add_argument("--kappa", type=float, default=0.4)
ap.add_argument("--only", default=None, help="comma-separated resolutions to run")
ap.add_argument("--report", action="store_true", help="run nothing: the table of the runs there are")
ap.add_argument("--softpack", default=os.path.join(root, "build", "softpack"))
args = ap.parse_args()

# name: (degree, refinements, boundary refinements[, contact integration]); coarsest first, finest
# last. q2_r0_b2_faces is the default body with Soft bodies/Contact integration = faces (issue 13
# item 2: the node law's soft-disc force is 23 % weak); it is not a finer resolution, so it is
# listed before the finer ones and compared against the finest like the others.
# q2_r0_b2_faces_sd: the same with the build before soft-soft contacts went along the faces too
# (soft-wall and soft-disc along the faces, soft-soft node against segment; 2026-12-21, frozen
# binary of 1a12428): its rows are reported, never rerun (today's build would give faces).
resolutions = {"q2_r1_b0": (2, 1, 0), "q2_r0_b2": (2, 0, 2), "q2_r0_b2_faces_sd": (2, 0, 2, "faces"),
               "q2_r0_b2_faces": (2, 0, 2, "faces"), "q2_r1_b1": (2, 1, 1), "q2_r1_b2": (2, 1, 2)}
report_only = {"q2_r0_b2_faces_sd"}
n = 1000
scenes = [(args.kappa, float(m)) for m in args.mus.split(",")]
work = os.path.join(root, "bench", "results", "tmp", "packing_convergence")
legacy = os.path.join(root, "bench", "results", "tmp", "protocol_seed_spread")
csv_path = os.path.join(root, "bench", "results", "packing_convergence.csv")
key_cols = ["resolution", "kappa", "mu", "seed"]
measures = [("phi", "summary", "phi"), ("z", "summary", "z"), ("eta", "summary", "eta"),
            ("O_mean", "summary", "mean_sphericity"), ("O_sd", "summary", "std_sphericity"),
            ("n", "analysis", "mean_cell_order"), ("alpha", "analysis", "gamma_alpha"),
            ("m", "analysis", "weibull_m"), ("S", "analysis", "coaxiality_S")]


def run_dir(res, kappa, mu, seed):
    return os.path.join(work, f"N{n}_kappa{kappa}_mu{mu}_seed{seed}_{res}")


def existing_dir(res, kappa, mu, seed):
    d = run_dir(res, kappa, mu, seed)
    if not seed_runs.finished(d) and res == "q2_r1_b0":
        old = os.path.join(legacy, f"N{n}_kappa{kappa}_mu{mu}_seed{seed}_0.4")
        if seed_runs.finished(old):
            return old
    return d


def run(job):
    res, kappa, mu, seed = job
    if seed_runs.finished(existing_dir(*job)):
        return job, 0.0
    degree, refinements, cuts, *integration = resolutions[res]
    prm = (f"include {root}/prm/isotropic_compression.prm\nset Output directory = {{OUTPUT}}\n"
           f"set Number of threads = 1\nsubsection Particles\n  set Number of particles = {n}\n"
           f"  set Soft fraction = {kappa}\n  set Seed = {seed}\nend\nsubsection Contact\n"
           f"  set Friction coefficient = {mu}\nend\nsubsection Soft bodies\n"
           f"  set Element degree = {degree}\n  set Refinements = {refinements}\n"
           f"  set Boundary refinements = {cuts}\n"
           + (f"  set Contact integration = {integration[0]}\n" if integration else "") + "end\n"
           f"subsection Output\n  set Progress interval = 60\nend\n")
    return job, seed_runs.run_softpack(args.softpack, run_dir(*job), prm)


jobs = [(r, k, m, s) for s in range(1, args.seeds + 1) for r in resolutions for (k, m) in scenes
        if (args.only is None or r in args.only.split(",")) and r not in report_only and not args.report]
with ThreadPoolExecutor(args.runs) as ex:
    for (r, k, m, s), sec in ex.map(run, jobs):
        print(f"{r} kappa {k} mu {m} seed {s}: {sec:.0f} s", flush=True)

fresh = []
for r in resolutions:
    for (k, m) in scenes:
        for s in range(1, args.seeds + 1):
            got = seed_runs.measured(existing_dir(r, k, m, s), measures)
            if got is None:
                continue
            summ, values = got
            fresh.append({"resolution": r, "nodes": summ["soft_nodes_per_body"], "kappa": k, "mu": m, "seed": s,
                          "jammed": summ["jammed"], "steps": summ["steps"], "wall_seconds": summ["wall_seconds"],
                          "ms_per_step": 1e3 * summ["wall_seconds"] / summ["steps"], **values})
# Runs whose directories are gone (a new checkout) keep their committed rows.
rows = seed_runs.merge_rows(fresh, csv_path, key_cols)
cols = ["resolution", "nodes", "kappa", "mu", "seed", "jammed", "steps", "wall_seconds", "ms_per_step"] + \
       [x[0] for x in measures]
seed_runs.write_csv(csv_path, cols, rows)

present = [r for r in resolutions if any(x["resolution"] == r for x in rows)]
lines = [f"N = {n}, kappa = {args.kappa}; each cell: mean [min, max] over the seeds there are (their number in "
         f"brackets after the resolution), then whether that mean lies within the seed range of the finest "
         f"resolution with runs in that scene (yes/**no**). Machine: {seed_runs.machine(args.runs)}, "
         f"beside other work (wall times are indicative).", ""]
for (k, m) in scenes:
    group = {r: [x for x in rows if x["resolution"] == r and x["kappa"] == k and x["mu"] == m] for r in present}
    here = [r for r in present if group[r]]
    if not here:
        continue
    finest = [r for r in here if "_faces" not in r][-1:] or here[-1:]
    finest = finest[0]
    lines += [f"mu = {m}:", "",
              "| measure | " + " | ".join(f"{r} ({int(group[r][0]['nodes'])} nodes, {len(group[r])})" for r in here)
              + " |", "|---|" + "---|" * len(here)]
    for name in ["steps", "wall_seconds", "ms_per_step"] + [x[0] for x in measures]:
        v0 = [x[name] for x in group[finest]]
        lo, hi = min(v0), max(v0)
        cells = []
        for r in here:
            v = [x[name] for x in group[r]]
            if name == "ms_per_step":
                cells.append(f"{sum(v) / len(v):.2f}")
                continue
            mean, cell = seed_runs.spread(v, name)
            if r != finest and name not in ("steps", "wall_seconds"):
                cell += " yes" if lo <= mean <= hi else " **no**"
            cells.append(cell)
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines.append("")
# One table per kappa: kappa = 0.4 (the scene) keeps the plain name.
md_name = "packing_convergence.md" if args.kappa == 0.4 else f"packing_convergence_kappa{args.kappa:g}.md"
with open(os.path.join(root, "bench", "results", md_name), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
