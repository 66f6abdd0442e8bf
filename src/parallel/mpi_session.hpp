#pragma once
// The process's place in an MPI job and MPI's start and end, in one place. Built without MPI
// (HYGEAR_WITH_PETSC=OFF) every process is rank 0 of 1 and start_mpi() throws, naming the
// build option. MPI is started only by the features that need it (`--solver petsc`,
// `sweep --mpi`), so a plain run never pays for it; finish_mpi() ends it (and PETSc) once.
#include <functional>

namespace hygear::parallel {

/// True when HyGear was built with MPI (and PETSc).
bool built_with_mpi();

/// True when an MPI launcher (mpirun, mpiexec, srun) started this process, whatever the rank
/// count: it sets the launcher's environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK).
bool launched_by_mpi();

/// The rank count the launcher announced (OMPI_COMM_WORLD_SIZE, PMI_SIZE), before MPI starts;
/// 1 when not launched by MPI.
int launched_size();

/// Starts MPI once (MPI_Init_thread, funnelled: only the main thread calls MPI). Does nothing
/// when it runs already (PETSc may have started it). Throws std::runtime_error when built
/// without MPI.
void start_mpi();

/// Rank in MPI_COMM_WORLD and its size; 0 and 1 while MPI is not running.
int rank();
int size();
inline bool is_root() {
  return rank() == 0;
}

/// Registers a step of the shutdown, run by finish_mpi() before MPI_Finalize in the reverse
/// order of registration (PETSc registers PetscFinalize here).
void at_finish(std::function<void()> step);

/// Runs the registered shutdown steps, then MPI_Finalize if start_mpi() started MPI.
/// Idempotent; called by main() on its way out.
void finish_mpi();

}  // namespace hygear::parallel
