#pragma once
// PETSc's start and its error handling, for every PETSc-backed class. PETSc is started on
// first use (it starts MPI unless parallel::start_mpi() did) and finalised by
// parallel::finish_mpi(). PETSc's own `Vec`/`Mat` types clash with hygear::Vec/Mat: write
// `::Vec`, `::Mat` for PETSc's.
#include <petscsys.h>

#include <string>

namespace hygear::linsolve::petsc {

/// Starts PETSc once: reads PETSC_OPTIONS and the options given to add_options(), and makes
/// PETSc return errors instead of printing tracebacks. Throws std::runtime_error on failure.
void initialize();

/// Adds PETSc options ("-ksp_type cg -pc_type gamg", "-log_view") to PETSc's database, as if
/// given in PETSC_OPTIONS; they reach every PETSc object configured afterwards. Starts PETSc.
/// Throws std::invalid_argument when PETSc rejects the text.
void add_options(const std::string& options);

/// Throws NumericalError("<who>: <what> failed: <PETSc's message>") when code is not 0.
void check(PetscErrorCode code, const std::string& who, const char* what);

}  // namespace hygear::linsolve::petsc
