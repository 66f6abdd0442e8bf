#pragma once
// One rank's part of a PETSc linear solve: its block of consecutive rows of the matrix (CSR,
// global column indices) and the KSP that factors or preconditions it. On a one-rank
// communicator the matrix is a SeqAIJ over the engine's own arrays (a refactorisation writes
// the values in place); on more ranks an MPIAIJ (MatCreateMPIAIJWithArrays, values renewed by
// MatUpdateMPIAIJWithArray) and every call is collective: all ranks make it, in the same order
// (linsolve/petsc/solve_service.hpp sees to that for a distributed run).
// By default KSPPREONLY + PCLU with MUMPS (Amestoy et al., SIAM J. Matrix Anal. Appl. 23(1),
// 2001; distributed over the ranks): the symbolic factorisation is done once per pattern and
// reused by every numeric one. PETSc options (with the engine's prefix) choose anything else.
#include <petscksp.h>

#include <string>
#include <vector>

namespace hygear::linsolve::petsc {

class KspEngine {
 public:
  /// who names the solver in errors ("petsc"); prefix is the PETSc options prefix ("" for none).
  KspEngine(MPI_Comm comm, std::string who, std::string prefix);
  ~KspEngine();
  KspEngine(const KspEngine&) = delete;
  KspEngine& operator=(const KspEngine&) = delete;

  /// The matrix's pattern for this rank's rows of n (the ranks' blocks follow each other in
  /// rank order; their sizes are the row_ptr.size() - 1 of each): row_ptr local (starting at
  /// 0), col global and sorted within each row. near_null holds this rank's
  /// rows of null_count globally orthonormal vectors (column-major; empty for none), block_size
  /// groups consecutive unknowns into nodes. Drops any previous matrix and factorisation.
  void set_pattern(PetscInt n, std::vector<PetscInt> row_ptr, std::vector<PetscInt> col,
                   const std::vector<PetscScalar>& near_null, int null_count, int block_size);
  /// New values in the pattern's CSR order, then KSPSetUp (the numeric factorisation of a
  /// direct PC, the set-up of an iterative one). Throws NumericalError "<who>: <reason>" when it
  /// fails or MUMPS finds a null pivot; the next factorize then starts afresh.
  void factorize(const PetscScalar* values);
  /// x = A^{-1} b on this rank's rows. Throws NumericalError when the KSP diverged.
  void solve(const PetscScalar* b, PetscScalar* x);

  PetscInt local_rows() const { return static_cast<PetscInt>(row_ptr_.size()) - 1; }
  PetscInt local_nonzeros() const { return static_cast<PetscInt>(col_.size()); }

 private:
  void destroy_ksp();
  void destroy();
  void create_ksp();
  [[noreturn]] void fail(const std::string& reason) const;
  void check(PetscErrorCode code, const char* what) const;

  MPI_Comm comm_;
  std::string who_, prefix_;
  int ranks_ = 1;
  std::vector<PetscInt> row_ptr_, col_;
  std::vector<PetscScalar> val_;  ///< the SeqAIJ's values (one rank only)
  ::Mat matrix_ = nullptr;
  KSP ksp_ = nullptr;
  ::Vec b_ = nullptr, x_ = nullptr;  ///< array-less vectors: the caller's arrays are placed in
  bool direct_ = true;               ///< a factorisation (else an iterative solve)
};

}  // namespace hygear::linsolve::petsc
