// ISO 1328-1:2013 flank tolerances: hand-computed values of its formulae with the rounding of
// 5.2.3 (no table of the standard was available to us), the sqrt(2) step between classes, and
// the errors handed to a dynamics model.
#include <catch2/catch.hpp>

#include "core/types.hpp"

#include "geometry/iso_units.hpp"

#include <array>
#include <cmath>

#include "geometry/iso1328_tolerances.hpp"

using namespace hygear::geometry;
using Catch::Contains;

using hygear::kDeg;
using hygear::geometry::iso::kUm;

namespace {

/// All eight tolerances [um] in the order of the table below.
std::array<double, 8> in_um(const FlankTolerances& t) {
  return {t.single_pitch / kUm, t.cumulative_pitch / kUm, t.profile_total / kUm,
          t.profile_form / kUm, t.profile_slope / kUm,    t.helix_total / kUm,
          t.helix_form / kUm,   t.helix_slope / kUm};
}

}  // namespace

TEST_CASE("ISO 1328-1:2013 tolerances, hand-computed and rounded", "[geometry][iso1328]") {
  // d = 150 mm, m_n = 4 mm, b = 40 mm. Class 5 (s = 1), eqs (5)-(12):
  //   f_pT = 0.15 + 1.6 + 5 = 6.75 -> 7.0 (0.5 um steps, half up)
  //   F_pT = 0.3 + 0.55 sqrt(150) + 2.8 + 12 = 21.836 -> 22
  //   f_HalphaT = 1.6 + 0.15 + 4 = 5.75 -> 6.0;  f_falphaT = 2.2 + 5 = 7.2 -> 7.0
  //   F_alphaT = sqrt(5.75^2 + 7.2^2) = 9.2143 -> 9.0 (from the unrounded components)
  //   f_HbetaT = 0.05 sqrt(150) + 0.35 sqrt(40) + 4 = 6.8260 -> 7.0
  //   f_fbetaT = 0.07 sqrt(150) + 0.45 sqrt(40) + 4 = 7.7034 -> 7.5
  //   F_betaT = sqrt(6.8260^2 + 7.7034^2) = 10.2925 -> 10
  // Other classes: the class-5 values times sqrt(2)^(A-5), then rounded (>10: 1 um, 5..10:
  // 0.5 um, <5: 0.1 um).
  struct Row {
    int tolerance_class;
    std::array<double, 8> um;  // f_pT F_pT F_aT f_faT f_HaT F_bT f_fbT f_HbT
  };
  const Row rows[] = {
      {1, {1.7, 5.5, 2.3, 1.8, 1.4, 2.6, 1.9, 1.7}},  // s = 1/4: 1.6875 5.459 2.3036 ...
      {4, {4.8, 15, 6.5, 5.0, 4.1, 7.5, 5.5, 4.8}},   // s = 0.7071: 4.773 15.44 6.516 ...
      {5, {7.0, 22, 9.0, 7.0, 6.0, 10, 7.5, 7.0}},
      {6, {9.5, 31, 13, 10, 8.0, 15, 11, 9.5}},  // 9.546 30.88 13.03 10.18 8.132 ...
      {8, {19, 62, 26, 20, 16, 29, 22, 19}},     // s = 2.828: 19.09 61.76 ...
      {11, {54, 175, 74, 58, 46, 82, 62, 55}},   // s = 8: 54.0 174.69 73.71 57.6 ...
  };
  for (const auto& row : rows) {
    INFO("class " << row.tolerance_class);
    const auto t = in_um(iso1328_tolerances(row.tolerance_class, 0.150, 4e-3, 0.040));
    for (std::size_t i = 0; i < 8; ++i) {
      INFO("tolerance " << i);
      CHECK(t[i] == Approx(row.um[i]).margin(1e-9));
    }
  }
}

TEST_CASE("ISO 1328-1:2013 classes step by sqrt(2)", "[geometry][iso1328]") {
  for (int a = 1; a < 11; ++a) {
    INFO("class " << a);
    const auto lo = in_um(iso1328_tolerances_unrounded(a, 0.8564, 8e-3, 0.1));
    const auto hi = in_um(iso1328_tolerances_unrounded(a + 1, 0.8564, 8e-3, 0.1));
    for (std::size_t i = 0; i < 8; ++i)
      CHECK(hi[i] / lo[i] == Approx(std::sqrt(2.0)).epsilon(1e-13));
  }
  // The unrounded class-5 f_pT is the formula itself: 0.8564 + 3.2 + 5 = 9.0564 um.
  CHECK(iso1328_tolerances_unrounded(5, 0.8564, 8e-3, 0.1).single_pitch / kUm ==
        Approx(9.0564).epsilon(1e-12));
}

