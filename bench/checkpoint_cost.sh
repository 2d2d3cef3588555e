#!/usr/bin/env bash
# Cost of checkpoints (issue #25 item 3): the coupled OC4 + 5 MW (cases/oc4_5mw/rated_jonswap.yaml,
# baseline controller, JONSWAP sea) for T seconds with and without `--checkpoint-every`, N interleaved
# runs: the checkpoint's size, the time to write one (states and file, from the run summary's
# checkpoint_wall_s / checkpoints), and the run's wall time either way (Release build).
#   bench/checkpoint_cost.sh [FOWTSIM] [N] [T_END] [EVERY]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${1:-$root/build/bin/fowtsim}
n=${2:-3}
t_end=${3:-120}
every=${4:-10}
kase=$root/cases/oc4_5mw/rated_jonswap.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for i in $(seq 1 "$n"); do
  "$cli" run "$kase" --set simulation.t_end="$t_end" -q -o "$out/plain$i"
  "$cli" run "$kase" --set simulation.t_end="$t_end" -q -o "$out/chk$i" --checkpoint-every "$every"
  plain=$(sed -n 's/^wall_s: //p' "$out/plain$i/rated_jonswap.sum.txt")
  chk=$(sed -n 's/^wall_s: //p' "$out/chk$i/rated_jonswap.sum.txt")
  line=$(sed -n 's/^checkpoints: //p' "$out/chk$i/rated_jonswap.sum.txt")
  cw=$(sed -n 's/^checkpoint_wall_s: //p' "$out/chk$i/rated_jonswap.sum.txt")
  count=${line%% written*}
  bytes=$(stat -c %s "$out/chk$i/rated_jonswap.chk")
  /usr/bin/python3 -c "import sys; p,c,cw,k,b=map(float,sys.argv[1:6]); print(f'run {int(sys.argv[6])}: {b/1024:.1f} KiB a checkpoint, {1e3*cw/k:.2f} ms to write one ({int(k)} written); run wall {p:.2f} s without, {c:.2f} s with ({100*(c-p)/p:+.1f} %)')" \
    "$plain" "$chk" "$cw" "$count" "$bytes" "$i"
done
