#include "io/input_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

namespace hygear::io {

namespace fs = std::filesystem;

namespace {

std::string file_type_reason(fs::file_type type) {
  switch (type) {
    case fs::file_type::regular:
      return "";
    case fs::file_type::not_found:
      return "no such file";
    case fs::file_type::directory:
      return "is a folder, not a file";
    case fs::file_type::fifo:
      return "is a FIFO (named pipe), not a regular file";
    case fs::file_type::socket:
      return "is a socket, not a regular file";
    case fs::file_type::block:
    case fs::file_type::character:
      return "is a device, not a regular file";
    default:
      return "is not a regular file";
  }
}

}  // namespace

std::string unreadable_reason(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows symbolic links
  if (ec && status.type() != fs::file_type::not_found) return "cannot be examined: " + ec.message();
  const std::string reason = file_type_reason(status.type());
  if (!reason.empty()) return reason;
  if (::access(path.c_str(), R_OK) != 0) return "is not readable (permission denied)";
  return "";
}

std::string read_input_file(const std::string& path, const std::string& what) {
  const std::string reason = unreadable_reason(path);
  if (!reason.empty()) throw InputError(path, 0, "", "cannot read the " + what + ": " + reason);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the " + what + " for reading");
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) text.append(chunk, in.gcount());
  if (in.bad()) throw InputError(path, 0, "", "cannot read the " + what + " (read error)");
  return text;
}

}  // namespace hygear::io
