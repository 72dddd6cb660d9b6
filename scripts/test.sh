#!/usr/bin/env bash
# Sets up, checks the formatting (scripts/format.sh --check), builds and runs every test: the
# release build (warnings are errors), the whole suite under AddressSanitizer +
# UndefinedBehaviorSanitizer, and every fuzz target for a bounded time (scripts/fuzz.sh). Ends
# with ctest's summary of the release build. Prints each step's time, so that the budget (45
# minutes from a clean clone on 2 cores; docs/reliability.md) can be watched.
# Benchmarks are not built here (the bench preset builds them).
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
jobs=$(nproc)
# Where ccache is installed (a developer's machine, CI's), new build folders use it, with paths
# taken relative to the project so that another clone of it hits the same cache. A fresh machine
# has none; the budget above is for that case.
if command -v ccache >/dev/null; then
  export CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR=$PWD
fi
start=$SECONDS
timed() {  # label, command...
  local t0=$SECONDS
  "${@:2}"
  echo "== $1: $((SECONDS - t0)) s"
}

echo "== format"
timed "format check" ./scripts/format.sh --check

for preset in release asan; do
  echo "== $preset: configure and build"
  cmake --preset "$preset" >/dev/null
  timed "$preset build" cmake --build --preset "$preset" -j "$jobs"
done
echo "== fuzz"
timed "fuzz build and run" ./scripts/fuzz.sh
echo "== asan: tests"
timed "asan tests" ctest --preset asan -j "$jobs"
# The release suite runs last, so that ctest's summary is the closing line CI reads.
echo "== release: tests (the builds, fuzzing and the asan suite took $((SECONDS - start)) s)"
ctest --preset release -j "$jobs"
