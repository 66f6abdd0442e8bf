#!/usr/bin/env bash
# Cost of the VTK output (issue 12, item 7): the bundled case cases/wtg-1.5mw, transient with
# VTK off and at stride 10, side by side in one run (rounds interleaved), twice: with the case's
# defaults (its quasi-static track on: one static solve per time-series row, part of the loop)
# and with the quasi-static track off (the loop is then the time step alone, the strictest
# denominator). Prints per round and as medians: the solve time (the VTK-off run's time-stepping
# loop, from its log line "transient done: ... in X s"), the VTK time (summary.json
# dynamic.vtk_write_s of the stride-10 run: building each written step's state, filling its
# file image and writing it), their ratio, the files' size, and the processes' wall times.
# Not part of ctest; about 20 s on 2 cores with the defaults.
#   bash tests/benchmarks/bench_vtk_output.sh [build/bin/hygear] [duration_s] [rounds]
set -euo pipefail
cd "$(dirname "$0")/../.."
hygear=${1:-build/bin/hygear}
duration=${2:-0.5}
rounds=${3:-3}
python=/usr/bin/python3
[[ -x $python ]] || python=python3
[[ -x $hygear ]] || { echo "no hygear binary at $hygear" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
skip=$(awk -v d="$duration" 'BEGIN { print d / 10 }')  # the case's skip (0.3 s) exceeds a short run
run() {  # quasi_static stride round
  local dir="$out/q$1-s$2-r$3" t0 t1 loop
  t0=$(date +%s.%N)
  "$hygear" transient cases/wtg-1.5mw --duration "$duration" --set analyses.transient.skip="$skip" \
    --set analyses.transient.quasi_static="$1" --set analyses.transient.vtk.stride="$2" \
    -o "$dir" > "$out/log" 2>&1 || { cat "$out/log" >&2; exit 1; }
  t1=$(date +%s.%N)
  loop=$(grep -o 'done: [0-9]* steps to t = [0-9.e+-]* s in [0-9.e+-]* s' "$out/log" | awk '{print $(NF - 1)}')
  [[ -n $loop ]] || { echo "no loop time in the log" >&2; cat "$out/log" >&2; exit 1; }
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$loop" \
    "$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')" "$dir" >> "$out/rows.tsv"
}
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD 2>/dev/null || commit="$commit + local changes"
echo "VTK output cost: cases/wtg-1.5mw, $duration s simulated per run, $rounds round(s)," \
  "VTK off against vtk.stride 10, quasi-static track on (the case's default) and off"
echo "  $(date '+%d %b %Y %H:%M'), tree at $commit, binary $hygear" \
  "(modified $(date -r "$hygear" '+%d %b %H:%M'))"
echo "  $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores," \
  "load average $(cut -d' ' -f1-3 /proc/loadavg) at the start"
for ((r = 1; r <= rounds; ++r)); do
  for qs in on off; do
    run "$qs" 0 "$r"
    run "$qs" 10 "$r"
  done
done
"$python" - "$out/rows.tsv" <<'PY'
import json, os, statistics, sys
rows = {}
for line in open(sys.argv[1]):
    qs, stride, r, loop, wall, folder = line.rstrip("\n").split("\t")
    rows.setdefault((qs, int(r)), {})[int(stride)] = (float(loop), float(wall), folder)
print(f"{'quasi-static':>12s} {'round':>5s} {'steps':>6s} {'solve [s]':>10s} {'VTK [s]':>9s}"
      f" {'VTK/solve':>10s} {'files':>6s} {'MB':>7s} {'wall off [s]':>12s} {'wall on [s]':>11s}")
for qs in ("on", "off"):
    ratios, solves, vtks = [], [], []
    for (q, r) in sorted(k for k in rows if k[0] == qs):
        solve, wall0, off = rows[(q, r)][0]
        _, wall1, on = rows[(q, r)][10]
        d = json.load(open(os.path.join(on, "summary.json")))["dynamic"]
        vtk = d.get("vtk_write_s")
        if vtk is None:  # a binary before dynamic.vtk_write_s: the loop time difference
            vtk = rows[(q, r)][10][0] - solve
        files = [f for f in os.listdir(os.path.join(on, "vtk"))]
        mb = sum(os.path.getsize(os.path.join(on, "vtk", f)) for f in files) / 1e6
        ratios.append(vtk / solve), solves.append(solve), vtks.append(vtk)
        print(f"{qs:>12s} {r:5d} {d['steps']:6d} {solve:10.4f} {vtk:9.4f} {vtk / solve:10.2f}"
              f" {len(files) - 1:6d} {mb:7.1f} {wall0:12.3f} {wall1:11.3f}")
    print(f"median, quasi-static {qs}: solve {statistics.median(solves):.4f} s,"
          f" VTK {statistics.median(vtks):.4f} s, VTK / solve {statistics.median(ratios):.2f}"
          f" (range {min(ratios):.2f}-{max(ratios):.2f}; target <= 0.5)")
PY
echo "  load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
