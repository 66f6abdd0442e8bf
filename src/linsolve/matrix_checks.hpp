#pragma once
// Cheap structural/numerical checks on sparse matrices shared by the linsolve backends and the
// modal solvers (square, symmetric within a tolerance, finite entries).
#include <string>

#include "core/types.hpp"

namespace hygear::linsolve {

/// True when max|A - A^T| <= rel_tol * max|A| (an empty or all-zero matrix is symmetric).
/// False when A is not square. No allocation: each entry against its mirror, O(nnz log).
bool is_symmetric(const SpMat& A, double rel_tol = 1e-10);

/// True when every stored entry of A is finite.
bool all_finite(const SpMat& A);

/// Throws std::invalid_argument("<who>: ...") unless A is square and in compressed storage.
void require_square_compressed(const SpMat& A, const std::string& who);

}  // namespace hygear::linsolve
