// The FE ring (src/assembly/ring_beam.hpp) against the analytic free ring
// (tests/support/ring_theory.hpp, doc/theory.md §14): the theory's cubic against the energy
// eigenproblem it comes from and against published values, the element against the closed-form
// Timoshenko stiffness, and the ring's frequencies converging at second order over 72 / 144 /
// 288 elements to the extensible Euler-Bernoulli ring and to the Timoshenko ring.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "assembly/ring_beam.hpp"
#include "modal/generalized_eigen.hpp"
#include "support/ring_theory.hpp"

using namespace hygear;
using test::nafems_ring;
using test::ring_flexural_hz;

namespace {

// FE frequencies [Hz] of the free ring, ascending (3 rigid-body modes first).
std::vector<double> fe_frequencies(const RingMesh& r, int count) {
  const RingMatrices m = ring_matrices(r);
  modal::EigenOptions o;  // the lowest modes only (shift-invert Lanczos, sparse factor)
  o.method = modal::EigenMethod::ShiftInvert;
  o.count = count;
  o.tolerance = 1e-13;
  const modal::EigenResult e = modal::solve_generalized(m.K, m.M, o);
  std::vector<double> f;
  for (int i = 0; i < count; ++i) f.push_back(std::sqrt(e.omega2(i)) / (2 * kPi));
  return f;
}

RingMesh variant(int elements, bool square, bool timoshenko) {
  RingMesh r = nafems_ring(elements, square);
  r.section.shear = r.section.rotary_inertia = timoshenko;
  return r;
}

}  // namespace

TEST_CASE("the ring cubic is the determinant of the harmonic's energy eigenproblem", "[ring]") {
  for (const bool square : {false, true})
    for (const bool timoshenko : {false, true})
      for (int n = 2; n <= 6; ++n) {
        const RingMesh r = variant(72, square, timoshenko);
        if (!timoshenko) continue;  // the 3 x 3 form needs a finite shear stiffness and rho I > 0
        Mat K, M;
        test::harmonic_matrices(r, n, K, M);
        const Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(K, M);
        const test::RingTheory t = test::ring_theory(r);
        const std::vector<double> lambdas = test::ring_lambdas(t, n);
        REQUIRE(lambdas.size() == 3);
        for (int i = 0; i < 3; ++i) {
          INFO("square " << square << ", n = " << n << ", root " << i);
          CHECK(lambdas[i] * t.scale == Approx(es.eigenvalues()(i)).epsilon(1e-9));
        }
      }
  // The shear-rigid ring without rotary inertia: a quadratic, the 2 x 2 problem on (W, U).
  const RingMesh eb = variant(72, false, false);
  for (int n = 2; n <= 6; ++n) {
    const RingSection& s = eb.section;
    const double EA = s.youngs_modulus * s.area, EI = s.youngs_modulus * s.inertia;
    Mat K(2, 2);
    K << EA + EI * n * n * n * n, n * EA + EI * n * n * n, n * EA + EI * n * n * n,
        n * n * EA + EI * n * n;  // R = 1
    const Eigen::SelfAdjointEigenSolver<Mat> es(K / (s.density * s.area));
    const test::RingTheory t = test::ring_theory(eb);
    CHECK(test::ring_lambdas(t, n).front() * t.scale == Approx(es.eigenvalues()(0)).epsilon(1e-9));
  }
}

TEST_CASE("the ring theory reproduces the published NAFEMS ring frequencies", "[ring]") {
  // Extensible Euler-Bernoulli (shear and rotary inertia off), circular section.
  const double eb[] = {53.339, 150.834, 289.183, 467.645};
  // Timoshenko ring, square section of equal area (Cowper's factor for a rectangle).
  const double square[] = {54.333, 152.669, 290.121, 463.979};
  // Thin inextensional ring (NAFEMS "theory"): lambda_0 = n^2 (n^2 - 1)^2 / (n^2 + 1).
  const double thin[] = {53.382, 150.988, 289.506, 468.193};
  const RingMesh circle = variant(72, false, false), sq = variant(72, true, true);
  const test::RingTheory t = test::ring_theory(circle);
  for (int n = 2; n <= 5; ++n) {
    INFO("n = " << n);
    CHECK(ring_flexural_hz(circle, n) == Approx(eb[n - 2]).margin(6e-4));
    CHECK(ring_flexural_hz(sq, n) == Approx(square[n - 2]).margin(6e-4));
    const double lambda0 = n * n * (n * n - 1.0) * (n * n - 1.0) / (n * n + 1.0);
    CHECK(std::sqrt(lambda0 * t.scale) / (2 * kPi) == Approx(thin[n - 2]).margin(6e-4));
    // The cubic's alpha -> 0 limit is the thin ring.
    test::RingTheory slender = t;
    slender.alpha = 1e-10;
    CHECK(test::ring_lambdas(slender, n).front() == Approx(lambda0).epsilon(1e-8));
  }
}

