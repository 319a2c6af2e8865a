#!/usr/bin/env python3
"""Parse LAMMPS logs of throughput.in / compress.in and assemble
bench/results/lammps_compare.json (used by bench/lammps_compare.sh).

  lmp_results.py throughput LOG [WALL_S|TIMING.json] -> JSON on stdout
  lmp_results.py compress LOG [WALL_S|TIMING.json]   -> JSON on stdout
  lmp_results.py softpack SUMMARY.json N [STEPS] [TIMING.timing] -> JSON (softpack side)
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


def timing(arg):
    """WALL_S number, or the .timing JSON written by lammps_compare.sh's timed()."""
    if arg is None:
        return {}
    try:
        return {"process_wall_seconds": float(arg)}
    except ValueError:
        pass
    try:
        with open(arg) as f:
            t = json.load(f)
    except (OSError, ValueError):
        return {}
    out = {"process_wall_seconds": t.get("wall_seconds")}
    out.update({k: t[k] for k in ("busy_cpus_before", "loadavg_before", "loadavg_after", "rc") if k in t})
    return out


def throughput(log, tim=None):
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
    walls = (kv_line(log, "THROUGHPUT-RESULT") or {}).get("walls")
    d = {"N": n, "steps": steps, "mpi_ranks": np_, "omp_threads": threads, "walls": walls,
         "loop_seconds": t, "particle_steps_per_s": n * steps / t, "model": model(log),
         "log": log}
    d.update(timing(tim))
    return d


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
    d.update(timing(wall))
    d["particle_steps_per_s"] = d["N"] * d["steps"] / d["loop_seconds"] if d["loop_seconds"] else None
    d["model"] = model(log)
    d["log"] = log
    return d


def softpack(summary, n, steps=None, tim=None):
    """softpack side: keys of its summary.json (names as announced; fix here if they differ)."""
    with open(summary) as f:
        s = json.load(f)
    keep = {k: s.get(k) for k in ("phi", "z", "steps", "wall_seconds", "simulated_time", "jammed",
                                  "time_step", "n_threads", "n_rattlers", "wall_stress_xx",
                                  "wall_stress_yy", "stress_xx", "stress_yy", "stress_xy", "domain")}
    keep["summary"] = summary
    keep["N"] = int(n)
    if steps is not None and s.get("wall_seconds"):
        # fixed-wall run: throughput = N*STEPS/wall_seconds (STEPS as asked in the prm;
        # softpack's own "steps" is reported alongside to check they agree)
        keep["steps_requested"] = int(steps)
        keep["particle_steps_per_s"] = int(n) * int(steps) / float(s["wall_seconds"])
    t = timing(tim)
    if t:
        keep["process"] = t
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
    for key, lm in sorted(L.items()):
        cores = (lm.get("mpi_ranks") or 1) * (lm.get("omp_threads") or 1)
        sp = S.get("t%d" % cores, {})
        rat["softpack_t%d_over_lammps_%s" % (cores, key)] = ratio(sp.get("particle_steps_per_s"),
                                                               lm.get("particle_steps_per_s"))
    tp["ratios"] = rat
    for n, d in doc["compress"].items():
        sp = d.get("softpack") or {}
        for key, lm in (d.get("lammps") or {}).items():
            d.setdefault("ratios", {})[key] = {
                "lammps_wall_over_softpack_wall": ratio(lm.get("process_wall_seconds", lm.get("loop_seconds")),
                                                        sp.get("wall_seconds")),
                "lammps_steps_over_softpack_steps": ratio(lm.get("steps"), sp.get("steps")),
                "phi_lammps_minus_softpack": (lm["phi"] - sp["phi"]) if sp.get("phi") is not None and lm.get("phi") is not None else None,
                "dt_lammps_over_softpack": ratio(lm.get("dt"), sp.get("time_step")),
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
        print(json.dumps(throughput(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None), indent=1))
    elif cmd == "compress":
        print(json.dumps(compress(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None), indent=1))
    elif cmd == "softpack":
        a = sys.argv[2:]
        tim = a.pop() if len(a) > 2 and a[-1].endswith(".timing") else None
        print(json.dumps(softpack(a[0], a[1], a[2] if len(a) > 2 else None, tim), indent=1))
    elif cmd == "assemble":
        assemble(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
