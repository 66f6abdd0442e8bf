// Fourier-series mesh stiffness and its positivity check over the period.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/types.hpp"
#include "excitation/mesh_stiffness.hpp"

namespace hygear::excitation {

namespace {

class FourierStiffness final : public MeshStiffness {
 public:
  FourierStiffness(double mean, std::vector<double> a, std::vector<double> b)
      : mean_(mean), a_(std::move(a)), b_(std::move(b)) {}

  double value(double theta) const override {
    double k = mean_;
    for (std::size_t j = 0; j < a_.size(); ++j)
      k += a_[j] * std::cos((static_cast<double>(j) + 1) * theta);
    for (std::size_t j = 0; j < b_.size(); ++j)
      k += b_[j] * std::sin((static_cast<double>(j) + 1) * theta);
    return k;
  }
  double mean() const override { return mean_; }
  std::string describe() const override {
    std::ostringstream s;
    s << std::setprecision(4) << "Fourier mesh stiffness: mean " << mean_ << " N/m, "
      << std::max(a_.size(), b_.size()) << " harmonics";
    return s.str();
  }
  std::size_t order() const { return std::max(a_.size(), b_.size()); }

 private:
  double mean_;
  std::vector<double> a_, b_;
};

// Minimum of k over one period: a grid of >= 32 points per period of the highest harmonic, then
// golden-section refinement of every discrete local minimum. Returns (theta, k_min).
std::pair<double, double> minimum_over_period(const FourierStiffness& k) {
  const std::size_t order = k.order();
  if (order == 0) return {0.0, k.mean()};
  const std::size_t n = std::max<std::size_t>(1024, 32 * order);
  const double h = 2 * kPi / static_cast<double>(n);
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = k.value(h * static_cast<double>(i));
  std::pair<double, double> best{0.0, v[0]};
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (std::size_t i = 0; i < n; ++i) {
    const double left = v[(i + n - 1) % n], right = v[(i + 1) % n];
    if (!(v[i] <= left && v[i] <= right)) continue;
    double lo = h * (static_cast<double>(i) - 1), hi = h * (static_cast<double>(i) + 1);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = k.value(x1), f2 = k.value(x2);
    for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - g * (hi - lo), f1 = k.value(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + g * (hi - lo), f2 = k.value(x2);
      }
    }
    const double x = f1 < f2 ? x1 : x2;
    const double f = std::min({f1, f2, v[i]});
    if (f < best.second) best = {f == v[i] ? h * static_cast<double>(i) : x, f};
  }
  best.first -= 2 * kPi * std::floor(best.first / (2 * kPi));
  return best;
}

}  // namespace

std::unique_ptr<MeshStiffness> fourier_stiffness(double mean, std::vector<double> cos_terms,
                                                 std::vector<double> sin_terms) {
  std::ostringstream why;
  why << std::setprecision(6);
  if (!(mean > 0) || !std::isfinite(mean))
    why << "mean mesh stiffness must be positive and finite (got " << mean << " N/m)";
  else if (std::max(cos_terms.size(), sin_terms.size()) >
           static_cast<std::size_t>(kMaxStiffnessHarmonics))
    why << "at most " << kMaxStiffnessHarmonics << " harmonics (got " << cos_terms.size()
        << " cos and " << sin_terms.size() << " sin terms)";
  for (std::size_t j = 0; why.str().empty() && j < cos_terms.size(); ++j)
    if (!std::isfinite(cos_terms[j]))
      why << "cos coefficient of harmonic " << j + 1 << " is not finite (got " << cos_terms[j]
          << ")";
  for (std::size_t j = 0; why.str().empty() && j < sin_terms.size(); ++j)
    if (!std::isfinite(sin_terms[j]))
      why << "sin coefficient of harmonic " << j + 1 << " is not finite (got " << sin_terms[j]
          << ")";
  if (!why.str().empty()) throw std::invalid_argument(why.str());

  auto k = std::make_unique<FourierStiffness>(mean, std::move(cos_terms), std::move(sin_terms));
  const auto [theta, k_min] = minimum_over_period(*k);
  if (!(k_min > 0)) {
    why << "mesh stiffness becomes negative at θ = " << theta << " rad (k = " << k_min
        << " N/m, mean " << mean << " N/m): reduce the harmonics";
    throw std::invalid_argument(why.str());
  }
  return k;
}

}  // namespace hygear::excitation
