// Requirements: exit 0 only for a finished, complete run (issue 8). Step counts that overflow
// are input errors; a write that fails is an output error (exit 5) that leaves no truncated file
// in place; SIGTERM and SIGHUP stop a run like Ctrl-C (complete tables, "interrupted": true,
// exit 128 + signal); a killed run leaves nothing of an earlier run that could pass for its
// own; a coarse time step and meshes out of contact are warned about and recorded.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli/input_errors/cli_helpers.hpp"
#include "support/background_cli.hpp"
#include "support/gear_pair_case.hpp"

using namespace hygear_cli_test;
using hygear::test::BackgroundCli;
using hygear::test::gear_pair_case;

namespace {

const std::string kGearbox = std::string(HYGEAR_SOURCE_DIR) + "/cases/wtg-1.5mw";

nlohmann::json summary_of(const std::string& out) {
  return nlohmann::json::parse(read_text(out + "/summary.json"));
}

// Every line of a table ends with '\n' and has as many cells as the header.
void check_complete_table(const std::string& file) {
  INFO(file);
  REQUIRE(fs::exists(file));
  CHECK_FALSE(fs::exists(file + ".part"));
  const std::string text = read_text(file);
  REQUIRE(!text.empty());
  CHECK(text.back() == '\n');
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto cells = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  const auto width = cells(line);
  while (std::getline(in, line)) CHECK(cells(line) == width);
}

bool mount_namespaces_work() {
  return std::system("unshare -m true >/dev/null 2>&1") == 0;
}

}  // namespace

TEST_CASE("time grids beyond the step limit are input errors naming the option or the key",
          "[cli][transient][integrity]") {
  TempDir dir;
  const std::string file = dir / "case.yaml";
  const std::string yaml = gear_pair_case(0.5, 0.1);
  write_text(file, yaml);
  const std::string out = dir / "out";
  struct Bad {
    std::vector<std::string> args;
    std::string key;
  };
  const std::vector<Bad> bad = {
      {{"transient", file, "--duration", "1e300"}, "--duration"},
      {{"transient", file, "--duration", "1", "--dt", "1e-300"}, "--dt"},
      {{"transient", kGearbox, "--revolutions", "1e300"}, "--revolutions"},
      {{"transient", file, "--duration", "1", "--set", "analyses.transient.dt=1e-300"},
       "analyses.transient.dt"},
  };
  for (const Bad& b : bad) {
    std::vector<std::string> args = b.args;
    args.insert(args.end(), {"-o", out, "-q"});
    const CliResult r = run_cli(args, dir);
    INFO(r.command << "\n" << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("key '" + b.key + "'"));
    CHECK_THAT(r.err, Catch::Contains("at most 5e+07 steps"));
    CHECK_FALSE(fs::exists(out + "/summary.json"));
  }
  SECTION("dt in the case file is named with its line") {
    const std::string with_dt =
        yaml + "analyses:\n  transient:\n    duration: 1\n    dt: 1.0e-300\n";
    write_text(file, with_dt);
    const CliResult r = run_cli({"transient", file, "-o", out, "-q"}, dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::StartsWith(error_prefix(file, line_of(with_dt, "dt: 1.0e-300"),
                                                     "analyses.transient.dt")));
    CHECK_FALSE(fs::exists(out + "/summary.json"));
  }
  SECTION("nan and inf are refused on the command line") {
    for (const char* opt : {"--duration", "--dt", "--revolutions"})
      for (const char* v : {"nan", "inf", "-nan", "1e400", "0"}) {
        const CliResult r =
            run_cli({"transient", file, "-o", out, "-q", "--duration", "1", opt, v}, dir);
        INFO(r.command << "\n" << r.err);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Catch::Contains(opt));
      }
  }
}

TEST_CASE("a full disk is an output error: exit 5 naming the file, nothing truncated in place",
          "[cli][transient][integrity]") {
  if (!mount_namespaces_work()) {
    WARN("skipped: no mount namespace (unshare -m) to put a small tmpfs in");
    return;
  }
  TempDir dir;
  const std::string file = dir / "case.yaml";
  write_text(file, gear_pair_case(0.5, 0.1) + "analyses: {static: {}, transient: {}}\n");
  // A complete run on the normal disk tells the size of its outputs.
  const std::string ref = dir / "ref";
  const CliResult full = run_cli({"run", file, "-o", ref, "-q", "--duration", "2"}, dir);
  REQUIRE(full.exit_code == 0);
  std::uintmax_t total = 0;
  for (const auto& e : fs::directory_iterator(ref)) total += fs::file_size(e);
  REQUIRE(total > 64 * 1024);
  // The same run on a tmpfs of a third of that size; what it left is copied out.
  const std::string after = dir / "after";
  const std::string mnt = dir / "mnt";
  fs::create_directories(mnt);
  const std::string script =
      "mount -t tmpfs -o size=" + std::to_string(total / 3) + " tmpfs " + shell_quote(mnt) +
      " && " + shell_quote(HYGEAR_CLI) + " run " + shell_quote(file) + " -q --duration 2 -o " +
      shell_quote(mnt + "/out") + " 2>" + shell_quote(dir / "err.txt") + "; rc=$?; cp -a " +
      shell_quote(mnt + "/out") + " " + shell_quote(after) + "; exit $rc";
  const int status = std::system(("unshare -m sh -c " + shell_quote(script)).c_str());
  const std::string err = read_text(dir / "err.txt");
  INFO(err);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 5);
  CHECK_THAT(err, Catch::Contains("output error: cannot write " + mnt + "/out/"));
  CHECK_THAT(err, Catch::Contains("No space left on device"));
  CHECK_FALSE(fs::exists(after + "/summary.json"));
  // Whatever is in place is complete: byte for byte the file of the complete run.
  int files = 0;
  for (const auto& e : fs::directory_iterator(after)) {
    const std::string name = e.path().filename().string();
    INFO(name);
    CHECK(name.find(".part") == std::string::npos);
    REQUIRE(fs::exists(ref + "/" + name));
    CHECK(read_text(e.path().string()) == read_text(ref + "/" + name));
    ++files;
  }
  CHECK(files >= 1);  // the static tables were written before the disk filled
}

