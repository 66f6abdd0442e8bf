#!/usr/bin/env bash
# Per-step cost of the ring models on cases/wtg-1.5mw, side by side in one run: the rigid ring,
# the beam rim (145 Timoshenko elements), the plane-stress mesh of the toothed ring
# (meshes/wtg-1.5mw-ring-2d.msh) and the 3-D mesh (meshes/wtg-1.5mw-ring-3d.msh), each with the
# fast core's low-rank update and, for the meshed rims, with a refactorisation per step. Prints
# microseconds per step (the transient's own timing, after set-up), the model size and the peak
# memory. Not part of ctest. The 3-D rim runs shorter (a refactorisation takes seconds there).
#   bash tests/benchmarks/bench_plane_stress_rim.sh [build/bin/hygear] [revolutions]
#        [3-D revolutions] [3-D refactor revolutions]
set -euo pipefail
cd "$(dirname "$0")/../.."
hygear=${1:-build/bin/hygear}
revolutions=${2:-0.03}
solid_revolutions=${3:-0.01}
solid_refactor_revolutions=${4:-0.001}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # label, revolutions, extra options...
  local label=$1 revs=$2
  shift 2
  /usr/bin/time -f '%M' -o "$out/mem" "$hygear" transient cases/wtg-1.5mw/case.yaml \
    --revolutions "$revs" --set analyses.transient.skip=0.001 \
    --set analyses.transient.output_stride=100000 -o "$out/$label" "$@" > "$out/log" 2>&1
  local us dofs
  us=$(grep -o '([0-9.e+]* us per step)' "$out/log" | tr -d '(' | cut -d' ' -f1)
  dofs=$(python3 -c "import json; print(json.load(open('$out/$label/summary.json'))['model']['dofs'])")
  printf '  %-32s %7s DOFs %10.1f us/step  peak %6.0f MB\n' "$label" "$dofs" "$us" \
    "$(awk -v k="$(cat "$out/mem")" 'BEGIN { print k / 1024 }')"
}
echo "wtg-1.5mw transient, $revolutions carrier revolutions (3-D rim $solid_revolutions," \
  "refactorising $solid_refactor_revolutions), Newmark, contact loss on"
run rigid "$revolutions"
run beam-rim "$revolutions" --ring fe
run plane-stress-rim "$revolutions" --ring fe --set flexible_rings.0.rim=plane_stress
run plane-stress-rim-refactor "$revolutions" --ring fe --set flexible_rings.0.rim=plane_stress \
  --strategy refactor
run solid-rim "$solid_revolutions" --ring fe --set flexible_rings.0.rim=solid
run solid-rim-refactor "$solid_refactor_revolutions" --ring fe --set flexible_rings.0.rim=solid \
  --strategy refactor
