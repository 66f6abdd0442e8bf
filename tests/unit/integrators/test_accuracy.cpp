// Accuracy and stability of the Newmark family (src/integrators/generalized_alpha) on linear
// problems with closed-form answers: order of convergence, the exact trapezoidal solution,
// the spectral radius at large steps (Chung & Hulbert 1993; Hilber, Hughes & Taylor 1977),
// energy conservation of average acceleration (Newmark 1959) and Mathieu's parametric
// resonance through a time-varying stiffness.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "dense_operator.hpp"
#include "integrators/generalized_alpha.hpp"

using hygear::GeneralizedAlpha;
using hygear::IntegratorParameters;
using hygear::kPi;
using hygear::Mat;
using hygear::NewtonSettings;
using hygear::Vec;
using hygear::test::chain;
using hygear::test::DenseOperator;
using hygear::test::sdof;

namespace {

NewtonSettings linear_newton() {
  NewtonSettings n;
  n.linear = true;
  return n;
}

struct Scheme {
  std::string name;
  IntegratorParameters p;
};

// Closed-form response of m x'' + c x' + k x = F0 sin(W t), x(0) = x0, x'(0) = v0
// (underdamped): steady-state particular solution plus the decaying homogeneous one.
struct DampedForcedSdof {
  double m = 1.0, c = 0.4, k = 4 * kPi * kPi, F0 = 2.0, W = 3.0, x0 = 0.1, v0 = -0.3;

  void exact(double t, double& x, double& v) const {
    const double wn = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m));
    const double sigma = zeta * wn, wd = wn * std::sqrt(1 - zeta * zeta);
    const double d = (k - m * W * W) * (k - m * W * W) + (c * W) * (c * W);
    const double A = F0 * (k - m * W * W) / d, B = -F0 * c * W / d;  // x_p = A sin + B cos
    const double C1 = x0 - B, C2 = (v0 - A * W + sigma * C1) / wd;
    const double e = std::exp(-sigma * t), cs = std::cos(wd * t), sn = std::sin(wd * t);
    x = e * (C1 * cs + C2 * sn) + A * std::sin(W * t) + B * std::cos(W * t);
    v = e * ((-sigma * C1 + wd * C2) * cs + (-sigma * C2 - wd * C1) * sn) +
        A * W * std::cos(W * t) - B * W * std::sin(W * t);
  }
};

// Error sqrt(dx^2 + (dv / wn)^2) at T after N equal steps.
double sdof_error(const DampedForcedSdof& s, const IntegratorParameters& p, double T, int N) {
  DenseOperator op = sdof(s.m, s.c, s.k);
  op.set_load([&s](double t) { return Vec::Constant(1, s.F0 * std::sin(s.W * t)); });
  GeneralizedAlpha ga(p, linear_newton());
  ga.initialize(op, 0.0, Vec::Constant(1, s.x0), Vec::Constant(1, s.v0));
  const double h = T / N;
  for (int n = 0; n < N; ++n) ga.step(op, n * h, h);
  double x = 0, v = 0;
  s.exact(T, x, v);
  const double wn = std::sqrt(s.k / s.m);
  return std::hypot(ga.u()[0] - x, (ga.v()[0] - v) / wn);
}

// One-step amplification matrix of the undamped oscillator x'' + w^2 x = 0 on the scaled state
// (u, h v, h^2 a), built column by column from single steps out of unit states.
Eigen::Matrix3d amplification_matrix(const IntegratorParameters& p, double omega_h) {
  const double w = 1.0, h = omega_h / w;
  DenseOperator op = sdof(1.0, 0.0, w * w);
  GeneralizedAlpha ga(p, linear_newton());
  Eigen::Matrix3d A;
  for (int j = 0; j < 3; ++j) {
    Vec s = Vec::Zero(3);
    s[j] = 1.0;
    ga.set_state(Vec::Constant(1, s[0]), Vec::Constant(1, s[1] / h),
                 Vec::Constant(1, s[2] / (h * h)));
    ga.step(op, 0.0, h);
    A(0, j) = ga.u()[0];
    A(1, j) = h * ga.v()[0];
    A(2, j) = h * h * ga.a()[0];
  }
  return A;
}

