#!/usr/bin/env bash
# Installs every Debian package prosodb needs to build, test and run, and its optional peers
# (Praat, Festival). Idempotent: installs only what is missing. Uses sudo when not root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  file  # CPack's Debian package (dpkg-shlibdeps) needs it; minimal systems lack it
  help2man  # the man pages, written at build time from the programs' --help
  qt6-base-dev qt6-charts-dev qt6-multimedia-dev qt6-svg-dev libgl-dev
  libqt6opengl6-dev  # qt6-charts-dev needs it (its CMake config finds Qt6OpenGL) but only recommends it
  libsqlite3-dev libsndfile1-dev libfftw3-dev libeigen3-dev nlohmann-json3-dev
  libcli11-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libssl-dev libboost-dev
  clang libclang-rt-14-dev
  clang-format  # scripts/format.sh, which scripts/test.sh runs with --check
  # Peers: Praat for pitch, intensity and formant comparisons; Festival for the demo corpus
  # (kal), segmentation's pronunciations and the parity tests' unseen voice (ked).
  praat festival festlex-cmu festvox-kallpc16k festvox-kdlpc16k
  # The HMM aligner's acoustic model, and sphinx_fe for its feature parity test.
  pocketsphinx-en-us sphinxbase-utils
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
log=$(mktemp /tmp/prosodb-setup.XXXXXX.log)
echo "setup: installing ${#missing[@]} packages with apt-get (${missing[*]}); its output goes to $log"
export DEBIAN_FRONTEND=noninteractive
if ! { "${sudo[@]}" apt-get update -q && "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
  tail -30 "$log"
  echo "setup: error: apt-get failed; its whole output is in $log" >&2
  exit 1
fi
echo "setup: installed ${#missing[@]} packages"
