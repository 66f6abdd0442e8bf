// Requirement (issue 10): the FE ring coupled at the moving planet contacts reproduces the
// rigid-ring model when it is very stiff (Lin & Parker 1999 frequencies and the static load
// sharing to 0.05 %), and a floating sun shares equally among three planets with any ring.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "analyses/gear_operator.hpp"
#include "analyses/modal_analysis.hpp"
#include "analyses/static_analysis.hpp"
#include "integrators/generalized_alpha.hpp"
#include "support/case_text.hpp"
#include "support/planetary_cases.hpp"
#include "support/ring_equilibria.hpp"
#include "support/transient_checks.hpp"

using namespace hygear;

TEST_CASE("a very stiff FE ring reproduces the rigid-ring Lin & Parker frequencies",
          "[ring][verification]") {
  const std::string base = test::read_file(test::source_path("cases/lin-parker-1999/case.yaml"));
  // E 1e6 times steel: the ring's own modes far above the gear modes (> 1 MHz).
  const std::string yaml = base + test::lin_parker_fe_ring(2e16, 144);
  const ModalResult rigid = test::dense_modes(yaml, {});
  const ModalResult fe = test::dense_modes(yaml, {"model.ring=fe"});
  REQUIRE(rigid.frequencies_hz.size() == 18);
  REQUIRE(fe.frequencies_hz.size() == 15 + 3 * 144);
  for (int m = 1; m < 18; ++m) {
    INFO("mode " << m + 1 << ": rigid " << rigid.frequencies_hz(m) << " Hz, FE "
                 << fe.frequencies_hz(m) << " Hz");
    CHECK(fe.frequencies_hz(m) == Approx(rigid.frequencies_hz(m)).epsilon(5e-4));
  }
  CHECK(fe.frequencies_hz(18) > 1e5);  // the first ring mode
  // Types and multiplicities as the rigid ring's (Lin & Parker).
  REQUIRE(fe.groups.size() >= rigid.groups.size());
  for (std::size_t g = 0; g < rigid.groups.size(); ++g) {
    INFO("group " << g + 1 << " at " << rigid.groups[g].frequency_hz << " Hz");
    CHECK(fe.groups[g].type == rigid.groups[g].type);
    CHECK(fe.groups[g].modes.size() == rigid.groups[g].modes.size());
  }
}

namespace {

std::string pin_error_planet1(double tangential) {
  return ", position_errors: [{tangential: " + std::to_string(tangential) + "}, {}, {}]";
}

StaticState equilibrium(const std::string& yaml, const std::vector<std::string>& overrides) {
  GearSystem system(test::case_from_yaml(yaml, overrides).model);
  return solve_static(system, Configuration::initial(system.model()), system.body_rotations(0.0),
                      StaticSettings{});
}

StageSharing sharing(const std::string& yaml, const std::vector<std::string>& overrides) {
  GearSystem system(test::case_from_yaml(yaml, overrides).model);
  const StaticState s = solve_static(system, Configuration::initial(system.model()),
                                     system.body_rotations(0.0), StaticSettings{});
  return stage_sharing(system.model(), 0, s);
}

}  // namespace

TEST_CASE("a very stiff FE ring reproduces the rigid ring's static load sharing",
          "[ring][verification]") {
  // Supported sun, a 20 um pin error on planet 1: unequal sharing that depends on every
  // stiffness in the train, the ring's supports included.
  const std::string yaml = test::lin_parker_loaded(false, "planar", pin_error_planet1(20e-6)) +
                           test::lin_parker_fe_ring(2e16, 144);
  const StaticState rigid = equilibrium(yaml, {});
  const StaticState fe = equilibrium(yaml, {"model.ring=fe"});
  const StageSharing sr = sharing(yaml, {}), sf = sharing(yaml, {"model.ring=fe"});
  REQUIRE(sr.sun_planet > 1.01);
  CHECK(sf.sun_planet == Approx(sr.sun_planet).epsilon(5e-4));
  CHECK(sf.ring_planet == Approx(sr.ring_planet).epsilon(5e-4));
  for (std::size_t m = 0; m < rigid.mesh_force.size(); ++m) {
    INFO("mesh " << m << ": rigid " << rigid.mesh_force[m] << " N, FE " << fe.mesh_force[m]);
    CHECK(fe.mesh_force[m] == Approx(rigid.mesh_force[m]).epsilon(5e-4));
  }
}

