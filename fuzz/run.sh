#!/usr/bin/env bash
# Runs the libFuzzer harnesses of fuzz/ (docs/fuzzing.md): `make fuzz-short` / `make fuzz` call it.
#   fuzz/run.sh BUILD_DIR SECONDS JOBS [TARGET...]   (no TARGET: every bin/fuzz_* of BUILD_DIR)
# Each target runs SECONDS, JOBS at once, on its corpus BUILD_DIR/fuzz/corpus/<target> (kept between
# runs, grown by each) seeded from the repository's own files (below) and tests/fuzz_regressions/<target>/;
# a crash, sanitizer report, escaped exception, hang (> FUZZ_TIMEOUT s) or a run over FUZZ_RSS_MB goes to
# BUILD_DIR/fuzz/artifacts/<target>/. Prints the executions and findings per target; exit status 1 if
# any target found something.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:?build folder}; seconds=${2:?seconds per target}; jobs=${3:-2}; shift 3 || shift $#
timeout_s=${FUZZ_TIMEOUT:-25}
rss_mb=${FUZZ_RSS_MB:-2560}
max_seeds=${FUZZ_MAX_SEEDS:-1000}  # seeds a target starts from (spread over its files; make fuzz-short takes fewer)
out="$build/fuzz"
mkdir -p "$out"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for b in "$build"/bin/fuzz_*; do targets+=("$(basename "$b" | sed 's/^fuzz_//')"); done
fi

# The seeds of a target: repository files of its format. Large files are cut (head) so that an
# execution stays fast; libFuzzer mutates from there.
seed_files() {
  case $1 in
    # cases: not those whose validation takes seconds under the sanitizers (lumped-mass lines' statics,
    # a turbulent field generated at load, megabytes of WAMIT tables)
    case) find cases -name '*.yaml' | grep -v -e oc4_wamit -e twin_hull | xargs grep -L -e lumped -e 'type: turbulent' ;;
    airfoil) find turbines data -path '*Airfoils*' -name '*.dat' ;;
    aerodyn_blade) find turbines data -iname '*AeroDyn*blade*.dat' ;;
    elastodyn_tower) find turbines data -iname '*ElastoDyn*Tower*.dat' ;;
    elastodyn_blade) find turbines data \( -iname '*ElastoDyn_Blade*.dat' -o -name '*5MW_Blade.dat' \) ;;
    turbsim_bts) find data tests -name '*.bts' ;;
    turbsim_input) find data tests -name '*.inp' ;;
    wamit_1) find data -name '*.1' ;;
    wamit_3) find data -name '*.3' ;;
    wamit_hst) find data -name '*.hst' ;;
    wamit_12d) find data -name '*.12d' ;;
    state_space) find data -name '*.ss' ;;
    state_space_excitation) find data -name '*.ssexctn' ;;
    out) find data tests -name '*.out' ;;
    outb) find data -name '*.outb' -size -200k ;;
    checkpoint) find tests/fuzz_regressions/checkpoint -name '*.chk' ;;
    wave_elevation) find data tests \( -name '*Elev*' -o -name '*.out' \) -type f ;;
    deck_fst) find data -name '*.fst' ;;
    deck_elastodyn) find data -name '*ElastoDyn.dat' ;;
    deck_aerodyn) find data \( -name '*AeroDyn.dat' -o -name '*AeroDyn15.dat' \) ;;
    deck_servodyn) find data -name '*ServoDyn.dat' ;;
    deck_hydrodyn) find data -name '*HydroDyn.dat' ;;
    deck_moordyn) find data -name '*MoorDyn.dat' ;;
    deck_map) find data -name '*MAP*.dat' ;;
    deck_seastate) find data -name 'SeaState*.dat' ;;
    deck_inflowwind) find data -name '*InflowWind*.dat' ;;
  esac
}

# At most $1 of the lines of stdin, spread evenly over them (every k-th).
spread() { awk -v max="$1" '{ l[NR] = $0 } END { k = int((NR + max - 1) / max); if (k < 1) k = 1; for (i = 1; i <= NR; i += k) print l[i] }'; }

run_one() {
  local t=$1 bin="$build/bin/fuzz_$1"
  local corpus="$out/corpus/$t" seeds="$out/seeds/$t" art="$out/artifacts/$t/" log="$out/logs/$t.log"
  mkdir -p "$corpus" "$seeds" "$art" "$out/logs"
  touch "$log.start"  # this run's findings are the artifacts newer than it (earlier runs' stay for the user)
  rm -f "$seeds"/*
  local f n=0
  while IFS= read -r f; do
    n=$((n + 1))
    if [ "$t" = case ]; then  # the case target reads "#@DIR" as the folder the case stands in
      { echo "#@$(dirname "$f")"; cat "$f"; } > "$seeds/$n.yaml"
    elif [ "$(wc -c < "$f")" -gt 65536 ] && ! [[ $f == *.outb || $f == *.bts ]]; then
      head -n 400 "$f" > "$seeds/$n"
    else
      cp "$f" "$seeds/$n"
    fi
  done < <(seed_files "$t" | sort | spread "$max_seeds")
  local extra=()
  [ -d "tests/fuzz_regressions/$t" ] && extra+=("tests/fuzz_regressions/$t")
  [ -f "fuzz/dicts/$t.dict" ] && extra+=("-dict=fuzz/dicts/$t.dict")
  "$bin" "$corpus" "$seeds" "${extra[@]}" -max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb="$rss_mb" \
    -malloc_limit_mb="$rss_mb" -artifact_prefix="$art" -print_final_stats=1 -close_fd_mask=1 > "$log" 2>&1
  local rc=$?
  local execs found
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  found=$(find "$art" -type f -newer "$log.start" | wc -l)
  printf '%-24s %10s executions  %3s findings  (exit %s, %s)\n' "$t" "${execs:-?}" "$found" "$rc" "$log"
}
export -f run_one seed_files spread
export build seconds out timeout_s rss_mb max_seeds

echo "fuzz: ${#targets[@]} targets, ${seconds} s each, ${jobs} at once (FUZZ_TIMEOUT ${timeout_s} s, ${rss_mb} MB)"
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one "$@"' _ {} | tee "$out/summary.txt"
if grep -qv ' 0 findings  (exit 0' "$out/summary.txt"; then
  echo "fuzz: findings (inputs under $out/artifacts/; reproduce with $build/bin/fuzz_TARGET FILE)"
  exit 1
fi
echo "fuzz: no findings"
