#!/usr/bin/env bash
# Speed of `fowtsim sweep` (issue #9): (1) linear screening of 100 parametric semis (the OC4 platform
# from platform.semi parameters: heave-plate diameter x column diameter, 10 x 10; 60 frequencies in
# one heading, the drag linearised for a JONSWAP sea) on one core; (2) time-domain throughput:
# 16 designs of 300 s in a JONSWAP sea with 1 and 2 threads, three times (the machine's speed varies
# from minute to minute), and the machine's own ceiling: two independent one-thread sweeps of 8
# designs each at once against one alone (no shared process, so what they lose is the machine's).
#   bench/sweep_scaling.sh            (needs build/bin/fowtsim: make build)
set -euo pipefail
cd "$(dirname "$0")/.."
F=build/bin/fowtsim
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cat > "$T/base.yaml" <<YAML
fowtsim: 1
environment: {water_depth: 200, waves: [{type: jonswap, hs: 6, tp: 10, direction_deg: 0}]}
platform: $PWD/cases/oc4/oc4_platform_generated.yaml
mooring: $PWD/cases/oc4/oc4_mooring.yaml
simulation: {dt: 0.05, t_end: 300, ramp: {type: half_cosine, duration: 20}}
linear: {frequencies_hz: {min: 0.005, max: 0.3, n: 60}, headings_deg: [0]}
outputs: {channels: [Time, PtfmSurge, PtfmHeave, PtfmPitch, FAIRTEN1]}
YAML
cat > "$T/linear100.yaml" <<YAML
fowtsim_sweep: 1
base: base.yaml
parameters:
  - {name: plate_d, set: platform.semi.offset_columns.base.diameter, values: [20, 21, 22, 23, 24, 25, 26, 27, 28, 29]}
  - {name: column_d, set: platform.semi.offset_columns.diameter, values: [10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5]}
stages: {linear: {}}
YAML
cat > "$T/td16.yaml" <<YAML
fowtsim_sweep: 1
base: base.yaml
parameters:
  - {name: plate_d, set: platform.semi.offset_columns.base.diameter, values: [22, 24, 26, 28]}
  - {name: column_d, set: platform.semi.offset_columns.diameter, values: [11, 11.5, 12, 12.5]}
stages: {time_domain: {start: 50}}
YAML
cat > "$T/td8.yaml" <<YAML
fowtsim_sweep: 1
base: base.yaml
parameters:
  - {name: plate_d, set: platform.semi.offset_columns.base.diameter, values: [22, 24, 26, 28]}
  - {name: column_d, set: platform.semi.offset_columns.diameter, values: [11, 12]}
stages: {time_domain: {start: 50}}
YAML
wall() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.2f", b - a}'; }
lin=$(wall "$F" sweep "$T/linear100.yaml" -o "$T/l1" --threads 1)
echo "linear screening, 100 designs, 1 thread: ${lin} s wall ($(awk -v a="$lin" 'BEGIN{printf "%.3f", a / 100}') s per design)"
grep -c ",linear,ok," "$T/l1/summary.csv" | sed 's/^/  designs ok: /'
for rep in 1 2 3; do
  rm -rf "$T/t1" "$T/t2"
  t1=$(wall "$F" sweep "$T/td16.yaml" -o "$T/t1" --threads 1)
  t2=$(wall "$F" sweep "$T/td16.yaml" -o "$T/t2" --threads 2)
  echo "time domain, 16 designs x 300 s: 1 thread ${t1} s, 2 threads ${t2} s: speed-up $(awk -v a="$t1" -v b="$t2" 'BEGIN{printf "%.2f", a / b}')"
  cmp -s "$T/t1/summary.csv" "$T/t2/summary.csv" && echo "  summaries identical" || echo "  SUMMARIES DIFFER"
done
for rep in 1 2; do
  rm -rf "$T/p0" "$T/p1" "$T/p2"
  one=$(wall "$F" sweep "$T/td8.yaml" -o "$T/p0" --threads 1)
  t0=$(date +%s.%N)
  "$F" sweep "$T/td8.yaml" -o "$T/p1" --threads 1 > /dev/null & "$F" sweep "$T/td8.yaml" -o "$T/p2" --threads 1 > /dev/null & wait
  both=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.2f", b - a}')
  echo "machine ceiling: one 8-design sweep ${one} s, two at once ${both} s: $(awk -v a="$one" -v b="$both" 'BEGIN{printf "%.2f", 2 * a / b}')x"
done
