// Mesh stiffness models (src/excitation/mesh_stiffness.hpp) against hand values and quadrature.
#include <catch2/catch.hpp>

#include "core/types.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "excitation/mesh_stiffness.hpp"

using namespace hygear::excitation;
using Catch::Contains;

using hygear::kPi;

namespace {

// Mean over [0, 2 pi) by the midpoint rule (exact for trigonometric polynomials of degree < n,
// second order for piecewise-linear functions).
double quadrature_mean(const MeshStiffness& k, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += k.value(2 * kPi * (i + 0.5) / n);
  return s / n;
}

// Fraction of [0, 2 pi) where k exceeds its mean (fine sampling).
double fraction_above_mean(const MeshStiffness& k, int n = 20000) {
  int above = 0;
  for (int i = 0; i < n; ++i)
    if (k.value(2 * kPi * (i + 0.5) / n) > k.mean()) ++above;
  return static_cast<double>(above) / n;
}

// Total length of the contact lines in the plane of action, divided by its mean, times k_m: an
// independent (geometric) evaluation of the contact-line model. Plane of action: x along the
// path of contact in base pitches p_bt (contact where 0 <= x < eps_alpha), z across the face in
// units of the face width (z in [-1/2, 1/2], mid-face at 0). The contact line of tooth pair i is
// x = theta / 2 pi + i - eps_beta z (inclined by beta_b, tan beta_b = eps_beta p_bt / b), so its
// length is (b / cos beta_b) times the share of z in contact; the mean total length is
// eps_alpha b / cos beta_b (ISO 21771). Midpoint rule with nz points across the face.
double contact_line_stiffness(double km, double eps_alpha, double eps_beta, double theta,
                              int nz = 20000) {
  const double t = theta / (2 * kPi);
  const int lo = -static_cast<int>(std::ceil(std::abs(t) + eps_beta)) - 2;
  const int hi = static_cast<int>(std::ceil(std::abs(t) + eps_alpha + eps_beta)) + 2;
  long in_contact = 0;
  for (int iz = 0; iz < nz; ++iz) {
    const double z = (iz + 0.5) / nz - 0.5;
    for (int i = lo; i <= hi; ++i) {
      const double x = t + i - eps_beta * z;
      if (x >= 0 && x < eps_alpha) ++in_contact;
    }
  }
  const double length_over_face = static_cast<double>(in_contact) / nz;  // in units b / cos beta_b
  return km * length_over_face / eps_alpha;
}

}  // namespace

TEST_CASE("a Fourier stiffness is the mean plus its cosine and sine harmonics",
          "[excitation][stiffness]") {
  const auto k = fourier_stiffness(3e8, {2e7, -1e7, 5e6}, {1e7, 0, -3e6});
  // By hand: theta = 0 -> all cosines 1, sines 0.
  CHECK(k->value(0) == Approx(3.15e8).epsilon(1e-14));
  // theta = pi/2: cos(pi) = -1, sin(pi/2) = 1, sin(3 pi/2) = -1.
  CHECK(k->value(kPi / 2) == Approx(3.23e8).epsilon(1e-14));
  // theta = pi: cos = -1, +1, -1.
  CHECK(k->value(kPi) == Approx(2.65e8).epsilon(1e-14));
  CHECK(k->value(0.7 + 2 * kPi) == Approx(k->value(0.7)).epsilon(1e-13));
  CHECK(k->value(0.7 - 4 * kPi) == Approx(k->value(0.7)).epsilon(1e-13));
  CHECK(k->mean() == 3e8);
  CHECK_THAT(k->describe(), Contains("3 harmonics"));
}

TEST_CASE("the mean of a Fourier stiffness by quadrature over a period equals k_m",
          "[excitation][stiffness]") {
  const auto k = fourier_stiffness(4.2e8, {3e7, 1e7, -2e6}, {-1.5e7, 4e6, 1e6});
  CHECK(quadrature_mean(*k, 997) == Approx(4.2e8).epsilon(1e-13));
  // Cos and sin lists of different lengths: the missing terms are zero.
  const auto k2 = fourier_stiffness(1e8, {1e7}, {0, 2e7});
  CHECK(k2->value(kPi / 4) == Approx(1e8 + 1e7 * std::sqrt(0.5) + 2e7).epsilon(1e-14));
  CHECK(quadrature_mean(*k2, 101) == Approx(1e8).epsilon(1e-13));
  // No harmonics: a constant.
  const auto k0 = fourier_stiffness(2e8, {}, {});
  CHECK(k0->value(1.234) == 2e8);
}

