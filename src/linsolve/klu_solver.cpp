#include "linsolve/klu_solver.hpp"

#include <klu.h>

#include <string>

namespace hygear::linsolve {

namespace {

std::string klu_status_text(int status) {
  switch (status) {
    case KLU_OK:
      return "ok";
    case KLU_SINGULAR:
      return "matrix is singular";
    case KLU_OUT_OF_MEMORY:
      return "out of memory";
    case KLU_INVALID:
      return "invalid input";
    case KLU_TOO_LARGE:
      return "integer overflow";
    default:
      return "status " + std::to_string(status);
  }
}

// KLU's prototypes take non-const pointers but do not modify the inputs.
int* ptr(const int* p) {
  return const_cast<int*>(p);
}
double* ptr(const double* p) {
  return const_cast<double*>(p);
}

}  // namespace

struct KluSolver::Impl {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;

  Impl() { klu_defaults(&common); }  // halt_if_singular = TRUE
  ~Impl() {
    free_numeric();
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
  void free_numeric() {
    if (numeric) klu_free_numeric(&numeric, &common);
  }
};

KluSolver::KluSolver() : impl_(std::make_unique<Impl>()) {}
KluSolver::~KluSolver() = default;

void KluSolver::do_analyze(const SpMat& A) {
  impl_->free_numeric();
  if (impl_->symbolic) klu_free_symbolic(&impl_->symbolic, &impl_->common);
  impl_->symbolic = klu_analyze(static_cast<int>(A.rows()), ptr(A.outerIndexPtr()),
                                ptr(A.innerIndexPtr()), &impl_->common);
  if (!impl_->symbolic) fail("symbolic analysis failed: " + klu_status_text(impl_->common.status));
}

void KluSolver::do_factorize(const SpMat& A) {
  impl_->free_numeric();
  klu_common& c = impl_->common;
  impl_->numeric = klu_factor(ptr(A.outerIndexPtr()), ptr(A.innerIndexPtr()), ptr(A.valuePtr()),
                              impl_->symbolic, &c);
  if (c.status == KLU_SINGULAR) {
    impl_->free_numeric();
    fail("matrix is singular (zero pivot in column " + std::to_string(c.singular_col) + ")");
  }
  if (!impl_->numeric || c.status != KLU_OK) {
    impl_->free_numeric();
    fail("numeric factorization failed: " + klu_status_text(c.status));
  }
  if (!klu_rcond(impl_->symbolic, impl_->numeric, &c))
    fail("condition estimate failed: " + klu_status_text(c.status));
  check_rcond(c.rcond);
}

void KluSolver::do_solve(const Vec& b, Vec& x) const {
  x = b;  // klu_solve overwrites the right-hand side with the solution
  const int n = static_cast<int>(b.size());
  if (!klu_solve(impl_->symbolic, impl_->numeric, n, 1, x.data(), &impl_->common))
    fail("solve failed: " + klu_status_text(impl_->common.status));
}

}  // namespace hygear::linsolve
