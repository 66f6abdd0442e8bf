#!/usr/bin/env bash
# Sweep parallelism benchmark: the same transient sweep with 1 job and with all cores, side by
# side in one run; prints wall times and their ratio. Not part of ctest.
#   bash tests/benchmarks/bench_sweep.sh [build/bin/hygear] [points] [duration_s]
set -euo pipefail
cd "$(dirname "$0")/../.."
hygear=${1:-build/bin/hygear}
points=${2:-8}
duration=${3:-0.5}
jobs=$(nproc)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # jobs folder -> wall seconds
  local start end
  start=$(date +%s.%N)
  "$hygear" sweep cases/wtg-1.5mw -q -o "$out/$2" -j "$1" --analyses transient \
    --duration "$duration" --set analyses.transient.skip=0.1 \
    --set analyses.transient.output_stride=100000 \
    --param "meshes.h3-h4.position_angle_deg=0:350:$points" > /dev/null
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}
t1=$(run 1 serial)
tn=$(run "$jobs" parallel)
printf 'sweep of %d transient points (%s s each) on wtg-1.5mw\n' "$points" "$duration"
printf '  -j 1      %8.2f s\n' "$t1"
printf '  -j %-6d %8.2f s\n' "$jobs" "$tn"
printf '  speed-up  %8.2f x  (ideal %d x)\n' "$(awk -v a="$t1" -v b="$tn" 'BEGIN { print a / b }')" "$jobs"
cmp "$out/serial/sweep.csv" "$out/parallel/sweep.csv" > /dev/null && echo "  sweep.csv identical between the two runs" ||
  echo "  WARNING: sweep.csv differs between the two runs"
