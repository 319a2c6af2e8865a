#!/usr/bin/env bash
# bench/lammps_compare.sh -- softpack vs LAMMPS, same scene, same machine.
#
#   SOFTPACK=build/softpack bench/lammps_compare.sh
#
# (a) throughput: the jammed N=NTP packing of softpack's own jam run (exported to
#     CSV; bench/lammps/testdata/jammed_NTP if softpack is absent), walls fixed,
#     STEPS steps.  particle-steps/s = N*STEPS/seconds (softpack: wall_seconds of
#     its summary.json; LAMMPS: "Loop time").  LAMMPS on 1 and 2 MPI ranks, with
#     softpack's exact wall law (walls.in) and with LAMMPS' native fix wall/gran;
#     softpack on 1 and 2 threads.
# (b) gas (phi = 0.35) -> jammed at sigma0 = 1 MPa for N in JAM_NS: wall time,
#     steps, final phi.  Each code generates its own gas (same statistics).
# Writes $RESULTS/lammps_compare.json (default bench/results/lammps_compare.json).
#
# Environment (defaults):
#   SOFTPACK=build/softpack  LMP=lmp  MPIRUN=mpirun
#   STEPS=20000  NTP=5000  JAM_NS="1000 5000"  LMP_NPS="1 2"  JAM_NPS="1"
#   SP_THREADS="1 2"  MU=0.1  SEED=1  MAXSTEPS=2000000  DTFAC=0.2 (both codes)
#   STRESSTEST=wall   LAMMPS jamming stress test: wall | principal (see README)
#   LMP_WALLS="softpack wallgran"   wall implementations timed in (a)
#   REPEAT=3          throughput runs per configuration (the fastest counts; all are listed)
#   IDLE_WAIT=0       seconds to wait for an idle machine before each timing
#   RESULTS=bench/results  WORK=$RESULTS/tmp/lammps_compare
#   SKIP_SOFTPACK=0  SKIP_LAMMPS=0   (1 = skip that side; the JSON keeps what ran)
# Everything softpack-specific is in the "softpack side" block below.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
LDIR=bench/lammps
SOFTPACK=${SOFTPACK:-build/softpack}
LMP=${LMP:-lmp}
MPIRUN=${MPIRUN:-mpirun}
STEPS=${STEPS:-20000}
NTP=${NTP:-5000}
JAM_NS=${JAM_NS:-"1000 5000"}
LMP_NPS=${LMP_NPS:-"1 2"}
JAM_NPS=${JAM_NPS:-"1"}
SP_THREADS=${SP_THREADS:-"1 2"}
LMP_WALLS=${LMP_WALLS:-"softpack wallgran"}
MU=${MU:-0.1}
SEED=${SEED:-1}
MAXSTEPS=${MAXSTEPS:-2000000}
DTFAC=${DTFAC:-0.2}
STRESSTEST=${STRESSTEST:-wall}
IDLE_WAIT=${IDLE_WAIT:-0}
REPEAT=${REPEAT:-3}
RESULTS=${RESULTS:-bench/results}
WORK=${WORK:-$RESULTS/tmp/lammps_compare}
SKIP_SOFTPACK=${SKIP_SOFTPACK:-0}
SKIP_LAMMPS=${SKIP_LAMMPS:-0}

export OMP_NUM_THREADS=1
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

