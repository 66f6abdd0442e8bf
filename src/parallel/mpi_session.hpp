#pragma once
// The process's place in an MPI job and MPI's start and end, in one place. Built without MPI
// (HYGEAR_WITH_PETSC=OFF) every process is rank 0 of 1 and start_mpi() throws, naming the
// build option. MPI is started only by the features that need it (`--solver petsc`,
// `sweep --mpi`), so a plain run never pays for it; finish_mpi() ends it (and PETSc) once.
#include <functional>
#include <optional>
#include <string>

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

/// True for an environment variable an MPI launcher sets for its ranks (OMPI_*, PMIX_*, PMI_*,
/// MPI_LOCAL*, HYDRA_*): a process started by a rank without them is not part of the job.
bool is_launcher_variable(const std::string& name);

/// A text message between ranks of MPI_COMM_WORLD (`sweep --mpi` hands out points with these).
struct Message {
  int source = -1;
  int tag = -1;
  std::string text;
};

/// The next message waiting for this rank (any source, any tag), received; nothing when none
/// has arrived (MPI_Iprobe: never blocks). Nothing while MPI is not running.
std::optional<Message> poll_message();

/// Sends text to rank dest with tag (MPI_Send). Throws std::runtime_error on an MPI error, or
/// when MPI is not running.
void send_message(int dest, int tag, const std::string& text);

/// Registers a step of the shutdown, run by finish_mpi() before MPI_Finalize in the reverse
/// order of registration (PETSc registers PetscFinalize here).
void at_finish(std::function<void()> step);

/// Runs the registered shutdown steps, then MPI_Finalize if start_mpi() started MPI.
/// Idempotent; called by main() on its way out.
void finish_mpi();

}  // namespace hygear::parallel
