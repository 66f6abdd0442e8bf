// Requirements for `hygear transient` end to end: summary.json carries the "dynamic" contract
// keys, the VTK collection lists every written step, and a numerical failure exits with code 3,
// names the time, the step and the component, and leaves the outputs written so far valid.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;

namespace {

// Two spur gears (torsional), 20/40 teeth, pinion driven at 300 rpm.
std::string pair_case(const std::string& input_extra) {
  return "name: pair\nmodel: {dof_set: torsional}\nbodies:\n"
         "  - {name: pinion, mass: 10, inertia: 4.5}\n"
         "  - {name: wheel, mass: 20, inertia: 18}\n"
         "meshes:\n  - {name: mesh, gears: [pinion, wheel], teeth: [20, 40],"
         " normal_module: 0.005, face_width: 0.05, stiffness: 1.0e8, damping_ratio: 0.05,"
         " error_amplitude: 1.0e-5}\n"
         "loads:\n  input: {body: pinion, torque: 1000, speed_rpm: 300" +
         input_extra + "}\n  output: {body: wheel}\n";
}

}  // namespace

TEST_CASE("transient writes the dynamic summary and a VTK series with every written step",
          "[cli][transient]") {
  TempDir dir;
  const std::string file = dir / "case.yaml";
  write_text(file, pair_case(""));
  const std::string out = dir / "out";
  const CliResult r = run_cli({"transient", file, "-o", out, "--duration", "0.02", "--quiet",
                               "--set", "analyses.transient.vtk.stride=10"},
                              dir);
  INFO(r.command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(read_text(out + "/summary.json"));
  const auto& d = j["dynamic"];
  for (const char* k : {"dynamic_load_factor", "steps", "dt_s", "solver", "load_sharing"})
    CHECK(d.contains(k));
  const long steps = d["steps"].get<long>();
  CHECK(steps == 64);  // 0.02 s of a 100 Hz mesh at 32 steps per period
  CHECK(d["dynamic_load_factor"]["mesh"].get<double>() > 1.0);
  const std::string pvd = read_text(out + "/vtk/pair.pvd");
  std::size_t entries = 0;
  for (std::size_t p = pvd.find("<DataSet"); p != std::string::npos;
       p = pvd.find("<DataSet", p + 1))
    ++entries;
  CHECK(entries == static_cast<std::size_t>(steps / 10 + 1));
  CHECK(fs::exists(out + "/vtk/pair_000000.vtp"));
}

TEST_CASE("a numerical failure exits with code 3 naming time, step and component",
          "[cli][transient]") {
  TempDir dir;
  // The rotor torque jumps to 1e308 N m at t = 5 ms: the state overflows.
  write_text(dir / "torque.csv", "time_s,torque_Nm\n0,1000\n0.004,1000\n0.005,1e308\n1,1e308\n");
  const std::string file = dir / "case.yaml";
  write_text(file, pair_case(", csv: torque.csv"));
  const std::string out = dir / "out";
  const CliResult r = run_cli({"transient", file, "-o", out, "--duration", "0.02", "--quiet"}, dir);
  INFO(r.command << "\n" << r.err);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Catch::Contains("t ="));
  CHECK_THAT(r.err, Catch::Contains("step"));
  CHECK_THAT(r.err, Catch::Contains("pinion") || Catch::Contains("wheel"));
  CHECK_FALSE(fs::exists(out + "/summary.json"));  // the run did not finish
  // The time series up to the failure is complete and readable.
  const std::string series = read_text(out + "/transient_time_series.csv");
  CHECK(line_count(series) > 10);
  CHECK_FALSE(fs::exists(out + "/transient_time_series.csv.part"));
}

TEST_CASE("bearing forces balance the mesh force of a supported pair", "[cli][transient]") {
  TempDir dir;
  const std::string file = dir / "case.yaml";
  std::string yaml = pair_case("");
  yaml = replace_once(yaml, "dof_set: torsional", "dof_set: planar");
  yaml +=
      "bearings:\n  - {name: bp, body: pinion, radial: 1.0e9}\n"
      "  - {name: bw, body: wheel, radial: 1.0e9}\n";
  write_text(file, yaml);
  const std::string out = dir / "out";
  const CliResult r =
      run_cli({"transient", file, "-o", out, "--duration", "0.005", "--quiet"}, dir);
  INFO(r.command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  // First data row (t = 0, static equilibrium): each bearing carries the mesh force.
  std::istringstream csv(read_text(out + "/transient_time_series.csv"));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  auto column = [&](const std::string& name) {
    std::istringstream h(header), v(row);
    std::string hn, vn;
    while (std::getline(h, hn, ',') && std::getline(v, vn, ','))
      if (hn == name) return std::stod(vn);
    FAIL("no column " << name);
    return 0.0;
  };
  const double f = column("F_mesh_N");
  CHECK(f == Approx(1000 / (0.05 * std::cos(20 * M_PI / 180))).epsilon(1e-6));
  CHECK(column("Fr_bp_N") == Approx(f).epsilon(1e-6));
  CHECK(column("Fr_bw_N") == Approx(f).epsilon(1e-6));
}

TEST_CASE("a start-up time as long as the run is an input error naming analyses.transient.skip",
          "[cli][transient]") {
  TempDir dir;
  const std::string file = dir / "case.yaml";
  write_text(file, pair_case(""));
  const CliResult r = run_cli({"transient", file, "-o", dir / "out", "--duration", "0.02",
                               "--quiet", "--set", "analyses.transient.skip=0.02"},
                              dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("key 'analyses.transient.skip'"));
  CHECK_FALSE(fs::exists(dir / "out/summary.json"));
}

TEST_CASE("an overflowing mesh force stops the run even while the state is still finite",
          "[cli][transient]") {
  TempDir dir;
  // 1e308 N m from t = 5 ms: the displacements stay below DBL_MAX for a few steps, the mesh
  // force k (g.q - e) does not.
  write_text(dir / "torque.csv", "time_s,torque_Nm\n0,1000\n0.004,1000\n0.005,1e308\n1,1e308\n");
  const std::string file = dir / "case.yaml";
  write_text(file, pair_case(", csv: torque.csv"));
  const CliResult r =
      run_cli({"transient", file, "-o", dir / "out", "--duration", "0.01", "--quiet"}, dir);
  INFO(r.err);
  CHECK(r.exit_code == 3);
  // Caught where it first appears: the mesh force of an accepted step, or the residual of the
  // step that would overflow; either way the message names the step and the component.
  CHECK_THAT(r.err, Catch::Contains("force of mesh mesh is not finite") ||
                        Catch::Contains("residual is not finite"));
  CHECK_THAT(r.err, Catch::Contains("step") && Catch::Contains("pinion"));
  CHECK_FALSE(fs::exists(dir / "out/summary.json"));
}
