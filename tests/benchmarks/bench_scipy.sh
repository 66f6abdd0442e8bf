#!/usr/bin/env bash
# HyGear against SciPy's solve_ivp (RK45, Radau, LSODA) on the same exported equations of
# wtg-1.5mw (contact loss off), at equal accuracy of the h3-h4 mesh force; prints the table.
# Not part of ctest; a few minutes on 2 cores. Needs Debian's python3-scipy (scripts/install-deps.sh).
#   bash tests/benchmarks/bench_scipy.sh [build/bin/hygear] [extra scipy_peer.py options]
set -euo pipefail
cd "$(dirname "$0")/../.."
hygear=${1:-build/bin/hygear}
shift || true
# Debian's interpreter has python3-scipy; a python3 earlier on PATH (pyenv, venv) may not.
python=/usr/bin/python3
[[ -x $python ]] || python=python3
exec "$python" tests/benchmarks/scipy_peer.py --hygear "$hygear" "$@"
