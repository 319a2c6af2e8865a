#!/usr/bin/env bash
# Copies what the last ctest run produced into the reference outputs tests/<area>/<name>.output.
# Review every change with `git diff tests/` before committing: a reference is what the code
# printed, checked by a person, never edited by hand.
# Usage: scripts/refresh_reference_outputs.sh [build dir] [name regex]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"; pattern="${2:-.}"
for out in "$build"/tests/*/*.release/output; do
  dir=$(dirname "$out"); area=$(basename "$(dirname "$dir")"); name=$(basename "$dir" .release)
  [[ "$area/$name" =~ $pattern ]] || continue
  [ -f "tests/$area/$name.output" ] || continue
  if ! cmp -s "$out" "tests/$area/$name.output"; then
    cp "$out" "tests/$area/$name.output"; echo "updated tests/$area/$name.output"
  fi
done