TEST_CASE("a Fourier stiffness that becomes negative anywhere over the period is rejected",
          "[excitation][stiffness]") {
  // 1e8 + 1.2e8 cos(theta) is -2e7 at theta = pi.
  try {
    (void)fourier_stiffness(1e8, {1.2e8}, {});
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Contains("mesh stiffness becomes negative at θ = 3.14159"));
    CHECK_THAT(msg, Contains("reduce the harmonics"));
  }
  // Exactly zero at the minimum is also rejected.
  REQUIRE_THROWS_AS(fourier_stiffness(1.0, {0, 0, 1.0}, {}), std::invalid_argument);
  // A minimum of -1e-6 between grid points (theta0 = 1.2345 is off any grid 2 pi i / n):
  // k = 1 - (1 + 1e-6) cos(theta - theta0). A coarse grid alone would miss it (its nearest
  // point is up to 3e-3 rad away, where k is about +4e-6).
  const double th0 = 1.2345, amp = 1 + 1e-6;
  try {
    (void)fourier_stiffness(1.0, {-amp * std::cos(th0)}, {-amp * std::sin(th0)});
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Contains("θ = 1.2345"));
  }
  // The same with 1 - 1e-6: positive everywhere, accepted.
  const double ok = 1 - 1e-6;
  CHECK_NOTHROW(fourier_stiffness(1.0, {-ok * std::cos(th0)}, {-ok * std::sin(th0)}));
  // A high harmonic dipping below zero at narrow spots.
  REQUIRE_THROWS_AS(fourier_stiffness(1.0, {0.5, 0, 0, 0, 0, 0, 0, 0, 0, 0.6}, {}),
                    std::invalid_argument);
}

TEST_CASE("a Fourier stiffness rejects a non-positive mean and non-finite coefficients",
          "[excitation][stiffness]") {
  REQUIRE_THROWS_WITH(fourier_stiffness(0, {}, {}), Contains("got 0 N/m"));
  REQUIRE_THROWS_WITH(fourier_stiffness(-5, {}, {}), Contains("got -5 N/m"));
  REQUIRE_THROWS_AS(fourier_stiffness(std::nan(""), {}, {}), std::invalid_argument);
  REQUIRE_THROWS_WITH(fourier_stiffness(1e8, {0, INFINITY}, {}),
                      Contains("cos coefficient of harmonic 2"));
  REQUIRE_THROWS_WITH(fourier_stiffness(1e8, {}, {std::nan("")}),
                      Contains("sin coefficient of harmonic 1"));
}

TEST_CASE("a tabulated stiffness interpolates linearly and wraps around the period",
          "[excitation][stiffness]") {
  // Triangle: 1e8 at 0, 3e8 at pi, back to 1e8 at 2 pi through the wrap segment.
  const auto k = tabulated_stiffness({0, kPi}, {1e8, 3e8});
  CHECK(k->value(0) == Approx(1e8));
  CHECK(k->value(kPi / 2) == Approx(2e8));
  CHECK(k->value(kPi) == Approx(3e8));
  CHECK(k->value(1.5 * kPi) == Approx(2e8));  // wrap segment
  CHECK(k->value(-0.5 * kPi) == Approx(2e8));
  CHECK(k->value(2 * kPi + 0.25 * kPi) == Approx(1.5e8));
  CHECK(k->value(-1e-17) == Approx(1e8));
  CHECK(k->value(2 * kPi) == Approx(1e8));
  CHECK(k->value(-20 * kPi + 0.75 * kPi) == Approx(2.5e8));
  CHECK_THAT(k->describe(), Contains("2 points"));

  // Non-uniform table starting after 0: theta = 0.2 lies on the wrap segment from
  // (4, 2e8) to (0.5 + 2 pi, 1e8).
  const auto u = tabulated_stiffness({0.5, 2.0, 4.0}, {1e8, 3e8, 2e8});
  CHECK(u->value(1.25) == Approx(2e8));  // halfway from 0.5 to 2
  CHECK(u->value(3.0) == Approx(2.5e8));
  const double wrap_len = 0.5 + 2 * kPi - 4.0;
  CHECK(u->value(0.2) == Approx(2e8 - 1e8 * (0.2 + 2 * kPi - 4.0) / wrap_len));
  CHECK(u->value(5.0) == Approx(2e8 - 1e8 * (5.0 - 4.0) / wrap_len));
}

