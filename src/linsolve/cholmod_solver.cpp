#include "linsolve/cholmod_solver.hpp"

#include <cholmod.h>

#include <string>

#include "linsolve/matrix_checks.hpp"

namespace hygear::linsolve {

namespace {

// Non-owning CHOLMOD view of an Eigen compressed column matrix. stype = -1: CHOLMOD reads only
// the lower triangle and ignores the upper one, so the full (both-triangle) storage can be
// passed without copying. CHOLMOD does not modify its input (hence the const_casts).
cholmod_sparse lower_view(const SpMat& A) {
  cholmod_sparse s{};
  s.nrow = static_cast<std::size_t>(A.rows());
  s.ncol = static_cast<std::size_t>(A.cols());
  s.nzmax = static_cast<std::size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.x = const_cast<double*>(A.valuePtr());
  s.stype = -1;
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;  // Eigen keeps inner indices sorted in compressed mode
  s.packed = 1;
  return s;
}

std::string cholmod_status_text(int status) {
  switch (status) {
    case CHOLMOD_OK:
      return "ok";
    case CHOLMOD_NOT_INSTALLED:
      return "method not installed";
    case CHOLMOD_OUT_OF_MEMORY:
      return "out of memory";
    case CHOLMOD_TOO_LARGE:
      return "integer overflow";
    case CHOLMOD_INVALID:
      return "invalid input";
    case CHOLMOD_GPU_PROBLEM:
      return "GPU error";
    case CHOLMOD_NOT_POSDEF:
      return "matrix is not positive definite";
    case CHOLMOD_DSMALL:
      return "tiny diagonal entry in D";
    default:
      return "status " + std::to_string(status);
  }
}

}  // namespace

struct CholmodSolver::Impl {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  // cholmod_solve2's solution and workspaces, kept between solves (resized by CHOLMOD).
  cholmod_dense* x = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;

  Impl() {
    cholmod_start(&common);
    common.print = 0;  // failures are reported by exceptions, not on stderr
    // LL' on the simplicial path too (supernodal is always LL'): CHOLMOD's simplicial LDL'
    // accepts negative pivots, so a symmetric indefinite matrix would not be reported.
    common.final_ll = 1;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    for (cholmod_dense** d : {&x, &y, &e})
      if (*d) cholmod_free_dense(d, &common);
    cholmod_finish(&common);
  }
};

CholmodSolver::CholmodSolver() : impl_(std::make_unique<Impl>()) {}
CholmodSolver::~CholmodSolver() = default;

void CholmodSolver::do_analyze(const SpMat& A) {
  if (impl_->factor) cholmod_free_factor(&impl_->factor, &impl_->common);
  cholmod_sparse view = lower_view(A);
  impl_->factor = cholmod_analyze(&view, &impl_->common);
  if (!impl_->factor)
    fail("symbolic analysis failed: " + cholmod_status_text(impl_->common.status));
}

void CholmodSolver::do_factorize(const SpMat& A) {
  // CHOLMOD would silently use the lower triangle of a non-symmetric matrix: refuse instead.
  if (!is_symmetric(A))
    fail(
        "matrix is not symmetric; CHOLMOD needs a symmetric positive definite matrix "
        "(use umfpack, klu or eigen)");
  cholmod_sparse view = lower_view(A);
  cholmod_common& c = impl_->common;
  const int ok = cholmod_factorize(&view, impl_->factor, &c);
  if (c.status == CHOLMOD_NOT_POSDEF || impl_->factor->minor < impl_->factor->n)
    fail("matrix is not positive definite (factorization stopped at column " +
         std::to_string(impl_->factor->minor) + ")");
  if (!ok || c.status < CHOLMOD_OK)
    fail("numeric factorization failed: " + cholmod_status_text(c.status));
  check_rcond(cholmod_rcond(impl_->factor, &c));
}

void CholmodSolver::do_solve(const Vec& b, Vec& x) const {
  cholmod_dense rhs{};
  rhs.nrow = static_cast<std::size_t>(b.size());
  rhs.ncol = 1;
  rhs.nzmax = rhs.nrow;
  rhs.d = rhs.nrow;
  rhs.x = const_cast<double*>(b.data());  // input only
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(CHOLMOD_A, impl_->factor, &rhs, nullptr, &impl_->x, nullptr, &impl_->y,
                      &impl_->e, &impl_->common))
    fail("solve failed: " + cholmod_status_text(impl_->common.status));
  x = Eigen::Map<const Vec>(static_cast<const double*>(impl_->x->x), b.size());
}

}  // namespace hygear::linsolve
