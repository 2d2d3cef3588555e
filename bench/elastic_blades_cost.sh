#!/usr/bin/env bash
# Cost of the elastic blades (issue #27, rotor.blades: {model: elastic}): the land-based NREL 5 MW
# at 11.4 m/s (cases/nrel5mw_fixed/steady_11p4mps.yaml) with rigid and with elastic blades,
# interleaved, N runs of T seconds: the run summary's Newton iterations per step and the CPU time
# (user + sys), and with VALGRIND=1 the instructions per step from callgrind (load-independent:
# the difference of a T and a 2T run over the T seconds' steps, so the set-up cancels).
#   bench/elastic_blades_cost.sh [FOWTSIM] [N] [T_END]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${1:-$root/build/bin/fowtsim}
n=${2:-3}
t_end=${3:-60}
kase=$root/cases/nrel5mw_fixed/steady_11p4mps.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for i in $(seq 1 "$n"); do
  for m in rigid elastic; do
    /usr/bin/time -f "%U %S" -o "$out/time_$m" "$cli" run "$kase" --set "rotor.blades={model: $m, n_nodes: 17}" \
      --set simulation.t_end="$t_end" -q -o "$out/$m$i"
    steps=$(sed -n 's/^steps: //p' "$out/$m$i/steady_11p4mps.sum.txt")
    newton=$(sed -n 's/^newton_iterations: //p' "$out/$m$i/steady_11p4mps.sum.txt")
    read -r u s <"$out/time_$m"
    /usr/bin/python3 -c "import sys; m,st,nw,u,s=sys.argv[1],*map(float,sys.argv[2:6]); print(f'run {sys.argv[6]} {m:8s}: {nw/st:.2f} Newton iterations a step, CPU {u+s:.2f} s')" \
      "$m" "$steps" "$newton" "$u" "$s" "$i"
  done
done
if [[ ${VALGRIND:-0} == 1 ]]; then
  for m in rigid elastic; do
    ir=()
    for t in 10 20; do
      valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$cli" run "$kase" --set "rotor.blades={model: $m, n_nodes: 17}" \
        --set simulation.t_end=$t -q -o "$out/cg_$m$t" 2>"$out/cg.log"
      ir+=("$(sed -n 's/.*Collected : //p' "$out/cg.log")")
    done
    echo "$m: $(( (ir[1] - ir[0]) / 400 )) instructions a step (400 steps of 25 ms)"
  done
fi
