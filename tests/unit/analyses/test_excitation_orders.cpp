// Excitation orders (mesh harmonics, shaft rotations) against hand values, and Parker's (2000)
// planet-phasing rule for which mode types a planet-mesh harmonic can excite.
#include <catch2/catch.hpp>

#include "analyses/excitation_orders.hpp"
#include "support/case_text.hpp"

using namespace hygear;

namespace {

// A fixed-ring stage, carrier driven at 60 rpm, N equally spaced planets.
std::string stage_case(int zs, int zp, int zr, int planets) {
  return R"(name: phasing
model: {dof_set: planar}
bodies:
  - {name: carrier, mass: 50, inertia: 2}
  - {name: ring, fixed: true}
  - {name: sun}
planetary_stages:
  - name: st
    sun: sun
    ring: ring
    carrier: carrier
    teeth: {sun: )" +
         std::to_string(zs) + ", planet: " + std::to_string(zp) + ", ring: " + std::to_string(zr) +
         R"(}
    normal_module: 0.005
    face_width: 0.05
    planets: {count: )" +
         std::to_string(planets) + R"(}
    planet_bearing: {radial: 1.0e9}
bearings:
  - {name: carrier-bearing, body: carrier, radial: 1.0e9}
  - {name: sun-bearing, body: sun, radial: 1.0e8}
loads:
  input: {body: carrier, torque: 1000, speed_rpm: 60}
  output: {body: sun}
)";
}

const ExcitationOrder& find(const std::vector<ExcitationOrder>& orders, const std::string& label) {
  for (const ExcitationOrder& o : orders)
    if (o.label() == label) return o;
  FAIL("no order " << label);
  return orders.front();
}

}  // namespace

TEST_CASE("a fixed-ring stage's mesh and shaft orders", "[analyses][campbell]") {
  io::Case c = test::case_from_yaml(stage_case(20, 25, 70, 3));
  const GearSystem system(std::move(c.model));
  const std::vector<ExcitationOrder> orders = excitation_orders(system);
  // 3 harmonics of one planet-mesh order (all six meshes tooth-pass at z_r n_c), carrier and
  // sun rotations; the planets are left out.
  REQUIRE(orders.size() == 5);
  const ExcitationOrder& mesh = find(orders, "st planet mesh x1");
  CHECK(mesh.sources.size() == 6);
  CHECK(mesh.frequency_hz(60) == Approx(70.0).epsilon(1e-12));  // z_r n_c / 60
  CHECK(find(orders, "st planet mesh x3").frequency_hz(60) == Approx(210.0).epsilon(1e-12));
  CHECK(find(orders, "carrier rotation x1").frequency_hz(60) == Approx(1.0).epsilon(1e-12));
  // Sun: n_c (1 + z_r / z_s) = 4.5 x the carrier.
  CHECK(find(orders, "sun rotation x1").frequency_hz(60) == Approx(4.5).epsilon(1e-12));
}

TEST_CASE("planet phasing: which mode types a planet-mesh harmonic excites",
          "[analyses][campbell]") {
  SECTION("three planets, z_s = 20: harmonics 1, 2 translational, 3 rotational") {
    io::Case c = test::case_from_yaml(stage_case(20, 25, 70, 3));
    const GearSystem system(std::move(c.model));
    const auto orders = excitation_orders(system);
    for (const char* l : {"st planet mesh x1", "st planet mesh x2"}) {
      INFO(l);
      CHECK(find(orders, l).can_excite("translational"));
      CHECK_FALSE(find(orders, l).can_excite("rotational"));
      CHECK_FALSE(find(orders, l).can_excite("planet"));
    }
    CHECK(find(orders, "st planet mesh x3").can_excite("rotational"));
    CHECK_FALSE(find(orders, "st planet mesh x3").can_excite("translational"));
    CHECK(find(orders, "st planet mesh x1").can_excite("other"));  // coupled modes: no rule
  }
  SECTION("four planets, z_s = 21: 21 = 1, 42 = 2, 63 = 3, 84 = 0 (mod 4)") {
    io::Case c = test::case_from_yaml(stage_case(21, 29, 79, 4));
    const GearSystem system(std::move(c.model));
    const auto orders = excitation_orders(system);
    CHECK(find(orders, "st planet mesh x1").excitable_types.front() == "translational");
    CHECK(find(orders, "st planet mesh x2").excitable_types.front() == "planet");
    CHECK(find(orders, "st planet mesh x3").excitable_types.front() == "translational");
    // The residue classes behind the types: n = +-1, +-2, +-1 (mod 4).
    CHECK(find(orders, "st planet mesh x1").residue == 1);
    CHECK(find(orders, "st planet mesh x2").residue == 2);
    CHECK(find(orders, "st planet mesh x3").residue == 1);
  }
  SECTION("five planets, z_s = 61: 61 = 1, 122 = 2, 183 = 3 = -2 (mod 5)") {
    io::Case c = test::case_from_yaml(stage_case(61, 19, 99, 5));
    const GearSystem system(std::move(c.model));
    const auto orders = excitation_orders(system);
    CHECK(find(orders, "st planet mesh x1").residue == 1);
    CHECK(find(orders, "st planet mesh x1").excitable_types.front() == "translational");
    CHECK(find(orders, "st planet mesh x2").residue == 2);
    CHECK(find(orders, "st planet mesh x2").excitable_types.front() == "planet");
    CHECK(find(orders, "st planet mesh x3").residue == 2);
    CHECK(find(orders, "st planet mesh x3").excitable_types.front() == "planet");
    CHECK(find(orders, "st planet mesh x1").stage == 0);
    CHECK(find(orders, "sun rotation x1").residue == -1);
  }
  SECTION("rotations and parallel meshes have no rule") {
    io::Case c = test::case_from_yaml(stage_case(20, 25, 70, 3));
    const GearSystem system(std::move(c.model));
    CHECK(find(excitation_orders(system), "sun rotation x1").excitable_types.empty());
  }
}

TEST_CASE("near resonances: mode groups within the tolerance, nearest first",
          "[analyses][campbell]") {
  io::Case c = test::case_from_yaml(stage_case(20, 25, 70, 3));
  const GearSystem system(std::move(c.model));
  const auto orders = excitation_orders(system);  // planet mesh 70 Hz at 60 rpm
  std::vector<ModeGroup> modes(4);
  modes[0].frequency_hz = 0;      // rigid-body: never reported
  modes[1].frequency_hz = 72.0;   // +2.9 % of x1
  modes[2].frequency_hz = 139.0;  // -0.7 % of x2 (140 Hz)
  modes[3].frequency_hz = 80.0;   // +14 %: out
  const auto near = near_resonances(modes, orders, 60, 0.05);
  REQUIRE(near.size() == 2);
  CHECK(near[0].mode == &modes[2]);
  CHECK(near[0].order->label() == "st planet mesh x2");
  CHECK(near[0].separation == Approx(-1.0 / 140).epsilon(1e-12));
  CHECK(near[1].mode == &modes[1]);
  CHECK(near[1].excitation_hz == Approx(70.0));
}