TEST_CASE("the mean of a tabulated stiffness is the exact integral of the periodic table",
          "[excitation][stiffness]") {
  // Triangle 1e8 -> 3e8 -> 1e8: mean 2e8 whatever the peak position.
  CHECK(tabulated_stiffness({0, kPi}, {1e8, 3e8})->mean() == Approx(2e8).epsilon(1e-14));
  CHECK(tabulated_stiffness({0, 0.5}, {1e8, 3e8})->mean() == Approx(2e8).epsilon(1e-14));
  // Non-uniform table: compare with fine midpoint quadrature of value().
  const auto u = tabulated_stiffness({0.5, 2.0, 4.0}, {1e8, 3e8, 2e8});
  const double by_hand = (1.5 * 2e8 + 2.0 * 2.5e8 + (0.5 + 2 * kPi - 4.0) * 1.5e8) / (2 * kPi);
  CHECK(u->mean() == Approx(by_hand).epsilon(1e-14));
  CHECK(quadrature_mean(*u, 200000) == Approx(u->mean()).epsilon(1e-8));
}

TEST_CASE("a tabulated stiffness rejects bad tables with the offending values",
          "[excitation][stiffness]") {
  REQUIRE_THROWS_WITH(tabulated_stiffness({0, 1, 2}, {1, 2}), Contains("3 angles and 2"));
  REQUIRE_THROWS_WITH(tabulated_stiffness({0}, {1}), Contains("at least 2 points"));
  REQUIRE_THROWS_WITH(tabulated_stiffness({0, 2, 1}, {1, 2, 3}),
                      Contains("angle 3 = 1 rad follows 2 rad"));
  REQUIRE_THROWS_WITH(tabulated_stiffness({0, 1, 1}, {1, 2, 3}), Contains("increase strictly"));
  REQUIRE_THROWS_WITH(tabulated_stiffness({-0.1, 1}, {1, 2}), Contains("got -0.1"));
  REQUIRE_THROWS_WITH(tabulated_stiffness({0, 2 * kPi}, {1, 2}), Contains("[0, 2 pi)"));
  REQUIRE_THROWS_WITH(tabulated_stiffness({0, 1}, {1, 0}), Contains("value 2 must be positive"));
  REQUIRE_THROWS_AS(tabulated_stiffness({0, 1}, {1, std::nan("")}), std::invalid_argument);
}

TEST_CASE("a contact-ratio stiffness has exactly the requested mean", "[excitation][stiffness]") {
  for (double eps : {1.0, 1.3, 1.6, 1.62, 2.45}) {
    INFO("eps = " << eps);
    const auto k = contact_ratio_stiffness(3.5e8, eps, 0, 3);
    CHECK(k->mean() == 3.5e8);
    CHECK(quadrature_mean(*k, 64) == Approx(3.5e8).epsilon(1e-13));
  }
}

TEST_CASE("with many harmonics the contact-ratio series approaches the rectangular wave",
          "[excitation][stiffness]") {
  const double km = 4e8, eps = 1.6, f = 0.6;
  const double k_pair = km / eps;
  const auto k = contact_ratio_stiffness(km, eps, 0, 200);
  // Mid 2-pair zone (theta in [0, 2 pi f)) and mid 1-pair zone.
  CHECK(k->value(kPi * f) == Approx(2 * k_pair).epsilon(0.02));
  CHECK(k->value(2 * kPi * f + kPi * (1 - f)) == Approx(k_pair).epsilon(0.02));
  // Away from the jumps the whole zone is within 2 %.
  for (double x = 0.1; x < 2 * kPi * f - 0.1; x += 0.05)
    CHECK(k->value(x) == Approx(2 * k_pair).epsilon(0.02));
  for (double x = 2 * kPi * f + 0.1; x < 2 * kPi - 0.1; x += 0.05)
    CHECK(k->value(x) == Approx(k_pair).epsilon(0.02));
}

