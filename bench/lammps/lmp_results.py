#!/usr/bin/env python3
"""Parse LAMMPS logs of throughput.in / compress.in and assemble
bench/results/lammps_compare.json (used by bench/lammps_compare.sh).

  lmp_results.py throughput LOG [LOG...] [--timing WALL_S|TIMING]  -> JSON on stdout
  lmp_results.py compress LOG [--timing WALL_S|TIMING]             -> JSON on stdout
  lmp_results.py softpack SUMMARY.json [...] --n N [--steps STEPS] [--timing T]
  lmp_results.py assemble WORKDIR OUT.json     -> merges WORKDIR/*.json
Repeated logs/summaries of one measurement: the fastest is reported, all are listed.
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


def throughput(logs, tim=None):
    """One or more logs of the same run repeated: the fastest counts, all are listed."""
    runs = []
    for log in logs:
        lp = loops(log)
        if not lp:
            print("lmp_results: no 'Loop time' in %s" % log, file=sys.stderr)
            continue
        runs.append((lp[-1], log))
    if not runs:
        sys.exit("lmp_results: no usable throughput log in %s" % logs)
    (t, np_, steps, n), log = min(runs, key=lambda r: r[0][0])
    threads = 1
    with open(log) as f:
        for line in f:
            m = OMP.search(line)
            if m:
                threads = int(m.group(2))
    walls = (kv_line(log, "THROUGHPUT-RESULT") or {}).get("walls")
    d = {"N": n, "steps": steps, "mpi_ranks": np_, "omp_threads": threads, "walls": walls,
         "loop_seconds": t, "particle_steps_per_s": n * steps / t,
         "repeats_loop_seconds": [r[0][0] for r in runs],
         "repeats_particle_steps_per_s": [r[0][3] * r[0][2] / r[0][0] for r in runs],
         "model": model(log), "log": log}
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


def softpack(summaries, n, steps=None, tim=None):
    """softpack side: keys of its summary.json (names as announced; fix here if they
    differ).  Several summaries = the same run repeated: the fastest counts."""
    runs = []
    for p in summaries:
        try:
            with open(p) as f:
                runs.append((json.load(f), p))
        except (OSError, ValueError):
            print("lmp_results: unreadable %s" % p, file=sys.stderr)
    if not runs:
        sys.exit("lmp_results: no softpack summary in %s" % summaries)
    s, path = min(runs, key=lambda r: float(r[0].get("wall_seconds") or 1e300))
    keep = {k: s.get(k) for k in ("phi", "z", "steps", "wall_seconds", "simulated_time", "jammed",
                                  "time_step", "n_threads", "n_rattlers", "wall_stress_xx",
                                  "wall_stress_yy", "stress_xx", "stress_yy", "stress_xy", "domain")}
    keep["summary"] = path
    keep["N"] = int(n)
    keep["repeats_wall_seconds"] = [r[0].get("wall_seconds") for r in runs]
    if steps is not None and s.get("wall_seconds"):
        # fixed-wall run: throughput = N*STEPS/wall_seconds (STEPS as asked in the prm;
        # softpack's own "steps" is reported alongside to check they agree)
        keep["steps_requested"] = int(steps)
        keep["particle_steps_per_s"] = int(n) * int(steps) / float(s["wall_seconds"])
        keep["repeats_particle_steps_per_s"] = [int(n) * int(steps) / float(r[0]["wall_seconds"])
                                                for r in runs if r[0].get("wall_seconds")]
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
    import argparse
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("throughput")
    t.add_argument("logs", nargs="+")
    t.add_argument("--timing")
    c = sub.add_parser("compress")
    c.add_argument("log")
    c.add_argument("--timing")
    s = sub.add_parser("softpack")
    s.add_argument("summaries", nargs="+")
    s.add_argument("--n", required=True)
    s.add_argument("--steps")
    s.add_argument("--timing")
    a = sub.add_parser("assemble")
    a.add_argument("workdir")
    a.add_argument("out")
    o = ap.parse_args()
    if o.cmd == "throughput":
        print(json.dumps(throughput(o.logs, o.timing), indent=1))
    elif o.cmd == "compress":
        print(json.dumps(compress(o.log, o.timing), indent=1))
    elif o.cmd == "softpack":
        print(json.dumps(softpack(o.summaries, o.n, o.steps, o.timing), indent=1))
    else:
        assemble(o.workdir, o.out)


if __name__ == "__main__":
    main()
