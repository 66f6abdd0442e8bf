#pragma once
// A bearing (or any support spring) between a body and the ground or a second body.
#include <array>
#include <string>

namespace hygear {

/// Spring and damper values in the bearing frame, ordered as the body axes:
/// radial x, radial y [N/m], axial z [N/m], tilt about x, tilt about y, torsion about z [N m/rad].
using AxisValues = std::array<double, 6>;

struct Bearing {
  std::string name;
  int body = -1;           ///< supported body
  int other = -1;          ///< second body (e.g. the carrier for a planet bearing); -1 = ground
  AxisValues stiffness{};  ///< see AxisValues
  AxisValues damping{};    ///< [N s/m], [N m s/rad]
  double angle = 0;        ///< rotation of the bearing x axis from the body's local x [rad]
  /// Load-dependent radial stiffness of a rolling-element bearing: k = k_ref (F / F_ref)^(1/n)
  /// (Hertz: n = 3 for point contact, balls; n = 10 for line contact, rollers, from Palmgren's
  /// delta ~ F^0.9), linearised at the static radial load F (analyses/bearing_linearisation).
  /// stiffness[0], [1] hold k_ref until then. n = 0: constant stiffness.
  double law_exponent = 0;
  double law_reference_load = 0;  ///< F_ref [N]
};

}  // namespace hygear
