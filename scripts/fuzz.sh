#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for a bounded time, seeded
# from ../shared/data and tests/fixtures. First replays every saved finding in
# tests/fuzz/regressions/<target>/. Fails on any crash, leak, hang or sanitizer report.
# The fuzzing time is a budget shared by the targets: PROSODB_FUZZ_BUDGET seconds in all (default
# 210, so that scripts/test.sh fits its 45 minutes), or PROSODB_FUZZ_SECONDS per target if set.
set -euo pipefail
cd "$(dirname "$0")/.."

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
targets=(build/fuzz/fuzz/fuzz_*)
budget=${PROSODB_FUZZ_BUDGET:-210}
seconds=${PROSODB_FUZZ_SECONDS:-$(( budget / ${#targets[@]} > 5 ? budget / ${#targets[@]} : 5 ))}

data=../shared/data
seeds_for() {  # target name -> seed files, one per line
  case "$1" in
    ssff) ls "$data"/emu-ae/ae_emuDB/0000_ses/*_bndl/*.{dft,fms} "$data"/emu-ae/ssff-samples-webapp/* 2>/dev/null ;;
    c3d) ls "$data"/c3d/*.c3d "$data"/face-mocap/*.c3d 2>/dev/null ;;
    textgrid) ls "$data"/emu-ae-legacy/*.TextGrid 2>/dev/null ;;
    emudb_config) ls "$data"/emu-ae/ae_emuDB/*_DBconfig.json 2>/dev/null ;;
    emudb_annotation) ls "$data"/emu-ae/ae_emuDB/0000_ses/*_bndl/*_annot.json 2>/dev/null ;;
    rig_file) ls fitting/rigs/default_rig.json 2>/dev/null ;;
    lab) ls "$data"/emu-ae-legacy/*.lab "$data"/emu-ae-legacy/*.tone 2>/dev/null ;;
    hlb) ls "$data"/emu-ae-legacy/*.hlb 2>/dev/null ;;
    tpl) ls "$data"/emu-ae-legacy/*.tpl 2>/dev/null ;;
    cmu_dictionary)  # The head of Debian's festlex-cmu dictionary (the whole is over -max_len).
      cmu=/usr/share/festival/dicts/cmu/cmudict-0.4.out
      if [ -f "$cmu" ]; then head -c 60000 "$cmu" >"$work/cmudict-head.out"; echo "$work/cmudict-head.out"; fi ;;
    *) ;;
  esac
  ls tests/fuzz/seeds/"$1"/* 2>/dev/null || true
  ls tests/fixtures/* 2>/dev/null | grep -i -- "\.$1\$" || true
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
for target in "${targets[@]}"; do
  name=${target##*/fuzz_}
  regressions=tests/fuzz/regressions/$name
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    echo "== fuzz $name: replaying $(ls "$regressions" | wc -l) saved findings"
    "$target" -timeout=10 -rss_limit_mb=2048 "$regressions"/* >"$work/$name.replay.log" 2>&1 || { cat "$work/$name.replay.log"; failed=1; }
  fi
  mkdir -p "$work/$name/corpus" "$work/$name/seeds" "$work/$name/findings"
  seeds_for "$name" | while read -r f; do cp "$f" "$work/$name/seeds/"; done
  echo "== fuzz $name: ${seconds}s from $(ls "$work/$name/seeds" | wc -l) seeds"
  if ! "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
       -artifact_prefix="$work/$name/findings/" -print_final_stats=1 \
       "$work/$name/corpus" "$work/$name/seeds" >"$work/$name.log" 2>&1; then
    tail -60 "$work/$name.log"
    mkdir -p "$regressions"
    cp "$work/$name/findings/"* "$regressions/" 2>/dev/null || true
    echo "fuzz $name: FAILED; the input is saved in $regressions/ (commit it as a regression test)"
    failed=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$work/$name.log" | tr '\n' ' '; echo
  fi
done
exit $failed
