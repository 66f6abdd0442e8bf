// Requirement: every bundled case runs end to end through the CLI, and summary.json carries the
// keys that users and scripts rely on (issue contract), with physically sensible values.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/ring_theory.hpp"

namespace fs = std::filesystem;

namespace {

// The gearbox cases ask for a 1 s transient; 0.05 s exercises the same path in the test time.
nlohmann::json run_case(const std::string& name, const std::string& extra = "") {
  const fs::path out =
      fs::temp_directory_path() / ("hygear-bundled-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string(HYGEAR_CLI) + " run " + HYGEAR_SOURCE_DIR + "/cases/" + name +
                          " -o " + out.string() + " --quiet " + extra + " > " + out.string() +
                          ".log 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out / "summary.json");
  REQUIRE(in.good());
  nlohmann::json j = nlohmann::json::parse(in);
  for (const char* table : {"modal_frequencies.csv", "modal_shapes.csv", "modal_strain_energy.csv"})
    CHECK(fs::exists(out / table));
  for (const auto& entry : fs::directory_iterator(out))
    CHECK(entry.path().extension() != ".part");  // nothing half-written
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
  return j;
}

void check_gearbox(const nlohmann::json& j, double input_torque) {
  CHECK(j["model"]["dofs"] == 36);
  CHECK(j["model"]["dof_set"] == "helical");
  CHECK(j["model"]["bodies"].size() == 10);  // incl. the fixed ring
  const auto& ls = j["static"]["load_sharing"];
  for (const char* k : {"sun_planet", "ring_planet", "system"}) {
    CHECK(ls[k].get<double>() >= 1.0);
    CHECK(ls[k].get<double>() < 1.5);
  }
  CHECK(ls["system"] == std::max(ls["sun_planet"].get<double>(), ls["ring_planet"].get<double>()));
  CHECK(j["static"]["planet_forces_N"]["sun_planet"].size() == 3);
  CHECK(j["static"]["planet_forces_N"]["ring_planet"].size() == 3);
  const double ratio = j["static"]["speed_ratio_output_per_input"];
  CHECK(std::abs(ratio) == Approx(81.49).epsilon(1e-3));  // (1 + 99/21) 82/23 88/22
  CHECK(j["static"]["output_torque_Nm"].get<double>() ==
        Approx(-input_torque / ratio).epsilon(1e-6));
  const auto& d = j["dynamic"];  // the case's transient: time-varying stiffness, errors
  CHECK(d["duration_s"].get<double>() == Approx(0.05));
  for (const char* mesh : {"sun-planet1", "ring-planet1", "h1-h2", "h3-h4"}) {
    INFO(mesh);
    CHECK(d["dynamic_load_factor"][mesh].get<double>() > 1.0);
    CHECK(d["dynamic_load_factor"][mesh].get<double>() < 3.0);
  }
  const auto& f = j["modal"]["frequencies_hz"];
  CHECK(f.size() == 36);
  CHECK(f[0].get<double>() < 1e-3);  // the free rotation of the drive train
  CHECK(f[1].get<double>() > 1.0);
  for (const auto& m : j["modal"]["modes"]) {
    CHECK(m.contains("frequency_hz"));
    CHECK(m.contains("type"));
    CHECK(m["multiplicity"].get<int>() >= 1);
  }
}

}  // namespace

TEST_CASE("the default case wtg-1.5mw runs and reports the contract keys", "[cases]") {
  const nlohmann::json j =
      run_case("wtg-1.5mw", "--duration 0.05 --set analyses.transient.skip=0.01");
  CHECK(j["case"] == "wtg-1.5mw");
  check_gearbox(j, 880e3);
  CHECK(j["static"]["revolution"]["steps"] == 72);
}

TEST_CASE("the GRC 750 kW case runs unchanged through the same path", "[cases]") {
  const nlohmann::json j =
      run_case("grc-750kw", "--duration 0.05 --set analyses.transient.skip=0.01");
  CHECK(j["case"] == "grc-750kw");
  check_gearbox(j, j["static"]["input_torque_Nm"].get<double>());
}

TEST_CASE("the drivetrain case runs with FE shafts, housing and gravity", "[cases][shafts]") {
  const nlohmann::json j =
      run_case("wtg-1.5mw-drivetrain", "--duration 0.05 --set analyses.transient.skip=0.01");
  CHECK(j["model"]["dof_set"] == "full");
  CHECK(j["model"]["dofs"] == 341);
  CHECK(j["model"]["fe_shafts"].size() == 4);
  const double ratio = j["static"]["speed_ratio_output_per_input"];
  CHECK(std::abs(ratio) == Approx(81.49).epsilon(1e-3));
  // The weight exerts no torque about the axes: the torque balance is the lumped model's.
  CHECK(j["static"]["output_torque_Nm"].get<double>() == Approx(-880e3 / ratio).epsilon(1e-6));
  CHECK(j["static"]["gravity_m_per_s2"][1] == -9.81);
  // The main bearings carry the rotor's weight (24.5 t) and more (its overhang).
  const double main_a = j["static"]["bearings"]["main-a"]["radial_N"];
  const double main_b = j["static"]["bearings"]["main-b"]["radial_N"];
  CHECK(main_a > 24530 * 9.81);
  CHECK(main_b < main_a);
  for (const char* mesh : {"sun-planet1", "h1-h2", "h3-h4"}) {
    INFO(mesh);
    CHECK(j["dynamic"]["dynamic_load_factor"][mesh].get<double>() > 1.0);
    CHECK(j["dynamic"]["dynamic_load_factor"][mesh].get<double>() < 3.0);
  }
  CHECK(j["modal"]["frequencies_hz"].size() == 341);
}

TEST_CASE("the Lin & Parker case reports its published modes in summary.json", "[cases]") {
  const nlohmann::json j = run_case("lin-parker-1999");
  CHECK(j["model"]["dofs"] == 18);
  const auto& modes = j["modal"]["modes"];
  REQUIRE(modes.size() == 12);
  CHECK(modes[1]["type"] == "translational");
  CHECK(modes[1]["multiplicity"] == 2);
  CHECK(modes[1]["frequency_hz"].get<double>() == Approx(743.2).epsilon(5e-4));
  CHECK(modes[11]["type"] == "rotational");
  CHECK(modes[11]["frequency_hz"].get<double>() == Approx(11775.3).epsilon(5e-4));
}

TEST_CASE("the NAFEMS ring case gives the analytic Timoshenko ring's pairs through the CLI",
          "[cases][ring]") {
  const nlohmann::json j = run_case("nafems-ring");
  CHECK(j["model"]["ring_model"] == "fe");
  CHECK(j["model"]["dofs"] == 3 * 144);
  const auto& modes = j["modal"]["modes"];
  const hygear::RingMesh analytic = hygear::test::nafems_ring(144);
  int n = 2;
  for (const auto& g : modes) {
    if (g["type"] != "ring") continue;
    INFO("pair n = " << n);
    CHECK(g["multiplicity"] == 2);
    CHECK(g["ring_strain_energy_share"].get<double>() == Approx(1.0).epsilon(1e-9));
    // 144 straight elements: within 0.05 % of the continuous ring up to n = 5 (second order in
    // n / N, theory §14).
    CHECK(g["frequency_hz"].get<double>() ==
          Approx(hygear::test::ring_flexural_hz(analytic, n)).epsilon(5e-4));
    if (++n > 5) break;
  }
  CHECK(n == 6);
}

TEST_CASE("the wtg-1.5mw case runs with its FE ring and reports the rim", "[cases][ring]") {
  const nlohmann::json j =
      run_case("wtg-1.5mw", "--ring fe --duration 0.05 --set analyses.transient.skip=0.01");
  CHECK(j["model"]["ring_model"] == "fe");
  CHECK(j["model"]["dofs"] == 36 + 3 * 145);  // the first element count prime to 99 teeth
  CHECK(j["model"]["flexible_rings"][0]["elements"] == 145);
  const auto& st = j["static"]["rings"][0];
  CHECK(st["max_fibre_stress_Pa"].get<double>() > 1e6);
  CHECK(st["max_fibre_stress_Pa"].get<double>() < 1e9);
  CHECK(st["max_radial_deflection_m"].get<double>() > 0);
  const auto& dy = j["dynamic"]["rings"][0];
  CHECK(dy["max_fibre_stress_Pa"].get<double>() > 0.5 * st["max_fibre_stress_Pa"].get<double>());
  CHECK(j["dynamic"]["strategy_used"] == "low-rank");
  // Sharing stays close to the rigid ring's (stiff bolts, doc/results.md): within 2 %.
  CHECK(j["static"]["load_sharing"]["system"].get<double>() == Approx(1.0425).epsilon(0.02));
  for (const auto& g : j["modal"]["modes"]) CHECK(g.contains("ring_strain_energy_share"));
  CHECK(j["modal"]["modes"].size() > 100);
}
