#!/usr/bin/env python3
"""Cost of a packing step with one soft-body discretisation against another, in the dense state.

Each side resumes its own checkpoint (the same scene, seed and protocol, near jamming; e.g. a run
of bench/packing_convergence.py whose checkpoint.h5 was copied while it ran) on one thread for
SECONDS of wall time. The cost is the process's CPU time (utime + stime from /proc, read when a
progress line appears) per step between its first and last progress line: CPU time, not wall
time, so that other work on a shared machine inflates it far less (cache and memory contention
still count). The sides alternate A B A B ... for ROUNDS rounds; the last line gives the ratio of
the medians per step and per simulated second (with each side's Δt).

Usage: bench/soft_discretisation_step_cost.py SECONDS ROUNDS A.prm A.h5 B.prm B.h5 [--softpack S]
"""
import argparse, os, re, shutil, statistics, subprocess, tempfile, time

ap = argparse.ArgumentParser()
ap.add_argument("seconds", type=float)
ap.add_argument("rounds", type=int)
ap.add_argument("a_prm"); ap.add_argument("a_h5"); ap.add_argument("b_prm"); ap.add_argument("b_h5")
ap.add_argument("--softpack", default=os.environ.get("SOFTPACK", "build/softpack"))
args = ap.parse_args()
tick = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid):
    """utime + stime of the process and its threads (fields 14, 15 of /proc/PID/stat)."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / tick


def one(prm, h5, work):
    run = os.path.join(work, "run")
    shutil.rmtree(run, ignore_errors=True)
    os.makedirs(run)
    shutil.copy(h5, os.path.join(run, "checkpoint.h5"))
    with open(os.path.join(work, "run.prm"), "w") as f:
        f.write(f"include {os.path.realpath(prm)}\nset Output directory = {run}\nset Number of threads = 1\n"
                "subsection Output\n  set Progress interval = 2\nend\n")
    log = open(os.path.join(work, "log"), "w+")
    proc = subprocess.Popen(args.softpack.split() + ["run", os.path.join(work, "run.prm")], stdout=log,
                            stderr=subprocess.STDOUT)
    # The wrapper script execs softpack, so proc.pid is softpack's.
    samples, seen, dt, start = [], 0, None, time.time()
    while time.time() - start < args.seconds and proc.poll() is None:
        time.sleep(0.2)
        log.seek(0)
        lines = log.read().splitlines()
        if dt is None:
            m = re.search(r"dt = ([0-9.e+-]+)", "\n".join(lines))
            dt = float(m.group(1)) if m else None
        steps = [int(l.split()[1]) for l in lines if l.startswith("step")]
        if len(steps) > seen:
            seen = len(steps)
            samples.append((steps[-1], cpu_seconds(proc.pid)))
    proc.terminate()
    proc.wait()
    (s0, c0), (s1, c1) = samples[0], samples[-1]
    return 1e3 * (c1 - c0) / (s1 - s0), s1 - s0, c1 - c0, dt


print(f"machine: {open('/proc/cpuinfo').read().split('model name')[1].split(':')[1].splitlines()[0].strip()}, "
      f"{os.cpu_count()} cores; load {' '.join(open('/proc/loadavg').read().split()[:3])}")
ms, dts = {"A": [], "B": []}, {}
with tempfile.TemporaryDirectory() as work:
    for r in range(1, args.rounds + 1):
        for side, prm, h5 in (("A", args.a_prm, args.a_h5), ("B", args.b_prm, args.b_h5)):
            value, n, cpu, dts[side] = one(prm, h5, work)
            ms[side].append(value)
            print(f"round {r} {side}: {os.path.basename(prm)}, {n} steps in {cpu:.1f} s CPU: {value:.3f} ms/step "
                  f"(dt {dts[side]:.6g} s)", flush=True)
a, b = statistics.median(ms["A"]), statistics.median(ms["B"])
print(f"median CPU ms/step: A {a:.3f}, B {b:.3f}; B/A per step {b / a:.3f}, "
      f"per simulated second {(b / dts['B']) / (a / dts['A']):.3f}")
