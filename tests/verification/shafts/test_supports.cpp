// Requirements for the supports around the FE shafts (issue 11, items 2-4): the housing
// superelement reproduces its own frequencies (as computed by meshes/make_housing.py) and
// survives an export -> import round trip; gravity loads every body, shaft and the planets in
// their turning frame; load-dependent bearings are linearised at their static load.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analyses/bearing_force.hpp"
#include "analyses/bearing_linearisation.hpp"
#include "analyses/gear_operator.hpp"
#include "analyses/gear_system.hpp"
#include "model/ring_fe.hpp"
#include "output/matrix_market.hpp"
#include "support/case_text.hpp"
#include "support/shaft_cases.hpp"

using namespace hygear;

namespace {

constexpr double kE = 2.06e11, kG = 7.9e10, kRho = 7850;

Vec housing_frequencies_hz(const Housing& h) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(h.stiffness, h.mass);
  return es.eigenvalues().cwiseMax(0.0).cwiseSqrt() / (2 * kPi);
}

// A shaft of length L on two bearings at its ends (radial k, or a load law), turned by a small
// input torque at "a" against "b", under gravity along -y.
std::string weighted_shaft(double L, double D, int elements, const std::string& law = "") {
  std::ostringstream y;
  y.precision(17);
  y << test::shaft_case_head() << "shafts:\n  - name: s\n    elements: " << elements
    << "\n    outer_diameter: " << D << "\n    stations:\n      - {at: 0.0, name: a}\n"
    << "      - {at: " << L / 2 << ", name: middle, mass: 300}\n"
    << "      - {at: " << L << ", name: b}\n"
    << "bearings:\n  - {name: left, shaft: s, at: 0.0, radial: 1.0e9, axial: 1.0e9" << law
    << "}\n  - {name: right, shaft: s, at: " << L << ", radial: 1.0e9" << law << "}\n"
    << "loads:\n  input: {body: a, torque: 100}\n  output: {body: b}\n"
    << "  gravity: {y: -9.81}\n";
  return y.str();
}

// The drivetrain case with its housing files taken from dir (stiffness, mass, interface names).
Housing housing_from(const std::filesystem::path& dir, const std::string& stiffness,
                     const std::string& mass, const std::string& interface) {
  std::string yaml = test::read_file(test::source_path("cases/wtg-1.5mw-drivetrain/case.yaml"));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"stiffness.mtx", stiffness},
                                 {"mass.mtx", mass},
                                 {"interface.txt", interface}}) {
    const std::string old = "../../meshes/housing/wtg-1.5mw/" + from;
    yaml.replace(yaml.find(old), old.size(), (dir / to).string());
  }
  return *test::case_from_yaml(yaml).model.housing;
}

}  // namespace

TEST_CASE("the housing superelement reproduces the frequencies of its generator",
          "[verification][housing]") {
  const io::Case c = io::read_case(test::source_path("cases/wtg-1.5mw-drivetrain"));
  REQUIRE(c.model.housing);
  const Vec f = housing_frequencies_hz(*c.model.housing);
  // frequencies.csv: scipy.linalg.eigh of the same reduced matrices (meshes/make_housing.py).
  std::ifstream in(test::source_path("meshes/housing/wtg-1.5mw/frequencies.csv"));
  std::string line;
  std::getline(in, line);
  int mode = 0;
  while (std::getline(in, line)) {
    const double expected = std::stod(line.substr(line.find(',') + 1));
    INFO("mode " << mode + 1);
    CHECK(f(mode) == Approx(expected).epsilon(1e-10));
    ++mode;
  }
  CHECK(mode == 20);
}

