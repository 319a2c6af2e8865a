#!/usr/bin/env bash
# softpack under AddressSanitizer and UndefinedBehaviorSanitizer: a Debug build in
# build-sanitize/ (-fsanitize=address,undefined -fno-omit-frame-pointer), then the fast tests.
# Any report ends its test with a non-zero status, so the run is clean only if every test passes.
# Usage: scripts/sanitize.sh [ctest arguments...]   (environment: BUILD_DIR, default build-sanitize;
#        JOBS, default 2; SANITIZE_TESTS and SANITIZE_EXCLUDE, ctest -R and -E regexes replacing
#        the fast selection below)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build-sanitize}"
jobs="${JOBS:-2}"

# Only softpack is instrumented: deal.II, Trilinos, TBB, Boost, HDF5 and Open MPI are Debian's
# shared libraries, built without sanitizers. ASan still sees every allocation and every access
# made by softpack's code (its own and the templates it instantiates from deal.II's headers).
# -fno-sanitize-recover: undefined behaviour aborts the test instead of printing and going on.
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
mkdir -p "$build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" > "$build_dir/configure.log" 2>&1 \
  || { cat "$build_dir/configure.log"; exit 1; }
start=$(date +%s)
cmake --build "$build_dir" -j"$jobs"
built=$(date +%s)
echo "sanitize: build $((built - start)) s"

# LeakSanitizer stays on (ASan's default): softpack starts MPI only under mpirun, and the
# uninstrumented deal.II, TBB, HDF5 and Trilinos allocations it makes were all freed or still
# reachable at exit in the runs measured (no leak report). Should a library's allocation at load
# time ever be reported, suppress that library in a suppressions file rather than turning leak
# checks off. The one exception: a rank of an mpirun (tests/sweep/mpi) turns it off for itself
# (__lsan_is_turned_off in source/base/mpi.cc), because Open MPI unloads its components in
# MPI_Finalize and their allocations are then reported from unnamed modules, which no
# suppression can match; ASan's other checks stay on there.
# abort_on_error / halt_on_error: a report makes the test fail. The forked cases of
# tests/fuzz/inputs get more time (SOFTPACK_FUZZ_TIMEOUT): the Debug build with ASan runs a
# case several times slower; they end with _exit, so LeakSanitizer checks only the cases that
# run the executable.
# allocator_may_return_null: a damaged snapshot can make libhdf5 ask for 2^63 bytes; as in the
# Release build, malloc then returns null and HDF5 reports an error that softpack turns into one
# line, where ASan's default would abort. scripts/asan.supp: reports from inside libhdf5.
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:allocator_may_return_null=1:suppressions=$PWD/scripts/asan.supp:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
export SOFTPACK_FUZZ_TIMEOUT="${SOFTPACK_FUZZ_TIMEOUT:-120}"

# The fast tests, by measurement (doc/performance.md, "Sanitizers"): those that take at most about
# 4 min each in this build (21 s to 2 min in Release), 33 tests in about 14 min on 2 shared cores.
# Left out: the long runs (soft contacts, the mixtures, the packing physics, the restarts, the
# sweeps, tutorials step-3 and step-5), 1-3 min each in Release and about ten times that here;
# the sweeps on MPI ranks (mpi/sweep_*, 2-4 min each here) were run clean, mpi/run_refused (MPI
# started and finished under mpirun, a few seconds) is in;
# they exercise the solvers and readers that the fast tests run. Also left out, though they run
# clean under the sanitizers: three tests whose reference output is a Release build's to a
# precision that a build at -O0 does not reproduce: without optimisation GCC fuses no multiply-adds
# in the soft-force kernel (0 FMA instructions against 840 in Release), which moves the explicit
# single grain by 4e-5 (soft/single_grain, and quasistatic/implicit_solver, which compares with
# it and prints one more Newton residual, 8e-13), and the unstable run of
# input/single_grain_unstable_step to other values after its blow-up.
fast="${SANITIZE_TESTS:-^(validate/|dem/contact_mechanics|run/compression_small|input/|material/|soft/(soft_body_template|locking)|analysis/|fuzz/|tutorials/step-(1|2|4)\.|mpi/run_refused)}"
not_here="${SANITIZE_EXCLUDE:-^input/single_grain_unstable_step}"
cd "$build_dir"
ctest -j"$jobs" --output-on-failure -R "$fast" -E "$not_here" "$@"
echo "sanitize: tests $(( $(date +%s) - built )) s"
