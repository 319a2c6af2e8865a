#!/usr/bin/env bash
# Time to jam of a mixture (issue 4's benchmark): N bodies, soft fraction K, mu = 0.1, the default
# mixture otherwise (prm/isotropic_compression.prm: 89-node Q2 bodies, physical masses), one run
# on THREADS threads; prints the per-step cost split (contacts, soft forces, hard forces,
# integration) and appends a row to bench/results/mixture_time_to_jam.csv.
# Resumable: a run stopped part-way leaves checkpoint.h5 and goes on when started again.
# MASS_SCALING is `Soft bodies/Mass scaling` (1: physical masses; 0: just lift the soft step limit
# to the hard one).
# Usage: bench/mixture_time_to_jam.sh [N] [K] [THREADS] [MASS_SCALING]     (default 5000 0.4 1 1)
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-5000}"; kappa="${2:-0.4}"; threads="${3:-1}"; scaling="${4:-1}"
softpack="${SOFTPACK:-build/softpack}"
work="bench/results/tmp/time_to_jam/N${n}_kappa${kappa}_threads${threads}"
[ "$scaling" = 1 ] || work="${work}_scaling${scaling}"
mkdir -p "$work"
cat > "$work.prm" <<PRM
include prm/isotropic_compression.prm
set Output directory  = $work
set Number of threads = $threads
subsection Particles
  set Number of particles = $n
  set Soft fraction       = $kappa
end
subsection Soft bodies
  set Mass scaling = $scaling
end
subsection Output
  set Progress interval = 60
end
PRM
"$softpack" run "$work.prm" | tee -a "$work.log"
out=bench/results/mixture_time_to_jam.csv
[ -f "$out" ] || echo "n_particles,soft_fraction,threads,nodes_per_body,soft_mass_scaling,n_soft,steps,wall_seconds,ms_per_step,contacts_share,soft_forces_share,hard_forces_share,integration_share,phi,z,eta,mean_sphericity,jammed,machine" > "$out"
/usr/bin/python3 - "$work/summary.json" "$threads" "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs) $(nproc) cores" >> "$out" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
parts = [s[k] for k in ("seconds_contacts", "seconds_soft_forces", "seconds_hard_forces", "seconds_integration")]
total = sum(parts)
print(",".join(str(v) for v in [s["n_particles"], s["n_soft"] / s["n_particles"], sys.argv[2], s["soft_nodes_per_body"],
      s["soft_mass_scaling"], s["n_soft"], s["steps"], round(s["wall_seconds"], 1), round(1e3 * s["wall_seconds"] / s["steps"], 4)]
      + [round(p / total, 3) for p in parts]
      + [s["phi"], s["z"], s["eta"], s["mean_sphericity"], s["jammed"], sys.argv[3]]))
PY
tail -1 "$out"
