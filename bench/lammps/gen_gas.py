#!/usr/bin/env python3
"""Random-sequential-addition 'gas' of non-overlapping discs (stdlib only).

Writes the same file pair softpack exports, so csv_to_data.py can turn it
into a LAMMPS data file:
    OUTDIR/particles.csv   header id,x,y,area,soft   (SI, centroids, area=pi r^2)
    OUTDIR/summary.json    {"domain": {"xmin":..,"xmax":..,"ymin":..,"ymax":..}, ...}

Diameters are uniform in [D(1-p), D(1+p)], the box is a square of side L
chosen so that sum(pi r^2)/L^2 = phi, and every disc lies fully inside the
box (the four walls are the box edges).  This is statistically the same
scene as softpack's own generator, not the same realisation.

--periodic: the gas of a periodic cell, as softpack's generator makes it
(source/scene/packing_generator.cc): centres uniform anywhere in [0, L)^2, the
overlap test by minimum image (discs may cross a face; the cell grid wraps).

usage: gen_gas.py OUTDIR [--n 1000] [--phi 0.35] [--d 0.005] [--poly 0.33] [--seed 1] [--periodic]
"""
import argparse
import json
import math
import os
import random
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--phi", type=float, default=0.35)
    ap.add_argument("--d", type=float, default=0.005, help="mean diameter D [m]")
    ap.add_argument("--poly", type=float, default=0.33, help="half-width of the uniform diameter distribution, relative")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--periodic", action="store_true",
                    help="centres anywhere in the cell, minimum-image overlap test")
    ap.add_argument("--max-tries", type=int, default=100000, help="per disc")
    a = ap.parse_args()

    rng = random.Random(a.seed)
    radii = [0.5 * a.d * (1.0 + a.poly * (2.0 * rng.random() - 1.0)) for _ in range(a.n)]
    area = sum(math.pi * r * r for r in radii)
    L = math.sqrt(area / a.phi)
    rmax = max(radii)
    cell = 2.0 * rmax
    nc = max(1, int(L / cell))
    cell = L / nc
    grid = {}
    # insert the largest discs first: RSA at phi=0.35 then never stalls
    order = sorted(range(a.n), key=lambda i: -radii[i])
    pos = [None] * a.n
    for i in order:
        r = radii[i]
        for _ in range(a.max_tries):
            if a.periodic:
                x = L * rng.random()
                y = L * rng.random()
            else:
                x = r + (L - 2 * r) * rng.random()
                y = r + (L - 2 * r) * rng.random()
            cx, cy = min(int(x / cell), nc - 1), min(int(y / cell), nc - 1)
            ok = True
            for gx in range(cx - 1, cx + 2):
                for gy in range(cy - 1, cy + 2):
                    if a.periodic:
                        gx, gy = gx % nc, gy % nc
                    for j in grid.get((gx, gy), ()):
                        xj, yj = pos[j]
                        dx, dy = x - xj, y - yj
                        if a.periodic:
                            dx -= L * round(dx / L)
                            dy -= L * round(dy / L)
                        rs = r + radii[j]
                        if dx * dx + dy * dy < rs * rs:
                            ok = False
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if ok:
                pos[i] = (x, y)
                grid.setdefault((cx, cy), []).append(i)
                break
        else:
            sys.exit("gen_gas: could not place disc %d after %d tries" % (i, a.max_tries))

    os.makedirs(a.outdir, exist_ok=True)
    with open(os.path.join(a.outdir, "particles.csv"), "w") as f:
        f.write("id,x,y,area,soft\n")
        for i in range(a.n):
            f.write("%d,%.17g,%.17g,%.17g,0\n" % (i, pos[i][0], pos[i][1], math.pi * radii[i] ** 2))
    summ = {"generator": "bench/lammps/gen_gas.py", "n": a.n, "seed": a.seed, "periodic": a.periodic,
            "phi": area / (L * L),
            "domain": {"xmin": 0.0, "xmax": L, "ymin": 0.0, "ymax": L}}
    with open(os.path.join(a.outdir, "summary.json"), "w") as f:
        json.dump(summ, f, indent=1)
        f.write("\n")
    print("gen_gas: N=%d phi=%.4f L=%.6g m -> %s" % (a.n, area / (L * L), L, a.outdir))


if __name__ == "__main__":
    main()
