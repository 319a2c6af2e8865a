#!/usr/bin/env python3
"""Parse LAMMPS logs of throughput.in / compress.in and assemble
bench/results/lammps_compare.json (used by bench/lammps_compare.sh).

  lmp_results.py throughput LOG            -> JSON on stdout
  lmp_results.py compress LOG [WALL_S]     -> JSON on stdout
  lmp_results.py softpack SUMMARY.json N [STEPS] -> JSON on stdout (softpack side)
  lmp_results.py assemble WORKDIR OUT.json -> merges WORKDIR/*.json
"""
import glob
import json
import os
import re
import sys

LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
OMP = re.compile(r"with (\d+) MPI tasks x (\d+) OpenMP threads")


def loops(path):
    out = []
    with open(path) as f:
        for line in f:
            m = LOOP.match(line)
            if m:
                out.append((float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))))
    return out


def kv_line(path, tag):
    res = None
    with open(path) as f:
        for line in f:
            if line.startswith(tag):
                res = dict(t.split("=", 1) for t in line.split()[1:] if "=" in t)
    return res


def num(v):
    try:
        f = float(v)
        return int(f) if f.is_integer() and "." not in v and "e" not in v.lower() else f
    except (TypeError, ValueError):
        return v


def model(path):
    d = kv_line(path, "SOFTPACK-MODEL") or {}
    return {k: num(v) for k, v in d.items()}


def throughput(log):
    lp = loops(log)
    if not lp:
        sys.exit("no 'Loop time' in %s" % log)
    t, np_, steps, n = lp[-1]
    threads = 1
    with open(log) as f:
        for line in f:
            m = OMP.search(line)
            if m:
                threads = int(m.group(2))
    return {"N": n, "steps": steps, "mpi_ranks": np_, "omp_threads": threads,
            "loop_seconds": t, "particle_steps_per_s": n * steps / t, "model": model(log),
            "log": log}


def compress(log, wall=None):
    r = kv_line(log, "COMPRESS-RESULT")
    if r is None:
        sys.exit("no COMPRESS-RESULT in %s (run failed?)" % log)
    lp = loops(log)
    d = {k: num(v) for k, v in r.items()}
    d["jammed"] = bool(int(d["jammed"]))
    d["loop_seconds"] = sum(x[0] for x in lp)
    d["mpi_ranks"] = lp[-1][1] if lp else None
    d["chunks"] = len(lp)
    if wall is not None:
        d["process_wall_seconds"] = float(wall)
    d["particle_steps_per_s"] = d["N"] * d["steps"] / d["loop_seconds"] if d["loop_seconds"] else None
    d["model"] = model(log)
    d["log"] = log
    return d


def softpack(summary, n, steps=None):
    """softpack side: keys of its summary.json (names as announced; fix here if they differ)."""
    with open(summary) as f:
        s = json.load(f)
    keep = {k: s.get(k) for k in ("phi", "z", "steps", "wall_seconds", "simulated_time", "jammed", "domain")}
    keep["summary"] = summary
    keep["N"] = int(n)
    if steps is not None and s.get("wall_seconds"):
        # fixed-wall run: throughput = N*STEPS/wall_seconds (STEPS as asked in the prm;
        # softpack's own "steps" is reported alongside to check they agree)
        keep["steps_requested"] = int(steps)
        keep["particle_steps_per_s"] = int(n) * int(steps) / float(s["wall_seconds"])
    return keep


def ratio(a, b):
    try:
        return a / b if a is not None and b else None
    except TypeError:
        return None


def assemble(work, out):
    res = {}
    for p in sorted(glob.glob(os.path.join(work, "*.json"))):
        try:
            with open(p) as f:
                res[os.path.basename(p)[:-5]] = json.load(f)
        except (OSError, ValueError):
            print("lmp_results: skipping unreadable %s" % p, file=sys.stderr)
    meta = res.pop("meta", {})
    doc = {"meta": meta, "throughput": {}, "compress": {}}
    tp = doc["throughput"]
    for k, v in res.items():
        if k.startswith("lmp_tp_np"):
            tp.setdefault("lammps", {})[k[len("lmp_tp_"):]] = v
        elif k.startswith("sp_tp_t"):
            tp.setdefault("softpack", {})[k[len("sp_tp_"):]] = v
        elif k.startswith("lmp_jam_"):
            n, rest = k[len("lmp_jam_"):].split("_", 1)
            doc["compress"].setdefault(n, {}).setdefault("lammps", {})[rest] = v
        elif k.startswith("sp_jam_"):
            n = k[len("sp_jam_"):]
            doc["compress"].setdefault(n, {})["softpack"] = v
    # ratios: > 1 means softpack is faster
    L = tp.get("lammps", {})
    S = tp.get("softpack", {})
    rat = {}
    for cores in (1, 2):
        lmp = L.get("np%d" % cores, {}).get("particle_steps_per_s")
        sp = S.get("t%d" % cores, {}).get("particle_steps_per_s")
        rat["%dcore_softpack_over_lammps" % cores] = ratio(sp, lmp)
    tp["ratios"] = rat
    for n, d in doc["compress"].items():
        sp = d.get("softpack") or {}
        for key, lm in (d.get("lammps") or {}).items():
            d.setdefault("ratios", {})[key] = {
                "lammps_wall_over_softpack_wall": ratio(lm.get("process_wall_seconds", lm.get("loop_seconds")), sp.get("wall_seconds")),
                "lammps_steps_over_softpack_steps": ratio(lm.get("steps"), sp.get("steps")),
                "phi_lammps_minus_softpack": (lm.get("phi") - sp["phi"]) if sp.get("phi") is not None and lm.get("phi") is not None else None,
            }
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    return doc


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    cmd = sys.argv[1]
    if cmd == "throughput":
        print(json.dumps(throughput(sys.argv[2]), indent=1))
    elif cmd == "compress":
        print(json.dumps(compress(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None), indent=1))
    elif cmd == "softpack":
        print(json.dumps(softpack(sys.argv[2], sys.argv[3], sys.argv[4] if len(sys.argv) > 4 else None), indent=1))
    elif cmd == "assemble":
        assemble(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
