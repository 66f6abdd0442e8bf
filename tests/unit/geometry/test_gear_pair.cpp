// Gear-pair geometry and ISO 6336-1 stiffness against hand/textbook numbers.
#include <catch2/catch.hpp>

#include "core/types.hpp"

#include <cmath>

#include "geometry/gear_pair.hpp"

using namespace hygear::geometry;
using Catch::Contains;

using hygear::kDeg;
using hygear::kPi;

namespace {

constexpr double kMm = 1e-3;
constexpr double kNmmUm = 1e9;  // 1 N/(mm um) in N/m^2

GearPairInput spur(int z1, int z2, double m_mm = 1.0) {
  GearPairInput in;
  in.z1 = z1;
  in.z2 = z2;
  in.normal_module = m_mm * kMm;
  in.pressure_angle = 20 * kDeg;
  in.face_width = 20 * kMm;
  return in;
}

GearPairInput helical(int z1, int z2, double m_mm, double beta_deg, bool internal = false) {
  GearPairInput in = spur(z1, z2, m_mm);
  in.helix_angle = beta_deg * kDeg;
  in.internal = internal;
  return in;
}

}  // namespace

TEST_CASE("involute matches the textbook value and inverts", "[geometry]") {
  CHECK(involute(20 * kDeg) == Approx(0.014904383867336).epsilon(1e-13));
  CHECK(involute(0.0) == 0.0);
  // Small angles: inv(a) ~ a^3/3 + 2 a^5/15 (tan a - a would lose all digits at 1e-6).
  CHECK(involute(1e-6) == Approx(1e-18 / 3).epsilon(1e-12));
  CHECK(involute(0.05) == Approx(std::tan(0.05) - 0.05).epsilon(1e-12));
  CHECK(involute(0.0999) == Approx(std::tan(0.0999) - 0.0999).epsilon(1e-12));
  CHECK(inverse_involute(0.014904383867336) == Approx(20 * kDeg).epsilon(1e-13));
  CHECK(inverse_involute(0.0) == 0.0);
  for (double a = 1e-4; a < 1.5; a += 0.0123) {
    INFO("alpha = " << a);
    CHECK(std::abs(inverse_involute(involute(a)) - a) < 1e-13);
  }
  CHECK(inverse_involute(1e6) == Approx(kPi / 2).margin(2e-6));
  REQUIRE_THROWS_AS(inverse_involute(-0.1), std::invalid_argument);
}

TEST_CASE("NREL GRC 750 kW reference centre distances", "[geometry]") {
  // Sun-planet and ring-planet of the planetary stage: a = m_t 60 / 2, m_t = 10/cos 7.5 mm.
  const auto sp = gear_pair_geometry(helical(21, 39, 10, 7.5));
  CHECK(sp.transverse_module / kMm == Approx(10.0863).margin(1e-4));
  CHECK(sp.reference_center_distance / kMm == Approx(302.6).margin(0.05));
  const auto rp = gear_pair_geometry(helical(39, 99, 10, 7.5, true));
  CHECK(rp.reference_center_distance / kMm == Approx(302.6).margin(0.05));
  CHECK(rp.center_distance / kMm == Approx(302.6).margin(0.05));
  // Intermediate and high-speed parallel stages.
  const auto ist = gear_pair_geometry(helical(23, 82, 8.25, 14));
  CHECK(ist.reference_center_distance / kMm == Approx(446.4).margin(0.05));
  const auto hs = gear_pair_geometry(helical(22, 88, 5, 14));
  CHECK(hs.reference_center_distance / kMm == Approx(283.4).margin(0.05));
  // alpha_t = atan(tan 20 / cos 7.5) = 20.1587 deg; beta_b = asin(sin 7.5 cos 20) = 7.0453 deg.
  CHECK(sp.transverse_pressure_angle / kDeg == Approx(20.1587).margin(1e-4));
  CHECK(sp.base_helix_angle / kDeg == Approx(7.0453).margin(1e-4));
}

TEST_CASE("zero profile shift gives working = reference values", "[geometry]") {
  for (bool internal : {false, true}) {
    INFO("internal = " << internal);
    const auto g = gear_pair_geometry(helical(21, 99, 10, 7.5, internal));
    CHECK(g.working_pressure_angle == Approx(g.transverse_pressure_angle).epsilon(1e-12));
    CHECK(g.working_radius1 == Approx(g.reference_radius1).epsilon(1e-12));
    CHECK(g.working_radius2 == Approx(g.reference_radius2).epsilon(1e-12));
    CHECK(g.center_distance == Approx(g.reference_center_distance).epsilon(1e-12));
  }
}

