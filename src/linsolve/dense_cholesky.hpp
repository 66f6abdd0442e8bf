#pragma once
// Cholesky factorization A = L L^T of a small dense symmetric positive definite matrix, in
// place and unblocked (the right-looking column algorithm, Golub & Van Loan, Matrix
// Computations, 4th ed., Alg. 4.2.2): for the Newton matrices of lumped gear models (tens of
// DOFs), where a blocked library routine spends more on its blocking than on n^3/6 multiply-adds.
#include "core/types.hpp"

namespace hygear::linsolve {

class DenseCholesky {
 public:
  /// Factors A (only its lower triangle is read); false when A is not positive definite.
  bool factor(const Mat& A);
  /// x = A^{-1} b with the last successful factor (x may alias b).
  void solve(const Vec& b, Vec& x) const;

 private:
  Mat L_;         ///< lower triangle holds L
  Vec inv_diag_;  ///< 1 / L(j, j)
  int n_ = 0;
};

}  // namespace hygear::linsolve
