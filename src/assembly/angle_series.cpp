#include "assembly/angle_series.hpp"

#include <cmath>
#include <stdexcept>

namespace hygear {

double AngleSeries::fit(const std::function<Vec(double)>& x, int degree) {
  if (degree < 0 || degree > kMaxDegree)
    throw std::invalid_argument("AngleSeries: degree outside [0, kMaxDegree]");
  degree_ = degree;
  const int n = 2 * degree + 1;
  const Vec x0 = x(0.0);
  Mat c = Mat::Zero(x0.size(), n);  // a_0, a_1, b_1, a_2, b_2, ...
  for (int j = 0; j < n; ++j) {
    const double phi = 2 * kPi * j / n;
    const Vec xj = j == 0 ? x0 : x(phi);
    c.col(0) += xj / n;
    for (int k = 1; k <= degree; ++k) {
      c.col(2 * k - 1) += (2.0 / n) * std::cos(k * phi) * xj;
      c.col(2 * k) += (2.0 / n) * std::sin(k * phi) * xj;
    }
  }
  // Entries whose harmonics are round-off stay constant (most of a bearing's matrix).
  const double tiny = 1e-15 * std::max(c.cwiseAbs().maxCoeff(), 1e-300);
  constant_ = c.col(0);
  rows_.clear();
  for (int i = 0; i < c.rows(); ++i)
    if (n > 1 && c.row(i).tail(n - 1).cwiseAbs().maxCoeff() > tiny) rows_.push_back(i);
  harmonics_.resize(static_cast<Eigen::Index>(rows_.size()), n - 1);
  for (std::size_t r = 0; r < rows_.size(); ++r)
    harmonics_.row(static_cast<Eigen::Index>(r)) = c.row(rows_[r]).tail(n - 1);
  // Deviation at angles that are not samples (and not symmetric to them).
  double worst = 0, scale = x0.cwiseAbs().maxCoeff();
  Vec fitted(x0.size());
  for (const double phi : {0.3712, 1.9, 4.04, 5.5}) {
    const Vec exact = x(phi);
    evaluate(phi, fitted);
    scale = std::max(scale, exact.cwiseAbs().maxCoeff());
    worst = std::max(worst, (fitted - exact).cwiseAbs().maxCoeff());
  }
  return scale > 0 ? worst / scale : worst;
}

Mat AngleSeries::coefficients() const {
  Mat c = Mat::Zero(size(), 2 * degree_ + 1);
  c.col(0) = constant_;
  for (std::size_t r = 0; r < rows_.size(); ++r)
    c.row(rows_[r]).tail(2 * degree_) = harmonics_.row(static_cast<Eigen::Index>(r));
  return c;
}

void AngleSeries::evaluate(double phi, Eigen::Ref<Vec> out) const {
  out = constant_;
  if (rows_.empty()) return;
  // cos k phi, sin k phi by the angle-addition recurrence.
  double trig[2 * kMaxDegree];
  const double c1 = std::cos(phi), s1 = std::sin(phi);
  double ck = c1, sk = s1;
  for (int k = 0; k < degree_; ++k) {
    trig[2 * k] = ck, trig[2 * k + 1] = sk;
    const double c = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = c;
  }
  const int m = 2 * degree_;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const double* h = harmonics_.data() + static_cast<std::ptrdiff_t>(r) * m;
    double v = 0;
    for (int k = 0; k < m; ++k) v += h[k] * trig[k];
    out(rows_[r]) += v;
  }
}

}  // namespace hygear
