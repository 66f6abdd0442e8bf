// Requirement (issue 10, supports): a fixed outer surface (`foundation: {fixed: true}`), for the
// beam, plane-stress and 3-D rims. It is the penalty foundation kFixedFoundation E in every
// direction; tested with a pin error (the planets share unequally): a meshed rim's outer
// surface stays put (measured 1.4e-5 and 1.6e-5 of the rim's largest motion), a beam rim held
// at its outer fibre is the fixed rigid ring, and the penalty is converged (a foundation 10
// times stiffer moves the static mesh forces by less than 1e-6 of themselves; measured 7e-8
// beam, 8e-9 meshes). A stiffer penalty would bring the factorisation's condition estimate
// near machine precision (1e8 E is refused as singular on this train).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analyses/static_analysis.hpp"
#include "support/case_text.hpp"
#include "support/planetary_cases.hpp"
#include "support/ring_mesh_script.hpp"

using namespace hygear;

namespace {

constexpr double kSteel = 2.06e11;

std::string beam_ring(const std::string& foundation) {
  return "flexible_rings:\n  - body: ring\n    radius: 0.16\n    rim_thickness: 0.01\n"
         "    face_width: 0.02\n    elements: 48\n    youngs_modulus: 2.06e11\n"
         "    foundation: " +
         foundation + "\n";
}

std::string meshed_ring(const std::string& rim, const std::string& mesh,
                        const std::string& foundation) {
  return "flexible_rings:\n  - body: ring\n    rim: " + rim + "\n    mesh: " + mesh +
         "\n    youngs_modulus: 2.06e11\n" +
         (rim == "plane_stress" ? "    face_width: 0.02\n" : "") + "    foundation: " + foundation +
         "\n";
}

std::string stiffer(bool axial) {  // 10 times the fixed surface's penalty
  std::ostringstream s;
  s.precision(17);
  const double k = 10 * kFixedFoundation * kSteel;
  s << "{radial: " << k << ", tangential: " << k;
  if (axial) s << ", axial: " << k;
  s << "}";
  return s.str();
}

StaticState equilibrium(const std::string& ring_yaml,
                        const std::vector<std::string>& overrides = {"model.ring=fe"}) {
  const std::string yaml =
      test::lin_parker_loaded(false, "planar",
                              ", position_errors: [{tangential: 2.0e-5}, {}, {}]") +
      ring_yaml;
  const GearSystem system(test::case_from_yaml(yaml, overrides).model);
  Configuration config = Configuration::initial(system.model());
  config.carrier_angle[0] = 4.1 * kPi / 180;
  return solve_static(system, config, system.body_rotations(0.0), StaticSettings{});
}

void check_converged(const StaticState& fixed, const StaticState& stiffer) {
  for (std::size_t m = 0; m < fixed.mesh_force.size(); ++m) {
    INFO("mesh " << m);
    CHECK(fixed.mesh_force[m] == Approx(stiffer.mesh_force[m]).epsilon(1e-6));
  }
}

}  // namespace

TEST_CASE("a beam rim with a fixed outer surface is the fixed rigid ring", "[ring][supports]") {
  // Plane sections: a beam rim whose outer fibre is held cannot deform (w = 0 everywhere
  // leaves no bending, u + psi t/2 = 0 no stretching without shear), so the gears see the
  // fixed rigid ring; the contacts' bubble compliance (an element held at its ends only) is
  // off with a fixed surface (it gave 8.6e-4 more force here).
  const std::string fixed = beam_ring("{fixed: true}");
  const GearSystem system(
      test::case_from_yaml(test::lin_parker_loaded(false) + fixed, {"model.ring=fe"}).model);
  REQUIRE(system.model().flexible_rings[0].foundation.fixed);
  CHECK_FALSE(system.model().flexible_rings[0].bubble);
  const StaticState s = equilibrium(fixed);
  const StaticState rigid = equilibrium(fixed, {"bodies.ring.fixed=true"});
  for (std::size_t m = 0; m < s.mesh_force.size(); ++m) {
    INFO("mesh " << m << ": beam rim " << s.mesh_force[m] << " N, fixed rigid ring "
                 << rigid.mesh_force[m] << " N");
    CHECK(s.mesh_force[m] == Approx(rigid.mesh_force[m]).epsilon(1e-6));
  }
  CHECK(rigid.mesh_force[0] != Approx(rigid.mesh_force[2]).epsilon(1e-3));  // unequal sharing
  check_converged(s, equilibrium(beam_ring(stiffer(false)) + "    bubble: false\n"));
}

TEST_CASE("plane-stress and 3-D rims with a fixed outer surface", "[ring][supports][solid]") {
  test::RingMeshScript script;
  const std::string args =
      "--teeth 12 --module 0.0252043 --pressure-angle 24.6 --rim 0.015 --size 0.05 ";
  for (const std::string rim : {"plane_stress", "solid"}) {
    const bool solid = rim == "solid";
    const std::string mesh =
        script.file(args + (solid ? "--dim 3 --face-width 0.02 --layers 1" : "--dim 2"));
    INFO(rim);
    const std::string fixed = meshed_ring(rim, mesh, "{fixed: true}");
    const StaticState s = equilibrium(fixed);
    const GearSystem system(
        test::case_from_yaml(test::lin_parker_loaded(false) + fixed, {"model.ring=fe"}).model);
    const SolidRim& r = *system.model().flexible_rings[0].solid;
    const int first = system.dofs().ring_first(0), d = r.dimension();
    double outer = 0, largest = 0;
    for (std::size_t j = 0; j < r.mesh.nodes.size(); ++j)
      largest = std::max(largest, s.q.segment(first + d * static_cast<int>(j), d).norm());
    for (const int j : r.outer.nodes) outer = std::max(outer, s.q.segment(first + d * j, d).norm());
    INFO("outer surface " << outer << " m, rim " << largest << " m");
    CHECK(largest > 0);
    CHECK(outer < 5e-5 * largest);
    check_converged(s, equilibrium(meshed_ring(rim, mesh, stiffer(solid))));
  }
}
