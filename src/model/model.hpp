#pragma once
// The model description: everything the assembly needs, nothing about how it is solved.
// Built by io/case_reader from a YAML case (or directly in tests).
#include <optional>
#include <string>
#include <vector>

#include "model/bearing.hpp"
#include "model/body.hpp"
#include "model/dof.hpp"
#include "model/gear_mesh.hpp"
#include "model/housing.hpp"
#include "model/loads.hpp"
#include "model/planetary_stage.hpp"
#include "model/ring_fe.hpp"
#include "model/shaft.hpp"

namespace hygear {

/// How ring gears with a flexible_ring description are modelled (case key model.ring).
enum class RingModel { Rigid, Fe };

struct ModelOptions {
  /// Carrier-frame Coriolis and centripetal terms on the planets (off by default; see
  /// doc/theory.md). Needs the carrier speed from loads.input.
  bool carrier_frame_terms = false;
  double rayleigh_alpha = 0;  ///< C += alpha M [1/s]
  double rayleigh_beta = 0;   ///< C += beta K [s]
  RingModel ring = RingModel::Rigid;
};

struct Model {
  std::string name;
  std::string description;
  std::string source_file;
  DofSet dof_set = DofSet::Helical;
  ModelOptions options;
  std::vector<Body> bodies;
  std::vector<GearMesh> meshes;
  std::vector<Bearing> bearings;
  std::vector<Shaft> shafts;           ///< springs, one-element beams, and FE shaft lines' elements
  std::vector<ShaftLine> shaft_lines;  ///< FE shafts (their elements are in shafts)
  std::vector<PlanetaryStage> stages;
  /// FE rings in use (empty with model.ring: rigid, whatever the case describes).
  std::vector<FlexibleRing> flexible_rings;
  /// The housing superelement (bearings on its interface act against it, not the ground).
  std::optional<Housing> housing;
  Loads loads;

  /// Index of the body called name, or -1.
  int find_body(const std::string& name) const;
  /// Index into flexible_rings of the FE ring of a body, or -1 (rigid body).
  int flexible_ring_of(int body) const;
};

}  // namespace hygear
