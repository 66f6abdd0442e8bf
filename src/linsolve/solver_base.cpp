#include "linsolve/solver_base.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "linsolve/matrix_checks.hpp"

namespace hygear::linsolve {

void SolverBase::analyze_pattern(const SpMat& A) {
  require_square_compressed(A, name());
  analysed_ = false;
  factorized_ = false;
  do_analyze(A);
  const auto n = static_cast<std::size_t>(A.outerSize());
  outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + n + 1);
  inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  analysed_ = true;
  ++analyses_;
}

void SolverBase::factorize(const SpMat& A) {
  if (!analysed_) fail("factorize() called before analyze_pattern()");
  require_square_compressed(A, name());
  const bool same_pattern = static_cast<std::size_t>(A.outerSize()) + 1 == outer_.size() &&
                            static_cast<std::size_t>(A.nonZeros()) == inner_.size() &&
                            std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) &&
                            std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr());
  if (!same_pattern)
    throw std::invalid_argument(name() +
                                ": factorize() needs the pattern given to analyze_pattern()");
  factorized_ = false;
  if (!all_finite(A)) fail("matrix has non-finite entries");
  do_factorize(A);
  factorized_ = true;
  ++factorizations_;
}

Vec SolverBase::solve(const Vec& b) const {
  Vec x;
  solve(b, x);
  return x;
}

void SolverBase::solve(const Vec& b, Vec& x) const {
  if (!factorized_) fail("solve() called without a successful factorize()");
  if (b.size() + 1 != static_cast<Eigen::Index>(outer_.size()))
    throw std::invalid_argument(name() + ": right-hand side has size " + std::to_string(b.size()) +
                                ", matrix has " + std::to_string(outer_.size() - 1) + " rows");
  if (&b == &x) throw std::invalid_argument(name() + ": solve(b, x) needs x distinct from b");
  x.resize(b.size());
  do_solve(b, x);
}

void SolverBase::fail(const std::string& reason) const {
  throw NumericalError(name() + ": " + reason);
}

void SolverBase::check_rcond(double rcond) const {
  if (std::isnan(rcond)) fail("factorization produced NaN (reciprocal condition estimate)");
  if (rcond < std::numeric_limits<double>::epsilon()) {
    std::ostringstream os;
    os << "matrix is numerically singular (reciprocal condition estimate " << rcond << ")";
    fail(os.str());
  }
}

}  // namespace hygear::linsolve
