#!/usr/bin/env bash
# Sweep parallelism benchmark: the same transient sweep with 1 job, with all cores, and (when
# mpirun and an MPI build are there) with `mpirun -np <cores> ... --mpi`, side by side in one
# run; prints wall times and their ratio. Not part of ctest.
#   bash tests/benchmarks/bench_sweep.sh [build/bin/hygear] [points] [duration_s]
set -euo pipefail
cd "$(dirname "$0")/../.."
hygear=$(realpath "${1:-build/bin/hygear}")
points=${2:-8}
duration=${3:-0.5}
jobs=$(nproc)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
sweep=(sweep cases/wtg-1.5mw -q --analyses transient --duration "$duration"
  --set analyses.transient.skip=0.1 --set analyses.transient.output_stride=100000
  --param "meshes.h3-h4.position_angle_deg=0:350:$points")
seconds() {  # command... -> wall seconds
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}
t1=$(seconds "$hygear" "${sweep[@]}" -o "$out/serial" -j 1)
tn=$(seconds "$hygear" "${sweep[@]}" -o "$out/parallel" -j "$jobs")
printf 'sweep of %d transient points (%s s each) on wtg-1.5mw\n' "$points" "$duration"
printf '  -j 1      %8.2f s\n' "$t1"
printf '  -j %-6d %8.2f s\n' "$jobs" "$tn"
printf '  speed-up  %8.2f x  (ideal %d x)\n' "$(awk -v a="$t1" -v b="$tn" 'BEGIN { print a / b }')" "$jobs"
cmp "$out/serial/sweep.csv" "$out/parallel/sweep.csv" > /dev/null && echo "  sweep.csv identical between the two runs" ||
  echo "  WARNING: sweep.csv differs between the two runs"
# The same points handed out to MPI ranks (doc/sweeps.md): one machine, as many ranks as cores.
mpirun=(mpirun -np "$jobs" --oversubscribe --bind-to none)
[ "$(id -u)" = 0 ] && mpirun+=(--allow-run-as-root)
probe=$("$hygear" "${sweep[@]}" -o "$out/probe" --mpi --collect 2>&1 || true)  # an input error
if ! command -v mpirun > /dev/null; then
  echo "  mpirun: not installed, --mpi not measured"
elif [[ $probe == *"built without MPI"* ]]; then
  echo "  --mpi: this hygear was built without MPI (HYGEAR_WITH_PETSC=OFF), not measured"
else
  tm=$(seconds "${mpirun[@]}" "$hygear" "${sweep[@]}" -o "$out/mpi" --mpi)
  printf '  mpirun -np %-2d --mpi %6.2f s  (-j %d: %.2f s)\n' "$jobs" "$tm" "$jobs" "$tn"
  cmp "$out/parallel/sweep.csv" "$out/mpi/sweep.csv" > /dev/null &&
    echo "  sweep.csv of --mpi identical to -j $jobs" || echo "  WARNING: sweep.csv of --mpi differs from -j $jobs"
fi
