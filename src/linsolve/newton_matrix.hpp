#pragma once
// The Newton matrix of a time step at the cost of what changes in it:
//   J = J0 + sum_e W_e,   J0 = m M + c C0 + k K0,
// J0 from the matrices that never change (assembled once on a fixed pattern), W_e small dense
// terms over a few DOFs that change in time (gear meshes: rank one, alpha g g^T; planet
// bearings). How J is factored is the strategy:
//   dense     J assembled as a dense matrix and factored (Cholesky, LU when not symmetric);
//             for small models, where any sparse bookkeeping costs more than the arithmetic;
//   refactor  J's values on the fixed pattern (J0 + the W_e scattered into precomputed slots),
//             numerically refactorized by a SparseSolver (one symbolic analysis per run);
//   low-rank  J0 factored once per distinct (m, c, k), the W_e applied by the Woodbury
//             identity (low_rank_update.hpp): no refactorization while the step size holds;
//   auto      dense up to kDenseMaxDofs DOFs, low-rank above.
// J0 and its factors are kept for the last few distinct (m, c, k) (a run alternates between the
// initial M, its step and, rarely, subdivided steps).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "core/types.hpp"
#include "linsolve/dense_cholesky.hpp"
#include "linsolve/low_rank_update.hpp"
#include "linsolve/sparse_solver.hpp"

namespace hygear::linsolve {

enum class Strategy { Auto, Dense, Refactor, LowRank };

/// "auto", "dense", "refactor", "low-rank"; std::invalid_argument otherwise.
Strategy parse_strategy(const std::string& name);
const char* strategy_name(Strategy s);
/// The strategy names parse_strategy accepts.
std::vector<std::string> strategy_names();

/// Models up to this size use the dense strategy under "auto" (doc/performance.md).
constexpr int kDenseMaxDofs = 200;

class NewtonMatrix {
 public:
  /// M, C0, K0: square, compressed, on one pattern (the same structural entries, explicit zeros
  /// kept). support: every DOF a W_e may touch. symmetric: W_e and C0 are symmetric (Cholesky
  /// for dense). solver: the SparseSolver backend for refactor and low-rank.
  NewtonMatrix(const SpMat& M, const SpMat& C0, const SpMat& K0, std::vector<int> support,
               Strategy strategy, const std::string& solver, bool symmetric);
  ~NewtonMatrix();

  /// The strategy in use (auto resolved).
  Strategy strategy() const { return strategy_; }
  int size() const { return n_; }

  /// The near-null space hint for the sparse solvers this matrix creates
  /// (SparseSolver::set_near_null_space); call before the first factor().
  void set_near_null_space(Mat modes, int block_size);

  /// Starts J = J0(m, c, k).
  void begin(double m, double c, double k);
  /// J += alpha g g^T over dofs; slots: positions in the pattern's value array of the
  /// (dofs x dofs) block, column-major (slots[j * d + i] for row dofs[i], column dofs[j]).
  void add_rank_one(const std::vector<int>& dofs, const std::vector<int>& slots, const Vec& g,
                    double alpha);
  /// J += W over dofs (W square dense, the same slot layout).
  void add_block(const std::vector<int>& dofs, const std::vector<int>& slots, const Mat& W);
  /// Factors J; throws NumericalError naming the strategy and what failed.
  void factor();
  /// x = J^{-1} b.
  void solve(const Vec& b, Vec& x) const;

  /// Numeric factorizations so far: of J (dense, refactor) or of J0 (low-rank).
  int factorizations() const { return factorizations_; }
  /// Rank of the last low-rank update (0 for the other strategies).
  int update_rank() const;

 private:
  struct Base;  // J0 for one (m, c, k), with its factor
  Base& base_for(double m, double c, double k);

  int n_;
  Strategy strategy_;
  std::string solver_name_;
  Mat near_null_;  ///< hint for the sparse solvers (empty: none)
  int near_null_block_ = 1;
  bool symmetric_;
  std::vector<int> support_;
  SpMat M_, C0_, K0_;
  std::vector<std::unique_ptr<Base>> bases_;  ///< most recently used first
  Base* current_ = nullptr;
  int factorizations_ = 0;
  // dense
  Mat J_dense_;
  DenseCholesky cholesky_;
  Eigen::PartialPivLU<Mat> lu_;
  bool use_lu_ = false;
  // refactor
  SpMat J_;
  std::unique_ptr<SparseSolver> solver_;
  bool analysed_ = false;
};

}  // namespace hygear::linsolve
