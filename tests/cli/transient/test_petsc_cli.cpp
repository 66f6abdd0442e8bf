// `--solver petsc` end to end (doc/petsc.md): the transient of the bundled gearbox with its FE
// ring gives the SuiteSparse path's time series, PETSc options reach the solver, a Krylov solve
// that does not converge stops the run with exit 3 naming the step and the solver; and under
// `mpirun -np 1` and `-np 2` (the solves shared among the ranks) the transient, the statics and
// the modes are the serial solvers' (issue 13, item 6).
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/input_errors/cli_helpers.hpp"
#include "support/background_cli.hpp"
#include "support/mpirun.hpp"

using namespace hygear_cli_test;

namespace {

const std::string kRingGearbox = std::string(HYGEAR_SOURCE_DIR) + "/cases/wtg-1.5mw";

// Runs 2 ms of the FE-ring gearbox with the given solver arguments (under launcher, e.g.
// mpirun, when given); returns the time series.
std::string ring_transient(const TempDir& dir, const std::string& name,
                           const std::vector<std::string>& solver_args, CliResult* result,
                           const std::string& launcher = "") {
  std::vector<std::string> args = {"transient", kRingGearbox, "--ring", "fe",      "-o",
                                   dir / name,  "--duration", "0.002",  "--quiet", "--vtk-stride",
                                   "0",         "--skip",     "0"};
  args.insert(args.end(), solver_args.begin(), solver_args.end());
  *result = run_cli_under(launcher, args, dir);
  return result->exit_code == 0 ? read_text(dir / (name + "/transient_time_series.csv")) : "";
}

// Largest difference between two time-series tables, per quantity group (forces in N, lengths
// in m, Kv ratios), relative to the group's largest value: a column that is a small difference
// of large forces (an axial bearing force here) differs by the solvers' round-off of the
// forces, as between CHOLMOD and UMFPACK (6e-9 of that column, 1e-14 of the largest force).
double largest_relative_difference(const std::string& a, const std::string& b) {
  const auto ra = csv_rows(a), rb = csv_rows(b);
  REQUIRE(ra.size() == rb.size());
  REQUIRE(ra.size() > 2);
  REQUIRE(ra[0] == rb[0]);
  const auto group = [](const std::string& column) {
    return column.rfind("Kv_", 0) == 0 ? std::string("Kv") : column.substr(column.rfind('_'));
  };
  std::map<std::string, double> scale, diff;
  for (std::size_t c = 1; c < ra[0].size(); ++c)  // column 0 is the time
    for (std::size_t r = 1; r < ra.size(); ++r) {
      const double x = std::stod(ra[r][c]), y = std::stod(rb[r][c]);
      scale[group(ra[0][c])] = std::max(scale[group(ra[0][c])], std::abs(x));
      diff[group(ra[0][c])] = std::max(diff[group(ra[0][c])], std::abs(x - y));
    }
  double worst = 0;
  for (const auto& [g, d] : diff)
    if (scale[g] > 0) worst = std::max(worst, d / scale[g]);
  return worst;
}

// Largest relative difference of the run's full-precision results in summary.json: the static
// mesh forces, the dynamic load factors, the ring's largest deflection and fibre stress.
double summary_difference(const std::string& a, const std::string& b) {
  const nlohmann::json ja = nlohmann::json::parse(read_text(a))["dynamic"];
  const nlohmann::json jb = nlohmann::json::parse(read_text(b))["dynamic"];
  double worst = 0;
  const auto compare = [&worst](double x, double y) {
    worst = std::max(worst, std::abs(x - y) / std::max(std::abs(y), 1e-300));
  };
  for (std::size_t m = 0; m < jb["static_mesh_force_N"].size(); ++m)
    compare(ja["static_mesh_force_N"][m], jb["static_mesh_force_N"][m]);
  for (const auto& [mesh, v] : jb["dynamic_load_factor"].items())
    compare(ja["dynamic_load_factor"][mesh], v);
  for (const char* k : {"max_radial_deflection_m", "max_fibre_stress_Pa"})
    compare(ja["rings"][0][k], jb["rings"][0][k]);
  return worst;
}

// Runs `hygear <command>` on the FE-ring gearbox with the given extra arguments; the parsed
// summary.json (null when the run failed).
nlohmann::json ring_run(const TempDir& dir, const std::string& command, const std::string& name,
                        const std::vector<std::string>& more, CliResult* result,
                        const std::string& launcher = "") {
  std::vector<std::string> args = {command, kRingGearbox, "--ring", "fe", "-o", dir / name, "-q"};
  args.insert(args.end(), more.begin(), more.end());
  *result = run_cli_under(launcher, args, dir);
  if (result->exit_code != 0) return nullptr;
  return nlohmann::json::parse(read_text(dir / (name + "/summary.json")));
}

// Largest difference of the static mesh forces, relative to the largest of them.
double static_force_difference(const nlohmann::json& a, const nlohmann::json& b) {
  double scale = 0, worst = 0;
  for (const auto& [mesh, v] : b["static"]["meshes"].items()) {
    const double x = a["static"]["meshes"][mesh]["force_N"], y = v["force_N"];
    scale = std::max(scale, std::abs(y));
    worst = std::max(worst, std::abs(x - y));
  }
  REQUIRE(scale > 0);
  return worst / scale;
}

// Largest difference of the natural frequencies: relative to each elastic one (1 Hz or more);
// a rigid-body mode's frequency is round-off around 0 (sqrt of ~1e-9 s^-2), so its eigenvalue
// (2 pi f)^2 is compared against the largest.
double frequency_difference(const nlohmann::json& a, const nlohmann::json& b) {
  const auto& fa = a["modal"]["frequencies_hz"];
  const auto& fb = b["modal"]["frequencies_hz"];
  REQUIRE(fa.size() == fb.size());
  REQUIRE(fb.size() >= 10);
  const double f_max = fb.back();
  double worst = 0;
  for (std::size_t i = 0; i < fb.size(); ++i) {
    const double x = fa[i], y = fb[i];
    worst =
        std::max(worst, y >= 1 ? std::abs(x - y) / y : std::abs(x * x - y * y) / (f_max * f_max));
  }
  return worst;
}

}  // namespace

