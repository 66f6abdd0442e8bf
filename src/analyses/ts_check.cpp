#include "analyses/ts_check.hpp"

#include "core/errors.hpp"

#if HYGEAR_HAVE_PETSC
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "analyses/transient_analysis.hpp"
#include "core/log.hpp"
#include "integrators/petsc/ts_alpha2.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"
#endif

namespace hygear {

void require_ts_check_build() {
  if (!HYGEAR_HAVE_PETSC)
    throw InputError("command line", 0, "ts-check",
                     "ts-check compares HyGear's integrator with PETSc's TSALPHA2, and this build "
                     "has no PETSc (HYGEAR_WITH_PETSC=OFF): install PETSc "
                     "(scripts/install-deps.sh) and configure with -DHYGEAR_WITH_PETSC=ON");
}

#if !HYGEAR_HAVE_PETSC

TsCheckResult run_ts_check(const GearSystem&, const TransientSettings&, const TsCheckOptions&,
                           const std::string&) {
  require_ts_check_build();
  return {};
}

#else

namespace {

using TsCheckClock = std::chrono::steady_clock;

double ts_check_seconds(TsCheckClock::time_point since) {
  return std::chrono::duration<double>(TsCheckClock::now() - since).count();
}

std::string ts_check_where(long step, double t) {
  std::ostringstream s;
  s.precision(10);
  s << "step " << step << " (t = " << t << " s)";
  return s.str();
}

/// Per-quantity difference of two runs at one step: ||x_P - x_H||_inf over the largest
/// ||x_H||_inf of HyGear's run up to that step (a running scale: a state passing through zero,
/// e.g. v at rest, does not blow the relative difference up).
struct TsCheckMeasure {
  double scale = std::numeric_limits<double>::min();
  double max = 0;
  long max_step = 0;
  double add(long step, const Vec& ref, const Vec& other) {
    scale = std::max(scale, ref.lpNorm<Eigen::Infinity>());
    const double d = (other - ref).lpNorm<Eigen::Infinity>() / scale;
    if (!(d <= max)) max = d, max_step = step;  // NaN counts as the largest
    return d;
  }
};

nlohmann::json ts_check_parameters(double alpha_m, double alpha_f, double gamma, double beta) {
  return {{"alpha_m", alpha_m}, {"alpha_f", alpha_f}, {"gamma", gamma}, {"beta", beta}};
}

}  // namespace

TsCheckResult run_ts_check(const GearSystem& system, const TransientSettings& s,
                           const TsCheckOptions& options, const std::string& out_dir) {
  TransientStart start = start_transient(system, s);
  const long steps = start.grid.steps;
  const double h = start.grid.dt;
  const int n = start.op->size();
  // Each integrator on its own copy of the operator (built alike), so that neither meets the
  // other's factorisations in the operator's refactorisation policy: the timings stay each one's.
  GearOperator& op_hygear = *start.op;
  GearOperator op_petsc(system, transient_operator_options(s));

  // HyGear: GeneralizedAlpha::step (no subdivision: TSALPHA2 has none to compare with), one
  // step each time TSALPHA2 has taken one, compared at once (no trajectory is stored).
  GeneralizedAlpha integ(start.parameters, start.newton);
  const TsCheckClock::time_point t_init = TsCheckClock::now();
  try {
    integ.initialize(op_hygear, 0.0, start.u0, Vec::Zero(n));
  } catch (const NumericalError& e) {
    throw NumericalError("ts-check: HyGear's initial acceleration: " + std::string(e.what()));
  }
  const Vec a0 = integ.a();
  long hygear_iterations = 0;
  const double init_s = ts_check_seconds(t_init);
  double hygear_s = init_s, observer_s = 0, t_hygear = 0;
  std::string hygear_failure;

  PetscAlpha2Settings ps;
  ps.parameters = start.parameters;
  ps.radius = options.petsc_rho_inf;
  ps.given_initial_acceleration = !options.petsc_startup;
  output::CsvWriter table(out_dir + "/ts_check.csv",
                          {"step", "time_s", "relative_difference_u", "relative_difference_v",
                           "relative_difference_a"});
  TsCheckMeasure du, dv, da;
  std::string failure;
  auto observe = [&](long step, double time, const Vec& u, const Vec& v, const Vec& a) {
    const TsCheckClock::time_point t_obs = TsCheckClock::now();
    if (step > 0) {
      const TsCheckClock::time_point t_step = TsCheckClock::now();
      try {
        hygear_iterations += integ.step(op_hygear, t_hygear, h).newton_iterations;
      } catch (const NumericalError& e) {
        hygear_failure =
            "ts-check: HyGear's integrator at " + ts_check_where(step, t_hygear) + ": " + e.what();
        throw;
      }
      t_hygear += h;
      hygear_s += ts_check_seconds(t_step);
    }
    if (std::abs(time - t_hygear) > 1e-9 * h)
      throw NumericalError("ts-check: TSALPHA2 reports " + ts_check_where(step, time) +
                           ", off HyGear's grid (t = " + std::to_string(t_hygear) + " s)");
    const double d[3] = {du.add(step, integ.u(), u), dv.add(step, integ.v(), v),
                         da.add(step, integ.a(), a)};
    table.row({double(step), time, d[0], d[1], d[2]});
    const char* names[3] = {"u", "v", "a"};
    for (int q = 0; q < 3 && failure.empty(); ++q)
      if (!(d[q] <= options.tolerance)) {
        std::ostringstream msg;
        msg.precision(3);
        msg << "ts-check: HyGear and TSALPHA2 differ at " << ts_check_where(step, time)
            << ": relative difference of " << names[q] << " " << d[q] << " > tolerance "
            << options.tolerance;
        failure = msg.str();
      }
    observer_s += ts_check_seconds(t_obs);
  };
  log::info("ts-check: HyGear's integrator and PETSc's TSALPHA2, " + std::to_string(steps) +
            " steps ...");
  PetscAlpha2Report pr;
  try {
    pr = run_petsc_alpha2(op_petsc, ps, 0.0, start.u0, Vec::Zero(n), a0, h, steps, observe);
  } catch (const std::invalid_argument& e) {
    throw InputError("command line", 0, "--petsc-options", e.what());
  } catch (const NumericalError&) {
    if (!hygear_failure.empty()) throw NumericalError(hygear_failure);
    throw;
  }
  // TSSolve's time holds the observer's calls: HyGear's steps and the comparison.
  const double petsc_s = pr.solve_s - observer_s;
  table.close();
  if (pr.steps != steps)
    throw NumericalError("ts-check: TSALPHA2 took " + std::to_string(pr.steps) + " of " +
                         std::to_string(steps) + " steps");

  const IntegratorParameters& p = start.parameters;
  nlohmann::json j;
  j["steps"] = steps;
  j["dt_s"] = h;
  j["duration_s"] = steps * h;
  j["dofs"] = n;
  j["integrator"] = s.integrator;
  j["rho_inf"] = s.rho_inf;
  j["petsc_rho_inf"] =
      options.petsc_rho_inf >= 0 ? nlohmann::json(options.petsc_rho_inf) : nlohmann::json(nullptr);
  j["contact_loss"] = s.contact_loss;
  j["solver"] = s.solver;
  j["hygear_parameters"] = ts_check_parameters(p.alpha_m, p.alpha_f, p.gamma, p.beta);
  const PetscAlpha2Parameters& q = pr.parameters;
  j["petsc_parameters"] = ts_check_parameters(q.alpha_m, q.alpha_f, q.gamma, q.beta);
  j["initial_acceleration"] = options.petsc_startup ? "petsc" : "hygear";
  j["tolerance"] = options.tolerance;
  j["max_relative_difference_u"] = output::json_number(du.max);
  j["max_relative_difference_v"] = output::json_number(dv.max);
  j["max_relative_difference_a"] = output::json_number(da.max);
  j["max_difference_step"] = {{"u", du.max_step}, {"v", dv.max_step}, {"a", da.max_step}};
  j["hygear_s"] = hygear_s;
  j["petsc_ts_s"] = petsc_s;
  j["petsc_setup_s"] = pr.setup_s;
  j["comparison_s"] = observer_s - (hygear_s - init_s);
  j["hygear_newton_iterations"] = hygear_iterations;
  j["petsc_snes_iterations"] = pr.newton_iterations;
  j["passed"] = failure.empty();
  j["tables"] = {"ts_check.csv"};
  return {j, failure};
}

#endif

}  // namespace hygear
