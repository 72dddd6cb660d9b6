#!/usr/bin/env bash
# Sets up, builds and runs every test: the release build (warnings are errors), the whole suite
# under AddressSanitizer + UndefinedBehaviorSanitizer, and every fuzz target for a bounded time
# (scripts/fuzz.sh). Ends with ctest's summary of the release build.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
jobs=$(nproc)

for preset in release asan; do
  echo "== $preset: configure and build"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
done
echo "== fuzz"
./scripts/fuzz.sh
for preset in asan release; do
  echo "== $preset: tests"
  ctest --preset "$preset" -j "$jobs"
done
