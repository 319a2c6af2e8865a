#!/usr/bin/env python3
"""Simple shear of hard discs, softpack against LAMMPS' sheared cell (issue 15 item 4).

N = 1000 hard discs, mu_p = 0.4 (the mu(I) validation's friction, doc/validation.md), restitution 0.5,
kn = 1e10 (kn/sigma0 = 1e4), kt/kn = 0.9, no mass-proportional damping, time step = 0.3 x critical
(softpack's default Safety factor, both sides), compressed in a periodic cell to jamming at
sigma0 = 1 MPa and then sheared at the inertial number I under sigma_n = sigma0; seeds 1..SEEDS per side:
  softpack  prm/simple_shear.prm with the mu(I) runs' settings (Contact/Friction coefficient = 0.4,
            Damping/Mass-proportional damping = 0, Shear/Inertial number = I, Particles/Seed, no
            snapshots, no checkpoints), shear strain 1: the mu(I) runs themselves where they are
            (--softpack-runs DIR: DIR/muI_{I}[_s{seed}]/summary.json, read only), else run here; and
            (--gamma2) the same at shear strain 2, run here;
  lammps    bench/lammps/shear.in (compress.in's periodic compression, then fix deform xy + y
            variable, remap v, lab-frame velocities, the height servo at the faces), shear strain 2,
            its gas from gen_gas.py --periodic; the steady means by bench/lammps/shear_steady.py over
            the second half [1, 2] and over softpack's window [0.5, 1] of the same run.
Per I, window, measure and code: mean ± standard error over the seeds, the mean within-run s.e., and
softpack - LAMMPS ± its Welch standard error with t = diff/se.

Writes bench/results/shear_lammps_compare.{csv,md}. Resumable: finished runs are skipped; a run whose
directory is gone keeps its committed row. Usage:
  bench/shear_lammps_compare.py [--inertial 0.01,0.1] [--seeds 3] [--runs 2] [--report] [--gamma2]
      [--softpack /work/frozen4/softpack.sh] [--softpack-runs /tmp/sh/runs] [--lmp /usr/bin/lmp]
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
ap.add_argument("--inertial", default="0.01")
ap.add_argument("--seeds", type=int, default=3)
ap.add_argument("--runs", type=int, default=2)
ap.add_argument("--report", action="store_true", help="run nothing: the table of the runs there are")
ap.add_argument("--gamma2", action="store_true", help="also softpack at shear strain 2 (run here)")
ap.add_argument("--softpack", default="/work/frozen4/softpack.sh")
ap.add_argument("--softpack-runs", default="/tmp/sh/runs", help="the mu(I) runs' directory (read only)")
ap.add_argument("--lmp", default="/usr/bin/lmp")
ap.add_argument("--nice", type=int, default=10)
args = ap.parse_args()

MU = 0.4
work = os.path.join(root, "bench", "results", "tmp", "shear_lammps")
csv_path = os.path.join(root, "bench", "results", "shear_lammps_compare.csv")
key_cols = ["code", "window", "I", "seed"]
measures = ["mu_eff", "phi", "sigma_n", "z"]
Is = [float(v) for v in args.inertial.split(",")]
seeds = range(1, args.seeds + 1)


def sp_dir(I, seed, gamma):
    old = os.path.join(args.softpack_runs, f"muI_{I:g}" + ("" if seed == 1 else f"_s{seed}"))
    if gamma == 1 and os.path.exists(os.path.join(old, "summary.json")):
        return old
    return os.path.join(work, f"softpack_N1000_mu{MU:g}_I{I:g}_g{gamma:g}_seed{seed}")


def lmp_dir(I, seed):
    return os.path.join(work, f"lammps_N1000_mu{MU:g}_I{I:g}_g2_seed{seed}")


def gas_data(seed):
    return os.path.join(work, f"gas_periodic_seed{seed}.data")


def sp_finished(d):
    return os.path.exists(os.path.join(d, "summary.json"))


def lmp_finished(d):
    return all(os.path.exists(os.path.join(d, f)) for f in ("shear_final.dump", "shear_contacts.dump"))


def make_gas(seed):
    data = gas_data(seed)
    if os.path.exists(data):
        return
    g = os.path.join(work, f"gas_periodic_seed{seed}")
    subprocess.run([sys.executable, os.path.join(L, "gen_gas.py"), g, "--n", "1000", "--seed", str(seed),
                    "--periodic"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([sys.executable, os.path.join(L, "csv_to_data.py"), os.path.join(g, "particles.csv"),
                    os.path.join(g, "summary.json"), data], check=True, stdout=subprocess.DEVNULL)


def run(job):
    code, I, seed, gamma = job
    t0 = time.time()
    if code == "softpack":
        d = sp_dir(I, seed, gamma)
        if sp_finished(d):
            return job, 0.0
        prm = (f"include {root}/prm/simple_shear.prm\nset Output directory = {d}\nset Number of threads = 1\n"
               f"subsection Particles\n  set Seed = {seed}\nend\n"
               f"subsection Contact\n  set Friction coefficient = {MU:g}\nend\n"
               f"subsection Damping\n  set Mass-proportional damping = 0\nend\n"
               f"subsection Shear\n  set Inertial number = {I:g}\n  set Shear strain = {gamma:g}\n"
               f"  set Snapshot strains =\nend\nsubsection Checkpoint\n  set Interval = 0\nend\n")
        os.makedirs(d, exist_ok=True)
        with open(d + ".prm", "w") as f:
            f.write(prm)
        with open(d + ".log", "a") as log:
            subprocess.run(["nice", "-n", str(args.nice), args.softpack, "run", d + ".prm"], stdout=log,
                           stderr=subprocess.STDOUT, check=False)
    else:
        d = lmp_dir(I, seed)
        if lmp_finished(d):
            return job, 0.0
        os.makedirs(d, exist_ok=True)
        subprocess.run(["nice", "-n", str(args.nice), args.lmp, "-in", os.path.join(L, "shear.in"),
                        "-var", "lmpdir", L, "-var", "data", gas_data(seed), "-var", "mu", f"{MU:g}",
                        "-var", "inertial", f"{I:g}", "-var", "gamma", "2", "-var", "out", d,
                        "-log", os.path.join(d, "log"), "-screen", "none"], check=False)
    return job, time.time() - t0


def lmp_rows(d, I, seed):
    """Two rows of a LAMMPS run: the second half [1, 2] and softpack's window [0.5, 1]."""
    out = []
    for window, w in (("1..2", None), ("0.5..1", "0.5,1")):
        cmd = [sys.executable, os.path.join(L, "shear_steady.py"), d] + (["--window", w] if w else [])
        s = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)
        jam = re.search(r"^COMPRESS-RESULT .*steps=(\d+).*phi=([0-9.]+)", open(os.path.join(d, "log")).read(), re.M)
        out.append({"code": "lammps", "window": window, "I": I, "seed": seed, "gamma_end": s["gamma_end"],
                    "jam_steps": int(jam.group(1)), "phi_jammed": float(jam.group(2)),
                    "mu_eff": s["steady_mu_eff"], "mu_eff_se": s["steady_mu_eff_se"],
                    "phi": s["steady_phi"], "phi_se": s["steady_phi_se"],
                    "sigma_n": s["steady_normal_stress_over_sigma0"],
                    "sigma_n_se": s["steady_normal_stress_over_sigma0_se"],
                    "z": s["steady_z_rf"], "z_se": s["steady_z_rf_se"],
                    "z1": s["steady_z"], "z1_se": s["steady_z_se"]})
    return out


