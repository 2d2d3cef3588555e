#!/usr/bin/env bash
# The repository builds and passes its whole suite with nothing beside it: clone the committed
# HEAD into a fresh temporary folder (no sibling folders), build it in Release and run every test
# there. Complements the Repository.SelfContained test, which checks the tracked files for paths
# outside the repository on every `make test`.
#   scripts/lonely_clone_test.sh [WORK_DIR]     (default: a new folder from mktemp -d; kept for inspection)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d)}
mkdir -p "$work"
if [ -n "$(ls -A "$work")" ]; then
  echo "lonely_clone_test: $work is not empty" >&2
  exit 2
fi
git clone --quiet --no-local "$repo" "$work/fowtsim"
echo "lonely_clone_test: cloned $(git -C "$work/fowtsim" rev-parse --short HEAD) into $work/fowtsim; beside it: $(ls -A "$work")"
cd "$work/fowtsim"
cmake -S . -B build $(command -v ninja >/dev/null && echo -G Ninja) -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
cd build && ctest --output-on-failure -j"$(nproc)"
