"""What the seed-comparison benchmarks share (bench/packing_convergence.py, bench/protocol_seed_spread.py):
one softpack run per job in a directory of its own, the rows of the finished runs, and the
"mean [min, max]" cells of their tables.

Rows persist across checkouts: the run directories live under bench/results/tmp (not committed),
the CSV of their rows is committed, so a run whose directory is gone keeps the row the CSV has for
it (read_rows); a run there is again replaces it.
"""
import csv
import json
import math
import os
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def finished(d):
    return all(os.path.exists(os.path.join(d, f)) for f in ("summary.json", "analysis.json"))


def run_softpack(softpack, d, prm_text):
    """Runs `softpack run d.prm` (prm_text, with `set Output directory = d` added) unless d has
    finished; a killed run resumes from its checkpoint. Returns the seconds it took (0: done before)."""
    if finished(d):
        return 0.0
    os.makedirs(d, exist_ok=True)
    prm = d + ".prm"
    with open(prm, "w") as f:
        f.write(prm_text.replace("{OUTPUT}", d))
    t0 = time.time()
    with open(d + ".log", "a") as log:
        subprocess.run([softpack, "run", prm], stdout=log, stderr=subprocess.STDOUT, check=False)
    return time.time() - t0


def measured(d, measures):
    """(summary, {name: value}) of a finished run in d, measures = [(name, "summary"|"analysis", key)];
    None if it has not finished."""
    try:
        summ = json.load(open(os.path.join(d, "summary.json")))
        ana = json.load(open(os.path.join(d, "analysis.json")))
    except (OSError, ValueError):
        return None
    src = {"summary": summ, "analysis": ana}
    return summ, {name: src[where][key] for name, where, key in measures}


def number(text):
    """A CSV cell as written by write_csv: int, float, bool or text."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return {"True": True, "False": False}.get(text, text)


def row_key(row, key_cols):
    # numbers compare as numbers: 10.0 from a run and "10.0" read back are the same key
    return tuple(str(row[c]) if c in TEXT_COLUMNS else float(row[c]) for c in key_cols)


# Columns that name a variant ("0.4" is softpack 0.4's protocol, not a number).
TEXT_COLUMNS = ("protocol", "resolution")


def read_rows(path, key_cols):
    """The committed rows of a CSV, keyed by their key_cols."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = [{k: v if k in TEXT_COLUMNS else number(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return {row_key(r, key_cols): r for r in rows}


def merge_rows(fresh, path, key_cols):
    """fresh rows (from run directories) with the committed rows of path whose runs have no
    directory here; in the order of the keys."""
    old = read_rows(path, key_cols)
    for r in fresh:
        old[row_key(r, key_cols)] = r
    return list(old.values())


def write_csv(path, cols, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(cols) + "\n")
        for r in rows:
            f.write(",".join(str(r[c]) for c in cols) + "\n")


def spread(values, name):
    """The table cell of a measure over seeds: mean [min, max] (integers for counts and seconds)."""
    mean = sum(values) / len(values)
    if name in ("steps", "wall_seconds"):
        return mean, f"{mean:.0f} [{min(values):.0f}, {max(values):.0f}]"
    return mean, f"{mean:.4f} [{min(values):.4f}, {max(values):.4f}]"


def stats(values):
    """(n, mean, sd of one value, standard error of the mean) over seeds; sd and se NaN for one."""
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in values) / (n - 1)) if n > 1 else float("nan")
    return n, mean, sd, sd / math.sqrt(n)


def machine(runs):
    model = subprocess.run("grep -m1 'model name' /proc/cpuinfo | cut -d: -f2", shell=True, capture_output=True,
                           text=True).stdout.strip()
    return f"{model}, {os.cpu_count()} cores, {runs} runs at a time, one thread each"
