#include "linsolve/petsc/petsc_solver.hpp"

#include <petscksp.h>

#include <string>
#include <vector>

#include "linsolve/petsc/petsc_context.hpp"

namespace hygear::linsolve {

namespace {

std::string failed_reason_text(PCFailedReason r) {
  switch (r) {
    case PC_FACTOR_STRUCT_ZEROPIVOT:
      return "structurally zero pivot";
    case PC_FACTOR_NUMERIC_ZEROPIVOT:
      return "matrix is singular (zero pivot)";
    case PC_FACTOR_OUTMEMORY:
      return "out of memory in the factorisation";
    case PC_FACTOR_OTHER:
      return "factorisation failed";
    case PC_INCONSISTENT_RHS:
      return "inconsistent right-hand side";
    case PC_SUBPC_ERROR:
      return "a sub-preconditioner failed";
    default:
      return "preconditioner set-up failed (reason " + std::to_string(static_cast<int>(r)) + ")";
  }
}

}  // namespace

struct PetscSolver::Impl {
  // CSR copy of the CSC input: row_ptr/col of A's pattern, csr_of[k] = the CSR slot of A's
  // k-th stored value, so a refactorisation only scatters values.
  std::vector<PetscInt> row_ptr, col;
  std::vector<PetscScalar> val;
  std::vector<PetscInt> csr_of;
  ::Mat matrix = nullptr;
  KSP ksp = nullptr;
  ::Vec b = nullptr, x = nullptr;  ///< array-less vectors: the caller's arrays are placed in
  bool direct = true;              ///< KSPPREONLY with a factorisation (else iterative)

  ~Impl() { destroy(); }
  void destroy_ksp() {
    if (ksp) KSPDestroy(&ksp);
  }
  void destroy() {
    destroy_ksp();
    if (matrix) MatDestroy(&matrix);
    if (b) VecDestroy(&b);
    if (x) VecDestroy(&x);
  }
};

PetscSolver::PetscSolver() : impl_(std::make_unique<Impl>()) {
  petsc::initialize();
}
PetscSolver::~PetscSolver() = default;

void PetscSolver::do_analyze(const SpMat& A) {
  Impl& m = *impl_;
  m.destroy();
  const auto n = static_cast<PetscInt>(A.rows());
  const auto nnz = static_cast<std::size_t>(A.nonZeros());
  m.row_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t k = 0; k < nnz; ++k) ++m.row_ptr[A.innerIndexPtr()[k] + 1];
  for (PetscInt i = 0; i < n; ++i) m.row_ptr[i + 1] += m.row_ptr[i];
  m.col.assign(nnz, 0);
  m.val.assign(nnz, 0.0);
  m.csr_of.assign(nnz, 0);
  std::vector<PetscInt> next(m.row_ptr.begin(), m.row_ptr.end() - 1);
  for (PetscInt j = 0; j < n; ++j)  // columns in order: each CSR row's columns come sorted
    for (int k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
      const PetscInt slot = next[A.innerIndexPtr()[k]]++;
      m.col[slot] = j;
      m.csr_of[k] = slot;
    }
  petsc::check(MatCreateSeqAIJWithArrays(PETSC_COMM_SELF, n, n, m.row_ptr.data(), m.col.data(),
                                         m.val.data(), &m.matrix),
               name(), "MatCreateSeqAIJWithArrays");
  petsc::check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n, nullptr, &m.b), name(), "VecCreate");
  petsc::check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n, nullptr, &m.x), name(), "VecCreate");
}

