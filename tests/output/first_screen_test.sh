#!/usr/bin/env bash
# What a reader sees before scrolling (issue 30), on a rendered report: the quick study's page in headless Chromium
# at 1280 × 800 and 390 × 844 shows the status and the first three findings, and weighs at most 1.5 MB
# (scripts/check-first-screen measures both by element position).
#
#   first_screen_test.sh WHIRL_BINARY SOURCE_DIR
#
# Exit 77 (skipped) when Chromium is not installed (apt-get install chromium).
set -euo pipefail
whirl=$1
source=$2
command -v chromium >/dev/null 2>&1 || { echo "skipped: chromium is not installed (apt-get install chromium)"; exit 77; }
command -v python3 >/dev/null 2>&1 || { echo "skipped: python3 is not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$whirl" report "$source/reports/quick.toml" --out "$tmp/quick" --jobs 2 >/dev/null
LIMIT_BYTES=1500000 "$source/scripts/check-first-screen" "$tmp/quick"
