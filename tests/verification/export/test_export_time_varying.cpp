// Requirement: `hygear export` writes the transient's time-varying equations of motion (contact
// loss off) so exactly that an outside code rebuilds them: the residual
//   r = M a + C(t) v + K(t) u - f(t)
// rebuilt from the exported files alone (time_varying_system.json + Matrix Market) equals
// GearOperator::residual to 1e-10 relative at random (t, u, v, a); the mesh couplings are exactly
// g0 + gc cos(phi) + gs sin(phi) in the carrier angle; the exported u0 is the static equilibrium
// the exported data describe. Format: doc/export-format.md.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "analyses/export_matrices.hpp"
#include "analyses/gear_operator.hpp"
#include "io/case_reader.hpp"
#include "support/case_text.hpp"
#include "support/matrix_market_reader.hpp"

using namespace hygear;
using hygear::test::read_mtx;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The exported system, read back from the folder only.
struct Exported {
  json j;
  Mat M, K0, C0, G[3], H[3];
  Vec drag;
  std::vector<std::vector<Mat>> K_rot, C_rot;  // per stage: 0, cos1, sin1, cos2, sin2

  explicit Exported(const fs::path& dir) {
    std::ifstream f(dir / "time_varying_system.json");
    REQUIRE(f.good());
    f >> j;
    M = read_mtx(dir / j["M"].get<std::string>());
    K0 = read_mtx(dir / j["K0"].get<std::string>());
    C0 = read_mtx(dir / j["C0"].get<std::string>());
    drag = read_mtx(dir / j["drag"].get<std::string>()).col(0);
    const char* part[] = {"0", "cos1", "sin1"};
    for (int p = 0; p < 3; ++p) {
      G[p] = read_mtx(dir / j["G"][part[p]].get<std::string>());
      H[p] = read_mtx(dir / j["H"][part[p]].get<std::string>());
    }
    for (const json& s : j["stages"]) {
      std::vector<Mat> k, c;
      for (const char* p : {"0", "cos1", "sin1", "cos2", "sin2"}) {
        k.push_back(read_mtx(dir / s["K_rot"][p].get<std::string>()));
        c.push_back(read_mtx(dir / s["C_rot"][p].get<std::string>()));
      }
      K_rot.push_back(k), C_rot.push_back(c);
    }
  }

  double carrier_angle(int stage, double t) const {
    return stage < 0 ? 0.0 : j["stages"][stage]["carrier_speed_rad_per_s"].get<double>() * t;
  }
  Vec g(int m, double t) const {
    const double phi = carrier_angle(j["meshes"][m]["stage"], t);
    return G[0].col(m) + G[1].col(m) * std::cos(phi) + G[2].col(m) * std::sin(phi);
  }
  Vec h(int m, double t) const {
    const double phi = carrier_angle(j["meshes"][m]["stage"], t);
    return H[0].col(m) + H[1].col(m) * std::cos(phi) + H[2].col(m) * std::sin(phi);
  }
  static double stiffness(const json& k, double theta) {
    REQUIRE(k["kind"] == "fourier");
    double v = k["mean_N_per_m"];
    for (std::size_t i = 0; i < k["cos_N_per_m"].size(); ++i)
      v += k["cos_N_per_m"][i].get<double>() * std::cos((i + 1.0) * theta);
    for (std::size_t i = 0; i < k["sin_N_per_m"].size(); ++i)
      v += k["sin_N_per_m"][i].get<double>() * std::sin((i + 1.0) * theta);
    return v;
  }
  double input_torque(double t) const {
    const json& T = j["input"]["torque"];
    double v = T["mean_Nm"];
    if (T["kind"] == "sinusoidal")
      v += T["amplitude_Nm"].get<double>() *
           std::sin(2 * M_PI * T["frequency_hz"].get<double>() * t + T["phase_rad"].get<double>());
    else
      REQUIRE(T["kind"] == "constant");
    return v;
  }

