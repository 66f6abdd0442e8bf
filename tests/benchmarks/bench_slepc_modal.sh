#!/usr/bin/env bash
# The lowest modes of a large solid ring, Spectra + CHOLMOD (method shift-invert) against
# SLEPc + MUMPS (method slepc), side by side in one run. The model: cases/wtg-1.5mw with its
# FE ring as a 3-D hexahedral mesh of the toothed ring (meshes/make_ring_mesh.py with the
# bundled 3-D mesh's parameters and element size SIZE: 0.025 m gives 99 180 DOFs). Each method
# solves for COUNT modes in a process of its own (build/bin/hygear_bench_modal: one solve),
# RUNS times in interleaved rounds, one thread each (OMP and OpenBLAS threads 1; MPI np = 1).
# Prints per method the eigen solve's time and the whole process's wall time (median and
# range), the solve's peak resident memory (/usr/bin/time -v; the driver resets the peak after
# the set-up, whose own peak is printed first) and the solver's own share of it, and the
# largest relative difference of its frequencies from Spectra's. Not part of ctest; about
# 5 min at the defaults on 2 cores. Needs Debian's python3-gmsh and a build with SLEPc.
#   bash tests/benchmarks/bench_slepc_modal.sh [build/bin] [runs 3] [count 20] [size 0.025]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build/bin}
runs=${2:-3}
count=${3:-20}
size=${4:-0.025}
bench=$bin/hygear_bench_modal
[[ -x $bench ]] || { echo "no $bench: cmake --build build --target hygear_bench_modal" >&2; exit 1; }
cores=$(nproc)  # before OMP_NUM_THREADS, which nproc obeys
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# The 3-D ring of cases/wtg-1.5mw (meshes/make_case_meshes.sh) at element size $size.
/usr/bin/python3 meshes/make_ring_mesh.py --teeth 99 --module 0.0140714 --pressure-angle 20.1587 \
  --rim 0.041853 --supports 24 --dim 3 --size "$size" --face-width 0.31739 --layers 1 \
  -o "$out/ring.msh" > "$out/mesh.log" 2>&1
set_args=(--set model.ring=fe --set flexible_rings.0.rim=solid
          --set "flexible_rings.0.mesh_3d=$out/ring.msh")
one() {  # method, label: appends "label wall_s peak_kB <the driver's line>" to $out/results
  local method=$1 label=$2
  /usr/bin/time -v -o "$out/time" "$bench" cases/wtg-1.5mw/case.yaml "$method" "$count" \
    cholmod "${set_args[@]}" > "$out/line" 2> "$out/err" ||
    { cat "$out/err" >&2; exit 1; }
  local wall peak
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0;
    for (i = 1; i <= n; ++i) s = s * 60 + t[i]; print s }' "$out/time")
  peak=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$out/time")
  echo "$label $wall $peak $(cat "$out/line")" >> "$out/results"
}
one none set-up
for ((r = 0; r < runs; ++r)); do
  one shift-invert spectra+cholmod
  one slepc slepc+mumps
done
cat > "$out/table.py" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    w = line.split()
    label, wall, peak = w[0], float(w[1]), int(w[2]) / 1024
    kv = dict(zip(w[3::2], w[4::2]))
    hz = [float(x) for x in w[w.index("hz") + 1:]] if "hz" in w else []
    mb = lambda key: int(kv[key]) / 1024 if key in kv else 0.0
    rows.setdefault(label, []).append(dict(
        solve=float(kv.get("solve_s", 0)), wall=wall, peak=peak, setup=float(kv["setup_s"]),
        setup_peak=mb("setup_peak_kB"), own=mb("solve_peak_kB") - mb("rss_kB"), hz=hz,
        method=kv.get("method", "-"), dofs=int(kv["dofs"]), mass_check=kv.get("mass_check_s")))
cell = lambda v: f"{statistics.median(v):6.2f} [{min(v):.2f}, {max(v):.2f}]"
med = lambda r, key: statistics.median(x[key] for x in r)
ref = rows["spectra+cholmod"][0]["hz"]
s = rows["set-up"][0]
print(f"wtg-1.5mw with a 3-D solid ring: {s['dofs']} DOFs, the lowest {sys.argv[3]} modes, "
      f"{sys.argv[2]} runs per method; {sys.argv[4]} cores, 1 thread, np = 1")
print(f"set-up (read, mesh, assembly): {s['setup']:.2f} s, peak {s['setup_peak']:.0f} MB; "
      f"in each solve, the Cholesky of M that checks it: {float(s['mass_check']):.2f} s")
print(f"{'method':<21} {'eigen solve [s]':>20} {'process wall [s]':>20} {'solve peak':>10} "
      f"{'solver own':>10}  max |df|/f")
for label in ("spectra+cholmod", "slepc+mumps"):
    r = rows[label]
    df = max(abs(a - b) / b for run in r for a, b in zip(run["hz"], ref) if b > 1e-3)
    print(f"{r[0]['method']:<21} {cell([x['solve'] for x in r]):>20} "
          f"{cell([x['wall'] for x in r]):>20} {med(r, 'peak'):7.0f} MB {med(r, 'own'):7.0f} MB"
          f"  {df:.1e}")
print("solve peak: /usr/bin/time -v's maximum resident set size, i.e. the peak since the solve "
      "started\n(the driver resets it after the set-up); solver own: that peak less the resident "
      "memory at\nthe start; max |df|/f: largest relative difference from Spectra's first run, "
      "elastic modes, all runs")
PY
/usr/bin/python3 "$out/table.py" "$out/results" "$runs" "$count" "$cores"