#if HYGEAR_HAVE_PETSC
TEST_CASE("petsc: the FE-ring transient equals UMFPACK's, with MUMPS and with CG + GAMG",
          "[cli][transient][petsc]") {
  TempDir dir;
  CliResult r;
  const std::string ref = ring_transient(dir, "umfpack", {"--solver", "umfpack"}, &r);
  INFO(r.command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  const std::string mumps = ring_transient(dir, "mumps", {"--solver", "petsc"}, &r);
  INFO(r.command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  // The series is printed to 10 digits: its comparison is limited to that.
  CHECK(largest_relative_difference(ref, mumps) < 1e-9);
  CHECK(summary_difference(dir / "mumps/summary.json", dir / "umfpack/summary.json") < 1e-10);
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "mumps/summary.json"));
  CHECK(j["dynamic"]["solver"].get<std::string>().find("petsc") != std::string::npos);
  const std::string amg = ring_transient(
      dir, "amg",
      {"--solver", "petsc", "--petsc-options", "-ksp_type cg -pc_type gamg -ksp_rtol 1e-13"}, &r);
  INFO(r.command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(largest_relative_difference(ref, amg) < 1e-9);
  CHECK(summary_difference(dir / "amg/summary.json", dir / "umfpack/summary.json") < 1e-10);
}

TEST_CASE("petsc: a Krylov solve that stops short is exit 3 naming the step and the solver",
          "[cli][transient][petsc]") {
  TempDir dir;
  CliResult r;
  ring_transient(
      dir, "few",
      {"--solver", "petsc", "--petsc-options", "-ksp_type cg -pc_type none -ksp_max_it 3"}, &r);
  INFO(r.command << "\n" << r.err);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Catch::Contains("step") && Catch::Contains("petsc") &&
                        Catch::Contains("DIVERGED_ITS"));
  CHECK_FALSE(fs::exists(dir / "few/summary.json"));
}
#else
TEST_CASE("without PETSc, --solver petsc and --petsc-options are refused", "[cli][transient]") {
  TempDir dir;
  CliResult r;
  ring_transient(dir, "no", {"--solver", "petsc"}, &r);
  CHECK(r.exit_code == 2);
  ring_transient(dir, "no", {"--petsc-options", "-ksp_type cg"}, &r);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("HYGEAR_WITH_PETSC"));
}
#endif

