// Requirement (issue 10): a 3-D hexahedral mesh of the toothed ring (meshes/make_ring_mesh.py
// --dim 3) coupled at the moving planet contacts through consistent weights over the flank
// surfaces, the rim carrying the ring body's six DOFs. A very stiff rim reproduces the rigid
// ring with the same mass, inertia and supports in the full DOF set (Lin & Parker 1999
// frequencies with axial and tilt modes, static load sharing); the contact row and the twist
// row move a rigid rim exactly as the rigid ring's pitch point and tilt; three planets around
// a floating sun share equally on a steel rim; the Newton-matrix strategies agree.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "analyses/modal_analysis.hpp"
#include "analyses/static_analysis.hpp"
#include "assembly/solid_rim_elements.hpp"
#include "support/case_text.hpp"
#include "support/planetary_cases.hpp"
#include "support/ring_equilibria.hpp"
#include "support/ring_mesh_script.hpp"
#include "support/transient_checks.hpp"

using namespace hygear;

namespace {

// The Lin & Parker ring (base radius 0.1375 m, 24.6 deg) with 30 teeth, a rim of 15 mm on six
// supports, 20 mm wide, two hexahedra across the face; meshed once for the whole file.
struct LinParkerRim3d {
  test::RingMeshScript script;
  std::string file = script.file(
      "--teeth 30 --module 0.0100817 --pressure-angle 24.6 --rim 0.015 --supports 6 --dim 3 "
      "--face-width 0.02 --layers 1 --size 0.03");
};
const std::string& rim_file() {
  static LinParkerRim3d r;
  return r.file;
}

constexpr double kDensity = 7850, kSupport = 1e8 / 6, kAxial = 1e8 / 6;

std::string solid_ring(double youngs, int supports = 6) {
  std::ostringstream y;
  y.precision(17);
  y << "flexible_rings:\n  - body: ring\n    rim: solid\n    mesh: " << rim_file()
    << "\n    youngs_modulus: " << youngs << "\n    density: " << kDensity
    << "\n    supports: {count: " << supports << ", radial: " << kSupport
    << ", tangential: " << kSupport << ", axial: " << kAxial << "}\n";
  return y.str();
}

// Rigid-body motions of the rim's nodes about the origin: columns x, y, z, rx, ry, rz.
Mat rigid_modes(const SolidRim& rim) {
  const int n = static_cast<int>(rim.mesh.nodes.size());
  Mat T = Mat::Zero(3 * n, 6);
  for (int j = 0; j < n; ++j) {
    T.block<3, 3>(3 * j, 0).setIdentity();
    for (int a = 0; a < 3; ++a)
      T.block<3, 1>(3 * j, 3 + a) = Vec3::Unit(a).cross(rim.mesh.nodes[j]);
  }
  return T;
}

// The rigid ring equivalent to the rim: T^T M T of its cells and T^T K T of its supports (the
// rigid motions strain no cell), diagonal up to the mesh's small asymmetry (checked).
std::vector<std::string> rigid_equivalent(const GearSystem& fe) {
  const FlexibleRing& ring = fe.model().flexible_rings[0];
  std::vector<Element> els;
  add_solid_rim_elements(ring, 0, 0, "ring", els);
  const Mat T = rigid_modes(*ring.solid);
  Mat M = Mat::Zero(6, 6), K = Mat::Zero(6, 6);
  for (const Element& e : els) {
    Mat Te(e.dofs.size(), 6);
    for (std::size_t i = 0; i < e.dofs.size(); ++i) Te.row(i) = T.row(e.dofs[i]);
    if (e.m.size()) M += Te.transpose() * e.m * Te;
    if (e.kind == ElementKind::RingSupport) K += Te.transpose() * e.k * Te;
  }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (i != j) {
        INFO("rigid equivalent entry " << i << ", " << j);
        CHECK(std::abs(M(i, j)) < 2e-4 * std::sqrt(M(i, i) * M(j, j)));
        CHECK(std::abs(K(i, j)) < 2e-4 * std::sqrt(K(i, i) * K(j, j)));
      }
  CHECK(M(0, 0) == Approx(ring.solid->mass()).epsilon(1e-12));
  std::ostringstream s;
  s.precision(17);
  auto set = [&](const std::string& key, double v) {
    s.str("");
    s << key << "=" << v;
    return s.str();
  };
  return {set("bodies.ring.mass", M(0, 0)),
          set("bodies.ring.inertia", M(5, 5)),
          set("bodies.ring.transverse_inertia", 0.5 * (M(3, 3) + M(4, 4))),
          set("bearings.ring-support.radial", 0.5 * (K(0, 0) + K(1, 1))),
          set("bearings.ring-support.axial", K(2, 2)),
          set("bearings.ring-support.tilt", 0.5 * (K(3, 3) + K(4, 4))),
          set("bearings.ring-support.torsion", K(5, 5))};
}

}  // namespace

