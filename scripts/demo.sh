#!/usr/bin/env bash
# Sets up, builds and runs the main job: `prosodb demo demo`, the thesis's prosody corpus end to
# end (Festival speech in six sessions, SYNTHETIC motion capture, F0 and intensity, head
# alignment, calibration and fitting, AH0 vs AH1), leaving demo/demo.prosodb and the report in
# demo/report/index.html. Builds only the programs (the `programs` target: not the tests);
# with a display it opens the studio. Its last lines say what was made and what to try next.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
echo "main job: building prosodb, prosodb-studio and their man pages (build/release; the first build takes a while)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target programs
"build/release/bin/prosodb" demo demo --jobs "$(nproc)"
