#pragma once
// The Newmark family as one integrator: generalized-alpha (Chung & Hulbert 1993, J. Appl. Mech.
// 60:371, doi 10.1115/1.2900803) with HHT-alpha (Hilber, Hughes & Taylor 1977, Earthquake Eng.
// Struct. Dyn. 5:283) and Newmark average acceleration (Newmark 1959) as special cases:
//   M a_{n+1-am} + F(u_{n+1-af}, v_{n+1-af}, t_{n+1-af}) = 0,
//   x_{n+1-a} = (1 - a) x_{n+1} + a x_n,
//   u_{n+1} = u_n + h v_n + h^2 ((1/2 - beta) a_n + beta a_{n+1}),
//   v_{n+1} = v_n + h ((1 - gamma) a_n + gamma a_{n+1}),
// solved for a_{n+1} by Newton iterations (one suffices for a linear F).
#include <string>

#include "integrators/second_order_operator.hpp"

namespace hygear {

struct IntegratorParameters {
  double alpha_m = 0, alpha_f = 0, beta = 0.25, gamma = 0.5;

  /// Trapezoidal rule (average acceleration): beta = 1/4, gamma = 1/2; no numerical damping.
  static IntegratorParameters newmark_average_acceleration();
  /// HHT-alpha with alpha in [-1/3, 0]: alpha_m = 0, alpha_f = -alpha,
  /// gamma = (1 - 2 alpha)/2, beta = (1 - alpha)^2 / 4; rho_inf = (1 + alpha)/(1 - alpha).
  /// Throws std::invalid_argument for alpha outside [-1/3, 0].
  static IntegratorParameters hht(double alpha);
  /// Generalized-alpha for spectral radius rho_inf in [0, 1]:
  /// alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1),
  /// gamma = 1/2 - alpha_m + alpha_f, beta = (1 - alpha_m + alpha_f)^2 / 4.
  /// Throws std::invalid_argument for rho_inf outside [0, 1].
  static IntegratorParameters generalized_alpha(double rho_inf);
  /// By name: "newmark", "hht", "generalized-alpha"; rho_inf sets the damping of the last two
  /// (for HHT: alpha = (rho_inf - 1)/(rho_inf + 1), valid for rho_inf in [1/2, 1]); "newmark"
  /// ignores rho_inf. Throws std::invalid_argument for an unknown name (listing the valid ones)
  /// or a rho_inf out of range.
  static IntegratorParameters from_name(const std::string& name, double rho_inf);
};

/// Newton on the unknown a_{n+1}, predictor a_{n+1} = a_n. An iteration evaluates r at the
/// current iterate, prepares J and applies delta = -J^{-1} r. The step has converged when
///  (1) the correction is small:  ||delta|| <= tolerance * max(||a_{n+1}||, ||a_n||, DBL_MIN);
///  or, checked before solving from the second iteration on (saves the last solve and covers
///  a_{n+1} ~ 0, e.g. a loaded static equilibrium whose corrections are pure round-off):
///  (2) the residual is small relative to a force scale: ||r|| <= tolerance * ||r_1|| (r_1 the
///      predictor residual of the step) or, from the third iteration on,
///      ||r|| <= tolerance * ||F(0, 0, t_{n+1-af})|| (the applied load; one extra residual call
///      per step, made only when needed).
///  (3) after a correction, the operator reports it exact (SecondOrderOperator::
///      correction_is_exact: F affine between the two iterates, e.g. no contact changed): one
///      solve per step and no second residual.
/// All norms are Euclidean.
struct NewtonSettings {
  int max_iterations = 20;   ///< >= 1
  double tolerance = 1e-10;  ///< relative, > 0 (see above)
  bool linear = false;       ///< the operator is linear (F affine in u, v): J prepared once per
                             ///< step, one iteration, no convergence test
};

struct StepReport {
  int newton_iterations = 0;   ///< number of Newton corrections (solves) applied
  double residual_norm = 0;    ///< ||r|| at the last iterate evaluated (for a linear operator:
                               ///< the predictor residual, which one correction removes)
  double correction_norm = 0;  ///< last ||delta|| / max(||a_{n+1}||, ||a_n||, DBL_MIN)
  int substeps = 1;            ///< advance(): accepted substeps (1: the step was not subdivided)
  int subdivision_level = 0;   ///< advance(): deepest level used, the finest substep h / 2^level
};

/// advance() halves a failing step at most this many times: substeps down to h / 64.
constexpr int kMaxSubdivisionLevels = 6;

class GeneralizedAlpha {
 public:
  /// Throws std::invalid_argument for non-finite parameters, alpha_m >= 1, alpha_f >= 1,
  /// beta < 0, gamma < 0, max_iterations < 1 or a tolerance that is not positive.
  GeneralizedAlpha(IntegratorParameters p, NewtonSettings newton = {});

  /// Consistent initial acceleration: M a0 = -F(u0, v0, t0), via prepare_jacobian(t0, u0, v0,
  /// 1, 0, 0) and a0 = -solve(residual(t0, u0, v0, 0)). Throws std::invalid_argument on a size
  /// mismatch and NumericalError when a0 is not finite (e.g. singular M).
  void initialize(SecondOrderOperator& op, double t0, const Vec& u0, const Vec& v0);

  /// Advances (u, v, a) from t to t + h. Throws NumericalError naming the time, the step size
  /// and what failed when Newton does not converge or a residual, a correction or the new state
  /// is not finite; the state is then left unchanged (the caller may retry with a smaller h).
  /// Throws std::invalid_argument for h <= 0 or a non-finite t, h, and std::logic_error when
  /// the state is not set (initialize() / set_state()) or its size differs from op.size().
  StepReport step(SecondOrderOperator& op, double t, double h);

  /// Advances from t to t + h like step(), retrying a failed step by subdivision: when step()
  /// throws NumericalError (e.g. Newton cycling between contact states), the interval is covered
  /// by two half steps, each of which is halved again if it fails, down to substeps of
  /// h / 2^max_levels. The substeps end exactly where the halves of the interval end, so the
  /// state after advance() is the state at t + h. newton_iterations sums the accepted substeps;
  /// residual_norm and correction_norm are those of the last substep. A step that step()
  /// accepts is taken exactly as by step() (bitwise the same state). When a substep of h /
  /// 2^max_levels still fails, the state is restored to that at t and NumericalError is thrown
  /// with the message of the failed full step plus where the finest substep failed. Throws as
  /// step() for invalid arguments, and std::invalid_argument for max_levels < 0.
  StepReport advance(SecondOrderOperator& op, double t, double h,
                     int max_levels = kMaxSubdivisionLevels);

  const Vec& u() const { return u_; }
  const Vec& v() const { return v_; }
  const Vec& a() const { return a_; }
  /// Replace the state (e.g. after a restart or an imposed initial condition). Throws
  /// std::invalid_argument unless u, v and a have the same size.
  void set_state(const Vec& u, const Vec& v, const Vec& a);
  const IntegratorParameters& parameters() const { return p_; }

 private:
  IntegratorParameters p_;
  /// advance() on [t, t + h] at subdivision depth `level`; accumulates into `report`. Returns
  /// false (state at the failed substep's start, message in *failure) when a substep at
  /// max_levels fails.
  bool advance_subdivided(SecondOrderOperator& op, double t, double h, int level, int max_levels,
                          StepReport& report, std::string* failure);

  NewtonSettings newton_;
  Vec u_, v_, a_;
  /// Workspaces of step(): sized once, reused every step.
  struct Work {
    Vec u_pred, v_pred, u1, v1, u_af, v_af, a_am, a1, r, delta;
  } work_;
};

}  // namespace hygear
