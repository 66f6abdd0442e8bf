// Requirements for the transient analysis on a single gear pair, whose mesh coordinate obeys
//   m_eq d'' + c d' + k (d - e(t)) = F0,  e = e0 sin(Omega t),  F = k (d - e) + c d'
// (damping on d' only; m_eq = I1 I2 / (I1 rb2^2 + I2 rb1^2), F0 = T1 / rb1):
//  - the steady-state dynamic load factor is 1 + (k e0/F0) r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2),
//    r = Omega / omega_n (notes/model.md, "The single-pair dynamic load factor closed form");
//  - with constant stiffness and no error it settles from rest to the static force F0;
//  - every solver backend gives the same answer.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "analyses/transient_analysis.hpp"
#include "core/log.hpp"
#include "linsolve/sparse_solver.hpp"
#include "support/case_text.hpp"
#include "support/gear_pair_case.hpp"

using namespace hygear;

namespace {

using namespace test::gear_pair;

nlohmann::json run(const std::string& yaml, TransientSettings s) {
  log::set_quiet(true);
  io::Case c = test::case_from_yaml(yaml);
  GearSystem system(std::move(c.model));
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hygear-pair-" + std::to_string(::getpid()) + "-" + s.solver);
  std::filesystem::create_directories(dir);
  nlohmann::json j = run_transient_analysis(system, s, dir.string());
  std::filesystem::remove_all(dir);
  return j;
}

double closed_form_dlf(double r, double error_ratio) {
  return 1 + error_ratio * r * r / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * kZeta * r, 2));
}

}  // namespace

TEST_CASE("single pair driven by transmission error: closed-form dynamic load factor",
          "[transient]") {
  for (double r : {0.8, 1.25}) {
    INFO("frequency ratio " << r);
    const double wn = std::sqrt(kStiffness / kMeq);
    TransientSettings s;
    s.duration = 75.0 / (kZeta * wn);               // transient decays as exp(-zeta wn t): < 1e-30
    s.skip = s.duration - 4 * 2 * M_PI / (r * wn);  // the last four mesh periods
    s.steps_per_mesh_period = 128;
    s.contact_loss = false;
    const nlohmann::json j = run(test::gear_pair_case(r, 0.2), s);
    INFO("r = " << r << ": DLF " << j["dynamic_load_factor"]["mesh"].get<double>()
                << ", closed form " << closed_form_dlf(r, 0.2));
    CHECK(j["dynamic_load_factor"]["mesh"].get<double>() ==
          Approx(closed_form_dlf(r, 0.2)).epsilon(2e-3));
  }
}

TEST_CASE("constant stiffness and no error settle from rest to the static solution",
          "[transient]") {
  const double wn = std::sqrt(kStiffness / kMeq);
  TransientSettings s;
  s.initial = "rest";
  s.duration = 60.0 / (kZeta * wn);
  s.skip = s.duration * 0.999;
  s.steps_per_mesh_period = 32;
  const nlohmann::json j = run(test::gear_pair_case(1.0, 0.0), s);
  // From rest the mesh overshoots (about 2 F0 at first), then settles to F0.
  CHECK(j["dynamic_load_factor"]["mesh"].get<double>() == Approx(1.0).epsilon(1e-6));
  CHECK(j["static_mesh_force_N"][0].get<double>() == Approx(kTorque / kRb1).epsilon(1e-9));
}

TEST_CASE("every solver backend gives the same transient", "[transient]") {
  std::vector<double> dlf;
  for (const std::string& backend : linsolve::solver_names()) {
    TransientSettings s;
    s.solver = backend;
    s.duration = 0.05;
    s.steps_per_mesh_period = 32;
    dlf.push_back(
        run(test::gear_pair_case(0.9, 0.2), s)["dynamic_load_factor"]["mesh"].get<double>());
  }
  for (double d : dlf) CHECK(d == Approx(dlf[0]).epsilon(1e-9));
  CHECK(dlf[0] > 1.1);  // the error excites the mesh
}
