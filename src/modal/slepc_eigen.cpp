// SLEPc path (EigenMethod::Slepc, builds with SLEPc only): Krylov-Schur (Stewart, SIAM J.
// Matrix Anal. Appl. 23(3), 2001) on the generalized Hermitian pencil (K, M), EPS_GHEP, with
// the shift-and-invert spectral transformation (K - sigma M)^{-1} M (Ericsson & Ruhe 1980), the
// factor of K - sigma M done by MUMPS inside the ST (Cholesky, KSPPREONLY). SLEPc: Hernandez,
// Roman, Vidal, ACM TOMS 31(3), 2005. PETSC_OPTIONS reach the EPS, its ST and KSP
// (-eps_view, -eps_ncv, -st_ksp_type cg -st_pc_type gamg, ...). PETSc's Vec/Mat are ::Vec/::Mat.
#include <slepceps.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "linsolve/petsc/petsc_context.hpp"  // initialize()
#include "modal/generalized_eigen_detail.hpp"
#include "parallel/mpi_session.hpp"

namespace hygear::modal::detail {

namespace {

// SLEPc starts after PETSc (linsolve::petsc::initialize), so SlepcFinalize leaves PETSc
// running; its shutdown step is registered after PETSc's, and finish_mpi runs the steps in
// reverse order: SlepcFinalize, then PetscFinalize, then MPI_Finalize.
void initialize_slepc() {
  linsolve::petsc::initialize();
  PetscBool started = PETSC_FALSE;
  SlepcInitialized(&started);
  if (started) return;
  if (SlepcInitializeNoArguments() != 0) throw std::runtime_error("SLEPc: SlepcInitialize failed");
  parallel::at_finish([] {
    PetscBool finalized = PETSC_FALSE;
    SlepcFinalized(&finalized);
    if (!finalized) SlepcFinalize();
  });
}

// Throws NumericalError("<who>: SLEPc <what> failed: <PETSc's message>") when code is not 0.
// The message is PETSc's specific one (the first error's text, e.g. "MUMPS error in numerical
// factorization"), its generic one otherwise.
void check(PetscErrorCode code, const std::string& who, const char* what) {
  if (code == 0) return;
  const char* generic = nullptr;
  char* specific = nullptr;
  PetscErrorMessage(code, &generic, &specific);
  std::string text = specific && *specific ? specific : generic ? generic : "PETSc error";
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  throw NumericalError(who + ": SLEPc " + what + " failed: " + text + " (PETSc error " +
                       std::to_string(static_cast<int>(code)) + ")");
}

// A sequential AIJ matrix over a copy of a symmetric SpMat's arrays: compressed column storage
// of a symmetric matrix is its compressed row storage (to the symmetry check's tolerance), so
// the copy needs no transposition. PETSc uses the copy in place: both live and die together.
struct PetscMatrix {
  std::vector<PetscInt> row_ptr, col;
  std::vector<PetscScalar> val;
  ::Mat mat = nullptr;