TEST_CASE("radii and contact ratio of a standard spur pair", "[geometry]") {
  const auto g = gear_pair_geometry(spur(20, 20));
  CHECK(g.reference_radius1 / kMm == Approx(10.0));
  CHECK(g.base_radius1 / kMm == Approx(9.396926).epsilon(1e-6));
  CHECK(g.tip_radius1 / kMm == Approx(11.0));
  CHECK(g.tip_radius2 / kMm == Approx(11.0));
  // eps = [2 sqrt(11^2 - 9.396926^2) - 20 sin 20] / (pi cos 20), in mm.
  const double rb = 10 * std::cos(20 * kDeg);
  const double eps =
      (2 * std::sqrt(121 - rb * rb) - 20 * std::sin(20 * kDeg)) / (kPi * std::cos(20 * kDeg));
  CHECK(g.transverse_contact_ratio == Approx(eps).epsilon(1e-12));
  CHECK(g.transverse_contact_ratio == Approx(1.557).margin(5e-4));
  CHECK(g.overlap_ratio == 0.0);
}

TEST_CASE("contact ratio of an internal spur pair", "[geometry]") {
  auto in = spur(20, 60);
  in.internal = true;
  const auto g = gear_pair_geometry(in);
  CHECK(g.reference_center_distance / kMm == Approx(20.0));
  CHECK(g.tip_radius2 / kMm == Approx(29.0));  // inner tip: r2 - m_n
  // [sqrt(11^2 - rb1^2) - sqrt(29^2 - rb2^2) + 20 sin 20] / (pi cos 20) = 1.94966
  CHECK(g.transverse_contact_ratio == Approx(1.9496623).epsilon(1e-7));
  CHECK(g.working_radius2 - g.working_radius1 == Approx(g.center_distance).epsilon(1e-12));
}

TEST_CASE("overlap ratio of a helical pair", "[geometry]") {
  auto in = helical(22, 88, 5, 14);
  in.face_width = 0.1;
  const auto g = gear_pair_geometry(in);
  CHECK(g.overlap_ratio == Approx(100 * std::sin(14 * kDeg) / (kPi * 5)).epsilon(1e-12));
  CHECK(g.total_contact_ratio == Approx(g.transverse_contact_ratio + g.overlap_ratio));
}

TEST_CASE("profile-shifted pairs (KHK technical reference examples)", "[geometry]") {
  // External: m = 3, z = 12/24, x = 0.6/0.36 -> alpha_w = 26.0886 deg, a_w = 56.4999 mm.
  auto ext = spur(12, 24, 3);
  ext.x1 = 0.6;
  ext.x2 = 0.36;
  const auto ge = gear_pair_geometry(ext);
  CHECK(ge.working_pressure_angle / kDeg == Approx(26.0886).margin(1e-4));
  CHECK(ge.center_distance / kMm == Approx(56.4999).margin(1e-4));
  CHECK(ge.tip_radius1 / kMm == Approx(18 + 3 * 1.6));
  CHECK(ge.working_radius1 + ge.working_radius2 == Approx(ge.center_distance).epsilon(1e-12));

  // Internal: m = 3, z = 16/24, KHK x2 = +0.516 (= -0.516 in the ISO 21771 sign used here)
  // -> inv alpha_w = 0.061857, alpha_w = 31.3209 deg, a_w = 13.2000 mm.
  auto inn = spur(16, 24, 3);
  inn.internal = true;
  inn.x2 = -0.516;
  const auto gi = gear_pair_geometry(inn);
  CHECK(involute(gi.working_pressure_angle) == Approx(0.061857).margin(1e-6));
  CHECK(gi.working_pressure_angle / kDeg == Approx(31.3209).margin(1e-4));
  CHECK(gi.center_distance / kMm == Approx(13.2000).margin(1e-4));
  CHECK(gi.tip_radius2 / kMm == Approx(36 - 3 * (1 - 0.516)));  // r2 - m_n (1 + x2)
}

TEST_CASE("given centre distance sets the working pressure angle", "[geometry]") {
  auto in = spur(20, 40);
  in.center_distance = 30.5 * kMm;  // a = 30 mm
  const auto g = gear_pair_geometry(in);
  CHECK(g.center_distance == in.center_distance);
  CHECK(std::cos(g.working_pressure_angle) == Approx(30 * std::cos(20 * kDeg) / 30.5));
  CHECK(g.working_radius1 / kMm == Approx(30.5 / 3));
  CHECK(g.working_radius2 / kMm == Approx(2 * 30.5 / 3));
}

