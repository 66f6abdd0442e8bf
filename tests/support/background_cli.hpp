#pragma once
// The hygear binary run in the background, for tests that signal a run in progress: start it,
// wait until a file appears (the run reached a given point), send a signal, collect the exit.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace hygear::test {

class BackgroundCli {
 public:
  /// Starts `launcher... hygear args...` (launcher: e.g. {"mpirun", "-np", "2"}, found on the
  /// PATH; none by default) with stdout and stderr appended to log_file.
  BackgroundCli(const std::vector<std::string>& args, const std::string& log_file,
                const std::vector<std::string>& launcher = {}) {
    std::vector<std::string> argv_text = launcher;
    argv_text.push_back(HYGEAR_CLI);
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      const int fd = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2);
      std::vector<char*> argv;
      for (std::string& a : argv_text) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execvp(argv[0], argv.data());
      ::_exit(127);
    }
  }
  /// Kills a run the test left running (a failed REQUIRE), so nothing outlives the test.
  ~BackgroundCli() {
    if (pid_ > 0 && exit_code_ < 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  BackgroundCli(const BackgroundCli&) = delete;
  BackgroundCli& operator=(const BackgroundCli&) = delete;

  pid_t pid() const { return pid_; }
  /// Waits until path exists (true) or the process ended or timeout_s passed (false).
  bool wait_for_file(const std::string& path, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (std::filesystem::exists(path)) return true;
      if (finished()) return std::filesystem::exists(path);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  void signal(int sig) { ::kill(pid_, sig); }
  /// Waits for the exit; 128 + signal if a signal ended it (as a shell reports it).
  int wait() {
    if (exit_code_ >= 0) return exit_code_;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    record(status);
    return exit_code_;
  }

 private:
  bool finished() {
    if (exit_code_ >= 0) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    record(status);
    return true;
  }
  void record(int status) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  pid_t pid_ = -1;
  int exit_code_ = -1;
};

}  // namespace hygear::test
