#!/usr/bin/env bash
# framework/external_project, framework/step-6, framework/step-7 and framework/step-8: configure and build a project of its own
# against the install of framework/install, run it, and compare its output with the reviewed one
# (numdiff, as deal_ii_pickup_tests does).
# Usage: build_against_install.sh NAME PROJECT_DIR PREFIX BUILD_TYPE EXPECTED NUMDIFF [SOFTPACK SNAPSHOT | PRM]
#   NAME external_project: runs `app PREFIX`;
#   NAME step-6: exports SNAPSHOT with SOFTPACK (the installed one), runs `step-6 network`;
#   NAME step-7: runs `step-7 PRM` (a shortened single grain);
#   NAME step-8: runs `step-8 PRM step-8.csv 1` (a shortened mixture, one cycle).
set -euo pipefail
name=$1 project=$2 prefix=$3 build_type=$4 expected=$5 numdiff=$6 softpack=${7:-} snapshot=${8:-}
unset SOFTPACK_SCRIPTS_DIR
rm -rf build output network run step-7-runs step-8-run
cmake -S "$project" -B build -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE="$build_type" > configure.log 2>&1 \
  || { cat configure.log; exit 1; }
cmake --build build -j1 > build.log 2>&1 || { cat build.log; exit 1; }
case "$name" in
  external_project)
    # In a folder of its own: the program reads prm/hard_discs.prm, whose Output directory
    # 'output/hard_discs' must not be refused for the file 'output' this script writes.
    mkdir -p run && (cd run && ../build/app "$prefix") > output 2>&1 ;;
  step-6)
    "$softpack" export "$snapshot" network > export.log 2>&1 || { cat export.log; exit 1; }
    build/step-6 network step-6.csv > output 2>&1 ;;
  step-7)
    build/step-7 "$7" step-7.csv > output 2>&1 || { cat output; exit 1; } ;;
  step-8)
    # One cycle after the first compression.
    build/step-8 "$7" step-8.csv 1 > output 2>&1 || { cat output; exit 1; } ;;
  *) echo "unknown test $name"; exit 2 ;;
esac
cat output
"$numdiff" -a 1e-6 -r 1e-8 -s ' \t\r\n=,:;<>[](){}^' "$expected" output > diff 2>&1 || { cat diff; exit 1; }