TEST_CASE("a very stiff 3-D rim reproduces the rigid ring in the full DOF set (Lin & Parker)",
          "[ring][solid3d][verification]") {
  // E 1e5 times steel: the rim's own modes far above the gear modes. The full set: axial and
  // tilt modes too, the ring's tilts coupled to the planets' through the contacts' twist rows.
  const std::string yaml =
      test::lin_parker_loaded(false, "full", ", position_errors: [{tangential: 2.0e-5}, {}, {}]") +
      solid_ring(2e16);
  const GearSystem fe(test::case_from_yaml(yaml, {"model.ring=fe"}).model);
  REQUIRE(fe.dofs().lumped_size() == 30);  // the ring body's six are the rim's
  const GearSystem rigid(test::case_from_yaml(yaml, rigid_equivalent(fe)).model);
  REQUIRE(rigid.dofs().size() == 36);
  const ModalResult mr = test::modes_of(rigid, 0), mf = test::modes_of(fe, 40);
  // Measured: the 35 non-zero frequencies within 1.6e-4 (the worst the ring's tilt pair at
  // 6.7 kHz), the rim's first own mode at 104 kHz; mesh forces within 1e-5.
  for (int m = 1; m < 36; ++m) {
    INFO("mode " << m + 1 << ": rigid " << mr.frequencies_hz(m) << " Hz, 3-D rim "
                 << mf.frequencies_hz(m) << " Hz");
    CHECK(mf.frequencies_hz(m) == Approx(mr.frequencies_hz(m)).epsilon(5e-4));
  }
  CHECK(mf.frequencies_hz(36) > 2 * mr.frequencies_hz(35));  // the rim's first own mode
  // Mode types and multiplicities. A mode in which only the ring moves (its axial mode on the
  // supports, 754 Hz) has rigid-body motion of the ring body alone in the rigid model, which
  // classifies it with the central members' rotational family; on the 3-D rim the gears stand
  // still, so it is a purely-ring mode there.
  const Vec mass = Vec(rigid.assembler().mass().diagonal());
  const int ring = rigid.model().find_body("ring");
  for (std::size_t g = 0; g + 1 < mr.groups.size(); ++g) {
    double ring_energy = 0, total = 0;
    for (const int m : mr.groups[g].modes)
      for (int i = 0; i < rigid.dofs().size(); ++i) {
        const double e = mass(i) * mr.modes(i, m) * mr.modes(i, m);
        total += e, ring_energy += rigid.dofs().body_of(i) == ring ? e : 0.0;
      }
    const bool ring_only = ring_energy > (1 - 1e-9) * total;
    INFO("group " << g + 1 << " at " << mr.groups[g].frequency_hz << " Hz: rigid "
                  << mr.groups[g].type << ", 3-D rim " << mf.groups[g].type);
    CHECK(mf.groups[g].type == (ring_only ? std::string("ring") : mr.groups[g].type));
    CHECK(mf.groups[g].modes.size() == mr.groups[g].modes.size());
  }
  // Static load sharing with the pin error, at a carrier angle between teeth.
  for (const double angle : {0.0, 4.1}) {
    const StaticState sr = test::equilibrium(rigid, angle), sf = test::equilibrium(fe, angle);
    for (std::size_t m = 0; m < sr.mesh_force.size(); ++m) {
      INFO("carrier " << angle << " deg, mesh " << m << ": rigid " << sr.mesh_force[m]
                      << " N, 3-D rim " << sf.mesh_force[m] << " N");
      CHECK(sf.mesh_force[m] == Approx(sr.mesh_force[m]).epsilon(5e-4));
    }
  }
}