def sp_row(d, I, seed, gamma):
    s = json.load(open(os.path.join(d, "summary.json")))
    jam = None
    with open(os.path.join(d, "shear.csv")) as f:
        next(f)
        first = next(f).split(",")
        jam = (int(first[0]), float(first[7]))
    return {"code": "softpack", "window": "1..2" if gamma == 2 else "0.5..1", "I": I, "seed": seed,
            "gamma_end": s["shear_strain_reached"], "jam_steps": jam[0], "phi_jammed": jam[1],
            "mu_eff": s["shear_steady_mu_eff"], "mu_eff_se": s["shear_steady_mu_eff_se"],
            "phi": s["shear_steady_phi"], "phi_se": s["shear_steady_phi_se"],
            "sigma_n": s["shear_steady_normal_stress_over_sigma0"],
            "sigma_n_se": s["shear_steady_normal_stress_over_sigma0_se"],
            "z": s["shear_steady_z"], "z_se": s["shear_steady_z_se"], "z1": "", "z1_se": ""}


if not args.report:
    os.makedirs(work, exist_ok=True)
    for s in seeds:
        make_gas(s)
    jobs = [("softpack", I, s, 1) for I in Is for s in seeds]
    if args.gamma2:
        jobs += [("softpack", I, s, 2) for I in Is for s in seeds]
    jobs += [("lammps", I, s, 2) for I in Is for s in seeds]
    with ThreadPoolExecutor(args.runs) as ex:
        for (c, I, s, g), sec in ex.map(run, jobs):
            print(f"{c:8s} I {I:g} gamma {g:g} seed {s}: {sec:.0f} s", flush=True)

