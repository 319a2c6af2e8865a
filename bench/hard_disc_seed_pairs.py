#!/usr/bin/env python3
"""Does a protocol variant move the jammed state of hard discs, beyond the scatter of realisations?

N = 1000 hard discs (prm/hard_discs.prm, one thread, no cell analysis), seeds 1..SEEDS, friction
MU, under protocol variants that differ in one entry from the default:
  default   today's protocol (the contact-free stage skipped, damped relaxation)
  noskip    Compression/Skip contact-free stage = false (the gas stepped from its first step)
  fire      Compression/Relaxation = FIRE
Per variant: mean, standard deviation and standard error over seeds of phi, z, eta and steps, and
against the default the difference of the means with its standard error and t = diff/se (Welch).
A change of the trajectory at round-off (what the skip does) gives another realisation of the
same ensemble, so only a |t| well above 2 over many seeds says the variant changes the physics;
three seeds' min-max ranges (bench/protocol_seed_spread.py) cannot say it.

Writes bench/results/hard_disc_seed_pairs.{csv,md}. Resumable; a run whose directory is gone keeps
its committed row. Usage:
  bench/hard_disc_seed_pairs.py [--mus 10,0.01] [--seeds 12] [--variants default,noskip,fire] [--runs 2] [--report]
"""
import argparse
import json
import math
import os
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seed_runs  # noqa: E402

root = seed_runs.ROOT
ap = argparse.ArgumentParser()
ap.add_argument("--mus", default="10,0.01")
ap.add_argument("--seeds", type=int, default=12)
ap.add_argument("--variants", default="default,noskip,fire")
ap.add_argument("--runs", type=int, default=2)
ap.add_argument("--report", action="store_true", help="run nothing: the table of the runs there are")
ap.add_argument("--softpack", default=os.path.join(root, "build", "softpack"))
args = ap.parse_args()

variants = {"default": "", "noskip": "  set Skip contact-free stage = false\n", "fire": "  set Relaxation = FIRE\n"}
work = os.path.join(root, "bench", "results", "tmp", "hard_disc_seed_pairs")
csv_path = os.path.join(root, "bench", "results", "hard_disc_seed_pairs.csv")
key_cols = ["protocol", "mu", "seed"]
measures = ["phi", "z", "eta", "steps"]
mus = [float(m) for m in args.mus.split(",")]
chosen = args.variants.split(",")


def run_dir(variant, mu, seed):
    return os.path.join(work, f"N1000_mu{mu}_seed{seed}_{variant}")


def finished(d):
    return os.path.exists(os.path.join(d, "summary.json"))


def run(job):
    variant, mu, seed = job
    d = run_dir(*job)
    if finished(d):
        return job, 0.0
    prm = (f"include {root}/prm/hard_discs.prm\nset Output directory = {{OUTPUT}}\nset Number of threads = 1\n"
           f"subsection Particles\n  set Seed = {seed}\nend\nsubsection Contact\n  set Friction coefficient = {mu}\n"
           f"end\nsubsection Compression\n{variants[variant]}end\nsubsection Analysis\n  set Cell analysis = false\nend\n")
    return job, seed_runs.run_softpack(args.softpack, d, prm)


jobs = [(v, m, s) for m in mus for s in range(1, args.seeds + 1) for v in chosen if not args.report]
with ThreadPoolExecutor(args.runs) as ex:
    for (v, m, s), sec in ex.map(run, jobs):
        print(f"{v:8s} mu {m} seed {s}: {sec:.0f} s", flush=True)

fresh = []
for v in variants:
    for m in mus:
        for s in range(1, args.seeds + 1):
            d = run_dir(v, m, s)
            if not finished(d):
                continue
            summ = json.load(open(os.path.join(d, "summary.json")))
            fresh.append({"protocol": v, "mu": m, "seed": s, "jammed": summ["jammed"],
                          **{k: summ[k] for k in measures}})
rows = seed_runs.merge_rows(fresh, csv_path, key_cols)
seed_runs.write_csv(csv_path, ["protocol", "mu", "seed", "jammed"] + measures, rows)


lines = [f"N = 1000 hard discs, one thread per run; per variant and measure: mean ± standard error over the seeds "
         f"(their number), the standard deviation of one realisation, and against `default` the difference of "
         f"the means ± its standard error and t (Welch). Machine: {seed_runs.machine(args.runs)}.", "",
         "| mu | measure | variant | seeds | mean ± s.e. | sd | diff ± s.e. | t |", "|---|---|---|---|---|---|---|---|"]
for m in sorted({r["mu"] for r in rows}, reverse=True):
    for name in measures:
        base = [r[name] for r in rows if r["protocol"] == "default" and r["mu"] == m]
        for v in variants:
            vals = [r[name] for r in rows if r["protocol"] == v and r["mu"] == m]
            if len(vals) < 2:
                continue
            n, mean, sd, se = seed_runs.stats(vals)
            fmt = "{:.0f}" if name == "steps" else "{:.4f}"
            diff = ""
            if v != "default" and len(base) > 1:
                _, bm, _, bse = seed_runs.stats(base)
                dse = math.hypot(se, bse)
                diff = f"{fmt.format(mean - bm)} ± {fmt.format(dse)} | {(mean - bm) / dse:+.1f}"
            else:
                diff = " | "
            lines.append(f"| {m:g} | {name} | {v} | {n} | {fmt.format(mean)} ± {fmt.format(se)} | {fmt.format(sd)} | {diff} |")
with open(os.path.join(root, "bench", "results", "hard_disc_seed_pairs.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