TEST_CASE("ISO 1328-1:2013 rounding rule", "[geometry][iso1328]") {
  CHECK(iso1328_round(4.94 * kUm) / kUm == Approx(4.9).margin(1e-12));
  CHECK(iso1328_round(4.96 * kUm) / kUm == Approx(5.0).margin(1e-12));
  CHECK(iso1328_round(5.24 * kUm) / kUm == Approx(5.0).margin(1e-12));
  CHECK(iso1328_round(7.25 * kUm) / kUm == Approx(7.5).margin(1e-12));  // half up
  CHECK(iso1328_round(10.0 * kUm) / kUm == Approx(10.0).margin(1e-12));
  CHECK(iso1328_round(10.4 * kUm) / kUm == Approx(10.0).margin(1e-12));
  CHECK(iso1328_round(10.5 * kUm) / kUm == Approx(11.0).margin(1e-12));
  CHECK(iso1328_round(0.04 * kUm) / kUm == Approx(0.0).margin(1e-12));
}

TEST_CASE("base pitch deviation and the errors for a dynamics model", "[geometry][iso1328]") {
  // f_pb = f_pt cos(alpha_t) (ISO/TR 10064-1, as ISO 6336-1 uses it): 9.0 cos(20.72 deg).
  const double alpha_t = std::atan(std::tan(20 * kDeg) / std::cos(15.8 * kDeg));
  CHECK(base_pitch_deviation(9 * kUm, alpha_t) / kUm == Approx(8.4179013).epsilon(1e-7));

  // Pinion d = 150 mm class 5, wheel d = 600 mm class 6, m_n = 4 mm, b = 40 mm.
  // Wheel, class 6 (s = sqrt 2): f_pT = (0.6 + 1.6 + 5) 1.41421 = 10.182 -> 10,
  // F_pT = (1.2 + 13.472 + 2.8 + 12) 1.41421 = 41.680 -> 42, f_falphaT = 7.2 1.41421 = 10.18 -> 10.
  const auto e = mesh_error_amplitudes({5, 0.150}, {6, 0.600}, 4e-3, 0.040, alpha_t);
  CHECK(e.transmission_error / kUm == Approx(0.5 * std::hypot(7.0, 10.0)).epsilon(1e-12));
  CHECK(e.runout1 / kUm == Approx(11).epsilon(1e-12));
  CHECK(e.runout2 / kUm == Approx(21).epsilon(1e-12));
  CHECK(e.single_pitch1 / kUm == Approx(7).epsilon(1e-12));
  CHECK(e.single_pitch2 / kUm == Approx(10).epsilon(1e-12));
  CHECK(e.base_pitch / kUm == Approx(10 * std::cos(alpha_t)).epsilon(1e-12));
  CHECK(e.profile_form / kUm == Approx(10).epsilon(1e-12));
}

TEST_CASE("ISO 1328-1:2013 input outside its scope is rejected", "[geometry][iso1328][errors]") {
  REQUIRE_THROWS_WITH(iso1328_tolerances(0, 0.1, 4e-3, 0.04),
                      Contains("flank tolerance class must be 1 to 11 (got 0)"));
  REQUIRE_THROWS_WITH(iso1328_tolerances(12, 0.1, 4e-3, 0.04), Contains("(got 12)"));
  REQUIRE_THROWS_WITH(iso1328_tolerances(5, 0.004, 4e-3, 0.04),
                      Contains("reference diameter d = 4 mm is outside ISO 1328-1:2013"));
  REQUIRE_THROWS_WITH(iso1328_tolerances(5, 0.1, 80e-3, 0.04),
                      Contains("normal module m_n = 80 mm is outside"));
  REQUIRE_THROWS_WITH(iso1328_tolerances(5, 0.1, 4e-3, NAN), Contains("face width b"));
  REQUIRE_THROWS_WITH(base_pitch_deviation(-1e-6, 0.3), Contains("single pitch"));
}