fresh = []
for I in Is:
    for s in seeds:
        for g in (1, 2):
            d = sp_dir(I, s, g)
            if sp_finished(d):
                fresh.append(sp_row(d, I, s, g))
        d = lmp_dir(I, s)
        if lmp_finished(d):
            fresh.extend(lmp_rows(d, I, s))
seed_runs.TEXT_COLUMNS = seed_runs.TEXT_COLUMNS + ("code", "window")
rows = seed_runs.merge_rows(fresh, csv_path, key_cols)
rows.sort(key=lambda r: (float(r["I"]), r["window"], r["code"], int(r["seed"])))
cols = ["code", "window", "I", "seed", "gamma_end", "jam_steps", "phi_jammed"]
for m in measures + ["z1"]:
    cols += [m, m + "_se"]
seed_runs.write_csv(csv_path, cols, rows)

lines = [f"N = 1000 hard discs, μ_p = {MU}, e = 0.5, k_n/σ₀ = 10⁴, no mass-proportional damping, jammed at σ₀ = 1 MPa "
         f"in a periodic cell, then sheared at the inertial number I under σ_n = σ₀. Per I, window (the steady "
         f"strains: softpack's [0.5, 1] of a γ = 1 run, LAMMPS' same window of its γ = 2 run, and the second half "
         f"[1, 2] of γ = 2 runs), measure and code: seeds, mean ± standard error over them (sd/√n), the mean "
         f"within-run s.e. (batch means, ten blocks), and softpack − LAMMPS ± its Welch standard error with "
         f"t = diff/se. σ_n in units of σ₀. z̄ on both sides softpack's rattler-free z̄ (contacts with a "
         f"normal force > 0, rattlers removed repeatedly; LAMMPS: of its contact dumps every 0.02 of strain; "
         f"the CSV's z1 is shear.in's in-script single pass on overlaps). "
         f"softpack's γ = 1 runs are the μ(I) validation's own (doc/validation.md; two threads); its γ = 2 runs "
         f"repeat them bit for bit up to γ = 1 (checked on the rows of shear.csv). "
         f"Machine: {seed_runs.machine(args.runs)}, shared with other jobs.", "",
         "| I | window | measure | code | seeds | mean ± s.e. | within-run s.e. | softpack − LAMMPS ± s.e. | t |",
         "|---|---|---|---|---|---|---|---|---|"]
for I in sorted({float(r["I"]) for r in rows}):
    for window in ("0.5..1", "1..2"):
        for name in measures:
            def vals(c, key=name):
                return [float(r[key]) for r in rows if r["code"] == c and float(r["I"]) == I
                        and r["window"] == window]
            stats = {}
            for c in ("softpack", "lammps"):
                v = vals(c)
                if v:
                    stats[c] = seed_runs.stats(v) + (sum(vals(c, name + "_se")) / len(v),)
            for c, (n, mean, sd, se, wse) in stats.items():
                fmt = "{:.4f}"
                cell = f"{fmt.format(mean)} ± {fmt.format(se)}" if n > 1 else f"{fmt.format(mean)}"
                diff = " | "
                if c == "lammps" and "softpack" in stats and n > 1 and stats["softpack"][0] > 1:
                    _, bm, _, bse, _ = stats["softpack"]
                    dse = math.hypot(se, bse)
                    diff = f"{bm - mean:+.4f} ± {dse:.4f} | {(bm - mean) / dse:+.1f}"
                lines.append(f"| {I:g} | {window} | {name} | {c} | {n} | {cell} | {wse:.4f} | {diff} |")
# the drift between the windows: per seed, second half [1, 2] minus [0.5, 1] of the same trajectory
# (softpack's gamma = 2 run repeats its gamma = 1 run bit for bit up to gamma = 1)
lines += ["", "Drift from the window [0.5, 1] to the second half [1, 2], per seed of the same trajectory "
          "(mean ± s.e. over the seeds):", "", "| I | measure | code | seeds | [1, 2] − [0.5, 1] |", "|---|---|---|---|---|"]
for I in sorted({float(r["I"]) for r in rows}):
    for name in ("mu_eff", "phi", "sigma_n"):
        for c in ("softpack", "lammps"):
            by = {}
            for r in rows:
                if r["code"] == c and float(r["I"]) == I:
                    by.setdefault(int(r["seed"]), {})[r["window"]] = float(r[name])
            dv = [w["1..2"] - w["0.5..1"] for w in by.values() if len(w) == 2]
            if len(dv) > 1:
                n, mean, _, se = seed_runs.stats(dv)
                lines.append(f"| {I:g} | {name} | {c} | {n} | {mean:+.4f} ± {se:.4f} |")
with open(os.path.join(root, "bench", "results", "shear_lammps_compare.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
