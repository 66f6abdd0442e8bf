// `hygear modal CASE --set analyses.modal.method=slepc` against the default method (dense) on
// the Lin & Parker case: the same frequencies, mode types and shapes in modal_frequencies.csv
// and modal_shapes.csv; PETSC_OPTIONS reach SLEPc; a run that does not converge is a numerical
// error. Builds without SLEPc check that the method is an input error instead.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;

namespace {

const std::string kCase = std::string(HYGEAR_SOURCE_DIR) + "/cases/lin-parker-1999";

#if HYGEAR_HAVE_SLEPC

// PETSC_OPTIONS for the processes started in a scope.
class PetscOptions {
 public:
  explicit PetscOptions(const std::string& options) {
    ::setenv("PETSC_OPTIONS", options.c_str(), 1);
  }
  ~PetscOptions() { ::unsetenv("PETSC_OPTIONS"); }
  PetscOptions(const PetscOptions&) = delete;
  PetscOptions& operator=(const PetscOptions&) = delete;
};

std::vector<std::vector<std::string>> table(const TempDir& dir, const std::string& name) {
  return csv_rows(read_text(dir / name));
}

#endif  // HYGEAR_HAVE_SLEPC

}  // namespace

#if HYGEAR_HAVE_SLEPC

TEST_CASE("modal with method slepc writes the default method's modes", "[cli][modal][slepc]") {
  const TempDir dense_dir, slepc_dir;
  const CliResult dense = run_cli({"modal", kCase, "-o", dense_dir / "out", "--quiet"}, dense_dir);
  const CliResult slepc = run_cli(
      {"modal", kCase, "-o", slepc_dir / "out", "--quiet", "--set", "analyses.modal.method=slepc"},
      slepc_dir);
  INFO(dense.err << slepc.err);
  REQUIRE(dense.exit_code == 0);
  REQUIRE(slepc.exit_code == 0);
  CHECK_THAT(slepc.out, Catch::Contains("modal (slepc/mumps): 17 modes"));
  const nlohmann::json summary = nlohmann::json::parse(read_text(slepc_dir / "out/summary.json"));
  CHECK(summary["modal"]["method"] == "slepc/mumps");

  // 18 DOFs: dense gives all 18 modes, slepc (like shift-invert) at most 17.
  const auto fd = table(dense_dir, "out/modal_frequencies.csv");
  const auto fs = table(slepc_dir, "out/modal_frequencies.csv");
  REQUIRE(fd.size() == 19);
  REQUIRE(fs.size() == 18);
  const std::size_t f_col = column(fd[0], "frequency_hz"), type_col = column(fd[0], "type");
  const std::size_t group_col = column(fd[0], "group");
  CHECK(fs[0] == fd[0]);
  std::vector<int> multiplicity(fd.size(), 0);  // of each mode's group (rows 1 ...)
  for (std::size_t i = 1; i < fd.size(); ++i)
    for (std::size_t k = 1; k < fd.size(); ++k)
      multiplicity[i] += fd[k][group_col] == fd[i][group_col];
  for (std::size_t i = 1; i < fs.size(); ++i) {
    INFO("mode " << i);
    CHECK(fs[i][type_col] == fd[i][type_col]);
    CHECK(fs[i][group_col] == fd[i][group_col]);
    const double a = std::stod(fs[i][f_col]), b = std::stod(fd[i][f_col]);
    if (b < 1e-3)
      CHECK(a < 1e-3);  // the rigid-body rotation of the train
    else
      CHECK(std::abs(a - b) <= 1e-9 * b);
  }

  // Shapes: a simple mode's column equals dense's, sign included (finalize's convention); a
  // pair's basis may turn within its plane, which keeps each DOF's sqrt(a_i^2 + b_i^2).
  const auto sd = table(dense_dir, "out/modal_shapes.csv");
  const auto ss = table(slepc_dir, "out/modal_shapes.csv");
  REQUIRE(sd.size() == 19);  // header + 18 DOFs
  REQUIRE(ss.size() == sd.size());
  const auto value = [](const std::vector<std::vector<std::string>>& t, std::size_t dof,
                        std::size_t mode) {
    return std::stod(t[dof + 1][column(t[0], "mode" + std::to_string(mode))]);
  };
  for (std::size_t m = 2; m <= 17; ++m) {  // mode 1 is the rigid rotation, checked below
    INFO("mode " << m);
    double peak = 0;
    for (std::size_t d = 0; d < 18; ++d) peak = std::max(peak, std::abs(value(sd, d, m)));
    if (multiplicity[m] == 1) {
      for (std::size_t d = 0; d < 18; ++d)
        CHECK(std::abs(value(ss, d, m) - value(sd, d, m)) <= 1e-6 * peak);
    } else {
      REQUIRE(multiplicity[m] == 2);
      const std::size_t other = fd[m - 1][group_col] == fd[m][group_col] ? m - 1 : m + 1;
      if (other > 17) continue;
      for (std::size_t d = 0; d < 18; ++d)
        CHECK(std::hypot(value(ss, d, m), value(ss, d, other)) ==
              Approx(std::hypot(value(sd, d, m), value(sd, d, other))).margin(1e-6 * peak));
    }
  }
  for (std::size_t d = 0; d < 18; ++d)
    CHECK(value(ss, d, 1) == Approx(value(sd, d, 1)).margin(1e-6));
}

TEST_CASE("modal with method slepc takes PETSc options and reports non-convergence",
          "[cli][modal][slepc]") {
  const TempDir dir;
  {
    const PetscOptions o("-eps_view");
    const CliResult r = run_cli(
        {"modal", kCase, "-o", dir / "view", "--quiet", "--set", "analyses.modal.method=slepc"},
        dir);
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("type: krylovschur") && Catch::Contains("type: sinvert") &&
                          Catch::Contains("generalized symmetric eigenvalue problem") &&
                          Catch::Contains("package used to perform factorization: mumps"));
  }
  {
    const PetscOptions o("-st_ksp_type cg -st_pc_type jacobi -st_ksp_rtol 1e-13");
    const CliResult r = run_cli({"modal", kCase, "-o", dir / "cg", "--quiet", "--set",
                                 "analyses.modal.method=slepc", "--set", "analyses.modal.count=5"},
                                dir);
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("modal (slepc/cg+jacobi): 5 modes"));
  }
  {
    const PetscOptions o("-eps_max_it 1 -eps_ncv 5");
    const CliResult r = run_cli({"modal", kCase, "-o", dir / "short", "--quiet", "--set",
                                 "analyses.modal.method=slepc", "--set", "analyses.modal.count=3"},
                                dir);
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err, Catch::StartsWith("numerical error: slepc/mumps: SLEPc") &&
                          Catch::Contains("converged") && Catch::Contains("of 3 eigenpairs") &&
                          Catch::Contains("DIVERGED_ITS"));
  }
}

#else

TEST_CASE("modal with method slepc is an input error without SLEPc", "[cli][modal]") {
  const TempDir dir;
  const CliResult r = run_cli(
      {"modal", kCase, "-o", dir / "out", "--quiet", "--set", "analyses.modal.method=slepc"}, dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("analyses.modal.method") && Catch::Contains("SLEPc") &&
                        Catch::Contains("HYGEAR_WITH_PETSC"));
}

#endif
