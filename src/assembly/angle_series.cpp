#include "assembly/angle_series.hpp"

#include <cmath>

namespace hygear {

double AngleSeries::fit(const std::function<Vec(double)>& x, int degree) {
  degree_ = degree;
  const int n = 2 * degree + 1;
  const Vec x0 = x(0.0);
  coefficients_ = Mat::Zero(x0.size(), n);
  for (int j = 0; j < n; ++j) {
    const double phi = 2 * kPi * j / n;
    const Vec xj = j == 0 ? x0 : x(phi);
    coefficients_.col(0) += xj / n;
    for (int k = 1; k <= degree; ++k) {
      coefficients_.col(2 * k - 1) += (2.0 / n) * std::cos(k * phi) * xj;
      coefficients_.col(2 * k) += (2.0 / n) * std::sin(k * phi) * xj;
    }
  }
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

void AngleSeries::evaluate(double phi, Eigen::Ref<Vec> out) const {
  out = coefficients_.col(0);
  if (degree_ == 0) return;
  // cos k phi, sin k phi by the angle-addition recurrence.
  const double c1 = std::cos(phi), s1 = std::sin(phi);
  double ck = c1, sk = s1;
  for (int k = 1; k <= degree_; ++k) {
    out.noalias() += ck * coefficients_.col(2 * k - 1);
    out.noalias() += sk * coefficients_.col(2 * k);
    const double c = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = c;
  }
}

}  // namespace hygear
