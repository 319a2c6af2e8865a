#!/usr/bin/env bash
# framework/install: `cmake --install` of the build tree into a fresh prefix, then checks of what
# is there: the layout, the RPATH, and the installed executable run from the prefix, its
# `analyse` drawing the figures with the installed scripts.
# Usage: install.sh CMAKE BUILD_DIR SOURCE_DIR PREFIX BINDIR LIBDIR INCLUDEDIR DATADIR SNAPSHOT
set -euo pipefail
cmake=$1 build=$2 src=$3 prefix=$4 bindir=$5 libdir=$6 includedir=$7 datadir=$8 snapshot=$9
unset SOFTPACK_SCRIPTS_DIR
failed=0
fail() { echo "FAILED: $*"; failed=1; }

rm -rf "$prefix"
"$cmake" --install "$build" --prefix "$prefix" > install.log

for f in "$bindir/softpack" "$libdir/libsoftpack.so" \
         "$libdir/cmake/softpack/softpackConfig.cmake" "$libdir/cmake/softpack/softpackConfigVersion.cmake" \
         "$libdir/cmake/softpack/softpackTargets.cmake"; do
  [ -e "$prefix/$f" ] && echo "installed: $f" || fail "$f not installed"
done
# Every header, parameter file and script of the source tree, and nothing else.
same() { diff <(cd "$1" && find . -name "$3" | sort) <(cd "$2" && find . -type f | sort) > /dev/null; }
same "$src/include/softpack" "$prefix/$includedir/softpack" '*.h' && echo "installed: every header" || fail "headers differ"
same "$src/prm" "$prefix/$datadir/softpack/prm" '*.prm' && echo "installed: every prm file" || fail "prm files differ"
same "$src/scripts" "$prefix/$datadir/softpack/scripts" '*.py' && echo "installed: every python script" || fail "scripts differ"

# RPATH: the executable finds the installed library (not the build tree's), and neither names the build tree.
loaded=$(ldd "$prefix/$bindir/softpack" | awk '/libsoftpack\.so/ {print $3}')
[ -n "$loaded" ] && [ "$(realpath "$loaded")" = "$(realpath "$prefix/$libdir/libsoftpack.so")" ] \
  && echo "rpath: bin/softpack loads the installed libsoftpack.so" \
  || fail "bin/softpack does not load $prefix/$libdir/libsoftpack.so: $(ldd "$prefix/$bindir/softpack" | grep softpack)"
for f in "$bindir/softpack" "$libdir/libsoftpack.so"; do
  readelf -d "$prefix/$f" | grep -E 'R(UN)?PATH' | grep -q "$build" && fail "$f has the build tree in its RPATH" || true
done

# The installed executable, run outside both trees on an installed parameter file.
cd "$(mktemp -d)"
"$prefix/$bindir/softpack" --validate "$prefix/$datadir/softpack/prm/hard_discs.prm" > validate.log 2>&1 \
  && echo "runs: softpack --validate share/softpack/prm/hard_discs.prm" || { cat validate.log; fail "softpack --validate"; }
"$prefix/$bindir/softpack" export "$snapshot" network > export.log 2>&1 \
  && "$prefix/$bindir/softpack" analyse --particles network/particles.csv --contacts network/contacts.csv \
       -o analysis > analyse.log 2>&1 || { cat export.log analyse.log; fail "softpack export + analyse"; }
if /usr/bin/python3 -c 'import matplotlib' 2> /dev/null; then
  grep -q '^figures: analysis/cell_order_distribution.png' analyse.log && [ -s analysis/cell_order_distribution.png ] \
    && echo "runs: softpack analyse, figures drawn by the installed scripts" || { cat analyse.log; fail "no figures"; }
else
  echo "runs: softpack analyse (figures not checked: /usr/bin/python3 has no matplotlib)"
fi
rm -rf "$PWD"
exit $failed
