#include "assembly/fused_product.hpp"

#include <stdexcept>

namespace hygear {

namespace {

bool same_pattern(const SpMat& a, const SpMat& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  for (Eigen::Index j = 0; j <= a.outerSize(); ++j)
    if (a.outerIndexPtr()[j] != b.outerIndexPtr()[j]) return false;
  for (Eigen::Index p = 0; p < a.nonZeros(); ++p)
    if (a.innerIndexPtr()[p] != b.innerIndexPtr()[p]) return false;
  return true;
}

}  // namespace

FusedProduct::FusedProduct(const SpMat& M, const SpMat& C, const SpMat& K) {
  if (!K.isCompressed() || !M.isCompressed() || !C.isCompressed() || K.rows() != K.cols() ||
      !same_pattern(M, K) || !same_pattern(C, K))
    throw std::invalid_argument("FusedProduct: M, C, K must be square, compressed, one pattern");
  const int n = static_cast<int>(K.rows());
  const int* outer = K.outerIndexPtr();
  const int* inner = K.innerIndexPtr();
  bool diagonal = true;
  for (int j = 0; j < n && diagonal; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] != j && M.valuePtr()[p] != 0) diagonal = false;
  if (diagonal) mass_diagonal_ = M.diagonal();
  // Transpose the pattern: count the entries of each row, then place them column by column
  // (so each row's columns come out ascending).
  row_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int p = 0; p < K.nonZeros(); ++p) ++row_start_[static_cast<std::size_t>(inner[p]) + 1];
  for (int i = 0; i < n; ++i) row_start_[i + 1] += row_start_[i];
  const auto nnz = static_cast<std::size_t>(K.nonZeros());
  column_.resize(nnz), c_.resize(nnz), k_.resize(nnz);
  if (!diagonal) m_.resize(nnz);
  std::vector<int> next(row_start_.begin(), row_start_.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const auto q = static_cast<std::size_t>(next[inner[p]]++);
      column_[q] = j;
      c_[q] = C.valuePtr()[p];
      k_[q] = K.valuePtr()[p];
      if (!diagonal) m_[q] = M.valuePtr()[p];
    }
}

void FusedProduct::apply(const Vec& base, const Vec& u, const Vec& v, const Vec& a, Vec& r) const {
  const int n = size();
  r.resize(n);
  // Raw pointers: r's stores cannot alias them, so nothing is reloaded per row.
  const int *col = column_.data(), *start = row_start_.data();
  const double *cv = c_.data(), *kv = k_.data(), *mv = m_.data();
  const double *up = u.data(), *vp = v.data(), *ap = a.data(), *bp = base.data();
  double* rp = r.data();
  if (mass_is_diagonal()) {
    const double* md = mass_diagonal_.data();
    for (int i = 0; i < n; ++i) {
      double s = bp[i] + md[i] * ap[i];
      for (int p = start[i]; p < start[i + 1]; ++p) s += cv[p] * vp[col[p]] + kv[p] * up[col[p]];
      rp[i] = s;
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    double s = bp[i];
    for (int p = start[i]; p < start[i + 1]; ++p)
      s += mv[p] * ap[col[p]] + cv[p] * vp[col[p]] + kv[p] * up[col[p]];
    rp[i] = s;
  }
}

}  // namespace hygear
