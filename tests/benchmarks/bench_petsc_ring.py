#!/usr/bin/python3
"""Large 3-D rims on PETSc (issue 13, item 7): time per phase, memory, side by side.

The wtg-1.5mw gearbox with its toothed ring as a 3-D solid rim (meshes/make_ring_mesh.py, eight-
node hexahedra with incompatible modes), meshed finer to about --dofs unknowns each, solved by

  static     `hygear static --ring fe` (the gearbox's static load sharing at one carrier angle)
             with CHOLMOD, PETSc + MUMPS LU (the default of --solver petsc), PETSc + MUMPS
             Cholesky, and PETSc CG + GAMG with the rigid-body near-null space (rtol 1e-8);
  transient  --steps time steps of `hygear transient` (low-rank strategy: J0 factored once, then
             solves per step) with CHOLMOD and PETSc + MUMPS;
  amg        only CG + GAMG at --amg-dofs (a direct factor of 1e6 3-D unknowns does not fit the
             time of a benchmark on 2 cores);
  calculix   the same rim mesh alone in CalculiX (C3D8I, the same element; the support groups'
             nodes fixed, a radial load on a flank), its *STATIC solve with its default solver
             (SPOOLES in Debian's ccx): the peer's cost of one assembly + factorisation + solve.

  modal      the lowest --modes modes by shift-invert (Spectra's Lanczos on rank 0, its solves by
             CHOLMOD or by PETSc + MUMPS);

Per run: wall time, peak memory (/usr/bin/time: the largest process, and all ranks together),
and PETSc's phases from -log_view (symbolic and numeric factorisation, KSP solve, PC set-up;
the slowest rank's; "rest" = wall - PETSc's phases: reading, assembly, output). Every PETSc
configuration runs on each of --ranks (np = 1 without mpirun; np > 1 under `mpirun --bind-to
core`, the run's solves shared among the ranks, doc/petsc.md). Every configuration runs
--repeat times in interleaved rounds; median and range printed. OMP_NUM_THREADS=1 (set here).
Not part of ctest; meshes are made in a temporary folder.

usage: bench_petsc_ring.py [--hygear build/bin/hygear] [--dofs 1e5,3e5] [--amg-dofs 1e6]
                           [--repeat 3] [--steps 200] [--ranks 1,2] [--modes 20]
                           [--no-calculix] [--only static,modal,transient,amg,calculix]
                           [--static-solvers cholmod,petsc-mumps-lu,...]
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASE = os.path.join(ROOT, "cases", "wtg-1.5mw")
# The bundled 3-D rim's geometry (meshes/make_case_meshes.sh): 84 000 DOFs at size 0.03, 1 layer.
RING = ["--teeth", "99", "--module", "0.0140714", "--pressure-angle", "20.1587", "--rim",
        "0.041853", "--supports", "24", "--dim", "3", "--face-width", "0.31739"]
PHASES = ["MatLUFactorSym", "MatLUFactorNum", "MatCholFctrSym", "MatCholFctrNum", "PCSetUp",
          "KSPSolve", "MatSolve"]


def node_count(path):
    """Nodes of a gmsh .msh 4 file (the $Nodes header's second number)."""
    with open(path) as f:
        for line in f:
            if line.startswith("$Nodes"):
                return int(next(f).split()[1])
    raise ValueError("no $Nodes in " + path)


def make_mesh(folder, dofs):
    """A 3-D rim of about `dofs` unknowns (3 per node). The in-plane element size follows 1e5 at
    0.0275 m; the in-plane node count does not grow as 1 / size^2 (the teeth fix part of it:
    2 layers at 0.0188 m gave 189 000, not 3e5), so the layers over the face width are chosen
    from a 1-layer mesh's count: a layer adds two node planes (the subdivision)."""
    size = 0.0275 * min(1.0, (1e5 / dofs) ** 0.25)
    path = os.path.join(folder, "ring-%d.msh" % int(dofs))

    def mesh(layers):
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "meshes", "make_ring_mesh.py")] +
                       RING + ["--size", "%.5f" % size, "--layers", str(layers), "-o", path],
                       check=True, stdout=subprocess.DEVNULL)

    mesh(1)
    per_plane = node_count(path) / 3.0  # 1 layer: 3 node planes
    layers = max(1, int(round((dofs / 3.0 / per_plane - 1) / 2)))
    if layers > 1:
        mesh(layers)
    return path


