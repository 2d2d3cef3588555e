#!/usr/bin/env bash
# Speed of an imported OpenFAST deck against the hand-written case of the same model (issue #23:
# "the imported OC4 + 5 MW runs at the same speed as the hand-written case"): the OC4 v5.0.0 deck
# (data/oc4semi_deck, --hydro strip, the case's strip added mass) and cases/oc4_5mw/free_decay_pitch.yaml
# given the deck's masses and MoorDyn lines, as tests/apps/oc4_deck_decay_test.cpp pairs them
# (periods equal to 0.01 %); parked, still water, dt 0.05 s, 600 s each, the same 13 output channels,
# and without the deck's tower influence on the blades (AeroDyn TwrPotent, TwrAero: the case has
# none; with it the deck run takes about 8 % longer). N interleaved runs,
# median and spread of the wall time (Release build).
#   bench/deck_run_speed.sh [FOWTSIM] [N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${1:-$root/build/bin/fowtsim}
n=${2:-5}
deck=$root/data/oc4semi_deck/5MW_OC4Semi_WSt_WavesWN/5MW_OC4Semi_WSt_WavesWN.fst
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
allow=rigid_blades,rigid_drivetrain,fixed_yaw,quasi_steady_airfoils,excitation_state_space,first_order_waves
"$cli" import "$deck" -o "$out/imported.yaml" --hydro strip --allow "$allow" >/dev/null 2>&1
masses=$(/usr/bin/python3 -c "import yaml,json,sys; d=yaml.safe_load(open(sys.argv[1])); print(json.dumps(d['platform']['masses']))" "$out/imported.yaml")
mooring=$(/usr/bin/python3 -c "import yaml,json,sys; d=yaml.safe_load(open(sys.argv[1])); print(json.dumps(d['mooring']))" "$out/imported.yaml")
ca=()
for i in $(seq 0 24); do
  if (( i >= 4 && i <= 9 )); then ca+=(--set "platform.hull.members.$i.ca=0.355"); else ca+=(--set "platform.hull.members.$i.ca=1.0"); fi
done
for i in 7 8 9; do ca+=(--set "platform.hull.members.$i.axial_a.ca=1.273"); done
# The same output channels (the deck asks for 50, the case for 13): writing them is part of the cost.
channels=$(/usr/bin/python3 -c "import yaml,json,sys; d=yaml.safe_load(open(sys.argv[1])); print(json.dumps(d['outputs']['channels']))" "$root/cases/oc4_5mw/free_decay_pitch.yaml")
common=(--set "simulation.initial={pitch_deg: 5.0}" --set simulation.t_end=600)
run_deck() {
  "$cli" run "$deck" --hydro strip --allow "$allow" "${ca[@]}" --set 'environment.waves=[]' --set wind.speed_mps=0 \
    --set 'rotor.controller={type: parked, pitch_deg: 90}' \
    --set rotor.tower_influence.potential_flow=false --set rotor.tower_influence.drag=false --set simulation.dt=0.05 \
    --set 'simulation.integrator={type: hht, alpha: -0.05}' "${common[@]}" --set "outputs.channels=$channels" -o "$out/deck" >/dev/null 2>&1
}
run_case() {
  "$cli" run "$root/cases/oc4_5mw/free_decay_pitch.yaml" "${common[@]}" --set "platform.masses=$masses" --set "mooring=$mooring" \
    -o "$out/case" >/dev/null 2>&1
}
td=(); tc=()
for _ in $(seq "$n"); do
  t0=$(date +%s.%N); run_deck; td+=("$(echo "$(date +%s.%N) - $t0" | bc)")
  t0=$(date +%s.%N); run_case; tc+=("$(echo "$(date +%s.%N) - $t0" | bc)")
done
stats() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {printf "median %.2f s (min %.2f, max %.2f)", a[int((NR+1)/2)], a[1], a[NR]}'; }
echo "600 s parked pitch decay, $n interleaved runs each:"
echo "  imported deck:      $(stats "${td[@]}")"
echo "  hand-written case:  $(stats "${tc[@]}")"
