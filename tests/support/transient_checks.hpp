#pragma once
// Test support for the FE-ring transients (issue 10). energy_drift: the energy of an undamped
// gear train at constant torque over carrier revolutions. E = 1/2 v.M v + 1/2 u.K(t) u - f.u with f
// the constant loads (input torque, output reaction), from the static state at t = 0 at rest,
// Newmark average acceleration, contact kept; E(k T) - E(0) after each revolution T and the
// least-squares slope of those against k (the secular drift).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "analyses/gear_operator.hpp"
#include "analyses/static_analysis.hpp"
#include "integrators/generalized_alpha.hpp"

namespace hygear::test {

struct EnergyDrift {
  double strain0 = 0;                  ///< strain energy at t = 0 [J]
  std::vector<double> per_revolution;  ///< E(k T) - E(0) [J]
  double drift = 0;                    ///< |least-squares slope| [J per revolution]
};

inline EnergyDrift energy_drift(const GearSystem& system, double revolution, int steps,
                                int revolutions) {
  GearOperatorOptions o;
  o.contact_loss = false;
  GearOperator op(system, o);
  const int n = op.size();
  const Vec zero = Vec::Zero(n);
  Vec f(n);
  op.residual(0.0, zero, zero, zero, f);  // r(0, 0, 0) = -f
  f = -f;
  const StaticState st = solve_static(system, op.configuration(0), op.body_rotations(0), {});
  const Assembler& as = system.assembler();
  auto energy = [&](double t, const Vec& u, const Vec& v, double* strain) {
    SpMat K;
    as.assemble(as.elements(op.configuration(t)), K, nullptr);
    *strain = 0.5 * u.dot(K * u);
    return 0.5 * v.dot(as.mass() * v) + *strain - f.dot(u);
  };
  const double h = revolution / steps;
  GeneralizedAlpha integ(IntegratorParameters::newmark_average_acceleration());
  integ.initialize(op, 0.0, st.q, zero);
  EnergyDrift out;
  double strain = 0;
  const double e0 = energy(0.0, integ.u(), integ.v(), &out.strain0);
  for (int k = 1; k <= revolutions; ++k) {
    for (int s = 0; s < steps; ++s) integ.step(op, ((k - 1) * steps + s) * h, h);
    out.per_revolution.push_back(energy(k * revolution, integ.u(), integ.v(), &strain) - e0);
  }
  double sk = 0, se = 0, skk = 0, ske = 0;
  for (int k = 1; k <= revolutions; ++k) {
    const double e = out.per_revolution[k - 1];
    sk += k, se += e, skk += k * k, ske += k * e;
  }
  out.drift = std::abs((revolutions * ske - sk * se) / (revolutions * skk - sk * sk));
  return out;
}

/// The energy test's verdict: a secular drift below drift_bound and every E(k T) - E(0) below
/// wander_bound, both relative to the strain energy.
inline void check_energy(const EnergyDrift& e, double drift_bound, double wander_bound) {
  for (std::size_t k = 0; k < e.per_revolution.size(); ++k)
    UNSCOPED_INFO("revolution " << k + 1 << ": E - E0 = " << e.per_revolution[k] << " J");
  INFO("strain energy " << e.strain0 << " J, drift " << e.drift << " J per revolution");
  REQUIRE(e.strain0 > 0);
  CHECK(e.drift < drift_bound * e.strain0);
  for (double x : e.per_revolution) CHECK(std::abs(x) < wander_bound * e.strain0);
}

/// From the static state at t = 0, steps of h with each Newton-matrix strategy: the first
/// strategy's displacements, and each other's relative difference from them is checked.
inline void check_strategies_agree(const GearSystem& system,
                                   const std::vector<std::string>& strategies, int steps, double h,
                                   double tolerance) {
  const StaticState st =
      solve_static(system, Configuration::initial(system.model()), system.body_rotations(0.0), {});
  Vec reference;
  for (const std::string& strategy : strategies) {
    INFO("strategy " << strategy);
    GearOperatorOptions o;
    o.strategy = strategy;
    GearOperator op(system, o);
    GeneralizedAlpha integ(IntegratorParameters::newmark_average_acceleration());
    integ.initialize(op, 0.0, st.q, Vec::Zero(op.size()));
    for (int s = 0; s < steps; ++s) integ.step(op, s * h, h);
    if (reference.size() == 0)
      reference = integ.u();
    else
      CHECK((integ.u() - reference).norm() <= tolerance * reference.norm());
  }
}

}  // namespace hygear::test
