#!/usr/bin/env bash
# Sets up, builds and runs the main job: a corpus built from real recordings, and its summary.
# Uses emuR's "ae" database from ../shared/data when it is there (imported with its hierarchy,
# analysed for F0 and intensity, queried), otherwise speech synthesised by Festival (text2wave).
# Leaves the corpus in demo/demo.prosodb.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
prosodb=build/release/bin/prosodb

mkdir -p demo
rm -f demo/demo.prosodb demo/demo.prosodb-wal demo/demo.prosodb-shm
"$prosodb" init demo/demo.prosodb

ae=../shared/data/emu-ae/ae_emuDB
if [ -d "$ae" ]; then
  echo "main job: importing emuR's ae database (recordings, annotation hierarchy, SSFF tracks) from $ae"
  "$prosodb" import emudb demo/demo.prosodb "$ae"
  echo "main job: F0 and intensity with Praat's algorithms"
  "$prosodb" analyse demo/demo.prosodb --f0 --intensity
  echo "main job: the stressed syllables that dominate an s"
  "$prosodb" query demo/demo.prosodb "[Syllable == S ^ #Phonetic == s]"
else
  echo "main job: ../shared/data is not here; synthesising speech with Festival's text2wave"
  mkdir -p demo/audio
  echo "Twinkle, twinkle, little star, how I wonder what you are." | text2wave -o demo/audio/twinkle.wav
  "$prosodb" import audio demo/demo.prosodb demo/audio/twinkle.wav --session 0000 --speaker kal
fi
"$prosodb" info demo/demo.prosodb
