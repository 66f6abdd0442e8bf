// The nodal diameters of the interference diagram (ModeGroup::ring_harmonic, from the mode
// classification's ring harmonics): on the free NAFEMS ring every flexural pair's classified
// harmonic n is the one whose analytic frequency it has (Timoshenko ring, and the thin
// inextensional ring omega_n^2 = E I n^2 (n^2 - 1)^2 / (rho A R^4 (n^2 + 1)) in its thin
// limit); in Lin & Parker's planetary on a steel FE ring the harmonic's class mod N agrees
// with the Lin & Parker / Wu & Parker type of every classified mode.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "analyses/interference.hpp"
#include "analyses/modal_analysis.hpp"
#include "support/case_text.hpp"
#include "support/planetary_cases.hpp"
#include "support/ring_equilibria.hpp"
#include "support/ring_theory.hpp"

using namespace hygear;

TEST_CASE("the free ring's classified nodal diameters are its analytic harmonics",
          "[ring][verification][interference]") {
  io::Case c = io::read_case(test::source_path("cases/nafems-ring/case.yaml"));
  const RingMesh mesh = c.model.flexible_rings.at(0).mesh;
  const RingSection& s = mesh.section;
  const ModalResult r = test::dense_modes(std::move(c));
  const test::RingTheory theory = test::ring_theory(mesh);
  std::set<int> flexural;
  for (const ModeGroup& g : r.groups) {
    if (g.frequency_hz < 1 || g.frequency_hz > 2000) continue;  // rigid motion; n <= 10
    const int n = g.ring_harmonic;
    INFO(g.frequency_hz << " Hz, n = " << n << " (" << g.ring_harmonic_share
                        << " of the ring's energy)");
    CHECK(g.type == "ring");
    CHECK(g.ring_harmonic_share > 0.999);
    CHECK(g.ring_share == Approx(1.0));
    CHECK(g.modes.size() == (n == 0 ? 1u : 2u));  // n > 0: cos n theta and sin n theta
    // The analytic branch of harmonic n nearest to the mode (flexural, extensional, shear).
    double nearest = 0;
    int branch = -1;
    const std::vector<double> lambdas = test::ring_lambdas(theory, n);
    for (std::size_t k = 0; k < lambdas.size(); ++k) {
      const double f = std::sqrt(lambdas[k] * theory.scale) / (2 * kPi);
      if (branch < 0 || std::abs(f - g.frequency_hz) < std::abs(nearest - g.frequency_hz))
        nearest = f, branch = static_cast<int>(k);
    }
    REQUIRE(branch >= 0);
    // A harmonic off by one would be tens of per cent away; the FE error grows as
    // (n / elements)^2: 0.03 % at n = 5, 0.13 % at n = 10 on 144 elements.
    CHECK(g.frequency_hz == Approx(nearest).epsilon(2e-3));
    if (n < 2 || branch != 0) continue;
    flexural.insert(n);
    // The thin inextensional ring, the limit d / R -> 0: here (d / R = 0.1) 0.2 % above the
    // mode at n = 2, and further with n (extension, shear, rotary inertia).
    const double n2 = double(n) * n;
    const double thin = std::sqrt(s.youngs_modulus * s.inertia * n2 * (n2 - 1) * (n2 - 1) /
                                  (s.density * s.area * std::pow(mesh.radius, 4) * (n2 + 1))) /
                        (2 * kPi);
    CHECK(g.frequency_hz < thin);
    if (n == 2) CHECK(g.frequency_hz == Approx(thin).epsilon(0.006));
  }
  // The flexural pairs below 2 kHz: n = 2 .. 10, each found once.
  CHECK(flexural == std::set<int>{2, 3, 4, 5, 6, 7, 8, 9, 10});
}

TEST_CASE("on a planetary's FE ring the nodal diameter's class is the mode type's",
          "[ring][verification][interference]") {
  const std::string base = test::read_file(test::source_path("cases/lin-parker-1999/case.yaml"));
  const ModalResult r = test::dense_modes(
      test::case_from_yaml(base + test::lin_parker_fe_ring(2.06e11, 72), {"model.ring=fe"}));
  std::set<std::string> seen;
  for (const ModeGroup& g : r.groups) {
    if (g.frequency_hz < 1) continue;  // the train's free rotation
    const ModeNodalClass c = mode_nodal_class(g, 3);
    INFO(g.frequency_hz << " Hz " << g.type << " x" << g.modes.size() << ": n = " << g.ring_harmonic
                        << ", ring share " << g.ring_share);
    if (g.type == "other") continue;
    REQUIRE(c.nodal_diameter >= 0);  // the ring moves in every classified mode
    CHECK(c.basis == "ring harmonic");
    const std::vector<int> implied = type_residues(g.type, 3);
    if (!implied.empty()) CHECK(c.residues == implied);
    seen.insert(g.type + (c.nodal_diameter >= 2 ? " deformed" : " rigid"));
  }
  // The ring deforms (n >= 2) in rotational, translational and purely-ring modes alike.
  CHECK(seen.count("rotational deformed"));
  CHECK(seen.count("translational deformed"));
  CHECK(seen.count("ring deformed"));
}

TEST_CASE("a thin free ring's nodal diameters and the inextensional thin-ring formula",
          "[ring][verification][interference]") {
  // The NAFEMS ring with d = 0.01 m (R / d = 100): the thin-ring limit.
  io::Case c = io::read_case(test::source_path("cases/nafems-ring/case.yaml"),
                             {"flexible_rings.0.section.diameter=0.01"});
  const RingMesh mesh = c.model.flexible_rings.at(0).mesh;
  const RingSection& s = mesh.section;
  const ModalResult r = test::dense_modes(std::move(c));
  std::set<int> seen;
  for (const ModeGroup& g : r.groups) {
    const int n = g.ring_harmonic;
    if (g.frequency_hz < 1 || n < 2 || n > 6 || g.frequency_hz > 100) continue;
    const double n2 = double(n) * n;
    const double thin = std::sqrt(s.youngs_modulus * s.inertia * n2 * (n2 - 1) * (n2 - 1) /
                                  (s.density * s.area * std::pow(mesh.radius, 4) * (n2 + 1))) /
                        (2 * kPi);
    CHECK(g.modes.size() == 2);
    CHECK(g.ring_harmonic_share > 0.999);
    CHECK(g.frequency_hz == Approx(thin).epsilon(5e-4));
    seen.insert(n);
  }
  CHECK(seen == std::set<int>{2, 3, 4, 5, 6});
}
