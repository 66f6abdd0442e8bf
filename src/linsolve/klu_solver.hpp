#pragma once
// KLU (SuiteSparse) sparse LU for circuit-like matrices: klu_analyze (BTF block triangular
// form + AMD per block) once per pattern, klu_factor (left-looking Gilbert-Peierls LU with
// partial pivoting) per value set, klu_solve. Davis & Palamadai Natarajan, "Algorithm 907:
// KLU", ACM TOMS 37(3), 2010. klu_refactor is not used: it would reuse the old pivot
// sequence, which is unsafe when the values change a lot. Not thread-safe.
#include <memory>

#include "linsolve/solver_base.hpp"

namespace hygear::linsolve {

class KluSolver final : public SolverBase {
 public:
  KluSolver();
  ~KluSolver() override;
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;

  std::string name() const override { return "klu"; }
  bool requires_spd() const override { return false; }

 private:
  void do_analyze(const SpMat& A) override;
  void do_factorize(const SpMat& A) override;
  void do_solve(const Vec& b, Vec& x) const override;

  struct Impl;  // keeps klu.h out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace hygear::linsolve
