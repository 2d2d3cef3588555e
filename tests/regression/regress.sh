#!/usr/bin/env bash
# Refactor guard: runs the regression set (cases.txt) with the fowtsim of a reference commit and
# with the working tree's, and compares every output (compare.py: 1e-10 relative, clock readings
# left out). Exit 0 when every figure agrees.
#   tests/regression/regress.sh [REF]      REF: a commit (default: HEAD, i.e. the uncommitted change)
# Environment: BUILD (the working tree's build folder, default build), JOBS.
# The reference is built once per commit in build-regress/<sha>/ (git worktree, Release).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
ref=${1:-HEAD}
sha=$(git rev-parse --short=12 "$ref")
jobs=${JOBS:-$(nproc)}
build=${BUILD:-build}
gen=$(command -v ninja >/dev/null && echo "-G Ninja" || true)
# ccache, when the machine has it, shares the compiled objects between the reference and the tree.
launcher=$(command -v ccache >/dev/null && echo "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache" || true)
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
work="$root/build-regress"
src="$work/$sha/src" refbuild="$work/$sha/build"
mkdir -p "$work"
if [[ ! -x $refbuild/bin/fowtsim ]]; then
  [[ -d $src ]] || git worktree add --detach "$src" "$sha" >/dev/null
  cmake -S "$src" -B "$refbuild" $gen $launcher -DCMAKE_BUILD_TYPE=Release -DFOWT_BUILD_BENCH=OFF >/dev/null
  cmake --build "$refbuild" -j"$jobs" --target fowtsim discon_baseline_test
fi
[[ -f $build/CMakeCache.txt ]] || cmake -S . -B "$build" $gen -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$jobs" --target fowtsim discon_baseline_test
# Both sets load the test DISCON library, each its own commit's build of it, from one path: the
# library's path is a --set value of the case, so it is in the case hash of every output's title.
lib="$work/discon/libdiscon_baseline_test.so"
mkdir -p "$work/discon"
cp --remove-destination "$refbuild/lib/libdiscon_baseline_test.so" "$lib"
echo "reference $sha:"
tests/regression/run_cases.sh "$refbuild/bin/fowtsim" "$work/out-$sha" "$lib"
cp --remove-destination "$root/$build/lib/libdiscon_baseline_test.so" "$lib"
echo "working tree:"
tests/regression/run_cases.sh "$build/bin/fowtsim" "$work/out-tree" "$lib"
python3 tests/regression/compare.py "$work/out-$sha" "$work/out-tree"
