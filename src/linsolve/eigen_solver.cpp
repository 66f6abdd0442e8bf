#include "linsolve/eigen_solver.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hygear::linsolve {

struct EigenLuSolver::Impl {
  Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> lu;
};

EigenLuSolver::EigenLuSolver() : impl_(std::make_unique<Impl>()) {}
EigenLuSolver::~EigenLuSolver() = default;

void EigenLuSolver::do_analyze(const SpMat& A) {
  // Column ordering + elimination tree only. SparseLU has no failure mode here (and info() is
  // not valid before the first factorize).
  impl_->lu.analyzePattern(A);
}

void EigenLuSolver::do_factorize(const SpMat& A) {
  auto& lu = impl_->lu;
  lu.factorize(A);  // reuses the ordering from analyzePattern
  // SparseLU reports only exactly zero pivots ("structurally singular" in its wording).
  if (lu.info() != Eigen::Success) fail("matrix is singular (" + lu.lastErrorMessage() + ")");
  // Crude condition estimate min|U_jj| / max|U_jj|, as KLU and UMFPACK compute it. The diagonal
  // of U is stored in the supernodes of L; this is the loop of SparseLU::absDeterminant().
  using Supernodal = Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>>::SCMatrix;
  const Supernodal& L = lu.matrixL().m_mapL;
  double min_pivot = std::numeric_limits<double>::infinity();
  double max_pivot = 0.0;
  for (Eigen::Index j = 0; j < L.cols(); ++j)
    for (Supernodal::InnerIterator it(L, j); it; ++it)
      if (it.index() == j) {
        min_pivot = std::min(min_pivot, std::abs(it.value()));
        max_pivot = std::max(max_pivot, std::abs(it.value()));
        break;
      }
  check_rcond(max_pivot > 0.0 ? min_pivot / max_pivot : 0.0);
}

void EigenLuSolver::do_solve(const Vec& b, Vec& x) const {
  x = impl_->lu.solve(b);
}

}  // namespace hygear::linsolve
