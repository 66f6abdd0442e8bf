#pragma once
// Shared bookkeeping for the linsolve backends (template-method pattern over SparseSolver):
// the analysed pattern is remembered so factorize() can verify it is unchanged, the
// analyze -> factorize -> solve order is enforced, and factorizations are counted. Backends
// implement only the do_* hooks, i.e. the library calls.
#include <string>
#include <vector>

#include "linsolve/sparse_solver.hpp"

namespace hygear::linsolve {

class SolverBase : public SparseSolver {
 public:
  void analyze_pattern(const SpMat& A) final;
  void factorize(const SpMat& A) final;
  Vec solve(const Vec& b) const final;
  void solve(const Vec& b, Vec& x) const final;
  int factorizations() const final { return factorizations_; }
  int analyses() const final { return analyses_; }

 protected:
  /// Symbolic analysis (ordering) of A's pattern; the only place a backend may do it.
  virtual void do_analyze(const SpMat& A) = 0;
  /// Numeric factorization on the analysed pattern; throws via fail() on singularity.
  virtual void do_factorize(const SpMat& A) = 0;
  /// x = A^{-1} b with the current (successful) factorization; b and x have the right size
  /// and do not alias.
  virtual void do_solve(const Vec& b, Vec& x) const = 0;

  /// Throws NumericalError("<name>: <reason>").
  [[noreturn]] void fail(const std::string& reason) const;
  /// Rejects a factorization whose reciprocal condition estimate is NaN or below machine
  /// epsilon (numerically singular: a solve would return noise).
  void check_rcond(double rcond) const;

 private:
  std::vector<int> outer_;  ///< analysed pattern: column pointers
  std::vector<int> inner_;  ///< analysed pattern: row indices
  bool analysed_ = false;
  bool factorized_ = false;
  int factorizations_ = 0;
  int analyses_ = 0;
};

}  // namespace hygear::linsolve
