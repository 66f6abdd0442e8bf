#include "assembly/plane_stress.hpp"

#include <cmath>
#include <stdexcept>

namespace hygear {

namespace {

using Mat2 = Eigen::Matrix2d;

// Corner signs of the bilinear shape functions N_i = (1 + xi xi_i)(1 + eta eta_i) / 4.
constexpr double kXi[4] = {-1, 1, 1, -1};
constexpr double kEta[4] = {-1, -1, 1, 1};

// dN/dxi (row 0) and dN/deta (row 1) at (xi, eta).
Eigen::Matrix<double, 2, 4> shape_derivatives(double xi, double eta) {
  Eigen::Matrix<double, 2, 4> d;
  for (int i = 0; i < 4; ++i) {
    d(0, i) = 0.25 * kXi[i] * (1 + eta * kEta[i]);
    d(1, i) = 0.25 * kEta[i] * (1 + xi * kXi[i]);
  }
  return d;
}

Eigen::Matrix3d elasticity(const PlaneStressMaterial& m) {
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  Eigen::Matrix3d D;
  D << 1, nu, 0, nu, 1, 0, 0, 0, (1 - nu) / 2;
  return E / (1 - nu * nu) * D;
}

}  // namespace

PlaneStressPoint plane_stress_centre(const Eigen::Matrix<double, 4, 2>& x,
                                     const PlaneStressMaterial& material,
                                     const Eigen::Matrix<double, 8, 1>& u) {
  const Eigen::Matrix<double, 2, 4> dN = shape_derivatives(0, 0);
  const Eigen::Matrix<double, 2, 4> dNx = (dN * x).inverse() * dN;
  PlaneStressPoint p;
  p.strain.setZero();
  for (int i = 0; i < 4; ++i) {
    p.strain(0) += dNx(0, i) * u(2 * i);
    p.strain(1) += dNx(1, i) * u(2 * i + 1);
    p.strain(2) += dNx(1, i) * u(2 * i) + dNx(0, i) * u(2 * i + 1);
  }
  p.stress = elasticity(material) * p.strain;
  return p;
}

QuadMatrices plane_stress_quad(const Eigen::Matrix<double, 4, 2>& x, const PlaneStressMaterial& m) {
  if (!(m.youngs_modulus > 0) || !(m.thickness > 0) || !(m.density >= 0) ||
      !(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    throw std::invalid_argument("plane_stress_quad: invalid material");
  const double t = m.thickness;
  const Eigen::Matrix3d D = elasticity(m);
  const Mat2 J0 = shape_derivatives(0, 0) * x;
  const double det0 = J0.determinant();
  if (!(det0 > 0)) throw std::invalid_argument("plane_stress_quad: inverted element");
  const Mat2 J0inv = J0.inverse();
  Mat8 Kcc = Mat8::Zero();
  Eigen::Matrix<double, 8, 4> Kci = Eigen::Matrix<double, 8, 4>::Zero();
  Eigen::Matrix4d Kii = Eigen::Matrix4d::Zero();
  QuadMatrices q;
  q.M.setZero();
  const double g = 1 / std::sqrt(3.0);
  for (const double xi : {-g, g})
    for (const double eta : {-g, g}) {
      const Eigen::Matrix<double, 2, 4> dN = shape_derivatives(xi, eta);
      const Mat2 J = dN * x;
      const double det = J.determinant();
      if (!(det > 0)) throw std::invalid_argument("plane_stress_quad: non-positive Jacobian");
      const Eigen::Matrix<double, 2, 4> dNx = J.inverse() * dN;  // d/dx, d/dy
      Eigen::Matrix<double, 3, 8> Bc = Eigen::Matrix<double, 3, 8>::Zero();
      for (int i = 0; i < 4; ++i) {
        Bc(0, 2 * i) = dNx(0, i);
        Bc(1, 2 * i + 1) = dNx(1, i);
        Bc(2, 2 * i) = dNx(1, i), Bc(2, 2 * i + 1) = dNx(0, i);
      }
      // Incompatible modes P1 = 1 - xi^2, P2 = 1 - eta^2 for u and for v (Taylor: J0, det0/det).
      Eigen::Matrix<double, 2, 2> dP;
      dP << -2 * xi, 0, 0, -2 * eta;  // rows d/dxi, d/deta; columns P1, P2
      const Eigen::Matrix<double, 2, 2> dPx = (det0 / det) * (J0inv * dP);
      Eigen::Matrix<double, 3, 4> Bi = Eigen::Matrix<double, 3, 4>::Zero();
      for (int k = 0; k < 2; ++k) {
        Bi(0, k) = dPx(0, k);
        Bi(1, 2 + k) = dPx(1, k);
        Bi(2, k) = dPx(1, k), Bi(2, 2 + k) = dPx(0, k);
      }
      const double w = det * t;  // Gauss weights are 1
      Kcc += w * Bc.transpose() * D * Bc;
      Kci += w * Bc.transpose() * D * Bi;
      Kii += w * Bi.transpose() * D * Bi;
      Eigen::Vector4d N;
      for (int i = 0; i < 4; ++i) N(i) = 0.25 * (1 + xi * kXi[i]) * (1 + eta * kEta[i]);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double mij = m.density * w * N(i) * N(j);
          q.M(2 * i, 2 * j) += mij;
          q.M(2 * i + 1, 2 * j + 1) += mij;
        }
    }
  q.K = Kcc - Kci * Kii.ldlt().solve(Kci.transpose());
  q.K = 0.5 * (q.K + q.K.transpose()).eval();
  return q;
}

SolidMatrices plane_stress_matrices(const SolidMesh& mesh, const std::vector<int>& cells,
                                    const PlaneStressMaterial& material) {
  return assemble_cells<2, 4>(
      mesh, cells, CellType::Quad4,
      [&](const Eigen::Matrix<double, 4, 2>& x) { return plane_stress_quad(x, material); });
}

}  // namespace hygear
