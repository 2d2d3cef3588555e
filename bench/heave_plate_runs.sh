#!/usr/bin/env bash
# Speed of the heave-plate study's coupled runs (issue #9, cases/heave_plate_study/): design 3 with
# the floating DTU 10 MW at the site, operating and parked, 300 s each on one core, three times
# each, interleaved (the machine's speed moves by ~10 % from minute to minute). Its upper pontoons
# sit 1.8 m above the SWL, awash on most crests: their strips integrate their submerged volume at
# every evaluation (hydro/strip_wetting.hpp), the cost this measures with the rotor's BEM.
#   bench/heave_plate_runs.sh            (needs build/bin/fowtsim: make build)
set -euo pipefail
cd "$(dirname "$0")/.."
F=build/bin/fowtsim
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
wall() {  # wall seconds of one command
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.2f", b - a}'
}
t_end=300
dt=0.025  # the cases' own step
for k in 1 2 3; do
  for c in operational parked; do
    w=$(wall "$F" run "cases/heave_plate_study/design3_$c.yaml" -o "$T" --quiet --set simulation.t_end=$t_end)
    awk -v c="$c" -v w="$w" -v te="$t_end" -v dt="$dt" \
      'BEGIN{printf "design 3 %-11s %6.2f s wall for %d s: %5.1f x real time, %.3f ms per step (dt %.3f s)\n", c, w, te, te / w, 1000 * w / (te / dt), dt}'
  done
done
