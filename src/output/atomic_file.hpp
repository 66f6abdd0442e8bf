#pragma once
// The one way HyGear writes a result file: into "<path>.part", renamed to <path> only after the
// last byte was written, flushed and closed without error. A failed write (disk full, I/O
// error) throws OutputError naming the file and removes the .part file, so a reader finds
// either the complete file or none.
#include <fstream>
#include <string>
#include <string_view>

namespace hygear::output {

class AtomicFile {
 public:
  /// Opens <path>.part (truncated); throws OutputError when it cannot be created.
  explicit AtomicFile(std::string path);
  /// Removes the .part file unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  /// Throws OutputError (and discards the file) if a write so far has failed. Cheap: call it
  /// after every row of a long table so a full disk stops the run early.
  void check();
  /// Flushes, closes and renames into place; throws OutputError on any failure.
  void commit();
  /// Closes and removes the .part file (idempotent).
  void discard() noexcept;
  bool committed() const { return committed_; }

 private:
  [[noreturn]] void fail(const std::string& what);

  std::string path_;
  std::ofstream out_;
  bool committed_ = false;
  bool discarded_ = false;
};

/// Writes text to path through an AtomicFile.
void write_text_atomic(const std::string& path, std::string_view text);

/// The one exception: a step of a series whose index (a .pvd collection) lists the step only
/// after this returned. Written in place, without the .part + rename, which on ext4 costs as
/// much as writing a 130 kB step (doc/performance.md, "VTK output"). A failed write removes the
/// file and throws OutputError naming it; a killed process may leave the step it was writing
/// half-written, but never listed.
void write_series_step(const std::string& path, std::string_view bytes);

}  // namespace hygear::output