double spectral_radius(const Eigen::Matrix3d& A) {
  return Eigen::EigenSolver<Eigen::Matrix3d>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

double energy(const Mat& M, const Mat& K, const Vec& u, const Vec& v) {
  return 0.5 * v.dot(M * v) + 0.5 * u.dot(K * u);
}

// Largest amplitude sqrt(x^2 + (v/w0)^2) over `periods` natural periods of the Mathieu equation
// x'' + w0^2 (1 + eps cos(W t)) x = 0, x(0) = 1, v(0) = 0, relative to the initial one.
double mathieu_growth(double W_over_w0, const IntegratorParameters& p) {
  const double w0 = 2 * kPi, eps = 0.1, T = 2 * kPi / w0, h = T / 200;
  const int periods = 50;
  DenseOperator op = sdof(1.0, 0.0, w0 * w0);
  const double W = W_over_w0 * w0;
  op.set_stiffness_factor([=](double t) { return 1 + eps * std::cos(W * t); });
  GeneralizedAlpha ga(p, linear_newton());
  ga.initialize(op, 0.0, Vec::Constant(1, 1.0), Vec::Constant(1, 0.0));
  double growth = 1.0;
  for (int n = 0; n < 200 * periods; ++n) {
    ga.step(op, n * h, h);
    growth = std::max(growth, std::hypot(ga.u()[0], ga.v()[0] / w0));
  }
  return growth;
}

}  // namespace

TEST_CASE("Newmark, HHT and generalized-alpha converge with order 2 on a forced damped oscillator",
          "[integrators]") {
  const DampedForcedSdof s;
  const double T = 2.0;
  const std::vector<Scheme> schemes = {
      {"newmark", IntegratorParameters::newmark_average_acceleration()},
      {"hht -0.05", IntegratorParameters::hht(-0.05)},
      {"generalized-alpha 0.8", IntegratorParameters::generalized_alpha(0.8)}};
  for (const Scheme& sc : schemes) {
    std::vector<double> err;
    for (int N : {100, 200, 400, 800}) err.push_back(sdof_error(s, sc.p, T, N));
    for (size_t i = 0; i + 1 < err.size(); ++i) {
      const double order = std::log2(err[i] / err[i + 1]);
      CAPTURE(sc.name, i, err[i], err[i + 1], order);
      CHECK(order == Approx(2.0).margin(0.15));
    }
    CHECK(err.back() < 1e-4);
  }
}

TEST_CASE("average acceleration reproduces the trapezoidal solution cos(2 n atan(w h / 2)) exactly",
          "[integrators]") {
  const double w = 3.0;
  for (double wh : {0.1, 1.0, 10.0}) {
    const double h = wh / w, theta = 2 * std::atan(wh / 2);
    DenseOperator op = sdof(1.0, 0.0, w * w);
    GeneralizedAlpha ga(IntegratorParameters::newmark_average_acceleration(), linear_newton());
    ga.initialize(op, 0.0, Vec::Constant(1, 1.0), Vec::Constant(1, 0.0));
    for (int n = 1; n <= 200; ++n) {
      ga.step(op, (n - 1) * h, h);
      CAPTURE(wh, n);
      REQUIRE(std::abs(ga.u()[0] - std::cos(n * theta)) < 1e-12);
      REQUIRE(std::abs(ga.v()[0] / w + std::sin(n * theta)) < 1e-12);
    }
  }
}

TEST_CASE(
    "the spectral radius at w h = 1e4 is rho_inf for generalized-alpha and HHT, 1 for Newmark",
    "[integrators]") {
  struct Case {
    std::string name;
    IntegratorParameters p;
    double rho, tol_1e4;
  };
  // Generalized-alpha's three roots meet at -rho_inf as w h -> infinity (Chung & Hulbert 1993),
  // so at finite w h they split like (w h)^(-2/3): about 2e-3 at w h = 1e4, 1e-4 at 1e6.
  // HHT's principal pair only meets pairwise and its spurious root is smaller: ~2e-6 at 1e4.
  const std::vector<Case> cases = {
      {"generalized-alpha 0", IntegratorParameters::generalized_alpha(0.0), 0.0, 2.5e-3},
      {"generalized-alpha 0.5", IntegratorParameters::generalized_alpha(0.5), 0.5, 2.5e-3},
      {"generalized-alpha 0.8", IntegratorParameters::generalized_alpha(0.8), 0.8, 2.5e-3},
      {"hht -0.1", IntegratorParameters::hht(-0.1), 0.9 / 1.1, 1e-5},
      {"hht -0.3", IntegratorParameters::hht(-0.3), 0.7 / 1.3, 1e-5},
      {"newmark", IntegratorParameters::newmark_average_acceleration(), 1.0, 1e-12}};
  for (const Case& c : cases) {
    const double r4 = spectral_radius(amplification_matrix(c.p, 1e4));
    const double r6 = spectral_radius(amplification_matrix(c.p, 1e6));
    CAPTURE(c.name, r4, r6);
    CHECK(std::abs(r4 - c.rho) <= c.tol_1e4);
    CHECK(std::abs(r6 - c.rho) <= 1e-3);

    // Free vibration at a large step: the amplitude ratio of successive steps tends to rho_inf.
    // The state is renormalized after each step (no underflow for rho_inf = 0); the geometric
    // mean over steps 1000..3000 averages out the slow beat of the nearly equal roots.
    const double h = 1e6;  // w = 1
    DenseOperator op = sdof(1.0, 0.0, 1.0);
    GeneralizedAlpha ga(c.p, linear_newton());
    ga.initialize(op, 0.0, Vec::Constant(1, 1.0), Vec::Constant(1, 0.0));
    auto amplitude = [&] {
      return std::sqrt(ga.u()[0] * ga.u()[0] + std::pow(h * ga.v()[0], 2) +
                       std::pow(h * h * ga.a()[0], 2));
    };
    double log_sum = 0;
    int count = 0;
    for (int n = 0; n < 3000; ++n) {
      const double before = amplitude();
      ga.step(op, n * h, h);
      const double after = amplitude();
      if (n >= 1000) {
        log_sum += std::log(after / before);
        ++count;
      }
      ga.set_state(ga.u() / after, ga.v() / after, ga.a() / after);
    }
    const double ratio = std::exp(log_sum / count);
    CAPTURE(ratio);
    CHECK(std::abs(ratio - c.rho) <= 1e-3);
  }
}

