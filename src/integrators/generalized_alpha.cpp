// Generalized-alpha time stepping (Chung & Hulbert 1993, J. Appl. Mech. 60:371) for
// M a + F(u, v, t) = 0, with HHT-alpha (Hilber, Hughes & Taylor 1977, Earthquake Eng. Struct.
// Dyn. 5:283) and Newmark's average acceleration (Newmark 1959, J. Eng. Mech. Div. ASCE
// 85:67) as parameter choices. The unknown of a step is a_{n+1}; u_{n+1} and v_{n+1} follow
// from the Newmark formulas, so the Newton matrix of the balance
//   M a_{n+1-am} + F(u_{n+1-af}, v_{n+1-af}, t_{n+1-af}) = 0
// with respect to a_{n+1} is (1 - am) M + (1 - af) gamma h dF/dv + (1 - af) beta h^2 dF/du.
#include "integrators/generalized_alpha.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"

namespace hygear {

namespace {

constexpr double kTiny = std::numeric_limits<double>::min();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double x, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

/// "t = 0.0123 s (h = 0.0001 s)": where a step failed. Times get 10 digits so that steps of a
/// long run stay distinguishable.
std::string where(double t, double h) {
  return "t = " + num(t, 10) + " s (h = " + num(h) + " s)";
}

bool in_closed_range(double x, double lo, double hi) {
  return x >= lo && x <= hi;  // false for NaN
}

}  // namespace

// --- parameters -----------------------------------------------------------------------------

IntegratorParameters IntegratorParameters::newmark_average_acceleration() {
  IntegratorParameters p;
  p.alpha_m = 0;
  p.alpha_f = 0;
  p.beta = 0.25;
  p.gamma = 0.5;
  return p;
}

IntegratorParameters IntegratorParameters::hht(double alpha) {
  // Hilber, Hughes & Taylor (1977): second order and unconditionally stable for alpha in
  // [-1/3, 0]; rho_inf = (1 + alpha)/(1 - alpha) runs from 1/2 to 1.
  if (!in_closed_range(alpha, -1.0 / 3.0, 0.0)) {
    throw std::invalid_argument("HHT alpha = " + num(alpha) +
                                " is outside [-1/3, 0] (rho_inf = (1 + alpha)/(1 - alpha) in "
                                "[1/2, 1])");
  }
  IntegratorParameters p;
  p.alpha_m = 0;
  p.alpha_f = -alpha;
  p.gamma = (1 - 2 * alpha) / 2;
  p.beta = (1 - alpha) * (1 - alpha) / 4;
  return p;
}

IntegratorParameters IntegratorParameters::generalized_alpha(double rho_inf) {
  // Chung & Hulbert (1993), eqs. (25) and (17), (20): second order, unconditionally stable,
  // spectral radius rho_inf at infinite step with minimal low-frequency dissipation.
  if (!in_closed_range(rho_inf, 0.0, 1.0)) {
    throw std::invalid_argument("generalized-alpha rho_inf = " + num(rho_inf) +
                                " is outside [0, 1]");
  }
  IntegratorParameters p;
  p.alpha_m = (2 * rho_inf - 1) / (rho_inf + 1);
  p.alpha_f = rho_inf / (rho_inf + 1);
  p.gamma = 0.5 - p.alpha_m + p.alpha_f;
  const double s = 1 - p.alpha_m + p.alpha_f;
  p.beta = s * s / 4;
  return p;
}

IntegratorParameters IntegratorParameters::from_name(const std::string& name, double rho_inf) {
  if (name == "newmark") return newmark_average_acceleration();
  if (name == "hht") {
    if (!in_closed_range(rho_inf, 0.5, 1.0)) {
      throw std::invalid_argument("HHT needs rho_inf in [1/2, 1] (alpha in [-1/3, 0]), got " +
                                  num(rho_inf));
    }
    return hht((rho_inf - 1) / (rho_inf + 1));
  }
  if (name == "generalized-alpha") return generalized_alpha(rho_inf);
  throw std::invalid_argument("unknown time integrator '" + name +
                              "'; valid: newmark, hht, generalized-alpha");
}

// --- integrator -----------------------------------------------------------------------------

GeneralizedAlpha::GeneralizedAlpha(IntegratorParameters p, NewtonSettings newton)
    : p_(p), newton_(newton) {
  if (!std::isfinite(p.alpha_m) || !std::isfinite(p.alpha_f) || !std::isfinite(p.beta) ||
      !std::isfinite(p.gamma)) {
    throw std::invalid_argument("integrator parameters must be finite");
  }
  // alpha_m = 1 or alpha_f = 1 would drop a_{n+1} resp. u_{n+1}, v_{n+1} from the balance.
  if (p.alpha_m >= 1 || p.alpha_f >= 1) {
    throw std::invalid_argument(
        "integrator parameters need alpha_m < 1 and alpha_f < 1, got "
        "alpha_m = " +
        num(p.alpha_m) + ", alpha_f = " + num(p.alpha_f));
  }
  if (p.beta < 0 || p.gamma < 0) {
    throw std::invalid_argument("integrator parameters need beta >= 0 and gamma >= 0, got beta = " +
                                num(p.beta) + ", gamma = " + num(p.gamma));
  }
  if (newton.max_iterations < 1) {
    throw std::invalid_argument("Newton max_iterations must be >= 1, got " +
                                std::to_string(newton.max_iterations));
  }
  if (!(newton.tolerance > 0) || !std::isfinite(newton.tolerance)) {
    throw std::invalid_argument("Newton tolerance must be positive and finite, got " +
                                num(newton.tolerance));
  }
}

void GeneralizedAlpha::initialize(SecondOrderOperator& op, double t0, const Vec& u0,
                                  const Vec& v0) {
  const int n = op.size();
  if (u0.size() != n || v0.size() != n) {
    throw std::invalid_argument("initialize: u0 and v0 must have the operator size " +
                                std::to_string(n) + ", got " + std::to_string(u0.size()) + " and " +
                                std::to_string(v0.size()));
  }
  if (!std::isfinite(t0) || !u0.allFinite() || !v0.allFinite()) {
    throw NumericalError("initial state is not finite at t = " + num(t0, 10) + " s");
  }
  // M a0 = -F(u0, v0, t0): the Newton matrix with (m, c, k) = (1, 0, 0) is M itself.
  Vec r(n);
  op.residual(t0, u0, v0, Vec::Zero(n), r);
  if (!r.allFinite()) {
    throw NumericalError("initial force F(u0, v0, t0) is not finite at t = " + num(t0, 10) + " s");
  }
  op.prepare_jacobian(t0, u0, v0, 1.0, 0.0, 0.0);
  Vec a0(n);
  op.solve(r, a0);
  a0 = -a0;
  if (a0.size() != n || !a0.allFinite()) {
    throw NumericalError("initial acceleration M^-1 (-F(u0, v0, t0)) is not finite at t = " +
                         num(t0, 10) + " s (singular mass matrix?)");
  }
  u_ = u0;
  v_ = v0;
  a_ = std::move(a0);
}

void GeneralizedAlpha::set_state(const Vec& u, const Vec& v, const Vec& a) {
  if (u.size() != v.size() || u.size() != a.size()) {
    throw std::invalid_argument("set_state: u, v, a must have the same size, got " +
                                std::to_string(u.size()) + ", " + std::to_string(v.size()) + ", " +
                                std::to_string(a.size()));
  }
  u_ = u;
  v_ = v;
  a_ = a;
}

StepReport GeneralizedAlpha::step(SecondOrderOperator& op, double t, double h) {
  const int n = op.size();
  if (u_.size() == 0 && n > 0) {
    throw std::logic_error("GeneralizedAlpha::step called before initialize() or set_state()");
  }
  if (u_.size() != n) {
    throw std::logic_error("GeneralizedAlpha::step: state size " + std::to_string(u_.size()) +
                           " differs from the operator size " + std::to_string(n));
  }
  if (!std::isfinite(t) || !std::isfinite(h) || !(h > 0)) {
    throw std::invalid_argument("GeneralizedAlpha::step needs a finite t and a step h > 0, got " +
                                where(t, h));
  }

  const double am = p_.alpha_m, af = p_.alpha_f, beta = p_.beta, gamma = p_.gamma;
  const double t_af = t + (1 - af) * h;
  // Newton matrix coefficients: d(balance)/d(a_{n+1}).
  const double cm = 1 - am, cc = (1 - af) * gamma * h, ck = (1 - af) * beta * h * h;
  // Parts of the Newmark update that do not depend on a_{n+1} (workspaces: no allocation once
  // sized).
  Work& w = work_;
  w.u_pred = u_ + h * v_ + (h * h * (0.5 - beta)) * a_;
  w.v_pred = v_ + (h * (1 - gamma)) * a_;

  // The trial state for a_{n+1} = a1: u_{n+1}, v_{n+1} and the alpha-weighted evaluation point.
  // (With alpha_f = 0, e.g. Newmark, the evaluation point is the new state itself: one pass.)
  auto trial = [&](const Vec& a1) {
    if (af == 0) {
      w.u_af = w.u_pred + (beta * h * h) * a1;
      w.v_af = w.v_pred + (gamma * h) * a1;
      return;
    }
    w.u1 = w.u_pred + (beta * h * h) * a1;
    w.v1 = w.v_pred + (gamma * h) * a1;
    w.u_af = (1 - af) * w.u1 + af * u_;
    w.v_af = (1 - af) * w.v1 + af * v_;
  };
  auto evaluate = [&](const Vec& a1, Vec& r) {
    trial(a1);
    if (am == 0) return op.residual(t_af, w.u_af, w.v_af, a1, r);
    w.a_am = (1 - am) * a1 + am * a_;
    op.residual(t_af, w.u_af, w.v_af, w.a_am, r);
  };
  auto fail_not_finite = [&](const std::string& what, int iteration) {
    throw NumericalError(what + " is not finite at " + where(t, h) + " in Newton iteration " +
                         std::to_string(iteration));
  };

  const double a_n_norm = a_.norm();
  Vec& a1 = w.a1;
  a1 = a_;  // predictor a_{n+1} = a_n
  Vec& r = w.r;
  r.resize(n);
  StepReport report;
  double r1_norm = 0;     // predictor residual
  double load_norm = -1;  // ||F(0, 0, t_af)||, evaluated on demand
  bool converged = false;
  bool trial_is_final = false;  // w.u_af, w.v_af hold the trial state of the final a1

  // (A norm is finite exactly when every entry is, short of entries above 1e154: one pass
  // checks both.)
  for (int k = 1; k <= newton_.max_iterations; ++k) {
    evaluate(a1, r);
    const double r_norm = r.norm();
    if (r.size() != n || !std::isfinite(r_norm)) fail_not_finite("residual", k);
    report.residual_norm = r_norm;
    if (k == 1) r1_norm = r_norm;

    // Residual test (2) before solving; not at k = 1, where no correction has been made.
    if (!newton_.linear && k >= 2) {
      if (r_norm <= newton_.tolerance * r1_norm) {
        converged = true;
        break;
      }
      if (k >= 3) {
        if (load_norm < 0) {
          Vec f0(n);
          const Vec zero = Vec::Zero(n);
          op.residual(t_af, zero, zero, zero, f0);
          load_norm = f0.allFinite() ? f0.norm() : 0.0;
        }
        if (r_norm <= newton_.tolerance * load_norm) {
          converged = true;
          break;
        }
      }
    }

    // Linear operators: J does not depend on the iterate, prepare it once per step. Otherwise
    // at the current iterate; the operator decides whether that needs a refactorization.
    if (k == 1 || !newton_.linear) op.prepare_jacobian(t_af, w.u_af, w.v_af, cm, cc, ck);
    Vec& delta = w.delta;
    op.solve(r, delta);  // delta = J^{-1} r; the correction is -delta
    const double delta_norm = delta.size() == n ? delta.norm() : kNaN;
    if (!std::isfinite(delta_norm)) {
      fail_not_finite("Newton correction (singular Newton matrix?)", k);
    }
    a1 -= delta;
    report.newton_iterations = k;
    const double a1_norm = a1.norm();
    if (!std::isfinite(a1_norm)) fail_not_finite("acceleration", k);
    const double scale = std::max({a1_norm, a_n_norm, kTiny});
    report.correction_norm = delta_norm / scale;

    if (newton_.linear) {
      converged = true;  // one correction solves an affine balance exactly
      break;
    }
    // Exact correction (3): the operator is affine between the iterate J was prepared at and
    // the new one (a gear mesh whose contact state did not change): the balance is solved.
    trial(a1);
    trial_is_final = af == 0;  // then u_af, v_af are u_{n+1}, v_{n+1} for this a1
    if (op.correction_is_exact(t_af, w.u_af, w.v_af)) {
      converged = true;
      break;
    }
    // Correction test (1).
    if (delta_norm <= newton_.tolerance * scale) {
      converged = true;
      break;
    }
    trial_is_final = false;  // a1 will change
  }

  if (!converged) {
    throw NumericalError("Newton did not converge at " + where(t, h) + " after " +
                         std::to_string(report.newton_iterations) + " iterations: residual " +
                         num(report.residual_norm, 3) + " (predictor " + num(r1_norm, 3) +
                         "), last correction " + num(report.correction_norm, 3) +
                         " of ||a|| (tolerance " + num(newton_.tolerance, 3) + ")");
  }

  // Final state from the converged a_{n+1} (the last correction has not been evaluated yet,
  // unless its trial state is already the new state: alpha_f = 0, the same expressions).
  if (trial_is_final) {
    w.u1.swap(w.u_af);
    w.v1.swap(w.v_af);
  } else {
    w.u1 = w.u_pred + (beta * h * h) * a1;
    w.v1 = w.v_pred + (gamma * h) * a1;
  }
  if (!w.u1.allFinite() || !w.v1.allFinite()) {  // a1: checked with its norm
    throw NumericalError("state is not finite at " + where(t, h) + " after the step");
  }
  u_.swap(w.u1);
  v_.swap(w.v1);
  a_.swap(a1);
  return report;
}

// --- step subdivision -------------------------------------------------------------------------
// A step whose Newton iterations cycle (typically a mesh closing with an approach speed: the
// contact's damping force makes the balance discontinuous at zero deflection, so that in the
// closed state the end-of-step deflection is negative and in the open state positive, and the
// step has no consistent solution) is retried on a finer grid: the end of a shorter step lands
// elsewhere on the trajectory and the closing is resolved by one of the substeps.

StepReport GeneralizedAlpha::advance(SecondOrderOperator& op, double t, double h, int max_levels) {
  if (max_levels < 0) {
    throw std::invalid_argument("GeneralizedAlpha::advance needs max_levels >= 0, got " +
                                std::to_string(max_levels));
  }
  try {
    return step(op, t, h);  // the common case: exactly step()
  } catch (const NumericalError& full) {
    if (max_levels == 0) throw;
    const Vec u0 = u_, v0 = v_, a0 = a_;
    StepReport report;
    report.substeps = 0;
    std::string failure;
    const double half = 0.5 * h;
    if (advance_subdivided(op, t, half, 1, max_levels, report, &failure) &&
        advance_subdivided(op, t + half, half, 1, max_levels, report, &failure)) {
      return report;
    }
    u_ = u0, v_ = v0, a_ = a0;
    throw NumericalError(std::string(full.what()) + "; retried in substeps down to h / " +
                         std::to_string(1L << max_levels) + ", still failing: " + failure);
  }
}

bool GeneralizedAlpha::advance_subdivided(SecondOrderOperator& op, double t, double h, int level,
                                          int max_levels, StepReport& report,
                                          std::string* failure) {
  try {
    const StepReport r = step(op, t, h);
    report.newton_iterations += r.newton_iterations;
    report.residual_norm = r.residual_norm;
    report.correction_norm = r.correction_norm;
    report.substeps += 1;
    report.subdivision_level = std::max(report.subdivision_level, level);
    return true;
  } catch (const NumericalError& e) {
    if (level >= max_levels) {
      *failure = e.what();
      return false;
    }
  }
  const double half = 0.5 * h;
  return advance_subdivided(op, t, half, level + 1, max_levels, report, failure) &&
         advance_subdivided(op, t + half, half, level + 1, max_levels, report, failure);
}

}  // namespace hygear