TEST_CASE("for contact ratio 1.6 the stiffness exceeds its mean for about 60 % of the period",
          "[excitation][stiffness]") {
  CHECK(fraction_above_mean(*contact_ratio_stiffness(4e8, 1.6, 0, 200)) ==
        Approx(0.6).margin(0.01));
  // Truncated at 3 harmonics the crossings of the mean shift (about 0.56 here).
  CHECK(fraction_above_mean(*contact_ratio_stiffness(4e8, 1.6, 0, 3)) == Approx(0.6).margin(0.05));
  CHECK(fraction_above_mean(*contact_ratio_stiffness(4e8, 1.3, 0, 200)) ==
        Approx(0.3).margin(0.01));
}

TEST_CASE("three harmonics give a 7-term Fourier series: the mean, 3 cosines and 3 sines",
          "[excitation][stiffness]") {
  const double km = 4e8, eps = 1.62;
  const FourierCoefficients c = contact_ratio_coefficients(km, eps, 0, 3);
  CHECK(c.term_count() == 7);
  CHECK(c.cos_terms.size() == 3);
  CHECK(c.sin_terms.size() == 3);
  CHECK(c.mean == km);

  // Coefficients against direct numerical integration of the rectangular wave
  // k_pair (1 + [theta < 2 pi 0.62]) (midpoint rule, 2e5 points).
  const double k_pair = km / eps;
  const int n = 200000;
  for (int j = 1; j <= 3; ++j) {
    double a = 0, b = 0;
    for (int i = 0; i < n; ++i) {
      const double th = 2 * kPi * (i + 0.5) / n;
      const double wave = k_pair * (1 + (th < 2 * kPi * 0.62 ? 1 : 0));
      a += wave * std::cos(j * th) / n * 2;  // (1/pi) int = 2 * mean
      b += wave * std::sin(j * th) / n * 2;
    }
    INFO("harmonic " << j);
    CHECK(c.cos_terms[j - 1] == Approx(a).margin(1e-4 * km));
    CHECK(c.sin_terms[j - 1] == Approx(b).margin(1e-4 * km));
  }

  // The stiffness itself holds nothing above harmonic 3 (discrete Fourier transform of value()).
  const auto k = contact_ratio_stiffness(km, eps, 0, 3);
  const int m = 64;
  for (int j = 0; j < m / 2; ++j) {
    double re = 0, im = 0;
    for (int i = 0; i < m; ++i) {
      const double th = 2 * kPi * i / m;
      re += k->value(th) * std::cos(j * th) * 2 / m;
      im += k->value(th) * std::sin(j * th) * 2 / m;
    }
    INFO("harmonic " << j);
    if (j == 0)
      CHECK(re / 2 == Approx(km).epsilon(1e-13));
    else if (j <= 3)
      CHECK(std::hypot(re, im) > 1e-3 * km);
    else
      CHECK(std::hypot(re, im) < 1e-9 * km);
  }
}

TEST_CASE("a contact-ratio stiffness describes its pair zones", "[excitation][stiffness]") {
  CHECK(contact_ratio_stiffness(4e8, 1.62, 0, 3)->describe() ==
        "contact ratio 1.62: 2 pairs for 62 % of the period, Fourier order 3");
  CHECK(contact_ratio_stiffness(4e8, 2.35, 0, 5)->describe() ==
        "contact ratio 2.35: 3 pairs for 35 % of the period, Fourier order 5");
  CHECK(contact_ratio_stiffness(4e8, 2.0, 0, 3)->describe() ==
        "contact ratio 2.00: 2 pairs throughout, Fourier order 3");
  // A whole contact ratio is a constant stiffness.
  const auto k = contact_ratio_stiffness(4e8, 2.0, 0, 3);
  for (double x : {0.0, 1.0, 2.5, 6.0}) CHECK(k->value(x) == Approx(4e8).epsilon(1e-15));
}

