#pragma once
// Small planetary models shared by the static and assembly tests, as YAML text.
// lin_parker_loaded(): the Lin & Parker (1999) example (planar) with the carrier driven and the
// sun as output, ring held by its torsional support. Sun support and DOF set are parameters.
// lin_parker_fe_ring(): a flexible_rings entry for its ring (used with model.ring=fe).
#include <cmath>
#include <sstream>
#include <string>

#include "core/types.hpp"

namespace hygear::test {

inline std::string lin_parker_loaded(bool floating_sun, const std::string& dof_set = "planar",
                                     const std::string& planet_extra = "") {
  std::string y = R"(name: lp-loaded
model: {dof_set: )" +
                  dof_set + R"(}
bodies:
  - {name: carrier, mass: 5.43, inertia: 0.049153582}
  - {name: ring, mass: 2.35, inertia: 0.05671875, base_radius: 0.1375}
  - {name: sun, mass: 0.4, inertia: 5.840910e-4, base_radius: 0.0387}
planetary_stages:
  - name: stage
    sun: sun
    ring: ring
    carrier: carrier
    carrier_radius: 0.0884
    pressure_angle_deg: 24.6
    face_width: 0.02
    planets: {count: 3, mass: 0.66, inertia: 1.5341637e-3, base_radius: 0.05015)" +
                  planet_extra + R"(}
    sun_planet: {stiffness: 5.0e8}
    ring_planet: {stiffness: 5.0e8}
    planet_bearing: {radial: 1.0e8, axial: 1.0e8, tilt: 1.0e5}
bearings:
  - {name: carrier-bearing, body: carrier, radial: 1.0e8, axial: 1.0e8, tilt: 1.0e5}
  - {name: ring-support, body: ring, radial: 1.0e8, axial: 1.0e8, tilt: 1.0e5, torsion: 1.890625e7}
)";
  if (!floating_sun)
    y += "  - {name: sun-bearing, body: sun, radial: 1.0e8, axial: 1.0e8}\n";
  else
    y += "  - {name: sun-axial, body: sun, axial: 1.0e8}\n";
  y += R"(loads:
  input: {body: carrier, torque: 500.0, speed_rpm: 100}
  output: {body: sun}
)";
  return y;
}

// A thin square-section ring with the rigid ring's mass m and polar inertia J:
// m = 2 pi R a^2 rho and J = m (R^2 + a^2 / 12) (rotary inertia of the section included).
struct EquivalentRing {
  double radius, side;
};
inline EquivalentRing equivalent_ring(double m, double J, double rho) {
  double R = std::sqrt(J / m), a2 = 0;
  for (int i = 0; i < 50; ++i) {
    a2 = m / (2 * kPi * R * rho);
    R = std::sqrt(J / m - a2 / 12);
  }
  return {R, std::sqrt(a2)};
}

// flexible_rings entry for the Lin & Parker ring (m 2.35 kg, J 0.05671875 kg m^2): six supports
// at the radius where isotropic springs give the rigid ring's 1e8 N/m and 1.890625e7 N m/rad,
// N k = k_trans and N k r_s^2 = k_tors.
inline std::string lin_parker_fe_ring(double youngs, int elements) {
  const double rho = 7850;
  const EquivalentRing r = equivalent_ring(2.35, 0.05671875, rho);
  const double k = 1e8 / 6, rs = std::sqrt(1.890625e7 / 1e8);
  std::ostringstream y;
  y.precision(17);
  y << "flexible_rings:\n  - body: ring\n    radius: " << r.radius
    << "\n    rim_thickness: " << r.side << "\n    face_width: " << r.side
    << "\n    youngs_modulus: " << youngs << "\n    density: " << rho
    << "\n    elements: " << elements << "\n    supports: {count: 6, radius: " << rs
    << ", radial: " << k << ", tangential: " << k << "}\n";
  return y.str();
}

}  // namespace hygear::test
