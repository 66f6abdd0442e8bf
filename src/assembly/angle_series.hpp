#pragma once
// A quantity that turns with a carrier, as a trigonometric polynomial of the carrier angle:
//   x(phi) = a_0 + sum_{k=1..H} (a_k cos k phi + b_k sin k phi).
// A mesh's line-of-action vector is a product of two rotations' entries (degree H = 2), a
// planet bearing's element matrix B^T D B of two such maps (H = 4). Sampling x at the 2H + 1
// angles 2 pi j / (2H + 1) determines the coefficients exactly (discrete Fourier transform),
// so the series reproduces x to round-off at every angle; fit() checks that at extra angles and
// reports the largest deviation, so a caller can fall back to direct evaluation.
#include <functional>
#include <vector>

#include "core/types.hpp"

namespace hygear {

class AngleSeries {
 public:
  static constexpr int kMaxDegree = 8;
  AngleSeries() = default;
  /// Fits x(phi) (every value the same size) with harmonics up to `degree` (<= kMaxDegree);
  /// returns the largest
  /// deviation at check angles between the samples, relative to max |x|.
  double fit(const std::function<Vec(double)>& x, int degree);

  int size() const { return static_cast<int>(constant_.size()); }
  /// out = x(phi); out must have size() entries (no allocation).
  void evaluate(double phi, Eigen::Ref<Vec> out) const;
  int degree() const { return degree_; }
  /// size() x (2 degree + 1): a_0, a_1, b_1, a_2, b_2, ... of every entry.
  Mat coefficients() const;

 private:
  Vec constant_;           ///< a_0
  std::vector<int> rows_;  ///< entries that vary with the angle (the others are constant)
  /// rows_.size() x 2 H: a_1, b_1, a_2, b_2, ... of those entries (a row per entry)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> harmonics_;
  int degree_ = 0;
};

}  // namespace hygear
