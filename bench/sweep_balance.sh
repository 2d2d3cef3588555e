#!/usr/bin/env bash
# Load balance of `fowtsim sweep` on 2 MPI ranks (issue #28 item 2): a heterogeneous study of the
# NREL 5 MW on OC4 at rated wind in a JONSWAP sea, 10 designs of very different cost (t_end 60 s to
# 1200 s: 4260 s of simulated time in all, long and short designs alternating, the static split's
# worst case: design i to rank i mod 2 gives rank 0 3900 s and rank 1 360 s), run
#   (1) in one process on one thread (T1, the reference),
#   (2) under mpirun -np 2 with the static split (--schedule static),
#   (3) under mpirun -np 2 with rank 0's work queue (--schedule dynamic, largest t_end first),
# with the wall times, the parallel efficiency T1 / (2 T2), each rank's busy time, and a check that
# the three summaries are byte-identical.
#   bench/sweep_balance.sh            (needs build/bin/fowtsim built with MPI, and mpirun)
set -euo pipefail
cd "$(dirname "$0")/.."
F=$PWD/build/bin/fowtsim
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cat > "$T/balance.yaml" <<YAML
fowtsim_sweep: 1
base: $PWD/cases/oc4_5mw/rated_jonswap.yaml
parameters:
  - {name: t_end, set: simulation.t_end}
designs: table
table: [[1200], [60], [600], [60], [1200], [120], [300], [60], [600], [60]]
stages: {time_domain: {start: 30, channels: [PtfmPitch, TwrBsMyt, FAIRTEN2]}}
YAML
# --bind-to none: the ranks may move between the cores as the one process does (mpirun binds rank k to
# core k by default, which on a machine shared with other work ties each rank to one busy core).
MPIRUN="mpirun --oversubscribe --allow-run-as-root --bind-to none -np 2"
# wall time of a command; its CPU time (user + sys of it and its children) in $T/cpu
wall() {
  local t0 t1
  t0=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$T/cpu" "$@" > "$T/log" 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
cpu() { awk '{printf "%.1f s CPU", $1 + $2}' "$T/cpu"; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
t1=$(wall "$F" sweep "$T/balance.yaml" -o "$T/one" --threads 1)
echo "1 process, 1 thread:    ${t1} s ($(cpu))"
ts=$(wall $MPIRUN "$F" sweep "$T/balance.yaml" -o "$T/static" --threads 1 --schedule static)
echo "2 ranks, static split:  ${ts} s ($(cpu))  efficiency T1/(2 T2) $(echo "scale=1; 100 * $t1 / (2 * $ts)" | bc) %"
grep -h "^rank [01]: " "$T/log" || true   # each rank's own wall time (its busy time)
td=$(wall $MPIRUN "$F" sweep "$T/balance.yaml" -o "$T/dynamic" --threads 1 --schedule dynamic)
echo "2 ranks, work queue:    ${td} s ($(cpu))  efficiency T1/(2 T2) $(echo "scale=1; 100 * $t1 / (2 * $td)" | bc) %"
grep -h "all ranks:" "$T/log" || true
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
cmp "$T/one/summary.csv" "$T/static/summary.csv" && cmp "$T/one/summary.csv" "$T/dynamic/summary.csv" && echo "summaries identical"
