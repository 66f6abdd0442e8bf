// The FE rim as VTK draws it (analyses/ring_results.hpp): one displacement convention for the
// beam rim's fibres and the plane-stress mesh, the bodies' (nominal geometry + displacement).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "analyses/ring_results.hpp"
#include "assembly/ring_beam.hpp"
#include "core/errors.hpp"
#include "support/case_text.hpp"
#include "support/planetary_cases.hpp"
#include "support/ring_mesh_script.hpp"

using namespace hygear;

namespace {

const char* kBeamRing = R"(flexible_rings:
  - body: ring
    radius: 0.16
    rim_thickness: 0.01
    face_width: 0.02
    elements: 48
    supports: {count: 6, radial: 1.0e8, tangential: 1.0e8}
)";

Vec random_state(int n) {
  Vec q(n);
  for (int i = 0; i < n; ++i) q(i) = 1e-6 * std::sin(1.7 * i + 0.3);
  return q;
}

}  // namespace

TEST_CASE("a beam rim in VTK: each fibre point moves by w e_r + (u + psi o) e_theta",
          "[ring][vtk]") {
  const GearSystem system(
      test::case_from_yaml(test::lin_parker_loaded(false) + kBeamRing, {"model.ring=fe"}).model);
  const FlexibleRing& ring = system.model().flexible_rings[0];
  const Vec q = random_state(system.dofs().size());
  const output::RingShape shape = ring_shape(system, 0);
  const output::RingState state = ring_state(system, 0, q);
  const int N = ring.mesh.elements, first = system.dofs().ring_first(0);
  REQUIRE(shape.points.size() == 2u * N);
  REQUIRE(shape.cells.size() == static_cast<std::size_t>(N));
  REQUIRE(state.displacement.size() == shape.points.size());
  const double half = 0.005;
  for (int j = 0; j < N; ++j)
    for (int side = 0; side < 2; ++side) {
      const double o = side ? half : -half, t = ring_node_angle(ring.mesh, j);
      const double w = q(first + 3 * j), u = q(first + 3 * j + 1), psi = q(first + 3 * j + 2);
      const Vec3 er(std::cos(t), std::sin(t), 0), et(-std::sin(t), std::cos(t), 0);
      CHECK((shape.points[2 * j + side] - (0.16 + o) * er).norm() < 1e-14);
      CHECK((state.displacement[2 * j + side] - (w * er + (u + psi * o) * et)).norm() < 1e-18);
    }
  for (const output::CellValues& v : state.cell_values)
    CHECK(v.values.size() == shape.cells.size());
}

TEST_CASE("a plane-stress rim in VTK: its mesh, the nodes' displacements, cell stresses",
          "[ring][vtk][solid]") {
  test::RingMeshScript script;
  const std::string mesh = script.file(
      "--teeth 30 --module 0.0100817 --pressure-angle 24.6 "
      "--rim 0.015 --supports 6 --dim 2 --size 0.02");
  const std::string rim =
      "flexible_rings:\n  - body: ring\n    rim: plane_stress\n    mesh: " + mesh +
      "\n    face_width: 0.02\n    supports: {count: 6, radial: 1.0e8, "
      "tangential: 1.0e8}\n";
  const GearSystem system(
      test::case_from_yaml(test::lin_parker_loaded(false) + rim, {"model.ring=fe"}).model);
  const SolidRim& s = *system.model().flexible_rings[0].solid;
  const int first = system.dofs().ring_first(0);
  Vec q = Vec::Zero(system.dofs().size());
  // A uniform strain e in x: sigma_xx = E e / (1 - nu^2), sigma_yy = nu sigma_xx in every cell.
  const double e = 1e-5;
  for (std::size_t j = 0; j < s.mesh.nodes.size(); ++j) q(first + 2 * j) = e * s.mesh.nodes[j].x();
  const output::RingShape shape = ring_shape(system, 0);
  const output::RingState state = ring_state(system, 0, q);
  REQUIRE(shape.points.size() == s.mesh.nodes.size());
  REQUIRE(shape.cells.size() == s.cells.size());
  for (std::size_t j = 0; j < s.mesh.nodes.size(); ++j)
    CHECK((state.displacement[j] - Vec3(e * s.mesh.nodes[j].x(), 0, 0)).norm() < 1e-18);
  const double sxx = s.youngs_modulus * e / (1 - s.poisson_ratio * s.poisson_ratio);
  const double vm = sxx * std::sqrt(1 - s.poisson_ratio + s.poisson_ratio * s.poisson_ratio);
  bool found = false;
  for (const output::CellValues& v : state.cell_values) {
    REQUIRE(v.values.size() == shape.cells.size());
    if (v.name != "von_mises_stress_Pa") continue;
    found = true;
    for (const double x : v.values) CHECK(x == Approx(vm).epsilon(1e-9));
  }
  CHECK(found);
  const RingPeaks pk = ring_peaks(system, 0, q);
  CHECK(pk.stress == Approx(vm).epsilon(1e-9));
  CHECK(pk.radial == Approx(e * s.outer_radius).epsilon(2e-2));
  // The transient's monitor gives the same peaks for any state.
  RingPeakMonitor monitor(system, 0);
  for (const bool uniform : {true, false}) {
    const Vec state = uniform ? q : random_state(system.dofs().size());
    const RingPeaks a = ring_peaks(system, 0, state), b = monitor.peaks(state);
    CHECK(b.stress == Approx(a.stress).epsilon(1e-12));
    CHECK(b.radial == Approx(a.radial).epsilon(1e-12));
    if (uniform) continue;  // (every cell is the largest up to round-off)
    CHECK(b.stress_angle == a.stress_angle);
    CHECK(b.radial_angle == a.radial_angle);
  }
}

