#!/usr/bin/env bash
# Wall time and parallel efficiency of the twin-hull seakeeping studies of issue #10, run as a user
# runs them with `fowtsim sweep`:
#   rao:  the regular-wave RAO study, 7 headings x 7 wavelengths, 400 s each (rao_study.yaml);
#   seas: the ITTC sea states SS4, SS5, SS6 x 7 headings, 3660 s each (sea_states.yaml).
# Each whole study with 2 threads, and the first heading's designs (7 RAO runs, 3 sea states) with 1
# thread; efficiency = (t1 per run) / (2 x t2 per run).
#   bench/seakeeping_studies.sh [rao|seas|all] [full|quick]      (needs build/bin/fowtsim: make build)
# quick: the sea-state runs are cut to 900 s and the full study's wall times scaled from them (the
# cost per simulated second is constant after the set-up, which is part of what is timed).
# Run it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/.."
F=$PWD/build/bin/fowtsim
what=${1:-all}
mode=${2:-full}
S=$PWD/cases/twin_hull/seakeeping
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
wall() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null 2>&1; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b - a}'; }
# study NAME FILE(2 threads) RUNS2 FILE(1 thread) RUNS1 SCALE: SCALE = full simulated time / timed one
study() {
  local name=$1 f2=$2 n2=$3 f1=$4 n1=$5 scale=$6 t1 t2
  t2=$(wall "$F" sweep "$f2" -o "$T/$name-2" --threads 2)
  t1=$(wall "$F" sweep "$f1" -o "$T/$name-1" --threads 1)
  awk -v n="$name" -v r2="$n2" -v r1="$n1" -v s="$scale" -v a="$t1" -v b="$t2" 'BEGIN{
    per1 = a / r1; per2 = b / r2;
    printf "%s\n", n;
    printf "  2 threads, %d runs: %7.1f s wall -> full study %7.1f s\n", r2, b, b * s;
    printf "  1 thread,  %d runs: %7.1f s wall (%.2f s per run) -> full study %7.1f s\n", r1, a, per1, per1 * r2 * s;
    printf "  speed-up %.2f, parallel efficiency %.0f %%\n", per1 / per2, 50 * per1 / per2 }'
  if [ "$n1" = "$n2" ]; then
    cmp -s <(grep -v '^#' "$T/$name-1/summary.csv") <(grep -v '^#' "$T/$name-2/summary.csv") \
      && echo "  summaries identical" || echo "  SUMMARIES DIFFER"
  fi
}
# A copy of a study with its base and heading values replaced (quick mode).
variant() {  # SRC DST HEADINGS [T_END]
  sed -e "s|^base: |base: $S/|" -e "s|values: \[0, 30, 60, 90, 120, 150, 180\]|values: $3|" "$1" > "$2"
  if [ -n "${4:-}" ]; then printf '  - {name: t_end_s, set: simulation.t_end, values: [%s]}\n' "$4" > "$T/p"; sed -i "/^stages:/e cat $T/p" "$2"; fi
}
H7="[0, 30, 60, 90, 120, 150, 180]"
if [ "$what" != seas ]; then
  variant "$S/rao_study.yaml" "$T/rao1.yaml" "[0]"
  study "RAO study (7 headings x 7 frequencies x 400 s)" "$S/rao_study.yaml" 49 "$T/rao1.yaml" 7 1
fi
if [ "$what" != rao ]; then
  if [ "$mode" = quick ]; then
    variant "$S/sea_states.yaml" "$T/seas2.yaml" "$H7" 900
    variant "$S/sea_states.yaml" "$T/seas1.yaml" "[0]" 900
    study "sea states (3 ITTC x 7 headings x 3660 s; timed at 900 s)" "$T/seas2.yaml" 21 "$T/seas1.yaml" 3 "$(awk 'BEGIN{print 3660/900}')"
  else
    variant "$S/sea_states.yaml" "$T/seas1.yaml" "[0]"
    study "sea states (3 ITTC x 7 headings x 3660 s)" "$S/sea_states.yaml" 21 "$T/seas1.yaml" 3 1
  fi
fi
