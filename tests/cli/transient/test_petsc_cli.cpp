// `--solver petsc` end to end (doc/petsc.md): the transient of the bundled gearbox with its FE
// ring gives the SuiteSparse path's time series, PETSc options reach the solver, a Krylov solve
// that does not converge stops the run with exit 3 naming the step and the solver, and a single
// run started with several MPI ranks is refused instead of being computed once per rank.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;

namespace {

const std::string kRingGearbox = std::string(HYGEAR_SOURCE_DIR) + "/cases/wtg-1.5mw";

// Runs 2 ms of the FE-ring gearbox with the given solver arguments; returns the time series.
std::string ring_transient(const TempDir& dir, const std::string& name,
                           const std::vector<std::string>& solver_args, CliResult* result) {
  std::vector<std::string> args = {"transient", kRingGearbox, "--ring", "fe",      "-o",
                                   dir / name,  "--duration", "0.002",  "--quiet", "--vtk-stride",
                                   "0",         "--skip",     "0"};
  args.insert(args.end(), solver_args.begin(), solver_args.end());
  *result = run_cli(args, dir);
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

TEST_CASE("a single run launched on several MPI ranks is refused, naming sweep --mpi",
          "[cli][transient]") {
  TempDir dir;
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);  // what mpirun -np 2 sets for each rank
  CliResult r;
  ring_transient(dir, "mpi", {}, &r);
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  INFO(r.command << "\n" << r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("sweep --mpi"));
  CHECK_FALSE(fs::exists(dir / "mpi"));
}
