// The two dynamic load-sharing statistics on signals whose answer is known: the per-period ratio
// of maxima (seed paper eq 26) dilutes when the planets peak at different instants, the
// instantaneous N max F_i / sum F does not.
#include <catch2/catch.hpp>

#include <cmath>
#include "core/types.hpp"

#include "analyses/dynamic_statistics.hpp"

using namespace hygear;

using hygear::kPi;

namespace {}

TEST_CASE("ripple in opposite phase: eq 26 sees equal sharing, the instant does not",
          "[analyses][load-sharing]") {
  // Two planets, F_1 = 1 + 0.5 sin(w t), F_2 = 1 - 0.5 sin(w t), one mesh period T = 1 s: each
  // period's maxima are 1.5 and 1.5 (L = 1), while at t = T/4 planet 1 carries 1.5 of a sum 2
  // (N max / sum = 1.5).
  const double period = 1.0;
  PeriodMaxima periods(2, period, 0.0);
  InstantaneousSharing instant({0, 1}, 0.0);
  double mean_expected = 0;
  const int n = 4000;
  for (int i = 0; i <= 10 * n; ++i) {
    const double t = i * period / n;
    const double r = 0.5 * std::sin(2 * kPi * t / period);
    const std::vector<double> f = {1 + r, 1 - r};
    periods.add(t, f);
    instant.add(t, f);
    mean_expected += 1 + std::abs(r);
  }
  mean_expected /= 10 * n + 1;
  const SharingStatistics eq26 = sharing_over_periods(periods.maxima(), {0, 1});
  REQUIRE(eq26.per_period.size() >= 9);
  CHECK(eq26.max == Approx(1.0).margin(1e-6));
  CHECK(instant.max() == Approx(1.5).margin(1e-9));
  // The mean of 1 + 0.5 |sin| over whole periods is 1 + 1/pi.
  CHECK(instant.mean() == Approx(mean_expected).epsilon(1e-12));
  CHECK(instant.mean() == Approx(1 + 1 / kPi).epsilon(1e-3));
}

TEST_CASE("instantaneous sharing: equal planets, skip, and no contact",
          "[analyses][load-sharing]") {
  InstantaneousSharing x({0, 1, 2}, 0.5);
  CHECK(std::isnan(x.max()));
  x.add(0.1, {3.0, 0.0, 0.0});  // before skip: ignored
  x.add(0.6, {0.0, 0.0, 0.0});  // all separated: ignored
  CHECK(std::isnan(x.mean()));
  x.add(0.7, {2.0, 2.0, 2.0});
  x.add(0.8, {1.0, 2.0, 3.0});  // 3 * 3 / 6
  CHECK(x.max() == Approx(1.5));
  CHECK(x.mean() == Approx(1.25));
}