TEST_CASE("a superelement written by HyGear and read back keeps its frequencies to 1e-10",
          "[verification][housing]") {
  const io::Case c = io::read_case(test::source_path("cases/wtg-1.5mw-drivetrain"));
  const Housing& h = *c.model.housing;
  const test::TempFolder folder;
  const std::filesystem::path& dir = folder.path();
  output::write_matrix_market((dir / "K.mtx").string(), SpMat(h.stiffness.sparseView()), "K");
  output::write_matrix_market((dir / "M.mtx").string(), SpMat(h.mass.sparseView()), "M");
  std::filesystem::copy_file(test::source_path("meshes/housing/wtg-1.5mw/interface.txt"),
                             dir / "interface.txt");
  const Housing back = housing_from(dir, "K.mtx", "M.mtx", "interface.txt");
  const Vec f0 = housing_frequencies_hz(h), f1 = housing_frequencies_hz(back);
  REQUIRE(f0.size() == f1.size());
  for (int i = 0; i < f0.size(); ++i) CHECK(f1(i) == Approx(f0(i)).epsilon(1e-10));
  CHECK(back.interface.size() == h.interface.size());
}

TEST_CASE("bearings in the housing act against its seats, the others against the ground",
          "[verification][housing]") {
  GearSystem s(io::read_case(test::source_path("cases/wtg-1.5mw-drivetrain")).model);
  const Model& m = s.model();
  const int nm = static_cast<int>(m.meshes.size());
  const Configuration c0 = Configuration::initial(m);
  for (std::size_t b = 0; b < m.bearings.size(); ++b) {
    const Element e = s.assembler().element(nm + static_cast<int>(b), c0);
    int seats = 0;
    for (int d : e.dofs) seats += d >= s.dofs().housing_first();
    int mapped = 0;
    for (int k = 0; k < 6; ++k) mapped += m.housing->row(static_cast<int>(b), Axis(k)) >= 0;
    INFO(m.bearings[b].name);
    CHECK(seats == mapped);
    // A rigid translation of shaft node and seat together strains nothing.
    Vec u = Vec::Zero(s.dofs().size());
    for (int d : e.dofs)
      if (s.dofs().axis_of(d) == Axis::Y) u(d) = 1e-3;
    Vec ue(e.dofs.size());
    for (std::size_t i = 0; i < e.dofs.size(); ++i) ue(i) = u(e.dofs[i]);
    if (mapped > 0) CHECK((e.k * ue).norm() <= 1e-9 * e.k.norm() * 1e-3);
  }
  // The housing's interface labels name bearing and direction.
  CHECK(s.dofs().label(s.dofs().housing_first()) == "housing.carrier-bearing.x");
}

TEST_CASE("gravity: a shaft on two bearings carries its weight; midspan deflection",
          "[verification][shafts][gravity]") {
  const double L = 2.0, D = 0.12;
  GearSystem s(test::case_from_yaml(weighted_shaft(L, D, 40)).model);
  const Configuration c0 = Configuration::initial(s.model());
  SpMat K;
  s.assembler().assemble(s.assembler().elements(c0), K, nullptr);
  // Torsion is free here: hold the rotation about the axis at one end.
  const int rz = s.dofs().index(s.model().find_body("a"), Axis::RZ);
  Mat Kd(K);
  Kd(rz, rz) += 1e9;
  const Vec f = s.gravity_load(c0);
  const Vec q = Kd.ldlt().solve(f);
  const double A = kPi * D * D / 4, I = kPi * std::pow(D, 4) / 64, w = kRho * A * 9.81;
  const double W = w * L + 300 * 9.81;
  CHECK(f.sum() == Approx(-W).epsilon(1e-12));  // only y loads, and they sum to the weight
  const std::vector<Vec3> r = static_bearing_forces(s, c0, q);
  CHECK(r[0].y() == Approx(W / 2).epsilon(1e-9));
  CHECK(r[1].y() == Approx(W / 2).epsilon(1e-9));
  // Midspan: uniform load w and the point mass P at the middle on a simply supported
  // Timoshenko beam, plus the bearings' own deflection W / 2 / k.
  const double P = 300 * 9.81, kga = cowper_circle(kE / (2 * kG) - 1) * kG * A;
  const double beam = 5 * w * std::pow(L, 4) / (384 * kE * I) + w * L * L / (8 * kga) +
                      P * L * L * L / (48 * kE * I) + P * L / (4 * kga);
  const double expected = beam + W / 2 / 1.0e9;
  const int mid = s.dofs().index(s.model().find_body("middle"), Axis::Y);
  CHECK(-q(mid) == Approx(expected).epsilon(2e-4));  // lumped nodal weights: O(h^2)
}

