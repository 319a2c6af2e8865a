#!/usr/bin/env bash
# bench/lammps_compare.sh -- softpack vs LAMMPS, same scene, same machine.
#
#   SOFTPACK=build/softpack bench/lammps_compare.sh
#
# (a) throughput: jammed N=NTP packing (softpack's, exported to CSV), walls fixed,
#     STEPS steps; particle-steps/s = N*STEPS/seconds  (softpack: wall_seconds of
#     its summary.json; LAMMPS: "Loop time"), LAMMPS on 1 and 2 MPI ranks,
#     softpack on 1 and 2 threads.
# (b) gas (phi=0.35) -> jammed at sigma0 = 1 MPa, N in JAM_NS: wall time, steps, phi.
# Writes $RESULTS/lammps_compare.json (default bench/results/lammps_compare.json).
#
# Environment (defaults):
#   SOFTPACK=build/softpack  LMP=lmp  MPIRUN=mpirun
#   STEPS=20000  NTP=5000  JAM_NS="1000 5000"  LMP_NPS="1 2"  JAM_NPS="1"
#   SP_THREADS="1 2"  MU=0.1  SEED=1  MAXSTEPS=2000000
#   RESULTS=bench/results  WORK=$RESULTS/lammps_work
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
MU=${MU:-0.1}
SEED=${SEED:-1}
MAXSTEPS=${MAXSTEPS:-2000000}
RESULTS=${RESULTS:-bench/results}
WORK=${WORK:-$RESULTS/lammps_work}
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
now() { date +%s.%N; }
log() { echo "[lammps_compare] $*" >&2; }

# ----------------------------------------------------------------- softpack side
# prm entries as announced by softpack; fix names here if they differ.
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
      sp_run "$WORK/sp_jam_$n.prm" > "$d/stdout.txt" 2>&1 || log "softpack jam N=$n failed (see $d/stdout.txt)"
      [ -f "$d/summary.json" ] && $PY $LDIR/lmp_results.py softpack "$d/summary.json" "$n" > "$J/sp_jam_$n.json"
    done
    dj="$WORK/sp_jam_$NTP"
    if [ -f "$dj/final.h5" ]; then
      SP_PACK="$WORK/sp_packing"; rm -rf "$SP_PACK"; mkdir -p "$SP_PACK"
      sp_export "$dj/final.h5" "$SP_PACK" > "$SP_PACK/stdout.txt" 2>&1 || log "softpack export failed"
      cp "$dj/summary.json" "$SP_PACK/summary.json"      # domain = final wall positions
      [ -f "$SP_PACK/particles.csv" ] || SP_PACK=""
      for t in $SP_THREADS; do
        d="$WORK/sp_tp_t$t"; rm -rf "$d"; mkdir -p "$d"
        sp_prm "$WORK/sp_tp_t$t.prm" "$d" "$NTP" fixed "$(cd "$dj" && pwd)/final.h5" "$STEPS" "$t"
        log "softpack: throughput N=$NTP steps=$STEPS threads=$t"
        sp_run "$WORK/sp_tp_t$t.prm" > "$d/stdout.txt" 2>&1 || log "softpack throughput t=$t failed"
        [ -f "$d/summary.json" ] && $PY $LDIR/lmp_results.py softpack "$d/summary.json" "$NTP" "$STEPS" > "$J/sp_tp_t$t.json"
      done
    fi
  fi
fi

# ------------------------------------------------------------------ LAMMPS side
lmp_np() {  # NP ARGS...   (1 rank: plain lmp; more: mpirun)
  local np=$1; shift
  if [ "$np" = 1 ]; then "$LMP" "$@"; else "$MPIRUN" -np "$np" "$LMP" "$@"; fi
}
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
      t0=$(now)
      lmp_np "$np" -in $LDIR/compress.in -var lmpdir $LDIR -var data "$g/gas.data" -var out "$d" \
         -var mu "$MU" -var maxsteps "$MAXSTEPS" -log "$d/log.lammps" -screen none \
         || log "LAMMPS jam N=$n np=$np failed (see $d/log.lammps)"
      t1=$(now)
      $PY $LDIR/lmp_results.py compress "$d/log.lammps" "$($PY -c "print($t1 - $t0)")" > "$J/lmp_jam_${n}_np$np.json" \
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
    OMPV=""
    if "$LMP" -h | grep -q 'gran/hooke/history/omp'; then OMPV=1; fi
    for np in $LMP_NPS; do
      d="$WORK/lmp_tp_np$np"; rm -rf "$d"; mkdir -p "$d"
      log "LAMMPS: throughput N=$NTP steps=$STEPS ranks=$np"
      lmp_np "$np" -in $LDIR/throughput.in -var lmpdir $LDIR -var data "$WORK/jammed_$NTP.data" \
         -var steps "$STEPS" -var mu "$MU" -log "$d/log.lammps" -screen none \
         && $PY $LDIR/lmp_results.py throughput "$d/log.lammps" > "$J/lmp_tp_np$np.json" \
         || log "LAMMPS throughput np=$np failed"
    done
    if [ -n "$OMPV" ]; then   # not in Debian's 20220106 build (no OPENMP package)
      d="$WORK/lmp_tp_np1_omp2"; rm -rf "$d"; mkdir -p "$d"
      OMP_NUM_THREADS=2 "$LMP" -sf omp -pk omp 2 -in $LDIR/throughput.in -var lmpdir $LDIR \
         -var data "$WORK/jammed_$NTP.data" -var steps "$STEPS" -var mu "$MU" -log "$d/log.lammps" -screen none \
         && $PY $LDIR/lmp_results.py throughput "$d/log.lammps" > "$J/lmp_tp_np1_omp2.json" || true
    fi
  fi
fi

# ------------------------------------------------------------------------ JSON
LVER=$("$LMP" -h 2>/dev/null | sed -n 's/^Large-scale.*- \(.*\)$/\1/p' | head -1 || true)
$PY - "$J/meta.json" <<PYEOF
import json, os, platform, sys
meta = {"host": platform.node(), "cpus": os.cpu_count(),
        "cpu_model": next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), None),
        "lammps_binary": "$LMP", "lammps_version": "$LVER",
        "lammps_omp_available": bool("${OMPV:-}"),
        "softpack_binary": "$SOFTPACK",
        "throughput": {"N": $NTP, "steps": $STEPS, "packing": "${src:-none}"},
        "compress": {"N": "$JAM_NS".split(), "sigma0": 1e6, "phi0": 0.35, "seed": $SEED, "max_steps": $MAXSTEPS},
        "mu": $MU,
        "ratio_convention": "throughput: softpack/LAMMPS particle-steps/s (>1: softpack faster); "
                            "compress: LAMMPS process wall seconds (whole lmp run incl. chunk overhead) / softpack wall_seconds (>1: softpack faster)",
        "see": "bench/lammps/README.md for every model difference"}
json.dump(meta, open(sys.argv[1], "w"), indent=1)
PYEOF
$PY $LDIR/lmp_results.py assemble "$J" "$RESULTS/lammps_compare.json"
log "wrote $RESULTS/lammps_compare.json"