mkdir -p "$WORK/json"
J="$WORK/json"
rm -f "$J"/*.json
PY=python3
log() { echo "[lammps_compare] $*" >&2; }

# CPU busy fraction of the whole machine over 1 s (0..ncpu); other jobs distort timings
busy() { $PY - <<'PYB'
import time
def s():
    v = [int(x) for x in open("/proc/stat").readline().split()[1:]]
    return sum(v), v[3] + v[4]
t0, i0 = s(); time.sleep(1); t1, i1 = s()
import os
print("%.2f" % ((1 - (i1 - i0) / max(1, t1 - t0)) * os.cpu_count()))
PYB
}
is_busy() { $PY -c "import sys; sys.exit(0 if float('$1') > 0.3 else 1)"; }
# timed NAME CMD... : waits (up to IDLE_WAIT s) for an idle machine, runs CMD, and
# writes $J/NAME.timing.json with wall seconds and the machine load around it
timed() {
  local name=$1; shift
  local waited=0 b
  b=$(busy)
  while [ "$waited" -lt "$IDLE_WAIT" ] && is_busy "$b"; do
    sleep 5; waited=$((waited + 6)); b=$(busy)
  done
  local l0 t0 t1 l1 rc=0
  l0=$(cut -d' ' -f1-3 /proc/loadavg); t0=$(date +%s.%N)
  "$@" || rc=$?
  t1=$(date +%s.%N); l1=$(cut -d' ' -f1-3 /proc/loadavg)
  $PY -c "import json,sys; json.dump({'wall_seconds': $t1-$t0, 'rc': $rc, 'busy_cpus_before': $b, 'loadavg_before': '$l0', 'loadavg_after': '$l1', 'waited_s': $waited}, open(sys.argv[1],'w'))" "$J/$name.timing"
  if is_busy "$b"; then log "warning: $b CPUs busy before '$name' (timing may be distorted)"; fi
  return $rc
}

# ----------------------------------------------------------------- softpack side
# prm entries as announced by softpack (plus Safety factor, so both codes use
# the same dt); fix names here if they differ.
sp_prm() {  # FILE OUTDIR N WALLCONTROL INITIALSTATE MAXSTEPS THREADS
  cat > "$1" <<PRM
set Output directory = $2
set Number of threads = $7
subsection Particles
  set Number of particles = $3
  set Seed = $SEED
end
subsection Contact
  set Friction coefficient = $MU
end
subsection Compression
  set Wall control = $4
  set Initial state = $5
end
subsection Time integration
  set Maximum number of steps = $6
  set Safety factor = $DTFAC
end
subsection Output
  set Testing = true
end
PRM
}
sp_run()    { "$SOFTPACK" run "$1"; }                 # PRM   -> OUTDIR/summary.json, OUTDIR/final.h5
sp_export() { "$SOFTPACK" export "$1" "$2"; }         # H5 DIR -> DIR/particles.csv
SP_PACK=""   # directory with particles.csv + summary.json of softpack's jammed NTP packing

if [ "$SKIP_SOFTPACK" != 1 ]; then
  if [ ! -x "$SOFTPACK" ]; then
    log "softpack binary '$SOFTPACK' not found: softpack side skipped (set SOFTPACK=...)"
  else
    JAM_FOR_SP="$JAM_NS"
    case " $JAM_NS " in *" $NTP "*) ;; *) JAM_FOR_SP="$JAM_NS $NTP" ;; esac
    for n in $JAM_FOR_SP; do
      d="$WORK/sp_jam_$n"; rm -rf "$d"; mkdir -p "$d"
      sp_prm "$WORK/sp_jam_$n.prm" "$d" "$n" stress "" "$MAXSTEPS" 1
      log "softpack: jam N=$n"
      timed "sp_jam_$n" sp_run "$WORK/sp_jam_$n.prm" > "$d/stdout.txt" 2>&1 || log "softpack jam N=$n failed (see $d/stdout.txt)"
      if [ -f "$d/summary.json" ]; then
        $PY $LDIR/lmp_results.py softpack "$d/summary.json" --n "$n" --timing "$J/sp_jam_$n.timing" > "$J/sp_jam_$n.json"
      fi
    done
    dj="$WORK/sp_jam_$NTP"
    if [ -f "$dj/final.h5" ]; then
      SP_PACK="$WORK/sp_packing"; rm -rf "$SP_PACK"; mkdir -p "$SP_PACK"
      sp_export "$dj/final.h5" "$SP_PACK" > "$SP_PACK/stdout.txt" 2>&1 || log "softpack export failed"
      cp "$dj/summary.json" "$SP_PACK/summary.json"      # its domain = the final wall positions
      [ -f "$SP_PACK/particles.csv" ] || SP_PACK=""
      for t in $SP_THREADS; do
        sums=()
        for r in $(seq 1 "$REPEAT"); do
          d="$WORK/sp_tp_t$t/r$r"; rm -rf "$d"; mkdir -p "$d"
          sp_prm "$WORK/sp_tp_t$t.r$r.prm" "$d" "$NTP" fixed "$(cd "$dj" && pwd)/final.h5" "$STEPS" "$t"
          log "softpack: throughput N=$NTP steps=$STEPS threads=$t (run $r/$REPEAT)"
          timed "sp_tp_t$t.r$r" sp_run "$WORK/sp_tp_t$t.r$r.prm" > "$d/stdout.txt" 2>&1 || log "softpack throughput t=$t failed"
          [ -f "$d/summary.json" ] && sums+=("$d/summary.json")
        done
        if [ ${#sums[@]} -gt 0 ]; then
          $PY $LDIR/lmp_results.py softpack "${sums[@]}" --n "$NTP" --steps "$STEPS" --timing "$J/sp_tp_t$t.r1.timing" > "$J/sp_tp_t$t.json"
        fi
      done
    fi
  fi
fi

# ------------------------------------------------------------------ LAMMPS side
lmp_np() {  # NP ARGS...   (1 rank: plain lmp; more: mpirun)
  local np=$1; shift
  if [ "$np" = 1 ]; then "$LMP" "$@"; else "$MPIRUN" -np "$np" "$LMP" "$@"; fi
}
OMPV=""
src=""
if [ "$SKIP_LAMMPS" != 1 ]; then
  command -v "$LMP" > /dev/null || { log "no LAMMPS binary '$LMP'"; exit 1; }
  # (b) compression from a gas (own RSA generator, same statistics as softpack's)
  for n in $JAM_NS; do
    g="$WORK/lmp_gas_$n"
    $PY $LDIR/gen_gas.py "$g" --n "$n" --seed "$SEED" --phi 0.35 >&2
    $PY $LDIR/csv_to_data.py "$g/particles.csv" "$g/summary.json" "$g/gas.data" >&2
    for np in $JAM_NPS; do
      d="$WORK/lmp_jam_${n}_np$np"; rm -rf "$d"; mkdir -p "$d"
      log "LAMMPS: jam N=$n ranks=$np"
      timed "lmp_jam_${n}_np$np" lmp_np "$np" -in $LDIR/compress.in -var lmpdir $LDIR -var data "$g/gas.data" \
         -var out "$d" -var mu "$MU" -var maxsteps "$MAXSTEPS" -var dtfac "$DTFAC" -var stresstest "$STRESSTEST" \
         -log "$d/log.lammps" -screen none \
         || log "LAMMPS jam N=$n np=$np failed (see $d/log.lammps)"
      $PY $LDIR/lmp_results.py compress "$d/log.lammps" --timing "$J/lmp_jam_${n}_np$np.timing" > "$J/lmp_jam_${n}_np$np.json" \
         || rm -f "$J/lmp_jam_${n}_np$np.json"
    done
  done

  # (a) throughput on the jammed packing: softpack's if we have it, else a LAMMPS one
  if [ -n "$SP_PACK" ]; then
    pack="$SP_PACK"; src="softpack jam N=$NTP (exported final.h5)"
  elif [ -f "$LDIR/testdata/jammed_$NTP/particles.csv" ]; then
    pack="$LDIR/testdata/jammed_$NTP"; src="bench/lammps/testdata/jammed_$NTP (LAMMPS compress.in)"
  elif [ -f "$WORK/lmp_jam_${NTP}_np1/final.dump" ]; then
    pack="$WORK/lmp_pack_$NTP"; src="this run's LAMMPS jam N=$NTP"
    $PY $LDIR/dump_to_csv.py "$WORK/lmp_jam_${NTP}_np1/final.dump" "$pack" >&2
  else
    log "no jammed N=$NTP packing available for the throughput run"; pack=""
  fi
  if [ -n "$pack" ]; then
    $PY $LDIR/csv_to_data.py "$pack/particles.csv" "$pack/summary.json" "$WORK/jammed_$NTP.data" >&2
    if "$LMP" -h | grep -q 'gran/hooke/history/omp'; then OMPV=1; fi
    for w in $LMP_WALLS; do
      sfx=""; [ "$w" = softpack ] || sfx="_$w"
      for np in $LMP_NPS; do
        d="$WORK/lmp_tp_np$np$sfx"; rm -rf "$d"; mkdir -p "$d"
        logs=()
        for r in $(seq 1 "$REPEAT"); do
          log "LAMMPS: throughput N=$NTP steps=$STEPS ranks=$np walls=$w (run $r/$REPEAT)"
          timed "lmp_tp_np$np$sfx.r$r" lmp_np "$np" -in $LDIR/throughput.in -var lmpdir $LDIR \
             -var data "$WORK/jammed_$NTP.data" -var steps "$STEPS" -var mu "$MU" -var dtfac "$DTFAC" \
             -var walls "$w" -log "$d/log.r$r.lammps" -screen none \
             && logs+=("$d/log.r$r.lammps") || log "LAMMPS throughput np=$np walls=$w failed"
        done
        if [ ${#logs[@]} -gt 0 ]; then
          $PY $LDIR/lmp_results.py throughput "${logs[@]}" --timing "$J/lmp_tp_np$np$sfx.r1.timing" > "$J/lmp_tp_np$np$sfx.json"
        fi
      done
      if [ -n "$OMPV" ]; then   # not in Debian's 20220106 build (no OPENMP package)
        d="$WORK/lmp_tp_np1_omp2$sfx"; rm -rf "$d"; mkdir -p "$d"
        OMP_NUM_THREADS=2 timed "lmp_tp_np1_omp2$sfx" "$LMP" -sf omp -pk omp 2 -in $LDIR/throughput.in -var lmpdir $LDIR \
           -var data "$WORK/jammed_$NTP.data" -var steps "$STEPS" -var mu "$MU" -var dtfac "$DTFAC" -var walls "$w" \
           -log "$d/log.lammps" -screen none \
           && $PY $LDIR/lmp_results.py throughput "$d/log.lammps" --timing "$J/lmp_tp_np1_omp2$sfx.timing" > "$J/lmp_tp_np1_omp2$sfx.json" || true
      fi
    done
  fi
fi

# ------------------------------------------------------------------------ JSON
LVER=$("$LMP" -h 2>/dev/null | sed -n 's/^Large-scale.*Simulator - //p' | head -1 || true)
$PY - "$J/meta.json" <<PYEOF
import json, os, platform, sys, time
meta = {"date": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "host": platform.node(), "cpus": os.cpu_count(),
        "cpu_model": next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), None),
        "lammps_binary": "$LMP", "lammps_version": "$LVER", "lammps_omp_available": bool("$OMPV"),
        "softpack_binary": "$SOFTPACK",
        "throughput": {"N": $NTP, "steps": $STEPS, "packing": "$src", "lammps_walls": "$LMP_WALLS".split()},
        "compress": {"N": [int(n) for n in "$JAM_NS".split()], "sigma0": 1e6, "phi0": 0.35, "seed": $SEED,
                     "max_steps": $MAXSTEPS, "lammps_stress_test": "$STRESSTEST"},
        "mu": $MU, "safety_factor": $DTFAC,
        "ratio_convention": "throughput: softpack/LAMMPS particle-steps/s (>1: softpack faster); "
                            "compress: LAMMPS wall seconds of the whole lmp run / softpack wall_seconds (>1: softpack faster)",
        "see": "bench/lammps/README.md for every model difference"}
json.dump(meta, open(sys.argv[1], "w"), indent=1)
PYEOF
$PY $LDIR/lmp_results.py assemble "$J" "$RESULTS/lammps_compare.json"
log "wrote $RESULTS/lammps_compare.json"