TEST_CASE("ISO 6336-1 single and mesh stiffness of spur pairs", "[geometry][stiffness]") {
  // z = 20/40, x = 0: q' = 0.04723 + 0.15551/20 + 0.25791/40 = 0.06145325 mm um/N,
  // C_M C_R C_B = 0.8 * 1 * 0.975.
  const auto g = gear_pair_geometry(spur(20, 40));
  CHECK(g.theoretical_single_stiffness == Approx(kNmmUm / 0.06145325).epsilon(1e-12));
  CHECK(g.single_stiffness == Approx(0.8 * 0.975 / 0.06145325 * kNmmUm).epsilon(1e-12));
  CHECK(g.single_stiffness / kNmmUm == Approx(12.6926).margin(1e-4));
  CHECK(g.mesh_stiffness_per_width ==
        Approx(g.single_stiffness * (0.75 * g.transverse_contact_ratio + 0.25)));
  CHECK(g.mesh_stiffness == Approx(g.mesh_stiffness_per_width * 0.02));

  // Typical steel values for standard spur pairs.
  for (auto [z1, z2] : {std::pair{20, 40}, {25, 50}, {30, 60}, {20, 60}}) {
    INFO("z = " << z1 << "/" << z2);
    const auto s = gear_pair_geometry(spur(z1, z2, 4));
    CHECK(s.single_stiffness / kNmmUm > 12);
    CHECK(s.single_stiffness / kNmmUm < 16);
    CHECK(s.mesh_stiffness_per_width / kNmmUm > 17);
    CHECK(s.mesh_stiffness_per_width / kNmmUm < 22);
  }
}

TEST_CASE("ISO 6336-1 flexibility with profile shift and internal gears", "[geometry][stiffness]") {
  // External 20/40, x1 = 0.3, x2 = -0.1: q' = 0.05909215 (all nine terms by hand).
  auto ext = spur(20, 40);
  ext.x1 = 0.3;
  ext.x2 = -0.1;
  CHECK(gear_pair_geometry(ext).theoretical_single_stiffness ==
        Approx(kNmmUm / 0.05909215).epsilon(1e-12));
  // Internal 20/60, x1 = 0.2, x2 = -0.1, z_n2 = infinity: q' = 0.0529929.
  auto inn = spur(20, 60);
  inn.internal = true;
  inn.x1 = 0.2;
  inn.x2 = -0.1;
  CHECK(gear_pair_geometry(inn).theoretical_single_stiffness ==
        Approx(kNmmUm / 0.0529929).epsilon(1e-12));
}

TEST_CASE("C_B follows pressure angle and dedendum", "[geometry][stiffness]") {
  // Spur q' does not depend on alpha_n, so c' scales with C_B only.
  const double c20 = gear_pair_geometry(spur(20, 40)).single_stiffness;
  auto in = spur(20, 40);
  in.pressure_angle = 25 * kDeg;  // C_B factor 1 - 0.02 (20 - 25) = 1.1
  CHECK(gear_pair_geometry(in).single_stiffness / c20 == Approx(1.1).epsilon(1e-12));
  in = spur(20, 40);
  in.dedendum_coefficient = 1.2;  // C_B = 1 instead of 0.975
  CHECK(gear_pair_geometry(in).single_stiffness / c20 == Approx(1 / 0.975).epsilon(1e-12));
}

TEST_CASE("helical stiffness: cos(beta) in c', linear in face width", "[geometry][stiffness]") {
  // z = 20/40, beta = 15 deg: sin beta_b = sin 15 cos 20, z_n = 22.00728, 44.01456,
  // q' = 0.0601559486, c' = 0.8 * 0.975 * cos 15 / q' = 12.52448 N/(mm um).
  auto in = helical(20, 40, 1, 15);
  const auto g = gear_pair_geometry(in);
  CHECK(g.theoretical_single_stiffness == Approx(kNmmUm / 0.0601559486).epsilon(1e-9));
  CHECK(g.single_stiffness / g.theoretical_single_stiffness ==
        Approx(0.8 * 0.975 * std::cos(15 * kDeg)).epsilon(1e-12));
  CHECK(g.single_stiffness / kNmmUm == Approx(12.52448).margin(1e-5));

  in.face_width *= 2;
  const auto g2 = gear_pair_geometry(in);
  CHECK(g2.mesh_stiffness_per_width == Approx(g.mesh_stiffness_per_width).epsilon(1e-14));
  CHECK(g2.mesh_stiffness == Approx(2 * g.mesh_stiffness).epsilon(1e-14));
  CHECK(g2.overlap_ratio == Approx(2 * g.overlap_ratio));
}

