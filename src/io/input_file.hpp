#pragma once
// Opening the files a case consists of (the case file, a torque CSV) safely: only regular,
// readable files, checked by type before anything is opened (a FIFO would block forever).
#include <string>

namespace hygear::io {

/// Why path cannot be read as an input file ("no such file", "is a folder", "is a FIFO", ...),
/// or "" if it can. Never opens path.
std::string unreadable_reason(const std::string& path);

/// The whole content of the input file path; InputError naming path when unreadable_reason()
/// finds a reason or reading fails. what names the file's role, e.g. "case file".
std::string read_input_file(const std::string& path, const std::string& what);

}  // namespace hygear::io