TEST_CASE("gravity on the planets turns with the carrier in the transient residual",
          "[verification][gravity]") {
  const std::string without = test::wtg_shafts_case(false, 1);
  YAML::Node node = YAML::Load(without);
  node["loads"]["gravity"]["x"] = 3.0;
  node["loads"]["gravity"]["y"] = -9.81;
  YAML::Emitter emitted;
  emitted << node;
  const std::string with = emitted.c_str();
  GearSystem a(test::case_from_yaml(without).model), b(test::case_from_yaml(with).model);
  GearOperatorOptions o;
  GearOperator oa(a, o), ob(b, o);
  const int n = a.dofs().size();
  const Vec z = Vec::Zero(n);
  for (double t : {0.0, 0.37, 1.9}) {
    Vec ra(n), rb(n);
    oa.residual(t, z, z, z, ra);
    ob.residual(t, z, z, z, rb);
    const Vec expected = b.gravity_load(ob.configuration(t));
    INFO("t = " << t);
    CHECK((ra - rb - expected).norm() <= 1e-9 * expected.norm());
  }
}

TEST_CASE("load-dependent bearings: k = k_ref (F / F_ref)^(1/n) at the static load",
          "[verification][shafts][bearings]") {
  const double L = 2.0, D = 0.12, Fref = 1.0e4;
  for (double n : {3.0, 10.0}) {
    std::ostringstream law;
    law << ", load_dependent: {exponent_n: " << n << ", reference_load: " << Fref << "}";
    io::Case c = test::case_from_yaml(weighted_shaft(L, D, 10, law.str()));
    nlohmann::json report;
    const Model m = linearise_bearings(c.model, c.analyses.statics, &report);
    // Two radial supports: statically determinate, each carries half the weight whatever k.
    const double W = kRho * kPi * D * D / 4 * 9.81 * L + 300 * 9.81;
    const double k = 1.0e9 * std::pow(W / 2 / Fref, 1 / n);
    INFO("n = " << n);
    for (int b = 0; b < 2; ++b) {
      CHECK(m.bearings[b].stiffness[0] == Approx(k).epsilon(1e-9));
      CHECK(m.bearings[b].stiffness[1] == Approx(k).epsilon(1e-9));
    }
    REQUIRE(report.is_object());
    CHECK(report["bearings"][0]["static_radial_load_N"].get<double>() ==
          Approx(W / 2).epsilon(1e-9));
  }
}

TEST_CASE("the housing script regenerates the bundled superelement", "[verification][housing]") {
  // Run again, meshes/make_housing.py writes the bundled superelement (its own checks - patch
  // test, bending, rigid-body modes - make it exit non-zero if they fail).
  const test::TempFolder folder;
  const std::string out = (folder.path() / "housing").string();
  const std::string cmd = "OMP_NUM_THREADS=1 /usr/bin/python3 " +
                          test::source_path("meshes/make_housing.py") + " -o " + out + " > " + out +
                          ".log 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  // The same matrices to rounding (another BLAS may change the last digits) and the same map.
  const Housing bundled =
      io::read_case(test::source_path("cases/wtg-1.5mw-drivetrain")).model.housing.value();
  const Housing again =
      housing_from(folder.path() / "housing", "stiffness.mtx", "mass.mtx", "interface.txt");
  REQUIRE(again.size() == bundled.size());
  CHECK((again.stiffness - bundled.stiffness).norm() <= 1e-9 * bundled.stiffness.norm());
  CHECK((again.mass - bundled.mass).norm() <= 1e-9 * bundled.mass.norm());
  CHECK(test::read_file(out + "/interface.txt") ==
        test::read_file(test::source_path("meshes/housing/wtg-1.5mw/interface.txt")));
}
