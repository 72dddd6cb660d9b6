#!/usr/bin/env bash
# Sets up, builds and runs the main job: `prosodb demo demo`, the thesis's prosody corpus end to
# end (Festival speech in six sessions, SYNTHETIC motion capture, F0 and intensity, head
# alignment, calibration and fitting, AH0 vs AH1), leaving demo/demo.prosodb and the report in
# demo/report/index.html, then prints the corpus's summary. With a display it opens the studio.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
prosodb=build/release/bin/prosodb

"$prosodb" demo demo --jobs "$(nproc)"
"$prosodb" info demo/demo.prosodb
echo "main job: done; the report is demo/report/index.html (the motion capture in it is synthetic)"
