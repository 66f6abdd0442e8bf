#pragma once
// Helpers for tests that run the real hygear binary: scratch folders, case files, running the
// CLI with stdout/stderr captured, and locating lines in YAML text.
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hygear_cli_test {

namespace fs = std::filesystem;

/// A fresh folder under the system temp directory, removed (with its contents) at scope exit.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    std::random_device rd;
    for (int attempt = 0; attempt < 100; ++attempt) {
      const fs::path p = fs::temp_directory_path() /
                         ("hygear-cli-" + std::to_string(::getpid()) + "-" +
                          std::to_string(counter++) + "-" + std::to_string(rd() % 1000000));
      std::error_code ec;
      if (fs::create_directory(p, ec)) {
        path_ = p;
        return;
      }
    }
    throw std::runtime_error("cannot create a scratch folder under " +
                             fs::temp_directory_path().string());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  /// Path of an entry inside the folder, as a string.
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

inline void write_text(const std::string& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + file);
  out << text;
}

inline std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Single-quoted for /bin/sh.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CliResult {
  int exit_code = -1;  ///< process exit code; 128 + signal if it was killed by a signal
  std::string out, err;
  std::string command;  ///< as run, for failure messages
};

/// Runs `launcher hygear args...` (launcher: e.g. "mpirun -np 2 ...", or empty) with stdout and
/// stderr captured in files of scratch.
inline CliResult run_cli_under(const std::string& launcher, const std::vector<std::string>& args,
                               const TempDir& scratch) {
  CliResult r;
  const std::string out_file = scratch / "cli-stdout.txt", err_file = scratch / "cli-stderr.txt";
  std::string cmd = (launcher.empty() ? "" : launcher + " ") + shell_quote(HYGEAR_CLI);
  for (const std::string& a : args) cmd += " " + shell_quote(a);
  r.command = cmd;
  cmd += " >" + shell_quote(out_file) + " 2>" + shell_quote(err_file);
  const int status = std::system(cmd.c_str());
  if (status != -1 && WIFEXITED(status))
    r.exit_code = WEXITSTATUS(status);
  else if (status != -1 && WIFSIGNALED(status))
    r.exit_code = 128 + WTERMSIG(status);
  r.out = read_text(out_file);
  r.err = read_text(err_file);
  return r;
}

/// Runs `hygear args...` with stdout and stderr captured in files of scratch.
inline CliResult run_cli(const std::vector<std::string>& args, const TempDir& scratch) {
  return run_cli_under("", args, scratch);
}

/// Number of lines in text (a last line without '\n' counts).
inline int line_count(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  if (!text.empty() && text.back() != '\n') ++n;
  return n;
}

/// 1-based line of the only occurrence of marker in text; throws unless there is exactly one.
inline int line_of(const std::string& text, const std::string& marker) {
  const auto pos = text.find(marker);
  if (pos == std::string::npos || text.find(marker, pos + 1) != std::string::npos)
    throw std::logic_error("test setup: '" + marker + "' must occur exactly once in the case");
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

/// text with the only occurrence of from replaced by to; throws unless there is exactly one.
inline std::string replace_once(const std::string& text, const std::string& from,
                                const std::string& to) {
  const auto pos = text.find(from);
  if (pos == std::string::npos || text.find(from, pos + 1) != std::string::npos)
    throw std::logic_error("test setup: '" + from + "' must occur exactly once in the case");
  return text.substr(0, pos) + to + text.substr(pos + from.size());
}

/// The start of the CLI's one-line input error: "error: FILE:LINE: key 'KEY': ".
inline std::string error_prefix(const std::string& file, int line, const std::string& key) {
  std::string p = "error: " + file;
  if (line > 0) p += ":" + std::to_string(line);
  if (!key.empty()) p += ": key '" + key + "'";
  return p + ": ";
}

/// Exit code 2, exactly one line on stderr that starts with prefix and contains every word.
inline void expect_input_error(const CliResult& r, const std::string& prefix,
                               const std::vector<std::string>& words) {
  INFO("command: " << r.command);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(line_count(r.err) == 1);
  CHECK_THAT(r.err, Catch::StartsWith(prefix));
  for (const std::string& w : words) CHECK_THAT(r.err, Catch::Contains(w));
}

/// The cells of a CSV text, row by row (double quotes group cells holding commas).
inline std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cells.push_back(cell), cell.clear();
      else
        cell += c;
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

/// The index of a named column in a CSV header (the test fails without it).
inline std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  FAIL("no column " << name);
  return 0;
}

}  // namespace hygear_cli_test
