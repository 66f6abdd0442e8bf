// Requirements: a result file is either complete or absent. A write that fails (here: the .part
// file is /dev/full, which fails every write with ENOSPC like a full disk) throws OutputError
// naming the file and the reason, and leaves neither the file nor its .part behind; the table
// and JSON writers, and the sweep table, go through the same path.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli/input_errors/cli_helpers.hpp"
#include "core/errors.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"
#include "output/matrix_market.hpp"
#include "output/output_folder.hpp"

using hygear::OutputError;
using namespace hygear::output;
using hygear_cli_test::TempDir;
namespace fs = std::filesystem;

namespace {
// Makes every write of `path` fail: its .part file is a link to /dev/full.
void fill_disk_for(const std::string& path) {
  fs::create_symlink("/dev/full", path + ".part");
}
}  // namespace

TEST_CASE("a complete write is renamed into place, a failed one leaves nothing",
          "[output][atomic]") {
  REQUIRE(fs::exists("/dev/full"));
  TempDir dir;
  const std::string ok = dir / "ok.txt", full = dir / "full.txt";
  write_text_atomic(ok, "hello\n");
  CHECK(hygear_cli_test::read_text(ok) == "hello\n");
  CHECK_FALSE(fs::exists(ok + ".part"));

  fill_disk_for(full);
  try {
    write_text_atomic(full, std::string(100000, 'x'));
    FAIL("no OutputError");
  } catch (const OutputError& e) {
    CHECK_THAT(e.what(), Catch::Contains(full));
    CHECK_THAT(e.what(), Catch::Contains("No space left on device"));
  }
  CHECK_FALSE(fs::exists(full));
  CHECK_FALSE(fs::exists(full + ".part"));
}

TEST_CASE("a short write fails at commit, when the buffer is flushed", "[output][atomic]") {
  TempDir dir;
  const std::string path = dir / "small.json";
  fill_disk_for(path);
  CHECK_THROWS_AS(write_json_atomic(path, nlohmann::json{{"a", 1}}), OutputError);
  CHECK_FALSE(fs::exists(path));
  CHECK_FALSE(fs::exists(path + ".part"));
}

TEST_CASE("a CSV table on a full disk fails at the row that could not be written",
          "[output][atomic]") {
  TempDir dir;
  const std::string path = dir / "table.csv";
  fill_disk_for(path);
  {
    CsvWriter csv(path, {"time_s", "force_N"});
    bool thrown = false;
    for (int i = 0; i < 100000 && !thrown; ++i) {
      try {
        csv.row({i * 1e-3, 1.0 + i});
      } catch (const OutputError& e) {
        thrown = true;
        CHECK_THAT(e.what(), Catch::Contains(path));
        CHECK(i < 10000);  // within a few buffers, not at the end of the run
      }
    }
    CHECK(thrown);
  }  // the destructor must not put the failed table in place
  CHECK_FALSE(fs::exists(path));
  CHECK_FALSE(fs::exists(path + ".part"));
}

TEST_CASE("a table left open by an exception is closed complete", "[output][atomic]") {
  TempDir dir;
  const std::string path = dir / "table.csv";
  try {
    CsvWriter csv(path, {"a"});
    csv.row({1.0});
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  CHECK(hygear_cli_test::read_text(path) == "a\n1\n");
}

TEST_CASE("Matrix Market files fail like the others", "[output][atomic]") {
  TempDir dir;
  const std::string path = dir / "v.mtx";
  fill_disk_for(path);
  CHECK_THROWS_AS(write_matrix_market(path, hygear::Vec::Ones(3), "test"), OutputError);
  CHECK_FALSE(fs::exists(path));
}

TEST_CASE("clearing a result folder removes HyGear's own files only", "[output][atomic]") {
  TempDir dir;
  const std::vector<std::string> ours = {"summary.json",
                                         "summary.json.part",
                                         "static_mesh_forces.csv",
                                         "modal_shapes.csv.part",
                                         "transient_time_series.csv",
                                         "M.mtx",
                                         "mesh_h1-h2_g.mtx",
                                         "dof_map.csv",
                                         "meshes.csv"};
  const std::vector<std::string> theirs = {"notes.txt", "my_static.csv", "static_notes.txt",
                                           "N.mtx", "sweep.csv"};
  for (const auto& n : ours) hygear_cli_test::write_text(dir / n, "x");
  for (const auto& n : theirs) hygear_cli_test::write_text(dir / n, "x");
  fs::create_directories(dir.path() / "vtk");
  hygear_cli_test::write_text(dir / "vtk/case.pvd", "x");
  hygear_cli_test::write_text(dir / "vtk/case_000001.vtp", "x");
  hygear_cli_test::write_text(dir / "vtk/readme.md", "x");
  CHECK(clear_result_files(dir.path().string()) == static_cast<int>(ours.size()) + 2);
  for (const auto& n : ours) CHECK_FALSE(fs::exists(dir / n));
  for (const auto& n : theirs) CHECK(fs::exists(dir / n));
  CHECK(fs::exists(dir / "vtk/readme.md"));
}

TEST_CASE("a series step is written in place; a failed one is removed", "[output][atomic]") {
  REQUIRE(fs::exists("/dev/full"));
  TempDir dir;
  const std::string step = dir / "s_000000.vtp";
  write_text_atomic(step, std::string(5000, 'o'));  // a longer file of an earlier run
  const std::string bytes("raw\0bytes\n", 10);
  write_series_step(step, bytes);
  CHECK(hygear_cli_test::read_text(step) == bytes);  // truncated, NULs kept
  CHECK_FALSE(fs::exists(step + ".part"));

  const std::string full = dir / "s_000001.vtp";
  fs::create_symlink("/dev/full", full);  // every write fails with ENOSPC
  try {
    write_series_step(full, std::string(200000, 'x'));
    FAIL("no OutputError");
  } catch (const OutputError& e) {
    CHECK_THAT(e.what(), Catch::Contains(full));
    CHECK_THAT(e.what(), Catch::Contains("No space left"));
  }
  CHECK_FALSE(fs::exists(fs::symlink_status(full)));
  CHECK_THROWS_WITH(write_series_step(dir / "missing/s.vtp", "x"),
                    Catch::Contains("missing/s.vtp"));
}
