#!/usr/bin/env bash
# Per-step transient cost of the FE shafts (issue 11), side by side in one run: the lumped
# default case cases/wtg-1.5mw (36 DOFs), the drivetrain case cases/wtg-1.5mw-drivetrain as
# bundled (FE shafts main, lss, iss, hss with their default mesh, the housing superelement), and
# the drivetrain with its four FE shafts refined to about 100, 300 and 1000 shaft nodes in total
# (`--set shafts.I.max_element_length=h` on shafts 0-3, 7.45 m of shaft in all: h = 0.075,
# 0.025, 0.0075 m), each with the default strategy (`auto`), plus the ~300-node model
# refactorising every step (`--strategy refactor`). Prints per case the DOFs and shaft nodes
# (summary.json `model`), steps, numeric factorizations, microseconds per step (the transient's
# own loop time from its log line "transient done: ... (X us per step)"; summary.json has no
# timing), the ratio to the lumped model, the strategy used and the peak memory; rounds are
# interleaved (every case once per round), the median and the range over the rounds are shown.
# Not part of ctest; about 20 s on 2 cores with the defaults.
#   bash tests/benchmarks/bench_fe_shafts.sh [build/bin/hygear] [duration_s] [rounds]
set -euo pipefail
cd "$(dirname "$0")/../.."
hygear=${1:-build/bin/hygear}
duration=${2:-0.1}
rounds=${3:-5}
python=/usr/bin/python3
[[ -x $python ]] || python=python3
[[ -x $hygear ]] || { echo "no hygear binary at $hygear" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
skip=$(awk -v d="$duration" 'BEGIN { print d / 10 }')  # the cases' skip (0.3 s) exceeds a short run
refine() {  # largest element length [m] -> --set options for the four FE shafts (entries 0-3)
  local i
  for i in 0 1 2 3; do printf -- '--set shafts.%d.max_element_length=%s ' "$i" "$1"; done
}
# label | case | extra options
cases=(
  "lumped wtg-1.5mw|cases/wtg-1.5mw/case.yaml|"
  "drivetrain, bundled|cases/wtg-1.5mw-drivetrain/case.yaml|"
  "drivetrain, ~100 shaft nodes|cases/wtg-1.5mw-drivetrain/case.yaml|$(refine 0.075)"
  "drivetrain, ~300 shaft nodes|cases/wtg-1.5mw-drivetrain/case.yaml|$(refine 0.025)"
  "drivetrain, ~1000 shaft nodes|cases/wtg-1.5mw-drivetrain/case.yaml|$(refine 0.0075)"
  "drivetrain, ~300 nodes, refactor|cases/wtg-1.5mw-drivetrain/case.yaml|$(refine 0.025)--strategy refactor"
)
run() {  # index round
  local label case extra dir us
  IFS='|' read -r label case extra <<< "${cases[$1]}"
  dir="$out/c$1-r$2"
  # shellcheck disable=SC2086  # $extra is a list of options
  /usr/bin/time -f '%M' -o "$out/mem" "$hygear" transient "$case" --duration "$duration" \
    --set analyses.transient.skip="$skip" --set analyses.transient.output_stride=100000 \
    -o "$dir" $extra > "$out/log" 2>&1 || { cat "$out/log" >&2; exit 1; }
  us=$(grep -o '([0-9.e+-]* us per step)' "$out/log" | tr -d '(' | cut -d' ' -f1)
  [[ -n $us ]] || { echo "no 'us per step' in the log of $label" >&2; cat "$out/log" >&2; exit 1; }
  printf '%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$us" "$(cat "$out/mem")" "$dir" >> "$out/rows.tsv"
}
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD 2>/dev/null || commit="$commit + local changes"
echo "FE shafts, transient cost per step: $duration s simulated per run, $rounds round(s)" \
  "(every case once per round), Newmark, contact loss on, output stride 1e5"
echo "  $(date '+%d %b %Y %H:%M'), tree at $commit, binary $hygear" \
  "(modified $(date -r "$hygear" '+%d %b %H:%M'))"
echo "  $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores," \
  "load average $(cut -d' ' -f1-3 /proc/loadavg) at the start"
for ((r = 1; r <= rounds; ++r)); do
  for i in "${!cases[@]}"; do run "$i" "$r"; done
done
echo "  load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
labels=$(printf '%s\n' "${cases[@]}" | cut -d'|' -f1)
LABELS=$labels "$python" - "$out/rows.tsv" <<'EOF'
import json, os, statistics, sys
labels = os.environ["LABELS"].split("\n")
runs = {}
for line in open(sys.argv[1]):
    i, r, us, mem, folder = line.rstrip("\n").split("\t")
    runs.setdefault(int(i), []).append((float(us), int(mem), folder))
def summary(folder):
    return json.load(open(os.path.join(folder, "summary.json")))
rows = []
for i, label in enumerate(labels):
    s = summary(runs[i][0][2])
    m, d = s["model"], s["dynamic"]
    us = [u for u, _, _ in runs[i]]
    nodes = sum(len(f["nodes"]) for f in m.get("fe_shafts", []))
    rows.append(dict(label=label, dofs=m["dofs"], nodes=nodes, steps=d["steps"],
                     facts=d["factorizations"], us=statistics.median(us), lo=min(us),
                     hi=max(us), strategy=d["strategy_used"], solver=d["solver"],
                     mem=max(k for _, k, _ in runs[i]) / 1024, warnings=d.get("warnings", []),
                     subdivided=d.get("subdivided_steps", 0), dynamic=d))
ref = rows[0]["us"]
print(f"{'case':34s} {'DOFs':>5s} {'shaft nodes':>11s} {'steps':>6s} {'facts':>5s}"
      f" {'us/step (median, min - max)':>28s} {'ratio':>6s}  {'strategy':17s} {'peak':>6s}")
for w in rows:
    spread = f"{w['us']:8.1f} ({w['lo']:.1f} - {w['hi']:.1f})"
    print(f"{w['label']:34s} {w['dofs']:5d} {w['nodes'] or '-':>11} {w['steps']:6d}"
          f" {w['facts']:5d} {spread:>28s} {w['us'] / ref:6.2f}"
          f"  {w['strategy'] + ', ' + w['solver']:17s} {w['mem']:4.0f} MB")
for w in rows:
    if w["warnings"] or w["subdivided"]:
        print(f"  {w['label']}: {w['subdivided']} subdivided steps; warnings: {w['warnings']}")
# Cost per added DOF between the drivetrain sizes (default strategy): flat when linear.
fe = [w for w in rows[1:] if w["strategy"] != "refactor"]
for a, b in zip(fe, fe[1:]):
    print(f"  {a['label']} -> {b['label']}: +{b['dofs'] - a['dofs']} DOFs,"
          f" +{b['us'] - a['us']:.1f} us/step = {(b['us'] - a['us']) / (b['dofs'] - a['dofs']) * 1e3:.1f}"
          " ns per added DOF")
# The two strategies at ~300 nodes must agree (same model, same steps).
def flat(x, p=""):
    if isinstance(x, dict):
        for k, v in x.items(): yield from flat(v, p + k + ".")
    elif isinstance(x, (int, float)) and not isinstance(x, bool):
        yield p[:-1], float(x)
same = [w for w in rows if w["dofs"] == rows[3]["dofs"]]
if len(same) == 2:
    a, b = (dict(flat({k: w["dynamic"].get(k) for k in ("dynamic_load_factor", "load_sharing",
                                                         "out_of_contact_fraction")}))
            for w in same)
    diff = max(((abs(a[k] - b[k]) / max(abs(a[k]), 1e-300), k) for k in a if k in b),
               default=(0.0, "-"))
    print(f"  largest relative difference of the dynamic summary, refactor against"
          f" {same[0]['strategy']} at {same[0]['dofs']} DOFs: {diff[0]:.2e} ({diff[1]})")
EOF
