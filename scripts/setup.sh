#!/usr/bin/env bash
# Installs softpack's dependencies (Debian packages, idempotent) and builds it in ./build.
# Usage: scripts/setup.sh [Release|Debug]   (environment: BUILD_DIR, default build)
set -euo pipefail
cd "$(dirname "$0")/.."
build_type="${1:-Release}"
build_dir="${BUILD_DIR:-build}"

packages=(cmake g++ make libdeal.ii-dev libeigen3-dev libboost-graph-dev numdiff perl
          python3-matplotlib python3-h5py python3-numpy)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "softpack setup: installing ${missing[*]}"
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

mkdir -p "$build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" > "$build_dir/configure.log" 2>&1 \
  || { cat "$build_dir/configure.log"; exit 1; }
cmake --build "$build_dir" -j"$(nproc)"
