#include "io/input_checks.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "excitation/loads_in_time.hpp"
#include "excitation/mesh_stiffness.hpp"
#include "integrators/generalized_alpha.hpp"
#include "io/input_file.hpp"
#include "model/dof_map.hpp"

namespace hygear::io {

std::string case_relative_file(const YamlMap& map, const std::string& key, const std::string& text,
                               const std::string& case_file) {
  std::filesystem::path p(text);
  if (p.is_relative()) p = std::filesystem::path(case_file).parent_path() / p;
  const std::string unreadable = unreadable_reason(p.string());
  if (!unreadable.empty()) map.fail(key, p.string() + ": " + unreadable);
  return p.string();
}

void check_torque_csv(const YamlMap& input, const std::string& path) {
  try {
    (void)excitation::csv_torque(path);
  } catch (const InputError& e) {
    const std::string column = e.key().empty() ? "" : "column '" + e.key() + "': ";
    throw InputError(e.file(), e.line(), e.column(), input.path() + ".csv", column + e.reason());
  }
}

void check_stiffness_variation(YamlMap& v, const GearMesh& mesh) {
  const StiffnessVariation& sv = mesh.variation;
  using Kind = StiffnessVariation::Kind;
  try {
    switch (sv.kind) {
      case Kind::Constant:
        return;
      case Kind::Fourier: {  // k = k_m (1 + sum of the relative terms), as the transient builds it
        std::vector<double> c, s;
        for (double a : sv.cos_terms) c.push_back(a * mesh.stiffness);
        for (double b : sv.sin_terms) s.push_back(b * mesh.stiffness);
        (void)excitation::fourier_stiffness(mesh.stiffness, c, s);
        return;
      }
      case Kind::Table:
        (void)excitation::tabulated_stiffness(sv.theta, sv.k);
        return;
      case Kind::ContactRatio:
        (void)excitation::contact_ratio_stiffness(mesh.stiffness,
                                                  mesh.geometry->transverse_contact_ratio,
                                                  mesh.geometry->overlap_ratio, sv.harmonics);
        return;
    }
  } catch (const std::invalid_argument& e) {
    // The table's values are checked as positive numbers when read; what remains are its angles.
    if (sv.kind == Kind::Table)
      v.fail("phase_deg", e.what() + std::string(" (phase_deg is in degrees, in [0, 360))"));
    v.fail_here(e.what());
  }
}

void check_integrator(YamlMap& tr, const TransientSettings& t) {
  try {
    (void)IntegratorParameters::from_name(t.integrator, t.rho_inf);
  } catch (const std::invalid_argument& e) {
    tr.fail("rho_inf", e.what());
  }
}

void check_modal_count(YamlMap& mo, const ModalSettings& s, const Model& model) {
  const int dofs = DofMap(model).size();
  const int limit = s.max_count(dofs);
  if (s.count > limit)
    mo.fail("count", "asks for " + std::to_string(s.count) + " modes but the model has " +
                         std::to_string(dofs) + " DOFs (at most " + std::to_string(limit) +
                         " with method " + s.method + ")");
}

namespace {

std::string shift_key(const ShiftKeys& k, geometry::GearPairField f) {
  using F = geometry::GearPairField;
  return f == F::ProfileShift1 ? k.gear1 : f == F::ProfileShift2 ? k.gear2 : k.both;
}

}  // namespace

void fail_gear_pair(YamlMap& m, const geometry::GearPairError& e, const std::string& what,
                    const ShiftKeys& shifts) {
  using F = geometry::GearPairField;
  const std::string reason = what.empty() ? e.what() : what + ": " + e.what();
  switch (e.field()) {
    case F::ProfileShift1:
    case F::ProfileShift2:
    case F::ProfileShifts:
      if (shifts.map) shifts.map->fail(shift_key(shifts, e.field()), reason);
      break;
    case F::NormalModule:
      m.fail("normal_module", reason);
    case F::FaceWidth:
      m.fail("face_width", reason);
    case F::PressureAngle:
      m.fail("normal_pressure_angle_deg", reason);
    case F::HelixAngle:
      m.fail("helix_angle_deg", reason);
    case F::CenterDistance:  // reported on teeth, as before (tests/cli/input_errors pin it)
    case F::Teeth:
    case F::DedendumCoefficient:
      break;
  }
  m.fail("teeth", reason);
}

}  // namespace hygear::io
