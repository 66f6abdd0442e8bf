// TSALPHA2 on a SecondOrderOperator (ts_alpha2.hpp): PETSc's generalized-alpha for second-order
// systems (Chung & Hulbert 1993, J. Appl. Mech. 60:371; the first-order variant is Jansen,
// Whiting & Hulbert 2000, CMAME 190:305). The SNES unknown is X_{n+1}; PETSc evaluates F at
// X_{n+af}, V_{n+af}, A_{n+am} and scales it by 1/af, so that its Jacobian with respect to
// X_{n+1} is dF/du + shiftV dF/dv + shiftA M with shiftV = gamma/(h beta), shiftA = am/(af h^2
// beta): the operator's J(m, c, k) = (shiftA, shiftV, 1).
#include "integrators/petsc/ts_alpha2.hpp"

#include <petscts.h>

#include <chrono>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "core/errors.hpp"
#include "linsolve/petsc/petsc_context.hpp"

namespace hygear {

namespace {

static_assert(std::is_same<PetscScalar, double>::value, "TSALPHA2 needs a real double PETSc");

/// Returns a PETSc error code from a callback (no PetscCall: the callbacks are C++).
#define HYGEAR_TS_TRY(expr)              \
  do {                                   \
    const PetscErrorCode code_ = (expr); \
    if (code_ != 0) return code_;        \
  } while (0)

/// What PETSc's callbacks share. A HyGear exception must not unwind through PETSc's C frames: it
/// is kept here, the callback returns an error code, and run_petsc_alpha2 rethrows it once
/// TSSolve has returned.
struct Alpha2Context {
  SecondOrderOperator* op = nullptr;
  const PetscAlpha2Settings* settings = nullptr;
  const PetscAlpha2Observer* observer = nullptr;
  int n = 0;
  double t0 = 0, h = 0, beta = 0.25;
  Vec a0;                 ///< the given initial acceleration
  Vec u, v, a, r, b, x;   ///< callback workspaces
  bool identity = false;  ///< the last Jacobian is shift_identity * I (given start-up)
  double shift_identity = 1;
  Vec startup_v[2];  ///< V at the last evaluation of each start-up solve (own a0)
  Vec u_prev, v_prev, a_prev;
  double t_prev = 0;
  double a0_norm = 0;
  double last_t = 0;
  std::exception_ptr error;
};

PetscErrorCode read_vec(::Vec from, Vec& to, int n) {
  const PetscScalar* p = nullptr;
  HYGEAR_TS_TRY(VecGetArrayRead(from, &p));
  to = Eigen::Map<const Vec>(p, n);
  return VecRestoreArrayRead(from, &p);
}

PetscErrorCode write_vec(const Vec& from, ::Vec to) {
  PetscScalar* p = nullptr;
  HYGEAR_TS_TRY(VecGetArray(to, &p));
  Eigen::Map<Vec>(p, from.size()) = from;
  return VecRestoreArray(to, &p);
}

/// The two backward-Euler solves of TSALPHA2's start-up (TSAlpha_Restart): the first step, with
/// the parameters (alpha_m, alpha_f, gamma, beta) = (1, 1, 1, 1/2) it sets for them.
bool in_startup(TS ts) {
  PetscInt k = -1;
  PetscReal am = 0, af = 0, g = 0, b = 0;
  if (TSGetStepNumber(ts, &k) != 0 || TSAlpha2GetParams(ts, &am, &af, &g, &b) != 0) return false;
  return k == 0 && am == 1 && af == 1 && g == 1 && b == 0.5;
}

PetscErrorCode alpha2_residual(TS ts, PetscReal t, ::Vec U, ::Vec V, ::Vec A, ::Vec F, void* ctx) {
  Alpha2Context& c = *static_cast<Alpha2Context*>(ctx);
  try {
    HYGEAR_TS_TRY(read_vec(U, c.u, c.n));
    HYGEAR_TS_TRY(read_vec(V, c.v, c.n));
    HYGEAR_TS_TRY(read_vec(A, c.a, c.n));
    if (in_startup(ts)) {
      if (c.settings->given_initial_acceleration) {
        // A = a0/2 in both half steps: V1 = V0 + h a0/4, V2 = V0 + h a0/2, and PETSc's
        // (-3 V0 + 4 V1 - V2)/(h/2) is a0 (alpha_f = alpha_m = 1: A, V are A1, V1).
        c.r = c.a - 0.5 * c.a0;
        return write_vec(c.r, F);
      }
      c.startup_v[t < c.t0 + 0.75 * c.h ? 0 : 1] = c.v;  // the stages end at t0 + h/2, t0 + h
    }
    c.op->residual(t, c.u, c.v, c.a, c.r);
    return write_vec(c.r, F);
  } catch (...) {
    c.error = std::current_exception();
    return PETSC_ERR_USER;
  }
}

PetscErrorCode alpha2_jacobian(TS ts, PetscReal t, ::Vec U, ::Vec V, ::Vec, PetscReal shift_v,
                               PetscReal shift_a, ::Mat, ::Mat, void* ctx) {
  Alpha2Context& c = *static_cast<Alpha2Context*>(ctx);
  try {
    c.identity = c.settings->given_initial_acceleration && in_startup(ts);
    if (c.identity) {
      c.shift_identity = shift_a;  // d(A - a0/2)/dX = shiftA I
      return 0;
    }
    HYGEAR_TS_TRY(read_vec(U, c.u, c.n));
    HYGEAR_TS_TRY(read_vec(V, c.v, c.n));
    c.op->prepare_jacobian(t, c.u, c.v, shift_a, shift_v, 1.0);
    return 0;
  } catch (...) {
    c.error = std::current_exception();
    return PETSC_ERR_USER;
  }
}

PetscErrorCode alpha2_apply(PC pc, ::Vec b, ::Vec x) {
  void* ctx = nullptr;
  HYGEAR_TS_TRY(PCShellGetContext(pc, &ctx));
  Alpha2Context& c = *static_cast<Alpha2Context*>(ctx);
  try {
    HYGEAR_TS_TRY(read_vec(b, c.b, c.n));
    if (c.identity)
      c.x = c.b / c.shift_identity;
    else
      c.op->solve(c.b, c.x);
    return write_vec(c.x, x);
  } catch (...) {
    c.error = std::current_exception();
    return PETSC_ERR_USER;
  }
}

// After every step (and before the first): the state to the observer, a_{n+1} from the Newmark
// relation as TSALPHA2's TSAlpha_StageVecs forms it. Step 0 waits for step 1 when PETSc
// computes a0 itself (known only after its start-up solves).
PetscErrorCode alpha2_monitor(TS ts, PetscInt step, PetscReal t, ::Vec, void* ctx) {
  Alpha2Context& c = *static_cast<Alpha2Context*>(ctx);
  try {
    ::Vec X = nullptr, V = nullptr;
    HYGEAR_TS_TRY(TS2GetSolution(ts, &X, &V));
    HYGEAR_TS_TRY(read_vec(X, c.u, c.n));
    HYGEAR_TS_TRY(read_vec(V, c.v, c.n));
    c.last_t = t;
    const bool given = c.settings->given_initial_acceleration;
    if (step == 0) {
      c.u_prev = c.u, c.v_prev = c.v, c.t_prev = t;
      if (given) {
        c.a_prev = c.a0;
        c.a0_norm = c.a0.lpNorm<Eigen::Infinity>();
        (*c.observer)(0, t, c.u, c.v, c.a_prev);
      }
      return 0;
    }
    if (step == 1 && !given) {
      c.a_prev = (-3 * c.v_prev + 4 * c.startup_v[0] - c.startup_v[1]) / (0.5 * c.h);
      c.a0_norm = c.a_prev.lpNorm<Eigen::Infinity>();
      (*c.observer)(0, c.t_prev, c.u_prev, c.v_prev, c.a_prev);
    }
    const double h = t - c.t_prev;
    c.a = ((c.u - c.u_prev - h * c.v_prev) / (h * h) - (0.5 - c.beta) * c.a_prev) / c.beta;
    (*c.observer)(step, t, c.u, c.v, c.a);
    c.u_prev.swap(c.u), c.v_prev.swap(c.v), c.a_prev.swap(c.a), c.t_prev = t;
    return 0;
  } catch (...) {
    c.error = std::current_exception();
    return PETSC_ERR_USER;
  }
}

/// Owns the PETSc objects of one run.
struct Alpha2Objects {
  TS ts = nullptr;
  ::Vec U = nullptr, V = nullptr, F = nullptr;
  ::Mat J = nullptr;
  ~Alpha2Objects() {
    TSDestroy(&ts);
    VecDestroy(&U);
    VecDestroy(&V);
    VecDestroy(&F);
    MatDestroy(&J);
  }
};

std::string alpha2_where(long step, double t) {
  std::ostringstream s;
  s.precision(10);
  s << "TSALPHA2 step " << step << " (t = " << t << " s)";
  return s.str();
}

}  // namespace

PetscAlpha2Report run_petsc_alpha2(SecondOrderOperator& op, const PetscAlpha2Settings& settings,
                                   double t0, const Vec& u0, const Vec& v0, const Vec& a0, double h,
                                   long steps, const PetscAlpha2Observer& observer) {
  const auto started = std::chrono::steady_clock::now();
  const auto seconds_since = [](std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  };
  linsolve::petsc::initialize();
  const int n = op.size();
  if (u0.size() != n || v0.size() != n || a0.size() != n)
    throw std::invalid_argument("run_petsc_alpha2: u0, v0, a0 must have the operator size");
  const std::string who = "TSALPHA2";
  const auto ok = [&who](PetscErrorCode code, const char* what) {
    linsolve::petsc::check(code, who, what);
  };
  Alpha2Context c;
  c.op = &op;
  c.settings = &settings;
  c.observer = &observer;
  c.n = n;
  c.t0 = t0;
  c.h = h;
  c.a0 = a0;

  Alpha2Objects o;
  ok(VecCreateSeq(PETSC_COMM_SELF, n, &o.U), "VecCreateSeq");
  ok(VecDuplicate(o.U, &o.V), "VecDuplicate");
  ok(VecDuplicate(o.U, &o.F), "VecDuplicate");
  // The Jacobian is the operator's factorisation: a shell that is never multiplied (KSPPREONLY).
  ok(MatCreateShell(PETSC_COMM_SELF, n, n, n, n, &c, &o.J), "MatCreateShell");
  ok(TSCreate(PETSC_COMM_SELF, &o.ts), "TSCreate");
  TS ts = o.ts;
  ok(TSSetType(ts, TSALPHA2), "TSSetType");
  ok(TSSetI2Function(ts, o.F, alpha2_residual, &c), "TSSetI2Function");
  ok(TSSetI2Jacobian(ts, o.J, o.J, alpha2_jacobian, &c), "TSSetI2Jacobian");
  const IntegratorParameters& p = settings.parameters;
  if (settings.radius >= 0)
    ok(TSAlpha2SetRadius(ts, settings.radius), "TSAlpha2SetRadius");
  else  // PETSc weights step n+1: 1 minus HyGear's alpha_m, alpha_f
    ok(TSAlpha2SetParams(ts, 1 - p.alpha_m, 1 - p.alpha_f, p.gamma, p.beta), "TSAlpha2SetParams");
  SNES snes = nullptr;
  ok(TSGetSNES(ts, &snes), "TSGetSNES");
  ok(SNESSetType(snes, SNESNEWTONLS), "SNESSetType");
  SNESLineSearch line_search = nullptr;
  ok(SNESGetLineSearch(snes, &line_search), "SNESGetLineSearch");
  ok(SNESLineSearchSetType(line_search, SNESLINESEARCHBASIC), "SNESLineSearchSetType");
  ok(SNESSetTolerances(snes, PETSC_DEFAULT, settings.snes_rtol, settings.snes_stol,
                       settings.snes_max_iterations, PETSC_DEFAULT),
     "SNESSetTolerances");
  ok(TSSetFromOptions(ts), "TSSetFromOptions");  // -ts_alpha_radius, -snes_* ...
  PetscBool alpha2 = PETSC_FALSE;
  ok(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(ts), TSALPHA2, &alpha2),
     "PetscObjectTypeCompare");
  if (!alpha2) throw std::invalid_argument("ts-check compares TSALPHA2: leave out -ts_type");
  // The comparison's grid and linear solve, whatever the options database says.
  TSAdapt adapt = nullptr;
  ok(TSGetAdapt(ts, &adapt), "TSGetAdapt");
  ok(TSAdaptSetType(adapt, TSADAPTNONE), "TSAdaptSetType");
  ok(TSSetTime(ts, t0), "TSSetTime");
  ok(TSSetTimeStep(ts, h), "TSSetTimeStep");
  ok(TSSetMaxSteps(ts, static_cast<PetscInt>(steps)), "TSSetMaxSteps");
  ok(TSSetMaxTime(ts, t0 + 2 * h * (steps + 1)), "TSSetMaxTime");  // steps end the run
  ok(TSSetExactFinalTime(ts, TS_EXACTFINALTIME_STEPOVER), "TSSetExactFinalTime");
  ok(TSSetErrorIfStepFails(ts, PETSC_TRUE), "TSSetErrorIfStepFails");
  KSP ksp = nullptr;
  ok(SNESGetKSP(snes, &ksp), "SNESGetKSP");
  ok(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
  PC pc = nullptr;
  ok(KSPGetPC(ksp, &pc), "KSPGetPC");
  ok(PCSetType(pc, PCSHELL), "PCSetType");
  ok(PCShellSetContext(pc, &c), "PCShellSetContext");
  ok(PCShellSetApply(pc, alpha2_apply), "PCShellSetApply");
  ok(PCShellSetName(pc, "hygear: the operator's factorisation"), "PCShellSetName");
  ok(TSMonitorSet(ts, alpha2_monitor, &c, nullptr), "TSMonitorSet");

  PetscAlpha2Parameters q;
  ok(TSAlpha2GetParams(ts, &q.alpha_m, &q.alpha_f, &q.gamma, &q.beta), "TSAlpha2GetParams");
  if (!(q.beta > 0))
    throw std::invalid_argument("TSALPHA2 needs beta > 0 (a_{n+1} from u_{n+1}), got " +
                                std::to_string(q.beta));
  if (q.alpha_m == 1 && q.alpha_f == 1 && q.gamma == 1 && q.beta == 0.5)
    throw std::invalid_argument(
        "TSALPHA2 parameters (1, 1, 1, 1/2) are those of its own start-up solves: not comparable");
  c.beta = q.beta;

  ok(write_vec(u0, o.U), "VecGetArray");
  ok(write_vec(v0, o.V), "VecGetArray");
  ok(TS2SetSolution(ts, o.U, o.V), "TS2SetSolution");
  PetscAlpha2Report report;
  report.setup_s = seconds_since(started);
  const auto solving = std::chrono::steady_clock::now();
  const PetscErrorCode code = TSSolve(ts, nullptr);
  report.solve_s = seconds_since(solving);
  PetscInt done = 0;
  TSGetStepNumber(ts, &done);
  if (c.error) {  // a HyGear failure inside a callback, with where PETSc was
    try {
      std::rethrow_exception(c.error);
    } catch (const NumericalError& e) {
      throw NumericalError(alpha2_where(done + 1, c.last_t) + ": " + e.what());
    }
  }
  if (code != 0) {
    PetscReal t = 0;
    TSGetTime(ts, &t);
    SNESConvergedReason snes_reason = SNES_CONVERGED_ITERATING;
    PetscInt snes_its = 0;
    if (SNESGetConvergedReason(snes, &snes_reason) == 0 && snes_reason < 0 &&
        SNESGetIterationNumber(snes, &snes_its) == 0)  // Newton failed: say how
      throw NumericalError(alpha2_where(done + 1, t) + ": SNES did not converge (" +
                           SNESConvergedReasons[snes_reason] + " after " +
                           std::to_string(snes_its) + " iterations)");
    ok(code, alpha2_where(done + 1, t).c_str());
  }
  TSConvergedReason reason = TS_CONVERGED_ITERATING;
  ok(TSGetConvergedReason(ts, &reason), "TSGetConvergedReason");
  if (reason < 0)
    throw NumericalError(alpha2_where(done + 1, c.last_t) +
                         " failed: " + TSConvergedReasons[reason]);
  PetscInt its = 0;
  ok(TSGetSNESIterations(ts, &its), "TSGetSNESIterations");
  report.parameters = q;
  report.steps = done;
  report.newton_iterations = its;
  report.initial_acceleration_norm = c.a0_norm;
  return report;
}

}  // namespace hygear

#undef HYGEAR_TS_TRY  // unity builds: not beyond this file
