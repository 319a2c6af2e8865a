#!/usr/bin/env python3
"""Periodic hard-disc packings, softpack against LAMMPS, within the scatter of realisations (issue 15 item 4).

N hard discs (--n, default 1000) in a periodic cell (no walls, SPEC §9), compressed from a gas at phi = 0.35 to the
jammed state at sigma0 = 1 MPa (SPEC §2), friction MU, seeds 1..SEEDS (default 6) on each side:
  softpack  prm/periodic_hard_discs.prm (kn = 1e10, kt/kn = 0.9), one thread, no cell analysis,
            Time integration/Safety factor = 0.2 (LAMMPS' dtfac: the same time step, README item 6);
            its own gas (source/scene/packing_generator.cc);
  lammps    bench/lammps/compress.in -var periodic 1 (the servo and the jamming test on the contacts'
            pair-virial stress), gas from bench/lammps/gen_gas.py --periodic (the same kind of gas as
            softpack's: centres anywhere, minimum-image overlap test; other random numbers), phi, z, eta
            by bench/lammps/packing_from_dump.py.
Per mu, code and measure: mean ± standard error over the seeds (their number), the standard deviation of
one realisation, and softpack - LAMMPS ± its standard error (Welch) with t = diff/se.

--walled-gas DIR also tabulates LAMMPS runs already made elsewhere from gen_gas.py's walled gas
(centres a radius from the faces; DIR/out_p_mu{MU}_s{SEED}/packing.json, read only) as `lammps-wgas`.

Writes bench/results/periodic_lammps_compare.{csv,md} (with --n other than 1000: ..._N<n>.{csv,md}). Resumable: finished runs are skipped; a run whose
directory is gone keeps its committed row. Usage:
  bench/periodic_lammps_compare.py [--n 1000] [--mus 0.01,0.1,0.5,10] [--seeds 6] [--runs 2] [--report]
      [--softpack build/softpack] [--lmp /usr/bin/lmp] [--walled-gas /tmp/lmp_p]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seed_runs  # noqa: E402

root = seed_runs.ROOT
L = os.path.join(root, "bench", "lammps")
ap = argparse.ArgumentParser()
ap.add_argument("--n", type=int, default=1000, help="discs per packing (N = 1000 keeps the original file names)")
ap.add_argument("--mus", default="0.01,0.1,0.5,10")
ap.add_argument("--seeds", type=int, default=6)
ap.add_argument("--runs", type=int, default=2)
ap.add_argument("--report", action="store_true", help="run nothing: the table of the runs there are")
ap.add_argument("--softpack", default=os.path.join(root, "build", "softpack"))
ap.add_argument("--lmp", default="/usr/bin/lmp")
ap.add_argument("--nice", type=int, default=5)
ap.add_argument("--walled-gas", default="", help="directory of walled-gas LAMMPS runs to tabulate (read only)")
args = ap.parse_args()

work = os.path.join(root, "bench", "results", "tmp", "periodic_lammps")
suffix = "" if args.n == 1000 else f"_N{args.n}"
csv_path = os.path.join(root, "bench", "results", f"periodic_lammps_compare{suffix}.csv")
key_cols = ["code", "mu", "seed"]
measures = ["phi", "z", "eta"]
mus = [float(m) for m in args.mus.split(",")]
seeds = range(1, args.seeds + 1)


def sp_dir(mu, seed):
    return os.path.join(work, f"softpack_N{args.n}_mu{mu:g}_seed{seed}")


def lmp_dir(mu, seed):
    return os.path.join(work, f"lammps_N{args.n}_mu{mu:g}_seed{seed}")


def gas_data(seed):
    return os.path.join(work, f"gas_periodic{suffix}_seed{seed}.data")


def sp_finished(d):
    return os.path.exists(os.path.join(d, "summary.json"))


def lmp_finished(d):
    p = os.path.join(d, "packing.json")
    return os.path.exists(p) and os.path.getsize(p) > 0


def make_gas(seed):
    data = gas_data(seed)
    if os.path.exists(data):
        return
    g = os.path.join(work, f"gas_periodic{suffix}_seed{seed}")
    subprocess.run([sys.executable, os.path.join(L, "gen_gas.py"), g, "--n", str(args.n), "--seed", str(seed),
                    "--periodic"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([sys.executable, os.path.join(L, "csv_to_data.py"), os.path.join(g, "particles.csv"),
                    os.path.join(g, "summary.json"), data], check=True, stdout=subprocess.DEVNULL)


def run(job):
    code, mu, seed = job
    t0 = time.time()
    if code == "softpack":
        d = sp_dir(mu, seed)
        if sp_finished(d):
            return job, 0.0
        prm = (f"include {root}/prm/periodic_hard_discs.prm\nset Output directory = {{OUTPUT}}\n"
               f"set Number of threads = 1\nsubsection Particles\n  set Seed = {seed}\n"
               f"  set Number of particles = {args.n}\nend\n"
               f"subsection Contact\n  set Friction coefficient = {mu:g}\nend\n"
               f"subsection Time integration\n  set Safety factor = 0.2\nend\n"
               f"subsection Analysis\n  set Cell analysis = false\nend\n")
        os.makedirs(d, exist_ok=True)
        with open(d + ".prm", "w") as f:
            f.write(prm.replace("{OUTPUT}", d))
        with open(d + ".log", "a") as log:
            subprocess.run(["nice", "-n", str(args.nice), args.softpack, "run", d + ".prm"], stdout=log,
                           stderr=subprocess.STDOUT, check=False)
    else:
        d = lmp_dir(mu, seed)
        if lmp_finished(d):
            return job, 0.0
        os.makedirs(d, exist_ok=True)
        subprocess.run(["nice", "-n", str(args.nice), args.lmp, "-in", os.path.join(L, "compress.in"),
                        "-var", "lmpdir", L, "-var", "data", gas_data(seed), "-var", "periodic", "1",
                        "-var", "mu", f"{mu:g}", "-var", "out", d, "-log", os.path.join(d, "log"),
                        "-screen", "none"], check=False)
        if os.path.exists(os.path.join(d, "contacts.dump")):
            out = subprocess.run([sys.executable, os.path.join(L, "packing_from_dump.py"), d],
                                 capture_output=True, text=True).stdout
            with open(os.path.join(d, "packing.json"), "w") as f:
                f.write(out)
    return job, time.time() - t0


def lmp_row(d, code, mu, seed):
    pk = json.loads(open(os.path.join(d, "packing.json")).read())
    res = re.search(r"^COMPRESS-RESULT (.*)$", open(os.path.join(d, "log")).read(), re.M)
    kv = dict(x.split("=", 1) for x in res.group(1).split()) if res else {}
    return {"code": code, "mu": mu, "seed": seed, "jammed": kv.get("jammed") == "1",
            "steps": int(kv.get("steps", -1)), **{k: pk[k] for k in measures}}


if not args.report:
    os.makedirs(work, exist_ok=True)
    for s in seeds:
        make_gas(s)
    # softpack's runs are the short ones: first, then LAMMPS seed by seed
    jobs = [("softpack", m, s) for s in seeds for m in mus] + [("lammps", m, s) for s in seeds for m in mus]
    with ThreadPoolExecutor(args.runs) as ex:
        for (c, m, s), sec in ex.map(run, jobs):
            print(f"{c:8s} mu {m:g} seed {s}: {sec:.0f} s", flush=True)

fresh = []
for m in mus:
    for s in seeds:
        d = sp_dir(m, s)
        if sp_finished(d):
            summ = json.load(open(os.path.join(d, "summary.json")))
            fresh.append({"code": "softpack", "mu": m, "seed": s, "jammed": summ["jammed"], "steps": summ["steps"],
                          **{k: summ[k] for k in measures}})
        d = lmp_dir(m, s)
        if lmp_finished(d):
            fresh.append(lmp_row(d, "lammps", m, s))
        if args.walled_gas:
            d = os.path.join(args.walled_gas, "out_p_mu0.01" if (m, s) == (0.01, 1) else f"out_p_mu{m:g}_s{s}")
            if lmp_finished(d):
                fresh.append(lmp_row(d, "lammps-wgas", m, s))
seed_runs.TEXT_COLUMNS = seed_runs.TEXT_COLUMNS + ("code",)
rows = seed_runs.merge_rows(fresh, csv_path, key_cols)
rows.sort(key=lambda r: (r["code"], float(r["mu"]), int(r["seed"])))
seed_runs.write_csv(csv_path, ["code", "mu", "seed", "jammed", "steps"] + measures, rows)


codes = ["softpack", "lammps", "lammps-wgas"]
lines = [f"N = {args.n} hard discs in a periodic cell, jammed at sigma0 = 1 MPa, one thread per run. Per mu, measure "
         f"and code: seeds (jammed runs only), mean ± standard error over them, the standard deviation of one "
         f"realisation (sd), and softpack − LAMMPS ± its standard error with t = diff/se (Welch). "
         f"`lammps`: gen_gas.py --periodic gas; `lammps-wgas`: gen_gas.py's walled gas (centres a radius from "
         f"the faces), tabulated for comparison. Not jammed: "
         f"{sum(1 for r in rows if str(r['jammed']) != 'True') or 'none'}. "
         f"Machine: {seed_runs.machine(args.runs)}, shared with other jobs.", "",
         "| mu | measure | code | seeds | mean ± s.e. | sd | softpack − this ± s.e. | t |",
         "|---|---|---|---|---|---|---|---|"]
tsq = {}
for m in sorted({float(r["mu"]) for r in rows}):
    for name in measures + ["steps"]:
        fmt = "{:.0f}" if name == "steps" else "{:.4f}"

        def vals(c):
            return [float(r[name]) for r in rows if r["code"] == c and float(r["mu"]) == m
                    and str(r["jammed"]) == "True"]
        base = vals("softpack")
        for c in codes:
            v = vals(c)
            if not v:
                continue
            n, mean, sd, se = seed_runs.stats(v)
            diff = " | "
            if c != "softpack" and n > 1 and len(base) > 1:
                _, bm, _, bse = seed_runs.stats(base)
                dse = math.hypot(se, bse)
                sfmt = fmt.replace("{:", "{:+")
                t = (bm - mean) / dse if dse > 0 else float("nan")
                tsq.setdefault((c, name), []).append(t)
                diff = f"{sfmt.format(bm - mean)} ± {fmt.format(dse)} | {t:+.1f}"
            cell = (f"{fmt.format(mean)} ± {fmt.format(se)} | {fmt.format(sd)}" if n > 1
                    else f"{fmt.format(mean)} | —")
            lines.append(f"| {m:g} | {name} | {c} | {n} | {cell} | {diff} |")
# all mu at once: chi^2 = sum of t^2 over the mu values (as many degrees of freedom; Welch's t with few
# seeds has heavier tails than a normal variable, so this is a rough guide, not a test)
lines += ["", "All μ at once, softpack against each: χ² = Σ t² over the μ values (k of them; the 5 % point of "
          "χ²(4) is 9.5; with few seeds Welch's t has heavier tails, so a rough guide).", "",
          "| code | measure | k | χ² |", "|---|---|---|---|"]
for (c, name), ts in tsq.items():
    lines.append(f"| {c} | {name} | {len(ts)} | {sum(t * t for t in ts):.1f} |")
with open(os.path.join(root, "bench", "results", f"periodic_lammps_compare{suffix}.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