  // r = M a + C(t) v + K(t) u - f(t), every term from the files (doc/export-format.md).
  Vec residual(double t, const Vec& u, const Vec& v, const Vec& a) const {
    Mat K = K0, C = C0;
    for (std::size_t s = 0; s < K_rot.size(); ++s) {
      const double phi = carrier_angle(static_cast<int>(s), t);
      const double w[] = {1, std::cos(phi), std::sin(phi), std::cos(2 * phi), std::sin(2 * phi)};
      for (int p = 0; p < 5; ++p) K += w[p] * K_rot[s][p], C += w[p] * C_rot[s][p];
    }
    Vec f = drag;
    f(j["input"]["dof"].get<int>()) += input_torque(t);
    f(j["output"]["dof"].get<int>()) += j["output"]["torque_Nm"].get<double>();
    for (std::size_t m = 0; m < j["meshes"].size(); ++m) {
      const json& jm = j["meshes"][m];
      const int mi = static_cast<int>(m);
      const Vec gm = g(mi, t), hm = h(mi, t);
      const double phi = carrier_angle(jm["stage"], t);
      const double theta = jm["mesh_frequency_rad_per_s"].get<double>() * t -
                           2 * M_PI * jm["phase_periods"].get<double>();
      const double k = stiffness(jm["stiffness"], theta);
      const json& te = jm["transmission_error_m"];
      const json& pe = jm["position_error_m"];
      const double e =
          te["mean"].get<double>() +
          te["amplitude"].get<double>() * std::sin(theta + te["phase_rad"].get<double>()) +
          pe["0"].get<double>() + pe["cos1"].get<double>() * std::cos(phi) +
          pe["sin1"].get<double>() * std::sin(phi);
      K += k * (gm * gm.transpose() + jm["twist_weight_m2"].get<double>() * hm * hm.transpose());
      C += jm["damping_Ns_per_m"].get<double>() * k /
           jm["stiffness"]["mean_N_per_m"].get<double>() * gm * gm.transpose();
      f += k * e * gm;
    }
    C += j["rayleigh_beta_s"].get<double>() * K;
    return M * a + C * v + K * u - f;
  }
};

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag)
      : path(fs::temp_directory_path() /
             ("hygear-export-tv-" + tag + "-" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

// Exports the case, then compares the rebuilt residual with GearOperator's at random states.
void check_case(const std::vector<std::string>& overrides, const std::string& tag) {
  TempDir dir(tag);
  io::Case c = io::read_case(test::source_path("cases/wtg-1.5mw"), overrides);
  GearSystem system(std::move(c.model));
  const json summary = export_matrices(system, dir.path.string());
  REQUIRE(summary["time_varying_system"].is_object());
  CHECK(summary["time_varying_system"]["exact"] == true);
  const Exported x(dir.path);
  const int n = system.dofs().size();
  REQUIRE(x.M.rows() == n);

  GearOperatorOptions opt;
  opt.contact_loss = false;
  GearOperator op(system, opt);
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> uni(-1, 1), time(0, 0.4);
  double worst = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const double t = trial == 7 ? 12.3456 : time(rng);  // and a long time (several revolutions)
    Vec u(n), v(n), a(n);
    for (int i = 0; i < n; ++i) u(i) = 1e-5 * uni(rng), v(i) = 1e-3 * uni(rng), a(i) = uni(rng);
    Vec r_op;
    op.residual(t, u, v, a, r_op);
    const Vec r_x = x.residual(t, u, v, a);
    const double rel = (r_x - r_op).norm() / r_op.norm();
    INFO("t = " << t << " s: |r_export - r_hygear| / |r_hygear| = " << rel);
    CHECK(rel <= 1e-10);
    worst = std::max(worst, rel);
  }
  WARN(tag << ": largest relative residual difference " << worst);

  // g(phi) and h(phi) of every mesh: exactly g0 + gc cos(phi) + gs sin(phi), checked against
  // the couplings HyGear builds at random carrier angles.
  for (int trial = 0; trial < 5; ++trial) {
    const double t = time(rng);
    const std::vector<MeshCoupling> mcs = system.assembler().mesh_couplings(op.configuration(t));
    for (std::size_t m = 0; m < mcs.size(); ++m) {
      Vec g = Vec::Zero(n), h = Vec::Zero(n);
      for (std::size_t i = 0; i < mcs[m].dofs.size(); ++i)
        g(mcs[m].dofs[i]) += mcs[m].g(i), h(mcs[m].dofs[i]) += mcs[m].h(i);
      CHECK((x.g(static_cast<int>(m), t) - g).norm() <= 1e-13 * g.norm());
      CHECK((x.h(static_cast<int>(m), t) - h).norm() <= 1e-13 * std::max(h.norm(), 1e-300));
    }
  }
  // Parallel meshes do not turn (their harmonics are exactly zero). Planet meshes with a body
  // in the fixed frame (the floating sun) do, so the fit is not trivially constant; a ring-planet
  // mesh whose ring has no translations lies in the carrier frame and its g is constant (its
  // harmonics are round-off, which the fit drops).
  int turning = 0;
  for (std::size_t m = 0; m < x.j["meshes"].size(); ++m) {
    const bool planet = x.j["meshes"][m]["stage"].get<int>() >= 0;
    const double harmonics = x.G[1].col(m).norm() + x.G[2].col(m).norm();
    if (!planet) CHECK(harmonics == 0);
    if (planet && harmonics > 1e-3 * x.G[0].col(m).norm()) ++turning;
  }
  CHECK(turning >= 3);

  // u0: the static equilibrium of the exported data (mean stiffness, output rotation held).
  const json& s0 = x.j["initial_static"];
  REQUIRE(s0["u0"].is_string());
  const Vec u0 = read_mtx(dir.path / s0["u0"].get<std::string>()).col(0);
  Mat K = x.K0;
  for (std::size_t s = 0; s < x.K_rot.size(); ++s)
    K += x.K_rot[s][0] + x.K_rot[s][1] + x.K_rot[s][3];
  Vec f = Vec::Zero(n);
  f(x.j["input"]["dof"].get<int>()) += x.j["input"]["torque"]["mean_Nm"].get<double>();
  for (std::size_t m = 0; m < x.j["meshes"].size(); ++m) {
    const json& jm = x.j["meshes"][m];
    const Vec gm = x.g(static_cast<int>(m), 0), hm = x.h(static_cast<int>(m), 0);
    const double k = jm["stiffness"]["mean_N_per_m"];
    const double e = jm["transmission_error_m"]["mean"].get<double>() +
                     jm["position_error_m"]["0"].get<double>() +
                     jm["position_error_m"]["cos1"].get<double>();
    K += k * (gm * gm.transpose() + jm["twist_weight_m2"].get<double>() * hm * hm.transpose());
    f += k * e * gm;
  }
  const int held = s0["held_dof"];
  K.row(held).setZero(), K.col(held).setZero(), K(held, held) = 1, f(held) = 0;
  const Vec q = K.fullPivLu().solve(f);
  CHECK((q - u0).norm() <= 1e-9 * u0.norm());
}

}  // namespace

