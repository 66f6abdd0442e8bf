#!/usr/bin/python3
"""Peer check of meshes/make_housing.py with CalculiX: writes the same full housing mesh as a
CalculiX input (C3D8I incompatible-mode hexahedra, feet clamped, each seat's tied wall nodes
bound to a reference node and a rotation node by the same linear rigid-tie equations
u = u_ref + theta x (x - x_ref), *EQUATION), runs ccx if it is installed and compares the lowest
natural frequencies with full_frequencies.csv.

usage: check_housing_ccx.py [--work DIR] [--compare CSV] [--count N] [--ccx PATH] [--no-run]
                            [make_housing.py mesh options: --element-size, --thickness, ...]
The mesh options must be those the compared full_frequencies.csv was made with.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import make_housing as mh  # noqa: E402
import numpy as np  # noqa: E402


def write_inp(path, args, seats, mesh, clamped, tied, count):
    nodes, cells = mesh["nodes"], mesh["cells"]
    nn = len(nodes)
    with open(path, "w") as fh:
        fh.write("** housing mesh of meshes/make_housing.py, for the CalculiX peer check\n")
        fh.write("*NODE, NSET=NALL\n")
        for i, (x, y, z) in enumerate(nodes):
            fh.write(f"{i + 1}, {x:.15g}, {y:.15g}, {z:.15g}\n")
        # per seat: a reference node (translations) and a rotation node (its translations are
        # the seat's rotations rx, ry, rz), at the seat centre
        for s, (_, x, y, z) in enumerate(seats):
            fh.write(f"{nn + 2 * s + 1}, {x:.15g}, {y:.15g}, {z:.15g}\n")
            fh.write(f"{nn + 2 * s + 2}, {x:.15g}, {y:.15g}, {z:.15g}\n")
        fh.write("*ELEMENT, TYPE=C3D8I, ELSET=EALL\n")
        for e, c in enumerate(cells):
            fh.write(f"{e + 1}, " + ", ".join(str(int(v) + 1) for v in c) + "\n")
        if len(clamped):
            fh.write("*NSET, NSET=FEET\n")
            for k in range(0, len(clamped), 12):
                fh.write(", ".join(str(int(v) + 1) for v in clamped[k:k + 12]) + "\n")
            fh.write("*BOUNDARY\nFEET, 1, 3\n")
        fh.write("*EQUATION\n")
        for s, sel in enumerate(tied):
            ref, rot = nn + 2 * s + 1, nn + 2 * s + 2
            for nd in sel:
                d = nodes[nd] - np.array(seats[s][1:4])
                # theta x d = (ty dz - tz dy, tz dx - tx dz, tx dy - ty dx)
                rows = (((2, d[2]), (3, -d[1])), ((3, d[0]), (1, -d[2])),
                        ((1, d[1]), (2, -d[0])))
                for c in range(3):
                    terms = [(nd + 1, c + 1, 1.0), (ref, c + 1, -1.0)]
                    terms += [(rot, j, -v) for j, v in rows[c] if abs(v) > 1e-14]
                    fh.write(f"{len(terms)}\n")
                    fh.write(", ".join(f"{a}, {b}, {v:.15g}" for a, b, v in terms) + "\n")
        fh.write("*MATERIAL, NAME=STEEL\n*ELASTIC\n"
                 f"{args.youngs_modulus:.15g}, {args.poisson_ratio:.15g}\n"
                 f"*DENSITY\n{args.density:.15g}\n")
        fh.write("*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n")
        fh.write(f"*STEP\n*FREQUENCY, SOLVER=SPOOLES\n{count}\n*END STEP\n")
        # static step: the seat loads of make_housing.py's static check
        fb = mh.seat_loads(len(seats))
        fh.write("*NSET, NSET=SEATS\n" + ", ".join(str(nn + k + 1) for k in range(2 * len(seats)))
                 + "\n")
        fh.write("*STEP\n*STATIC, SOLVER=SPOOLES\n*CLOAD\n")
        for s in range(len(seats)):
            for c in range(5):
                node = nn + 2 * s + (1 if c < 3 else 2)
                fh.write(f"{node}, {c % 3 + 1}, {fb[5 * s + c]:.15g}\n")
        fh.write("*NODE PRINT, NSET=SEATS\nU\n*END STEP\n")


def read_dat_frequencies(path):
    """Frequencies [Hz] from the eigenvalue table of a ccx .dat file."""
    freqs, on = [], False
    with open(path) as fh:
        for line in fh:
            if "E I G E N V A L U E   O U T P U T" in line:
                on, freqs = True, []
                continue
            if on:
                parts = line.split()
                if len(parts) >= 4 and parts[0].isdigit():
                    freqs.append(float(parts[3]))
                elif freqs and not parts:
                    on = False
    return freqs


def read_dat_displacements(path):
    """{node: (ux, uy, uz)} of the last displacement table of a ccx .dat file."""
    disp, on = {}, False
    with open(path) as fh:
        for line in fh:
            if line.strip().startswith("displacements"):
                on, disp = True, {}
                continue
            if on:
                parts = line.split()
                if len(parts) == 4 and parts[0].isdigit():
                    disp[int(parts[0])] = tuple(float(v) for v in parts[1:])
                elif disp and parts:
                    on = False
    return disp


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--work", help="folder for housing.inp and the ccx results "
                                  "(default: a temporary folder, removed afterwards)")
    p.add_argument("--compare", default=os.path.join(HERE, "wtg-1.5mw", "full_frequencies.csv"),
                   help="full_frequencies.csv of make_housing.py to compare with")
    p.add_argument("--count", type=int, default=10, help="number of frequencies compared")
    p.add_argument("--ccx", default=shutil.which("ccx"), help="the ccx executable")
    p.add_argument("--no-run", action="store_true", help="only write housing.inp")
    own, rest = p.parse_known_args()
    args = mh.parse_args(rest)
    seats = mh.load_seats(args.seats) if args.seats else list(mh.DEFAULT_SEATS)
    mh.check_seat_names(seats)
    mesh = mh.build_mesh(args, seats)
    feet = mh.find_feet(args, mesh["nodes"])
    clamped = np.zeros(0, int) if args.no_feet else feet
    tied = mh.find_seat_nodes(args, seats, mesh, clamped)

    work = own.work or tempfile.mkdtemp(prefix="housing-ccx-")
    os.makedirs(work, exist_ok=True)
    inp = os.path.join(work, "housing.inp")
    write_inp(inp, args, seats, mesh, clamped, tied, own.count)
    print(f"wrote {inp}: {len(mesh['nodes'])} nodes, {len(mesh['cells'])} C3D8I elements, "
          f"{len(clamped)} clamped nodes, {sum(len(t) for t in tied)} tied nodes")
    if own.no_run:
        return 0
    if not own.ccx:
        print("ccx not found (Debian package calculix-ccx): skipping the run")
        return 0
    env = dict(os.environ, OMP_NUM_THREADS="1", CCX_NPROC_STIFFNESS="1",
               CCX_NPROC_EQUATION_SOLVER="1", NUMBER_OF_PROCESSORS="1")
    t0 = time.time()
    with open(os.path.join(work, "ccx.log"), "w") as log:
        rc = subprocess.run([own.ccx, "-i", "housing"], cwd=work, env=env, stdout=log,
                            stderr=subprocess.STDOUT).returncode
    print(f"ccx finished with status {rc} in {time.time() - t0:.0f} s (log {work}/ccx.log)")
    f_ccx = read_dat_frequencies(os.path.join(work, "housing.dat")) if rc == 0 else []
    if len(f_ccx) < own.count:
        print("no (or too few) frequencies in housing.dat")
        return 1
    f_ref = np.loadtxt(own.compare, delimiter=",", skiprows=1)[:, 1]
    n = min(own.count, len(f_ref))
    print(f"mode, make_housing.py full model [Hz] ({own.compare}), ccx C3D8I [Hz], "
          "relative difference")
    worst = 0.0
    for i in range(n):
        d = (f_ccx[i] - f_ref[i]) / f_ref[i] if f_ref[i] > 1e-3 else float("nan")
        if not math.isnan(d):
            worst = max(worst, abs(d))
        print(f"  {i + 1:2d} {f_ref[i]:10.3f} {f_ccx[i]:10.3f} {d:+.2e}")
    print(f"largest relative difference {worst:.2e}")
    # static: seat displacements under the same seat loads, ccx vs make_housing.py
    if not args.no_feet:
        fm = mh.full_model(args, seats)
        fl = np.zeros(fm["Kf"].shape[0])
        nb = 5 * len(seats)
        fl[:nb] = mh.seat_loads(len(seats))
        u = mh.factor(fm["Kf"]).solve(fl)
        disp = read_dat_displacements(os.path.join(work, "housing.dat"))
        nn = len(mesh["nodes"])
        u_ccx = np.array([disp[nn + 2 * s + (1 if c < 3 else 2)][c % 3]
                          for s in range(len(seats)) for c in range(5)])
        dev = np.abs(u_ccx - u[:nb]).max() / np.abs(u[:nb]).max()
        print(f"static seat loads: interface displacements, ccx vs make_housing.py, max "
              f"difference / max displacement {dev:.1e} (ccx prints 7 digits)")
    if not own.work:
        shutil.rmtree(work)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except mh.InputError as e:
        print(f"check_housing_ccx.py: error: {e}", file=sys.stderr)
        sys.exit(1)
