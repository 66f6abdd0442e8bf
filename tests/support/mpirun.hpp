#pragma once
// mpirun for the tests (OpenMPI's): K ranks on a 2-core machine that may run other tests too
// (--oversubscribe), unbound, and as root where the tests run as root.
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace hygear::test {

inline std::string mpirun(int ranks) {
  std::string m = "mpirun -np " + std::to_string(ranks) + " --oversubscribe --bind-to none";
  if (::geteuid() == 0) m += " --allow-run-as-root";
  return m;
}

/// Why an MPI test cannot run here, or empty.
inline std::string mpi_missing() {
#if !HYGEAR_HAVE_MPI
  return "this build has no MPI (HYGEAR_WITH_PETSC=OFF)";
#else
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) return "mpirun is not installed";
  return "";
#endif
}

}  // namespace hygear::test
