#!/usr/bin/python3
"""Finite-element model and Craig-Bampton reduction of a thick-walled steel box gearbox housing,
exported as a superelement for HyGear (doc/housing.md).

The housing is a hollow box (walls only) with an internal transverse wall, meshed as a single
structured grid of the box volume of which only the cells inside a wall are kept (so the walls
share their nodes where they meet). Elements: 8-node hexahedra with Wilson's nine incompatible
(bubble) modes, derivatives of the bubbles from the centre Jacobian scaled by det J0 / det J
(Taylor, Beresford & Wilson 1976), statically condensed; 2 x 2 x 2 Gauss; consistent mass.
The housing is clamped on four foot patches of the bottom face (y = ymin). Each bearing seat is a
rigid (RBE2-like) master node with 6 DOFs (x, y, z, rx, ry, rz) tied to all nodes of its wall
within the seat radius of the seat axis (u = u_m + theta_m x (x - x_m)); the tied nodes' DOFs
are replaced by the master's. The shaft axis is z; a seat's interface DOFs are x, y, z, rx, ry
(the bearing turns freely about z, so the master's rz is an interior DOF).

Craig-Bampton (Craig & Bampton 1968): boundary B = the seats' interface DOFs, interior I = all
other unclamped DOFs; constraint modes Psi = -K_II^-1 K_IB, the lowest --modes fixed-interface
normal modes Phi of (K_II, M_II), mass-normalised; T = [[I, 0], [Psi, Phi]],
K_r = T' K T, M_r = T' M T. Reduced DOFs: the interface DOFs seat by seat (x y z rx ry), then
the modal coordinates.

Outputs in -o: stiffness.mtx, mass.mtx (Matrix Market, full symmetric, 1-based), interface.txt,
frequencies.csv (reduced model), full_frequencies.csv (full model), README.md.

Example (the bundled superelement meshes/housing/wtg-1.5mw/):
  OMP_NUM_THREADS=1 /usr/bin/python3 meshes/make_housing.py -o meshes/housing/wtg-1.5mw

Seats: --seats FILE (YAML or JSON), either a list of {name: ..., x: ..., y: ..., z: ...} or a
mapping name: [x, y, z]; every seat must lie on a transverse wall (front, back or internal).
SI units throughout (m, kg, N, Pa, rad, s).
"""
import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import shlex  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import scipy  # noqa: E402
import scipy.linalg  # noqa: E402
import scipy.sparse as sp  # noqa: E402
import scipy.sparse.linalg as spla  # noqa: E402

GENERATOR = "meshes/make_housing.py (HyGear)"

DEFAULT_SEATS = [
    ("carrier-bearing", 0.0, 0.0, -0.25),
    ("lss-a", 0.0, 0.0, 0.80),
    ("lss-b", 0.0, 0.0, 1.90),
    ("iss-a", 0.623, 0.0, 0.80),
    ("iss-b", 0.623, 0.0, 1.90),
    ("hss-a", 1.018, 0.0, 0.80),
    ("hss-b", 1.018, 0.0, 1.90),
]
DEFAULT_BOX = (-0.85, 1.35, -0.85, 0.85, -0.25, 1.90)
INTERFACE_DIRS = ("x", "y", "z", "rx", "ry")
TOL = 1e-9


class InputError(Exception):
    pass


# --------------------------------------------------------------------------------------------
# Element: 8-node hexahedron with incompatible modes
# --------------------------------------------------------------------------------------------
# gmsh / CalculiX node order: bottom face (zeta = -1) counter-clockwise, then the top face.
NAT = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], dtype=float)
_g = 1.0 / math.sqrt(3.0)
GAUSS = np.array([[a, b, c] for c in (-_g, _g) for b in (-_g, _g) for a in (-_g, _g)])


def shape(xi):
    """N (npt, 8) and dN/dxi (npt, 3, 8) at natural points xi (npt, 3)."""
    t = 1.0 + xi[:, None, :] * NAT[None, :, :]          # (npt, 8, 3)
    N = 0.125 * t.prod(axis=2)
    dN = np.empty((xi.shape[0], 3, 8))
    for i in range(3):
        others = [j for j in range(3) if j != i]
        dN[:, i, :] = 0.125 * NAT[None, :, i] * t[:, :, others[0]] * t[:, :, others[1]]
    return N, dN


N_GP, DN_GP = shape(GAUSS)
_, DN_C = shape(np.zeros((1, 3)))
# Bubbles P_k = 1 - xi_k^2: dP_k/dxi_i = -2 xi_k delta_ik, (ngp, 3 [i], 3 [k])
DP_GP = np.zeros((8, 3, 3))
for _k in range(3):
    DP_GP[:, _k, _k] = -2.0 * GAUSS[:, _k]


def elasticity(E, nu):
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    mu = E / (2 * (1 + nu))
    D = np.zeros((6, 6))
    D[:3, :3] = lam
    D[np.arange(3), np.arange(3)] += 2 * mu
    D[np.arange(3, 6), np.arange(3, 6)] = mu
    return D


def bmatrix(grad):
    """Strain-displacement matrices from gradients grad (..., 3, n) -> (..., 6, 3 n); Voigt
    xx, yy, zz, xy, yz, zx with engineering shear strains."""
    sh = grad.shape[:-2]
    n = grad.shape[-1]
    B = np.zeros(sh + (6, 3 * n))
    gx, gy, gz = grad[..., 0, :], grad[..., 1, :], grad[..., 2, :]
    B[..., 0, 0::3] = gx
    B[..., 1, 1::3] = gy
    B[..., 2, 2::3] = gz
    B[..., 3, 0::3] = gy
    B[..., 3, 1::3] = gx
    B[..., 4, 1::3] = gz
    B[..., 4, 2::3] = gy
    B[..., 5, 0::3] = gz
    B[..., 5, 2::3] = gx
    return B


def hex_parts(X, D, incompatible=True):
    """B (ne, 8, 6, 24), G (ne, 8, 6, 9), det J (ne, 8) for elements of corners X (ne, 8, 3)."""
    J = np.einsum("gia,eaj->egij", DN_GP, X)            # J_ij = dx_j / dxi_i
    detJ = np.linalg.det(J)
    if np.any(detJ <= 0):
        bad = int(np.argmax((detJ <= 0).any(axis=1)))
        raise InputError(f"inverted or degenerate hexahedron (element {bad})")
    grad = np.linalg.solve(J, np.broadcast_to(DN_GP, J.shape[:2] + (3, 8)))
    B = bmatrix(grad)
    if not incompatible:
        return B, None, detJ
    J0 = np.einsum("ia,eaj->eij", DN_C[0], X)
    detJ0 = np.linalg.det(J0)
    gradP = np.einsum("eij,gjk->egik", np.linalg.inv(J0), DP_GP)
    gradP *= (detJ0[:, None] / detJ)[:, :, None, None]  # Taylor, Beresford & Wilson 1976
    G = bmatrix(gradP)
    return B, G, detJ


