// Requirements for FE shafts (issue 11, item 1 and 5): a line of Timoshenko elements gives the
// cantilever's exact tip deflection whatever the element count, a stepped shaft's by the
// unit-load integral, the simply supported Timoshenko beam's frequencies at the element's
// order (h^2 with the lumped mass), today's one-element shafts exactly, and in the rigid-shaft
// limit the lumped model's frequencies.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "analyses/gear_system.hpp"
#include "model/ring_fe.hpp"
#include "support/case_text.hpp"
#include "support/shaft_cases.hpp"

using namespace hygear;

namespace {

constexpr double kE = 2.06e11, kG = 7.9e10, kRho = 7850;

// K and M of a case (every element at the initial configuration).
struct Matrices {
  Mat K, M;
};
Matrices matrices(const GearSystem& s) {
  SpMat K;
  s.assembler().assemble(s.assembler().elements(Configuration::initial(s.model())), K, nullptr);
  return {Mat(K), Mat(s.assembler().mass())};
}

double kappa(double inner_over_outer) {
  return cowper_hollow_circle(kE / (2 * kG) - 1, inner_over_outer);
}

// Tip deflection of a cantilever under a tip force: K u = f with the force on the tip node's x.
double tip_deflection(const GearSystem& s, const std::string& tip, double P) {
  const Matrices m = matrices(s);
  const int i = s.dofs().index(s.model().find_body(tip), Axis::X);
  REQUIRE(i >= 0);
  Vec f = Vec::Zero(m.K.rows());
  f(i) = P;
  return m.K.ldlt().solve(f)(i);
}

// Lowest root of the simply supported Timoshenko beam's frequency equation for w = sin(k z),
// psi = cos(k z), k = n pi / L (derived in doc/theory.md, "FE shafts"):
//   (kGA k^2 - rho A w^2)(E I k^2 + kGA - rho I w^2) = (kGA k)^2.
double timoshenko_ss_omega(int n, double L, double D) {
  const double A = kPi * D * D / 4, I = kPi * std::pow(D, 4) / 64, kga = kappa(0) * kG * A;
  const double k = n * kPi / L;
  // a w^4 + b w^2 + c = 0 in w^2.
  const double a = kRho * A * kRho * I;
  const double b = -(kga * k * k * kRho * I + kRho * A * (kE * I * k * k + kga));
  const double c = kga * k * k * (kE * I * k * k + kga) - kga * kga * k * k;
  return std::sqrt((-b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
}

}  // namespace

TEST_CASE("an FE cantilever's tip deflection is P L^3 / 3EI + P L / kGA for any element count",
          "[verification][shafts]") {
  const double L = 0.9, D = 0.12, P = 2.0e4;
  const double I = kPi * std::pow(D, 4) / 64, A = kPi * D * D / 4;
  const double exact = P * L * L * L / (3 * kE * I) + P * L / (kappa(0) * kG * A);
  for (int n : {1, 2, 7}) {
    INFO(n << " elements");
    GearSystem s(test::case_from_yaml(test::cantilever_case(L, D, 0.0, n)).model);
    CHECK(tip_deflection(s, "tip", P) == Approx(exact).epsilon(1e-10));
  }
  SECTION("a hollow section uses Cowper's shear factor of the tube") {
    const double d = 0.07, m = d / D;
    const double Ih = kPi * (std::pow(D, 4) - std::pow(d, 4)) / 64;
    const double Ah = kPi * (D * D - d * d) / 4;
    GearSystem s(test::case_from_yaml(test::cantilever_case(L, D, d, 3)).model);
    CHECK(tip_deflection(s, "tip", P) ==
          Approx(P * L * L * L / (3 * kE * Ih) + P * L / (kappa(m) * kG * Ah)).epsilon(1e-10));
  }
}

TEST_CASE("a stepped FE shaft deflects as the unit-load integral over its sections",
          "[verification][shafts]") {
  // Cantilever z = 0 (clamped) .. 1.0 (tip), sections D1 up to z = 0.4 then D2 hollow.
  const double P = 1.5e4, L = 1.0, a = 0.4, D1 = 0.16, D2 = 0.11, d2 = 0.05;
  std::ostringstream y;
  y << test::shaft_case_head() << "shafts:\n"
    << "  - name: s\n    elements: 3\n    stations:\n"
    << "      - {at: 0.0, body: ground}\n      - {at: 1.0, name: tip}\n"
    << "    sections:\n      - {to: 0.4, outer_diameter: " << D1 << "}\n"
    << "      - {to: 1.0, outer_diameter: " << D2 << ", inner_diameter: " << d2 << "}\n";
  GearSystem s(test::case_from_yaml(y.str()).model);
  CHECK(s.model().shaft_lines.at(0).nodes.size() == 7);  // 3 + 3 elements
  // delta = int M m / EI + int V v / (kappa G A), M = P (L - z), V = P (unit load: m = L - z).
  const double I1 = kPi * std::pow(D1, 4) / 64, A1 = kPi * D1 * D1 / 4;
  const double I2 = kPi * (std::pow(D2, 4) - std::pow(d2, 4)) / 64;
  const double A2 = kPi * (D2 * D2 - d2 * d2) / 4;
  const auto cube = [](double x) { return x * x * x; };
  const double bending = P / (3 * kE) * ((cube(L) - cube(L - a)) / I1 + cube(L - a) / I2);
  const double shear = P * a / (kappa(0) * kG * A1) + P * (L - a) / (kappa(d2 / D2) * kG * A2);
  CHECK(tip_deflection(s, "tip", P) == Approx(bending + shear).epsilon(1e-10));
}

TEST_CASE("simply supported FE shaft frequencies converge to Timoshenko's at order 2",
          "[verification][shafts]") {
  const double L = 1.2, D = 0.15;  // L / D = 8: shear and rotary inertia matter (~3 % at n = 3)
  std::vector<std::vector<double>> error;  // [mesh][mode]
  const std::vector<int> meshes{8, 16, 32, 64};
  for (int n : meshes) {
    GearSystem s(test::case_from_yaml(test::simply_supported_case(L, D, n)).model);
    const Matrices m = matrices(s);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(m.K, m.M);
    std::vector<double> e;
    for (int mode = 1; mode <= 3; ++mode) {
      const double exact = timoshenko_ss_omega(mode, L, D);
      double best = 1e300;  // the nearest computed frequency (bending in x and in y: a pair)
      for (int i = 0; i < es.eigenvalues().size(); ++i)
        best = std::min(best, std::abs(std::sqrt(std::max(0.0, es.eigenvalues()(i))) - exact));
      e.push_back(best / exact);
    }
    error.push_back(e);
  }
  for (int mode = 0; mode < 3; ++mode) {
    for (std::size_t k = 0; k + 1 < meshes.size(); ++k) {
      const double order = std::log2(error[k][mode] / error[k + 1][mode]);
      INFO("mode " << mode + 1 << ", " << meshes[k] << " -> " << meshes[k + 1]
                   << " elements: errors " << error[k][mode] << ", " << error[k + 1][mode]);
      // Pre-asymptotic on the coarse meshes (order ~2.2), 2 within 0.05 on the finest pair.
      CHECK(order == Approx(2.0).margin(k + 2 == meshes.size() ? 0.05 : 0.35));
    }
    CHECK(error.back()[mode] < 3e-4);
  }
}

TEST_CASE("an FE shaft of one element between two gears is today's beam shaft, exactly",
          "[verification][shafts]") {
  GearSystem old_form(test::case_from_yaml(test::wtg_shafts_case(false, 1)).model);
  GearSystem line(test::case_from_yaml(test::wtg_shafts_case(true, 1)).model);
  REQUIRE(old_form.dofs().size() == line.dofs().size());
  const Matrices a = matrices(old_form), b = matrices(line);
  CHECK((a.K - b.K).norm() == 0.0);
  CHECK((a.M - b.M).norm() == 0.0);
}

TEST_CASE("stiff FE shafts reproduce the lumped model's frequencies (rigid-shaft limit)",
          "[verification][shafts]") {
  // Helical DOF set: the gears carry no tilt, so a rigid line only translates and turns with its
  // gears; its mass and polar inertia go to the gears in both models.
  GearSystem old_form(test::case_from_yaml(test::wtg_shafts_case(false, 1, 1e4)).model);
  GearSystem line(test::case_from_yaml(test::wtg_shafts_case(true, 8, 1e4)).model);
  REQUIRE(line.dofs().size() > old_form.dofs().size());
  const Matrices a = matrices(old_form), b = matrices(line);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat> ea(a.K, a.M), eb(b.K, b.M);
  // The gear modes (below 10 kHz); above, the lumped model's shafts deform (12 kHz and up with
  // E x 1e4), where the FE line's distributed mass differs from the ends' halves.
  int compared = 0;
  for (int i = 1; i < ea.eigenvalues().size(); ++i) {  // (mode 0: the free rotation)
    const double fa = std::sqrt(ea.eigenvalues()(i)), fb = std::sqrt(eb.eigenvalues()(i));
    if (fa > 2 * kPi * 1e4) break;
    ++compared;
    INFO("mode " << i + 1 << ": " << fa / (2 * kPi) << " Hz lumped, " << fb / (2 * kPi)
                 << " Hz FE");
    CHECK(fb == Approx(fa).epsilon(2e-4));
  }
  CHECK(compared >= 25);
}
