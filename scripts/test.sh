#!/usr/bin/env bash
# Sets up, builds and runs every test: the release build (warnings are errors), then the whole
# suite again under AddressSanitizer + UndefinedBehaviorSanitizer. Ends with ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
jobs=$(nproc)

for preset in release asan; do
  echo "== $preset: configure and build"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
done
for preset in asan release; do
  echo "== $preset: tests"
  ctest --preset "$preset" -j "$jobs"
done
