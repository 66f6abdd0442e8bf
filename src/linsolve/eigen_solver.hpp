#pragma once
// Pure-Eigen fallback (no SuiteSparse needed): Eigen::SparseLU, supernodal LU with partial
// pivoting after a COLAMD column ordering (the SuperLU algorithm, Demmel et al. 1999).
// Decision: SparseLU is used for every matrix, symmetric or not. Choosing SimplicialLDLT for
// symmetric matrices would make the analysis depend on the values (symmetry is a property of
// the values, the analysis must only see the pattern), would force a new analysis whenever a
// refactorization changes the symmetry, and LDLT without pivoting is unsafe for symmetric
// indefinite matrices. The price is about 2x the work of LDLT on SPD matrices. Singularity:
// SparseLU's zero-pivot report plus the pivot-ratio estimate min|U_jj|/max|U_jj| (like KLU).
#include <memory>

#include "linsolve/solver_base.hpp"

namespace hygear::linsolve {

class EigenLuSolver final : public SolverBase {
 public:
  EigenLuSolver();
  ~EigenLuSolver() override;
  EigenLuSolver(const EigenLuSolver&) = delete;
  EigenLuSolver& operator=(const EigenLuSolver&) = delete;

  std::string name() const override { return "eigen"; }
  bool requires_spd() const override { return false; }

 private:
  void do_analyze(const SpMat& A) override;
  void do_factorize(const SpMat& A) override;
  void do_solve(const Vec& b, Vec& x) const override;

  struct Impl;  // keeps Eigen/SparseLU out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace hygear::linsolve
