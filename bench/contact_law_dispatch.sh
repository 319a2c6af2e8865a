#!/usr/bin/env bash
# The DEM pair loop behind the contact-law extension point (contact/disc_pair_loop.h): steps/s of
# prm/hard_discs.prm (1000 hard discs, jammed from a gas, 1 thread, cell analysis off) with a
# softpack built before the extension point (SOFTPACK_BEFORE) and after (SOFTPACK_AFTER), runs
# interleaved, best and median of each; also the Hertz-Mindlin law after. The same machine, the
# same session; the two builds must agree on the jammed state bit for bit (default law unchanged).
# On a shared machine the wall time varies by ±15 % from run to run; the user CPU time of the run
# (/usr/bin/time) is recorded beside it and varies less: the summary compares both.
# Usage: bench/contact_law_dispatch.sh [repeats]   (writes bench/results/contact_law_dispatch.csv)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats="${1:-3}"
before="${SOFTPACK_BEFORE:-build-base-install/bin/softpack}"
after="${SOFTPACK_AFTER:-build/softpack}"
work="bench/results/tmp/contact_law_dispatch"; mkdir -p "$work" bench/results
out="bench/results/contact_law_dispatch.csv"
echo "build,law,repeat,steps,wall_seconds,steps_per_second,user_cpu_seconds,steps_per_cpu_second,phi,z" > "$out"
one() { # build-name binary law repeat
  local dir="$work/$1_$3_$4"
  cat > "$dir.prm" <<PRM
include $(pwd)/prm/hard_discs.prm
set Output directory = $dir
set Number of threads = 1
subsection Analysis
  set Cell analysis = false
end
subsection Checkpoint
  set Resume = never
end
PRM
  if [ "$3" != "Hookean" ]; then printf "subsection Contact\n  set Contact law = %s\nend\n" "$3" >> "$dir.prm"; fi
  rm -rf "$dir"
  /usr/bin/time -f "%U" -o "$dir.cpu" "$2" run "$dir.prm" > "$dir.log" 2>&1
  /usr/bin/python3 - "$dir/summary.json" "$1" "$3" "$4" "$(cat "$dir.cpu")" >> "$out" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); cpu = float(sys.argv[5])
print(",".join(str(v) for v in [sys.argv[2], sys.argv[3], sys.argv[4], s["steps"], s["wall_seconds"],
      s["steps"] / s["wall_seconds"], cpu, s["steps"] / cpu, repr(s["phi"]), repr(s["z"])]))
PY
}
for r in $(seq 1 "$repeats"); do
  one before "$before" Hookean "$r"
  one after "$after" Hookean "$r"
  one after "$after" Hertz-Mindlin "$r"
done
cat "$out"
/usr/bin/python3 - "$out" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for key in [("before", "Hookean"), ("after", "Hookean"), ("after", "Hertz-Mindlin")]:
    r = [x for x in rows if (x["build"], x["law"]) == key]
    sps = [float(x["steps_per_second"]) for x in r]
    spc = [float(x["steps_per_cpu_second"]) for x in r]
    print(f"# {key[0]:6s} {key[1]:13s}: steps/s wall best {max(sps):9.1f} median {statistics.median(sps):9.1f};"
          f" per CPU second best {max(spc):9.1f} median {statistics.median(spc):9.1f}"
          f" (n = {len(sps)}), steps {r[0]['steps']}, phi {r[0]['phi']}, z {r[0]['z']}")
b = [x for x in rows if x["build"] == "before"]; a = [x for x in rows if (x["build"], x["law"]) == ("after", "Hookean")]
same = all((x["steps"], x["phi"], x["z"]) == (y["steps"], y["phi"], y["z"]) for x, y in zip(b, a))
print("# before/after Hookean: same steps, phi, z:", same)
for col in ["steps_per_second", "steps_per_cpu_second"]:
    ratios = sorted(float(y[col]) / float(x[col]) for x, y in zip(b, a))
    print("# after/before %s: best/best %.3f, median of the paired ratios %.3f (range %.3f-%.3f)" % (
        col, max(float(y[col]) for y in a) / max(float(x[col]) for x in b), statistics.median(ratios), ratios[0],
        ratios[-1]))
PY
