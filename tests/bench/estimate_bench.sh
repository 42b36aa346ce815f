#!/usr/bin/env bash
# The work estimate against measured time: for each study given (default reports/quick.toml), the estimate of
# `whirl report` per stage (estimate_bench) beside the CPU time (user + system) the report takes with
# --no-cache. The estimate is a worst case (every transient runs to its cap), so the check is that the
# measured time stays under it; the ratio says how loose it is. A timed CLI run, not a test: run it alone.
#   tests/bench/estimate_bench.sh [STUDY.toml …]   (WHIRL_BUILD_DIR, default build; JOBS, default 2)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${WHIRL_BUILD_DIR:-$root/build}
jobs=${JOBS:-2}
cmake --build "$build" --target whirl estimate_bench >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for study in "${@:-$root/reports/quick.toml}"; do
  name=$(basename "$study" .toml)
  echo "== $name: estimate per stage (forcing periods, core-seconds)"
  "$build/tests/bench/estimate_bench" "$study" | tee "$work/$name.estimate" | column -t -s $'\t'
  estimate=$(awk -F'\t' '$1 == "total" { print $3 }' "$work/$name.estimate")
  /usr/bin/time -f "%U %S %e" -o "$work/$name.time" \
    "$build/src/cli/whirl" report "$study" --no-cache --jobs "$jobs" --out "$work/$name" >/dev/null 2>"$work/$name.err" ||
    { cat "$work/$name.err"; exit 1; }
  read -r user system wall <"$work/$name.time"
  measured=$(awk -v u="$user" -v s="$system" 'BEGIN { print u + s }')
  awk -v e="$estimate" -v m="$measured" -v w="$wall" -v n="$name" -v j="$jobs" 'BEGIN {
    printf "%s: estimate %.1f core-s, measured %.1f core-s (%.1f s wall on %d jobs), estimate/measured %.2f\n",
           n, e, m, w, j, e / m }'
  if awk -v e="$estimate" -v m="$measured" 'BEGIN { exit !(m > e) }'; then
    echo "$name: measured time exceeds the worst-case estimate" >&2
    status=1
  fi
done
exit $status
