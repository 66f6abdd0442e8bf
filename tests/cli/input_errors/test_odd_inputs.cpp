// Odd inputs through the real hygear binary (issue 8, items 5 and 6): text that is not UTF-8,
// control characters echoed in messages, and a case or torque CSV that is a folder, a FIFO or a
// device. Each is an input error (exit 2) naming the file, line and key or the path, never a
// blocked process or a half-written summary.json.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;
using Catch::Contains;
using Catch::StartsWith;

namespace {

// Two torsional bodies on a shaft, one support; a modal run of it takes milliseconds.
const std::string kBaseline = R"yaml(name: odd-inputs
description: two discs on a shaft
model: {dof_set: torsional}
bodies:
  - {name: disc-a, mass: 1.0, inertia: 0.5}
  - {name: disc-b, mass: 1.0, inertia: 0.5}
shafts:
  - {name: shaft, bodies: [disc-a, disc-b], torsion: 1.0e6}
bearings:
  - {name: support, body: disc-a, torsion: 1.0e6}
analyses:
  modal: {method: dense}
)yaml";

/// Writes text as dir/case.yaml and returns its path.
std::string write_case(const TempDir& dir, const std::string& text) {
  const std::string file = dir / "case.yaml";
  write_text(file, text);
  return file;
}

/// `hygear run CASE -o dir/out --quiet`.
CliResult run_case(const TempDir& dir, const std::string& case_path) {
  return run_cli({"run", case_path, "-o", dir / "out", "--quiet"}, dir);
}

/// Exit code 2, one line on stderr starting with prefix and holding every word, no summary.
void expect_input_error(const CliResult& r, const TempDir& dir, const std::string& prefix,
                        const std::vector<std::string>& words) {
  hygear_cli_test::expect_input_error(r, prefix, words);
  CHECK_FALSE(fs::exists(dir / "out/summary.json"));
  CHECK_FALSE(fs::exists(dir / "out/summary.json.part"));
}

/// No byte of text is a control character other than the line ends, and none is >= 0x80 (the
/// messages of these tests are ASCII once escaped).
bool plain_ascii_lines(const std::string& text) {
  for (char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x80 || (c < 0x20 && c != '\n')) return false;
  }
  return true;
}

/// While alive, opens the FIFO for writing (and closes it at once) whenever a reader has it
/// open, so that a reader that wrongly opens it sees end-of-file instead of blocking forever;
/// opened() tells whether that ever happened.
class FifoWatchdog {
 public:
  explicit FifoWatchdog(std::string fifo) : fifo_(std::move(fifo)), thread_([this] { watch(); }) {}
  ~FifoWatchdog() {
    stop_ = true;
    thread_.join();
  }
  FifoWatchdog(const FifoWatchdog&) = delete;
  FifoWatchdog& operator=(const FifoWatchdog&) = delete;
  bool opened() const { return opened_; }

 private:
  void watch() {
    while (!stop_) {
      const int fd = ::open(fifo_.c_str(), O_WRONLY | O_NONBLOCK);  // fails while no reader
      if (fd >= 0) {
        opened_ = true;
        ::close(fd);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::string fifo_;
  std::atomic<bool> stop_{false}, opened_{false};
  std::thread thread_;
};

std::string make_fifo(const TempDir& dir, const std::string& name) {
  const std::string path = dir / name;
  if (::mkfifo(path.c_str(), 0600) != 0) throw std::runtime_error("cannot create FIFO " + path);
  return path;
}

}  // namespace

// ---- positive controls ----

TEST_CASE("the odd-inputs baseline runs, as a file and as a folder holding case.yaml",
          "[cli][input]") {
  TempDir dir;
  write_case(dir, kBaseline);
  for (const std::string& path : {dir / "case.yaml", dir.path().string()}) {
    const CliResult r = run_case(dir, path);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 0);
    CHECK(fs::exists(dir / "out/summary.json"));
    fs::remove(dir / "out/summary.json");
  }
}

// ---- item 5: text that is not UTF-8, control characters ----

TEST_CASE("a body name that is not UTF-8 is refused with file, line and key", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "name: disc-b,", "name: disc\xff-b,");
  const std::string file = write_case(dir, bad);
  const CliResult r = run_case(dir, file);
  expect_input_error(r, dir,
                     error_prefix(file, line_of(bad, "disc\xff-b,"), "bodies.disc\\xFF-b.name"),
                     {"expected UTF-8 text", "'disc\\xFF-b'"});
  CHECK(plain_ascii_lines(r.err));
}