TEST_CASE("invalid gear pairs are rejected with a reason", "[geometry][errors]") {
  auto in = spur(2, 40);
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("gear 1 has 2 teeth"));
  in = spur(20, 1);
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("gear 2 has 1 teeth"));
  in = spur(40, 40);
  in.internal = true;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("more teeth than the pinion"));

  in = spur(20, 40);
  in.normal_module = 0;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("normal module must be positive"));
  in = spur(20, 40);
  in.face_width = -0.01;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("face width must be positive (got -0.01"));
  in = spur(20, 40);
  in.face_width = std::nan("");
  REQUIRE_THROWS_AS(gear_pair_geometry(in), std::invalid_argument);

  in = spur(20, 40);
  in.pressure_angle = 0;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("pressure angle 0 deg is outside"));
  in.pressure_angle = 50 * kDeg;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("pressure angle 50 deg is outside"));
  in = helical(20, 40, 1, -60);
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("helix angle -60 deg is too large"));

  in = spur(20, 40);
  in.center_distance = 28 * kMm;  // rb1 + rb2 = 28.19 mm
  REQUIRE_THROWS_WITH(gear_pair_geometry(in),
                      Contains("centre distance 0.028 m is smaller than the sum of base radii"));
  in = spur(20, 60);
  in.internal = true;
  in.center_distance = 18 * kMm;  // rb2 - rb1 = 18.79 mm
  REQUIRE_THROWS_WITH(gear_pair_geometry(in),
                      Contains("smaller than the difference of base radii"));
  in = spur(20, 40);
  in.center_distance = -0.03;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("centre distance must be positive"));

  in = spur(20, 20);
  in.x1 = in.x2 = -0.5;  // x1 + x2 below -(z1 + z2) inv(20 deg) / (2 tan 20) = -0.819
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("too negative for z1 = 20, z2 = 20"));
  in = spur(20, 40);
  in.x1 = -1.7;  // r_a1 = 9.3 mm < r_b1 = 9.397 mm
  in.center_distance = 30 * kMm;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("tip radius of gear 1"));

  in = spur(20, 20);
  in.center_distance = 21 * kMm;  // pulled 1 mm apart: eps_alpha = 0.70007
  REQUIRE_THROWS_WITH(gear_pair_geometry(in),
                      Contains("contact ratio 0.7001 < 1: the gears cannot mesh continuously"));
}

TEST_CASE("ISO 6336-1 stiffness does not depend on which gear is listed first",
          "[geometry][stiffness]") {
  // ISO 6336-1 numbers the pinion 1 and q' weighs 1/z_n1 and 1/z_n2 differently (0.15551 vs
  // 0.25791): the h1-h2 mesh of cases/wtg-1.5mw lists its wheel (82 teeth) first and came out
  // 5 % soft. z = 23/82, beta = 14 deg, x = 0.2/-0.1: the same c' in either order.
  auto pinion_first = helical(23, 82, 10, 14);
  pinion_first.x1 = 0.2, pinion_first.x2 = -0.1;
  auto wheel_first = helical(82, 23, 10, 14);
  wheel_first.x1 = -0.1, wheel_first.x2 = 0.2;
  const auto p = gear_pair_geometry(pinion_first);
  const auto w = gear_pair_geometry(wheel_first);
  CHECK(w.theoretical_single_stiffness == Approx(p.theoretical_single_stiffness).epsilon(1e-14));
  CHECK(w.mesh_stiffness == Approx(p.mesh_stiffness).epsilon(1e-14));
  CHECK(w.transverse_contact_ratio == Approx(p.transverse_contact_ratio).epsilon(1e-14));
  // By hand, spur 23/82 and x = 0: q' = 0.04723 + 0.15551/23 + 0.25791/82 = 0.0571365 mm um/N
  // (the swapped evaluation, 0.04723 + 0.15551/82 + 0.25791/23, gives 0.0603399: 5.3 % soft).
  CHECK(gear_pair_geometry(spur(82, 23)).theoretical_single_stiffness ==
        Approx(kNmmUm / (0.04723 + 0.15551 / 23 + 0.25791 / 82)).epsilon(1e-12));
}
