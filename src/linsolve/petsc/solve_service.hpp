#pragma once
// Distributed linear solves for one HyGear run under `mpirun -np K ... --solver petsc`
// (doc/petsc.md, "One run on several ranks"). Rank 0 holds the model and runs the analysis as
// in a serial run; each petsc solver it creates is mirrored on every rank, which holds a block
// of the matrix's rows (linsolve/petsc/ksp_engine.hpp). Every operation of a solver on rank 0
// (create, pattern, factorize, solve, destroy) is broadcast to the other ranks, which serve
// them in the same order: the PETSc calls are collective and MUMPS (or the Krylov method and
// its preconditioner) works on the distributed matrix. Rank 0 scatters the rows' values and
// the right-hand sides and gathers the solutions, so outputs are written once, by rank 0.
// After each operation the ranks agree on its success; the lowest failing rank's message is
// the one rank 0 throws.
#include <petscksp.h>

#include <memory>
#include <string>
#include <vector>

#include "linsolve/petsc/ksp_engine.hpp"

namespace hygear::linsolve::petsc {

/// Every rank of MPI_COMM_WORLD calls this once, before anything else uses PETSc (collective).
/// Rank 0 returns false at once and runs the command; finishing MPI later releases the others.
/// The other ranks serve rank 0's solves until then and return true.
bool share_solves();

/// True on rank 0 of a run whose solves are shared (share_solves() ran with more than 1 rank).
bool solves_are_shared();

/// Rank 0 of a shared run: the solvers it has created (0 elsewhere).
int shared_solver_count();

/// Rank 0's handle on a solver mirrored on all ranks: the same operations as KspEngine, on the
/// whole matrix; it keeps rank 0's block of rows in its own engine.
class SharedSolver {
 public:
  SharedSolver(std::string who, std::string prefix);
  ~SharedSolver();
  SharedSolver(const SharedSolver&) = delete;
  SharedSolver& operator=(const SharedSolver&) = delete;

  /// Whole-matrix CSR (row_ptr of n + 1, sorted global col), near_null n x null_count
  /// column-major (orthonormal). The rows are cut among the ranks by PETSc's partitioner, whole
  /// nodes of block_size unknowns at a time.
  void set_pattern(PetscInt n, const std::vector<PetscInt>& row_ptr,
                   const std::vector<PetscInt>& col, const std::vector<PetscScalar>& near_null,
                   int null_count, int block_size);
  /// Whole-matrix values in CSR order.
  void factorize(const std::vector<PetscScalar>& values);
  void solve(const PetscScalar* b, PetscScalar* x);

 private:
  int id_;
  std::string who_;
  std::unique_ptr<KspEngine> engine_;
  // The rows renumbered so that each rank's part is a block (linsolve/petsc/row_partition.hpp):
  // new row i is the caller's row old_of_new_[i]; new CSR slot k takes the caller's slot_of_[k].
  std::vector<PetscInt> old_of_new_, slot_of_;
  std::vector<int> first_row_;  ///< rank r owns new rows [first_row_[r], first_row_[r + 1])
  std::vector<int> row_count_, nnz_count_, nnz_first_;  ///< per rank
  std::vector<PetscScalar> values_, b_, x_;             ///< renumbered, sized once per pattern
};

}  // namespace hygear::linsolve::petsc
