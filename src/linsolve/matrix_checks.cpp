#include "linsolve/matrix_checks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hygear::linsolve {

bool is_symmetric(const SpMat& A, double rel_tol) {
  if (A.rows() != A.cols()) return false;
  // Entry by entry against its mirror (binary search in the mirror's column; missing = 0),
  // without forming A^T: this runs before every CHOLMOD factorisation. Compressed or not.
  const bool compressed = A.isCompressed();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  auto column_end = [&](int j) {
    return compressed ? outer[j + 1] : outer[j] + A.innerNonZeroPtr()[j];
  };
  double scale = 0;
  for (int j = 0; j < A.outerSize(); ++j)
    for (int k = outer[j]; k < column_end(j); ++k) scale = std::max(scale, std::abs(value[k]));
  if (scale == 0.0) return true;
  for (int j = 0; j < A.outerSize(); ++j)
    for (int k = outer[j]; k < column_end(j); ++k) {
      const int i = inner[k];
      if (i <= j) continue;  // each pair once, from its lower entry; the diagonal is its own mirror
      const int* begin = inner + outer[i];
      const int* end = inner + column_end(i);
      const int* at = std::lower_bound(begin, end, j);
      const double mirror = at != end && *at == j ? value[at - inner] : 0.0;
      if (std::abs(value[k] - mirror) > rel_tol * scale) return false;
    }
  // Upper entries without a lower mirror.
  for (int j = 0; j < A.outerSize(); ++j)
    for (int k = outer[j]; k < column_end(j); ++k) {
      const int i = inner[k];
      if (i >= j || std::abs(value[k]) <= rel_tol * scale) continue;
      const int* begin = inner + outer[i];
      const int* end = inner + column_end(i);
      const int* at = std::lower_bound(begin, end, j);
      if (at == end || *at != j) return false;
    }
  return true;
}

bool all_finite(const SpMat& A) {
  return A.coeffs().allFinite();  // coeffs() = the stored values (compressed storage)
}

void require_square_compressed(const SpMat& A, const std::string& who) {
  if (A.rows() != A.cols())
    throw std::invalid_argument(who + ": matrix must be square, got " + std::to_string(A.rows()) +
                                "x" + std::to_string(A.cols()));
  if (A.rows() == 0) throw std::invalid_argument(who + ": matrix is empty");
  if (!A.isCompressed())
    throw std::invalid_argument(who + ": matrix must be in compressed storage (makeCompressed())");
}

}  // namespace hygear::linsolve
