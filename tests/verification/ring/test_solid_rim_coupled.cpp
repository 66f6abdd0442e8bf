// Requirement (issue 10): a plane-stress mesh of the toothed ring (meshes/make_ring_mesh.py)
// coupled at the moving planet contacts through consistent weights over the tooth flanks.
// A very stiff rim reproduces the rigid ring with the same mass, inertia and supports (Lin &
// Parker 1999 frequencies, mode types and static load sharing to 0.05 %); the contact row moves
// a rigid rim exactly as the rigid ring's pitch point; three planets around a floating sun
// share equally on a steel rim.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "analyses/gear_operator.hpp"
#include "analyses/modal_analysis.hpp"
#include "analyses/static_analysis.hpp"
#include "assembly/solid_rim_elements.hpp"
#include "integrators/generalized_alpha.hpp"
#include "support/case_text.hpp"
#include "support/planetary_cases.hpp"
#include "support/ring_equilibria.hpp"
#include "support/ring_mesh_script.hpp"
#include "support/transient_checks.hpp"

using namespace hygear;

namespace {

// The Lin & Parker ring (base radius 0.1375 m, 24.6 deg) with 30 teeth, a rim of 15 mm on six
// supports, meshed once for the whole file (1958 nodes).
struct LinParkerRim {
  test::RingMeshScript script;
  std::string file = script.file(
      "--teeth 30 --module 0.0100817 --pressure-angle 24.6 --rim 0.015 --supports 6 --dim 2 "
      "--size 0.02");
};
LinParkerRim& rim_mesh() {
  static LinParkerRim r;
  return r;
}

constexpr double kDensity = 7850, kFace = 0.02, kSupport = 1e8 / 6;

std::string solid_ring(double youngs, int supports = 6) {
  std::ostringstream y;
  y.precision(17);
  y << "flexible_rings:\n  - body: ring\n    rim: plane_stress\n    mesh: " << rim_mesh().file
    << "\n    youngs_modulus: " << youngs << "\n    density: " << kDensity
    << "\n    face_width: " << kFace << "\n    supports: {count: " << supports
    << ", radial: " << kSupport << ", tangential: " << kSupport << "}\n";
  return y.str();
}

// The rigid ring equivalent to the rim: its mass and polar inertia (polygon formulas over the
// quadrangles) and its supports' stiffness: six isotropic springs k on the outer circle R_o
// give 6 k in translation and 6 k R_o^2 in torsion.
std::vector<std::string> rigid_equivalent(const GearSystem& fe) {
  const SolidRim& rim = *fe.model().flexible_rings[0].solid;
  double polar = 0;
  for (const int c : rim.cells) {
    const std::vector<int>& n = rim.mesh.cells[c].nodes;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const Vec3 &p = rim.mesh.nodes[n[i]], &q = rim.mesh.nodes[n[(i + 1) % n.size()]];
      const double cross = p.x() * q.y() - q.x() * p.y();
      polar += cross *
               (p.x() * p.x() + p.x() * q.x() + q.x() * q.x() + p.y() * p.y() + p.y() * q.y() +
                q.y() * q.y()) /
               12;
    }
  }
  std::ostringstream m, j, t;
  m.precision(17), j.precision(17), t.precision(17);
  m << "bodies.ring.mass=" << rim.mass();
  j << "bodies.ring.inertia=" << kDensity * kFace * polar;
  t << "bearings.ring-support.torsion=" << 6 * kSupport * rim.outer_radius * rim.outer_radius;
  return {m.str(), j.str(), t.str()};
}

}  // namespace

TEST_CASE("a very stiff plane-stress rim reproduces the rigid ring (Lin & Parker)",
          "[ring][solid][verification]") {
  // E 1e5 times steel: the rim's own modes far above the gear modes.
  const std::string yaml =
      test::lin_parker_loaded(false, "planar",
                              ", position_errors: [{tangential: 2.0e-5}, {}, {}]") +
      solid_ring(2e16);
  const GearSystem fe(test::case_from_yaml(yaml, {"model.ring=fe"}).model);
  const GearSystem rigid(test::case_from_yaml(yaml, rigid_equivalent(fe)).model);
  const ModalResult mr = test::modes_of(rigid, 24), mf = test::modes_of(fe, 24);
  REQUIRE(mr.frequencies_hz.size() >= 18);
  for (int m = 1; m < 18; ++m) {
    INFO("mode " << m + 1 << ": rigid " << mr.frequencies_hz(m) << " Hz, plane-stress rim "
                 << mf.frequencies_hz(m) << " Hz");
    CHECK(mf.frequencies_hz(m) == Approx(mr.frequencies_hz(m)).epsilon(5e-4));
  }
  CHECK(mf.frequencies_hz(18) > 3 * mr.frequencies_hz(17));  // the rim's first own mode
  for (std::size_t g = 0; g + 1 < mr.groups.size() && mr.groups[g].modes.back() < 18; ++g) {
    INFO("group " << g + 1 << " at " << mr.groups[g].frequency_hz << " Hz");
    CHECK(mf.groups[g].type == mr.groups[g].type);
    CHECK(mf.groups[g].modes.size() == mr.groups[g].modes.size());
  }
  // Static load sharing with the pin error, at a carrier angle between teeth.
  for (const double angle : {0.0, 4.1}) {
    const StaticState sr = test::equilibrium(rigid, angle), sf = test::equilibrium(fe, angle);
    for (std::size_t m = 0; m < sr.mesh_force.size(); ++m) {
      INFO("carrier " << angle << " deg, mesh " << m << ": rigid " << sr.mesh_force[m]
                      << " N, plane-stress rim " << sf.mesh_force[m] << " N");
      CHECK(sf.mesh_force[m] == Approx(sr.mesh_force[m]).epsilon(5e-4));
    }
  }
}