TEST_CASE("the 3-D contact and twist rows move a rigid rim as the rigid ring's pitch point",
          "[ring][solid3d]") {
  const GearSystem fe(
      test::case_from_yaml(test::lin_parker_loaded(false, "full") + solid_ring(2.06e11),
                           {"model.ring=fe"})
          .model);
  const SolidRim& rim = *fe.model().flexible_rings[0].solid;
  const int size = solid_contact_size(rim);
  std::vector<int> dofs(size);
  std::vector<double> g(size), h(size);
  const double rp = 0.1375 / std::cos(24.6 * kPi / 180);
  const Vec3 u0(3e-6, -1e-6, 2e-6), omega(-4e-5, 3e-5, 2e-5);
  for (const double theta : {0.0, 0.05, 1.0, 2.5, 6.2})
    for (const double nx : {0.6, -0.6}) {
      const Vec3 n = Vec3(nx, 0.7, 0.25).normalized();  // a helical normal
      const int pair =
          solid_contact_row(rim, theta, rp, n, 0, size, dofs.data(), g.data(), h.data());
      CHECK(pair >= 0);
      double sum = 0, moved = 0, twisted = 0;
      for (int k = 0; k < size; ++k) {
        const int node = dofs[k] / 3, axis = dofs[k] % 3;
        const Vec3 d = u0 + omega.cross(rim.mesh.nodes[node]);
        moved += g[k] * d(axis), twisted += h[k] * d(axis), sum += g[k] * n(axis);
      }
      const Vec3 c(rp * std::cos(theta), rp * std::sin(theta), 0);
      INFO("theta " << theta << ", n_x " << nx);
      CHECK(sum == Approx(1.0).epsilon(1e-12));  // a translation along n moves it by 1
      CHECK(moved == Approx(n.dot(u0 + omega.cross(c))).epsilon(1e-10));
      CHECK(twisted == Approx(omega.dot(Vec3::UnitZ().cross(n))).epsilon(1e-10));
    }
}

TEST_CASE("three planets around a floating sun share equally on a 3-D rim",
          "[ring][solid3d][verification]") {
  const std::string yaml =
      test::lin_parker_loaded(true, "planar", ", position_errors: [{tangential: 1.5e-5}, {}, {}]") +
      solid_ring(2.06e11, 5);
  test::check_equal_sharing(GearSystem(test::case_from_yaml(yaml, {"model.ring=fe"}).model));
}

namespace {

// The Lin & Parker train in the full DOF set on a coarse 12-tooth 3-D rim (2 052 nodes) on a
// foundation (radial, tangential, axial), the carrier at rpm; the mesh made once.
std::string coarse_rim_case(int rpm) {
  static test::RingMeshScript script;
  static const std::string file = script.file(
      "--teeth 12 --module 0.0252043 --pressure-angle 24.6 --rim 0.015 --dim 3 --size 0.05 "
      "--face-width 0.02 --layers 1");
  std::string yaml = test::lin_parker_loaded(false, "full") +
                     "flexible_rings:\n  - body: ring\n    rim: solid\n    mesh: " + file +
                     "\n    foundation: {radial: 1.0e9, tangential: 1.0e9, axial: 1.0e9}\n";
  yaml.replace(yaml.find("speed_rpm: 100"), 14, "speed_rpm: " + std::to_string(rpm));
  return yaml;
}

}  // namespace

TEST_CASE("the Newton-matrix strategies agree on a 3-D rim", "[ring][solid3d]") {
  // The contacts moving across flank pairs (43 deg of carrier: 60 steps at 6000 rpm).
  const GearSystem system(test::case_from_yaml(coarse_rim_case(6000), {"model.ring=fe"}).model);
  test::check_strategies_agree(system, {"refactor", "low-rank"}, 60, 2e-5, 1e-10);
}

TEST_CASE(
    "undamped, constant torque, contacts moving over the flank surfaces: the energy of a "
    "3-D rim does not drift",
    "[ring][solid3d][verification]") {
  // As the plane-stress rim's test (test_solid_rim_coupled.cpp), on the coarse 12-tooth rim in
  // 3-D (the full DOF set: twist rows, axial foundation): Newmark average acceleration, contact
  // kept, 600 steps per carrier revolution (50 per flank pair), five revolutions. Measured:
  // E(k T) - E(0) = 1.1e-6 .. 6.7e-6 J, at most 1.03e-4 of the strain energy, rising and
  // falling again (slope 8.3e-6 of it per revolution), as on the plane-stress rim.
  const GearSystem system(test::case_from_yaml(coarse_rim_case(600), {"model.ring=fe"}).model);
  const test::EnergyDrift e = test::energy_drift(system, 60.0 / 600, 600, 5);
  test::check_energy(e, 2e-5, 2e-4);
}
