#!/usr/bin/env bash
# The disc between two plates at several resolutions, implicit, 40 load steps up to F = 0.04 E D
# (approach ≈ 0.1 D), against Johnson's line contact: uniform Q2 with 1-4 refinements (89, 337,
# 1313, 5185 nodes) and boundary-refined Q2 (global + boundary refinements: 0+2 = 89 nodes, the
# packing default; 1+1 = 121; 1+2 = 281; 2+2 = 721).
# Writes bench/results/two_plates_convergence.csv and doc/figures/two_plates.png.
set -euo pipefail
cd "$(dirname "$0")/.."
softpack="${SOFTPACK:-build/softpack}"
work=bench/results/tmp/two_plates; mkdir -p "$work" bench/results doc/figures
for cfg in "1 0" "2 0" "3 0" "4 0" "0 2" "1 1" "1 2" "2 2"; do
  read -r refinements cuts <<<"$cfg"
  tag="q2_r$refinements"; [ "$cuts" = 0 ] || tag="${tag}_b$cuts"
  cat > "$work/$tag.prm" <<PRM
include $(pwd)/prm/two_plates.prm
set Output directory = $work/$tag
subsection Soft bodies
  set Refinements          = $refinements
  set Boundary refinements = $cuts
end
subsection Output
  set Testing = true
end
PRM
  "$softpack" run "$work/$tag.prm"
done
/usr/bin/python3 scripts/plot_two_plates.py "$work" bench/results/two_plates_convergence.csv doc/figures/two_plates.png
