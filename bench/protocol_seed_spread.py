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
import argparse, json, os, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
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
measures = [("phi", "summary", "phi"), ("z", "summary", "z"), ("eta", "summary", "eta"),
            ("n", "analysis", "mean_cell_order"), ("alpha", "analysis", "gamma_alpha"),
            ("m", "analysis", "weibull_m"), ("S", "analysis", "coaxiality_S")]


def run_dir(proto, kappa, mu, seed):
    return os.path.join(work, f"N{args.n}_kappa{kappa}_mu{mu}_seed{seed}_{proto}")


def run(job):
    proto, kappa, mu, seed = job
    d = run_dir(proto, kappa, mu, seed)
    if os.path.exists(os.path.join(d, "summary.json")) and os.path.exists(os.path.join(d, "analysis.json")):
        return job, 0.0
    os.makedirs(d, exist_ok=True)
    prm = d + ".prm"
    with open(prm, "w") as f:
        f.write(f"include {root}/prm/isotropic_compression.prm\nset Output directory = {d}\n"
                f"set Number of threads = 1\nsubsection Particles\n  set Number of particles = {args.n}\n"
                f"  set Soft fraction = {kappa}\n  set Seed = {seed}\nend\nsubsection Contact\n"
                f"  set Friction coefficient = {mu}\nend\nsubsection Compression\n{protocols[proto]}end\n"
                f"subsection Output\n  set Progress interval = 60\nend\n")
    t0 = time.time()
    with open(d + ".log", "a") as log:
        subprocess.run([args.softpack, "run", prm], stdout=log, stderr=subprocess.STDOUT, check=False)
    return job, time.time() - t0


jobs = [(p, k, m, s) for p in protocols for (k, m) in scenes for s in range(1, args.seeds + 1)
        if (args.only is None or p in args.only.split(",")) and args.kappa in (None, k) and not args.report]
# The slow ones (old protocol, soft) first, so the two slots stay busy to the end.
jobs.sort(key=lambda j: (j[0] != "0.4", -j[1], -j[2]))
with ThreadPoolExecutor(args.runs) as ex:
    for (p, k, m, s), sec in ex.map(run, jobs):
        print(f"{p:4s} kappa {k} mu {m} seed {s}: {sec:.0f} s", flush=True)

rows = []
for p in protocols:
    for (k, m) in scenes:
        for s in range(1, args.seeds + 1):
            d = run_dir(p, k, m, s)
            try:
                summ = json.load(open(os.path.join(d, "summary.json")))
                ana = json.load(open(os.path.join(d, "analysis.json")))
            except (OSError, ValueError):
                continue
            src = {"summary": summ, "analysis": ana}
            row = {"protocol": p, "kappa": k, "mu": m, "seed": s, "jammed": summ["jammed"],
                   "steps": summ["steps"], "wall_seconds": summ["wall_seconds"]}
            for name, where, key in measures:
                row[name] = src[where][key]
            rows.append(row)

os.makedirs(os.path.join(root, "bench", "results"), exist_ok=True)
cols = ["protocol", "kappa", "mu", "seed", "jammed", "steps", "wall_seconds"] + [m[0] for m in measures]
with open(os.path.join(root, "bench", "results", "protocol_seed_spread.csv"), "w") as f:
    f.write(",".join(cols) + "\n")
    for r in rows:
        f.write(",".join(str(r[c]) for c in cols) + "\n")

machine = subprocess.run("grep -m1 'model name' /proc/cpuinfo | cut -d: -f2", shell=True,
                         capture_output=True, text=True).stdout.strip() + f", {os.cpu_count()} cores"
present = [p for p in protocols if any(r["protocol"] == p for r in rows)]
others = [p for p in present if p != "0.4"]
lines = [f"N = {args.n}, seeds 1..{args.seeds}; each cell: mean [min, max] over the seeds, then whether "
         f"that mean lies within softpack 0.4's seed range (yes/**no**). Protocols: 0.4 = softpack 0.4 "
         f"(Loose strain rate = 0, Relaxation = dynamics); loose = the loose stage alone; fire = FIRE alone; "
         f"new = both (today's defaults). Machine: {machine}, {args.runs} runs at a time, one thread each.", "",
         "| kappa | mu | measure | " + " | ".join(present) + " |", "|---|---|---|" + "---|" * len(present)]
tally = {p: [0, 0] for p in others}
for (k, m) in scenes:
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
            mean = sum(v) / len(v)
            if name in ("steps", "wall_seconds"):
                cells.append(f"{mean:.0f} [{min(v):.0f}, {max(v):.0f}]")
                continue
            cell = f"{mean:.4f} [{min(v):.4f}, {max(v):.4f}]"
            if p != "0.4":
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
