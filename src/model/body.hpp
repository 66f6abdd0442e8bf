#pragma once
// A rigid body of the lumped model: gear, carrier or any other inertia.
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace hygear {

/// The part a body plays; planetary roles drive mode classification (Lin & Parker 1999).
/// ShaftNode: a node of an FE shaft line that is not a gear (bearing seat, added mass,
/// intermediate node); it carries the bending rotations rx, ry even in DOF sets without them.
/// Housing: the body standing for a housing superelement (its DOFs are the superelement's).
enum class BodyRole { Sun, Ring, Carrier, Planet, Gear, Other, ShaftNode, Housing };
const char* body_role_name(BodyRole role);

/// Eccentricity of a gear's pitch circle about its axis of rotation; it turns with the body.
struct Runout {
  double amplitude = 0;  ///< [m]
  double phase = 0;      ///< angle of the offset at zero rotation, in the body frame [rad]
};

/// Form errors of a ring gear's teeth in its own frame: out-of-roundness (harmonics of the
/// pitch radius, outward positive) and per-tooth errors along the line of action (> 0 opens
/// the mesh), seen by each ring-planet mesh at the ring angle of its contact.
struct RingFormError {
  std::vector<int> orders;                 ///< harmonic k of dr(theta) = a cos(k theta + phi)
  std::vector<double> amplitudes, phases;  ///< a [m], phi [rad]
  std::vector<double> tooth_errors;        ///< one per ring tooth, tooth j at 2 pi j / z [m]
  bool any() const { return !orders.empty() || !tooth_errors.empty(); }
};

struct Body {
  std::string name;
  BodyRole role = BodyRole::Other;
  double mass = 0;                ///< [kg]
  double polar_inertia = 0;       ///< about the gear axis [kg m^2]
  double transverse_inertia = 0;  ///< about a diameter (full DOF set only) [kg m^2]
  bool fixed = false;             ///< grounded: carries no DOFs (e.g. a rigid ring)
  double base_radius = 0;         ///< [m] (0 for a carrier)
  int teeth = 0;                  ///< 0 when the case gives no tooth data
  double axial_position = 0;      ///< z of the body centre [m]

  // Planetary bookkeeping (-1 when not part of a stage).
  int stage = -1;
  int planet_index = -1;  ///< 0-based planet number within its stage

  /// Mounting (position) error of the body centre in its local frame [m]; for planets the
  /// carrier frame (radial, tangential, axial), so it turns with the carrier.
  Vec3 position_error = Vec3::Zero();
  Runout runout;
  RingFormError ring_form;  ///< a ring gear's form errors (empty otherwise)

  /// Quantities derived from geometry rather than given ("mass", "inertia", ...).
  std::vector<std::string> derived;
};

}  // namespace hygear
