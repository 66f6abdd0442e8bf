#pragma once
// Low-rank (Woodbury) update of a factored sparse matrix, for Newton matrices that change only
// in a few small dense blocks:
//   J = J0 + sum_e E_e W_e E_e^T,
// J0 sparse and factored once by a SparseSolver, W_e small dense (the time-varying elements:
// meshes, planet bearings, carrier-frame terms), E_e the element's global DOFs. Each W_e is
// factored as W_e = U_e V_e^T: a symmetric W_e by its eigendecomposition P L P^T (dropping
// |l| < drop * max |l|) with U_e = P |L|^(1/2), V_e = U_e sign(L); a non-symmetric one (Coriolis)
// by an SVD. Stacking U, V (n x r) and Z = J0^{-1} U,
//   J^{-1} b = y - Z S^{-1} V^T y,  y = J0^{-1} b,  S = I + V^T Z  (r x r, dense LU).
// (S = |L|^(1/2) (L^{-1} + U^T Z) |L|^(1/2) sign(L) in the unscaled notation; the scaling keeps
// it well conditioned when the W_e span many orders of magnitude, e.g. separated meshes.)
// Every U_e lives on the fixed DOF set D (the union of the elements' DOFs, d = |D| << n), so
// Z = Z_D U_D with Z_D = J0^{-1} E_D computed once per factorization of J0 (d solves), and
// S = I + V_D^T G U_D with G = E_D^T Z_D (d x d): updating W costs no sparse solve at all.
// When applying Z_D (n x d, dense) would cost more than a solve with J0 (n d > solve_cost), or
// Z_D would be large (n d > kMaxStoredZ), only G is kept and a solve makes two solves with J0:
// x = J0^{-1} (b - E_D U_D S^{-1} V_D^T y_D), y = J0^{-1} b.
#include <vector>

#include "core/types.hpp"
#include "linsolve/sparse_solver.hpp"

namespace hygear {

/// W = U V^T (W square, small, dense); terms below rel_drop * max are left out (U, V may have
/// zero columns, e.g. for W = 0).
void low_rank_factor(const Mat& W, double rel_drop, Mat& U, Mat& V);

/// Largest n d for which Z_D = J0^{-1} E_D is stored (8 bytes each: 32 MB).
constexpr double kMaxStoredZ = 4e6;

class LowRankUpdate {
 public:
  /// n: size of J0; support: the global DOFs the updates may touch (D); solve_cost: the flops of
  /// one solve with J0 (e.g. 2 nnz(J0)); infinite (default) always keeps Z_D when it fits.
  LowRankUpdate(int n, std::vector<int> support, double solve_cost = 1e300);

  /// J0 has been (re)factorized by base: recomputes Z_D = J0^{-1} E_D and G. base must outlive
  /// this object (or the next set_base).
  void set_base(const linsolve::SparseSolver& base);

  /// Removes every term W_e.
  void clear();
  /// Adds E_e W E_e^T (dofs must be in the support; W is dofs.size() square).
  void add(const std::vector<int>& dofs, const Mat& W, double rel_drop = 1e-14);
  /// Adds alpha g g^T over dofs (a mesh: rank one, no decomposition needed).
  void add_rank_one(const std::vector<int>& dofs, const Vec& g, double alpha);
  /// Forms and factors S; returns its reciprocal condition number estimate (1 when r = 0,
  /// 0 when S is not finite).
  double factor();

  /// x = J^{-1} b with the last factor().
  Vec solve(const Vec& b) const;
  /// The same into x (no allocation when Z_D is stored).
  void solve(const Vec& b, Vec& x) const;
  /// Z_D = J0^{-1} E_D is kept; otherwise a solve costs two J0 solves.
  bool stores_z() const { return store_z_; }

  int rank() const { return r_; }
  int support_size() const { return static_cast<int>(support_.size()); }

 private:
  int n_;
  double solve_cost_;
  std::vector<int> support_;
  std::vector<int> local_;  ///< global DOF -> position in support_, or -1
  const linsolve::SparseSolver* base_ = nullptr;
  Mat Z_;      ///< n x d: J0^{-1} E_D
  Mat G_;      ///< d x d: E_D^T J0^{-1} E_D
  Mat U_, V_;  ///< d x capacity, first r_ columns used
  int r_ = 0;
  Eigen::PartialPivLU<Mat> lu_;
  bool store_z_ = true;
  mutable Vec yd_, s_, us_, rhs_;  ///< solve workspaces
};

}  // namespace hygear
