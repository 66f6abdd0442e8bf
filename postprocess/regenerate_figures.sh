#!/usr/bin/env bash
# Regenerates every figure of doc/results.md: builds HyGear (Release) if needed, then runs all
# studies of the seed paper on both gearbox cases (about 2.5 min on 2 cores; re-runs only redraw,
# because sweeps resume). Figures and digests go to doc/figures/results/<case>/, runs to
# results/studies/<case>/.  Extra arguments go to paper_studies.py (e.g. --smoke, -j N).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ -x build/bin/hygear ]] || bash scripts/build.sh
for case in wtg-1.5mw grc-750kw; do
  /usr/bin/python3 postprocess/paper_studies.py --case "cases/$case" --hygear build/bin/hygear "$@"
done
