#pragma once
// Checks made while reading a case with the code that will use the values later (torque CSV,
// mesh stiffness variation, integrator parameters, gear-pair geometry, modal count), so that
// `hygear check` rejects everything an analysis would, naming the key the user wrote.
#include <string>

#include "geometry/gear_pair.hpp"
#include "io/yaml_map.hpp"
#include "model/analysis_settings.hpp"
#include "model/model.hpp"

namespace hygear::io {

/// The file a case key names (path relative to the case file's folder unless absolute),
/// failing on that key when it cannot be read as an input file.
std::string case_relative_file(const YamlMap& map, const std::string& key, const std::string& text,
                               const std::string& case_file);

/// Reads the torque CSV at path as the transient will; an error names the CSV file, line and
/// column, and the case key (input.csv) that named the file.
void check_torque_csv(const YamlMap& input, const std::string& path);

/// The mesh's stiffness_variation map, built by the excitation that the transient will use
/// (mesh.stiffness must be set): e.g. a Fourier series whose stiffness turns
/// negative, or table angles outside [0, 360) or not increasing.
void check_stiffness_variation(YamlMap& variation, const GearMesh& mesh);

/// analyses.transient: the integrator's parameters (e.g. HHT needs rho_inf in [1/2, 1]).
void check_integrator(YamlMap& transient, const TransientSettings& settings);

/// analyses.modal.count against the DOFs of the model and the method's limit.
void check_modal_count(YamlMap& modal, const ModalSettings& settings, const Model& model);

/// Where the profile shifts of a gear pair were written: the map holding them and the key of
/// gear 1's and gear 2's shift (and of both together) in it.
struct ShiftKeys {
  YamlMap* map = nullptr;
  std::string gear1, gear2, both;
};

/// Fails on the key of teeth_map (or of shifts) that the geometry error blames; what names the
/// pair ("sun-planet pair"), or is empty.
[[noreturn]] void fail_gear_pair(YamlMap& teeth_map, const geometry::GearPairError& error,
                                 const std::string& what, const ShiftKeys& shifts);

}  // namespace hygear::io
