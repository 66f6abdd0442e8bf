// Step subdivision (GeneralizedAlpha::advance, src/integrators/generalized_alpha): a step whose
// Newton iterations fail is retried in halves, down to h / 2^max_levels; steps that converge are
// taken exactly as by step(); a step that still fails at the finest level throws a NumericalError
// with the full step's message and leaves the state unchanged.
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
using hygear::kMaxSubdivisionLevels;
using hygear::NumericalError;
using hygear::StepReport;
using hygear::Vec;
using hygear::test::DenseOperator;
using hygear::test::sdof;

namespace {

// A free unit mass u'' = 0 flying at speed 1 into a damped unilateral wall at u = 0 (stiffness
// 100, damping 1, acting for u > 0 only, like a gear mesh). Starting at u = -0.099 a trapezoidal
// step of h = 0.1 ends at u = +0.001 in free flight, while with the wall engaged the end point is
// pushed back to u < 0 by the damping force: the discrete balance has no solution and Newton
// cycles between the two contact states. Two steps of h/2 resolve the impact.
DenseOperator impact() {
  DenseOperator op = sdof(1.0, 0.0, 0.0);
  op.add_contact(0, 100.0, 0.0, 1.0);
  return op;
}

constexpr double kImpactH = 0.1, kImpactU0 = -0.099;

GeneralizedAlpha impact_integrator(DenseOperator& op) {
  GeneralizedAlpha ga(IntegratorParameters::newmark_average_acceleration());
  ga.initialize(op, 0.0, Vec::Constant(1, kImpactU0), Vec::Constant(1, 1.0));
  return ga;
}

}  // namespace

TEST_CASE("an impact step on which Newton cycles fails as one step and succeeds subdivided",
          "[integrators][subdivision]") {
  DenseOperator op = impact();
  GeneralizedAlpha single = impact_integrator(op);
  CHECK_THROWS_WITH(single.step(op, 0.0, kImpactH),
                    Catch::Contains("Newton did not converge") && Catch::Contains("t = 0 s"));
  CHECK(single.u()[0] == kImpactU0);  // the failed step left the state

  GeneralizedAlpha ga = impact_integrator(op);
  const StepReport rep = ga.advance(op, 0.0, kImpactH);
  CHECK(rep.substeps == 2);
  CHECK(rep.subdivision_level == 1);
  CHECK(rep.newton_iterations >= 2);
  // The same two half steps taken by hand give the same state.
  GeneralizedAlpha by_hand = impact_integrator(op);
  by_hand.step(op, 0.0, kImpactH / 2);
  by_hand.step(op, kImpactH / 2, kImpactH / 2);
  CHECK(ga.u()[0] == by_hand.u()[0]);
  CHECK(ga.v()[0] == by_hand.v()[0]);
  CHECK(ga.a()[0] == by_hand.a()[0]);
  CHECK(ga.u()[0] > 0);    // in contact at the end of the step
  CHECK(ga.v()[0] < 1.0);  // the wall has slowed the mass
}

TEST_CASE("advance() takes a converging step exactly as step()", "[integrators][subdivision]") {
  // m u'' + c u' + k u + kc max(u - g, 0) = sin(1.3 t): contact steps that converge.
  auto make = [] {
    DenseOperator op = sdof(1.0, 0.05, 1.0);
    op.add_contact(0, 50.0, 0.2, 0.3);
    op.set_load([](double t) { return Vec::Constant(1, std::sin(1.3 * t)); });
    return op;
  };
  DenseOperator op_a = make(), op_b = make();
  for (const IntegratorParameters& p : {IntegratorParameters::newmark_average_acceleration(),
                                        IntegratorParameters::generalized_alpha(0.8)}) {
    GeneralizedAlpha a(p), b(p);
    a.initialize(op_a, 0.0, Vec::Constant(1, 0.0), Vec::Constant(1, 0.0));
    b.initialize(op_b, 0.0, Vec::Constant(1, 0.0), Vec::Constant(1, 0.0));
    const double h = 0.05;
    for (int n = 0; n < 400; ++n) {
      const StepReport ra = a.step(op_a, n * h, h);
      const StepReport rb = b.advance(op_b, n * h, h);
      REQUIRE(rb.substeps == 1);
      CHECK(rb.subdivision_level == 0);
      CHECK(ra.newton_iterations == rb.newton_iterations);
      REQUIRE(a.u()[0] == b.u()[0]);  // bitwise
      REQUIRE(a.v()[0] == b.v()[0]);
      REQUIRE(a.a()[0] == b.a()[0]);
    }
  }
}

TEST_CASE("a step that fails down to the finest substep throws and keeps the state",
          "[integrators][subdivision]") {
  DenseOperator op = sdof(1.0, 0.1, 4.0);
  GeneralizedAlpha ga(IntegratorParameters::generalized_alpha(0.9));
  ga.initialize(op, 0.0, Vec::Constant(1, 0.5), Vec::Constant(1, -0.2));
  const Vec u0 = ga.u(), v0 = ga.v(), a0 = ga.a();
  op.jacobian_scale = std::numeric_limits<double>::quiet_NaN();  // every correction is NaN
  const int solves_before = op.solves;
  CHECK_THROWS_WITH(ga.advance(op, 1.5, 0.01),
                    Catch::Contains("Newton correction") && Catch::Contains("t = 1.5 s") &&
                        Catch::Contains("h = 0.01 s") && Catch::Contains("h / 64"));
  // The full step, then the first half, quarter, ... down to h / 64: 7 attempts, one solve each.
  CHECK(op.solves - solves_before == kMaxSubdivisionLevels + 1);
  CHECK(ga.u() == u0);
  CHECK(ga.v() == v0);
  CHECK(ga.a() == a0);

  // No subdivision allowed: the error of step() itself.
  CHECK_THROWS_WITH(ga.advance(op, 1.5, 0.01, 0),
                    Catch::Contains("Newton correction") && !Catch::Contains("substeps"));
  CHECK_THROWS_AS(ga.advance(op, 1.5, 0.01, -1), std::invalid_argument);
}

TEST_CASE("a failure in the second half is restored to the start of the full step",
          "[integrators][subdivision]") {
  // The impact again, now allowed one level only, with the wall made so stiff and damped that
  // even h/2 cannot resolve it: the first half (free flight) is accepted, the second fails,
  // and the state returns to t = 0.
  DenseOperator op = sdof(1.0, 0.0, 0.0);
  op.add_contact(0, 1e4, 0.0, 1e3);
  GeneralizedAlpha ga(IntegratorParameters::newmark_average_acceleration());
  ga.initialize(op, 0.0, Vec::Constant(1, -0.0999), Vec::Constant(1, 1.0));
  CHECK_THROWS_WITH(ga.advance(op, 0.0, 0.1, 1),
                    Catch::Contains("Newton did not converge") && Catch::Contains("h / 2"));
  CHECK(ga.u()[0] == -0.0999);
  CHECK(ga.v()[0] == 1.0);
}
