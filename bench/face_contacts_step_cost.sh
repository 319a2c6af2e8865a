#!/usr/bin/env bash
# Cost of a mixture step with the soft contacts at the nodes and along the faces (4 and 8 points):
# N bodies (default 200), kappa = 0.4, mu = 0.1, the packing template (Q2, 0 + 2 boundary
# refinements), one thread, the same gas compressed for STEPS steps (default 60000) by each, one
# after the other in this script (ratios; the machine may be shared). Prints µs per step, per
# soft-body-step and the contact share, and the state reached (phi, z, wall stress); with faces
# the soft–soft contacts are along the faces too.
# Usage: bench/face_contacts_step_cost.sh [N] [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
softpack="${SOFTPACK:-build/softpack}"
n="${1:-200}"; steps="${2:-60000}"
work=bench/results/tmp/face_contacts_step_cost; mkdir -p "$work"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
for variant in nodes faces4 faces8; do
  contact=""
  [ "$variant" = nodes ] || contact=$(printf '  set Contact integration = faces\n  set Contact quadrature points = %s' "${variant#faces}")
  cat > "$work/$variant.prm" <<PRM
include $(pwd)/prm/paper_study.prm
set Output directory = $work/$variant
set Number of threads = 1
subsection Particles
  set Number of particles = $n
  set Soft fraction       = 0.4
end
subsection Soft bodies
$contact
end
subsection Time integration
  set Maximum number of steps = $steps
end
subsection Analysis
  set Cell analysis = false
end
subsection Sweep
  set Entries =
end
subsection Output
  set Testing = true
end
PRM
  # CPU seconds of the run beside the wall ones: on a shared machine the wall time per step
  # follows the load, the CPU time much less.
  TIMEFORMAT=%U; { time "$softpack" run "$work/$variant.prm" > "$work/$variant.log" 2>&1 || true; } 2> "$work/$variant.cpu"
  python3 - "$work/$variant/summary.json" "$variant" "$work/$variant.cpu" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); v = sys.argv[2]
us = 1e6 * s["wall_seconds"] / s["steps"]
cpu = 1e6 * float(open(sys.argv[3]).read().split()[-1]) / s["steps"]
print(f"{v:7s} steps {s['steps']:7d}  {us:8.1f} us/step (CPU {cpu:7.1f})  {us / s['n_soft']:6.3f} us/soft-body-step  "
      f"contacts {1e6 * s['seconds_contacts'] / s['steps']:7.1f} us/step  soft forces {1e6 * s['seconds_soft_forces'] / s['steps']:7.1f} us/step  "
      f"phi {s['phi']:.4f}  z {s['z']:.3f}  dt {s['time_step']:.3e}  load {open('/proc/loadavg').read().split()[0]}")
PY
done
