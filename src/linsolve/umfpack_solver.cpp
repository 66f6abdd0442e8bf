#include "linsolve/umfpack_solver.hpp"

#include <umfpack.h>

#include <string>
#include <vector>

namespace hygear::linsolve {

namespace {

std::string umfpack_status_text(int status) {
  switch (status) {
    case UMFPACK_OK:
      return "ok";
    case UMFPACK_WARNING_singular_matrix:
      return "matrix is singular";
    case UMFPACK_WARNING_determinant_underflow:
      return "determinant underflow";
    case UMFPACK_WARNING_determinant_overflow:
      return "determinant overflow";
    case UMFPACK_ERROR_out_of_memory:
      return "out of memory";
    case UMFPACK_ERROR_invalid_Numeric_object:
      return "invalid Numeric object";
    case UMFPACK_ERROR_invalid_Symbolic_object:
      return "invalid Symbolic object";
    case UMFPACK_ERROR_argument_missing:
      return "argument missing";
    case UMFPACK_ERROR_n_nonpositive:
      return "n <= 0";
    case UMFPACK_ERROR_invalid_matrix:
      return "invalid matrix";
    case UMFPACK_ERROR_different_pattern:
      return "pattern changed since the analysis";
    case UMFPACK_ERROR_invalid_system:
      return "invalid system";
    case UMFPACK_ERROR_invalid_permutation:
      return "invalid permutation";
    case UMFPACK_ERROR_ordering_failed:
      return "ordering failed";
    case UMFPACK_ERROR_internal_error:
      return "internal error";
    default:
      return "status " + std::to_string(status);
  }
}

}  // namespace

struct UmfpackSolver::Impl {
  void* symbolic = nullptr;
  void* numeric = nullptr;
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  SpMat matrix;  ///< copy of the factorized matrix: umfpack_di_solve's iterative refinement uses A
  mutable std::vector<int> wi;    ///< umfpack_di_wsolve workspace (n)
  mutable std::vector<double> w;  ///< umfpack_di_wsolve workspace (5 n with refinement)

  // Gear-model matrices are structurally symmetric (stiffness, damping, the gyroscopic terms'
  // skew pattern): the symmetric strategy (AMD on A + A^T, diagonal pivots preferred) keeps the
  // fill of FE rims low where the automatic choice may fall back to COLAMD.
  Impl() {
    umfpack_di_defaults(control);
    control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  }
  ~Impl() {
    free_numeric();
    if (symbolic) umfpack_di_free_symbolic(&symbolic);
  }
  void free_numeric() {
    if (numeric) umfpack_di_free_numeric(&numeric);
  }
};

UmfpackSolver::UmfpackSolver() : impl_(std::make_unique<Impl>()) {}
UmfpackSolver::~UmfpackSolver() = default;

void UmfpackSolver::do_analyze(const SpMat& A) {
  impl_->free_numeric();
  if (impl_->symbolic) umfpack_di_free_symbolic(&impl_->symbolic);
  const int n = static_cast<int>(A.rows());
  // Ax = nullptr: the values are only used for statistics, so the analysis is purely
  // structural and stays valid for any values on this pattern.
  const int status = umfpack_di_symbolic(n, n, A.outerIndexPtr(), A.innerIndexPtr(), nullptr,
                                         &impl_->symbolic, impl_->control, impl_->info);
  if (status != UMFPACK_OK) fail("symbolic analysis failed: " + umfpack_status_text(status));
}

void UmfpackSolver::do_factorize(const SpMat& A) {
  impl_->free_numeric();
  impl_->matrix = A;
  const int status =
      umfpack_di_numeric(A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), impl_->symbolic,
                         &impl_->numeric, impl_->control, impl_->info);
  // UMFPACK_WARNING_singular_matrix still returns a Numeric object (with a zero pivot): reject.
  if (status < UMFPACK_OK || status == UMFPACK_WARNING_singular_matrix) {
    impl_->free_numeric();
    fail("numeric factorization failed: " + umfpack_status_text(status));
  }
  check_rcond(impl_->info[UMFPACK_RCOND]);
}

void UmfpackSolver::do_solve(const Vec& b, Vec& x) const {
  const SpMat& A = impl_->matrix;
  const auto n = static_cast<std::size_t>(b.size());
  impl_->wi.resize(n), impl_->w.resize(5 * n);
  const int status = umfpack_di_wsolve(
      UMFPACK_A, A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), x.data(), b.data(),
      impl_->numeric, impl_->control, impl_->info, impl_->wi.data(), impl_->w.data());
  if (status != UMFPACK_OK) fail("solve failed: " + umfpack_status_text(status));
}

}  // namespace hygear::linsolve
