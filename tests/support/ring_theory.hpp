#pragma once
// In-plane free vibration of a complete circular ring with Timoshenko kinematics (extensible,
// shear, rotary inertia), the reference for the FE ring (doc/theory.md §14, derivation there).
// With w = W cos n theta, u = U sin n theta, psi = Psi sin n theta and
//   lambda = omega^2 rho A R^4 / (E I),  alpha = I / (A R^2),  s = E / (kappa G),
// the energies give one 3 x 3 eigenproblem per harmonic n whose determinant is the cubic
//   c3 lambda^3 + c2 lambda^2 + c1 lambda + c0 = 0,
//   c3 = -alpha^3 q s,
//   c2 = alpha + alpha^2 [q (n^2 s + n^2 + s + 1) + n^2 s],
//   c1 = -(n^2 + 1) - alpha [n^4 (1 + q + s) + n^2 (s + 1 - 2 q) + q],
//   c0 = n^2 (n^2 - 1)^2,
// q = 1 with rotary inertia, 0 without; s = 0 is shear rigid (Euler-Bernoulli, extensible).
// alpha -> 0: lambda_0 = n^2 (n^2 - 1)^2 / (n^2 + 1), the thin inextensional ring.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/types.hpp"
#include "model/ring_fe.hpp"

namespace hygear::test {

struct RingTheory {
  double alpha, s, q;  ///< I/(A R^2), E/(kappa G) (0: shear rigid), rotary inertia 1 or 0
  double scale;        ///< E I / (rho A R^4) [1/s^2]
};

inline RingTheory ring_theory(const RingMesh& r) {
  const RingSection& c = r.section;
  return {c.inertia / (c.area * r.radius * r.radius),
          c.shear ? c.youngs_modulus / (c.shear_factor * c.shear_modulus()) : 0.0,
          c.rotary_inertia ? 1.0 : 0.0,
          c.youngs_modulus * c.inertia / (c.density * c.area * std::pow(r.radius, 4))};
}

/// The cubic's coefficients c0..c3 for harmonic n.
inline std::vector<double> ring_cubic(const RingTheory& t, int n) {
  const double a = t.alpha, s = t.s, q = t.q, n2 = double(n) * n, n4 = n2 * n2;
  return {n2 * (n2 - 1) * (n2 - 1), -(n2 + 1) - a * (n4 * (1 + q + s) + n2 * (s + 1 - 2 * q) + q),
          a + a * a * (q * (n2 * s + n2 + s + 1) + n2 * s), -a * a * a * q * s};
}

/// Positive real roots lambda of the cubic (or the quadratic when c3 = 0), ascending.
inline std::vector<double> ring_lambdas(const RingTheory& t, int n) {
  std::vector<double> c = ring_cubic(t, n);
  while (!c.empty() && c.back() == 0) c.pop_back();
  const int deg = static_cast<int>(c.size()) - 1;
  Mat companion = Mat::Zero(deg, deg);
  for (int i = 0; i < deg; ++i) companion(0, i) = -c[deg - 1 - i] / c[deg];
  for (int i = 1; i < deg; ++i) companion(i, i - 1) = 1;
  const Eigen::EigenSolver<Mat> es(companion);
  std::vector<double> roots;
  for (int i = 0; i < deg; ++i)
    if (std::abs(es.eigenvalues()(i).imag()) <= 1e-9 * std::abs(es.eigenvalues()(i)) &&
        es.eigenvalues()(i).real() > 0)
      roots.push_back(es.eigenvalues()(i).real());
  std::sort(roots.begin(), roots.end());
  return roots;
}

/// The 3 x 3 stiffness and mass of harmonic n from the energies (amplitudes W, U, Psi); a
/// shear-rigid section gets kappa G A = 1e6 E A.
inline void harmonic_matrices(const RingMesh& r, int n, Mat& K, Mat& M) {
  const RingSection& s = r.section;
  const double R = r.radius, EA = s.youngs_modulus * s.area, EI = s.youngs_modulus * s.inertia;
  const double kGA = s.shear ? s.shear_factor * s.shear_modulus() * s.area : 1e6 * EA;
  K.resize(3, 3);
  K << EA / (R * R) + n * n * kGA / (R * R), n * EA / (R * R) + n * kGA / (R * R), -n * kGA / R,
      n * EA / (R * R) + n * kGA / (R * R), n * n * EA / (R * R) + kGA / (R * R), -kGA / R,
      -n * kGA / R, -kGA / R, n * n * EI / (R * R) + kGA;
  M = Mat::Zero(3, 3);
  M(0, 0) = M(1, 1) = s.density * s.area;
  M(2, 2) = s.rotary_inertia ? s.density * s.inertia : 0.0;
}

/// The flexural (lowest) frequency of harmonic n [Hz].
inline double ring_flexural_hz(const RingMesh& r, int n) {
  const RingTheory t = ring_theory(r);
  return std::sqrt(ring_lambdas(t, n).front() * t.scale) / (2 * kPi);
}

/// The NAFEMS free ring (R = 1 m, solid circular section d = 0.1 m, steel), or the square
/// section of equal area.
inline RingMesh nafems_ring(int elements, bool square = false) {
  RingMesh r;
  r.radius = 1.0;
  r.elements = elements;
  RingSection& s = r.section;
  const double d = 0.1;
  s.area = kPi * d * d / 4;
  s.inertia = square ? s.area * s.area / 12 : kPi * std::pow(d, 4) / 64;
  s.youngs_modulus = 200e9;
  s.poisson_ratio = 0.3;
  s.density = 8000;
  s.shear_factor = square ? cowper_rectangle(0.3) : cowper_circle(0.3);
  return r;
}

}  // namespace hygear::test
