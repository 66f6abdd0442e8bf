#pragma once
// Classification of planetary-gear vibration modes (Lin & Parker 1999, J. Vib. Acoust.
// 121:316): with equally spaced planets every mode is
//   rotational    - central members (sun, ring, carrier) only rotate; all planets move alike;
//                   multiplicity 1
//   translational - central members only translate; multiplicity 2
//   planet        - central members do not move; multiplicity N - 3 (N >= 4)
// Modes that fit none of these (unequal spacing, coupling to parallel stages, axial motion of
// helical models) are "other". With an FE ring (Wu & Parker 2008, elastic ring) the ring's
// motion counts by its circumferential harmonics n: n = 0 (mod N) as rotation, n = +-1 (mod N)
// as translation; a mode in which no rigid body moves is "ring" (purely-ring). Degenerate
// frequencies are grouped first.
#include <string>
#include <vector>

#include "core/types.hpp"
#include "model/dof_map.hpp"

namespace hygear {

struct ModeGroup {
  std::vector<int> modes;  ///< indices into the frequency list
  double frequency_hz = 0;
  std::string type;  ///< rotational | translational | planet | ring | other
  /// With an FE ring: the circumferential harmonic |n| that carries the largest part of the
  /// rings' in-plane kinetic energy in the group (its nodal diameter; rigid rotation counts as
  /// n = 0, rigid translation as n = 1), that part's share of the rings' energy, and the rings'
  /// share of the group's kinetic energy. -1 / 0 / 0 without an FE ring or when it stands still.
  int ring_harmonic = -1;
  double ring_harmonic_share = 0;
  double ring_share = 0;
  std::vector<double> ring_harmonic_shares;  ///< the rings' energy by |n| = 0, 1, ... (sum 1)
};

/// modes: mass-normalised columns; M: the mass matrix (energy weights).
std::vector<ModeGroup> classify_modes(const Model& model, const DofMap& dofs,
                                      const Vec& frequencies_hz, const Mat& modes, const SpMat& M,
                                      double degenerate_tol = 1e-6);

}  // namespace hygear
