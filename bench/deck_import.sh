#!/usr/bin/env bash
# Wall time of `fowtsim import` on the r-test deck 5MW_OC4Semi_WSt_WavesWN (issue #23: under 1 s),
# best of N. Speed is measured here, not asserted in a test (a sanitizer build is several times slower).
#   bench/deck_import.sh [FOWTSIM] [N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${1:-$root/build/bin/fowtsim}
n=${2:-5}
deck=$root/data/openfast_r_test/5MW_OC4Semi_WSt_WavesWN/5MW_OC4Semi_WSt_WavesWN.fst
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
best=
for _ in $(seq "$n"); do
  t0=$(date +%s.%N)
  "$cli" import "$deck" -o "$out/case.yaml" --allow rigid_blades,rigid_drivetrain,fixed_yaw,quasi_steady_airfoils,excitation_state_space,first_order_waves >/dev/null 2>&1
  t=$(echo "$(date +%s.%N) - $t0" | bc)
  if [[ -z $best ]] || (( $(echo "$t < $best" | bc) )); then best=$t; fi
done
echo "fowtsim import of 5MW_OC4Semi_WSt_WavesWN: best of $n: ${best} s wall"