def log_view_phases(text):
    times = {}
    for name in PHASES:
        m = re.search(r"^%s\s+(\d+)\s+\S+\s+(\S+)" % name, text, re.M)
        if m:
            times[name] = (int(m.group(1)), float(m.group(2)))
    m = re.search(r"iterations (\d+)", text)
    if m:
        times["iterations"] = (int(m.group(1)), 0.0)
    return times


def mpirun(ranks):
    """mpirun for `ranks` ranks, one per core (refused when ranks > cores: that is not scaling)."""
    m = ["mpirun", "-np", str(ranks), "--bind-to", "core"]
    if os.geteuid() == 0:
        m.append("--allow-run-as-root")
    return m


def run(cmd, env_extra=None, ranks=0):
    """Runs cmd (under mpirun with `ranks` ranks when ranks > 0); wall time, peak resident memory
    of the largest process and of all of them together [MB], and the output."""
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    env.update(env_extra or {})
    folder = tempfile.mkdtemp(prefix="bench-time-")
    try:
        stamp = os.path.join(folder, "peak")
        if ranks > 0:  # every rank measured on its own
            full = mpirun(ranks) + ["sh", "-c", 'exec /usr/bin/time -f %M -o "$0.$OMPI_COMM_WORLD_RANK" "$@"',
                                    stamp] + cmd
        else:
            full = ["/usr/bin/time", "-f", "%M", "-o", stamp + ".0"] + cmd
        start = time.perf_counter()
        p = subprocess.run(full, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - start
        peaks = [float(open(os.path.join(folder, f)).read().split()[-1]) / 1024
                 for f in os.listdir(folder)]
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    if p.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (p.returncode, " ".join(full), p.stderr[-2000:]))
    return wall, (max(peaks), sum(peaks)), p.stdout + p.stderr


STATIC_SOLVERS = {
    "cholmod": ("cholmod", ""),
    "petsc-mumps-lu": ("petsc", ""),
    "petsc-mumps-cholesky": ("petsc", "-pc_type cholesky"),
    "petsc-cg-gamg": ("petsc", "-ksp_type cg -pc_type gamg -ksp_rtol 1e-8"),
}


def hygear_cmd(hygear, command, mesh, out, solver, options, extra):
    cmd = [hygear, command, CASE, "--ring", "fe", "-q", "-o", out,
           "--set", "flexible_rings.0.rim=solid", "--set", "flexible_rings.0.mesh_3d=" + mesh]
    if command == "static":
        cmd += ["--set", "analyses.static.solver=" + solver, "--set",
                "analyses.static.revolution_steps=0"]
    elif command == "modal":
        cmd += ["--set", "analyses.modal.solver=" + solver]
    else:
        cmd += ["--solver", solver]
    if options:
        cmd += ["--petsc-options", options]
    return cmd + extra


def summarise(label, rows):
    walls = [r[0] for r in rows]
    mems = [r[1][0] for r in rows]
    totals = [r[1][1] for r in rows]
    phases = {}
    for r in rows:
        for k, (count, t) in r[2].items():
            phases.setdefault(k, []).append((count, t))
    text = "  %-34s wall %8.2f s (%.2f-%.2f)  peak %7.0f MB" % (
        label, statistics.median(walls), min(walls), max(walls), max(mems))
    if max(totals) > max(mems):
        text += " (all ranks %.0f MB)" % max(totals)
    petsc_total = 0.0
    parts = []
    for k in ["MatLUFactorSym", "MatLUFactorNum", "MatCholFctrSym", "MatCholFctrNum", "PCSetUp",
              "KSPSolve"]:
        if k in phases:
            t = statistics.median(x[1] for x in phases[k])
            parts.append("%s %.2f s (x%d)" % (k, t, phases[k][0][0]))
    if "iterations" in phases:
        parts.append("KSP iterations %d" % phases["iterations"][0][0])
    if "PCSetUp" in phases:
        petsc_total += statistics.median(x[1] for x in phases["PCSetUp"])
    if "KSPSolve" in phases:
        petsc_total += statistics.median(x[1] for x in phases["KSPSolve"])
    if parts:
        text += "\n      " + ", ".join(parts)
        text += "\n      rest (reading, assembly, output) %.2f s" % (
            statistics.median(walls) - petsc_total)
    print(text, flush=True)


