#!/usr/bin/env bash
# Cost of a mixture step in a given state, side by side for several builds and thread counts:
# each build resumes the same checkpoint and runs for SECONDS of wall time; the steps it made
# (from its progress lines) give ms per step. The state is any run's checkpoint, e.g. the dense
# phase of `bench/mixture_time_to_jam.sh 5000 0.4 2` (it keeps bench/results/tmp/.../checkpoint.h5).
# Usage: bench/mixture_step_cost.sh RUN.prm CHECKPOINT.h5 SECONDS BUILD_DIR [BUILD_DIR ...]
#   RUN.prm the prm that wrote the checkpoint; BUILD_DIR a build tree with softpack and libsoftpack.so.
# Example (before/after a change): git worktree add /tmp/old <commit>, build it, then
#   bench/mixture_step_cost.sh bench/results/tmp/time_to_jam/N5000_kappa0.4_threads2.prm \
#     /tmp/dense_checkpoint.h5 45 /tmp/old/build build
set -euo pipefail
cd "$(dirname "$0")/.."
prm="$1"; checkpoint="$2"; seconds="$3"; shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
for threads in 1 2; do
  for build in "$@"; do
    rm -rf "$work/run" && mkdir -p "$work/run" && cp "$checkpoint" "$work/run/checkpoint.h5"
    cat > "$work/run.prm" <<PRM
include $(realpath "$prm")
set Output directory  = $work/run
set Number of threads = $threads
subsection Output
  set Progress interval = 5
end
PRM
    LD_LIBRARY_PATH="$build" timeout "$seconds" "$build/softpack" run "$work/run.prm" > "$work/log" 2>&1 || true
    first=$(grep -m1 -o 'at step [0-9]*' "$work/log" | awk '{print $3}')
    last=$(grep '^step' "$work/log" | tail -1 | awk '{print $2}')
    echo "$build  threads $threads  steps $((last - first)) in ${seconds} s  $(awk -v s="$seconds" -v n=$((last - first)) 'BEGIN{printf "%.2f ms/step", 1e3*s/n}')"
  done
done
