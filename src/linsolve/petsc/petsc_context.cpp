#include "linsolve/petsc/petsc_context.hpp"

#include <stdexcept>

#include "core/errors.hpp"
#include "parallel/mpi_session.hpp"

namespace hygear::linsolve::petsc {

void initialize() {
  PetscBool started = PETSC_FALSE;
  PetscInitialized(&started);
  if (started) return;
  // PetscInitializeNoArguments reads PETSC_OPTIONS (and ~/.petscrc); HyGear's own command line
  // is not PETSc's. MPI_Init happens here unless parallel::start_mpi() ran first.
  if (PetscInitializeNoArguments() != 0) throw std::runtime_error("PETSc: PetscInitialize failed");
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);  // codes, not printed tracebacks
  parallel::at_finish([] {
    PetscBool finalized = PETSC_FALSE;
    PetscFinalized(&finalized);
    if (!finalized) PetscFinalize();
  });
}

void add_options(const std::string& options) {
  initialize();
  if (PetscOptionsInsertString(nullptr, options.c_str()) != 0)
    throw std::invalid_argument("PETSc rejects the options '" + options + "'");
  // -log_view is read by PetscInitialize, which ran before: start the logging it asks for
  // here (PetscFinalize prints it).
  PetscBool log_view = PETSC_FALSE;
  PetscOptionsHasName(nullptr, nullptr, "-log_view", &log_view);
  if (log_view) PetscLogDefaultBegin();
}

void check(PetscErrorCode code, const std::string& who, const char* what) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw NumericalError(who + ": " + what + " failed: " + (text ? text : "PETSc error") +
                       " (PETSc error " + std::to_string(static_cast<int>(code)) + ")");
}

}  // namespace hygear::linsolve::petsc
