#pragma once
// CHOLMOD (SuiteSparse) sparse Cholesky, for symmetric positive definite matrices only:
// cholmod_analyze (fill-reducing ordering, AMD by default, + supernodal/simplicial choice)
// once per pattern, cholmod_factorize per value set, cholmod_solve. Davis, "Algorithm 887:
// CHOLMOD", ACM TOMS 35(3), 2008. Not thread-safe (one cholmod_common per solver).
#include <memory>

#include "linsolve/solver_base.hpp"

namespace hygear::linsolve {

class CholmodSolver final : public SolverBase {
 public:
  CholmodSolver();
  ~CholmodSolver() override;
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  std::string name() const override { return "cholmod"; }
  bool requires_spd() const override { return true; }

 private:
  void do_analyze(const SpMat& A) override;
  void do_factorize(const SpMat& A) override;
  void do_solve(const Vec& b, Vec& x) const override;

  struct Impl;  // keeps cholmod.h out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace hygear::linsolve
