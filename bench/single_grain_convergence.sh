#!/usr/bin/env bash
# Single-grain curve φ(P/E) at several resolutions and element choices: error against the finest
# run (Q2, 3 refinements, 1313 nodes) and wall time, on this machine, one run at a time.
# Writes bench/results/single_grain_convergence.csv and doc/figures/single_grain.png.
set -euo pipefail
cd "$(dirname "$0")/.."
softpack="${SOFTPACK:-build/softpack}"
work=bench/results/tmp/single_grain; mkdir -p "$work" bench/results doc/figures
configs=("2 3 selective reduced" "2 1 selective reduced" "2 2 selective reduced"
         "1 2 selective reduced" "1 3 selective reduced" "1 3 full" "2 2 full")
for cfg in "${configs[@]}"; do
  read -r degree refinements integration <<<"$cfg"
  tag="q${degree}_r${refinements}_${integration// /_}"
  cat > "$work/$tag.prm" <<PRM
include $(pwd)/prm/single_grain.prm
set Output directory = $work/$tag
subsection Soft bodies
  set Element degree = $degree
  set Refinements    = $refinements
  set Integration    = $integration
end
subsection Output
  set Testing = true
end
PRM
  "$softpack" run "$work/$tag.prm" > "$work/$tag.log"
done
/usr/bin/python3 scripts/plot_single_grain.py "$work" bench/results/single_grain_convergence.csv doc/figures/single_grain.png
