#pragma once
// mpirun for the tests (OpenMPI's): K ranks on a 2-core machine that may run other tests too
// (--oversubscribe), unbound, and as root where the tests run as root.
#include <dirent.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hygear::test {

/// The words of the launcher, for BackgroundCli.
inline std::vector<std::string> mpirun_words(int ranks) {
  std::vector<std::string> m = {"mpirun",          "-np",       std::to_string(ranks),
                                "--oversubscribe", "--bind-to", "none"};
  if (::geteuid() == 0) m.push_back("--allow-run-as-root");
  return m;
}

/// The same as one shell word list.
inline std::string mpirun(int ranks) {
  std::string line;
  for (const std::string& w : mpirun_words(ranks)) line += (line.empty() ? "" : " ") + w;
  return line;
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

/// The processes whose command line holds text; *pid (when given) the one among them that is
/// MPI rank `rank` (its OMPI_COMM_WORLD_RANK), or -1.
inline std::vector<int> processes_with(const std::string& text, int rank = 0, int* pid = nullptr) {
  const auto read = [](const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  std::vector<int> pids;
  if (pid) *pid = -1;
  DIR* proc = ::opendir("/proc");
  if (!proc) return pids;
  while (dirent* e = ::readdir(proc)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    const std::string dir = std::string("/proc/") + e->d_name;
    std::string cmd = read(dir + "/cmdline");
    for (char& c : cmd)
      if (c == '\0') c = ' ';
    if (cmd.find(text) == std::string::npos) continue;
    pids.push_back(std::stoi(e->d_name));
    const std::string rank_variable = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + '\0';
    if (pid && read(dir + "/environ").find(rank_variable) != std::string::npos) *pid = pids.back();
  }
  ::closedir(proc);
  return pids;
}

}  // namespace hygear::test
