#!/usr/bin/python3
"""Generate a toothed ring gear (internal involute teeth) as a gmsh MSH 4.1 ASCII mesh, 2-D plane
stress (quadrangles in the x-y plane) or 3-D (hexahedra, the 2-D mesh extruded over the face
width, z from -face_width / 2 to face_width / 2), with the physical groups HyGear's reader
expects (src/io/gmsh_reader.hpp):

  rim       the material (2-D: surface; 3-D: volume)
  flanks    the tooth flanks (2-D: curves; 3-D: surfaces)
  outer     the outer surface of the rim
  supports  arcs (3-D: strips) of the outer surface centred at the support angles

Geometry (SI units, ISO 21771 for an unshifted internal gear): pitch radius r = m z / 2, base
radius r_b = r cos(alpha), tip (inner) radius r - m, root (outer) radius r + 1.25 m, outer radius
r + 1.25 m + rim; the tooth space at radius rho is shaped like an external tooth, half-angle
pi / (2 z) + inv(alpha) - inv(alpha_rho), cos(alpha_rho) = r_b / rho (radial below r_b).

A plain annulus (no teeth; groups rim, inner, outer, supports) for verification:
  make_ring_mesh.py --annulus MEAN_RADIUS RADIAL_THICKNESS [options] -o ring.msh

usage: make_ring_mesh.py --teeth 99 --module 0.01 --rim 0.03 [--pressure-angle 20]
         [--face-width 0.2] [--supports 6 --support-width-deg 4] [--size 0.005] [--dim 2|3]
         [--layers 4] -o ring.msh
The meshes are subdivided once (all quadrangles / hexahedra): elements are about size / 2 and
there are 2 x layers of them over the face width.
Requires Debian's python3-gmsh (API 4.8; physical names via setPhysicalName).
"""
import argparse
import math
import sys

import gmsh


def involute(a):
    return math.tan(a) - a


def space_half_angle(rho, r, rb, alpha, z):
    """Half-angle of the tooth space (an external tooth's shape) at radius rho."""
    inv_rho = involute(math.acos(min(1.0, rb / rho))) if rho > rb else 0.0
    return math.pi / (2 * z) + involute(alpha) - inv_rho


def circle_arcs(g, centre, radius, intervals, size):
    """A circle as arcs (each under 180 degrees, as gmsh needs), split at 0, 120 and 240 degrees
    and at the ends of the support intervals [(start, end)] [rad]: (arcs, arcs in a support)."""
    two_pi = 2 * math.pi
    cuts = sorted({round(t % two_pi, 12) for iv in intervals for t in iv} |
                  {0.0, two_pi / 3, 2 * two_pi / 3})
    pts = [g.addPoint(radius * math.cos(t), radius * math.sin(t), 0, size) for t in cuts]
    arcs, supports = [], []
    for i, t in enumerate(cuts):
        end = cuts[i + 1] if i + 1 < len(cuts) else cuts[0] + two_pi
        arcs.append(g.addCircleArc(pts[i], centre, pts[(i + 1) % len(pts)]))
        mid = 0.5 * (t + end)
        if any(((mid - s0) % two_pi) < ((s1 - s0) % two_pi) for s0, s1 in intervals):
            supports.append(arcs[-1])
    return arcs, supports


def support_intervals(a):
    half = math.radians(a.support_width_deg) / 2
    return [(2 * math.pi * j / a.supports + math.radians(a.first_support_deg) - half,
             2 * math.pi * j / a.supports + math.radians(a.first_support_deg) + half)
            for j in range(max(a.supports, 0))]


def build(a):
    if a.annulus:
        return build_annulus(a)
    z, m, alpha = a.teeth, a.module, math.radians(a.pressure_angle)
    r = m * z / 2
    rb, ra, rf = r * math.cos(alpha), r - m, r + 1.25 * m
    ro = rf + a.rim
    if ra <= 0 or a.rim <= 0:
        sys.exit("make_ring_mesh: the teeth and the rim need positive radii")
    g = gmsh.model.geo
    centre = g.addPoint(0, 0, 0, a.size)
    n_flank = 6  # points per flank
    flanks, loop = [], []
    first_point = None
    prev_end = None
    for k in range(z):
        phi = 2 * math.pi * k / z  # centre of tooth space k
        # Flank points from the tip circle (inner) to the root circle (outer), both sides.
        radii = [ra + (rf - ra) * i / (n_flank - 1) for i in range(n_flank)]
        left = [g.addPoint(rho * math.cos(phi + space_half_angle(rho, r, rb, alpha, z)),
                           rho * math.sin(phi + space_half_angle(rho, r, rb, alpha, z)), 0,
                           a.size) for rho in radii]
        right = [g.addPoint(rho * math.cos(phi - space_half_angle(rho, r, rb, alpha, z)),
                            rho * math.sin(phi - space_half_angle(rho, r, rb, alpha, z)), 0,
                            a.size) for rho in radii]
        # Going counter-clockwise around the inner boundary: right flank outward, root arc of
        # the space, left flank inward, then the tip arc to the next space's right flank.
        if prev_end is not None:
            loop.append(g.addCircleArc(prev_end, centre, right[0]))
        else:
            first_point = right[0]
        f1 = g.addSpline(right)
        root = g.addCircleArc(right[-1], centre, left[-1])
        f2 = g.addSpline(list(reversed(left)))
        loop += [f1, root, f2]
        flanks += [f1, f2]
        prev_end = left[0]
    loop.append(g.addCircleArc(prev_end, centre, first_point))
    # Outer circle, split at the support arcs.
    outer, supports = circle_arcs(g, centre, ro, support_intervals(a), a.size)
    inner_loop = g.addCurveLoop(loop)
    outer_loop = g.addCurveLoop(outer)
    surface = g.addPlaneSurface([outer_loop, inner_loop])
    finish(a, surface, {"flanks": flanks, "outer": outer, "supports": supports},
           outer + loop)