TEST_CASE("the plane-stress contact row moves a rigid rim as the rigid ring's pitch point",
          "[ring][solid]") {
  const GearSystem fe(
      test::case_from_yaml(test::lin_parker_loaded(false) + solid_ring(2.06e11), {"model.ring=fe"})
          .model);
  const SolidRim& rim = *fe.model().flexible_rings[0].solid;
  const int size = solid_contact_size(rim);
  std::vector<int> dofs(size);
  std::vector<double> g(size);
  const double rp = 0.1375 / std::cos(24.6 * kPi / 180);
  const Vec3 u0(3e-6, -1e-6, 0);
  const double omega = 2e-5;
  for (const double theta : {0.0, 0.05, 1.0, 2.5, 6.2})
    for (const double nx : {0.6, -0.6}) {
      const Vec3 n(nx, std::sqrt(1 - nx * nx), 0);
      const int pair =
          solid_contact_row(rim, theta, rp, n, 0, size, dofs.data(), g.data(), nullptr);
      CHECK(pair >= 0);
      double sum = 0, moved = 0;
      for (int k = 0; k < size; ++k) {
        const int node = dofs[k] / 2;
        const Vec3 d = u0 + omega * Vec3::UnitZ().cross(rim.mesh.nodes[node]);
        moved += g[k] * d(dofs[k] % 2);
        sum += g[k] * (dofs[k] % 2 ? n.y() : n.x());
      }
      const Vec3 c(rp * std::cos(theta), rp * std::sin(theta), 0);
      INFO("theta " << theta << ", n_x " << nx);
      CHECK(sum == Approx(1.0).epsilon(1e-12));  // a translation along n moves it by 1
      CHECK(moved == Approx(n.dot(u0 + omega * Vec3::UnitZ().cross(c))).epsilon(1e-10));
    }
}

TEST_CASE("three planets around a floating sun share equally on a plane-stress rim",
          "[ring][solid][verification]") {
  const std::string yaml =
      test::lin_parker_loaded(true, "planar", ", position_errors: [{tangential: 1.5e-5}, {}, {}]") +
      solid_ring(2.06e11, 5);
  test::check_equal_sharing(GearSystem(test::case_from_yaml(yaml, {"model.ring=fe"}).model));
}

namespace {

// A coarse 12-tooth rim (684 nodes) on a uniform foundation, for the dynamic tests (cheap
// enough for the sanitizer build): the contacts cross a flank pair every 1/12 of a carrier
// revolution.
struct CoarseRim {
  test::RingMeshScript script;
  std::string file = script.file(
      "--teeth 12 --module 0.0252043 --pressure-angle 24.6 --rim 0.015 --dim 2 --size 0.05");
};
std::string coarse_ring_on_foundation() {
  static CoarseRim r;
  return "flexible_rings:\n  - body: ring\n    rim: plane_stress\n    mesh: " + r.file +
         "\n    face_width: 0.02\n    foundation: {radial: 1.0e9, tangential: 1.0e9}\n";
}

}  // namespace

TEST_CASE("the Newton-matrix strategies agree on a plane-stress rim", "[ring][solid]") {
  // The contacts move across flank pairs (rows of varying DOFs, padded): refactor looks the
  // pairs' slots up, low-rank updates J0 on the rows they touch. 200 steps at 3000 rpm of the
  // carrier: about two flank pairs per contact.
  std::string yaml = test::lin_parker_loaded(false, "planar") + coarse_ring_on_foundation();
  yaml.replace(yaml.find("speed_rpm: 100"), 14, "speed_rpm: 3000");
  const GearSystem system(test::case_from_yaml(yaml, {"model.ring=fe"}).model);
  test::check_strategies_agree(system, {"refactor", "low-rank"}, 200, 2e-5, 1e-10);
}

TEST_CASE("undamped, constant torque, contacts moving over the flanks: the energy does not drift",
          "[ring][solid][verification]") {
  // As the beam rim's test (test_ring_coupled.cpp): E = 1/2 v.M v + 1/2 u.K(t) u - f.u returns
  // after each carrier revolution up to the integrator's error; K(t) changes by the contact
  // moving from flank pair to flank pair (the row interpolated linearly in between). Newmark
  // average acceleration, contact kept, 600 steps per revolution (50 per flank pair).
  // Measured: E(k T) - E(0) wanders between 3e-7 and 6.5e-6 J (up to 1.0e-4 of the strain
  // energy; 5.4e-4 with a linear rather than smoothstep share between the flanks) without a
  // trend: least-squares slope 7.6e-8 J per revolution (1.2e-6 of the strain energy; 1.9e-5
  // with the linear share), of the order of what five noisy points resolve, so the bound is
  // 2e-5. The 1e-6 criterion is shown on the beam rim over ten revolutions
  // (test_ring_coupled.cpp).
  std::string yaml = test::lin_parker_loaded(false, "planar") + coarse_ring_on_foundation();
  yaml.replace(yaml.find("speed_rpm: 100"), 14, "speed_rpm: 600");
  const GearSystem system(test::case_from_yaml(yaml, {"model.ring=fe"}).model);
  const test::EnergyDrift e = test::energy_drift(system, 60.0 / 600, 600, 5);
  test::check_energy(e, 2e-5, 2e-4);
}
