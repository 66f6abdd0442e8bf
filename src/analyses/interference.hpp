#pragma once
// Interference (SAFE, nodal-diameter) diagram of the first planetary stage (doc/campbell.md,
// "Interference diagram"): every elastic mode group at its nodal diameter (the FE ring's
// dominant circumferential harmonic n) or, in a lumped model, at the phase-residue class its
// type implies, against the planet-mesh harmonics l at the case's speed and the nodal diameters
// their phasing lets them excite: l z +- n = 0 (mod N) (phasing_residue). A coincidence is a
// mode within kNearResonance of a harmonic that the rule does not rule out.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analyses/excitation_orders.hpp"
#include "analyses/gear_system.hpp"
#include "modal/mode_classification.hpp"

namespace hygear {

/// An FE ring that carries less of a mode's kinetic energy than this gives it no nodal
/// diameter (its harmonics are then round-off).
constexpr double kRingShareMin = 1e-6;

/// Where a mode group sits on the diagram.
struct ModeNodalClass {
  int nodal_diameter = -1;    ///< the FE ring's dominant harmonic n; -1: none (lumped model)
  std::vector<int> residues;  ///< classes r (n = +-r mod N) the mode lies in; empty: mixed
  std::string basis;          ///< "ring harmonic", "ring harmonic, mixed mode", "mode type", "none"
};

/// The class of a mode group of a stage with N planets. With an FE ring that moves in it
/// (ring_share >= kRingShareMin): the ring's dominant harmonic n, and for a mode of one class
/// (rotational, translational, planet, ring) its residue; otherwise the residues the type
/// implies (type_residues). "other" modes mix the classes (coupling to parallel stages, shafts,
/// unequal spacing): no residue, never ruled out.
ModeNodalClass mode_nodal_class(const ModeGroup& g, int planets);

/// The share of the FE rings' energy in a mode group that lies in residue class r (the
/// harmonics n = +-r mod N): how much of the ring's shape a harmonic exciting class r can
/// drive. NaN without ring motion (ring_share < kRingShareMin).
double ring_class_share(const ModeGroup& g, int residue, int planets);

/// False only when the phasing rule rules the pair out: the harmonic excites residue r >= 0
/// and the mode has known residues, none of them r.
bool phasing_allows(const ModeNodalClass& c, int residue);

/// The nodal diameters 0..max_n in residue class r of an N-fold structure (n = +-r mod N).
std::vector<int> nodal_diameters_in_class(int residue, int planets, int max_n);

/// Writes interference.csv (one row per elastic mode group: class, and per planet-mesh
/// harmonic of the first stage whether it can excite it, the separation at case_rpm and the ring's
/// energy share in the class it excites) and
/// returns summary.json's "interference" (modes, excitation lines with the speed band
/// [band_start_rpm, band_stop_rpm], coincidences). Null without a planetary stage or a mesh
/// order of it.
nlohmann::json run_interference_analysis(const GearSystem& system,
                                         const std::vector<ModeGroup>& groups,
                                         const std::vector<ExcitationOrder>& orders,
                                         double case_rpm, double band_start_rpm,
                                         double band_stop_rpm, const std::string& out_dir);

}  // namespace hygear