  PetscMatrix(const SpMat& A, const std::string& who) {
    const SpMat* a = &A;
    SpMat compressed;
    if (!A.isCompressed()) {
      compressed = A;
      compressed.makeCompressed();
      a = &compressed;
    }
    const auto n = static_cast<PetscInt>(a->rows());
    const auto nnz = static_cast<std::size_t>(a->nonZeros());
    row_ptr.assign(a->outerIndexPtr(), a->outerIndexPtr() + n + 1);
    col.assign(a->innerIndexPtr(), a->innerIndexPtr() + nnz);
    val.assign(a->valuePtr(), a->valuePtr() + nnz);
    check(MatCreateSeqAIJWithArrays(PETSC_COMM_SELF, n, n, row_ptr.data(), col.data(), val.data(),
                                    &mat),
          who, "MatCreateSeqAIJWithArrays");
    // Symmetric for good: PCCHOLESKY may factor K - sigma M (and MUMPS take one triangle).
    check(MatSetOption(mat, MAT_SYMMETRIC, PETSC_TRUE), who, "MatSetOption");
    check(MatSetOption(mat, MAT_SYMMETRY_ETERNAL, PETSC_TRUE), who, "MatSetOption");
  }
  ~PetscMatrix() {
    if (mat) MatDestroy(&mat);
  }
  PetscMatrix(const PetscMatrix&) = delete;
  PetscMatrix& operator=(const PetscMatrix&) = delete;
};

// True when every stored entry of M has a stored place in K (both compressed, sorted columns).
bool pattern_contains(const SpMat& K, const SpMat& M) {
  for (Eigen::Index j = 0; j < M.outerSize(); ++j) {
    SpMat::InnerIterator k(K, j);
    for (SpMat::InnerIterator m(M, j); m; ++m) {
      while (k && k.index() < m.index()) ++k;
      if (!k || k.index() != m.index()) return false;
    }
  }
  return true;
}

struct EpsHandle {
  EPS eps = nullptr;
  ::Vec x = nullptr;
  ~EpsHandle() {
    if (x) VecDestroy(&x);
    if (eps) EPSDestroy(&eps);
  }
};

// "slepc/mumps" by default; "slepc/<factor package>" for another direct solve, and
// "slepc/<ksp>+<pc>" when PETSc options make the ST's solve iterative.
std::string method_name(KSP ksp) {
  PC pc = nullptr;
  KSPType ksp_type = nullptr;
  PCType pc_type = nullptr;
  KSPGetPC(ksp, &pc);
  KSPGetType(ksp, &ksp_type);
  PCGetType(pc, &pc_type);
  const std::string k = ksp_type ? ksp_type : "?", p = pc_type ? pc_type : "?";
  if (k == KSPPREONLY && (p == PCCHOLESKY || p == PCLU)) {
    MatSolverType package = nullptr;
    PCFactorGetMatSolverType(pc, &package);
    return std::string("slepc/") + (package ? package : "petsc");
  }
  return "slepc/" + k + "+" + p;
}

// The ST's factor of K - sigma M: a failed factorisation is a NumericalError, and its inertia
// (MUMPS's LDL^T reports it) tells whether sigma lies below every eigenvalue: the number of
// negative pivots of K - sigma M is the number of eigenvalues below sigma (Sylvester).
void check_factor(KSP ksp, double sigma, const std::string& who) {
  PC pc = nullptr;
  KSPGetPC(ksp, &pc);
  PCFailedReason reason = PC_NOERROR;
  PCGetFailedReason(pc, &reason);
  if (reason != PC_NOERROR) {
    std::ostringstream os;
    os << who << ": cannot factorize K - sigma*M with sigma = " << sigma << " (PETSc "
       << PCFailedReasons[reason] << ")";
    throw NumericalError(os.str());
  }
  PCType type = nullptr;
  PCGetType(pc, &type);
  if (!type || std::string(type) != PCCHOLESKY) return;
  ::Mat F = nullptr;
  if (PCFactorGetMatrix(pc, &F) != 0 || !F) return;
  // Negative pivots only: MUMPS counts zero ones with null-pivot detection (ICNTL(24)) alone.
  PetscInt negative = 0;
  if (MatGetInertia(F, &negative, nullptr, nullptr) != 0) return;  // not every package has it
  if (negative > 0) {
    std::ostringstream os;
    os << who << ": K - sigma*M with sigma = " << sigma << " is indefinite (" << negative
       << " negative pivots: sigma lies above " << negative
       << " eigenvalues); choose a shift below the lowest eigenvalue";
    throw NumericalError(os.str());
  }
}

}  // namespace

EigenResult solve_slepc(const SpMat& K, const SpMat& M, int count, const EigenOptions& options) {
  std::string who = "slepc/mumps";
  // EPS_GHEP needs M positive definite (the M-inner product): a clear message beforehand.
  Eigen::SimplicialLLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> mass_llt(M);
  if (mass_llt.info() != Eigen::Success)
    throw NumericalError(who + " eigen: mass matrix is not positive definite");
  initialize_slepc();

  // K stored on the union of both patterns (explicit zeros where only M has entries), so that
  // the ST forms K - sigma M by one MatAXPY on K's pattern (SUBSET_NONZERO_PATTERN).
  const bool contains = K.isCompressed() && M.isCompressed() && pattern_contains(K, M);
  SpMat union_pattern;
  if (!contains) union_pattern = K + 0.0 * M;
  const PetscMatrix Kp(contains ? K : union_pattern, who), Mp(M, who);
  EpsHandle h;
  const Eigen::Index n = K.rows();
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * count + 1, 20));
  check(EPSCreate(PETSC_COMM_SELF, &h.eps), who, "EPSCreate");
  check(EPSSetOperators(h.eps, Kp.mat, Mp.mat), who, "EPSSetOperators");
  check(EPSSetProblemType(h.eps, EPS_GHEP), who, "EPSSetProblemType");
  check(EPSSetType(h.eps, EPSKRYLOVSCHUR), who, "EPSSetType");
  // The same subspace, tolerance and restart limit as the Spectra path.
  check(EPSSetDimensions(h.eps, count, static_cast<PetscInt>(ncv), PETSC_DEFAULT), who,
        "EPSSetDimensions");
  check(EPSSetTolerances(h.eps, options.tolerance, 1000), who, "EPSSetTolerances");
  check(EPSSetWhichEigenpairs(h.eps, EPS_TARGET_MAGNITUDE), who, "EPSSetWhichEigenpairs");
  check(EPSSetTarget(h.eps, options.shift), who, "EPSSetTarget");
  // Purification (one more solve per eigenvector) removes components in M's null space; M is
  // positive definite here (checked above), as Spectra's path assumes too.
  check(EPSSetPurify(h.eps, PETSC_FALSE), who, "EPSSetPurify");
  ST st = nullptr;
  KSP ksp = nullptr;
  PC pc = nullptr;
  check(EPSGetST(h.eps, &st), who, "EPSGetST");
  check(STSetType(st, STSINVERT), who, "STSetType");
  check(STSetMatStructure(st, SUBSET_NONZERO_PATTERN), who, "STSetMatStructure");
  check(STGetKSP(st, &ksp), who, "STGetKSP");
  check(KSPSetType(ksp, KSPPREONLY), who, "KSPSetType");
  check(KSPGetPC(ksp, &pc), who, "KSPGetPC");
  check(PCSetType(pc, PCCHOLESKY), who, "PCSetType");
  check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), who, "PCFactorSetMatSolverType");
  check(EPSSetFromOptions(h.eps), who, "EPSSetFromOptions");  // PETSC_OPTIONS: -eps_*, -st_*
  // A factorisation chosen by the options (-st_pc_type lu) stays MUMPS's unless they name
  // another package (-st_pc_factor_mat_solver_type).
  PCType pc_type = nullptr;
  check(PCGetType(pc, &pc_type), who, "PCGetType");
  const char* prefix = nullptr;
  check(PCGetOptionsPrefix(pc, &prefix), who, "PCGetOptionsPrefix");
  PetscBool package_given = PETSC_FALSE;
  check(PetscOptionsHasName(nullptr, prefix, "-pc_factor_mat_solver_type", &package_given), who,
        "PetscOptionsHasName");
  const bool factor =
      pc_type && (std::string(pc_type) == PCLU || std::string(pc_type) == PCCHOLESKY);
  if (factor && !package_given)
    check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), who, "PCFactorSetMatSolverType");
  who = method_name(ksp);
  // Krylov-Schur needs (K - sigma M)^{-1} itself: a preconditioner applied once is no solve.
  KSPType ksp_type = nullptr;
  EPSType eps_type = nullptr;
  check(KSPGetType(ksp, &ksp_type), who, "KSPGetType");
  check(EPSGetType(h.eps, &eps_type), who, "EPSGetType");
  if (ksp_type && std::string(ksp_type) == KSPPREONLY && !factor && eps_type &&
      std::string(eps_type) == EPSKRYLOVSCHUR)
    throw std::invalid_argument(who +
                                ": -st_ksp_type preonly with a preconditioner that is not a "
                                "factorisation does not solve K - sigma*M; add an iterative "
                                "-st_ksp_type (cg, gmres) or use -st_pc_type cholesky or lu");
  check(EPSSetUp(h.eps), who, "EPSSetUp (with the factorisation of K - sigma*M)");
  check_factor(ksp, options.shift, who);
  check(EPSSolve(h.eps), who, "EPSSolve");

  PetscInt nconv = 0, its = 0;
  EPSConvergedReason reason = EPS_CONVERGED_ITERATING;
  check(EPSGetConverged(h.eps, &nconv), who, "EPSGetConverged");
  check(EPSGetIterationNumber(h.eps, &its), who, "EPSGetIterationNumber");
  check(EPSGetConvergedReason(h.eps, &reason), who, "EPSGetConvergedReason");
  if (reason < 0 || nconv < count) {
    PetscInt nev = 0, used_ncv = 0, mpd = 0;  // ncv as the options may have changed it
    EPSGetDimensions(h.eps, &nev, &used_ncv, &mpd);
    std::ostringstream os;
    os << who << ": SLEPc " << (eps_type ? eps_type : "EPS") << " converged " << nconv << " of "
       << count << " eigenpairs in " << its << " restarts (ncv = " << used_ncv
       << ", reason: " << EPSConvergedReasons[reason] << ")";
    throw NumericalError(os.str());
  }
  EigenResult result;
  result.omega2.resize(count);
  result.modes.resize(n, count);
  check(MatCreateVecs(Kp.mat, &h.x, nullptr), who, "MatCreateVecs");
  // Ordered by |lambda - sigma|: with sigma below the spectrum, the count lowest.
  for (int j = 0; j < count; ++j) {
    PetscScalar re = 0, im = 0;
    check(EPSGetEigenpair(h.eps, j, &re, &im, h.x, nullptr), who, "EPSGetEigenpair");
    result.omega2[j] = re;
    const PetscScalar* x = nullptr;
    check(VecGetArrayRead(h.x, &x), who, "VecGetArrayRead");
    result.modes.col(j) = Eigen::Map<const Vec>(x, n);
    check(VecRestoreArrayRead(h.x, &x), who, "VecRestoreArrayRead");
  }
  result.method = who;
  return result;
}

}  // namespace hygear::modal::detail