TEST_CASE(
    "average acceleration conserves the energy of an undamped 5-DOF chain to 1e-10 and "
    "generalized-alpha dissipates it",
    "[integrators]") {
  const int n = 5;
  DenseOperator op = chain(n, 2.0, 800.0);
  const Mat M = op.mass(), K = op.stiffness();
  Vec u0(n), v0(n);
  u0 << 0.01, -0.02, 0.015, 0.0, 0.03;
  v0 << 0.5, 0.0, -0.4, 0.2, 0.1;
  const double E0 = energy(M, K, u0, v0);
  // h gives the highest mode w h = 0.75 (the lowest 0.11): all modes are excited.
  const double h = 0.0195;

  GeneralizedAlpha nm(IntegratorParameters::newmark_average_acceleration(), linear_newton());
  nm.initialize(op, 0.0, u0, v0);
  double worst = 0;
  for (int s = 0; s < 1000; ++s) {
    nm.step(op, s * h, h);
    worst = std::max(worst, std::abs(energy(M, K, nm.u(), nm.v()) - E0) / E0);
  }
  CAPTURE(worst);
  CHECK(worst < 1e-10);

  // Generalized-alpha with rho_inf < 1 removes energy. Not strictly step by step: the physical
  // energy is not the method's Lyapunov function (its energy balance has extra algorithmic
  // terms, Erlicher, Bonaventura & Bursi 2002, Comput. Mech. 28:83), and single steps raise it
  // by up to ~1e-4 E0 here. The peak energy of each 25-step window (~1/2 period of the lowest
  // mode), however, never exceeds the previous window's.
  for (double rho : {0.0, 0.5, 0.8}) {
    GeneralizedAlpha ga(IntegratorParameters::generalized_alpha(rho), linear_newton());
    ga.initialize(op, 0.0, u0, v0);
    double previous_peak = E0, peak = 0;
    int increases = 0;
    for (int s = 0; s < 1000; ++s) {
      ga.step(op, s * h, h);
      peak = std::max(peak, energy(M, K, ga.u(), ga.v()));
      if ((s + 1) % 25 == 0) {
        if (peak > previous_peak) ++increases;
        previous_peak = peak;
        peak = 0;
      }
    }
    CAPTURE(rho, increases, previous_peak / E0);
    CHECK(increases == 0);
    CHECK(previous_peak < 0.9 * E0);
  }
}

TEST_CASE(
    "Mathieu's equation grows inside the principal instability band and stays bounded "
    "outside",
    "[integrators]") {
  // x'' + w0^2 (1 + eps cos W t) x = 0, eps = 0.1: principal band |W/w0 - 2| < eps/2 with
  // Floquet exponent eps w0 / 4 at W = 2 w0 (growth ~ exp(eps pi / 2) per period, ~2500x in
  // 50 periods); the next band, at W = w0, has width O(eps^2). W = 1.5 w0 and 3 w0 lie outside.
  const auto nm = IntegratorParameters::newmark_average_acceleration();
  const double inside = mathieu_growth(2.0, nm);
  const double below = mathieu_growth(1.5, nm);
  const double above = mathieu_growth(3.0, nm);
  CAPTURE(inside, below, above);
  CHECK(inside > 10.0);
  CHECK(below < 3.0);
  CHECK(above < 3.0);
  // Generalized-alpha (rho_inf = 0.8) agrees: its dissipation at w h = 2 pi / 200 is tiny.
  const auto ga = IntegratorParameters::generalized_alpha(0.8);
  CHECK(mathieu_growth(2.0, ga) > 10.0);
  CHECK(mathieu_growth(3.0, ga) < 3.0);
}
