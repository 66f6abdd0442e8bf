#pragma once
// Child processes of `hygear sweep`: each point runs as its own hygear process, so a crash or
// an out-of-memory in one point cannot take the others down.
#include <sys/types.h>

#include <string>
#include <vector>

namespace hygear::app {

/// This executable (/proc/self/exe).
std::string self_executable();

/// Starts exe with args; stdout and stderr go to log_path (created or truncated). The child
/// inherits the environment plus `extra_env` ("NAME=value", added only when NAME is unset),
/// less an MPI launcher's variables: a point started by a rank is not a rank of the job.
/// Throws std::runtime_error when the process cannot be started.
pid_t spawn_logged(const std::string& exe, const std::vector<std::string>& args,
                   const std::string& log_path, const std::vector<std::string>& extra_env);

struct ChildExit {
  pid_t pid = -1;      ///< -1: no child has finished yet
  int exit_code = -1;  ///< when it exited normally
  int signal = 0;      ///< when a signal killed it
};

/// A finished child, if any, without blocking.
ChildExit poll_finished_child();

/// The exit of child pid if it has finished, without blocking (pid -1 while it runs). Waits for
/// that child only: under MPI the process may have other children of MPI's own.
ChildExit poll_child(pid_t pid);

/// Sends the stop request (SIGINT, SIGTERM or SIGHUP) to the child.
void interrupt_child(pid_t pid, int signal);

}  // namespace hygear::app
