#include "linsolve/petsc/ksp_engine.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "linsolve/petsc/petsc_context.hpp"

namespace hygear::linsolve::petsc {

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

KspEngine::KspEngine(MPI_Comm comm, std::string who, std::string prefix)
    : comm_(comm), who_(std::move(who)), prefix_(std::move(prefix)) {
  initialize();
  MPI_Comm_size(comm_, &ranks_);
}

KspEngine::~KspEngine() {
  destroy();
}

void KspEngine::destroy_ksp() {
  if (ksp_) KSPDestroy(&ksp_);
}

void KspEngine::destroy() {
  destroy_ksp();
  if (matrix_) MatDestroy(&matrix_);
  if (b_) VecDestroy(&b_);
  if (x_) VecDestroy(&x_);
}

void KspEngine::fail(const std::string& reason) const {
  throw NumericalError(who_ + ": " + reason);
}

void KspEngine::check(PetscErrorCode code, const char* what) const {
  petsc::check(code, who_, what);
}

void KspEngine::set_pattern(PetscInt n, std::vector<PetscInt> row_ptr, std::vector<PetscInt> col,
                            const std::vector<PetscScalar>& near_null, int null_count,
                            int block_size) {
  destroy();
  row_ptr_ = std::move(row_ptr);
  col_ = std::move(col);
  const PetscInt m = local_rows();
  if (ranks_ == 1) {
    val_.assign(col_.size(), 0.0);
    check(
        MatCreateSeqAIJWithArrays(comm_, n, n, row_ptr_.data(), col_.data(), val_.data(), &matrix_),
        "MatCreateSeqAIJWithArrays");
  } else {
    check(MatCreateMPIAIJWithArrays(comm_, m, m, n, n, row_ptr_.data(), col_.data(), nullptr,
                                    &matrix_),
          "MatCreateMPIAIJWithArrays");
  }
  if (block_size > 1 && n % block_size == 0 && m % block_size == 0)
    check(MatSetBlockSize(matrix_, block_size), "MatSetBlockSize");
  if (null_count > 0) {
    std::vector<::Vec> vectors(static_cast<std::size_t>(null_count));
    for (int c = 0; c < null_count; ++c) {
      ::Vec& v = vectors[static_cast<std::size_t>(c)];
      check(MatCreateVecs(matrix_, &v, nullptr), "MatCreateVecs");
      PetscScalar* data = nullptr;
      VecGetArray(v, &data);
      const auto first = near_null.begin() + static_cast<std::ptrdiff_t>(c) * m;
      std::copy(first, first + m, data);
      VecRestoreArray(v, &data);
    }
    MatNullSpace space = nullptr;
    check(MatNullSpaceCreate(comm_, PETSC_FALSE, null_count, vectors.data(), &space),
          "MatNullSpaceCreate");
    check(MatSetNearNullSpace(matrix_, space), "MatSetNearNullSpace");
    MatNullSpaceDestroy(&space);  // the matrix keeps its reference
    for (::Vec& v : vectors) VecDestroy(&v);
  }
  for (::Vec* v : {&b_, &x_})
    check(ranks_ == 1 ? VecCreateSeqWithArray(comm_, 1, n, nullptr, v)
                      : VecCreateMPIWithArray(comm_, 1, m, n, nullptr, v),
          "VecCreateWithArray");
}

void KspEngine::create_ksp() {
  check(KSPCreate(comm_, &ksp_), "KSPCreate");
  check(KSPSetType(ksp_, KSPPREONLY), "KSPSetType");
  PC pc = nullptr;
  check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  check(PCSetType(pc, PCLU), "PCSetType");
  check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
  check(KSPSetOperators(ksp_, matrix_, matrix_), "KSPSetOperators");
  if (!prefix_.empty()) check(KSPSetOptionsPrefix(ksp_, prefix_.c_str()), "KSPSetOptionsPrefix");
  check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");  // -ksp_type, -pc_type
  PCType type = nullptr;
  check(PCGetType(pc, &type), "PCGetType");
  const std::string pc_type = type ? type : "";
  direct_ = pc_type == PCLU || pc_type == PCCHOLESKY;
  if (!direct_) return;
  // MUMPS: detect null pivots (ICNTL(24)) so a singular matrix fails here, not in a solve.
  check(PCFactorSetUpMatSolverType(pc), "PCFactorSetUpMatSolverType");
  MatSolverType solver = nullptr;
  check(PCFactorGetMatSolverType(pc, &solver), "PCFactorGetMatSolverType");
  if (solver && std::string(solver) == MATSOLVERMUMPS) {
    ::Mat F = nullptr;
    check(PCFactorGetMatrix(pc, &F), "PCFactorGetMatrix");
    check(MatMumpsSetIcntl(F, 24, 1), "MatMumpsSetIcntl");
  }
}

void KspEngine::factorize(const PetscScalar* values) {
  if (ranks_ == 1) {
    // Written through MatSeqAIJGetArray/RestoreArray: PETSc then knows the values changed and
    // the PC refactors (reusing MUMPS's symbolic analysis, the pattern being the same).
    PetscScalar* a = nullptr;
    check(MatSeqAIJGetArray(matrix_, &a), "MatSeqAIJGetArray");
    std::copy(values, values + col_.size(), a);
    check(MatSeqAIJRestoreArray(matrix_, &a), "MatSeqAIJRestoreArray");
  } else {
    check(MatUpdateMPIAIJWithArray(matrix_, values), "MatUpdateMPIAIJWithArray");
  }
  if (!ksp_)
    create_ksp();
  else
    check(KSPSetOperators(ksp_, matrix_, matrix_), "KSPSetOperators");
  const PetscErrorCode code = KSPSetUp(ksp_);
  PC pc = nullptr;
  KSPGetPC(ksp_, &pc);
  PCFailedReason reason = PC_NOERROR;
  if (code == 0) PCGetFailedReason(pc, &reason);
  if (code == 0 && reason == PC_NOERROR && direct_) {
    MatSolverType solver = nullptr;
    PCFactorGetMatSolverType(pc, &solver);
    if (solver && std::string(solver) == MATSOLVERMUMPS) {
      ::Mat F = nullptr;
      PCFactorGetMatrix(pc, &F);
      PetscInt null_pivots = 0;
      MatMumpsGetInfog(F, 28, &null_pivots);  // global: the same on every rank
      if (null_pivots > 0) reason = PC_FACTOR_NUMERIC_ZEROPIVOT;
    }
  }
  if (code != 0 || reason != PC_NOERROR) {
    destroy_ksp();  // a failed factor is not reused: the next factorize starts afresh
    if (code != 0) check(code, "KSPSetUp (factorisation)");
    fail(failed_reason_text(reason));
  }
}

void KspEngine::solve(const PetscScalar* b, PetscScalar* x) {
  check(VecPlaceArray(b_, b), "VecPlaceArray");
  check(VecPlaceArray(x_, x), "VecPlaceArray");
  const PetscErrorCode code = KSPSolve(ksp_, b_, x_);
  VecResetArray(b_);
  VecResetArray(x_);
  check(code, "KSPSolve");
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  KSPGetConvergedReason(ksp_, &reason);
  if (reason < 0) {
    PetscInt its = 0;
    KSPGetIterationNumber(ksp_, &its);
    fail(std::string("the linear solve diverged (") + KSPConvergedReasons[reason] + " after " +
         std::to_string(its) + " iterations)");
  }
}

}  // namespace hygear::linsolve::petsc
