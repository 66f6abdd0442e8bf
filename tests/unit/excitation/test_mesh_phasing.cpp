// Planetary mesh phasing (src/excitation/mesh_phasing.hpp).
#include <catch2/catch.hpp>

#include "core/types.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "excitation/mesh_phasing.hpp"

using namespace hygear::excitation;
using Catch::Contains;

using hygear::kPi;

namespace {

std::vector<double> equally_spaced(int n) {
  std::vector<double> psi;
  for (int i = 0; i < n; ++i) psi.push_back(2 * kPi * i / n);
  return psi;
}

// Distance between two phases on the unit circle of mesh periods.
double circular_distance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1 - d);
}

}  // namespace

TEST_CASE("the NREL GRC stage 21/39/99 with 3 equally spaced planets meshes in phase",
          "[excitation][phasing]") {
  const PlanetPhases p = planet_mesh_phases(21, 99, 39, equally_spaced(3));
  REQUIRE(p.sun_planet.size() == 3);
  REQUIRE(p.ring_planet.size() == 3);
  for (int n = 0; n < 3; ++n) {
    INFO("planet " << n + 1);  // 21 n / 3 = 7 n and 99 n / 3 = 33 n are whole
    CHECK(p.sun_planet[n] == 0.0);
    CHECK(p.ring_planet[n] == 0.0);
  }
  CHECK(p.ring_sun == 0.0);  // odd planet tooth count
}

TEST_CASE("sun 19, ring 83 with 3 equally spaced planets meshes sequentially in thirds",
          "[excitation][phasing]") {
  // (19 + 83) / 3 = 34: assemblable. 19/3 = 6 + 1/3, 38/3 = 12 + 2/3; -83/3 = -28 + 1/3.
  const PlanetPhases p = planet_mesh_phases(19, 83, 32, equally_spaced(3));
  CHECK(p.sun_planet[0] == 0.0);
  CHECK(p.sun_planet[1] == Approx(1.0 / 3).epsilon(1e-12));
  CHECK(p.sun_planet[2] == Approx(2.0 / 3).epsilon(1e-12));
  CHECK(p.ring_planet[0] == 0.0);
  CHECK(p.ring_planet[1] == Approx(1.0 / 3).epsilon(1e-12));
  CHECK(p.ring_planet[2] == Approx(2.0 / 3).epsilon(1e-12));
  CHECK(p.ring_sun == 0.5);  // even planet tooth count
}

TEST_CASE("sun 20, ring 80 with 4 planets is in phase and sun 18, ring 52 with 5 is not",
          "[excitation][phasing]") {
  // (20 + 80) / 4 = 25; 20 n / 4 = 5 n whole.
  const PlanetPhases a = planet_mesh_phases(20, 80, 30, equally_spaced(4));
  for (double g : a.sun_planet) CHECK(g == 0.0);
  for (double g : a.ring_planet) CHECK(g == 0.0);
  // (18 + 52) / 5 = 14; 18 n / 5 = 3.6 n -> 0, 0.6, 0.2, 0.8, 0.4 (counter-phase).
  const PlanetPhases b = planet_mesh_phases(18, 52, 17, equally_spaced(5));
  const double expected[] = {0, 0.6, 0.2, 0.8, 0.4};
  for (int n = 0; n < 5; ++n) {
    INFO("planet " << n + 1);
    CHECK(b.sun_planet[n] == Approx(expected[n]).margin(1e-12));
    CHECK(b.ring_planet[n] == Approx(expected[n]).margin(1e-12));
  }
}