def step_time(text):
    m = re.search(r"\(([0-9.e+]+) us per step\)", text)
    return float(m.group(1)) if m else float("nan")


def calculix_input(mesh, path):
    """The rim alone for ccx: nodes, C3D8I, the support groups' nodes fixed, a load."""
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Verbosity", 0)
    gmsh.open(mesh)
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    etypes, etags, enodes = gmsh.model.mesh.getElements(3)
    fixed = set()
    for dim, tag in gmsh.model.getPhysicalGroups():
        name = gmsh.model.getPhysicalName(dim, tag)
        if name.startswith("support"):
            fixed.update(int(t) for t in gmsh.model.mesh.getNodesForPhysicalGroup(dim, tag)[0])
    gmsh.finalize()
    with open(path, "w") as f:
        f.write("*NODE\n")
        for i, t in enumerate(tags):
            f.write("%d,%.9g,%.9g,%.9g\n" % (t, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]))
        f.write("*ELEMENT,TYPE=C3D8I,ELSET=RIM\n")
        count = 0
        for et, en in zip(etags, enodes):
            for k, e in enumerate(et):
                nodes = en[8 * k:8 * k + 8]
                f.write("%d,%s\n" % (e, ",".join(str(int(n)) for n in nodes)))
                count += 1
        f.write("*NSET,NSET=FIXED\n")
        for i, t in enumerate(sorted(fixed)):
            f.write("%d%s" % (t, ",\n" if i % 8 == 7 else ","))
        f.write("\n*MATERIAL,NAME=STEEL\n*ELASTIC\n2.06e11,0.3\n*DENSITY\n7850\n")
        f.write("*SOLID SECTION,ELSET=RIM,MATERIAL=STEEL\n*BOUNDARY\nFIXED,1,3\n")
        f.write("*STEP\n*STATIC\n*CLOAD\n%d,1,1.0e5\n*NODE FILE\nU\n*END STEP\n" % int(tags[0]))
    return len(tags) * 3, len(fixed)


def configurations(solvers, ranks):
    """(label, solver, PETSc options, ranks) for each serial solver and each PETSc one at each
    rank count (0 = no mpirun, PETSc on one process)."""
    out = []
    for label in solvers:
        solver, options = STATIC_SOLVERS[label]
        if solver != "petsc":
            out.append((label, solver, options, 0))
            continue
        for k in ranks:
            out.append((label + (" np=%d" % k if k > 1 else " np=1"), solver, options,
                        k if k > 1 else 0))
    return out