TEST_CASE("the planar element's stiffness is the closed-form Timoshenko beam", "[ring]") {
  const RingMesh r = variant(72, false, true);
  const RingSection& s = r.section;
  const double L = 0.09;
  const BeamElementMatrices e = planar_timoshenko_element(s, L);
  const double EI = s.youngs_modulus * s.inertia, EA = s.youngs_modulus * s.area;
  const double phi = 12 * EI / (s.shear_factor * s.shear_modulus() * s.area * L * L);
  // Przemieniecki (1968) eq 5.116, planar part, DOFs (uy1, rz1, uy2, rz2).
  Mat kb(4, 4);
  kb << 12, 6 * L, -12, 6 * L, 6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L, -12, -6 * L, 12,
      -6 * L, 6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L;
  kb *= EI / ((1 + phi) * L * L * L);
  const int bend[4] = {1, 2, 4, 5};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) CHECK(e.K(bend[i], bend[j]) == Approx(kb(i, j)).epsilon(1e-12));
  CHECK(e.K(0, 0) == Approx(EA / L).epsilon(1e-13));
  CHECK(e.K(0, 3) == Approx(-EA / L).epsilon(1e-13));
  // Three rigid-body motions of the element cost nothing; the mass of a translation is m.
  const Eigen::SelfAdjointEigenSolver<Mat> es(Mat(e.K));
  CHECK(std::abs(es.eigenvalues()(2)) <= 1e-9 * es.eigenvalues()(5));
  CHECK(es.eigenvalues()(3) > 1e-6 * es.eigenvalues()(5));
  Eigen::Matrix<double, 6, 1> tx, ty;
  tx << 1, 0, 0, 1, 0, 0;
  ty << 0, 1, 0, 0, 1, 0;
  const double mass = s.density * s.area * L;
  CHECK(tx.dot(e.M * tx) == Approx(mass).epsilon(1e-13));
  CHECK(ty.dot(e.M * ty) == Approx(mass).epsilon(1e-13));
  // Euler-Bernoulli (phi = 0): the Hermite beam, no shear energy.
  RingSection rigid = s;
  rigid.shear = false;
  const BeamElementMatrices h = planar_timoshenko_element(rigid, L);
  CHECK(h.K(2, 2) == Approx(4 * EI / L).epsilon(1e-12));
  CHECK(h.K(2, 5) == Approx(2 * EI / L).epsilon(1e-12));
}

TEST_CASE("rigid translations and the rigid rotation of the FE ring cost no strain energy",
          "[ring]") {
  const RingMesh r = variant(144, false, true);
  const RingMatrices m = ring_matrices(r);
  const int n = r.elements;
  Vec tx(3 * n), ty(3 * n), rot(3 * n);
  for (int j = 0; j < n; ++j) {
    const double t = ring_node_angle(r, j);
    tx.segment<3>(3 * j) << std::cos(t), -std::sin(t), 0;  // w, u, psi of a unit x motion
    ty.segment<3>(3 * j) << std::sin(t), std::cos(t), 0;
    rot.segment<3>(3 * j) << 0, r.radius, 1;  // a unit rotation turns the sections too
  }
  const double scale = Mat(m.K).cwiseAbs().maxCoeff();
  for (const Vec* v : {&tx, &ty, &rot}) CHECK((m.K * *v).norm() <= 1e-12 * scale * v->norm());
  // ... and the mass of a translation is the ring's mass (chords: 2 N R sin(pi / N) long).
  const double mass = r.section.density * r.section.area * 2 * n * r.radius * std::sin(kPi / n);
  CHECK(tx.dot(m.M * tx) == Approx(mass).epsilon(1e-12));
}

TEST_CASE("the FE free ring converges at second order to the analytic ring", "[ring]") {
  // (shear off, rotary off: the extensible Euler-Bernoulli ring; on: the Timoshenko ring)
  for (const bool square : {false, true})
    for (const bool timoshenko : {false, true}) {
      std::vector<std::vector<double>> err;  // per mesh, per n = 2..5
      for (const int elements : {72, 144, 288}) {
        const RingMesh r = variant(elements, square, timoshenko);
        const std::vector<double> f = fe_frequencies(r, 11);
        // two translations, one rotation: zero up to the dense solver's round-off (eps times the
        // highest, thickness-shear, eigenvalue), and exactly in K's products below
        for (int i = 0; i < 3; ++i) CHECK(f[i] < 1e-3 * f[3]);
        std::vector<double> e;
        for (int n = 2; n <= 5; ++n) {
          const double a = f[3 + 2 * (n - 2)], b = f[4 + 2 * (n - 2)];
          CHECK(std::abs(a - b) <= 1e-7 * a);  // the free ring's pairs stay degenerate
          e.push_back(std::abs(a / ring_flexural_hz(r, n) - 1));
        }
        err.push_back(e);
      }
      for (int n = 2; n <= 5; ++n) {
        const double r1 = std::log2(err[0][n - 2] / err[1][n - 2]);
        const double r2 = std::log2(err[1][n - 2] / err[2][n - 2]);
        INFO("square " << square << ", Timoshenko " << timoshenko << ", n = " << n << ": errors "
                       << err[0][n - 2] << ", " << err[1][n - 2] << ", " << err[2][n - 2]
                       << "; observed orders " << r1 << ", " << r2);
        CHECK(r1 == Approx(2.0).margin(0.1));
        CHECK(r2 == Approx(2.0).margin(0.1));
        CHECK(err[2][n - 2] < 2e-4);
      }
    }
}
