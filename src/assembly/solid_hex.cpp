#include "assembly/solid_hex.hpp"

#include <cmath>
#include <stdexcept>

namespace hygear {

namespace {

constexpr double kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
constexpr double kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
constexpr double kZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

// dN/d(xi, eta, zeta) (rows) of the trilinear shape functions at a point.
Eigen::Matrix<double, 3, 8> shape_derivatives(double xi, double eta, double zeta) {
  Eigen::Matrix<double, 3, 8> d;
  for (int i = 0; i < 8; ++i) {
    d(0, i) = 0.125 * kXi[i] * (1 + eta * kEta[i]) * (1 + zeta * kZeta[i]);
    d(1, i) = 0.125 * kEta[i] * (1 + xi * kXi[i]) * (1 + zeta * kZeta[i]);
    d(2, i) = 0.125 * kZeta[i] * (1 + xi * kXi[i]) * (1 + eta * kEta[i]);
  }
  return d;
}

// Strain rows (xx, yy, zz, xy, yz, zx) of a displacement component with gradient g, for the
// component c (0 x, 1 y, 2 z), into column col of B.
template <class B>
void strain_column(B& b, int col, int c, const Eigen::Vector3d& g) {
  b(c, col) = g(c);
  if (c == 0) b(3, col) = g(1), b(5, col) = g(2);
  if (c == 1) b(3, col) = g(0), b(4, col) = g(2);
  if (c == 2) b(4, col) = g(1), b(5, col) = g(0);
}

Eigen::Matrix<double, 6, 6> elasticity(const SolidMaterial& m) {
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) D(i, j) = lambda;
    D(i, i) += 2 * mu;
    D(3 + i, 3 + i) = mu;
  }
  return D;
}

}  // namespace

double von_mises(const Eigen::Matrix<double, 6, 1>& s) {
  const double d =
      (s(0) - s(1)) * (s(0) - s(1)) + (s(1) - s(2)) * (s(1) - s(2)) + (s(2) - s(0)) * (s(2) - s(0));
  return std::sqrt(0.5 * d + 3 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

SolidPoint solid_hex_centre(const Eigen::Matrix<double, 8, 3>& x, const SolidMaterial& material,
                            const Eigen::Matrix<double, 24, 1>& u) {
  const Eigen::Matrix<double, 3, 8> dN = shape_derivatives(0, 0, 0);
  const Eigen::Matrix<double, 3, 8> dNx = (dN * x).inverse() * dN;
  Eigen::Matrix<double, 6, 24> B = Eigen::Matrix<double, 6, 24>::Zero();
  for (int i = 0; i < 8; ++i)
    for (int c = 0; c < 3; ++c) strain_column(B, 3 * i + c, c, dNx.col(i));
  SolidPoint p;
  p.strain = B * u;
  p.stress = elasticity(material) * p.strain;
  return p;
}

HexMatrices solid_hex(const Eigen::Matrix<double, 8, 3>& x, const SolidMaterial& m) {
  if (!(m.youngs_modulus > 0) || !(m.density >= 0) ||
      !(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    throw std::invalid_argument("solid_hex: invalid material");
  const Eigen::Matrix<double, 6, 6> D = elasticity(m);
  const Eigen::Matrix3d J0 = shape_derivatives(0, 0, 0) * x;
  const double det0 = J0.determinant();
  if (!(det0 > 0)) throw std::invalid_argument("solid_hex: inverted element");
  const Eigen::Matrix3d J0inv = J0.inverse();
  Mat24 Kcc = Mat24::Zero();
  Eigen::Matrix<double, 24, 9> Kci = Eigen::Matrix<double, 24, 9>::Zero();
  Eigen::Matrix<double, 9, 9> Kii = Eigen::Matrix<double, 9, 9>::Zero();
  HexMatrices h;
  h.M.setZero();
  const double g = 1 / std::sqrt(3.0);
  for (const double xi : {-g, g})
    for (const double eta : {-g, g})
      for (const double zeta : {-g, g}) {
        const Eigen::Matrix<double, 3, 8> dN = shape_derivatives(xi, eta, zeta);
        const Eigen::Matrix3d J = dN * x;
        const double det = J.determinant();
        if (!(det > 0)) throw std::invalid_argument("solid_hex: non-positive Jacobian");
        const Eigen::Matrix<double, 3, 8> dNx = J.inverse() * dN;
        Eigen::Matrix<double, 6, 24> Bc = Eigen::Matrix<double, 6, 24>::Zero();
        for (int i = 0; i < 8; ++i)
          for (int c = 0; c < 3; ++c) strain_column(Bc, 3 * i + c, c, dNx.col(i));
        // Bubbles P_k = 1 - (natural coordinate k)^2: d/dnatural = -2 s_k e_k.
        const Eigen::Vector3d s(xi, eta, zeta);
        Eigen::Matrix<double, 6, 9> Bi = Eigen::Matrix<double, 6, 9>::Zero();
        for (int k = 0; k < 3; ++k) {
          Eigen::Vector3d dP = Eigen::Vector3d::Zero();
          dP(k) = -2 * s(k);
          const Eigen::Vector3d gx = (det0 / det) * (J0inv * dP);
          for (int c = 0; c < 3; ++c) strain_column(Bi, 3 * k + c, c, gx);
        }
        Kcc += det * Bc.transpose() * D * Bc;
        Kci += det * Bc.transpose() * D * Bi;
        Kii += det * Bi.transpose() * D * Bi;
        Eigen::Matrix<double, 8, 1> N;
        for (int i = 0; i < 8; ++i)
          N(i) = 0.125 * (1 + xi * kXi[i]) * (1 + eta * kEta[i]) * (1 + zeta * kZeta[i]);
        for (int i = 0; i < 8; ++i)
          for (int j = 0; j < 8; ++j)
            for (int c = 0; c < 3; ++c) h.M(3 * i + c, 3 * j + c) += m.density * det * N(i) * N(j);
      }
  h.K = Kcc - Kci * Kii.ldlt().solve(Kci.transpose());
  h.K = 0.5 * (h.K + h.K.transpose()).eval();
  return h;
}

SolidMatrices solid_matrices(const SolidMesh& mesh, const std::vector<int>& cells,
                             const SolidMaterial& material) {
  return assemble_cells<3, 8>(
      mesh, cells, CellType::Hex8,
      [&](const Eigen::Matrix<double, 8, 3>& x) { return solid_hex(x, material); });
}

}  // namespace hygear
