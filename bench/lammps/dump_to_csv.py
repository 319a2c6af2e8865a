#!/usr/bin/env python3
"""Turn a LAMMPS `write_dump ... custom id x y radius ...` file (last snapshot)
into softpack's export format, so a LAMMPS-made packing can feed throughput.in
(via csv_to_data.py) exactly like a softpack one:

    dump_to_csv.py final.dump OUTDIR [--extra-json '{"key": value}']

writes OUTDIR/particles.csv (id,x,y,area,soft; ids as in the dump) and
OUTDIR/summary.json ({"domain": box x/y bounds = wall lines, "n", "phi", ...}).
"""
import argparse
import json
import math
import os
import sys


def last_snapshot(path):
    with open(path) as f:
        lines = f.read().splitlines()
    starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]
    if not starts:
        sys.exit("dump_to_csv: %s is not a LAMMPS dump" % path)
    s = starts[-1]
    step = int(lines[s + 1])
    n = int(lines[s + 3])
    box = [tuple(float(v) for v in lines[s + 5 + k].split()[:2]) for k in range(3)]
    cols = lines[s + 8].split()[2:]
    rows = [l.split() for l in lines[s + 9:s + 9 + n]]
    return step, box, cols, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dump")
    ap.add_argument("outdir")
    ap.add_argument("--extra-json", default="{}", help="merged into summary.json")
    a = ap.parse_args()
    step, box, cols, rows = last_snapshot(a.dump)
    for c in ("id", "x", "y", "radius"):
        if c not in cols:
            sys.exit("dump_to_csv: column %s missing (have %s)" % (c, cols))
    ii, ix, iy, ir = (cols.index(c) for c in ("id", "x", "y", "radius"))
    rows.sort(key=lambda r: int(r[ii]))
    os.makedirs(a.outdir, exist_ok=True)
    area = 0.0
    with open(os.path.join(a.outdir, "particles.csv"), "w") as f:
        f.write("id,x,y,area,soft\n")
        for r in rows:
            ar = math.pi * float(r[ir]) ** 2
            area += ar
            f.write("%s,%s,%s,%.17g,0\n" % (r[ii], r[ix], r[iy], ar))
    (xlo, xhi), (ylo, yhi) = box[0], box[1]
    summ = {"generator": "LAMMPS bench/lammps/compress.in (via dump_to_csv.py)",
            "n": len(rows), "lammps_step": step,
            "phi": area / ((xhi - xlo) * (yhi - ylo)),
            "domain": {"xmin": xlo, "xmax": xhi, "ymin": ylo, "ymax": yhi}}
    summ.update(json.loads(a.extra_json))
    with open(os.path.join(a.outdir, "summary.json"), "w") as f:
        json.dump(summ, f, indent=1)
        f.write("\n")
    print("dump_to_csv: %d discs, phi=%.5f -> %s" % (len(rows), summ["phi"], a.outdir))


if __name__ == "__main__":
    main()
