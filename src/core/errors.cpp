#include "core/errors.hpp"

#include "core/text.hpp"

namespace hygear {

namespace {
std::string format_input_error(const std::string& file, int line, int column,
                               const std::string& key, const std::string& what) {
  // Names and values come from input files: shown escaped (core/text.hpp).
  std::string where = file.empty() ? std::string("<input>") : printable(file);
  if (line > 0) where += ":" + std::to_string(line);
  if (line > 0 && column > 0) where += ":" + std::to_string(column);
  if (!key.empty()) where += ": key '" + printable(key) + "'";
  return where + ": " + printable(what);
}
}  // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& what)
    : InputError(std::move(file), line, 0, std::move(key), what) {}

InputError::InputError(std::string file, int line, int column, std::string key,
                       const std::string& what)
    : std::runtime_error(format_input_error(file, line, column, key, what)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      reason_(what) {}

}  // namespace hygear