def hex_matrices(X, E, nu, rho, incompatible=True):
    """Condensed stiffness K and consistent mass M (ne, 24, 24), DOFs (x1, y1, z1, ..., z8)."""
    X = np.asarray(X, dtype=float).reshape(-1, 8, 3)
    D = elasticity(E, nu)
    B, G, detJ = hex_parts(X, D, incompatible)
    K = np.einsum("egpi,pq,egqj,eg->eij", B, D, B, detJ)
    if incompatible:
        Kua = np.einsum("egpi,pq,egqj,eg->eij", B, D, G, detJ)
        Kaa = np.einsum("egpi,pq,egqj,eg->eij", G, D, G, detJ)
        K = K - Kua @ np.linalg.solve(Kaa, np.transpose(Kua, (0, 2, 1)))
    K = 0.5 * (K + np.transpose(K, (0, 2, 1)))
    Ms = rho * np.einsum("ga,gb,eg->eab", N_GP, N_GP, detJ)
    M = np.zeros_like(K)
    for c in range(3):
        M[:, c::3, c::3] = Ms
    return K, M


def hex_gauss_stress(X, E, nu, u):
    """Stresses (8 Gauss points, 6) of one element of corners X for corner displacements u (24)
    with the incompatible modes condensed: alpha = -Kaa^-1 Kau u."""
    D = elasticity(E, nu)
    B, G, detJ = hex_parts(np.asarray(X, float).reshape(1, 8, 3), D)
    Kua = np.einsum("egpi,pq,egqj,eg->eij", B, D, G, detJ)[0]
    Kaa = np.einsum("egpi,pq,egqj,eg->eij", G, D, G, detJ)[0]
    alpha = -np.linalg.solve(Kaa, Kua.T @ u)
    eps = B[0] @ u + G[0] @ alpha
    return eps @ D.T


# --------------------------------------------------------------------------------------------
# Mesh
# --------------------------------------------------------------------------------------------
def axis_lines(lo, hi, slabs, must, optional, h, layers):
    """Grid lines of one axis: the box ends, the wall faces (slabs) and the must points always,
    the optional points (seat centre and rings, priority-ordered) unless within 0.4 h of a line
    already accepted; every interval divided into ceil(length / h) equal parts, intervals inside
    a wall's thickness into `layers` parts."""
    hard = [lo, hi] + [v for s in slabs for v in s] + list(must)
    acc = []
    for v in sorted(hard):
        if not acc or v - acc[-1] > TOL:
            acc.append(v)
    for v in optional:
        if lo + 0.4 * h < v < hi - 0.4 * h and all(abs(v - a) >= 0.4 * h for a in acc):
            acc.append(v)
    acc = sorted(acc)
    lines = [acc[0]]
    for a, b in zip(acc[:-1], acc[1:]):
        inside = any(s0 - TOL <= a and b <= s1 + TOL for s0, s1 in slabs)
        n = layers if inside else max(1, int(math.ceil((b - a) / h - 1e-9)))
        lines.extend(a + (b - a) * np.arange(1, n + 1) / n)
    lines = np.array(lines)
    lines[-1] = acc[-1]
    return lines


def build_mesh(args, seats):
    xmin, xmax, ymin, ymax, zmin, zmax = args.box
    t, h, f, r = args.thickness, args.element_size, args.foot_size, args.seat_radius
    if min(xmax - xmin, ymax - ymin, zmax - zmin) <= 2 * t:
        raise InputError("the box is thinner than two walls")
    zwalls = [(zmin, zmin + t), (zmax - t, zmax)]
    for zi in args.inner_walls:
        if not (zmin + t + TOL < zi - t / 2 and zi + t / 2 < zmax - t - TOL):
            raise InputError(f"internal wall at z = {zi} overlaps the front or back wall")
        zwalls.append((zi - t / 2, zi + t / 2))
    zwalls.sort()
    xwalls = [(xmin, xmin + t), (xmax - t, xmax)]
    ywalls = [(ymin, ymin + t), (ymax - t, ymax)]
    if f > 0:
        for a, b, name in ((xmin, xmax, "x"), (zmin, zmax, "z")):
            if 2 * f >= b - a:
                raise InputError(f"the feet ({f} m) do not fit along {name}")
    feet_x = [xmin + f, xmax - f] if f > 0 else []
    feet_z = [zmin + f, zmax - f] if f > 0 else []
    seat_x = [s[1] + d * r for d in (0.0, -1, 1, -0.5, 0.5) for s in seats]
    seat_y = [s[2] + d * r for d in (0.0, -1, 1, -0.5, 0.5) for s in seats]
    gx = axis_lines(xmin, xmax, xwalls, feet_x, seat_x, h, args.layers)
    gy = axis_lines(ymin, ymax, ywalls, [], seat_y, h, args.layers)
    gz = axis_lines(zmin, zmax, zwalls, feet_z, [], h, args.layers)

    cx, cy, cz = 0.5 * (gx[1:] + gx[:-1]), 0.5 * (gy[1:] + gy[:-1]), 0.5 * (gz[1:] + gz[:-1])
    inx = np.zeros(len(cx), bool)
    for a, b in xwalls:
        inx |= (cx > a) & (cx < b)
    iny = np.zeros(len(cy), bool)
    for a, b in ywalls:
        iny |= (cy > a) & (cy < b)
    inz = np.zeros(len(cz), bool)
    for a, b in zwalls:
        inz |= (cz > a) & (cz < b)
    I, J, K = np.meshgrid(np.arange(len(cx)), np.arange(len(cy)), np.arange(len(cz)),
                          indexing="ij")
    keep = inx[I] | iny[J] | inz[K]
    ci, cj, ck = I[keep], J[keep], K[keep]          # lexicographic (i, j, k): deterministic
    corner = NAT.astype(int).clip(0, 1)             # (8, 3) offsets in gmsh order
    gi = ci[:, None] + corner[None, :, 0]
    gj = cj[:, None] + corner[None, :, 1]
    gk = ck[:, None] + corner[None, :, 2]
    nyz = len(gy) * len(gz)
    gid = (gi * nyz + gj * len(gz) + gk)
    used, cells = np.unique(gid, return_inverse=True)
    cells = cells.reshape(gid.shape)
    ni, rem = np.divmod(used, nyz)
    nj, nk = np.divmod(rem, len(gz))
    nodes = np.column_stack([gx[ni], gy[nj], gz[nk]])
    return dict(nodes=nodes, cells=cells, gx=gx, gy=gy, gz=gz, zwalls=zwalls,
                cell_size=np.column_stack([gx[ci + 1] - gx[ci], gy[cj + 1] - gy[cj],
                                           gz[ck + 1] - gz[ck]]))


