// Tip tooth thickness (ISO 21771) and the pointed-teeth and finiteness checks of the pair.
#include <catch2/catch.hpp>

#include "core/types.hpp"

#include <cmath>

#include "geometry/gear_pair.hpp"

using namespace hygear::geometry;
using Catch::Contains;

using hygear::kPi;

namespace {

constexpr double kAlpha = 20 * kPi / 180;

GearPairInput spur_mm(int z1, int z2) {
  GearPairInput in;
  in.z1 = z1, in.z2 = z2;
  in.normal_module = 1e-3;
  in.pressure_angle = kAlpha;
  in.face_width = 20e-3;
  return in;
}

GearPairField blamed(const GearPairInput& in) {
  try {
    (void)gear_pair_geometry(in);
  } catch (const GearPairError& e) {
    return e.field();
  }
  FAIL("no GearPairError");
  return GearPairField::Teeth;
}

}  // namespace

TEST_CASE("tip thickness of a standard 20-tooth spur gear is 0.695 modules", "[geometry]") {
  // d = 20 m, d_a = 22 m, d_b = d cos 20 deg: s_a = d_a (pi/40 + inv 20 deg - inv alpha_a).
  const double m = 1e-3, r = 10 * m, ra = 11 * m, rb = r * std::cos(kAlpha);
  const double aa = std::acos(rb / ra);
  const auto inv = [](double a) { return std::tan(a) - a; };
  const double expected = 2 * ra * (kPi / 40 + inv(kAlpha) - inv(aa));
  CHECK(expected == Approx(0.695e-3).margin(0.001e-3));
  CHECK(tip_tooth_thickness(20, 0.0, kAlpha, kAlpha, rb, ra, false) == Approx(expected));
  // A positive shift thickens the reference tooth but raises the tip: thinner tip.
  const double ra_shifted = ra + 0.5 * m;
  CHECK(tip_tooth_thickness(20, 0.5, kAlpha, kAlpha, rb, ra_shifted, false) < expected);
}

TEST_CASE("an internal gear's tooth thins towards its inner tip", "[geometry]") {
  const double m = 1e-3, r = 30 * m, rb = r * std::cos(kAlpha);
  const double at_reference = tip_tooth_thickness(60, 0.0, kAlpha, kAlpha, rb, r, true);
  CHECK(at_reference == Approx(2 * r * kPi / 120));  // s = pi m / 2 on the reference circle
  CHECK(tip_tooth_thickness(60, 0.0, kAlpha, kAlpha, rb, r - m, true) < at_reference);
}

TEST_CASE("pointed teeth are blamed on the shift of the pointed gear", "[geometry]") {
  GearPairInput in = spur_mm(20, 20);
  in.center_distance = 20.5e-3;  // shifts then only move the tips
  in.x2 = 1.5;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("gear 2 has pointed teeth"));
  CHECK(blamed(in) == GearPairField::ProfileShift2);
  in.x2 = 0, in.x1 = 1.5;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("gear 1 has pointed teeth"));
  CHECK(blamed(in) == GearPairField::ProfileShift1);
  in.center_distance = 0, in.x1 = 0.3;  // a moderate shift keeps a land on the tip
  CHECK_NOTHROW(gear_pair_geometry(in));
}

TEST_CASE("an overflowing stiffness is blamed on the face width", "[geometry]") {
  GearPairInput in = spur_mm(20, 40);
  in.face_width = 1e300;
  REQUIRE_THROWS_WITH(gear_pair_geometry(in), Contains("face width is too large"));
  CHECK(blamed(in) == GearPairField::FaceWidth);
}
