#!/usr/bin/env bash
# Per-step cost of the ring models on cases/wtg-1.5mw, side by side in one run: the rigid ring,
# the beam rim (145 Timoshenko elements) and the plane-stress mesh of the toothed ring
# (meshes/wtg-1.5mw-ring-2d.msh), each with the fast core's low-rank update and, for the
# plane-stress rim, with a refactorisation per step. Prints microseconds per step (the
# transient's own timing, after set-up), the model size and the peak memory. Not part of ctest.
#   bash tests/benchmarks/bench_plane_stress_rim.sh [build/bin/hygear] [revolutions]
set -euo pipefail
cd "$(dirname "$0")/../.."
hygear=${1:-build/bin/hygear}
revolutions=${2:-0.03}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # label, extra options...
  local label=$1
  shift
  /usr/bin/time -f '%M' -o "$out/mem" "$hygear" transient cases/wtg-1.5mw/case.yaml \
    --revolutions "$revolutions" --set analyses.transient.skip=0.01 \
    --set analyses.transient.output_stride=100000 -o "$out/$label" "$@" > "$out/log" 2>&1
  local us dofs
  us=$(grep -o '([0-9.e+]* us per step)' "$out/log" | tr -d '(' | cut -d' ' -f1)
  dofs=$(python3 -c "import json; print(json.load(open('$out/$label/summary.json'))['model']['dofs'])")
  printf '  %-32s %7s DOFs %10.1f us/step  peak %6.0f MB\n' "$label" "$dofs" "$us" \
    "$(awk -v k="$(cat "$out/mem")" 'BEGIN { print k / 1024 }')"
}
echo "wtg-1.5mw transient, $revolutions carrier revolutions, Newmark, contact loss on"
run rigid
run beam-rim --ring fe
run plane-stress-rim --ring fe --set flexible_rings.0.rim=plane_stress
run plane-stress-rim-refactor --ring fe --set flexible_rings.0.rim=plane_stress --strategy refactor
