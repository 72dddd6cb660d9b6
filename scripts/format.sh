#!/usr/bin/env bash
# Formats every C++ source of the project with clang-format (.clang-format), or with --check lists
# the files it would change and exits 1 when there are any (scripts/test.sh runs that first).
set -euo pipefail
cd "$(dirname "$0")/.."

format=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$format" ]; then
  echo "format: clang-format is not installed (scripts/setup.sh installs it)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.h' '*.cpp')
if [ "${1:-}" = "--check" ]; then
  # --dry-run --Werror reports each place a file differs; the files are what matters here.
  mapfile -t changed < <(printf '%s\0' "${files[@]}" |
    xargs -0 -n 40 -P "$(nproc)" "$format" --style=file --dry-run --Werror 2>&1 |
    sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
  if [ ${#changed[@]} -gt 0 ]; then
    printf 'format: %s is not formatted as .clang-format says\n' "${changed[@]}" >&2
    echo "format: ${#changed[@]} of ${#files[@]} files differ; scripts/format.sh rewrites them" >&2
    exit 1
  fi
  echo "format: all ${#files[@]} sources are formatted"
else
  printf '%s\0' "${files[@]}" | xargs -0 -n 40 -P "$(nproc)" "$format" --style=file -i
  echo "format: formatted ${#files[@]} sources"
fi
