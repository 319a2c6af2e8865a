#!/usr/bin/env python3
"""Does a protocol change move the jammed state? (issue 12, item 2)

Runs the jammed states of N = 1000 packings for kappa in {0, 0.4}, mu in {0.1, 10}, seeds 1..3,
under four protocols: "0.4" (softpack 0.4's, still the default: Loose strain rate = 0, Relaxation =
dynamics), "loose" (the loose stage at 50/s alone), "fire" (FIRE once sigma0 is held, alone) and
"new" (both). Then, per scene and measure (phi, z, eta, n, alpha, m, S), the mean and the seed
spread (min..max) of each protocol, and whether each mean lies within softpack 0.4's seed spread. Writes bench/results/protocol_seed_spread.csv
(one row per run) and .md (the table doc/validation.md shows).

Resumable: a run with a summary.json is not run again. Runs RUNS at a time, one thread each.
Usage: bench/protocol_seed_spread.py [--runs 2] [--n 1000] [--seeds 3] [--only 0.4,loose,fire,new] [--kappa K] [--report]
"""
import argparse, os, sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seed_runs  # noqa: E402

root = seed_runs.ROOT
ap = argparse.ArgumentParser()
ap.add_argument("--runs", type=int, default=2)
ap.add_argument("--n", type=int, default=1000)
ap.add_argument("--seeds", type=int, default=3)
ap.add_argument("--only", default=None, help="comma-separated protocols to run (0.4, new, loose, fire)")
ap.add_argument("--kappa", type=float, default=None, help="run only this soft fraction")
ap.add_argument("--report", action="store_true", help="run nothing: the table of the runs there are")
ap.add_argument("--mus", default="0.1,10", help="friction coefficients (comma-separated)")
ap.add_argument("--softpack", default=os.path.join(root, "build", "softpack"))
args = ap.parse_args()

protocols = {"0.4": "  set Loose strain rate = 0\n  set Relaxation = dynamics\n",
             "new": "  set Loose strain rate = 50\n  set Relaxation = FIRE\n",
             # each change alone
             "loose": "  set Loose strain rate = 50\n  set Relaxation = dynamics\n",
             "fire": "  set Loose strain rate = 0\n  set Relaxation = FIRE\n"}
scenes = [(k, float(m)) for k in (0.0, 0.4) for m in args.mus.split(",")]
work = os.path.join(root, "bench", "results", "tmp", "protocol_seed_spread")
csv_path = os.path.join(root, "bench", "results", "protocol_seed_spread.csv")
key_cols = ["protocol", "kappa", "mu", "seed"]
measures = [("phi", "summary", "phi"), ("z", "summary", "z"), ("eta", "summary", "eta"),
            ("n", "analysis", "mean_cell_order"), ("alpha", "analysis", "gamma_alpha"),
            ("m", "analysis", "weibull_m"), ("S", "analysis", "coaxiality_S")]


def run_dir(proto, kappa, mu, seed):
    return os.path.join(work, f"N{args.n}_kappa{kappa}_mu{mu}_seed{seed}_{proto}")


def run(job):
    proto, kappa, mu, seed = job
    prm = (f"include {root}/prm/isotropic_compression.prm\nset Output directory = {{OUTPUT}}\n"
           f"set Number of threads = 1\nsubsection Particles\n  set Number of particles = {args.n}\n"
           f"  set Soft fraction = {kappa}\n  set Seed = {seed}\nend\nsubsection Contact\n"
           f"  set Friction coefficient = {mu}\nend\nsubsection Compression\n{protocols[proto]}end\n"
           f"subsection Output\n  set Progress interval = 60\nend\n")
    return job, seed_runs.run_softpack(args.softpack, run_dir(*job), prm)


jobs = [(p, k, m, s) for p in protocols for (k, m) in scenes for s in range(1, args.seeds + 1)
        if (args.only is None or p in args.only.split(",")) and args.kappa in (None, k) and not args.report]
# The slow ones (old protocol, soft) first, so the two slots stay busy to the end.
jobs.sort(key=lambda j: (j[0] != "0.4", -j[1], -j[2]))
with ThreadPoolExecutor(args.runs) as ex:
    for (p, k, m, s), sec in ex.map(run, jobs):
        print(f"{p:4s} kappa {k} mu {m} seed {s}: {sec:.0f} s", flush=True)

fresh = []
for p in protocols:
    for (k, m) in scenes:
        for s in range(1, args.seeds + 1):
            got = seed_runs.measured(run_dir(p, k, m, s), measures)
            if got is None:
                continue
            summ, values = got
            fresh.append({"protocol": p, "kappa": k, "mu": m, "seed": s, "jammed": summ["jammed"],
                          "steps": summ["steps"], "wall_seconds": summ["wall_seconds"], **values})
# Runs whose directories are gone (a new checkout) keep their committed rows.
rows = seed_runs.merge_rows(fresh, csv_path, key_cols)
cols = ["protocol", "kappa", "mu", "seed", "jammed", "steps", "wall_seconds"] + [m[0] for m in measures]
seed_runs.write_csv(csv_path, cols, rows)

present = [p for p in protocols if any(r["protocol"] == p for r in rows)]
others = [p for p in present if p != "0.4"]
lines = [f"N = {args.n}, seeds 1..{args.seeds}; each cell: mean [min, max] over the seeds, then whether "
         f"that mean lies within softpack 0.4's seed range (yes/**no**). Protocols: 0.4 = softpack 0.4 "
         f"(Loose strain rate = 0, Relaxation = dynamics); loose = the loose stage alone; fire = FIRE alone; "
         f"new = both (today's defaults). Machine: {seed_runs.machine(args.runs)}.", "",
         "| kappa | mu | measure | " + " | ".join(present) + " |", "|---|---|---|" + "---|" * len(present)]
tally = {p: [0, 0] for p in others}
# Every scene with runs (also those of an earlier call with other --mus), in order.
for (k, m) in sorted(set(scenes) | {(r["kappa"], r["mu"]) for r in rows}):
    group = {p: [r for r in rows if r["protocol"] == p and r["kappa"] == k and r["mu"] == m] for p in present}
    if not group.get("0.4"):
        continue
    for name in ["steps", "wall_seconds"] + [x[0] for x in measures]:
        cells = []
        v0 = [r[name] for r in group["0.4"]]
        lo, hi = min(v0), max(v0)
        for p in present:
            v = [r[name] for r in group[p]]
            if not v:
                cells.append("")
                continue
            mean, cell = seed_runs.spread(v, name)
            if p != "0.4" and name not in ("steps", "wall_seconds"):
                inside = lo <= mean <= hi
                tally[p][0] += inside
                tally[p][1] += 1
                cell += " yes" if inside else " **no**"
            cells.append(cell)
        lines.append(f"| {k} | {m} | {name} | " + " | ".join(cells) + " |")
lines += [""] + [f"{p}: {a} of {b} means within softpack 0.4's seed range." for p, (a, b) in tally.items()]
with open(os.path.join(root, "bench", "results", "protocol_seed_spread.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
