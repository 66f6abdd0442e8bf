#include "assembly/ring_beam.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace hygear {

namespace {

// 4-point Gauss-Legendre on [0, 1]: exact to degree 7 (v^2 is degree 6).
constexpr double kGaussX[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                               0.9305681557970263};
constexpr double kGaussW[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                               0.1739274225687269};

double shear_parameter(const RingSection& s, double length) {
  if (!s.shear) return 0.0;
  return 12 * s.youngs_modulus * s.inertia /
         (s.shear_factor * s.shear_modulus() * s.area * length * length);
}

}  // namespace

void timoshenko_shape(double xi, double length, double phi, double v[4], double psi[4]) {
  const double L = length, d = 1 / (1 + phi), x2 = xi * xi, x3 = x2 * xi;
  v[0] = d * (1 - 3 * x2 + 2 * x3 + phi * (1 - xi));
  v[1] = d * L * (xi - 2 * x2 + x3 + 0.5 * phi * (xi - x2));
  v[2] = d * (3 * x2 - 2 * x3 + phi * xi);
  v[3] = d * L * (-x2 + x3 - 0.5 * phi * (xi - x2));
  psi[0] = d * 6 / L * (x2 - xi);
  psi[1] = d * (1 - 4 * xi + 3 * x2 + phi * (1 - xi));
  psi[2] = d * 6 / L * (xi - x2);
  psi[3] = d * (-2 * xi + 3 * x2 + phi * xi);
}

BeamElementMatrices planar_timoshenko_element(const RingSection& s, double length) {
  if (!(length > 0) || !(s.area > 0) || !(s.inertia > 0) || !(s.youngs_modulus > 0) ||
      !(s.density >= 0) || (s.shear && !(s.shear_factor > 0)))
    throw std::invalid_argument("planar_timoshenko_element: invalid section or length");
  const double L = length, phi = shear_parameter(s, L);
  const double EA = s.youngs_modulus * s.area, EI = s.youngs_modulus * s.inertia;
  const double kGA = s.shear ? s.shear_factor * s.shear_modulus() * s.area : 0.0;
  const double rhoA = s.density * s.area + s.added_mass_per_length;
  const double rhoI = s.rotary_inertia ? s.density * s.inertia + s.added_inertia_per_length : 0.0;
  BeamElementMatrices e;
  e.K.setZero(), e.M.setZero();
  const int bend[4] = {1, 2, 4, 5}, axial[2] = {0, 3};
  for (int g = 0; g < 4; ++g) {
    const double xi = kGaussX[g], w = kGaussW[g] * L;
    double v[4], psi[4], dv[4], dpsi[4];
    timoshenko_shape(xi, L, phi, v, psi);
    // Derivatives d/dx by a central difference would lose digits: differentiate exactly.
    const double d = 1 / (1 + phi), x2 = xi * xi;
    dv[0] = d * (-6 * xi + 6 * x2 - phi) / L;
    dv[1] = d * (1 - 4 * xi + 3 * x2 + 0.5 * phi * (1 - 2 * xi));
    dv[2] = d * (6 * xi - 6 * x2 + phi) / L;
    dv[3] = d * (-2 * xi + 3 * x2 - 0.5 * phi * (1 - 2 * xi));
    dpsi[0] = d * 6 / (L * L) * (2 * xi - 1);
    dpsi[1] = d * (-4 + 6 * xi - phi) / L;
    dpsi[2] = d * 6 / (L * L) * (1 - 2 * xi);
    dpsi[3] = d * (-2 + 6 * xi + phi) / L;
    const double ux[2] = {1 - xi, xi}, dux[2] = {-1 / L, 1 / L};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        e.K(axial[i], axial[j]) += w * EA * dux[i] * dux[j];
        e.M(axial[i], axial[j]) += w * rhoA * ux[i] * ux[j];
      }
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        e.K(bend[i], bend[j]) +=
            w * (EI * dpsi[i] * dpsi[j] + kGA * (dv[i] - psi[i]) * (dv[j] - psi[j]));
        e.M(bend[i], bend[j]) += w * (rhoA * v[i] * v[j] + rhoI * psi[i] * psi[j]);
      }
  }
  return e;
}

double ring_node_angle(const RingMesh& ring, int j) {
  return ring.first_node_angle + 2 * kPi * j / ring.elements;
}

RingMatrices ring_matrices(const RingMesh& ring) {
  const int N = ring.elements;
  if (N < 3 || !(ring.radius > 0)) throw std::invalid_argument("ring_matrices: invalid ring");
  const double L = 2 * ring.radius * std::sin(kPi / N);  // chord
  const BeamElementMatrices loc = planar_timoshenko_element(ring.section, L);
  std::vector<Triplet> tk, tm;
  tk.reserve(static_cast<std::size_t>(36 * N)), tm.reserve(static_cast<std::size_t>(36 * N));
  for (int e = 0; e < N; ++e) {
    const int a = e, b = (e + 1) % N;
    const double ta = ring_node_angle(ring, a), tb = ring_node_angle(ring, e + 1);
    // Element axis (chord a -> b) and its normal z x axis.
    const double cx = std::cos(tb) - std::cos(ta), cy = std::sin(tb) - std::sin(ta);
    const double cn = std::hypot(cx, cy), ex = cx / cn, ey = cy / cn, nx = -ey, ny = ex;
    // [ux, uy, rz]_local = T [w, u, psi]_node: w along e_r, u along e_t.
    Mat6 T = Mat6::Zero();
    const double th[2] = {ta, tb};
    for (int k = 0; k < 2; ++k) {
      const double rx = std::cos(th[k]), ry = std::sin(th[k]), tx = -ry, ty = rx;
      T(3 * k, 3 * k) = rx * ex + ry * ey, T(3 * k, 3 * k + 1) = tx * ex + ty * ey;
      T(3 * k + 1, 3 * k) = rx * nx + ry * ny, T(3 * k + 1, 3 * k + 1) = tx * nx + ty * ny;
      T(3 * k + 2, 3 * k + 2) = 1;
    }
    const Mat6 Kg = T.transpose() * loc.K * T, Mg = T.transpose() * loc.M * T;
    const int dof[6] = {3 * a, 3 * a + 1, 3 * a + 2, 3 * b, 3 * b + 1, 3 * b + 2};
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        tk.emplace_back(dof[i], dof[j], Kg(i, j));
        tm.emplace_back(dof[i], dof[j], Mg(i, j));
      }
  }
  RingMatrices r;
  r.K.resize(3 * N, 3 * N), r.M.resize(3 * N, 3 * N);
  r.K.setFromTriplets(tk.begin(), tk.end());
  r.M.setFromTriplets(tm.begin(), tm.end());
  r.K.makeCompressed(), r.M.makeCompressed();
  return r;
}

}  // namespace hygear
