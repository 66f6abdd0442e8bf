#pragma once
// Typed errors. Every user-facing failure is one of these; the CLI maps them to exit codes
// (InputError -> 2, NumericalError -> 3, OutputError -> 5). Programmer errors use assert().
#include <stdexcept>
#include <string>

#include "core/text.hpp"

namespace hygear {

/// Bad input: names the file, the line (0 = unknown), the dotted key and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& what);
  /// With a column too (1-based character column, 0 = unknown): "file:line:column: ...".
  InputError(std::string file, int line, int column, std::string key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  /// What was expected, without the location (what() = location + ": " + reason()).
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  int column_ = 0;
  std::string key_;
  std::string reason_;
};

/// Numerical trouble (singular matrix, NaN, divergence): names where it happened.
class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& what) : std::runtime_error(printable(what)) {}
};

/// A result file could not be written completely (disk full, I/O error, no permission): names
/// the file and the system's reason. The file is never left in place half-written.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace hygear
