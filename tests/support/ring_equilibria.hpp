#pragma once
// Test support: the modes and static equilibria the FE-ring verifications compare, rigid ring
// against flexible rim: every mode of a small model (dense), the lowest `count` of a large one
// (shift-invert), or all by the dense solver (dense_modes); the equilibrium with the first carrier
// at an angle; equal load sharing.
#include <catch2/catch.hpp>

#include "analyses/modal_analysis.hpp"
#include "analyses/static_analysis.hpp"
#include "support/case_text.hpp"

namespace hygear::test {

inline ModalResult modes_of(const GearSystem& system, int count) {
  ModalSettings s;
  s.method = system.dofs().size() > 100 ? "shift-invert" : "dense";
  s.count = system.dofs().size() > 100 ? count : 0;
  return compute_modes(system, Configuration::initial(system.model()), s);
}

/// Every mode of a case by the dense solver (also of a model larger than modes_of's limit).
inline ModalResult dense_modes(io::Case c) {
  GearSystem system(std::move(c.model));
  ModalSettings s;
  s.method = "dense";
  return compute_modes(system, Configuration::initial(system.model()), s);
}

/// The same for YAML text with --set style overrides.
inline ModalResult dense_modes(const std::string& yaml,
                               const std::vector<std::string>& overrides = {}) {
  return dense_modes(case_from_yaml(yaml, overrides));
}

inline StaticState equilibrium(const GearSystem& system, double carrier_deg = 0) {
  Configuration config = Configuration::initial(system.model());
  config.carrier_angle[0] = carrier_deg * kPi / 180;
  return solve_static(system, config, system.body_rotations(0.0), StaticSettings{});
}

/// Three planets around a floating sun share exactly equally, whatever the ring (the sun's
/// equilibrium alone fixes the forces): at carrier 0 deg and 7.3 deg (between teeth), in contact.
inline void check_equal_sharing(const GearSystem& system) {
  for (const double angle : {0.0, 7.3}) {
    const StaticState s = equilibrium(system, angle);
    for (bool c : s.in_contact) REQUIRE(c);
    const StageSharing sh = stage_sharing(system.model(), 0, s);
    INFO("carrier " << angle << " deg");
    CHECK(sh.sun_planet == Approx(1.0).epsilon(1e-8));
    CHECK(sh.ring_planet == Approx(1.0).epsilon(1e-8));
  }
}

}  // namespace hygear::test
