#pragma once
// A shaft tying two bodies on a common axis (e.g. sun-H1 on the low-speed shaft, H2-H3 on the
// middle shaft). Either explicit coupling springs, or a two-node Timoshenko beam built from the
// section; the beam form is the element the flexible-shaft FE model will reuse.
#include <optional>
#include <string>
#include <vector>

#include "model/bearing.hpp"

namespace hygear {

struct BeamSection {
  double length = 0;                ///< [m]
  double outer_diameter = 0;        ///< [m]
  double inner_diameter = 0;        ///< [m]
  double youngs_modulus = 2.06e11;  ///< [Pa]
  double shear_modulus = 7.9e10;    ///< [Pa]
  double density = 7850;            ///< [kg/m^3] (shaft mass is lumped half to each end)
};

/// A flexible (FE) shaft: a line of Timoshenko beam elements along the shafts' common axis
/// (doc/theory.md, "FE shafts"). Its nodes are bodies: a gear (or carrier) at its station is the
/// line's node there; every other node (bearing seat, coupling hub, brake disc, intermediate
/// node) is a BodyRole::ShaftNode body carrying its added mass and inertias. Each element is a
/// two-node beam Shaft of model.shafts.
struct ShaftLine {
  std::string name;
  std::vector<int> nodes;         ///< bodies along the line, in axial order
  std::vector<double> positions;  ///< axial position z of each node [m]
  std::vector<int> elements;      ///< indices into model.shafts: element i joins nodes i, i+1
};

struct Shaft {
  std::string name;
  int body_a = -1;
  int body_b = -1;
  /// Relative-motion springs (same order as bearings); used when beam is empty.
  AxisValues stiffness{};
  AxisValues damping{};
  std::optional<BeamSection> beam;
  int line = -1;  ///< an element of model.shaft_lines[line], or -1
};

}  // namespace hygear