def find_feet(args, nodes):
    xmin, xmax, ymin, ymax, zmin, zmax = args.box
    f = args.foot_size
    if f <= 0:
        return np.zeros(0, int)
    x, y, z = nodes.T
    inx = (x <= xmin + f + TOL) | (x >= xmax - f - TOL)
    inz = (z <= zmin + f + TOL) | (z >= zmax - f - TOL)
    return np.flatnonzero((np.abs(y - ymin) < TOL) & inx & inz)


def find_seat_nodes(args, seats, mesh, clamped):
    xmin, xmax, ymin, ymax, zmin, zmax = args.box
    nodes = mesh["nodes"]
    r = args.seat_radius
    owner = -np.ones(len(nodes), int)
    owner[clamped] = -2
    tied = []
    for s, (name, xs, ys, zs) in enumerate(seats):
        wall = [w for w in mesh["zwalls"] if w[0] - TOL <= zs <= w[1] + TOL]
        if not wall:
            planes = ", ".join(f"[{a:g}, {b:g}]" for a, b in mesh["zwalls"])
            raise InputError(f"seat '{name}' at z = {zs:g} m is not on a wall plane: seats must "
                             f"lie on a transverse wall (front, back or internal wall; their z "
                             f"ranges are {planes} m)")
        if not (xmin + TOL < xs < xmax - TOL and ymin + TOL < ys < ymax - TOL):
            raise InputError(f"seat '{name}' at (x, y) = ({xs:g}, {ys:g}) m lies outside the "
                             f"box's cross-section x in [{xmin:g}, {xmax:g}], "
                             f"y in [{ymin:g}, {ymax:g}]")
        w0, w1 = wall[0]
        d = np.hypot(nodes[:, 0] - xs, nodes[:, 1] - ys)
        sel = np.flatnonzero((nodes[:, 2] >= w0 - TOL) & (nodes[:, 2] <= w1 + TOL) &
                             (d <= r * (1 + 1e-9)))
        if len(sel) < 4:
            raise InputError(f"seat '{name}': only {len(sel)} wall nodes within "
                             f"{r:g} m of the seat axis (the mesh is too coarse or the seat "
                             f"radius too small)")
        if np.any(owner[sel] == -2):
            raise InputError(f"seat '{name}' touches a clamped foot patch")
        if np.any(owner[sel] >= 0):
            other = seats[int(owner[sel][owner[sel] >= 0][0])][0]
            raise InputError(f"seats '{name}' and '{other}' overlap (a wall node lies within "
                             f"{r:g} m of both)")
        owner[sel] = s
        tied.append(sel)
    return tied


# --------------------------------------------------------------------------------------------
# Assembly, RBE2 ties, DOF sets
# --------------------------------------------------------------------------------------------
def assemble(mesh, E, nu, rho):
    cells, nodes = mesh["cells"], mesh["nodes"]
    key = np.round(mesh["cell_size"] / TOL).astype(np.int64)
    ukey, inv = np.unique(key, axis=0, return_inverse=True)
    inv = inv.ravel()
    usize = ukey * TOL
    X = NAT.clip(0, 1)[None, :, :] * usize[:, None, :]  # boxes of the distinct sizes
    Ke, Me = hex_matrices(X, E, nu, rho)
    dofs = (3 * cells[:, :, None] + np.arange(3)[None, None, :]).reshape(len(cells), 24)
    rows = np.repeat(dofs, 24, axis=1).ravel()
    cols = np.tile(dofs, (1, 24)).ravel()
    n = 3 * len(nodes)
    K = sp.csr_matrix((Ke[inv].ravel(), (rows, cols)), shape=(n, n))
    M = sp.csr_matrix((Me[inv].ravel(), (rows, cols)), shape=(n, n))
    return K, M, len(ukey)


def tie_transform(nodes, seats, tied):
    """T (3 nnodes x nq) with nodal u = T q; q = [seat s: x y z rx ry (5 s + 0..4)] +
    [seat s: rz (5 ns + s)] + [3 DOFs of every untied node, in node order]."""
    ns = len(seats)
    slave = np.zeros(len(nodes), bool)
    for sel in tied:
        slave[sel] = True
    free_nodes = np.flatnonzero(~slave)
    nq = 6 * ns + 3 * len(free_nodes)
    rows, cols, vals = [], [], []
    base = 6 * ns
    for c in range(3):
        rows.append(3 * free_nodes + c)
        cols.append(base + 3 * np.arange(len(free_nodes)) + c)
        vals.append(np.ones(len(free_nodes)))
    for s, sel in enumerate(tied):
        d = nodes[sel] - np.array(seats[s][1:4])
        mt = [5 * s, 5 * s + 1, 5 * s + 2]                 # master translations
        mr = [5 * s + 3, 5 * s + 4, 5 * ns + s]            # master rotations rx, ry, rz
        one = np.ones(len(sel))
        for c in range(3):
            rows.append(3 * sel + c)
            cols.append(np.full(len(sel), mt[c]))
            vals.append(one)
        # theta x d = (ty dz - tz dy, tz dx - tx dz, tx dy - ty dx)
        for c, terms in enumerate((((1, 2), (2, 1)), ((2, 0), (0, 2)), ((0, 1), (1, 0)))):
            (a, da), (b, db) = terms
            rows += [3 * sel + c, 3 * sel + c]
            cols += [np.full(len(sel), mr[a]), np.full(len(sel), mr[b])]
            vals += [d[:, da], -d[:, db]]
    T = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(3 * len(nodes), nq))
    return T, free_nodes