def measure(hygear, command, mesh, out, configs, repeat, extra_of, log_step=False):
    rows = {c[0]: [] for c in configs}
    per_step = {c[0]: [] for c in configs}
    for _ in range(repeat):
        for label, solver, options, ranks in configs:
            opts = (options + " -log_view -ksp_converged_reason").strip()
            cmd = hygear_cmd(hygear, command, mesh, out, solver,
                             opts if solver == "petsc" else "", extra_of(solver))
            if log_step:
                cmd.remove("-q")  # its log line gives the time per step
            wall, mem, text = run(cmd, ranks=ranks)
            rows[label].append((wall, mem, log_view_phases(text)))
            per_step[label].append(step_time(text))
    for label, r in rows.items():
        summarise(label, r)
        if log_step:
            st = per_step[label]
            print("      per step %.0f us (%.0f-%.0f)" % (statistics.median(st), min(st), max(st)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hygear", default=os.path.join(ROOT, "build", "bin", "hygear"))
    ap.add_argument("--dofs", default="1e5,3e5")
    ap.add_argument("--amg-dofs", default="1e6", help="'' to skip")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--ranks", default="1,2", help="MPI rank counts for the PETSc runs")
    ap.add_argument("--modes", type=int, default=20)
    ap.add_argument("--no-calculix", action="store_true")
    ap.add_argument("--only", default="static,modal,transient,amg,calculix")
    ap.add_argument("--static-solvers", default=",".join(STATIC_SOLVERS),
                    help="comma list of " + ", ".join(STATIC_SOLVERS))
    a = ap.parse_args()
    only = set(a.only.split(","))
    ranks = [int(k) for k in a.ranks.split(",") if k]
    hygear = os.path.abspath(a.hygear)
    folder = tempfile.mkdtemp(prefix="bench-petsc-ring-")
    try:
        print("machine: %d cores; PETSc on np = %s ranks (mpirun --bind-to core for np > 1); "
              "OMP_NUM_THREADS=1; %d runs each, interleaved" % (os.cpu_count(), a.ranks,
                                                                a.repeat))
        sizes = [float(x) for x in a.dofs.split(",") if x]
        for dofs in sizes:
            mesh = make_mesh(folder, dofs)
            out = os.path.join(folder, "out")
            _, _, text = run(hygear_cmd(hygear, "static", mesh, out, "cholmod", "", []))
            model = json.load(open(os.path.join(out, "summary.json")))["model"]
            print("\n== 3-D rim, target %.0e DOFs: the gearbox has %d DOFs" % (dofs,
                                                                              model["dofs"]))
            if "static" in only:
                print("static (one carrier angle, contact iterations included):")
                measure(hygear, "static", mesh, out,
                        configurations(a.static_solvers.split(","), ranks), a.repeat,
                        lambda solver: [])
            if "modal" in only:
                print("modal (%d modes, shift-invert: Spectra on rank 0, the solves by the "
                      "solver):" % a.modes)
                measure(hygear, "modal", mesh, out,
                        configurations(["cholmod", "petsc-mumps-lu"], ranks), a.repeat,
                        lambda solver: ["--set", "analyses.modal.method=shift-invert", "--set",
                                        "analyses.modal.count=%d" % a.modes])
            if "transient" in only:
                dt = 6.416e-05  # the case's step at 32 steps per mesh period
                print("transient (%d steps, low-rank strategy):" % a.steps)
                measure(hygear, "transient", mesh, out,
                        configurations(["cholmod", "petsc-mumps-lu"], ranks), a.repeat,
                        lambda solver: ["--duration", "%.9g" % (a.steps * dt), "--vtk-stride",
                                        "0", "--skip", "0", "--set",
                                        "analyses.transient.quasi_static=off"], log_step=True)
            if "calculix" in only and not a.no_calculix and shutil.which("ccx"):
                inp = os.path.join(folder, "rim.inp")
                n, nfixed = calculix_input(mesh, inp)
                walls = []
                for _ in range(a.repeat):
                    start = time.perf_counter()
                    subprocess.run(["ccx", "-i", inp[:-4]], cwd=folder, check=True,
                                   stdout=subprocess.DEVNULL,
                                   env=dict(os.environ, OMP_NUM_THREADS="1"))
                    walls.append(time.perf_counter() - start)
                print("calculix: the rim alone, %d DOFs (%d fixed nodes), *STATIC, C3D8I:"
                      " wall %.2f s (%.2f-%.2f)" % (n, nfixed, statistics.median(walls),
                                                   min(walls), max(walls)))
            os.remove(mesh)
        if a.amg_dofs and "amg" in only:
            dofs = float(a.amg_dofs)
            mesh = make_mesh(folder, dofs)
            out = os.path.join(folder, "out")
            print("\n== 3-D rim, target %.0e DOFs, static, CG + GAMG:" % dofs, flush=True)
            measure(hygear, "static", mesh, out, configurations(["petsc-cg-gamg"], ranks),
                    a.repeat, lambda solver: [])
            model = json.load(open(os.path.join(out, "summary.json")))["model"]
            print("  (the gearbox has %d DOFs)" % model["dofs"])
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
