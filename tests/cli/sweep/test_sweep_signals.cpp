// Requirements: a batch scheduler's SIGTERM (or a closed terminal's SIGHUP) stops `hygear
// sweep` like Ctrl-C: it is forwarded to the running points, the sweep waits for them (no
// point outlives it) and exits 128 + signal; running the same command again resumes and gives
// the sweep.csv of an uninterrupted sweep.
#include <dirent.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli/input_errors/cli_helpers.hpp"
#include "support/background_cli.hpp"
#include "support/gear_pair_case.hpp"

using namespace hygear_cli_test;
using hygear::test::BackgroundCli;

namespace {

// Processes whose command line mentions text (the sweep's folder: its points' -o).
int processes_mentioning(const std::string& text) {
  int n = 0;
  DIR* proc = ::opendir("/proc");
  if (!proc) return -1;
  while (dirent* e = ::readdir(proc)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::string cmd = read_text(std::string("/proc/") + e->d_name + "/cmdline");
    for (char& c : cmd)
      if (c == '\0') c = ' ';
    n += cmd.find(text) != std::string::npos;
  }
  ::closedir(proc);
  return n;
}

}  // namespace

TEST_CASE("SIGTERM and SIGHUP stop a sweep and its points and the resumed sweep is complete",
          "[cli][sweep][integrity]") {
  const auto [sig, code] = GENERATE(table<int, int>({{SIGTERM, 143}, {SIGHUP, 129}}));
  TempDir dir;
  const std::string file = dir / "case.yaml";
  // About 0.2 s per point: 500 s of a 25 Hz mesh at 32 steps per period (100 s took 0.07 s: the
  // sweep could end before the signal).
  write_text(file, hygear::test::gear_pair_case(0.5, 0.1) +
                       "analyses: {transient: {duration: 500, output_stride: 100}}\n");
  const std::vector<std::string> sweep = {
      "sweep", file, "-q", "-j", "2", "--param", "analyses.transient.skip=0,10,20,30"};
  auto with_out = [&](const std::string& out) {
    std::vector<std::string> a = sweep;
    a.insert(a.end(), {"-o", out});
    return a;
  };
  const std::string whole = dir / "whole", cut = dir / "cut";
  REQUIRE(run_cli(with_out(whole), dir).exit_code == 0);

  BackgroundCli run(with_out(cut), dir / "log.txt");
  REQUIRE(run.wait_for_file(cut + "/points/p0001/transient_time_series.csv.part", 60));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // p0000 and p0001 run
  run.signal(sig);
  const int rc = run.wait();
  INFO(read_text(dir / "log.txt"));
  CHECK(rc == code);
  CHECK(processes_mentioning(cut + "/points/") == 0);  // every point ended with the sweep
  const nlohmann::json s = nlohmann::json::parse(read_text(cut + "/summary.json"));
  CHECK(s["sweep"]["interrupted"].get<bool>());
  CHECK(s["sweep"]["pending"].get<int>() > 0);

  const CliResult resumed = run_cli(with_out(cut), dir);
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  CHECK(read_text(cut + "/sweep.csv") == read_text(whole + "/sweep.csv"));
}
