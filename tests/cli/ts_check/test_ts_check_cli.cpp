// `hygear ts-check` (doc/petsc.md): HyGear's GeneralizedAlpha and PETSc's TSALPHA2 on the
// transient's own model agree to round-off on the lumped gearbox and with its FE ring, for the
// Newmark, HHT and generalized-alpha parameters and through contact loss; TSALPHA2 given another
// spectral radius, or left to its own start-up acceleration, differs and is exit 3 naming the step.
// Without PETSc the subcommand is refused, naming the build option.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;

namespace {

const std::string kTsCheckGearbox = std::string(HYGEAR_SOURCE_DIR) + "/cases/wtg-1.5mw";

CliResult ts_check(const TempDir& dir, const std::string& name,
                   const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"ts-check", kTsCheckGearbox, "-o", dir / name, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args, dir);
}

#if HYGEAR_HAVE_PETSC
// summary.json's ts_check after a passed run (REQUIREs exit 0).
nlohmann::json passed_check(const TempDir& dir, const std::string& name,
                            const std::vector<std::string>& extra) {
  const CliResult r = ts_check(dir, name, extra);
  INFO(r.command << "\n" << r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("agree within the tolerance"));
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / (name + "/summary.json")));
  REQUIRE(j.contains("ts_check"));
  return j["ts_check"];
}
#endif

}  // namespace

#if HYGEAR_HAVE_PETSC
TEST_CASE("ts-check: TSALPHA2 equals HyGear's Newmark, HHT and generalized-alpha on the gearbox",
          "[cli][ts_check][petsc]") {
  TempDir dir;
  // Measured: largest differences 1e-13 (u), 2e-12 (v), 3e-12 (a) over 78 steps of 64 us.
  for (const std::string integrator : {"newmark", "hht", "generalized-alpha"}) {
    INFO(integrator);
    const nlohmann::json j = passed_check(
        dir, integrator,
        {"--duration", "0.005", "--tolerance", "1e-10", "--set",
         "analyses.transient.integrator=" + integrator, "--set", "analyses.transient.rho_inf=0.8"});
    CHECK(j["steps"] == 78);
    CHECK(j["dt_s"].get<double>() > 0);
    CHECK(j["integrator"] == integrator);
    CHECK(j["rho_inf"] == 0.8);
    CHECK(j["initial_acceleration"] == "hygear");
    for (const char* q : {"u", "v", "a"})
      CHECK(j[std::string("max_relative_difference_") + q].get<double>() < 1e-10);
    CHECK(j["hygear_s"].get<double>() >= 0);
    CHECK(j["petsc_ts_s"].get<double>() >= 0);
    // PETSc's alpha_m, alpha_f weight step n+1: 1 minus HyGear's; gamma, beta are the same.
    const nlohmann::json &hp = j["hygear_parameters"], &pp = j["petsc_parameters"];
    CHECK(pp["alpha_m"].get<double>() == Approx(1 - hp["alpha_m"].get<double>()).margin(1e-15));
    CHECK(pp["alpha_f"].get<double>() == Approx(1 - hp["alpha_f"].get<double>()).margin(1e-15));
    CHECK(pp["gamma"].get<double>() == Approx(hp["gamma"].get<double>()).margin(1e-15));
    CHECK(pp["beta"].get<double>() == Approx(hp["beta"].get<double>()).margin(1e-15));
    const auto rows = csv_rows(read_text(dir / (integrator + "/ts_check.csv")));
    CHECK(rows.size() == 1 + 79);  // header, steps 0 to 78
  }
}

TEST_CASE("ts-check: TSALPHA2 equals HyGear's integrator with the FE ring",
          "[cli][ts_check][petsc]") {
  TempDir dir;
  // Measured (471 DOFs, 16 steps): 8e-15 (u), 2e-12 (v), 1e-12 (a).
  const nlohmann::json j =
      passed_check(dir, "ring",
                   {"--ring", "fe", "--duration", "0.001", "--tolerance", "1e-10", "--set",
                    "analyses.transient.integrator=generalized-alpha"});
  CHECK(j["dofs"].get<int>() > 400);
  for (const char* q : {"u", "v", "a"})
    CHECK(j[std::string("max_relative_difference_") + q].get<double>() < 1e-10);
}

TEST_CASE("ts-check: TSALPHA2 equals HyGear's integrator through contact loss",
          "[cli][ts_check][petsc]") {
  TempDir dir;
  // At 1 % of the rated torque the planet-3 and h3-h4 meshes separate for 30 to 50 % of the
  // steps: Newton iterates on the contact state in both integrators (HyGear 167 iterations for
  // 156 steps, SNES 234). Measured: 8e-14 (u), 3e-13 (v), 8e-13 (a).
  const nlohmann::json j = passed_check(
      dir, "contact",
      {"--duration", "0.01", "--tolerance", "1e-10", "--set", "loads.input.torque=1e4"});
  CHECK(j["contact_loss"] == true);
  CHECK(j["hygear_newton_iterations"].get<long>() > j["steps"].get<long>());
  for (const char* q : {"u", "v", "a"})
    CHECK(j[std::string("max_relative_difference_") + q].get<double>() < 1e-10);
}

TEST_CASE("ts-check: another spectral radius for TSALPHA2 is exit 3 naming the step",
          "[cli][ts_check][petsc]") {
  TempDir dir;
  for (const std::vector<std::string>& how :
       {std::vector<std::string>{"--ts-rho-inf", "0.5"},
        std::vector<std::string>{"--petsc-options", "-ts_alpha_radius 0.5"}}) {
    INFO(how[0]);
    std::vector<std::string> args = {"--duration", "0.002"};
    args.insert(args.end(), how.begin(), how.end());
    const CliResult r = ts_check(dir, "radius", args);
    INFO(r.command << "\n" << r.out << r.err);
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err,
               Catch::Contains("differ at step 1 (t = ") && Catch::Contains("> tolerance 1e-08"));
    CHECK_THAT(r.out, Catch::Contains("DIFFER"));
    CHECK(fs::exists(dir / "radius/ts_check.csv"));  // where they differ, step by step
    CHECK_FALSE(fs::exists(dir / "radius/summary.json"));
  }
}

TEST_CASE("ts-check: TSALPHA2's own start-up acceleration is not HyGear's consistent one",
          "[cli][ts_check][petsc]") {
  TempDir dir;
  // Two backward-Euler half steps and a backward difference (PETSc's TSAlpha_Restart): a0
  // differs from M a0 = -F(u0, v0, 0) by more than a0 itself here (measured 2.1).
  const CliResult r = ts_check(dir, "startup", {"--duration", "0.002", "--ts-petsc-startup"});
  INFO(r.command << "\n" << r.out << r.err);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Catch::Contains("differ at step 0 (t = 0 s): relative difference of a"));
  CHECK_THAT(r.out, Catch::Contains("TSALPHA2's own"));
}
#else
TEST_CASE("ts-check: without PETSc the subcommand is refused naming HYGEAR_WITH_PETSC",
          "[cli][ts_check]") {
  TempDir dir;
  const CliResult r = ts_check(dir, "none", {"--duration", "0.002"});
  INFO(r.command << "\n" << r.out << r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("HYGEAR_WITH_PETSC"));
  CHECK_FALSE(fs::exists(dir / "none"));
}
#endif