TEST_CASE("SIGTERM and SIGHUP stop a transient like Ctrl-C: complete tables, exit 128 + signal",
          "[cli][transient][integrity]") {
  const auto [sig, code] =
      GENERATE(table<int, int>({{SIGTERM, 143}, {SIGHUP, 129}, {SIGINT, 130}}));
  TempDir dir;
  const std::string file = dir / "case.yaml";
  write_text(file, gear_pair_case(0.5, 0.1));
  const std::string out = dir / "out";
  BackgroundCli run({"transient", file, "-o", out, "-q", "--duration", "1e4"}, dir / "log.txt");
  REQUIRE(run.wait_for_file(out + "/transient_time_series.csv.part", 30));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // well inside the time loop
  run.signal(sig);
  const int rc = run.wait();
  INFO(read_text(dir / "log.txt"));
  CHECK(rc == code);
  REQUIRE(fs::exists(out + "/summary.json"));
  const nlohmann::json j = summary_of(out);
  CHECK(j["interrupted"].get<bool>());
  CHECK(j["dynamic"]["interrupted"].get<bool>());
  const long steps = j["dynamic"]["steps"].get<long>();
  CHECK(steps > 0);
  check_complete_table(out + "/transient_time_series.csv");
  // Header + the initial state + one row per finished step (output_stride 1).
  CHECK(line_count(read_text(out + "/transient_time_series.csv")) == steps + 2);
}

TEST_CASE("a killed run leaves no file of an earlier run in its folder",
          "[cli][transient][integrity]") {
  TempDir dir;
  const std::string file = dir / "case.yaml";
  write_text(file, gear_pair_case(0.5, 0.1) +
                       "analyses: {static: {}, modal: {}, transient: {vtk: {stride: 50}}}\n");
  const std::string out = dir / "out";
  REQUIRE(run_cli({"run", file, "-o", out, "-q", "--duration", "0.5"}, dir).exit_code == 0);
  REQUIRE(fs::exists(out + "/static_mesh_forces.csv"));
  REQUIRE(fs::exists(out + "/modal_frequencies.csv"));
  write_text(out + "/notes.txt", "the user's own file");
  BackgroundCli run({"transient", file, "-o", out, "-q", "--duration", "1e4"}, dir / "log.txt");
  REQUIRE(run.wait_for_file(out + "/transient_time_series.csv.part", 30));
  run.signal(SIGKILL);
  CHECK(run.wait() == 128 + SIGKILL);
  for (const char* old : {"summary.json", "static_mesh_forces.csv", "static_sun_trajectory.csv",
                          "modal_frequencies.csv", "modal_shapes.csv", "modal_strain_energy.csv",
                          "transient_time_series.csv", "transient_load_sharing.csv"}) {
    INFO(old);
    CHECK_FALSE(fs::exists(out + "/" + old));
  }
  CHECK(read_text(out + "/notes.txt") == "the user's own file");  // not ours: left alone
}

TEST_CASE("a coarse time step and separating meshes are warned about and recorded",
          "[cli][transient][integrity]") {
  TempDir dir;
  const std::string file = dir / "case.yaml";
  const std::string out = dir / "out";
  SECTION("a well-resolved run in contact has no warning") {
    write_text(file, gear_pair_case(0.5, 0.1));
    const CliResult r = run_cli({"transient", file, "-o", out, "--duration", "0.5"}, dir);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json d = summary_of(out)["dynamic"];
    CHECK(d["warnings"].empty());
    CHECK(d["out_of_contact_fraction"]["mesh"].get<double>() == 0.0);
    CHECK_THAT(r.err, !Catch::Contains("warning"));
  }
  SECTION("three steps per mesh period") {
    write_text(file, gear_pair_case(0.5, 0.1));
    const CliResult r = run_cli(
        {"transient", file, "-o", out, "--duration", "0.5", "--dt", std::to_string(0.04 / 3)}, dir);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.err, Catch::Contains("longer than a fifth of the fastest mesh period"));
    const nlohmann::json d = summary_of(out)["dynamic"];
    REQUIRE(d["warnings"].size() == 1);
    CHECK_THAT(d["warnings"][0].get<std::string>(), Catch::Contains("fifth"));
  }
  SECTION("an error larger than the static deflection separates the teeth") {
    write_text(file, gear_pair_case(1.0, 3.0));
    const CliResult r = run_cli({"transient", file, "-o", out, "--duration", "0.5"}, dir);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json d = summary_of(out)["dynamic"];
    const double share = d["out_of_contact_fraction"]["mesh"].get<double>();
    CHECK(share > 0.05);
    CHECK(share < 1.0);
    CHECK_THAT(r.err, Catch::Contains("mesh mesh was out of contact"));
    REQUIRE(d["warnings"].size() == 1);
  }
}