def rigid_modes_q(nodes, seats, free_nodes):
    """The six rigid-body motions (translations x y z, rotations about x y z through the origin)
    in the q coordinates of tie_transform."""
    ns = len(seats)
    R = np.zeros((6 * ns + 3 * len(free_nodes), 6))
    pts = nodes[free_nodes]
    for k in range(6):
        if k < 3:
            tr, th = np.eye(3)[k], np.zeros(3)
        else:
            tr, th = np.zeros(3), np.eye(3)[k - 3]
        u = tr[None, :] + np.cross(th[None, :], pts)
        R[6 * ns:, k] = u.ravel()
        for s in range(ns):
            um = tr + np.cross(th, np.array(seats[s][1:4]))
            R[5 * s:5 * s + 5, k] = np.concatenate([um, th[:2]])
            R[5 * ns + s, k] = th[2]
    return R


def full_model(args, seats):
    """Mesh, feet, seat ties, assembled and tied matrices, and the full (clamped) model Kf, Mf
    whose DOFs are: the 5 ns interface DOFs (seat by seat x y z rx ry), the seats' rz, then the
    untied, unclamped nodes' x y z in node order."""
    mesh = build_mesh(args, seats)
    nodes = mesh["nodes"]
    feet = find_feet(args, nodes)
    clamped = np.zeros(0, int) if args.no_feet else feet
    tied = find_seat_nodes(args, seats, mesh, clamped)
    K, M, nshapes = assemble(mesh, args.youngs_modulus, args.poisson_ratio, args.density)
    T, free_nodes = tie_transform(nodes, seats, tied)
    Kq = (T.T @ K @ T).tocsr()
    Mq = (T.T @ M @ T).tocsr()
    Kq = 0.5 * (Kq + Kq.T)
    Mq = 0.5 * (Mq + Mq.T)
    clamped_set = np.zeros(len(nodes), bool)
    clamped_set[clamped] = True
    node_q = 6 * len(seats) + 3 * np.arange(len(free_nodes))
    keep_q = np.ones(Kq.shape[0], bool)
    for c in range(3):
        keep_q[node_q[clamped_set[free_nodes]] + c] = False
    act = np.flatnonzero(keep_q)
    return dict(mesh=mesh, nodes=nodes, cells=mesh["cells"], feet=feet, clamped=clamped,
                tied=tied, K=K, M=M, nshapes=nshapes, T=T, free_nodes=free_nodes, Kq=Kq, Mq=Mq,
                act=act, Kf=Kq[act][:, act].tocsc(), Mf=Mq[act][:, act].tocsc())


def factor(A):
    return spla.splu(sp.csc_matrix(A), permc_spec="MMD_AT_PLUS_A",
                     options=dict(SymmetricMode=True))


def lowest_modes(K, M, k, lu, sigma, seed):
    """k lowest eigenpairs of (K, M) by shift-invert Lanczos about sigma (lu factors
    K - sigma M); eigenvectors mass-normalised, sign fixed (largest entry positive)."""
    n = K.shape[0]
    op = spla.LinearOperator((n, n), matvec=lu.solve, dtype=float)
    v0 = np.random.default_rng(seed).standard_normal(n)
    lam, V = spla.eigsh(K, k=k, M=M, sigma=sigma, which="LM", OPinv=op, v0=v0,
                        ncv=min(n, max(2 * k + 1, k + 20)))
    order = np.argsort(lam)
    lam, V = lam[order], V[:, order]
    V /= np.sqrt(np.einsum("ij,ij->j", V, M @ V))[None, :]
    idx = np.argmax(np.abs(V), axis=0)
    V *= np.sign(V[idx, np.arange(V.shape[1])])[None, :]
    return lam, V


def seat_loads(ns):
    """Deterministic test loads on the interface DOFs: forces up to 100 kN, moments up to
    10 kN m (x y z rx ry per seat)."""
    rng = np.random.default_rng(3)
    return rng.uniform(-1, 1, 5 * ns) * np.tile([1e5, 1e5, 1e5, 1e4, 1e4], ns)


def to_hz(lam):
    return np.sqrt(np.clip(lam, 0, None)) / (2 * math.pi)


# --------------------------------------------------------------------------------------------
# Verification
# --------------------------------------------------------------------------------------------
def patch_tests(E, nu, out):
    """Constant strain from a linear displacement field: one cube, one distorted hexahedron,
    and an 8-element patch with a displaced interior node (interior solved)."""
    rng = np.random.default_rng(7)
    A = rng.uniform(-1e-3, 1e-3, (3, 3))
    b = rng.uniform(-1e-3, 1e-3, 3)
    eps = np.array([A[0, 0], A[1, 1], A[2, 2], A[0, 1] + A[1, 0], A[1, 2] + A[2, 1],
                    A[2, 0] + A[0, 2]])
    sig = elasticity(E, nu) @ eps
    res = {}
    cube = NAT.clip(0, 1) * np.array([0.07, 0.06, 0.05])
    distorted = cube + np.array([[0, 0, 0], [0.012, -0.004, 0.003], [0.01, 0.011, -0.006],
                                 [-0.008, 0.007, 0.004], [0.005, 0.006, 0.009],
                                 [-0.006, 0.004, 0.012], [0.013, -0.005, 0.007],
                                 [0.004, 0.009, -0.003]])
    for name, X in (("cube", cube), ("distorted", distorted)):
        u = (X @ A.T + b).ravel()
        s = hex_gauss_stress(X, E, nu, u)
        res[name] = np.abs(s - sig).max() / np.abs(sig).max()
    # 2 x 2 x 2 patch in a 0.1 m cube, the interior node and a face node moved: distorted
    # elements with warped faces; the boundary follows the linear field, the interior is solved
    g = np.linspace(0, 0.1, 3)
    P = np.array([[x, y, z] for x in g for y in g for z in g])
    centre = 13
    P[centre] += [0.012, -0.009, 0.007]
    P[4] += [0.0, 0.004, -0.003]
    idx = lambda i, j, k: 9 * i + 3 * j + k  # noqa: E731
    cells = []
    for i in range(2):
        for j in range(2):
            for k in range(2):
                cells.append([idx(i + a, j + b_, k + c) for a, b_, c in NAT.clip(0, 1).astype(int)])
    cells = np.array(cells)
    Ke, _ = hex_matrices(P[cells], E, nu, 1.0)
    n = 3 * len(P)
    Kg = np.zeros((n, n))
    for e, c in enumerate(cells):
        d = (3 * c[:, None] + np.arange(3)).ravel()
        Kg[np.ix_(d, d)] += Ke[e]
    u_exact = (P @ A.T + b).ravel()
    inner = np.arange(3 * centre, 3 * centre + 3)
    outer = np.setdiff1d(np.arange(n), inner)
    u = u_exact.copy()
    u[inner] = np.linalg.solve(Kg[np.ix_(inner, inner)], -Kg[np.ix_(inner, outer)] @ u[outer])
    worst = np.abs(u[inner] - u_exact[inner]).max() / np.abs(u_exact).max()
    for e, c in enumerate(cells):
        s = hex_gauss_stress(P[c], E, nu, u[(3 * c[:, None] + np.arange(3)).ravel()])
        worst = max(worst, np.abs(s - sig).max() / np.abs(sig).max())
    res["patch"] = worst
    out(f"  patch test (linear field -> constant stress, max relative stress error): "
        f"cube {res['cube']:.2e}, distorted {res['distorted']:.2e}, 8-element distorted patch "
        f"{res['patch']:.2e}")
    ok = all(v < 1e-10 for v in res.values())
    if not ok:
        out("  PATCH TEST FAILED")
    return res, ok


