// Newton iterations of the generalized-alpha step (src/integrators/generalized_alpha) and how
// it drives a SecondOrderOperator: the Newton matrix coefficients of the Newmark family
// (Newmark 1959; Hilber, Hughes & Taylor 1977; Chung & Hulbert 1993), a unilateral contact
// spring, the consistent initial acceleration and the NumericalError reports.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "dense_operator.hpp"
#include "integrators/generalized_alpha.hpp"

using hygear::GeneralizedAlpha;
using hygear::IntegratorParameters;
using hygear::Mat;
using hygear::NewtonSettings;
using hygear::NumericalError;
using hygear::StepReport;
using hygear::Vec;
using hygear::test::chain;
using hygear::test::DenseOperator;
using hygear::test::sdof;

namespace {

// m u'' + c u' + k u + kc max(u - g, 0) = F0 sin(W t): a mass on a linear spring that hits a
// stiffer unilateral spring beyond the gap g.
DenseOperator contact_oscillator() {
  DenseOperator op = sdof(1.0, 0.05, 1.0);
  op.add_contact(0, 50.0, 0.2);
  op.set_load([](double t) { return Vec::Constant(1, std::sin(1.3 * t)); });
  return op;
}

struct Run {
  double u = 0, v = 0;
  int max_iterations = 0, total_iterations = 0, steps = 0, contact_steps = 0;
};

Run run(DenseOperator op, const IntegratorParameters& p, double T, int N) {
  GeneralizedAlpha ga(p);
  ga.initialize(op, 0.0, Vec::Constant(1, 0.0), Vec::Constant(1, 0.0));
  const double h = T / N;
  Run run;
  for (int n = 0; n < N; ++n) {
    const StepReport rep = ga.step(op, n * h, h);
    run.max_iterations = std::max(run.max_iterations, rep.newton_iterations);
    run.total_iterations += rep.newton_iterations;
    if (ga.u()[0] > 0.2) ++run.contact_steps;
  }
  run.steps = N;
  run.u = ga.u()[0];
  run.v = ga.v()[0];
  return run;
}

// Returns NaN forces once t exceeds t_bad.
class NanAfter : public DenseOperator {
 public:
  NanAfter(DenseOperator base, double t_bad) : DenseOperator(std::move(base)), t_bad_(t_bad) {}
  void residual(double t, const Vec& u, const Vec& v, const Vec& a, Vec& r) override {
    DenseOperator::residual(t, u, v, a, r);
    if (t > t_bad_) r[0] = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  double t_bad_;
};

std::string numerical_error_message(GeneralizedAlpha& ga, hygear::SecondOrderOperator& op, double h,
                                    int steps) {
  try {
    for (int n = 0; n < steps; ++n) ga.step(op, n * h, h);
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "<no NumericalError thrown>";
}

}  // namespace

TEST_CASE("a step prepares J = (1-am) M + (1-af) gamma h C + (1-af) beta h^2 K at t_{n+1-af}",
          "[integrators]") {
  const auto p = IntegratorParameters::generalized_alpha(0.6);
  DenseOperator op = chain(3, 1.5, 200.0);
  GeneralizedAlpha ga(p);
  ga.initialize(op, 0.0, Vec::Constant(3, 0.01), Vec::Zero(3));
  REQUIRE(op.last_coefficients == std::vector<double>{1.0, 0.0, 0.0});
  const double t = 0.25, h = 1e-3;
  ga.step(op, t, h);
  CHECK(op.last_jacobian_time == Approx(t + (1 - p.alpha_f) * h).epsilon(1e-14));
  REQUIRE(op.last_coefficients.size() == 3);
  CHECK(op.last_coefficients[0] == Approx(1 - p.alpha_m));
  CHECK(op.last_coefficients[1] == Approx((1 - p.alpha_f) * p.gamma * h));
  CHECK(op.last_coefficients[2] == Approx((1 - p.alpha_f) * p.beta * h * h));
}

TEST_CASE("linear operators get one Newton matrix per step, nonlinear ones one per iteration",
          "[integrators]") {
  NewtonSettings lin;
  lin.linear = true;
  DenseOperator a = chain(4, 1.0, 100.0);
  GeneralizedAlpha ga_lin(IntegratorParameters::hht(-0.1), lin);
  ga_lin.initialize(a, 0.0, Vec::Constant(4, 0.1), Vec::Zero(4));
  a.jacobian_calls = a.solves = 0;
  for (int n = 0; n < 10; ++n) {
    const StepReport rep = ga_lin.step(a, n * 0.01, 0.01);
    CHECK(rep.newton_iterations == 1);
  }
  CHECK(a.jacobian_calls == 10);
  CHECK(a.solves == 10);

  DenseOperator b = sdof(1.0, 0.0, 1.0);
  b.add_cubic_spring(0, 5.0);
  GeneralizedAlpha ga_nl(IntegratorParameters::hht(-0.1));
  ga_nl.initialize(b, 0.0, Vec::Constant(1, 1.0), Vec::Constant(1, 0.0));
  b.jacobian_calls = b.solves = 0;
  int iterations = 0;
  for (int n = 0; n < 300; ++n) iterations += ga_nl.step(b, n * 0.01, 0.01).newton_iterations;
  CHECK(iterations > 300);
  CHECK(b.jacobian_calls == iterations);
  CHECK(b.solves == iterations);
}

TEST_CASE(
    "Newton converges in a few iterations on a unilateral contact spring and matches a "
    "fine-step reference",
    "[integrators]") {
  const auto p = IntegratorParameters::generalized_alpha(0.9);
  const double T = 10.0;
  const Run coarse = run(contact_oscillator(), p, T, 1000);
  const Run fine = run(contact_oscillator(), p, T, 16000);
  const double mean = double(coarse.total_iterations) / coarse.steps;
  CAPTURE(coarse.max_iterations, mean, coarse.contact_steps, coarse.u, fine.u, coarse.v, fine.v);
  CHECK(coarse.contact_steps > 50);  // the contact really engages
  CHECK(coarse.max_iterations <= 4);
  CHECK(mean < 2.0);
  CHECK(std::abs(coarse.u - fine.u) < 1e-3);
  CHECK(std::abs(coarse.v - fine.v) < 1e-3);

  // A stiff stop (k_c = 1e4, w_c h = 2) hit with a coarse step: the contact state of some
  // iterates differs from the converged one, and Newton still needs only a few iterations.
  DenseOperator stop = sdof(1.0, 0.05, 1.0);
  stop.add_contact(0, 1.0e4, 0.1);
  stop.set_load([](double t) { return Vec::Constant(1, std::sin(1.3 * t)); });
  const Run impacts = run(stop, p, 20.0, 1000);
  CAPTURE(impacts.max_iterations, impacts.total_iterations);
  CHECK(impacts.max_iterations <= 4);
  CHECK(impacts.total_iterations < 1.5 * impacts.steps);
}

TEST_CASE(
    "Newton converges in two iterations on a hardening spring and matches a fine-step "
    "reference",
    "[integrators]") {
  // u'' + 0.02 u' + u + 5 u^3 = 2 sin(1.5 t): every step is nonlinear.
  DenseOperator duffing = sdof(1.0, 0.02, 1.0);
  duffing.add_cubic_spring(0, 5.0);
  duffing.set_load([](double t) { return Vec::Constant(1, 2.0 * std::sin(1.5 * t)); });
  const auto p = IntegratorParameters::hht(-0.05);
  const Run coarse = run(duffing, p, 10.0, 1000);
  const Run fine = run(duffing, p, 10.0, 16000);
  CAPTURE(coarse.max_iterations, coarse.total_iterations, coarse.u, fine.u, coarse.v, fine.v);
  CHECK(coarse.max_iterations <= 2);
  CHECK(coarse.total_iterations > coarse.steps);  // Newton does iterate
  CHECK(std::abs(coarse.u - fine.u) < 2e-3);
  CHECK(std::abs(coarse.v - fine.v) < 2e-3);
}

TEST_CASE("a loaded static equilibrium stays put and Newton converges on round-off",
          "[integrators]") {
  // a = 0 exactly: the correction test alone cannot pass on round-off corrections, the
  // residual test relative to the applied load does.
  DenseOperator op = chain(5, 1.0, 1.0e4);
  const Vec f = Vec::LinSpaced(5, 1.0, 5.0) * 1e3;
  op.set_load([f](double) { return f; });
  const Vec u0 = op.stiffness().ldlt().solve(f);
  GeneralizedAlpha ga(IntegratorParameters::generalized_alpha(0.8));
  ga.initialize(op, 0.0, u0, Vec::Zero(5));
  for (int n = 0; n < 100; ++n) REQUIRE_NOTHROW(ga.step(op, n * 1e-3, 1e-3));
  CHECK((ga.u() - u0).norm() <= 1e-12 * u0.norm());
  CHECK(ga.v().norm() <= 1e-9);
}

TEST_CASE("a non-finite residual raises a NumericalError naming t and h, leaving the state",
          "[integrators]") {
  NanAfter op(sdof(1.0, 0.1, 100.0), 0.05);
  GeneralizedAlpha ga(IntegratorParameters::generalized_alpha(0.8));
  ga.initialize(op, 0.0, Vec::Constant(1, 0.1), Vec::Constant(1, 0.0));
  const double h = 0.01;
  // Steps evaluate the balance at t_{n+1-af} = t + (1 - af) h: the step from t = 0.05 is the
  // first to see t > 0.05.
  for (int n = 0; n < 5; ++n) ga.step(op, n * h, h);
  const Vec u = ga.u(), v = ga.v(), a = ga.a();
  std::string msg = "<no NumericalError thrown>";
  try {
    ga.step(op, 5 * h, h);
  } catch (const NumericalError& e) {
    msg = e.what();
  }
  CHECK_THAT(msg, Catch::Contains("not finite at t = 0.05 s (h = 0.01 s)"));
  CHECK(ga.u() == u);
  CHECK(ga.v() == v);
  CHECK(ga.a() == a);
}

TEST_CASE("Newton that does not converge raises a NumericalError naming t, h and the residual",
          "[integrators]") {
  DenseOperator op = contact_oscillator();
  op.jacobian_scale = 3.0;  // wrong Newton matrix: the error shrinks only by 2/3 per iteration
  GeneralizedAlpha ga(IntegratorParameters::generalized_alpha(0.8));
  ga.initialize(op, 0.0, Vec::Constant(1, 0.0), Vec::Constant(1, 0.0));
  const std::string msg = numerical_error_message(ga, op, 0.01, 10);
  CHECK_THAT(msg, Catch::Contains("Newton did not converge at t = 0 s (h = 0.01 s)"));
  CHECK_THAT(msg, Catch::Contains("after 20 iterations"));
  CHECK_THAT(msg, Catch::Contains("residual"));
}

TEST_CASE("initialize computes the consistent acceleration a0 = M^-1 (-F(u0, v0, t0))",
          "[integrators]") {
  Mat M(3, 3), C(3, 3), K(3, 3);
  M << 2.0, 0.3, 0.0, 0.3, 1.5, 0.2, 0.0, 0.2, 1.0;
  C << 0.5, -0.1, 0.0, -0.1, 0.4, -0.1, 0.0, -0.1, 0.3;
  K << 300.0, -100.0, 0.0, -100.0, 250.0, -150.0, 0.0, -150.0, 150.0;
  DenseOperator op(M, C, K);
  op.set_load([](double t) { return Vec::LinSpaced(3, 1.0, 3.0) * std::cos(2.0 * t); });
  op.add_contact(2, 40.0, 0.01);  // active at u0
  Vec u0(3), v0(3);
  u0 << 0.01, -0.02, 0.03;
  v0 << 0.1, 0.2, -0.3;
  const double t0 = 0.3;

  GeneralizedAlpha ga(IntegratorParameters::generalized_alpha(0.7));
  ga.initialize(op, t0, u0, v0);

  Vec F = C * v0 + K * u0 - Vec::LinSpaced(3, 1.0, 3.0) * std::cos(2.0 * t0);
  F[2] += 40.0 * (u0[2] - 0.01);
  const Vec a0 = M.ldlt().solve(-F);
  CHECK((ga.a() - a0).norm() <= 1e-12 * a0.norm());
  CHECK(ga.u() == u0);
  CHECK(ga.v() == v0);
  CHECK(op.last_jacobian_time == t0);
  CHECK(op.last_coefficients == std::vector<double>{1.0, 0.0, 0.0});
}

TEST_CASE("step rejects a missing state, a wrong size and a non-positive step", "[integrators]") {
  DenseOperator op = chain(2, 1.0, 1.0);
  GeneralizedAlpha ga(IntegratorParameters::newmark_average_acceleration());
  CHECK_THROWS_AS(ga.step(op, 0.0, 0.1), std::logic_error);
  CHECK_THROWS_AS(ga.initialize(op, 0.0, Vec::Zero(3), Vec::Zero(2)), std::invalid_argument);
  CHECK_THROWS_AS(ga.set_state(Vec::Zero(2), Vec::Zero(2), Vec::Zero(1)), std::invalid_argument);
  ga.set_state(Vec::Zero(3), Vec::Zero(3), Vec::Zero(3));
  CHECK_THROWS_AS(ga.step(op, 0.0, 0.1), std::logic_error);
  ga.initialize(op, 0.0, Vec::Ones(2), Vec::Zero(2));
  CHECK_THROWS_AS(ga.step(op, 0.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(ga.step(op, 0.0, -0.1), std::invalid_argument);
  CHECK_THROWS_AS(ga.step(op, std::numeric_limits<double>::quiet_NaN(), 0.1),
                  std::invalid_argument);
}