def build_annulus(a):
    mean, thickness = a.annulus
    if not 0 < thickness < 2 * mean:
        sys.exit("make_ring_mesh: --annulus needs 0 < thickness < 2 * radius")
    g = gmsh.model.geo
    centre = g.addPoint(0, 0, 0, a.size)
    outer, supports = circle_arcs(g, centre, mean + thickness / 2, support_intervals(a), a.size)
    inner, _ = circle_arcs(g, centre, mean - thickness / 2, [], a.size)
    surface = g.addPlaneSurface([g.addCurveLoop(outer), g.addCurveLoop(inner)])
    finish(a, surface, {"inner": inner, "outer": outer, "supports": supports}, outer + inner)


def finish(a, surface, boundary_groups, boundary):
    """Mesh (quadrangles; 3-D: extruded hexahedra), name the groups, write MSH 4.1 ASCII.
    boundary: the surface's boundary curves in the order of its curve loops."""
    g = gmsh.model.geo
    g.synchronize()
    # Quadrangles only (2-D), hexahedra only (3-D): recombine, then subdivide (each quadrangle
    # into four, each hexahedron into eight, each prism a leftover triangle made into three
    # hexahedra), so the element size and the layer count are halved. (Debian's gmsh 4.8.4
    # crashes with the Frontal-Delaunay-for-quads algorithm 8 here; the full-quad blossom
    # recombination leaves badly shaped quadrangles.)
    gmsh.option.setNumber("Mesh.RecombineAll", 1)
    gmsh.option.setNumber("Mesh.SubdivisionAlgorithm", 2 if a.dim == 3 else 1)
    groups = {}
    if a.dim == 3:
        # Centred axially on the ring's mid-plane z = 0, where HyGear puts the pitch points.
        g.translate([(2, surface)], 0, 0, -a.face_width / 2)
        out = g.extrude([(2, surface)], 0, 0, a.face_width, numElements=[a.layers],
                        recombine=True)
        g.synchronize()
        laterals = [t for d, t in out if d == 2][1:]  # out[0] is the top surface
        # Each lateral surface by the bottom curve it was swept from (among its boundary).
        originals = {abs(c) for c in boundary}
        lateral_of = {}
        for t in laterals:
            for _, c in gmsh.model.getBoundary([(2, t)], combined=False, oriented=False):
                if abs(c) in originals:
                    lateral_of[abs(c)] = t
        groups["rim"] = (3, [t for d, t in out if d == 3])
        for name, curves in boundary_groups.items():
            groups[name] = (2, [lateral_of[abs(c)] for c in curves])
    else:
        groups["rim"] = (2, [surface])
        for name, curves in boundary_groups.items():
            groups[name] = (1, curves)
    for name, (dim, tags) in groups.items():
        if tags:
            tag = gmsh.model.addPhysicalGroup(dim, tags)
            gmsh.model.setPhysicalName(dim, tag, name)
    gmsh.model.mesh.generate(a.dim)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.option.setNumber("Mesh.Binary", 0)
    gmsh.option.setNumber("Mesh.SaveAll", 0)  # only the physical groups' elements
    gmsh.write(a.output)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--teeth", type=int)
    ap.add_argument("--module", type=float, help="[m]")
    ap.add_argument("--rim", type=float, help="rim below the tooth root [m]")
    ap.add_argument("--annulus", type=float, nargs=2, metavar=("RADIUS", "THICKNESS"),
                    help="a plain annulus instead of a toothed ring [m]")
    ap.add_argument("--pressure-angle", type=float, default=20.0, help="[deg]")
    ap.add_argument("--face-width", type=float, default=0.1, help="3-D extrusion [m]")
    ap.add_argument("--supports", type=int, default=0)
    ap.add_argument("--support-width-deg", type=float, default=4.0)
    ap.add_argument("--first-support-deg", type=float, default=0.0)
    ap.add_argument("--size", type=float, default=None, help="element size [m] (default m/2)")
    ap.add_argument("--dim", type=int, choices=[2, 3], default=2)
    ap.add_argument("--layers", type=int, default=4, help="3-D: elements over the face width")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    if not a.annulus and None in (a.teeth, a.module, a.rim):
        ap.error("--teeth, --module and --rim are required (or --annulus RADIUS THICKNESS)")
    if a.size is None:
        a.size = a.module / 2 if a.module else a.annulus[1] / 4
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    try:
        build(a)
    finally:
        gmsh.finalize()


if __name__ == "__main__":
    main()