TEST_CASE("the exported time-varying system rebuilds the transient residual exactly",
          "[export][transient]") {
  SECTION("wtg-1.5mw as bundled (helical set, contact-ratio stiffness, pin and ring errors)") {
    check_case({}, "default");
  }
  SECTION(
      "full DOF set, carrier-frame terms, Rayleigh damping, Fourier stiffness, input "
      "fluctuation, generator slope, sun offset, mean error") {
    check_case({"model.dof_set=full",
                "model.carrier_frame_terms=true",
                "planetary_stages.ps.planet_bearing.tilt=2e8",
                "planetary_stages.ps.planet_bearing.damping.tilt=300",
                "planetary_stages.ps.planet_bearing.radial_x=3.0e9",  // anisotropic: degree 2
                "bearings.carrier-bearing.tilt=5e8",
                "bearings.h1-bearing.tilt=4e8",
                "bearings.h2-bearing.tilt=2e8",
                "bearings.h3-bearing.tilt=3e8",
                "bearings.h4-bearing.tilt=1e8",
                "model.rayleigh_alpha=0.7",
                "model.rayleigh_beta=2e-6",
                "loads.input.amplitude=6e4",
                "loads.input.frequency_hz=3.1",
                "loads.input.phase_deg=20",
                "loads.output.slope=35",
                "bodies.sun.position_error={x: 2.0e-5, y: -1.0e-5}",
                "meshes.h1-h2.stiffness_variation={type: fourier, cos: [0.05, 0.01], sin: [0.02, "
                "-0.01]}",
                "meshes.h3-h4.error=3.0e-6",
                "meshes.h3-h4.error_phase_deg=40",
                "planetary_stages.ps.sun_planet.error=[1.0e-6, 0, -2.0e-6]"},
               "full");
  }
}