void PetscSolver::do_factorize(const SpMat& A) {
  Impl& m = *impl_;
  // Values written through MatSeqAIJGetArray/RestoreArray: PETSc then knows they changed and
  // the PC refactors (reusing MUMPS's symbolic analysis, the pattern being the same).
  PetscScalar* values = nullptr;
  petsc::check(MatSeqAIJGetArray(m.matrix, &values), name(), "MatSeqAIJGetArray");
  const auto nnz = static_cast<std::size_t>(A.nonZeros());
  for (std::size_t k = 0; k < nnz; ++k) values[m.csr_of[k]] = A.valuePtr()[k];
  petsc::check(MatSeqAIJRestoreArray(m.matrix, &values), name(), "MatSeqAIJRestoreArray");
  if (!m.ksp) {
    petsc::check(KSPCreate(PETSC_COMM_SELF, &m.ksp), name(), "KSPCreate");
    petsc::check(KSPSetType(m.ksp, KSPPREONLY), name(), "KSPSetType");
    PC pc = nullptr;
    petsc::check(KSPGetPC(m.ksp, &pc), name(), "KSPGetPC");
    petsc::check(PCSetType(pc, PCLU), name(), "PCSetType");
    petsc::check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), name(), "PCFactorSetMatSolverType");
    petsc::check(KSPSetOperators(m.ksp, m.matrix, m.matrix), name(), "KSPSetOperators");
    petsc::check(KSPSetFromOptions(m.ksp), name(), "KSPSetFromOptions");  // -ksp_type, -pc_type
    PCType type = nullptr;
    petsc::check(PCGetType(pc, &type), name(), "PCGetType");
    const std::string pc_type = type ? type : "";
    m.direct = pc_type == PCLU || pc_type == PCCHOLESKY;
    if (m.direct) {
      // MUMPS: detect null pivots (ICNTL(24)) so a singular matrix fails here, not in a solve.
      petsc::check(PCFactorSetUpMatSolverType(pc), name(), "PCFactorSetUpMatSolverType");
      MatSolverType solver = nullptr;
      petsc::check(PCFactorGetMatSolverType(pc, &solver), name(), "PCFactorGetMatSolverType");
      if (solver && std::string(solver) == MATSOLVERMUMPS) {
        ::Mat F = nullptr;
        petsc::check(PCFactorGetMatrix(pc, &F), name(), "PCFactorGetMatrix");
        petsc::check(MatMumpsSetIcntl(F, 24, 1), name(), "MatMumpsSetIcntl");
      }
    }
  } else {
    petsc::check(KSPSetOperators(m.ksp, m.matrix, m.matrix), name(), "KSPSetOperators");
  }
  const PetscErrorCode code = KSPSetUp(m.ksp);
  PC pc = nullptr;
  KSPGetPC(m.ksp, &pc);
  PCFailedReason reason = PC_NOERROR;
  if (code == 0) PCGetFailedReason(pc, &reason);
  if (code == 0 && reason == PC_NOERROR && m.direct) {
    MatSolverType solver = nullptr;
    PCFactorGetMatSolverType(pc, &solver);
    if (solver && std::string(solver) == MATSOLVERMUMPS) {
      ::Mat F = nullptr;
      PCFactorGetMatrix(pc, &F);
      PetscInt null_pivots = 0;
      MatMumpsGetInfog(F, 28, &null_pivots);
      if (null_pivots > 0) reason = PC_FACTOR_NUMERIC_ZEROPIVOT;
    }
  }
  if (code != 0 || reason != PC_NOERROR) {
    m.destroy_ksp();  // a failed factor is not reused: the next factorize starts afresh
    if (code != 0) petsc::check(code, name(), "KSPSetUp (factorisation)");
    fail(failed_reason_text(reason));
  }
}

void PetscSolver::do_solve(const Vec& b, Vec& x) const {
  Impl& m = *impl_;
  petsc::check(VecPlaceArray(m.b, const_cast<PetscScalar*>(b.data())), name(), "VecPlaceArray");
  petsc::check(VecPlaceArray(m.x, x.data()), name(), "VecPlaceArray");
  const PetscErrorCode code = KSPSolve(m.ksp, m.b, m.x);
  VecResetArray(m.b);
  VecResetArray(m.x);
  petsc::check(code, name(), "KSPSolve");
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  KSPGetConvergedReason(m.ksp, &reason);
  if (reason < 0) {
    PetscInt its = 0;
    KSPGetIterationNumber(m.ksp, &its);
    fail(std::string("the linear solve diverged (") + KSPConvergedReasons[reason] + " after " +
         std::to_string(its) + " iterations)");
  }
}

}  // namespace hygear::linsolve
