#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/errors.hpp"

namespace hygear::output {

namespace {
std::string system_reason() {
  return errno != 0 ? std::strerror(errno) : "I/O error";
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  errno = 0;
  out_.open(path_ + ".part", std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError("cannot create " + path_ + ".part: " + system_reason());
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::check() {
  if (!out_) fail("write failed");
}

void AtomicFile::commit() {
  if (committed_) return;
  if (!out_) fail("write failed");  // errno still tells why
  errno = 0;
  out_.flush();
  if (!out_) fail("write failed");
  out_.close();
  if (out_.fail()) fail("closing failed");
  std::error_code ec;
  std::filesystem::rename(path_ + ".part", path_, ec);
  if (ec) {
    discard();
    throw OutputError("cannot write " + path_ + ": renaming " + path_ +
                      ".part failed: " + ec.message());
  }
  committed_ = true;
}

void AtomicFile::discard() noexcept {
  if (discarded_ || committed_) return;
  discarded_ = true;
  if (out_.is_open()) out_.close();
  std::error_code ignored;
  std::filesystem::remove(path_ + ".part", ignored);
}

void AtomicFile::fail(const std::string& what) {
  const std::string reason = system_reason();
  discard();
  throw OutputError("cannot write " + path_ + " (" + what + ": " + reason +
                    "); the file was not written");
}

void write_text_atomic(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  f.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  f.commit();
}

void write_series_step(const std::string& path, std::string_view bytes) {
  errno = 0;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError("cannot create " + path + ": " + system_reason());
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  const std::string reason = system_reason();
  const bool closed = ::close(fd) == 0;
  if (done < bytes.size() || !closed) {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
    throw OutputError("cannot write " + path + " (" + (closed ? reason : system_reason()) +
                      "); the file was not written");
  }
}

}  // namespace hygear::output
