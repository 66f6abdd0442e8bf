#include "app/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "parallel/mpi_session.hpp"

extern char** environ;

namespace hygear::app {

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot locate the hygear executable: " + ec.message());
  return p.string();
}

pid_t spawn_logged(const std::string& exe, const std::vector<std::string>& args,
                   const std::string& log_path, const std::vector<std::string>& extra_env) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    if (!parallel::is_launcher_variable(kv.substr(0, kv.find('=')))) env.push_back(kv);
  }
  for (const std::string& kv : extra_env) {
    const std::string name = kv.substr(0, kv.find('='));
    if (!std::getenv(name.c_str())) env.push_back(kv);
  }
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, STDIN_FILENO);
  // Own process group: a Ctrl-C on the terminal reaches the sweep only, which forwards it once.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + exe + ": " + std::strerror(rc));
  return pid;
}

namespace {
ChildExit wait_without_blocking(pid_t which) {
  ChildExit r;
  int status = 0;
  const pid_t pid = waitpid(which, &status, WNOHANG);
  if (pid <= 0) return r;
  r.pid = pid;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}
}  // namespace

ChildExit poll_finished_child() {
  return wait_without_blocking(-1);
}

ChildExit poll_child(pid_t pid) {
  return wait_without_blocking(pid);
}

void interrupt_child(pid_t pid, int signal) {
  kill(pid, signal);
}

}  // namespace hygear::app
