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
    // d/dx of the shape functions above.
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

namespace {

// The element's chord frame and the node-to-local transformation [u_x, u_y, r_z] = T [w, u, psi].
struct ElementFrame {
  double ex, ey, nx, ny, length;
  Mat6 T;
};

ElementFrame element_frame(const RingMesh& ring, int e) {
  const double ta = ring_node_angle(ring, e), tb = ring_node_angle(ring, e + 1);
  ElementFrame f;
  const double cx = ring.radius * (std::cos(tb) - std::cos(ta));
  const double cy = ring.radius * (std::sin(tb) - std::sin(ta));
  f.length = std::hypot(cx, cy);
  f.ex = cx / f.length, f.ey = cy / f.length, f.nx = -f.ey, f.ny = f.ex;  // axis, z x axis
  f.T = Mat6::Zero();
  const double th[2] = {ta, tb};
  for (int k = 0; k < 2; ++k) {
    const double rx = std::cos(th[k]), ry = std::sin(th[k]), tx = -ry, ty = rx;
    f.T(3 * k, 3 * k) = rx * f.ex + ry * f.ey, f.T(3 * k, 3 * k + 1) = tx * f.ex + ty * f.ey;
    f.T(3 * k + 1, 3 * k) = rx * f.nx + ry * f.ny,
                       f.T(3 * k + 1, 3 * k + 1) = tx * f.nx + ty * f.ny;
    f.T(3 * k + 2, 3 * k + 2) = 1;
  }
  return f;
}

}  // namespace

RingPoint ring_point(const RingMesh& ring, double theta) {
  const int N = ring.elements;
  double t = (theta - ring.first_node_angle) / (2 * kPi) * N;  // in elements from node 0
  t -= N * std::floor(t / N);
  RingPoint p;
  p.theta = theta;
  p.element = std::min(static_cast<int>(t), N - 1);
  p.xi = t - p.element;
  const int a = p.element, b = (p.element + 1) % N;
  const int dofs[6] = {3 * a, 3 * a + 1, 3 * a + 2, 3 * b, 3 * b + 1, 3 * b + 2};
  std::copy(dofs, dofs + 6, p.dofs);
  const ElementFrame f = element_frame(ring, p.element);
  double v[4], psi[4];
  timoshenko_shape(p.xi, f.length, shear_parameter(ring.section, f.length), v, psi);
  // Local rows: u_x = (1 - xi) q0 + xi q3; u_y = v . (q1, q2, q4, q5); r_z = psi . (same).
  Eigen::Matrix<double, 6, 1> ux = Eigen::Matrix<double, 6, 1>::Zero(), uy = ux, rz = ux;
  ux(0) = 1 - p.xi, ux(3) = p.xi;
  const int bend[4] = {1, 2, 4, 5};
  for (int i = 0; i < 4; ++i) uy(bend[i]) = v[i], rz(bend[i]) = psi[i];
  // The point's displacement d = u_x e_x + u_y n in the polar frame at theta.
  const double rx = std::cos(theta), ry = std::sin(theta), tx = -ry, ty = rx;
  const Eigen::Matrix<double, 6, 1> radial_local =
      (f.ex * rx + f.ey * ry) * ux + (f.nx * rx + f.ny * ry) * uy;
  const Eigen::Matrix<double, 6, 1> tangential_local =
      (f.ex * tx + f.ey * ty) * ux + (f.nx * tx + f.ny * ty) * uy;
  p.radial = f.T.transpose() * radial_local;
  p.tangential = f.T.transpose() * tangential_local;
  p.rotation = f.T.transpose() * rz;
  return p;
}

Eigen::Matrix<double, 6, 1> ring_contact_row(const RingMesh& ring, const RingPoint& p,
                                             double contact_radius, double nx, double ny) {
  const double rx = std::cos(p.theta), ry = std::sin(p.theta);
  const double n_r = nx * rx + ny * ry, n_t = -nx * ry + ny * rx;
  return n_r * p.radial + n_t * (p.tangential + (contact_radius - ring.radius) * p.rotation);
}

double ring_bubble_compliance(const RingMesh& ring, const RingPoint& p, double radial,
                              double tangential) {
  const ElementFrame f = element_frame(ring, p.element);
  const double theta = p.theta;
  const double rx = std::cos(theta), ry = std::sin(theta);
  const double dx = radial * rx - tangential * ry, dy = radial * ry + tangential * rx;
  const double de = dx * f.ex + dy * f.ey, dn = dx * f.nx + dy * f.ny;
  const RingSection& s = ring.section;
  const double L = f.length, a = p.xi, b = 1 - p.xi;
  double transverse = a * a * a * b * b * b * L * L * L / (3 * s.youngs_modulus * s.inertia);
  if (s.shear) transverse += a * b * L / (s.shear_factor * s.shear_modulus() * s.area);
  const double axial = a * b * L / (s.youngs_modulus * s.area);
  return dn * dn * transverse + de * de * axial;
}

void add_ring_support(const RingMesh& ring, double theta, double k_radial, double k_tangential,
                      SpMat& K) {
  const RingPoint p = ring_point(ring, theta);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      K.coeffRef(p.dofs[i], p.dofs[j]) +=
          k_radial * p.radial(i) * p.radial(j) + k_tangential * p.tangential(i) * p.tangential(j);
}

RingMatrices ring_matrices(const RingMesh& ring) {
  const int N = ring.elements;
  if (N < 3 || !(ring.radius > 0)) throw std::invalid_argument("ring_matrices: invalid ring");
  const BeamElementMatrices loc =
      planar_timoshenko_element(ring.section, element_frame(ring, 0).length);  // equal chords
  std::vector<Triplet> tk, tm;
  tk.reserve(static_cast<std::size_t>(36 * N)), tm.reserve(static_cast<std::size_t>(36 * N));
  for (int e = 0; e < N; ++e) {
    const int a = e, b = (e + 1) % N;
    const Mat6& T = element_frame(ring, e).T;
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