def cantilever(E, nu, t, h, layers, incompatible=True, L=1.0, b=0.1, P=1000.0):
    """Tip deflection of a cantilever strip (length L along x, thickness t along y, width b
    along z, one element across the width) clamped at x = 0, shear load P at x = L."""
    nx = max(1, int(math.ceil(L / h - 1e-9)))
    gx, gy, gz = np.linspace(0, L, nx + 1), np.linspace(0, t, layers + 1), np.linspace(0, b, 2)
    nid = lambda i, j, k: (i * len(gy) + j) * len(gz) + k  # noqa: E731
    nodes = np.array([[x, y, z] for x in gx for y in gy for z in gz])
    cells = np.array([[nid(i + a, j + c, k + d) for a, c, d in NAT.clip(0, 1).astype(int)]
                      for i in range(nx) for j in range(layers) for k in range(1)])
    Ke, _ = hex_matrices(nodes[cells], E, nu, 1.0, incompatible)
    n = 3 * len(nodes)
    dofs = (3 * cells[:, :, None] + np.arange(3)).reshape(len(cells), 24)
    Kg = sp.csr_matrix((Ke.ravel(), (np.repeat(dofs, 24, 1).ravel(),
                                     np.tile(dofs, (1, 24)).ravel())), shape=(n, n))
    f = np.zeros(n)
    tip = np.flatnonzero(np.abs(nodes[:, 0] - L) < TOL)
    wy = np.full(len(gy), 1.0 / layers)
    wy[[0, -1]] *= 0.5                                    # consistent loads of a uniform traction
    for nd in tip:
        j = int(round(nodes[nd, 1] / t * layers))
        f[3 * nd + 1] = P * wy[j] * 0.5
    fixed = np.flatnonzero(nodes[:, 0] < TOL)
    free = np.setdiff1d(np.arange(n), (3 * fixed[:, None] + np.arange(3)).ravel())
    u = np.zeros(n)
    u[free] = spla.spsolve(sp.csc_matrix(Kg[free][:, free]), f[free])
    return u[3 * tip + 1].mean(), P * L ** 3 / (3 * E * b * t ** 3 / 12)


def bending_checks(E, nu, t, h, out):
    out(f"  cantilever strip L = 1 m, thickness {t:g} m, width 0.1 m, elements {h:g} m long, "
        f"tip load: tip deflection / (P L^3 / 3EI)")
    res = {}
    for layers in (1, 2):
        w, w0 = cantilever(E, nu, t, h, layers)
        wl, _ = cantilever(E, nu, t, h, layers, incompatible=False)
        w_nu0, _ = cantilever(E, 0.0, t, h, layers)
        res[layers] = (w / w0, wl / w0, w_nu0 / w0)
        out(f"    {layers} element(s) through the thickness: incompatible modes {w / w0:.5f} "
            f"(error {100 * (w / w0 - 1):+.2f} %; with nu = 0 {w_nu0 / w0:.5f}); plain "
            f"trilinear hexahedron {wl / w0:.4f} (locking)")
    ok = all(abs(v[0] - 1) < 0.02 for v in res.values())
    if not ok:
        out("  BENDING CHECK FAILED (error over 2 %)")
    return res, ok


# --------------------------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------------------------
def write_mtx(path, A, comments):
    A = np.asarray(A)
    r, c = np.nonzero(A)
    with open(path, "w") as fh:
        fh.write("%%MatrixMarket matrix coordinate real general\n")
        for line in comments:
            fh.write(f"% {line}\n")
        fh.write(f"{A.shape[0]} {A.shape[1]} {len(r)}\n")
        for i, j in zip(r, c):
            fh.write(f"{i + 1} {j + 1} {A[i, j]:.17g}\n")


def write_csv(path, f):
    with open(path, "w") as fh:
        fh.write("mode,frequency_hz\n")
        for i, v in enumerate(f):
            fh.write(f"{i + 1},{v:.12g}\n")


def load_seats(path):
    import yaml
    try:
        with open(path) as fh:
            data = yaml.safe_load(fh)
    except OSError as e:
        raise InputError(f"cannot read the seat file '{path}': {e.strerror}")
    except yaml.YAMLError as e:
        raise InputError(f"seat file '{path}' is not valid YAML/JSON: {e}")
    if isinstance(data, dict) and "seats" in data:
        data = data["seats"]
    seats = []
    try:
        if isinstance(data, dict):
            for name, xyz in data.items():
                if len(xyz) != 3:
                    raise ValueError(f"seat '{name}' needs [x, y, z]")
                seats.append((str(name),) + tuple(float(v) for v in xyz))
        elif isinstance(data, list):
            for k, item in enumerate(data):
                if not isinstance(item, dict) or set(item) != {"name", "x", "y", "z"}:
                    raise ValueError(f"item {k + 1} must have exactly the keys name, x, y, z")
                seats.append((str(item["name"]), float(item["x"]), float(item["y"]),
                              float(item["z"])))
        else:
            raise ValueError("expected a list of {name, x, y, z} or a mapping name: [x, y, z]")
    except (TypeError, ValueError) as e:
        raise InputError(f"seat file '{path}': {e}")
    return seats


