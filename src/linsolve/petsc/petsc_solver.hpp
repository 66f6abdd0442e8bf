#pragma once
// PETSc backend (`--solver petsc`): a KSP on a copy of the matrix (linsolve/petsc/ksp_engine.hpp;
// its rows spread over the ranks of `mpirun -np K`, linsolve/petsc/solve_service.hpp). By default
// a direct solve, KSPPREONLY + PCLU with MUMPS (Amestoy et al., SIAM J. Matrix Anal. Appl.
// 23(1), 2001): the symbolic factorisation is done once per pattern and reused by every
// numeric one. Any PETSc option given by PETSC_OPTIONS or --petsc-options replaces it, e.g.
// `-ksp_type cg -pc_type gamg` (then "factorize" sets the preconditioner up and each solve
// iterates; a KSP that does not converge is a NumericalError).
#include <memory>
#include <string>

#include "linsolve/solver_base.hpp"

namespace hygear::linsolve {

class PetscSolver final : public SolverBase {
 public:
  /// options_prefix: this solver reads its PETSc options with this prefix ("ring_" reads
  /// -ring_ksp_type ...); make_solver("petsc") uses none.
  explicit PetscSolver(std::string options_prefix = "");
  ~PetscSolver() override;
  PetscSolver(const PetscSolver&) = delete;
  PetscSolver& operator=(const PetscSolver&) = delete;

  std::string name() const override { return "petsc"; }
  bool requires_spd() const override { return false; }
  /// Given to PETSc as the matrix's near-null space (MatSetNearNullSpace; GAMG uses it),
  /// orthonormalised first, and the block size (MatSetBlockSize).
  void set_near_null_space(const Mat& modes, int block_size) override;

 private:
  void do_analyze(const SpMat& A) override;
  void do_factorize(const SpMat& A) override;
  void do_solve(const Vec& b, Vec& x) const override;

  struct Impl;  // keeps petsc*.h out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace hygear::linsolve
