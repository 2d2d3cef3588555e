#!/usr/bin/env bash
# Runs the regression set (cases.txt) with one fowtsim binary, each run into OUTDIR/<name>/.
#   tests/regression/run_cases.sh BIN OUTDIR [DISCON_LIBRARY] [NAME_FILTER]
# Runs two at a time; a run that fails is recorded (OUTDIR/<name>/status) and compared as such.
set -uo pipefail
bin=$(realpath "$1"); out=$(realpath -m "$2"); discon=${3:+$(realpath -m "$3")}; filter=${4:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
cd "$root"
run_one() {
  local name=$1 line=$2 dir="$out/$1"
  rm -rf "$dir"; mkdir -p "$dir"
  line=${line//OUT/$dir}
  line=${line//DISCON/$discon}
  # Split on spaces except inside {...} (the --set values of maps).
  local -a argv=(); local word="" depth=0 c
  for ((i = 0; i < ${#line}; i++)); do
    c=${line:i:1}
    [[ $c == "{" ]] && ((depth++)); [[ $c == "}" ]] && ((depth--))
    if [[ $c == " " && $depth -eq 0 ]]; then [[ -n $word ]] && argv+=("$word"); word=""; else word+=$c; fi
  done
  [[ -n $word ]] && argv+=("$word")
  local t0=$(date +%s%N)
  "$bin" "${argv[@]}" >"$dir/stdout" 2>"$dir/stderr"
  local rc=$?
  echo "$rc" >"$dir/status"
  local ms=$((($(date +%s%N) - t0) / 1000000))
  printf '%-24s exit %d  %4d.%01d s\n' "$name" "$rc" $((ms / 1000)) $((ms % 1000 / 100))
}
export -f run_one; export bin out discon
grep -v '^\s*#' "$root/tests/regression/cases.txt" | grep -v '^\s*$' | while IFS='|' read -r name cmd; do
  name=$(echo "$name" | xargs); cmd=$(echo "$cmd" | sed 's/^ *//; s/ *$//')
  [[ -n $filter && $name != *$filter* ]] && continue
  printf '%s\t%s\n' "$name" "$cmd"
done | xargs -P 2 -d '\n' -n 1 bash -c 'IFS=$'"'"'\t'"'"' read -r n c <<<"$0"; run_one "$n" "$c"'