TEST_CASE("a 3-D rim in VTK: hexahedra, the nodes' 3-D displacements, cell stresses",
          "[ring][vtk][solid3d]") {
  test::RingMeshScript script;
  const std::string mesh = script.file(
      "--teeth 12 --module 0.0252043 --pressure-angle 24.6 --rim 0.015 --dim 3 --size 0.05 "
      "--face-width 0.02 --layers 1");
  const std::string rim = "flexible_rings:\n  - body: ring\n    rim: solid\n    mesh: " + mesh +
                          "\n    foundation: {radial: 1.0e9, tangential: 1.0e9, axial: 1.0e9}\n";
  const GearSystem system(
      test::case_from_yaml(test::lin_parker_loaded(false) + rim, {"model.ring=fe"}).model);
  const SolidRim& s = *system.model().flexible_rings[0].solid;
  const int first = system.dofs().ring_first(0);
  const output::RingShape shape = ring_shape(system, 0);
  REQUIRE(shape.points.size() == s.mesh.nodes.size());
  REQUIRE(shape.cells.size() == s.cells.size());
  for (const std::vector<int>& c : shape.cells) CHECK(c.size() == 8);
  // A uniform axial strain e: sigma_zz = (lambda + 2 mu) e, sigma_rr = sigma_tt = lambda e,
  // von Mises 2 mu e, energy density (lambda + 2 mu) e^2 / 2, in every cell.
  const double E = s.youngs_modulus, nu = s.poisson_ratio, e = 1e-5;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  Vec q = Vec::Zero(system.dofs().size());
  for (std::size_t j = 0; j < s.mesh.nodes.size(); ++j)
    q(first + 3 * j + 2) = e * s.mesh.nodes[j].z();
  const output::RingState state = ring_state(system, 0, q);
  for (std::size_t j = 0; j < s.mesh.nodes.size(); ++j)
    CHECK((state.displacement[j] - Vec3(0, 0, e * s.mesh.nodes[j].z())).norm() < 1e-18);
  const std::map<std::string, double> expected = {
      {"axial_stress_Pa", (lambda + 2 * mu) * e},
      {"radial_stress_Pa", lambda * e},
      {"hoop_stress_Pa", lambda * e},
      {"von_mises_stress_Pa", 2 * mu * e},
      {"strain_energy_density_J_per_m3", 0.5 * (lambda + 2 * mu) * e * e}};
  std::size_t found = 0;
  for (const output::CellValues& v : state.cell_values) {
    REQUIRE(v.values.size() == shape.cells.size());
    const auto it = expected.find(v.name);
    if (it == expected.end()) continue;
    ++found;
    INFO(v.name);
    for (const double x : v.values) CHECK(x == Approx(it->second).epsilon(1e-9));
  }
  CHECK(found == expected.size());
  CHECK(ring_peaks(system, 0, q).stress == Approx(2 * mu * e).epsilon(1e-9));
  RingPeakMonitor monitor(system, 0);
  const Vec random = random_state(system.dofs().size());
  const RingPeaks a = ring_peaks(system, 0, random), b = monitor.peaks(random);
  CHECK(b.stress == Approx(a.stress).epsilon(1e-12));
  CHECK(b.radial == Approx(a.radial).epsilon(1e-12));
  CHECK(b.stress_angle == a.stress_angle);
  CHECK(b.radial_angle == a.radial_angle);
}

TEST_CASE("the transient's ring monitor gives the beam rim's peaks, full and reduced", "[ring]") {
  std::string reduced = kBeamRing;
  reduced += "    reduction: {modes: 20}\n";
  for (const std::string& ring : {std::string(kBeamRing), reduced}) {
    const GearSystem system(
        test::case_from_yaml(test::lin_parker_loaded(false) + ring, {"model.ring=fe"}).model);
    RingPeakMonitor monitor(system, 0);
    for (int k = 0; k < 3; ++k) {
      Vec q = random_state(system.dofs().size());
      q *= 1 + k;
      const RingPeaks a = ring_peaks(system, 0, q), b = monitor.peaks(q);
      INFO(ring);
      CHECK(a.stress > 0);
      CHECK(b.stress == Approx(a.stress).epsilon(1e-12));
      CHECK(b.radial == Approx(a.radial).epsilon(1e-12));
      CHECK(b.stress_angle == a.stress_angle);
      CHECK(b.radial_angle == a.radial_angle);
    }
  }
}

TEST_CASE("vtk.scale 0 draws the undeformed geometry; a negative scale is refused", "[vtk]") {
  const std::string yaml = test::lin_parker_loaded(false) +
                           "analyses: {transient: {duration: 0.01, vtk: {stride: 1, scale: 0}}}\n";
  CHECK(test::case_from_yaml(yaml).analyses.transient.vtk_scale == 0);
  CHECK_THROWS_AS(test::case_from_yaml(yaml, {"analyses.transient.vtk.scale=-1"}),
                  hygear::InputError);
}