#if HYGEAR_HAVE_PETSC
TEST_CASE(
    "petsc on 1 and 2 MPI ranks: the FE-ring transient, statics and modes are the serial "
    "solvers' to 1e-10",
    "[cli][transient][petsc][mpi]") {
  REQUIRE(hygear::test::mpi_missing().empty());
  TempDir dir;
  CliResult r;
  const std::string ref = ring_transient(dir, "umfpack", {"--solver", "umfpack"}, &r);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json static_ref =
      ring_run(dir, "static", "static-umfpack", {"--set", "analyses.static.solver=umfpack"}, &r);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> shift_invert = {"--set", "analyses.modal.method=shift-invert"};
  auto modal_args = [&](const std::string& solver) {
    std::vector<std::string> a = shift_invert;
    a.insert(a.end(), {"--set", "analyses.modal.solver=" + solver});
    return a;
  };
  const nlohmann::json modal_ref =
      ring_run(dir, "modal", "modal-cholmod", modal_args("cholmod"), &r);
  REQUIRE(r.exit_code == 0);
  for (int ranks : {1, 2}) {
    const std::string launcher = hygear::test::mpirun(ranks), tag = std::to_string(ranks);
    INFO(ranks << " ranks");
    const std::string mumps =
        ring_transient(dir, "mumps" + tag, {"--solver", "petsc"}, &r, launcher);
    INFO(r.command << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(largest_relative_difference(ref, mumps) < 1e-9);  // the series has 10 digits
    CHECK(summary_difference(dir / ("mumps" + tag + "/summary.json"),
                             dir / "umfpack/summary.json") < 1e-10);
    CHECK_THAT(r.err, !Catch::Contains("no linear solve used PETSc"));
    const nlohmann::json st = ring_run(dir, "static", "static" + tag,
                                       {"--set", "analyses.static.solver=petsc"}, &r, launcher);
    INFO(r.command << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(static_force_difference(st, static_ref) < 1e-10);
    const nlohmann::json md =
        ring_run(dir, "modal", "modal" + tag, modal_args("petsc"), &r, launcher);
    INFO(r.command << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(frequency_difference(md, modal_ref) < 1e-10);
  }
  // CG + GAMG on the distributed matrix, the rigid-body modes spread with its rows
  const std::string amg = ring_transient(
      dir, "amg2",
      {"--solver", "petsc", "--petsc-options", "-ksp_type cg -pc_type gamg -ksp_rtol 1e-13"}, &r,
      hygear::test::mpirun(2));
  INFO(r.command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(largest_relative_difference(ref, amg) < 1e-9);
  CHECK(summary_difference(dir / "amg2/summary.json", dir / "umfpack/summary.json") < 1e-10);
}

TEST_CASE("petsc on 2 MPI ranks: a Krylov solve that stops short is exit 3 naming the step",
          "[cli][transient][petsc][mpi]") {
  REQUIRE(hygear::test::mpi_missing().empty());
  TempDir dir;
  CliResult r;
  ring_transient(
      dir, "few",
      {"--solver", "petsc", "--petsc-options", "-ksp_type cg -pc_type none -ksp_max_it 3"}, &r,
      hygear::test::mpirun(2));
  INFO(r.command << "\n" << r.err);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Catch::Contains("before step 1") && Catch::Contains("petsc") &&
                        Catch::Contains("DIVERGED_ITS"));
  CHECK_FALSE(fs::exists(dir / "few/summary.json"));
}

TEST_CASE("SIGTERM to a run whose solves are shared stops it like Ctrl-C on every rank",
          "[cli][transient][petsc][mpi][integrity]") {
  REQUIRE(hygear::test::mpi_missing().empty());
  const int target = GENERATE(0, 1);  // 0: mpirun (which signals every rank), 1: rank 0 alone
  TempDir dir;
  const std::string out = dir / "out";
  hygear::test::BackgroundCli run({"transient", kRingGearbox, "--ring", "fe", "-o", out, "-q",
                                   "--duration", "100", "--vtk-stride", "0", "--solver", "petsc"},
                                  dir / "log.txt", hygear::test::mpirun_words(2));
  const std::string part = out + "/transient_time_series.csv.part";
  REQUIRE(run.wait_for_file(part, 60));
  // well inside the time loop: a few rows written (on a loaded machine that takes a while)
  for (int i = 0; i < 6000 && line_count(read_text(part)) < 4; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  REQUIRE(line_count(read_text(part)) >= 4);
  if (target == 0) {
    run.signal(SIGTERM);
  } else {  // as a scheduler might: the process of rank 0, which writes the outputs
    int rank0 = -1;
    hygear::test::processes_with(out + " ", 0, &rank0);
    REQUIRE(rank0 > 0);
    ::kill(rank0, SIGTERM);
  }
  const int rc = run.wait();
  INFO("exit " << rc << "; " << read_text(dir / "log.txt"));
  CHECK(rc != 0);
  REQUIRE(fs::exists(out + "/summary.json"));  // rank 0 finished its outputs
  const nlohmann::json j = nlohmann::json::parse(read_text(out + "/summary.json"));
  CHECK(j["interrupted"].get<bool>());
  const long steps = j["dynamic"]["steps"].get<long>();
  CHECK(steps > 0);
  // every row complete: the header's columns, the last line ended
  const std::string table = read_text(out + "/transient_time_series.csv");
  REQUIRE(table.size() > 1);
  CHECK(table.back() == '\n');
  const auto rows = csv_rows(table);
  REQUIRE(rows.size() >= 3);  // header, the initial state, written steps
  for (const auto& row : rows) CHECK(row.size() == rows[0].size());
}

TEST_CASE("2 MPI ranks without the petsc solver: rank 0 runs alone, says so, and writes once",
          "[cli][transient][mpi]") {
  REQUIRE(hygear::test::mpi_missing().empty());
  TempDir dir;
  CliResult r;
  const std::string ref = ring_transient(dir, "serial", {"--solver", "umfpack"}, &r);
  REQUIRE(r.exit_code == 0);
  const std::string two =
      ring_transient(dir, "two", {"--solver", "umfpack"}, &r, hygear::test::mpirun(2));
  INFO(r.command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("no linear solve used PETSc"));
  CHECK(two == ref);        // the same solver on rank 0: bit for bit
  std::size_t results = 0;  // the closing line, printed by rank 0 alone
  for (std::size_t at = r.out.find("results in"); at != std::string::npos;
       at = r.out.find("results in", at + 1))
    ++results;
  CHECK(results == 1);
}
#else
TEST_CASE("without PETSc, a run launched on several MPI ranks is refused", "[cli][transient]") {
  TempDir dir;
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);  // what mpirun -np 2 sets for each rank
  CliResult r;
  ring_transient(dir, "mpi", {}, &r);
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  INFO(r.command << "\n" << r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("HYGEAR_WITH_PETSC"));
  CHECK_FALSE(fs::exists(dir / "mpi"));
}
#endif
