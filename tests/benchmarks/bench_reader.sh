#!/usr/bin/env bash
# Case-reading benchmark: `hygear check` on generated torsional chains of N bodies (N - 1
# shafts, one bearing, one load), for N = 1e3, 1e4, 1e5; prints the wall time of each and the
# time per body, which stays flat when reading scales linearly. Not part of ctest.
#   bash tests/benchmarks/bench_reader.sh [build/bin/hygear] [N ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
hygear=${1:-build/bin/hygear}
shift || true
sizes=("$@")
((${#sizes[@]})) || sizes=(1000 10000 100000)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

write_case() {  # bodies file
  awk -v n="$1" 'BEGIN {
    print "name: chain-" n
    print "model: {dof_set: torsional}"
    print "bodies:"
    for (i = 0; i < n; ++i) printf "  - {name: b%d, mass: 1.0, inertia: 0.5}\n", i
    print "shafts:"
    for (i = 1; i < n; ++i) printf "  - {name: s%d, bodies: [b%d, b%d], torsion: 1.0e6}\n", i, i - 1, i
    print "bearings:"
    print "  - {name: support, body: b0, torsion: 1.0e6}"
    printf "loads:\n  input: {body: b%d, torque: 1000}\n", n - 1
  }' > "$2"
}

printf '%10s %10s %14s\n' bodies "check [s]" "per body [us]"
for n in "${sizes[@]}"; do
  write_case "$n" "$dir/case.yaml"
  start=$(date +%s.%N)
  "$hygear" check -q "$dir/case.yaml" > /dev/null
  end=$(date +%s.%N)
  awk -v n="$n" -v a="$start" -v b="$end" 'BEGIN { printf "%10d %10.2f %14.1f\n", n, b - a, (b - a) / n * 1e6 }'
done
