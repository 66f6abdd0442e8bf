#pragma once
// Internal to src/modal: the eigen backends behind solve_generalized and the common
// post-processing. Inputs are validated by solve_generalized before these are called.
#include "modal/generalized_eigen.hpp"

namespace hygear::modal::detail {

/// Dense path: the `count` lowest pairs via Cholesky reduction of M (dense_eigen.cpp).
EigenResult solve_dense(const SpMat& K, const SpMat& M, int count);

/// Sparse path: the `count` pairs nearest options.shift via shift-invert Lanczos
/// (shift_invert_eigen.cpp). 1 <= count <= n - 1.
EigenResult solve_shift_invert(const SpMat& K, const SpMat& M, int count,
                               const EigenOptions& options);

/// SLEPc path: the `count` pairs nearest options.shift via Krylov-Schur with shift-and-invert
/// (slepc_eigen.cpp, compiled only with SLEPc). 1 <= count <= n - 1.
EigenResult solve_slepc(const SpMat& K, const SpMat& M, int count, const EigenOptions& options);

/// Sorts the pairs ascending, clips tiny negative eigenvalues (|lambda| <= 1e-8 * scale with
/// scale = max(max_i K_ii / M_ii, |sigma|)) to 0, mass-normalises every mode and fixes its sign
/// so that its largest-magnitude component is positive.
void finalize(const SpMat& K, const SpMat& M, double sigma, EigenResult& result);

}  // namespace hygear::modal::detail
