#!/bin/bash
# Regenerates the bundled plane-stress and 3-D ring meshes of the cases (meshes/*.msh) with
# meshes/make_ring_mesh.py and Debian's python3-gmsh. The rings' transverse section: transverse
# module m_n / cos(beta) and pressure angle atan(tan(alpha_n) / cos(beta)) (helix 7.5 deg), the
# rim 3 m_n below the root, 24 supports on the outer surface as in the cases' beam rims.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
gen() { /usr/bin/python3 "$here/make_ring_mesh.py" "$@"; }
# cases/wtg-1.5mw: 99 teeth, m_n 13.951 mm, rim 41.853 mm.
gen --teeth 99 --module 0.0140714 --pressure-angle 20.1587 --rim 0.041853 --supports 24 \
  --dim 2 --size 0.02 -o "$here/wtg-1.5mw-ring-2d.msh"
# The 3-D rims over the stage's face width, coarser (about 28 000 nodes, 84 000 DOFs): two
# hexahedra across the face, elements about 15 mm (wtg) and 11 mm (grc).
gen --teeth 99 --module 0.0140714 --pressure-angle 20.1587 --rim 0.041853 --supports 24 \
  --dim 3 --size 0.03 --face-width 0.31739 --layers 1 -o "$here/wtg-1.5mw-ring-3d.msh"
# cases/grc-750kw: 99 teeth, m_n 10 mm, rim 30 mm.
gen --teeth 99 --module 0.0100863 --pressure-angle 20.1587 --rim 0.030 --supports 24 \
  --dim 2 --size 0.015 -o "$here/grc-750kw-ring-2d.msh"
gen --teeth 99 --module 0.0100863 --pressure-angle 20.1587 --rim 0.030 --supports 24 \
  --dim 3 --size 0.0215 --face-width 0.2275 --layers 1 -o "$here/grc-750kw-ring-3d.msh"
