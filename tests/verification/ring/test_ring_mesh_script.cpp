// meshes/make_ring_mesh.py (Debian's python3-gmsh) generates 2-D and 3-D toothed rings that
// the gmsh reader accepts with the groups a flexible ring needs: all cells quadrangles
// (hexahedra), none inverted (the reader refuses those), the rim's area and volume those of the
// geometry, the flanks between tip and root, the supports on the outer radius at their angles,
// the 3-D mesh centred axially.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/ring_mesh_script.hpp"

using namespace hygear;

namespace {

SolidMesh generate(test::RingMeshScript& script, int dim) {
  io::GmshRequirements req;
  req.dimension = dim;
  req.groups = {{"rim", dim}, {"flanks", dim - 1}, {"outer", dim - 1}, {"supports", dim - 1}};
  return script.mesh(
      "--teeth 30 --module 0.01 --rim 0.02 --supports 4 --face-width 0.05 --layers 2 --dim " +
          std::to_string(dim),
      req);
}

// Area of a quadrangle in the x-y plane (shoelace).
double quad_area(const SolidMesh& m, const MeshCell& c) {
  double a = 0;
  for (int i = 0; i < 4; ++i) {
    const Vec3& p = m.nodes[static_cast<std::size_t>(c.nodes[static_cast<std::size_t>(i)])];
    const Vec3& q =
        m.nodes[static_cast<std::size_t>(c.nodes[static_cast<std::size_t>((i + 1) % 4)])];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

// Volume of a hexahedron (gmsh node order) as six tetrahedra around the diagonal 0-6.
double hex_volume(const SolidMesh& m, const MeshCell& c) {
  auto p = [&](int k) {
    return m.nodes[static_cast<std::size_t>(c.nodes[static_cast<std::size_t>(k)])];
  };
  static const int tets[6][2] = {{1, 2}, {2, 3}, {3, 7}, {7, 4}, {4, 5}, {5, 1}};
  double v = 0;
  for (const auto& t : tets)
    v += std::abs((p(t[0]) - p(0)).cross(p(t[1]) - p(0)).dot(p(6) - p(0))) / 6;
  return v;
}

// The groups lie where they should: every flank cell spans radii between tip and root (not an
// arc of the tip or root circle), every support node on the outer circle within 2 deg of one
// of the four supports (0, 90, 180, 270 deg).
void check_groups(const SolidMesh& m, double ra, double rf, double ro) {
  for (int c : m.group("flanks")->cells) {
    double lo = 1e9, hi = 0;
    for (int n : m.cells[static_cast<std::size_t>(c)].nodes) {
      const double r = m.nodes[static_cast<std::size_t>(n)].head<2>().norm();
      lo = std::min(lo, r), hi = std::max(hi, r);
    }
    CHECK(lo >= ra * (1 - 1e-9));
    CHECK(hi <= rf * (1 + 1e-9));
    CHECK(hi - lo > 1e-4);
  }
  for (int c : m.group("supports")->cells)
    for (int n : m.cells[static_cast<std::size_t>(c)].nodes) {
      const Vec3& p = m.nodes[static_cast<std::size_t>(n)];
      CHECK(p.head<2>().norm() == Approx(ro).epsilon(1e-6));
      const double deg = std::atan2(p.y(), p.x()) * 180 / kPi;
      CHECK(std::abs(std::remainder(deg, 90.0)) <= 2 + 1e-6);
    }
}

}  // namespace

TEST_CASE("the ring mesh script makes meshes the reader accepts", "[ring][gmsh]") {
  test::RingMeshScript script;
  const double r = 0.15, ra = r - 0.01, rf = r + 0.0125, ro = rf + 0.02;
  // Material: the rim annulus plus the teeth, about half of the tooth annulus.
  const double rim_area = kPi * (ro * ro - rf * rf), teeth_band = kPi * (rf * rf - ra * ra);
  const SolidMesh plane = generate(script, 2);
  double area = 0;
  for (int c : plane.group("rim")->cells) {
    REQUIRE(plane.cells[static_cast<std::size_t>(c)].type == CellType::Quad4);
    area += quad_area(plane, plane.cells[static_cast<std::size_t>(c)]);
  }
  CHECK(area > rim_area + 0.35 * teeth_band);
  CHECK(area < rim_area + 0.65 * teeth_band);
  check_groups(plane, ra, rf, ro);
  CHECK(plane.group("flanks")->cells.size() >= 60);  // two flanks per tooth at least

  const SolidMesh solid = generate(script, 3);
  double volume = 0;
  for (int c : solid.group("rim")->cells) {
    const MeshCell& cell = solid.cells[static_cast<std::size_t>(c)];
    REQUIRE(cell.type == CellType::Hex8);
    volume += hex_volume(solid, cell);
  }
  CHECK(volume == Approx(area * 0.05).epsilon(0.01));  // the face width
  check_groups(solid, ra, rf, ro);
  double zlo = 1, zhi = -1;  // centred on the mid-plane
  for (const Vec3& p : solid.nodes) zlo = std::min(zlo, p.z()), zhi = std::max(zhi, p.z());
  CHECK(zlo == Approx(-0.025).epsilon(1e-9));
  CHECK(zhi == Approx(0.025).epsilon(1e-9));
}