TEST_CASE("under the assembly condition the sun and ring mesh phases of each planet agree",
          "[excitation][phasing]") {
  // Diametrically opposed ("X") 4-planet layout of 18/52: (18 + 52) / 4 = 17.5 is not whole, so
  // the planets sit on whole multiples of 2 pi / 70 nearest to equal spacing: 0, 18, 35, 53.
  const std::vector<double> psi = {0, 2 * kPi * 18 / 70, 2 * kPi * 35 / 70, 2 * kPi * 53 / 70};
  const PlanetPhases p = planet_mesh_phases(18, 52, 17, psi);
  // By hand: 18 * 18 / 70 = 4.628571..., 18 * 35 / 70 = 9, 18 * 53 / 70 = 13.628571...
  CHECK(p.sun_planet[1] == Approx(0.6285714285714).epsilon(1e-10));
  CHECK(p.sun_planet[2] == 0.0);
  CHECK(p.sun_planet[3] == Approx(0.6285714285714).epsilon(1e-10));
  for (int n = 0; n < 4; ++n) {
    INFO("planet " << n + 1);
    CHECK(circular_distance(p.sun_planet[n], p.ring_planet[n]) < 1e-12);
  }
  // Many tooth counts and planet positions, planet 1 off zero.
  for (int zs : {13, 19, 21, 24, 31})
    for (int zr : {61, 83, 99, 100})
      for (int tick : {1, 5, 17, 29}) {
        const double dpsi = 2 * kPi * tick / (zs + zr);
        const PlanetPhases q = planet_mesh_phases(zs, zr, (zr - zs) / 2, {0.3, 0.3 + dpsi});
        INFO("zs " << zs << " zr " << zr << " tick " << tick);
        CHECK(q.sun_planet[0] == 0.0);
        CHECK(circular_distance(q.sun_planet[1], q.ring_planet[1]) < 1e-9);
        const double x = zs * static_cast<double>(tick) / (zs + zr);
        CHECK(circular_distance(q.sun_planet[1], x - std::floor(x)) < 1e-9);
      }
}

TEST_CASE("phases lie in 0 <= gamma < 1 and follow the sign convention of the header",
          "[excitation][phasing]") {
  // One planet a quarter sun pitch ahead (allowed by ring 100 + sun 20 = 120 ticks of 3 deg).
  const double psi = 2 * kPi / 120;  // 1 tick
  const PlanetPhases p = planet_mesh_phases(20, 100, 40, {0, psi});
  CHECK(p.sun_planet[1] == Approx(20.0 / 120).epsilon(1e-12));        // +Z_s psi / 2 pi
  CHECK(p.ring_planet[1] == Approx(1 - 100.0 / 120).epsilon(1e-12));  // frac(-Z_r psi / 2 pi)
  // Reversed relative rotation: pass -psi, the phases become 1 - gamma.
  const PlanetPhases r = planet_mesh_phases(20, 100, 40, {0, -psi});
  CHECK(r.sun_planet[1] == Approx(1 - 20.0 / 120).epsilon(1e-12));
  for (double g : {p.sun_planet[1], p.ring_planet[1], r.sun_planet[1], r.ring_planet[1]}) {
    CHECK(g >= 0.0);
    CHECK(g < 1.0);
  }
}

TEST_CASE("the ring-sun phase is 0 for odd and 1/2 for even planet teeth unless overridden",
          "[excitation][phasing]") {
  CHECK(standard_ring_sun_phase(39) == 0.0);
  CHECK(standard_ring_sun_phase(32) == 0.5);
  CHECK(planet_mesh_phases(21, 99, 39, {0}).ring_sun == 0.0);
  CHECK(planet_mesh_phases(21, 99, 39, {0}, 0.25).ring_sun == 0.25);
  CHECK(planet_mesh_phases(21, 99, 39, {0}, 1.75).ring_sun == Approx(0.75));
  CHECK(planet_mesh_phases(21, 99, 39, {0}, -0.25).ring_sun == Approx(0.75));
  CHECK(planet_mesh_phases(21, 99, 39, {0}, 1.0).ring_sun == 0.0);
}

TEST_CASE("mesh phasing rejects invalid tooth counts, angles and unassemblable planets",
          "[excitation][phasing]") {
  // (19 + 83) / 4 = 25.5: a planet at 90 deg cannot be assembled.
  REQUIRE_THROWS_WITH(planet_mesh_phases(19, 83, 32, equally_spaced(4)),
                      Contains("planet 2") && Contains("25.5"));
  REQUIRE_THROWS_WITH(planet_mesh_phases(0, 83, 32, {0}), Contains("sun 0"));
  REQUIRE_THROWS_WITH(planet_mesh_phases(19, 83, -1, {0}), Contains("planet -1"));
  REQUIRE_THROWS_WITH(planet_mesh_phases(19, 83, 32, {}), Contains("at least one planet"));
  REQUIRE_THROWS_WITH(planet_mesh_phases(19, 83, 32, {0, std::nan("")}),
                      Contains("planet 2 angle is not finite"));
  REQUIRE_THROWS_AS(planet_mesh_phases(19, 83, 32, {0}, INFINITY), std::invalid_argument);
  REQUIRE_THROWS_AS(standard_ring_sun_phase(0), std::invalid_argument);
  CHECK(satisfies_assembly_condition(21, 99, 2 * kPi / 3));
  CHECK_FALSE(satisfies_assembly_condition(19, 83, kPi / 2));
}
