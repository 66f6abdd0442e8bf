#include "parallel/mpi_session.hpp"

#include <cstdlib>
#include <stdexcept>
#include <vector>

#if HYGEAR_HAVE_MPI
#include <mpi.h>
#endif

namespace hygear::parallel {

namespace {

std::vector<std::function<void()>>& finish_steps() {
  static std::vector<std::function<void()>> steps;
  return steps;
}
bool started_here = false;

}  // namespace

bool built_with_mpi() {
  return HYGEAR_HAVE_MPI != 0;
}

bool launched_by_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(var)) return true;
  return false;
}

int launched_size() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* text = std::getenv(var)) {
      const int n = std::atoi(text);
      if (n > 0) return n;
    }
  return 1;
}

#if HYGEAR_HAVE_MPI

void start_mpi() {
  int running = 0;
  MPI_Initialized(&running);
  if (running) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  started_here = true;
}

namespace {
bool mpi_running() {
  int running = 0, done = 0;
  MPI_Initialized(&running);
  MPI_Finalized(&done);
  return running && !done;
}
}  // namespace

int rank() {
  int r = 0;
  if (mpi_running()) MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  int s = 1;
  if (mpi_running()) MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

#else

void start_mpi() {
  throw std::runtime_error(
      "this HyGear was built without MPI (HYGEAR_WITH_PETSC=OFF); install PETSc and OpenMPI "
      "(scripts/install-deps.sh) and rebuild");
}
int rank() {
  return 0;
}
int size() {
  return 1;
}

#endif

void at_finish(std::function<void()> step) {
  finish_steps().push_back(std::move(step));
}

void finish_mpi() {
  auto& steps = finish_steps();
  while (!steps.empty()) {
    auto step = std::move(steps.back());
    steps.pop_back();
    step();
  }
#if HYGEAR_HAVE_MPI
  if (started_here && mpi_running()) MPI_Finalize();
#endif
  started_here = false;
}

}  // namespace hygear::parallel