TEST_CASE("a contact-ratio stiffness rejects invalid parameters", "[excitation][stiffness]") {
  REQUIRE_THROWS_WITH(contact_ratio_stiffness(4e8, 0.9, 0, 3),
                      Contains("at least 1") && Contains("(got 0.9)"));
  REQUIRE_THROWS_WITH(contact_ratio_stiffness(0, 1.6, 0, 3), Contains("got 0 N/m"));
  REQUIRE_THROWS_WITH(contact_ratio_stiffness(4e8, 1.6, 0, -1), Contains("got -1"));
  REQUIRE_THROWS_AS(contact_ratio_stiffness(4e8, std::nan(""), 0, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(contact_ratio_stiffness(4e8, INFINITY, 0, 3), std::invalid_argument);
  // The overlap ratio: non-negative and finite.
  REQUIRE_THROWS_WITH(contact_ratio_stiffness(4e8, 1.6, -0.2, 3),
                      Contains("overlap ratio") && Contains("(got -0.2)"));
  REQUIRE_THROWS_AS(contact_ratio_stiffness(4e8, 1.6, std::nan(""), 3), std::invalid_argument);
  REQUIRE_THROWS_AS(contact_ratio_stiffness(4e8, 1.6, INFINITY, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(contact_ratio_coefficients(4e8, 1.6, -1e-12, 3), std::invalid_argument);
  CHECK_NOTHROW(contact_ratio_stiffness(4e8, 1.0, 0.0, 3));
  // Order 0: just the mean.
  CHECK(contact_ratio_stiffness(4e8, 1.6, 0, 0)->value(0.3) == 4e8);
}

TEST_CASE("with no overlap the contact-line stiffness is the spur rectangular-wave series exactly",
          "[excitation][stiffness][helical]") {
  // The spur formula: a_j = k_pair sin(2 pi j f) / (j pi), b_j = 2 k_pair sin^2(j pi f) / (j pi).
  for (double eps : {1.0, 1.3, 1.557, 1.62, 2.45}) {
    INFO("eps_alpha = " << eps);
    const double km = 3.7e8, f = eps - std::floor(eps), k_pair = km / eps;
    const FourierCoefficients c = contact_ratio_coefficients(km, eps, 0.0, 12);
    REQUIRE(c.cos_terms.size() == 12);
    REQUIRE(c.sin_terms.size() == 12);
    CHECK(c.mean == km);
    for (int j = 1; j <= 12; ++j) {
      const double s = std::sin(j * kPi * f);
      CHECK(c.cos_terms[j - 1] == k_pair * std::sin(2 * kPi * j * f) / (j * kPi));
      CHECK(c.sin_terms[j - 1] == k_pair * 2 * s * s / (j * kPi));
    }
  }
}

TEST_CASE("a whole overlap ratio gives a constant contact-line length and stiffness",
          "[excitation][stiffness][helical]") {
  const double km = 4e8;
  for (double eps_a : {1.0, 1.35, 1.62, 2.45})
    for (double eps_b : {1.0, 2.0, 3.0})
      for (int h : {3, 200}) {
        INFO("eps_alpha = " << eps_a << ", eps_beta = " << eps_b << ", harmonics " << h);
        const FourierCoefficients c = contact_ratio_coefficients(km, eps_a, eps_b, h);
        for (int j = 1; j <= h; ++j) {
          CHECK(std::abs(c.cos_terms[j - 1]) <= 1e-12 * km);
          CHECK(std::abs(c.sin_terms[j - 1]) <= 1e-12 * km);
        }
        const auto k = contact_ratio_stiffness(km, eps_a, eps_b, h);
        for (double x : {0.0, 0.4, 1.7, 3.1, 4.4, 6.0})
          CHECK(std::abs(k->value(x) - km) <= 1e-12 * km);
      }
  // The geometric model agrees: a whole number of base pitches of overlap keeps the total
  // contact-line length constant.
  for (double x : {0.1, 1.3, 2.9, 5.2})
    CHECK(contact_line_stiffness(km, 1.62, 1.0, x) == Approx(km).epsilon(1e-3));
}

TEST_CASE("the contact-line stiffness keeps the mean for any overlap ratio",
          "[excitation][stiffness][helical]") {
  for (double eps_a : {1.0, 1.3, 1.62, 2.45})
    for (double eps_b : {0.0, 0.1, 0.5, 0.94, 1.7, 2.3}) {
      INFO("eps_alpha = " << eps_a << ", eps_beta = " << eps_b);
      const auto k = contact_ratio_stiffness(3.5e8, eps_a, eps_b, 3);
      CHECK(k->mean() == 3.5e8);
      CHECK(quadrature_mean(*k, 64) == Approx(3.5e8).epsilon(1e-13));
    }
  // The geometric mean contact-line length is eps_alpha b / cos beta_b.
  double s = 0;
  const int n = 256;
  for (int i = 0; i < n; ++i)
    s += contact_line_stiffness(3.5e8, 1.62, 0.94, 2 * kPi * (i + 0.5) / n, 4000);
  CHECK(s / n == Approx(3.5e8).epsilon(1e-3));
}

TEST_CASE("the contact-line series agrees with the contact-line length in the plane of action",
          "[excitation][stiffness][helical]") {
  // Independent: the total contact-line length by quadrature across the face (20000 points), the
  // series with 200 harmonics. For eps_beta > 0 the length is continuous and piecewise linear in
  // theta, so its series converges like 1/j^2 (no Gibbs); the truncation error is below
  // 2 k_pair / (pi^2 eps_beta H), about 1.5e-3 k_pair for eps_beta = 0.35, H = 200.
  const double km = 4e8;
  struct Pair {
    double eps_a, eps_b;
  };
  for (Pair p : {Pair{1.62, 0.94}, Pair{1.3, 0.35}, Pair{1.557, 0.5}, Pair{2.45, 1.7},
                 Pair{1.0, 0.6}, Pair{1.9, 2.25}}) {
    INFO("eps_alpha = " << p.eps_a << ", eps_beta = " << p.eps_b);
    const auto k = contact_ratio_stiffness(km, p.eps_a, p.eps_b, 200);
    for (double x : {0.0, 0.3, 1.1, 2.0, 2.7, 3.5, 4.2, 5.0, 5.9}) {
      INFO("theta = " << x);
      CHECK(k->value(x) ==
            Approx(contact_line_stiffness(km, p.eps_a, p.eps_b, x)).margin(3e-3 * km));
    }
  }
}

TEST_CASE("the low harmonics of the contact-line length are those of the 3-term series",
          "[excitation][stiffness][helical]") {
  // Fourier coefficients of the geometric contact-line stiffness by midpoint quadrature in theta
  // (1024 points, 4000 across the face) against the truncated series' coefficients.
  const double km = 4e8;
  struct Pair {
    double eps_a, eps_b;
  };
  for (Pair p : {Pair{1.62, 0.94}, Pair{1.3, 0.35}, Pair{1.557, 1.23}, Pair{2.45, 0.5}}) {
    INFO("eps_alpha = " << p.eps_a << ", eps_beta = " << p.eps_b);
    const FourierCoefficients c = contact_ratio_coefficients(km, p.eps_a, p.eps_b, 3);
    const int n = 1024;
    std::vector<double> kg(n);
    for (int i = 0; i < n; ++i)
      kg[i] = contact_line_stiffness(km, p.eps_a, p.eps_b, 2 * kPi * (i + 0.5) / n, 4000);
    double mean = 0;
    for (double v : kg) mean += v / n;
    CHECK(mean == Approx(km).epsilon(1e-3));
    for (int j = 1; j <= 3; ++j) {
      double a = 0, b = 0;
      for (int i = 0; i < n; ++i) {
        const double th = 2 * kPi * (i + 0.5) / n;
        a += 2 * kg[i] * std::cos(j * th) / n;
        b += 2 * kg[i] * std::sin(j * th) / n;
      }
      INFO("harmonic " << j);
      CHECK(c.cos_terms[j - 1] == Approx(a).margin(1e-3 * km));
      CHECK(c.sin_terms[j - 1] == Approx(b).margin(1e-3 * km));
    }
  }
  // Hand value: eps_alpha 1.5, eps_beta 0.5 -> a_1 = 0, b_1 = 2 k_pair / pi times
  // sinc(pi / 2) = 2 / pi, i.e. b_1 = 4 k_pair / pi^2 with k_pair = km / 1.5.
  const FourierCoefficients h = contact_ratio_coefficients(km, 1.5, 0.5, 1);
  CHECK(std::abs(h.cos_terms[0]) < 1e-12 * km);
  CHECK(h.sin_terms[0] == Approx(4 * (km / 1.5) / (kPi * kPi)).epsilon(1e-14));
}

TEST_CASE("a helical contact-line stiffness describes both contact ratios",
          "[excitation][stiffness][helical]") {
  CHECK(contact_ratio_stiffness(4e8, 1.62, 0.94, 3)->describe() ==
        "contact lines: eps_alpha 1.62, eps_beta 0.94, Fourier order 3");
  CHECK(contact_ratio_stiffness(4e8, 2.0, 1.0, 5)->describe() ==
        "contact lines: eps_alpha 2.00, eps_beta 1.00, Fourier order 5");
}
