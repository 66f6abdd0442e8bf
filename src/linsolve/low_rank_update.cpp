#include "linsolve/low_rank_update.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"

namespace hygear {

void low_rank_factor(const Mat& W, double rel_drop, Mat& U, Mat& V) {
  const int n = static_cast<int>(W.rows());
  const double scale = W.cwiseAbs().maxCoeff();
  if (n == 0 || !(scale > 0)) {
    U.resize(n, 0), V.resize(n, 0);
    return;
  }
  if ((W - W.transpose()).cwiseAbs().maxCoeff() <= 1e-13 * scale) {
    const Eigen::SelfAdjointEigenSolver<Mat> es(0.5 * (W + W.transpose()));
    const Vec& l = es.eigenvalues();
    const double lmax = l.cwiseAbs().maxCoeff();
    int r = 0;
    for (int i = 0; i < n; ++i) r += std::abs(l(i)) >= rel_drop * lmax;
    U.resize(n, r), V.resize(n, r);
    for (int i = 0, j = 0; i < n; ++i) {
      if (!(std::abs(l(i)) >= rel_drop * lmax)) continue;
      U.col(j) = es.eigenvectors().col(i) * std::sqrt(std::abs(l(i)));
      V.col(j) = l(i) < 0 ? Vec(-U.col(j)) : Vec(U.col(j));
      ++j;
    }
    return;
  }
  const Eigen::JacobiSVD<Mat> svd(W, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec& s = svd.singularValues();
  int r = 0;
  for (int i = 0; i < n; ++i) r += s(i) >= rel_drop * s(0);
  U.resize(n, r), V.resize(n, r);
  for (int i = 0; i < r; ++i) {
    U.col(i) = svd.matrixU().col(i) * std::sqrt(s(i));
    V.col(i) = svd.matrixV().col(i) * std::sqrt(s(i));
  }
}

LowRankUpdate::LowRankUpdate(int n, std::vector<int> support, double solve_cost)
    : n_(n), solve_cost_(solve_cost), support_(std::move(support)), local_(n, -1) {
  std::sort(support_.begin(), support_.end());
  support_.erase(std::unique(support_.begin(), support_.end()), support_.end());
  for (std::size_t i = 0; i < support_.size(); ++i) {
    if (support_[i] < 0 || support_[i] >= n)
      throw std::invalid_argument("LowRankUpdate: support DOF out of range");
    local_[support_[i]] = static_cast<int>(i);
  }
}

void LowRankUpdate::set_base(const linsolve::SparseSolver& base) {
  base_ = &base;
  const int d = support_size();
  const double nd = static_cast<double>(n_) * d;
  store_z_ = nd <= kMaxStoredZ && nd <= solve_cost_;
  if (store_z_) Z_.resize(n_, d);
  G_.resize(d, d);
  Vec e = Vec::Zero(n_);
  for (int j = 0; j < d; ++j) {
    e(support_[j]) = 1.0;
    const Vec z = base.solve(e);
    e(support_[j]) = 0.0;
    if (store_z_) Z_.col(j) = z;
    for (int i = 0; i < d; ++i) G_(i, j) = z(support_[i]);
  }
}

void LowRankUpdate::clear() {
  r_ = 0;
}

void LowRankUpdate::add(const std::vector<int>& dofs, const Mat& W, double rel_drop) {
  Mat Ue, Ve;
  low_rank_factor(W, rel_drop, Ue, Ve);
  const int re = static_cast<int>(Ue.cols());
  if (re == 0) return;
  const int d = support_size();
  if (U_.rows() != d || U_.cols() < r_ + re) {
    const int cap = std::max<int>(2 * (r_ + re), 16);
    U_.conservativeResize(d, cap), V_.conservativeResize(d, cap);
  }
  U_.middleCols(r_, re).setZero(), V_.middleCols(r_, re).setZero();
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    const int l = local_.at(dofs[i]);
    if (l < 0) throw std::logic_error("LowRankUpdate: DOF outside the support");
    U_.block(l, r_, 1, re) += Ue.row(static_cast<int>(i));
    V_.block(l, r_, 1, re) += Ve.row(static_cast<int>(i));
  }
  r_ += re;
}

double LowRankUpdate::factor() {
  if (!base_) throw std::logic_error("LowRankUpdate: no factored base matrix");
  if (r_ == 0) return 1.0;
  const auto U = U_.leftCols(r_);
  const auto V = V_.leftCols(r_);
  Mat S = V.transpose() * (G_ * U);
  S.diagonal().array() += 1.0;
  if (!S.allFinite()) return 0.0;
  lu_.compute(S);
  const double rc = lu_.rcond();
  return std::isfinite(rc) ? rc : 0.0;
}

void LowRankUpdate::add_rank_one(const std::vector<int>& dofs, const Vec& g, double alpha) {
  if (alpha == 0) return;
  const int d = support_size();
  if (U_.rows() != d || U_.cols() < r_ + 1) {
    const int cap = std::max<int>(2 * (r_ + 1), 16);
    U_.conservativeResize(d, cap), V_.conservativeResize(d, cap);
  }
  U_.col(r_).setZero(), V_.col(r_).setZero();
  const double root = std::sqrt(std::abs(alpha)), sign = alpha < 0 ? -1.0 : 1.0;
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    const int l = local_[dofs[i]];
    if (l < 0) throw std::logic_error("LowRankUpdate: DOF outside the support");
    U_(l, r_) += root * g(static_cast<int>(i));
    V_(l, r_) += sign * root * g(static_cast<int>(i));
  }
  ++r_;
}

Vec LowRankUpdate::solve(const Vec& b) const {
  Vec x(n_);
  solve(b, x);
  return x;
}

void LowRankUpdate::solve(const Vec& b, Vec& x) const {
  if (!base_) throw std::logic_error("LowRankUpdate: no factored base matrix");
  x = base_->solve(b);
  if (r_ == 0) return;
  const int d = support_size();
  yd_.resize(d);
  for (int i = 0; i < d; ++i) yd_(i) = x(support_[i]);
  s_ = lu_.solve(V_.leftCols(r_).transpose() * yd_);
  us_.noalias() = U_.leftCols(r_) * s_;
  if (store_z_) {
    x.noalias() -= Z_ * us_;
    return;
  }
  rhs_ = b;  // J0 x = b - E_D U_D s
  for (int i = 0; i < d; ++i) rhs_(support_[i]) -= us_(i);
  x = base_->solve(rhs_);
}

}  // namespace hygear
