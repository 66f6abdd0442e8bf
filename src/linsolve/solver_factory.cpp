// make_solver / solver_names: the single place that maps backend names to classes.
// "petsc" exists only in builds with PETSc (HYGEAR_WITH_PETSC).
#include <stdexcept>

#include "linsolve/cholmod_solver.hpp"
#include "linsolve/eigen_solver.hpp"
#include "linsolve/klu_solver.hpp"
#include "linsolve/sparse_solver.hpp"
#include "linsolve/umfpack_solver.hpp"
#if HYGEAR_HAVE_PETSC
#include "linsolve/petsc/petsc_context.hpp"
#include "linsolve/petsc/petsc_solver.hpp"
#include "linsolve/petsc/solve_service.hpp"
#endif

namespace hygear::linsolve {

std::vector<std::string> solver_names() {
#if HYGEAR_HAVE_PETSC
  return {"cholmod", "umfpack", "klu", "eigen", "petsc"};
#else
  return {"cholmod", "umfpack", "klu", "eigen"};
#endif
}

void set_petsc_options(const std::string& options) {
#if HYGEAR_HAVE_PETSC
  petsc::add_options(options);
#else
  throw std::invalid_argument(
      "this build has no PETSc (HYGEAR_WITH_PETSC=OFF), so '" + options +
      "' cannot apply; install PETSc (scripts/install-deps.sh) and rebuild");
#endif
}

bool serve_shared_solves() {
#if HYGEAR_HAVE_PETSC
  return petsc::share_solves();
#else
  throw std::invalid_argument(
      "this build has no PETSc (HYGEAR_WITH_PETSC=OFF): a run cannot share its solves among "
      "MPI ranks; install PETSc (scripts/install-deps.sh) and rebuild");
#endif
}

int shared_solver_count() {
#if HYGEAR_HAVE_PETSC
  return petsc::shared_solver_count();
#else
  return 0;
#endif
}

std::unique_ptr<SparseSolver> make_solver(const std::string& name) {
  if (name == "cholmod") return std::make_unique<CholmodSolver>();
  if (name == "umfpack") return std::make_unique<UmfpackSolver>();
  if (name == "klu") return std::make_unique<KluSolver>();
  if (name == "eigen") return std::make_unique<EigenLuSolver>();
#if HYGEAR_HAVE_PETSC
  if (name == "petsc") return std::make_unique<PetscSolver>();
#else
  if (name == "petsc")
    throw std::invalid_argument(
        "linear solver 'petsc' is not in this build (HYGEAR_WITH_PETSC=OFF); install PETSc "
        "(scripts/install-deps.sh) and rebuild");
#endif
  std::string valid;
  for (const auto& n : solver_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown linear solver '" + name + "' (valid: " + valid + ")");
}

}  // namespace hygear::linsolve
