#include "linsolve/dense_cholesky.hpp"

#include <cmath>

// The kernels are compiled twice on x86-64 with GCC, for AVX2 and the baseline, and the loader
// picks the one the processor runs (function multiversioning): the build stays portable.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define HYGEAR_MULTIVERSION __attribute__((target_clones("avx2", "default")))
#else
#define HYGEAR_MULTIVERSION
#endif

namespace hygear::linsolve {

namespace {

HYGEAR_MULTIVERSION bool cholesky_in_place(double* a, int n) {
  for (int j = 0; j < n; ++j) {
    double* cj = a + static_cast<std::ptrdiff_t>(j) * n;
    const double d = cj[j];
    if (!(d > 0) || !std::isfinite(d)) return false;
    const double ljj = std::sqrt(d);
    cj[j] = ljj;
    const double inv = 1.0 / ljj;
    for (int i = j + 1; i < n; ++i) cj[i] *= inv;
    // Trailing update A(k:n, k) -= L(k:n, j) L(k, j) for k > j (lower triangle only).
    for (int k = j + 1; k < n; ++k) {
      const double lkj = cj[k];
      if (lkj == 0) continue;
      double* __restrict__ ck = a + static_cast<std::ptrdiff_t>(k) * n;  // columns differ
      const double* __restrict__ lj = cj;
      for (int i = k; i < n; ++i) ck[i] -= lj[i] * lkj;
    }
  }
  return true;
}

HYGEAR_MULTIVERSION void cholesky_solve(const double* l, const double* inv_diag, int n, double* x) {
  // L y = b (forward, column-oriented), then L^T x = y (backward, row of L^T = column of L).
  for (int j = 0; j < n; ++j) {
    const double* __restrict__ cj = l + static_cast<std::ptrdiff_t>(j) * n;
    const double xj = x[j] * inv_diag[j];
    x[j] = xj;
    double* __restrict__ rest = x;
    for (int i = j + 1; i < n; ++i) rest[i] -= cj[i] * xj;
  }
  for (int j = n - 1; j >= 0; --j) {
    const double* cj = l + static_cast<std::ptrdiff_t>(j) * n;
    // Four partial sums: the dot product is not one chain of dependent additions.
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int i = j + 1;
    for (; i + 3 < n; i += 4) {
      s0 += cj[i] * x[i];
      s1 += cj[i + 1] * x[i + 1];
      s2 += cj[i + 2] * x[i + 2];
      s3 += cj[i + 3] * x[i + 3];
    }
    for (; i < n; ++i) s0 += cj[i] * x[i];
    x[j] = (x[j] - ((s0 + s1) + (s2 + s3))) * inv_diag[j];
  }
}

}  // namespace

bool DenseCholesky::factor(const Mat& A) {
  n_ = static_cast<int>(A.rows());
  L_ = A;  // same size every step: no allocation
  if (!cholesky_in_place(L_.data(), n_)) return false;
  inv_diag_ = L_.diagonal().cwiseInverse();
  return true;
}

void DenseCholesky::solve(const Vec& b, Vec& x) const {
  if (&x != &b) x = b;
  cholesky_solve(L_.data(), inv_diag_.data(), n_, x.data());
}

}  // namespace hygear::linsolve