def check_seat_names(seats):
    if not seats:
        raise InputError("no bearing seats")
    names = [s[0] for s in seats]
    for n in names:
        if not n or any(ch.isspace() for ch in n):
            raise InputError(f"seat name '{n}' is empty or contains white space")
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"duplicate seat name(s): {', '.join(dup)}")


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="FE model (incompatible-mode hexahedra) and Craig-Bampton reduction of a "
                    "box gearbox housing, written as a HyGear superelement (doc/housing.md).",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("-o", "--output", default="meshes/housing/wtg-1.5mw",
                   help="output folder (created if missing)")
    p.add_argument("--modes", type=int, default=24,
                   help="number of fixed-interface normal modes kept")
    p.add_argument("--element-size", type=float, default=0.07,
                   help="target in-plane element size [m]")
    p.add_argument("--layers", type=int, default=1, choices=(1, 2),
                   help="elements through the wall thickness")
    p.add_argument("--thickness", type=float, default=0.05, help="wall thickness [m]")
    p.add_argument("--box", type=float, nargs=6, default=list(DEFAULT_BOX),
                   metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"),
                   help="outer extents of the box [m]")
    p.add_argument("--inner-walls", type=float, nargs="*", default=[0.80], metavar="Z",
                   help="mid-plane z of the internal transverse walls [m]")
    p.add_argument("--seats", metavar="FILE",
                   help="bearing seats, YAML or JSON: a list of {name, x, y, z} or a mapping "
                        "name: [x, y, z] [m]; without it, the WTG 1.5 MW seats (printed at start)")
    p.add_argument("--seat-radius", type=float, default=0.12,
                   help="radius of a seat's rigid tie around its axis [m]")
    p.add_argument("--foot-size", type=float, default=0.2,
                   help="side of the square clamped foot patches at the bottom corners [m]")
    p.add_argument("--no-feet", action="store_true",
                   help="do not clamp the feet (free-free housing; the reduced stiffness then has "
                        "six zero eigenvalues, which the script checks)")
    p.add_argument("--youngs-modulus", type=float, default=2.06e11, help="[Pa]")
    p.add_argument("--poisson-ratio", type=float, default=0.3, help="[-]")
    p.add_argument("--density", type=float, default=7850.0, help="[kg/m^3]")
    p.add_argument("--frequencies", type=int, default=20,
                   help="number of frequencies written to frequencies.csv and "
                        "full_frequencies.csv")
    a = p.parse_args(argv)
    if a.modes < 0:
        p.error("--modes must be >= 0")
    for name in ("element_size", "thickness", "seat_radius", "youngs_modulus", "density"):
        if getattr(a, name) <= 0:
            p.error(f"--{name.replace('_', '-')} must be positive")
    if not 0 <= a.poisson_ratio < 0.5:
        p.error("--poisson-ratio must be in [0, 0.5)")
    if a.foot_size < 0:
        p.error("--foot-size must be >= 0")
    if a.frequencies < 1:
        p.error("--frequencies must be >= 1")
    b = a.box
    if not (b[0] < b[1] and b[2] < b[3] and b[4] < b[5]):
        p.error("--box needs XMIN < XMAX, YMIN < YMAX, ZMIN < ZMAX")
    return a