TEST_CASE("three planets around a floating sun share equally on any flexible ring",
          "[ring][verification]") {
  // The sun's equilibrium alone fixes three equal forces 120 degrees apart, whatever the ring:
  // steel at its real stiffness, on 4 or 5 supports (no symmetry with the planets), carrier
  // turned so that the contacts sit between nodes, with a pin error.
  for (const int supports : {4, 5})
    for (const double angle : {0.0, 7.3}) {
      INFO(supports << " supports, carrier at " << angle << " deg");
      std::string ring = test::lin_parker_fe_ring(2.06e11, 144);
      ring.replace(ring.find("count: 6"), 8, "count: " + std::to_string(supports));
      const std::string yaml =
          test::lin_parker_loaded(true, "planar", pin_error_planet1(15e-6)) + ring;
      GearSystem system(test::case_from_yaml(yaml, {"model.ring=fe"}).model);
      Configuration config = Configuration::initial(system.model());
      config.carrier_angle[0] = angle * kPi / 180;
      const StaticState s = solve_static(system, config, system.body_rotations(0.0), {});
      for (bool c : s.in_contact) REQUIRE(c);
      const StageSharing sh = stage_sharing(system.model(), 0, s);
      CHECK(sh.sun_planet == Approx(1.0).epsilon(1e-8));
      CHECK(sh.ring_planet == Approx(1.0).epsilon(1e-8));
    }
}

TEST_CASE("undamped, constant torque, moving contact on the FE ring: the energy does not drift",
          "[ring][verification]") {
  // E = 1/2 v.M v + 1/2 u.K(t) u - f.u with f the constant loads (input torque, output
  // reaction): for a contact moving periodically round the ring, dE/dt = 1/2 u.K'(t) u integrates
  // to zero over a period of K(t); the carrier turns once (the mesh contacts cross every ring
  // element of their third of the rim). The ring sits on a uniform foundation, so that K(t)
  // changes only by the discretisation (discrete supports would make the potential itself vary
  // with the carrier angle). Newmark average acceleration, contact kept, 1500 steps per
  // revolution. Measured: E(k T) wanders by ~1e-6 J (2e-5 of the strain energy: the free
  // vibration that the start excites trades energy with the contact's residual ripple) without a
  // trend: the least-squares drift over ten revolutions is 9e-10 J per revolution (1.4e-8 of the
  // strain energy).
  std::string ring = test::lin_parker_fe_ring(2.06e11, 144);
  const std::size_t sp = ring.find("    supports:");
  ring = ring.substr(0, sp) + "    foundation: {radial: 1.0e9, tangential: 1.0e9}\n";
  std::string yaml = test::lin_parker_loaded(false, "planar") + ring;
  yaml.replace(yaml.find("speed_rpm: 100"), 14, "speed_rpm: 600");
  const GearSystem system(test::case_from_yaml(yaml, {"model.ring=fe"}).model);
  const test::EnergyDrift e = test::energy_drift(system, 60.0 / 600, 1500, 10);
  test::check_energy(e, 1e-6, 1e-4);
}

TEST_CASE("the Newton-matrix strategies agree on a gearbox with an FE ring",
          "[ring][verification]") {
  // Moving contacts change the mesh DOFs: refactor looks slots up, low-rank updates a J0 of the
  // whole rim (and in its column-cache form the same), dense assembles J. 300 steps across
  // several element crossings at 6000 rpm of the carrier.
  std::string yaml =
      test::lin_parker_loaded(false, "planar") + test::lin_parker_fe_ring(2.06e11, 144);
  yaml.replace(yaml.find("speed_rpm: 100"), 14, "speed_rpm: 6000");
  GearSystem system(test::case_from_yaml(yaml, {"model.ring=fe"}).model);
  test::check_strategies_agree(system, {"refactor", "low-rank", "dense"}, 300, 2e-5, 1e-10);
}
