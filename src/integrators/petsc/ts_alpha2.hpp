#pragma once
// PETSc's TSALPHA2 (generalized-alpha for second-order systems, Chung & Hulbert 1993, J. Appl.
// Mech. 60:371) driven on a SecondOrderOperator, to cross-check HyGear's GeneralizedAlpha
// (`hygear ts-check`, doc/petsc.md). PETSc does the time discretisation and the Newton
// iterations (SNES newtonls, basic line search, fixed step: TSADAPTNONE); the operator gives
//   F(t, U, V, A) = op.residual(t, U, V, A)                      (TSSetI2Function)
//   J = shiftA M + shiftV dF/dv + dF/du = op.prepare_jacobian(t, U, V, shiftA, shiftV, 1)
// (TSSetI2Jacobian on a MATSHELL; KSPPREONLY with a PCSHELL applying op.solve, so that the
// operator's own factorisation is the linear solve).
//
// Parameters: PETSc's alpha_m, alpha_f weight step n+1 (X_{n+alpha_f} = X_n + alpha_f (X_{n+1}
// - X_n)), HyGear's (integrators/generalized_alpha.hpp) weight step n, so PETSc's are 1 minus
// HyGear's; gamma and beta are the same. TSAlpha2SetRadius(rho) gives alpha_m = (2 - rho)/(1 +
// rho), alpha_f = 1/(1 + rho): 1 minus Chung & Hulbert's eq. (25).
//
// Start-up: TSALPHA2 does not solve M a0 = -F(u0, v0, t0). On its first step (TSAlpha_Restart
// in PETSc's src/ts/impls/implicit/alpha/alpha2.c) it takes two implicit steps of h/2 with the
// parameters (1, 1, 1, 1/2) and A0 = 0 (V_{k+1} = V_k + (h/2) A_{k+1}) and sets a0 = (-3 V0 +
// 4 V1 - V2) / (h/2). That one-sided difference of spacing h/2 is divided by h/2, not by
// 2 (h/2): it tends to 2 M^-1 (-F) as h -> 0 (PETSc 3.18.5; tests/unit/integrators/
// test_petsc_alpha2.cpp measures it). With a given a0 (PetscAlpha2Settings::given_initial_
// acceleration) the two start-up solves are given the residual A - a0/2 instead (identity
// Jacobian), so that V1 = V0 + h a0/4, V2 = V0 + h a0/2 and the difference returns a0 to
// round-off: both integrators then start from the same (u0, v0, a0).
#include <functional>
#include <memory>
#include <string>

#include "integrators/generalized_alpha.hpp"

namespace hygear {

struct PetscAlpha2Settings {
  /// HyGear's convention (weights of step n); passed to TSAlpha2SetParams as (1 - alpha_m,
  /// 1 - alpha_f, gamma, beta) unless radius is set.
  IntegratorParameters parameters;
  /// >= 0: TSAlpha2SetRadius(radius) instead of the parameters (generalized-alpha).
  double radius = -1;
  /// true: the start-up is given a0 (see above); false: PETSc's own backward-difference a0.
  bool given_initial_acceleration = true;
  double snes_rtol = 1e-12;  ///< SNES: ||F|| <= rtol ||F_0||
  double snes_stol = 1e-12;  ///< SNES: ||dX|| <= stol ||X||
  int snes_max_iterations = 50;
};

/// PETSc's parameters after the options database (-ts_alpha_radius, -ts_alpha_alpha_m, ...).
struct PetscAlpha2Parameters {
  double alpha_m = 0, alpha_f = 0, gamma = 0, beta = 0;
};

struct PetscAlpha2Report {
  PetscAlpha2Parameters parameters;
  long steps = 0;
  long newton_iterations = 0;            ///< SNES iterations, the two start-up solves included
  double initial_acceleration_norm = 0;  ///< max-norm of the a0 TSALPHA2 started with
  double setup_s = 0;  ///< PETSc's start (MPI_Init on first use) and the objects' set-up [s]
  double solve_s = 0;  ///< TSSolve, the observer's calls included [s]
};

/// Called after every step k = 0 (the initial state) ... steps with the time and the state;
/// a_{n+1} is recovered from PETSc's U, V by the Newmark relation u_{n+1} = u_n + h v_n +
/// h^2 ((1/2 - beta) a_n + beta a_{n+1}), as TSALPHA2 computes it.
using PetscAlpha2Observer =
    std::function<void(long step, double t, const Vec& u, const Vec& v, const Vec& a)>;

/// Runs `steps` steps of h from (t0, u0, v0, a0) with TSALPHA2 (PETSc options from the
/// database apply: -ts_alpha_radius, -snes_*; the Jacobian and linear solve stay the
/// operator's). Throws NumericalError naming the step and time when SNES or a callback fails,
/// std::invalid_argument for beta <= 0 or a -ts_type other than alpha2.
PetscAlpha2Report run_petsc_alpha2(SecondOrderOperator& op, const PetscAlpha2Settings& settings,
                                   double t0, const Vec& u0, const Vec& v0, const Vec& a0, double h,
                                   long steps, const PetscAlpha2Observer& observer);

}  // namespace hygear
