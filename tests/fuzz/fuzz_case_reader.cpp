// libFuzzer harness of the case reader (doc/fuzzing.md): the input bytes are a case file's
// text, read in memory by io::read_case_text. An InputError is the expected answer to bad
// input; any other exception, a crash, a hang or a sanitizer report is a bug in the reader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "io/case_reader.hpp"

namespace {
// Relative paths in the input (a torque CSV) resolve under this folder, which does not exist.
const char* const kCaseFile = "/nonexistent-hygear-fuzz/case.yaml";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)hygear::io::read_case_text(text, kCaseFile);
  } catch (const hygear::InputError&) {
    // bad input, reported as such: fine
  }
  return 0;
}