TEST_CASE("any text value that is not UTF-8 is refused, e.g. the description or a list of names",
          "[cli][input]") {
  TempDir dir;
  {
    const std::string bad = replace_once(kBaseline, "two discs", "two \xc3\x28 discs");
    const std::string file = write_case(dir, bad);
    expect_input_error(run_case(dir, file), dir,
                       error_prefix(file, line_of(bad, "description"), "description"),
                       {"expected UTF-8 text", "\\xC3("});
  }
  {
    const std::string bad = replace_once(kBaseline, "[disc-a, disc-b]", "[disc-a, \xed\xa0\x80]");
    const std::string file = write_case(dir, bad);
    expect_input_error(run_case(dir, file), dir,
                       error_prefix(file, line_of(bad, "{name: shaft"), "shafts.shaft.bodies"),
                       {"expected UTF-8 text", "\\xED\\xA0\\x80"});
  }
}

TEST_CASE("control characters from the case are escaped in error messages", "[cli][input]") {
  TempDir dir;
  // YAML double-quoted escapes: a bell and a newline inside a body name that does not exist.
  const std::string bad = replace_once(kBaseline, "body: disc-a,", "body: \"no\\abody\\nhere\",");
  const std::string file = write_case(dir, bad);
  const CliResult r = run_case(dir, file);
  expect_input_error(r, dir,
                     error_prefix(file, line_of(bad, "name: support"), "bearings.support.body"),
                     {"no body named 'no\\x07body\\nhere'"});
  CHECK(plain_ascii_lines(r.err));
}

TEST_CASE("check prints names with control characters escaped", "[cli][input]") {
  TempDir dir;
  const std::string odd = replace_once(kBaseline, "name: disc-b,", "name: \"disc\\tb\\r\\n\",");
  const std::string text = replace_once(odd, "[disc-a, disc-b]", "[disc-a, \"disc\\tb\\r\\n\"]");
  const CliResult r = run_cli({"check", write_case(dir, text), "--quiet"}, dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("disc\\tb\\r\\n"));
  CHECK(plain_ascii_lines(r.out));
}

// ---- item 6: folders, FIFOs, devices ----

TEST_CASE("a folder without case.yaml, or whose case.yaml is a folder, is refused naming the path",
          "[cli][input]") {
  TempDir dir;
  const std::string empty = dir / "empty";
  fs::create_directory(empty);
  expect_input_error(run_case(dir, empty), dir, "error: " + empty + ": ", {"no case.yaml"});
  const std::string nested = dir / "nested";
  fs::create_directories(nested + "/case.yaml");
  expect_input_error(run_case(dir, nested), dir,
                     "error: " + nested + "/case.yaml: ", {"is a folder"});
}

TEST_CASE("a FIFO as the case is refused naming it, without opening it", "[cli][input]") {
  TempDir dir;
  const std::string fifo = make_fifo(dir, "case.fifo");
  FifoWatchdog watchdog(fifo);
  for (const char* command : {"check", "run"}) {
    const CliResult r = command == std::string("check") ? run_cli({"check", fifo, "--quiet"}, dir)
                                                        : run_case(dir, fifo);
    expect_input_error(r, dir, "error: " + fifo + ": ", {"FIFO"});
  }
  CHECK_FALSE(watchdog.opened());
}

TEST_CASE("a FIFO named case.yaml in a case folder is refused without opening it", "[cli][input]") {
  TempDir dir;
  const std::string fifo = make_fifo(dir, "case.yaml");
  FifoWatchdog watchdog(fifo);
  expect_input_error(run_case(dir, dir.path().string()), dir, "error: " + fifo + ": ", {"FIFO"});
  CHECK_FALSE(watchdog.opened());
}

TEST_CASE("a device as the case is refused naming it", "[cli][input]") {
  TempDir dir;
  expect_input_error(run_case(dir, "/dev/null"), dir, "error: /dev/null: ", {"device"});
}

TEST_CASE("an unreadable case file is refused naming it", "[cli][input]") {
  if (::geteuid() == 0) {
    WARN("running as root: every file is readable, nothing to test");
    return;
  }
  TempDir dir;
  const std::string file = write_case(dir, kBaseline);
  fs::permissions(file, fs::perms::none);
  expect_input_error(run_case(dir, file), dir, "error: " + file + ": ", {"not readable"});
}

TEST_CASE("a torque CSV path that is a folder or a FIFO is refused naming the key and path",
          "[cli][input]") {
  TempDir dir;
  fs::create_directory(dir / "torque-folder");
  const std::string fifo = make_fifo(dir, "torque.fifo");
  FifoWatchdog watchdog(fifo);
  for (const std::string& csv : {std::string("torque-folder"), std::string("torque.fifo")}) {
    const std::string text =
        kBaseline + "loads:\n  input: {body: disc-b, torque: 100, csv: " + csv + "}\n";
    const std::string file = write_case(dir, text);
    expect_input_error(run_case(dir, file), dir,
                       error_prefix(file, line_of(text, "csv:"), "loads.input.csv"), {dir / csv});
  }
  CHECK_FALSE(watchdog.opened());
}
