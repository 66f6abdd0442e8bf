// PETSc's TSALPHA2 on a SecondOrderOperator (src/integrators/petsc/ts_alpha2.cpp) against
// HyGear's GeneralizedAlpha on small dense operators: a damped chain with a hardening spring,
// a time-varying stiffness and a unilateral contact spring agrees to round-off for the Newmark,
// HHT and generalized-alpha parameters when TSALPHA2 is given HyGear's a0; TSALPHA2's own
// start-up acceleration (two half steps and a backward difference) tends to twice the
// consistent a0 as h shrinks, at first order.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "dense_operator.hpp"
#include "integrators/generalized_alpha.hpp"

#if HYGEAR_HAVE_PETSC
#include "integrators/petsc/ts_alpha2.hpp"

using hygear::GeneralizedAlpha;
using hygear::IntegratorParameters;
using hygear::Mat;
using hygear::NewtonSettings;
using hygear::PetscAlpha2Settings;
using hygear::Vec;
using hygear::test::DenseOperator;

namespace {

// Three masses in a chain with damping, a Duffing spring on the last, a stiffness varying in
// time and a contact spring the first mass closes on: F is nonlinear in u.
DenseOperator alpha2_test_operator() {
  Mat K(3, 3), C(3, 3), M = Mat::Identity(3, 3);
  K << 2e4, -1e4, 0, -1e4, 2e4, -1e4, 0, -1e4, 1e4;
  C = 1e-4 * K + 0.5 * M;
  M(2, 2) = 2;
  DenseOperator op(M, C, K);
  op.set_stiffness_factor([](double t) { return 1 + 0.2 * std::sin(300 * t); });
  op.set_load([](double t) { return Vec::Constant(3, 10 * std::cos(50 * t)); });
  op.add_cubic_spring(2, 5e6);
  op.add_contact(0, 5e4, 2e-3, 20);
  return op;
}

struct Alpha2Run {
  std::vector<Vec> u, v, a;
};

Alpha2Run hygear_run(DenseOperator& op, const IntegratorParameters& p, const Vec& u0, const Vec& v0,
                     double h, int steps) {
  NewtonSettings newton;
  newton.tolerance = 1e-13;
  GeneralizedAlpha integ(p, newton);
  integ.initialize(op, 0.0, u0, v0);
  Alpha2Run r{{integ.u()}, {integ.v()}, {integ.a()}};
  double t = 0;
  for (int k = 1; k <= steps; ++k, t += h) {
    integ.step(op, t, h);
    r.u.push_back(integ.u()), r.v.push_back(integ.v()), r.a.push_back(integ.a());
  }
  return r;
}

Alpha2Run petsc_run(DenseOperator& op, const PetscAlpha2Settings& s, const Vec& u0, const Vec& v0,
                    const Vec& a0, double h, int steps) {
  Alpha2Run r;
  hygear::run_petsc_alpha2(op, s, 0.0, u0, v0, a0, h, steps,
                           [&r](long, double, const Vec& u, const Vec& v, const Vec& a) {
                             r.u.push_back(u), r.v.push_back(v), r.a.push_back(a);
                           });
  return r;
}

double alpha2_difference(const std::vector<Vec>& x, const std::vector<Vec>& y) {
  REQUIRE(x.size() == y.size());
  double scale = 0, worst = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    scale = std::max(scale, x[k].lpNorm<Eigen::Infinity>());
    worst = std::max(worst, (x[k] - y[k]).lpNorm<Eigen::Infinity>());
  }
  return worst / scale;
}

}  // namespace

TEST_CASE("TSALPHA2 given HyGear's a0 takes HyGear's generalized-alpha steps",
          "[integrators][petsc]") {
  const Vec u0 = (Vec(3) << 3e-3, -1e-3, 2e-3).finished();
  const Vec v0 = (Vec(3) << 0.1, 0.0, -0.2).finished();
  const double h = 2e-4;
  const int steps = 300;
  for (const std::string name : {"newmark", "hht", "generalized-alpha"}) {
    INFO(name);
    const IntegratorParameters p = IntegratorParameters::from_name(name, 0.7);
    DenseOperator op = alpha2_test_operator();
    const Alpha2Run ref = hygear_run(op, p, u0, v0, h, steps);
    PetscAlpha2Settings s;
    s.parameters = p;
    if (name == "generalized-alpha") s.radius = 0.7;  // TSAlpha2SetRadius: the same parameters
    const Alpha2Run ts = petsc_run(op, s, u0, v0, ref.a[0], h, steps);
    REQUIRE(ts.u.size() == ref.u.size());
    CHECK((ts.a[0] - ref.a[0]).lpNorm<Eigen::Infinity>() <=
          1e-14 * ref.a[0].lpNorm<Eigen::Infinity>());
    // Measured: 7e-13 to 1.4e-12 (u), 6e-13 to 1e-12 (v), 8e-12 to 1.5e-11 (a).
    CHECK(alpha2_difference(ref.u, ts.u) < 1e-11);
    CHECK(alpha2_difference(ref.v, ts.v) < 1e-10);
    CHECK(alpha2_difference(ref.a, ts.a) < 1e-10);
  }
}

TEST_CASE("TSALPHA2's own start-up acceleration tends to twice M^-1 (-F), at first order",
          "[integrators][petsc]") {
  // TSAlpha_Restart (PETSc 3.18 and later, src/ts/impls/implicit/alpha/alpha2.c) takes two
  // steps of h/2 with V_{k+1} = V_k + (h/2) A_{k+1} and sets A0 = (-3 V0 + 4 V1 - V2) / (h/2).
  // With V1 - V0 ~ (h/2) a0 and V2 - V0 ~ h a0 that is 2 a0: the one-sided difference of
  // spacing h/2 divides by h/2, not by 2 (h/2). Measured (max-norm): 2 a0 to 7.4e-4, 3.7e-4, 1.9e-4
  // at h = 40, 20, 10 us. (The given start-up, ts_alpha2.hpp, compensates: A = a0/2.)
  const Vec u0 = (Vec(3) << 1e-3, -1e-3, 1e-3).finished();
  const Vec v0 = (Vec(3) << 0.1, 0.0, -0.2).finished();
  double previous = 0;
  for (double h : {4e-5, 2e-5, 1e-5}) {
    DenseOperator op = alpha2_test_operator();
    GeneralizedAlpha integ(IntegratorParameters::generalized_alpha(0.9));
    integ.initialize(op, 0.0, u0, v0);
    const Vec twice = 2 * integ.a();
    PetscAlpha2Settings s;
    s.parameters = IntegratorParameters::generalized_alpha(0.9);
    s.given_initial_acceleration = false;
    const Alpha2Run ts = petsc_run(op, s, u0, v0, integ.a(), h, 1);
    const double error =
        (ts.a[0] - twice).lpNorm<Eigen::Infinity>() / twice.lpNorm<Eigen::Infinity>();
    INFO("h = " << h << ": TSALPHA2's a0 differs from 2 a0 by " << error);
    CHECK(error > 0);
    CHECK(error < 5e-3);
    if (previous > 0) CHECK(previous / error == Approx(2).epsilon(0.1));
    previous = error;
  }
}
#endif
