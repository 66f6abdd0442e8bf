#pragma once
// Test support: build a Case from YAML text (written to a temporary file so that the real
// reader, with its line-numbered errors, is what the tests exercise).
#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/case_reader.hpp"

namespace hygear::test {

/// A fresh temporary folder, removed with everything in it when the object goes (also when a
/// test fails or throws).
class TempFolder {
 public:
  TempFolder() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("hygear-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Reads yaml as a case file: the text goes to a file in a fresh temporary folder (so that the
/// real reader, with its line-numbered errors, is exercised), removed again whatever happens.
inline io::Case case_from_yaml(const std::string& yaml,
                               const std::vector<std::string>& overrides = {}) {
  const TempFolder dir;
  const auto file = dir.path() / "case.yaml";
  std::ofstream(file) << yaml;
  return io::read_case(file.string(), overrides);
}

/// The whole text of a file (empty if it cannot be read).
inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string source_path(const std::string& relative) {
  return std::string(HYGEAR_SOURCE_DIR) + "/" + relative;
}

}  // namespace hygear::test
