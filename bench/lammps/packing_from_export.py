#!/usr/bin/env python3
"""packing_from_dump.py's measurement applied to softpack's periodic states: is a difference in
z or eta between the codes in the states or in how each code counts?

usage: packing_from_export.py [--softpack BIN] RUNDIR...     (RUNDIR/final.h5 and summary.json)

Exports RUNDIR/final.h5 (`softpack export`, to RUNDIR/export/), finds every pair that overlaps by the
minimum image of the periodic cell (box.csv), removes rattlers repeatedly below two contacts, as
packing_from_dump.py does for LAMMPS, and prints one line per run: softpack's own z and eta
(summary.json, force-bearing contacts) beside the geometric ones. O(N^2), stdlib only.
"""
import argparse
import csv
import json
import math
import os
import subprocess


def rattler_free(nb):
    alive = set(nb)
    while True:
        drop = {i for i in alive if len(nb[i] & alive) < 2}
        if not drop:
            break
        alive -= drop
    nc = sum(len(nb[i] & alive) for i in alive) / 2
    return 2 * nc / len(alive), 1 - len(alive) / len(nb)


ap = argparse.ArgumentParser()
ap.add_argument("--softpack", default="/work/frozen2/softpack.sh")
ap.add_argument("runs", nargs="+")
a = ap.parse_args()
for d in a.runs:
    e = os.path.join(d, "export")
    if not os.path.exists(os.path.join(e, "box.csv")):
        subprocess.run([a.softpack, "export", os.path.join(d, "final.h5"), e], check=True, capture_output=True)
    P = {int(r["id"]): (float(r["x"]), float(r["y"]), math.sqrt(float(r["area"]) / math.pi))
         for r in csv.DictReader(open(os.path.join(e, "particles.csv")))}
    lx, ly = [float(v) for v in list(csv.DictReader(open(os.path.join(e, "box.csv"))))[0].values()][:2]
    nb = {i: set() for i in P}
    items = sorted(P.items())
    for k, (i, (x, y, ri)) in enumerate(items):
        for j, (xj, yj, rj) in items[k + 1:]:
            dx, dy = x - xj, y - yj
            dx -= lx * round(dx / lx)
            dy -= ly * round(dy / ly)
            if dx * dx + dy * dy < (ri + rj) ** 2:
                nb[i].add(j)
                nb[j].add(i)
    s = json.load(open(os.path.join(d, "summary.json")))
    z, eta = rattler_free(nb)
    print(f"{os.path.basename(os.path.normpath(d))}: softpack z {s['z']:.4f} eta {s['eta']:.3f} | "
          f"geometric (packing_from_dump's rule) z {z:.4f} eta {eta:.3f}")
