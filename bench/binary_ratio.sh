#!/usr/bin/env bash
# Two builds of softpack on one prm, alternating (old, new, old, new, ...), so that a shared
# machine's load falls on both alike: prints each run's user CPU seconds and the wall time, then
# the ratio new/old of the medians, and whether the two ended in the same state (summary.json's
# steps, phi, z; for a change that must keep the bits).
# Usage: bench/binary_ratio.sh OLD_SOFTPACK NEW_SOFTPACK FILE.prm [REPEATS]   (REPEATS default 2)
# The prm's Output directory is replaced by bench/results/tmp/binary_ratio/{old,new}.
set -euo pipefail
cd "$(dirname "$0")/.."
old="$1"; new="$2"; prm="$(realpath "$3")"; repeats="${4:-2}"
work=bench/results/tmp/binary_ratio; mkdir -p "$work"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A cpu
for r in $(seq "$repeats"); do
  for which in old new; do
    bin="$old"; [ "$which" = new ] && bin="$new"
    printf 'include %s\nset Output directory = %s\n' "$prm" "$work/$which" > "$work/$which.prm"
    rm -rf "${work:?}/$which"
    /usr/bin/time -o "$work/$which.time" -f '%U %e' "$bin" run "$work/$which.prm" > "$work/$which.log" 2>&1
    t=$(tail -1 "$work/$which.time")
    echo "$which run $r: user $(echo "$t" | cut -d' ' -f1) s, wall $(echo "$t" | cut -d' ' -f2) s"
    cpu[$which]="${cpu[$which]:-} $(echo "$t" | cut -d' ' -f1)"
  done
done
/usr/bin/python3 - "$work" "${cpu[old]}" "${cpu[new]}" <<'PY'
import json, statistics, sys
work, old, new = sys.argv[1], [float(v) for v in sys.argv[2].split()], [float(v) for v in sys.argv[3].split()]
mo, mn = statistics.median(old), statistics.median(new)
print(f"median user CPU: old {mo:.1f} s, new {mn:.1f} s, new/old = {mn / mo:.3f}")
keys = ["steps", "phi", "jammed"]
s = [json.load(open(f"{work}/{w}/summary.json")) for w in ("old", "new")]
print("same end state (" + ", ".join(keys) + "):", all(s[0].get(k) == s[1].get(k) for k in keys))
PY
