#pragma once
// One interface for the sparse solvers (CHOLMOD, UMFPACK, KLU, Eigen fallback, and PETSc in
// builds with it: MUMPS by default, any KSP/PC by PETSc options).
// Modelled on Eigen's concept: analyze_pattern once per sparsity pattern, factorize whenever
// the values change, solve many times. Backends only factorize and solve; the caller
// (integrator, eigen solver) decides when to refactorize.
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace hygear::linsolve {

class SparseSolver {
 public:
  virtual ~SparseSolver() = default;
  /// Backend name as accepted by make_solver ("cholmod", "umfpack", "klu", "eigen", "petsc").
  virtual std::string name() const = 0;
  /// True when the backend needs a symmetric positive definite matrix (CHOLMOD).
  virtual bool requires_spd() const = 0;
  /// Symbolic analysis (fill-reducing ordering) of A's pattern. A is square, compressed,
  /// column-major, both triangles stored.
  virtual void analyze_pattern(const SpMat& A) = 0;
  /// Numeric factorization of A, which must have the analysed pattern.
  /// Throws NumericalError naming the backend when A is singular or (CHOLMOD) not positive
  /// definite.
  virtual void factorize(const SpMat& A) = 0;
  /// x = A^{-1} b with the last factorization. Throws NumericalError if none is available.
  virtual Vec solve(const Vec& b) const = 0;
  /// The same into x (resized to b's size; must not alias b). Backends reuse their workspaces,
  /// so a time loop's solves do not allocate once x has its size.
  virtual void solve(const Vec& b, Vec& x) const = 0;
  /// Optional hint for iterative backends with algebraic multigrid: the columns of `modes`
  /// (n x k) span the operator's near-null space (for elasticity the rigid-body motions,
  /// assembly/rigid_body_modes.hpp); block_size > 1 groups consecutive unknowns into nodes.
  /// Call before analyze_pattern. Direct backends ignore it.
  virtual void set_near_null_space(const Mat& modes, int block_size) {
    (void)modes, (void)block_size;
  }
  /// Number of numeric factorizations done so far (for refactorisation policies and benchmarks).
  /// Only successful factorizations are counted.
  virtual int factorizations() const = 0;
  /// Number of symbolic analyses (analyze_pattern calls) done so far; stays constant while a
  /// fixed pattern is refactorized. (Added for tests and benchmarks.)
  virtual int analyses() const = 0;
};

/// The backend names make_solver accepts, in order of preference.
std::vector<std::string> solver_names();

/// Adds PETSc options ("-ksp_type cg -pc_type gamg", "-log_view") for the petsc backend, as
/// PETSC_OPTIONS would; they apply to every petsc solver created afterwards. Throws
/// std::invalid_argument when PETSc rejects them or the build has no PETSc.
void set_petsc_options(const std::string& options);

/// One run on several MPI ranks (`mpirun -np K hygear ... --solver petsc`): every rank calls
/// this once, before the command. Rank 0 returns false and runs the command; each petsc solver
/// it creates then spreads its matrix's rows, factorisation and solves over all ranks. The
/// other ranks serve those solves until rank 0 finishes, then return true. With one rank it
/// returns false. Throws std::invalid_argument in builds without PETSc.
bool serve_shared_solves();

/// Rank 0 of a run whose solves are shared: the petsc solvers created so far (0 elsewhere).
int shared_solver_count();

/// Creates a backend by name; throws std::invalid_argument listing the valid names otherwise.
std::unique_ptr<SparseSolver> make_solver(const std::string& name);

}  // namespace hygear::linsolve
