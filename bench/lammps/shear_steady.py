#!/usr/bin/env python3
"""Steady-state means of a LAMMPS shear run (bench/lammps/shear.in's DIR/shear.txt), as softpack's
summary.json takes them (source/app/simple_shear.cc):

  * the steady state is the second half of the strain (gamma >= gamma_end/2; --window G0,G1 takes
    another strain window instead, e.g. to compare the windows of a longer run);
  * mu_eff = <tau>/<sigma_n> with both stresses averaged over every step (shear.txt's chunk means,
    each over kevery steps, all chunks equally long); its standard error from ten consecutive blocks
    of the steady chunks: the standard deviation of the blocks' ratios over sqrt(10);
  * tau/sigma0, sigma_n/sigma0 the same way (block means);
  * phi and z over the rows (one per chunk end) in the window, mean and batch-means error (ten
    consecutive blocks), softpack's mean_and_error; that z is shear.in's single pass on overlaps;
  * z_rf: softpack's z (source/analysis/packing_metrics.cc: contacts with a normal force > 0, rattlers
    removed repeatedly while a disc has fewer than two, contacts per remaining disc) of each snapshot
    of DIR/shear_contacts.dump in the window, mean and batch-means error over the snapshots.

usage: shear_steady.py DIR [--window G0,G1]     prints one JSON line. stdlib only.
"""
import json
import math
import os
import re
import sys


def blocks_of(n, nb=10):
    """The block index of each of n consecutive items, softpack's k*nb//n (nb = min(10, n))."""
    nb = min(nb, n)
    return [k * nb // n for k in range(n)], nb


def mean_and_error(x):
    """softpack's batch means: mean of x, sd of the (at most) ten block means over sqrt(blocks)."""
    x = [a for a in x if math.isfinite(a)]
    if not x:
        return float("nan"), float("nan")
    m = sum(x) / len(x)
    idx, nb = blocks_of(len(x))
    if nb < 2:
        return m, float("nan")
    s, c = [0.0] * nb, [0] * nb
    for a, b in zip(x, idx):
        s[b] += a
        c[b] += 1
    bm = [s[b] / c[b] for b in range(nb)]
    mb = sum(bm) / nb
    return m, math.sqrt(sum((b - mb) ** 2 for b in bm) / (nb - 1) / nb)


def contact_snapshots(path):
    """{step: [(i, j, normal force)]} of shear.in's dump local (a step written twice is kept once)."""
    snaps, step, lines = {}, None, None
    with open(path) as f:
        it = iter(f)
        for line in it:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(next(it))
                lines = None if step in snaps else snaps.setdefault(step, [])
            elif line.startswith("ITEM:"):
                continue
            elif lines is not None:
                v = line.split()
                if len(v) == 4:
                    lines.append((int(float(v[0])), int(float(v[1])), float(v[3])))
    return snaps


def rattler_free_z(n, contacts):
    """softpack's z of N discs: force-bearing contacts (f > 0), rattlers removed repeatedly (< 2)."""
    adj = {}
    for i, j, f in contacts:
        if f > 0 and i != j:
            adj.setdefault(i, set()).add(j)
            adj.setdefault(j, set()).add(i)
    alive = {i for i in adj if len(adj[i]) >= 2}
    while True:
        drop = {i for i in alive if len(adj[i] & alive) < 2}
        if not drop:
            break
        alive -= drop
    ends = sum(len(adj[i] & alive) for i in alive)
    return ends / len(alive) if alive else float("nan"), n - len(alive)


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        sys.exit(__doc__)
    d = args[0]
    window = None
    if "--window" in args:
        window = [float(v) for v in args[args.index("--window") + 1].split(",")]
    rows = []
    with open(os.path.join(d, "shear.txt")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            rows.append({"step": int(v[0]), "gamma": float(v[1]), "tau_mean": float(v[2]),
                         "sn_mean": float(v[3]), "phi": float(v[7]), "z": float(v[8]), "tilt": float(v[9])})
    g_end = rows[-1]["gamma"]
    g0, g1 = window if window else (0.5 * g_end, g_end)
    # chunk rows: the chunk that ends at row k covers (gamma_{k-1}, gamma_k]; in the window when the
    # whole chunk is (softpack: every step k with 2k >= n_steps)
    chunks = [r for p, r in zip(rows, rows[1:]) if p["gamma"] >= g0 - 1e-12 and r["gamma"] <= g1 + 1e-9]
    idx, nb = blocks_of(len(chunks))
    tau_b, sn_b = [0.0] * nb, [0.0] * nb
    cnt = [0] * nb
    for r, b in zip(chunks, idx):
        tau_b[b] += r["tau_mean"]
        sn_b[b] += r["sn_mean"]
        cnt[b] += 1
    tau = sum(r["tau_mean"] for r in chunks) / len(chunks)
    sn = sum(r["sn_mean"] for r in chunks) / len(chunks)
    mu_blocks = [t / s for t, s in zip(tau_b, sn_b)]
    out = {"gamma_end": g_end, "window": [g0, g1], "steady_chunks": len(chunks),
           "steady_mu_eff": tau / sn, "steady_mu_eff_se": mean_and_error(mu_blocks)[1],
           "steady_shear_stress_over_sigma0": tau,
           "steady_shear_stress_over_sigma0_se": mean_and_error([t / c for t, c in zip(tau_b, cnt)])[1],
           "steady_normal_stress_over_sigma0": sn,
           "steady_normal_stress_over_sigma0_se": mean_and_error([s / c for s, c in zip(sn_b, cnt)])[1]}
    steady = [r for r in rows if g0 - 1e-12 <= r["gamma"] <= g1 + 1e-9]
    out["steady_rows"] = len(steady)
    for k in ("phi", "z"):
        m, e = mean_and_error([r[k] for r in steady])
        out["steady_" + k], out["steady_" + k + "_se"] = m, e
    cpath = os.path.join(d, "shear_contacts.dump")
    if os.path.exists(cpath):
        n = int(re.search(r"COMPRESS-RESULT .* N=(\d+)", open(os.path.join(d, "log")).read()).group(1))
        step0, g_per_step = rows[0]["step"], rows[-1]["gamma"] / (rows[-1]["step"] - rows[0]["step"])
        zs = [rattler_free_z(n, c)[0] for st, c in sorted(contact_snapshots(cpath).items())
              if g0 - 1e-12 <= (st - step0) * g_per_step <= g1 + 1e-9]
        out["steady_z_rf"], out["steady_z_rf_se"] = mean_and_error(zs)
        out["z_rf_snapshots"] = len(zs)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
