#pragma once
// Transient analysis: the gearbox integrated in time with the Newmark family (integrators/),
// time-varying mesh stiffness, transmission errors and torque loads (excitation/), contact loss
// by Newton iterations. Writes the mesh-force time series, dynamic load sharing per mesh period
// and dynamic load factors, optionally a VTK series; returns summary.json's "dynamic" object.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "analyses/gear_operator.hpp"
#include "analyses/gear_system.hpp"
#include "analyses/static_analysis.hpp"
#include "integrators/generalized_alpha.hpp"
#include "model/analysis_settings.hpp"

namespace hygear {

/// The time grid of a run: the step from dt or steps_per_mesh_period (and sample_rate_hz), the
/// span from duration or carrier revolutions.
struct TimeGrid {
  double dt = 0, duration = 0;
  long steps = 0;
  int output_stride = 1;           ///< time-series row every n-th step
  double fastest_mesh_period = 0;  ///< [s]; 0 when no mesh has a frequency
};

/// What a transient run starts from, for `hygear transient` and `hygear ts-check` alike: the
/// operator, the time grid, the initial displacement u0 (v0 = 0) and the static equilibrium it
/// comes from, the integrator and its Newton settings as the settings choose them.
struct TransientStart {
  std::unique_ptr<GearOperator> op;
  TimeGrid grid;
  StaticState static_state;
  Vec u0;
  IntegratorParameters parameters;
  NewtonSettings newton;
};

/// The transient's operator options (contact loss, solver, Newton-matrix strategy).
GearOperatorOptions transient_operator_options(const TransientSettings& settings);

/// Throws InputError for missing loads or a bad time grid, std::invalid_argument for an unknown
/// integrator or rho_inf (IntegratorParameters::from_name), and
/// NumericalError (naming the phase, before step 1) when the initial static equilibrium fails.
TransientStart start_transient(const GearSystem& system, const TransientSettings& settings);

/// Throws NumericalError (time, step, component) on divergence; outputs written so far
/// stay valid. Stops early (valid outputs, "interrupted": true) on Ctrl-C.
nlohmann::json run_transient_analysis(const GearSystem& system, const TransientSettings& settings,
                                      const std::string& out_dir);

}  // namespace hygear
