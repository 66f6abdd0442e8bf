#pragma once
// `hygear ts-check`: HyGear's GeneralizedAlpha against PETSc's TSALPHA2 on the transient's own
// model (the GearOperator and initial state of start_transient()), N fixed steps of h from the
// consistent initial state (integrators/petsc/ts_alpha2.hpp, doc/petsc.md), in lockstep, each
// on its own copy of the operator. Writes ts_check.csv (per step the relative differences of u,
// v and a) and returns summary.json's "ts_check" object. Only in PETSc builds; without PETSc it
// throws InputError naming HYGEAR_WITH_PETSC.
#include <nlohmann/json.hpp>
#include <string>

#include "analyses/gear_system.hpp"
#include "model/analysis_settings.hpp"

namespace hygear {

struct TsCheckOptions {
  double tolerance = 1e-8;  ///< largest relative difference accepted (u, v and a)
  /// >= 0: TSALPHA2 with this spectral radius (TSAlpha2SetRadius) whatever the case's
  /// integrator; < 0: the case's integrator and rho_inf.
  double petsc_rho_inf = -1;
  /// true: TSALPHA2's own start-up (backward-Euler a0); false: it is given HyGear's a0.
  bool petsc_startup = false;
};

struct TsCheckResult {
  nlohmann::json summary;  ///< summary.json's "ts_check"
  /// Empty when every difference is within the tolerance; else names the first step, its time
  /// and the quantity that exceeded it.
  std::string failure;
};

/// Throws InputError naming HYGEAR_WITH_PETSC in a build without PETSc (before anything is
/// read or written); returns otherwise.
void require_ts_check_build();

/// Throws InputError (no PETSc, bad settings), NumericalError when either integrator fails.
TsCheckResult run_ts_check(const GearSystem& system, const TransientSettings& settings,
                           const TsCheckOptions& options, const std::string& out_dir);

}  // namespace hygear