def main(argv=None):
    t_start = time.time()
    args = parse_args(argv)
    def out(msg=""):
        print(msg, flush=True)

    seats = load_seats(args.seats) if args.seats else list(DEFAULT_SEATS)
    check_seat_names(seats)
    E, nu, rho = args.youngs_modulus, args.poisson_ratio, args.density
    out(f"{GENERATOR}: box x [{args.box[0]:g}, {args.box[1]:g}], y [{args.box[2]:g}, "
        f"{args.box[3]:g}], z [{args.box[4]:g}, {args.box[5]:g}] m, walls {args.thickness:g} m, "
        f"internal wall(s) at z = {', '.join(f'{z:g}' for z in args.inner_walls) or 'none'} m")
    out(f"  steel E = {E:g} Pa, nu = {nu:g}, rho = {rho:g} kg/m^3; element size "
        f"{args.element_size:g} m, {args.layers} element(s) through the thickness")
    out(f"  bearing seats (name, x, y, z [m]; rigid tie radius {args.seat_radius:g} m; "
        f"interface DOFs x y z rx ry):")
    for name, x, y, z in seats:
        out(f"    {name:18s} {x:8.4f} {y:8.4f} {z:8.4f}")

    # ---- element verification
    out("verification:")
    patch, ok1 = patch_tests(E, nu, out)
    bend, ok2 = bending_checks(E, nu, args.thickness, args.element_size, out)

    # ---- mesh
    fm = full_model(args, seats)
    mesh, nodes, cells, feet, tied = fm["mesh"], fm["nodes"], fm["cells"], fm["feet"], fm["tied"]
    Kq, Kf, Mf, free_nodes = fm["Kq"], fm["Kf"], fm["Mf"], fm["free_nodes"]
    mass = fm["M"].sum() / 3.0
    vol = mesh["cell_size"].prod(axis=1).sum()
    out(f"mesh: {len(nodes)} nodes, {len(cells)} hexahedra ({fm['nshapes']} distinct sizes; "
        f"grid {len(mesh['gx'])} x {len(mesh['gy'])} x {len(mesh['gz'])} lines), volume "
        f"{vol:.6g} m^3, mass {mass:.6g} kg")
    out(f"  feet: {len(feet)} nodes on y = {args.box[2]:g} in 4 patches "
        f"{args.foot_size:g} x {args.foot_size:g} m" + (" (NOT clamped: --no-feet)"
                                                       if args.no_feet else " clamped"))
    out("  seats: tied wall nodes " + ", ".join(f"{s[0]} {len(t)}" for s, t in zip(seats, tied)))
    ns = len(seats)
    nb = 5 * ns
    # rigid-body check of the tied, unclamped stiffness
    R = rigid_modes_q(nodes, seats, free_nodes)
    knorm = spla.norm(Kq, 1)
    rb_res = np.abs(Kq @ R).max(axis=0) / (knorm * np.abs(R).max(axis=0))
    out(f"  rigid-body check of the tied, unclamped stiffness: max |K r| / (|K| |r|) = "
        f"{rb_res.max():.2e} over the 6 rigid motions")
    ok3 = rb_res.max() < 1e-10
    n = Kf.shape[0]
    B = np.arange(nb)                                   # act starts with the 5 ns interface DOFs
    Iset = np.arange(nb, n)
    out(f"DOFs: {3 * len(nodes)} nodal, {Kq.shape[0]} after the seat ties, {n} "
        + ("unclamped" if args.no_feet else "after clamping the feet")
        + f" (full model); interface {nb}, interior {len(Iset)}, reduced {nb + args.modes}")

    # ---- full model
    t0 = time.time()
    nf = args.frequencies
    sigma_full = -(2 * math.pi) ** 2 if args.no_feet else 0.0
    lu_full = factor(Kf - sigma_full * Mf)
    lam_full, _ = lowest_modes(Kf, Mf, min(nf, n - 2), lu_full, sigma_full, seed=1)
    f_full = to_hz(lam_full)
    out(f"  full model: {nf} modes in {time.time() - t0:.1f} s")

    # ---- Craig-Bampton
    t0 = time.time()
    KII, MII = Kf[Iset][:, Iset].tocsc(), Mf[Iset][:, Iset].tocsc()
    KIB = Kf[Iset][:, B].toarray()
    try:
        lu_I = factor(KII)
    except RuntimeError as e:
        raise InputError(f"K_II is singular ({e}): the interface does not hold the housing")
    Psi = -lu_I.solve(KIB)
    if args.modes > 0:
        lam_I, Phi = lowest_modes(KII, MII, args.modes, lu_I, 0.0, seed=2)
    else:
        lam_I, Phi = np.zeros(0), np.zeros((len(Iset), 0))
    out(f"  Craig-Bampton: {nb} constraint modes, {args.modes} fixed-interface modes "
        f"({to_hz(lam_I[:1])[0] if args.modes else 0:.2f} to "
        f"{to_hz(lam_I[-1:])[0] if args.modes else 0:.2f} Hz) in {time.time() - t0:.1f} s")
    nr = nb + args.modes
    Tcb = np.zeros((n, nr))
    Tcb[B, np.arange(nb)] = 1.0
    Tcb[nb:, :nb] = Psi
    Tcb[nb:, nb:] = Phi
    Kr = Tcb.T @ (Kf @ Tcb)
    Mr = Tcb.T @ (Mf @ Tcb)
    Kr, Mr = 0.5 * (Kr + Kr.T), 0.5 * (Mr + Mr.T)
    # the exact structure: K_bq = 0, K_qq = diag(omega^2), M_qq = I; record the round-off
    scale_k = np.abs(Kr).max()
    dev_kbq = np.abs(Kr[:nb, nb:]).max() / scale_k if args.modes else 0.0
    dev_kqq = (np.abs(Kr[nb:, nb:] - np.diag(lam_I)).max() / max(lam_I.max(), 1)
               if args.modes else 0.0)
    dev_mqq = np.abs(Mr[nb:, nb:] - np.eye(args.modes)).max() if args.modes else 0.0
    Kr[:nb, nb:] = 0.0
    Kr[nb:, :nb] = 0.0
    Kr[nb:, nb:] = np.diag(lam_I)
    Mr[nb:, nb:] = np.eye(args.modes)
    out(f"  reduced structure round-off (set exact): |K_bq|/|K| {dev_kbq:.1e}, "
        f"|K_qq - diag(w^2)|/w_max^2 {dev_kqq:.1e}, |M_qq - I| {dev_mqq:.1e}")

    lam_r = scipy.linalg.eigh(Kr, Mr, eigvals_only=True)
    f_red = to_hz(lam_r[:nf])
    out("  frequencies [Hz]: mode, full, reduced, relative difference")
    rel = []
    for i in range(min(nf, len(f_red), len(f_full))):
        d = (f_red[i] - f_full[i]) / f_full[i] if f_full[i] > 1e-3 else float("nan")
        rel.append(d)
        out(f"    {i + 1:2d} {f_full[i]:10.3f} {f_red[i]:10.3f} "
            + ("   (rigid)" if math.isnan(d) else f"{d:+.2e}"))

    # static exactness: seat loads, full vs reduced
    fb = seat_loads(ns)
    stat = None
    if not args.no_feet:
        fl = np.zeros(n)
        fl[:nb] = fb
        u_full = lu_full.solve(fl)[:nb]
        u_red = np.linalg.solve(Kr, np.concatenate([fb, np.zeros(args.modes)]))[:nb]
        stat = np.abs(u_red - u_full).max() / np.abs(u_full).max()
        out(f"  static check (random seat loads): reduced vs full interface displacement, max "
            f"relative difference {stat:.1e}")
    # rigid-body check of the reduced model
    kb = Kr[:nb, :nb]
    ev = np.sort(np.abs(np.linalg.eigvalsh(kb)))
    rb_red = ev[:6].max() / ev[-1]
    if args.no_feet:
        out(f"  reduced rigid-body check (--no-feet): the 6 smallest |eigenvalues| of K_r / "
            f"largest: {', '.join(f'{v / ev[-1]:.1e}' for v in ev[:6])}; "
            f"7th: {ev[6] / ev[-1]:.1e}")
        ok3 = ok3 and rb_red < 1e-9 and ev[6] / ev[-1] > 1e-7
    else:
        out(f"  reduced stiffness (feet clamped): smallest eigenvalue / largest "
            f"{ev[0] / ev[-1]:.1e} (positive definite)")

    # ---- write
    os.makedirs(args.output, exist_ok=True)
    cmd = "/usr/bin/python3 meshes/make_housing.py " + shlex.join(sys.argv[1:] if argv is None
                                                                    else argv)
    common = [f"generated by {GENERATOR}: Craig-Bampton superelement of a box gearbox housing",
              f"{nr} DOFs: rows/cols 1..{nb} interface DOFs (interface.txt), "
              f"{nb + 1}..{nr} mass-normalised fixed-interface modal coordinates"]
    write_mtx(os.path.join(args.output, "stiffness.mtx"), Kr, common + [
        "units: translation-translation N/m, translation-rotation N/rad (= N m/m), "
        "rotation-rotation N m/rad; translations in m, rotations in rad",
        "modal block: diag(omega^2) [1/s^2], zero coupling to the interface DOFs"])
    write_mtx(os.path.join(args.output, "mass.mtx"), Mr, common + [
        "units: translation-translation kg, translation-rotation kg m, rotation-rotation "
        "kg m^2; translations in m, rotations in rad",
        "modal coordinates are mass-normalised: their block is the identity; interface-modal "
        "coupling in kg^0.5 (translations) and kg^0.5 m (rotations)"])
    with open(os.path.join(args.output, "interface.txt"), "w") as fh:
        fh.write(f"# interface DOFs of the housing superelement, generated by {GENERATOR}\n")
        fh.write("# format: <1-based row of stiffness.mtx/mass.mtx> <bearing name> <direction>, "
                 "direction one of x y z rx ry rz\n")
        fh.write("# rows not listed are internal coordinates of the superelement; directions "
                 "are the gearbox frame's axes\n")
        for s, seat in enumerate(seats):
            for c, dname in enumerate(INTERFACE_DIRS):
                fh.write(f"{5 * s + c + 1} {seat[0]} {dname}\n")
    write_csv(os.path.join(args.output, "frequencies.csv"), f_red)
    write_csv(os.path.join(args.output, "full_frequencies.csv"), f_full)
    elapsed = time.time() - t_start
    out(f"wrote {args.output}/ (stiffness.mtx, mass.mtx, interface.txt, frequencies.csv, "
        f"full_frequencies.csv, README.md) in {elapsed:.0f} s total")
    ok = ok1 and ok2 and ok3 and (stat is None or stat < 1e-8)
    write_readme(args, seats, cmd, nodes, cells, feet, tied, n, nb, nr, Kq.shape[0],
                 f_full, f_red, rel, patch, bend, rb_res.max(), stat, ev, mass, elapsed,
                 (dev_kbq, dev_kqq, dev_mqq))
    if not ok:
        out("VERIFICATION FAILED")
        return 2
    return 0


