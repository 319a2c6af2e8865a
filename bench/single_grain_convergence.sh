#!/usr/bin/env bash
# Single-grain curve φ(P/E) at several resolutions (uniform Q1-Q4 and boundary-refined meshes),
# element choices and solvers: error against the finest implicit run and wall time (explicit: µs
# per body-step), on this machine, one run at a time.
# Knobs: the default explicit run (Q2, 2 refinements) with one other entry each: the time-step
# safety factor, the relaxation damping, the equilibrium tolerance, a 10x stiffer wall penalty.
# (Mass scaling is not a separate knob here: for one grain it only rescales the time step.)
# Writes bench/results/single_grain_convergence.csv and doc/figures/single_grain.png.
set -euo pipefail
cd "$(dirname "$0")/.."
softpack="${SOFTPACK:-build/softpack}"
work=bench/results/tmp/single_grain; mkdir -p "$work" bench/results doc/figures
# Config: degree refinements boundary-refinements integration... solver load_steps. The reference is
# the boundary-refined Q2 run with 2 global and 2 boundary refinements (256 boundary faces, 2081
# nodes, 160 load steps); the same run with the wall penalty 10x and 100x stiffer tells how far the
# penalty matters; the uniform Q2 with 4 refinements (5185 nodes) is kept to show the two agree.
configs=("2 3 2 selective reduced implicit 160" "2 3 2 selective reduced implicit 160 kn1e11"
         "2 3 2 selective reduced implicit 160 kn1e12" "2 4 0 selective reduced implicit 160"
         "2 3 0 selective reduced implicit 40" "2 2 0 selective reduced implicit 40" "2 2 0 selective reduced implicit 160"
         "2 1 0 selective reduced implicit 40" "1 3 0 selective reduced implicit 40" "3 1 0 selective reduced implicit 40"
         "4 1 0 selective reduced implicit 40" "4 0 0 selective reduced implicit 40"
         "2 0 1 selective reduced implicit 40" "2 0 2 selective reduced implicit 40" "2 0 3 selective reduced implicit 40"
         "2 1 1 selective reduced implicit 40" "2 1 2 selective reduced implicit 40" "2 2 1 selective reduced implicit 40"
         "3 0 2 selective reduced implicit 40" "3 1 1 selective reduced implicit 40" "4 0 1 selective reduced implicit 40"
         "1 1 2 selective reduced implicit 40" "1 1 3 selective reduced implicit 40" "1 0 4 selective reduced implicit 40"
         "2 3 0 selective reduced explicit 40" "2 1 0 selective reduced explicit 40" "2 2 0 selective reduced explicit 40"
         "1 2 0 selective reduced explicit 40" "1 3 0 selective reduced explicit 40" "1 3 0 full explicit 40"
         "2 2 0 full explicit 40" "2 0 2 selective reduced explicit 40" "2 1 1 selective reduced explicit 40"
         "2 1 2 selective reduced explicit 40" "3 0 2 selective reduced explicit 40")
knobs=("safety0.25|Soft bodies|Safety factor = 0.25" "safety0.9|Soft bodies|Safety factor = 0.9"
       "damping0.2|Single grain|Relaxation damping = 0.2" "damping1|Single grain|Relaxation damping = 1"
       "tolerance1e-2|Single grain|Equilibrium tolerance = 1e-2" "tolerance1e-4|Single grain|Equilibrium tolerance = 1e-4"
       "kn1e11|Contact|Normal contact modulus = 1e11")
for knob in "${knobs[@]}"; do
  IFS='|' read -r name section entry <<<"$knob"
  tag="q2_r2_selective_reduced_explicit_$name"
  cat > "$work/$tag.prm" <<PRM
include $(pwd)/prm/single_grain.prm
set Output directory = $work/$tag
subsection Soft bodies
  set Solver = explicit
end
subsection $section
  set $entry
end
subsection Output
  set Testing = true
end
PRM
  # A knob may make the run unstable: that is a result (the plot lists it), not an error here.
  "$softpack" run "$work/$tag.prm" > "$work/$tag.log" 2>&1 || echo "$tag: stopped, see $work/$tag.log"
done
for cfg in "${configs[@]}"; do
  read -r -a f <<<"$cfg"
  penalty=""; [[ "${f[-1]}" == kn* ]] && { penalty="${f[-1]}"; unset 'f[-1]'; }
  n=${#f[@]}; degree=${f[0]}; refinements=${f[1]}; cuts=${f[2]}; solver=${f[n-2]}; steps=${f[n-1]}
  integration="${f[*]:3:n-5}"
  tag="q${degree}_r${refinements}"; [ "$cuts" = 0 ] || tag="${tag}_b${cuts}"
  tag="${tag}_${integration// /_}_${solver}"; [ "$steps" = 40 ] || tag="${tag}_n${steps}"
  [ -z "$penalty" ] || tag="${tag}_${penalty}"
  modulus=1e10; [ -z "$penalty" ] || modulus="${penalty#kn}"
  cat > "$work/$tag.prm" <<PRM
include $(pwd)/prm/single_grain.prm
set Output directory = $work/$tag
subsection Soft bodies
  set Element degree       = $degree
  set Refinements          = $refinements
  set Boundary refinements = $cuts
  set Integration          = $integration
  set Solver               = $solver
end
subsection Contact
  set Normal contact modulus = $modulus
end
subsection Single grain
  set Number of load steps = $steps
end
subsection Output
  set Testing = true
end
PRM
  "$softpack" run "$work/$tag.prm" > "$work/$tag.log" || echo "$tag: stopped, see $work/$tag.log"
done
/usr/bin/python3 scripts/plot_single_grain.py "$work" bench/results/single_grain_convergence.csv doc/figures/single_grain.png
