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

/// HyGear's states of a run, step 0 (the initial state) to N.
struct TsCheckTrajectory {
  std::vector<Vec> u, v, a;
  std::vector<double> t;
};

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
  GearOperator& op = *start.op;
  const long steps = start.grid.steps;
  const double h = start.grid.dt;
  const int n = op.size();

  // HyGear: GeneralizedAlpha::step (no subdivision: TSALPHA2 has none to compare with).
  TsCheckTrajectory ref;
  ref.u.reserve(steps + 1), ref.v.reserve(steps + 1), ref.a.reserve(steps + 1);
  ref.t.reserve(steps + 1);
  log::info("ts-check: HyGear's generalized-alpha, " + std::to_string(steps) + " steps ...");
  const TsCheckClock::time_point t_hygear = TsCheckClock::now();
  GeneralizedAlpha integ(start.parameters, start.newton);
  long hygear_iterations = 0;
  double t = 0;
  long k = 0;
  try {
    integ.initialize(op, 0.0, start.u0, Vec::Zero(n));
    ref.u.push_back(integ.u()), ref.v.push_back(integ.v()), ref.a.push_back(integ.a());
    ref.t.push_back(0.0);
    for (k = 1; k <= steps; ++k) {
      hygear_iterations += integ.step(op, t, h).newton_iterations;
      t += h;
      ref.u.push_back(integ.u()), ref.v.push_back(integ.v()), ref.a.push_back(integ.a());
      ref.t.push_back(t);
    }
  } catch (const NumericalError& e) {
    throw NumericalError("ts-check: HyGear's integrator at " + ts_check_where(k, t) + ": " +
                         e.what());
  }
  const double hygear_s = ts_check_seconds(t_hygear);

  // PETSc's TSALPHA2 on the same operator and initial state, compared step by step.
  PetscAlpha2Settings ps;
  ps.parameters = start.parameters;
  ps.radius = options.petsc_rho_inf;
  ps.given_initial_acceleration = !options.petsc_startup;
  output::CsvWriter table(out_dir + "/ts_check.csv",
                          {"step", "time_s", "relative_difference_u", "relative_difference_v",
                           "relative_difference_a"});
  TsCheckMeasure du, dv, da;
  std::string failure;
  double observer_s = 0;
  auto observe = [&](long step, double time, const Vec& u, const Vec& v, const Vec& a) {
    const TsCheckClock::time_point t_obs = TsCheckClock::now();
    if (step < 0 || step > steps || std::abs(time - ref.t[step]) > 1e-9 * h)
      throw NumericalError("ts-check: TSALPHA2 reports " + ts_check_where(step, time) +
                           ", off HyGear's grid of " + std::to_string(steps) + " steps");
    const double d[3] = {du.add(step, ref.u[step], u), dv.add(step, ref.v[step], v),
                         da.add(step, ref.a[step], a)};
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
  log::info("ts-check: PETSc's TSALPHA2 ...");
  PetscAlpha2Report pr;
  try {
    pr = run_petsc_alpha2(op, ps, 0.0, ref.u[0], ref.v[0], ref.a[0], h, steps, observe);
  } catch (const std::invalid_argument& e) {
    throw InputError("command line", 0, "--petsc-options", e.what());
  }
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
  j["comparison_s"] = observer_s;
  j["hygear_newton_iterations"] = hygear_iterations;
  j["petsc_snes_iterations"] = pr.newton_iterations;
  j["passed"] = failure.empty();
  j["tables"] = {"ts_check.csv"};
  return {j, failure};
}

#endif

}  // namespace hygear