def write_readme(args, seats, cmd, nodes, cells, feet, tied, n, nb, nr, nq, f_full, f_red, rel,
                 patch, bend, rb, stat, ev, mass, elapsed, dev):
    L = []
    L.append("# Housing superelement: box gearbox housing, Craig–Bampton reduced\n")
    L.append(f"Generated by `meshes/make_housing.py` (theory, formats and verification: "
             f"`doc/housing.md`) with\n\n    OMP_NUM_THREADS=1 {cmd}\n")
    L.append(f"(numpy {np.__version__}, scipy {scipy.__version__}; about half a minute on one "
             f"core).\n")
    L.append("## Model\n")
    b = args.box
    L.append(f"- Hollow steel box x ∈ [{b[0]:g}, {b[1]:g}], y ∈ [{b[2]:g}, {b[3]:g}], "
             f"z ∈ [{b[4]:g}, {b[5]:g}] m, walls {args.thickness:g} m, internal transverse "
             f"wall(s) centred at z = {', '.join(f'{z:g}' for z in args.inner_walls)} m; "
             f"E = {args.youngs_modulus:g} Pa, ν = {args.poisson_ratio:g}, "
             f"ρ = {args.density:g} kg/m³; mass {mass:.1f} kg.")
    L.append(f"- {len(cells)} incompatible-mode hexahedra, {len(nodes)} nodes "
             f"(in-plane element size ≤ {args.element_size:g} m, {args.layers} through the "
             f"thickness).")
    L.append(f"- Feet: {len(feet)} nodes of the bottom face y = {b[2]:g} m in four "
             f"{args.foot_size:g} × {args.foot_size:g} m corner patches, "
             + ("**not clamped** (`--no-feet`)." if args.no_feet else "all DOFs clamped."))
    L.append(f"- Seats (rigid ties to the wall nodes within {args.seat_radius:g} m of the axis; "
             f"interface DOFs x y z rx ry, rz interior):\n")
    L.append("| seat | x [m] | y [m] | z [m] | tied nodes | interface rows |")
    L.append("|---|---|---|---|---|---|")
    for s, (name, x, y, z) in enumerate(seats):
        L.append(f"| {name} | {x:g} | {y:g} | {z:g} | {len(tied[s])} | {5 * s + 1}–{5 * s + 5} |")
    L.append("")
    L.append("## Sizes\n")
    L.append(f"- Full model: {3 * len(nodes)} nodal DOFs, {nq} after the seat ties, **{n}** "
             f"after clamping.")
    L.append(f"- Superelement: **{nr}** DOFs = {nb} interface DOFs (rows 1–{nb}, "
             f"`interface.txt`) + {nr - nb} fixed-interface modal coordinates "
             f"(rows {nb + 1}–{nr}).")
    L.append("")
    L.append("## Files\n")
    L.append("- `stiffness.mtx`, `mass.mtx`: Matrix Market coordinate real general, every "
             "nonzero of the full symmetric matrix, 1-based, `%.17g`; SI units (m, rad, N, kg).")
    L.append("- `interface.txt`: `<row> <bearing> <direction>` per interface DOF.")
    L.append("- `frequencies.csv`: lowest natural frequencies of the reduced model (interface "
             "free); `full_frequencies.csv`: the same of the full model.\n")
    L.append("## Frequencies (interface free, feet " + ("free" if args.no_feet else "clamped")
             + ")\n")
    L.append("| mode | full model [Hz] | superelement [Hz] | relative difference |")
    L.append("|---|---|---|---|")
    for i in range(len(rel)):
        L.append(f"| {i + 1} | {f_full[i]:.3f} | {f_red[i]:.3f} | "
                 + ("rigid |" if math.isnan(rel[i]) else f"{rel[i]:+.1e} |"))
    L.append("")
    L.append("## Checks (printed by the script)\n")
    L.append(f"- Patch test, constant stress from a linear field, max relative error: cube "
             f"{patch['cube']:.1e}, distorted element {patch['distorted']:.1e}, distorted "
             f"8-element patch {patch['patch']:.1e}.")
    L.append(f"- Cantilever strip (thickness {args.thickness:g} m, elements "
             f"{args.element_size:g} m long), tip deflection / (PL³/3EI): "
             f"1 layer {bend[1][0]:.4f}, 2 layers {bend[2][0]:.4f} (plain trilinear hexahedra: "
             f"{bend[1][1]:.3f}, {bend[2][1]:.3f}; the residual is the clamped root's restraint "
             f"of the Poisson contraction: with ν = 0, {bend[1][2]:.4f} and {bend[2][2]:.4f}).")
    L.append(f"- Rigid motions of the tied, unclamped stiffness: max |K r|/(|K| |r|) = {rb:.1e}.")
    if stat is not None:
        L.append(f"- Static seat loads, superelement vs full model interface displacements: "
                 f"{stat:.1e} (Craig–Bampton is statically exact).")
    if args.no_feet:
        L.append(f"- Reduced stiffness, 6 smallest |eigenvalues| / largest: "
                 f"{ev[5] / ev[-1]:.1e} at most, 7th {ev[6] / ev[-1]:.1e}.")
    L.append(f"- Round-off in the theoretically exact blocks before they were set exactly: "
             f"|K_bq|/|K| {dev[0]:.1e}, |K_qq − diag ω²|/ω²_max {dev[1]:.1e}, "
             f"|M_qq − I| {dev[2]:.1e}.")
    with open(os.path.join(args.output, "README.md"), "w") as fh:
        fh.write("\n".join(L) + "\n")


if __name__ == "__main__":
    try:
        sys.exit(main())
    except InputError as e:
        print(f"make_housing.py: error: {e}", file=sys.stderr)
        sys.exit(1)
