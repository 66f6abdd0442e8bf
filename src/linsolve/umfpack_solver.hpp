#pragma once
// UMFPACK (SuiteSparse) unsymmetric-pattern multifrontal LU with partial pivoting, for any
// square nonsingular matrix: umfpack_di_symbolic (COLAMD/AMD column ordering) once per
// pattern, umfpack_di_numeric per value set, umfpack_di_solve with iterative refinement.
// Davis, "Algorithm 832: UMFPACK V4.3", ACM TOMS 30(2), 2004. Not thread-safe.
#include <memory>

#include "linsolve/solver_base.hpp"

namespace hygear::linsolve {

class UmfpackSolver final : public SolverBase {
 public:
  UmfpackSolver();
  ~UmfpackSolver() override;
  UmfpackSolver(const UmfpackSolver&) = delete;
  UmfpackSolver& operator=(const UmfpackSolver&) = delete;

  std::string name() const override { return "umfpack"; }
  bool requires_spd() const override { return false; }

 private:
  void do_analyze(const SpMat& A) override;
  void do_factorize(const SpMat& A) override;
  void do_solve(const Vec& b, Vec& x) const override;

  struct Impl;  // keeps umfpack.h out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace hygear::linsolve
