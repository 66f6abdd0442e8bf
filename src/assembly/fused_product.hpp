#pragma once
// r = base + M a + C v + K u for the constant sparse matrices of a model (doc/theory.md §13:
// the residual's time-invariant part), M, C, K on one pattern. Stored row by row (the transpose
// of the compressed-column pattern, built once), so each r_i is accumulated in a register from
// a gather of u, v, a: one pass over the values, no store per nonzero (the column-wise scatter
// it replaces stored r once per nonzero). A diagonal M is applied apart, and the pass then reads
// two value arrays instead of three (the time loop is memory-bound for large models).
#include <vector>

#include "core/types.hpp"

namespace hygear {

class FusedProduct {
 public:
  FusedProduct() = default;
  /// M, C, K compressed, square, with the same pattern (throws std::invalid_argument otherwise).
  FusedProduct(const SpMat& M, const SpMat& C, const SpMat& K);

  /// r = base + M a + C v + K u (r resized; must not alias the inputs).
  void apply(const Vec& base, const Vec& u, const Vec& v, const Vec& a, Vec& r) const;

  int size() const { return row_start_.empty() ? 0 : static_cast<int>(row_start_.size()) - 1; }
  bool mass_is_diagonal() const { return mass_diagonal_.size() > 0 || size() == 0; }

 private:
  std::vector<int> row_start_, column_;  ///< row-wise pattern
  std::vector<double> m_, c_, k_;        ///< values in row order (m_ empty when M is diagonal)
  Vec mass_diagonal_;                    ///< M's diagonal when M is diagonal
};

}  // namespace hygear
