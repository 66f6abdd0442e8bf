// Requirements for the GearOperator solver strategies on the GRC 750 kW gearbox
// (cases/grc-750kw): "low-rank" (J0 of the time-invariant elements factored once per (m, c, k),
// time-varying elements by a Woodbury update) and "dense" (J assembled densely and factored)
// give the same Newton solves as "refactor" (J refactorized on the fixed pattern at every
// prepare_jacobian) to 1e-8 relative on random states, and the same time integration to 1e-10;
// low-rank needs far fewer numeric factorizations; an unknown strategy is refused.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "analyses/gear_operator.hpp"
#include "analyses/static_analysis.hpp"
#include "core/log.hpp"
#include "integrators/generalized_alpha.hpp"
#include "io/case_reader.hpp"
#include "support/case_text.hpp"

using namespace hygear;

namespace {

GearOperatorOptions options(const std::string& strategy, const std::string& solver) {
  GearOperatorOptions o;
  o.solver = solver;
  o.strategy = strategy;
  return o;
}

double relative_difference(const Vec& a, const Vec& b) {
  return (a - b).norm() / std::max(a.norm(), 1e-300);
}

Vec random_vector(int n, std::mt19937& rng, double scale) {
  std::normal_distribution<double> nd(0.0, scale);
  Vec x(n);
  for (int i = 0; i < n; ++i) x(i) = nd(rng);
  return x;
}

// Time step of the transient driver's default grid: 32 steps per period of the fastest mesh.
double default_dt(const GearOperator& op) {
  double fastest = 0;
  for (const MeshExcitation& x : op.excitations()) fastest = std::max(fastest, x.frequency);
  return 2 * kPi / fastest / 32;
}

void check_solves_agree(const GearSystem& system, const std::string& solver) {
  GearOperator refactor(system, options("refactor", solver));
  GearOperator low_rank(system, options("low-rank", solver));
  GearOperator dense(system, options("dense", solver));
  const int n = refactor.size();
  const double h = default_dt(refactor);
  const IntegratorParameters p = IntegratorParameters::generalized_alpha(0.9);
  // (m, c, k) of the Newmark-family Newton matrix for a few step sizes, plus the mass matrix.
  std::vector<std::vector<double>> coefficients = {{1, 0, 0}};
  for (double hh : {h, 10 * h, 0.1 * h}) {
    const double k = 1 - p.alpha_f;
    coefficients.push_back({(1 - p.alpha_m) / (p.beta * hh * hh), k * p.gamma / (p.beta * hh), k});
  }
  std::mt19937 rng(42);
  const StaticState st =
      solve_static(system, refactor.configuration(0), refactor.body_rotations(0), StaticSettings{});
  for (int state = 0; state < 4; ++state) {
    const double t = state * 7.3 * h;
    // Static deflection plus noise: some meshes in contact, others separated.
    const Vec u = st.q + random_vector(n, rng, state == 0 ? 0.0 : 2e-5 * state);
    const Vec v = random_vector(n, rng, 1e-3);
    for (const std::vector<double>& mck : coefficients) {
      for (GearOperator* op : {&refactor, &low_rank, &dense})
        op->prepare_jacobian(t, u, v, mck[0], mck[1], mck[2]);
      for (int rhs = 0; rhs < 3; ++rhs) {
        const Vec b = random_vector(n, rng, 1.0);
        Vec x_ref, x_lr, x_dense;
        refactor.solve(b, x_ref);
        low_rank.solve(b, x_lr);
        dense.solve(b, x_dense);
        INFO(solver << ": state " << state << ", t = " << t << ", (m, c, k) = (" << mck[0] << ", "
                    << mck[1] << ", " << mck[2] << "), rank " << low_rank.update_rank());
        CHECK(relative_difference(x_ref, x_lr) <= 1e-8);
        CHECK(relative_difference(x_ref, x_dense) <= 1e-8);
      }
    }
  }
  // low-rank factors J0 once per distinct (m, c, k); refactor at every prepare_jacobian.
  CHECK(refactor.factorizations() == 4 * static_cast<int>(coefficients.size()));
  CHECK(low_rank.factorizations() <= static_cast<int>(coefficients.size()));
  CHECK(low_rank.update_rank() > 0);
}

struct Run {
  Vec u, v, a;
  int factorizations = 0;
};

Run integrate(const GearSystem& system, const std::string& strategy, const std::string& solver,
              int steps) {
  GearOperator op(system, options(strategy, solver));
  const StaticState st =
      solve_static(system, op.configuration(0), op.body_rotations(0), StaticSettings{});
  GeneralizedAlpha integ(IntegratorParameters::from_name("generalized-alpha", 0.9));
  integ.initialize(op, 0.0, st.q, Vec::Zero(op.size()));
  const double h = default_dt(op);
  double t = 0;
  for (int s = 0; s < steps; ++s, t += h) integ.step(op, t, h);
  return {integ.u(), integ.v(), integ.a(), op.factorizations()};
}

}  // namespace

TEST_CASE("low-rank and refactor strategies give the same Newton solves on the GRC gearbox",
          "[transient][strategy]") {
  log::set_quiet(true);
  for (const char* solver : {"cholmod", "umfpack"}) {
    GearSystem system(io::read_case(test::source_path("cases/grc-750kw")).model);
    check_solves_agree(system, solver);
  }
}

TEST_CASE("low-rank handles Rayleigh damping and the non-symmetric carrier-frame terms",
          "[transient][strategy]") {
  log::set_quiet(true);
  // Coriolis terms make J non-symmetric: compare with an LU backend (CHOLMOD reads one triangle).
  GearSystem system(io::read_case(test::source_path("cases/grc-750kw"),
                                  {"model.rayleigh_alpha=0.5", "model.rayleigh_beta=1e-6",
                                   "model.carrier_frame_terms=true"})
                        .model);
  check_solves_agree(system, "umfpack");
}

TEST_CASE("every strategy integrates the GRC gearbox to the same state to 1e-10",
          "[transient][strategy]") {
  log::set_quiet(true);
  GearSystem system(io::read_case(test::source_path("cases/grc-750kw")).model);
  const Run ref = integrate(system, "refactor", "cholmod", 50);
  for (const char* strategy : {"low-rank", "dense", "auto"}) {
    const Run other = integrate(system, strategy, "cholmod", 50);
    INFO(strategy);
    CHECK(relative_difference(ref.u, other.u) <= 1e-10);
    CHECK(relative_difference(ref.v, other.v) <= 1e-10);
    CHECK(relative_difference(ref.a, other.a) <= 1e-10);
    if (std::string(strategy) == "low-rank")
      CHECK(other.factorizations <= 3);  // M (initial acceleration) and the fixed-step J0
  }
  CHECK(ref.factorizations > 50);  // one per step at least
}

TEST_CASE("an unknown solver strategy is refused", "[transient][strategy]") {
  log::set_quiet(true);
  GearSystem system(io::read_case(test::source_path("cases/grc-750kw")).model);
  CHECK_THROWS_AS(GearOperator(system, options("woodbury", "cholmod")), std::invalid_argument);
  CHECK_NOTHROW(GearOperator(system, options("refactor", "cholmod")));
  CHECK_NOTHROW(GearOperator(system, options("low-rank", "cholmod")));
  CHECK_NOTHROW(GearOperator(system, options("dense", "cholmod")));
  CHECK(GearOperator(system, options("auto", "cholmod")).strategy() == "dense");  // 30 DOF
}
