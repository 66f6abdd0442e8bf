// The plane-stress QM6 quadrilateral (src/assembly/plane_stress.hpp): rigid-body modes, the
// patch test on a distorted element, pure bending exact on a rectangle; and a plain annulus
// meshed by meshes/make_ring_mesh.py whose free in-plane modes approach the Timoshenko ring of
// the same rectangular section (tests/support/ring_theory.hpp) as the mesh is refined.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "assembly/plane_stress.hpp"
#include "modal/generalized_eigen.hpp"
#include "support/ring_mesh_script.hpp"
#include "support/ring_theory.hpp"

using namespace hygear;

namespace {

PlaneStressMaterial steel(double thickness) {
  return {200e9, 0.3, 8000, thickness};
}

Eigen::Matrix<double, 4, 2> corners(std::initializer_list<double> xy) {
  Eigen::Matrix<double, 4, 2> x;
  auto it = xy.begin();
  for (int i = 0; i < 4; ++i) x(i, 0) = *it++, x(i, 1) = *it++;
  return x;
}

}  // namespace

TEST_CASE("the QM6 element: rigid-body modes, patch test, exact pure bending", "[ring][plane]") {
  const PlaneStressMaterial mat = steel(0.02);
  const Eigen::Matrix<double, 4, 2> distorted = corners({0, 0, 2.0, 0.3, 1.7, 1.6, -0.2, 1.1});
  const QuadMatrices q = plane_stress_quad(distorted, mat);
  const Eigen::SelfAdjointEigenSolver<Mat8> es(q.K);
  CHECK(std::abs(es.eigenvalues()(2)) <= 1e-10 * es.eigenvalues()(7));
  CHECK(es.eigenvalues()(3) > 1e-4 * es.eigenvalues()(7));
  // Patch test: a linear field's energy is exact on the distorted element.
  const double E = mat.youngs_modulus, nu = mat.poisson_ratio;
  const double ex = 1e-3, ey = -4e-4, gxy = 7e-4;
  Eigen::Matrix<double, 8, 1> u;
  for (int i = 0; i < 4; ++i) {
    const double x = distorted(i, 0), y = distorted(i, 1);
    u(2 * i) = 0.1 + ex * x + 0.5 * gxy * y, u(2 * i + 1) = -0.2 + ey * y + 0.5 * gxy * x;
  }
  double area = 0;
  for (int i = 0; i < 4; ++i)
    area +=
        distorted(i, 0) * distorted((i + 1) % 4, 1) - distorted((i + 1) % 4, 0) * distorted(i, 1);
  area *= 0.5;
  const double density = E / (1 - nu * nu) * (ex * ex + 2 * nu * ex * ey + ey * ey) / 2 +
                         E / (2 * (1 + nu)) * gxy * gxy / 2;
  CHECK(0.5 * u.dot(q.K * u) == Approx(density * area * mat.thickness).epsilon(1e-10));
  // Pure bending of a rectangle [-a, a] x [-b, b]: u = k x y, v = -k (x^2 + nu y^2) / 2,
  // sigma_x = E k y, energy E k^2 t (2a) (2b^3/3) / 2, exact with the incompatible modes.
  const double a = 0.3, b = 0.05, k = 1e-3;
  const Eigen::Matrix<double, 4, 2> rect = corners({-a, -b, a, -b, a, b, -a, b});
  const QuadMatrices r = plane_stress_quad(rect, mat);
  for (int i = 0; i < 4; ++i) {
    const double x = rect(i, 0), y = rect(i, 1);
    u(2 * i) = k * x * y, u(2 * i + 1) = -k * (x * x + nu * y * y) / 2;
  }
  CHECK(0.5 * u.dot(r.K * u) ==
        Approx(0.5 * E * k * k * mat.thickness * 2 * a * 2 * b * b * b / 3).epsilon(1e-12));
  // Mass: a translation carries rho t A.
  Eigen::Matrix<double, 8, 1> tx = Eigen::Matrix<double, 8, 1>::Zero();
  for (int i = 0; i < 4; ++i) tx(2 * i) = 1;
  CHECK(tx.dot(q.M * tx) == Approx(mat.density * mat.thickness * area).epsilon(1e-12));
}

TEST_CASE("a plane-stress annulus converges to the Timoshenko ring of its section",
          "[ring][plane][gmsh]") {
  test::RingMeshScript script;
  // The NAFEMS ring's square section of equal area: t = b = sqrt(pi) d / 2.
  const double side = std::sqrt(kPi) * 0.05;
  const RingMesh beam = test::nafems_ring(144, true);
  std::vector<std::vector<double>> err;
  for (const double size : {0.04, 0.02}) {
    io::GmshRequirements req;
    req.dimension = 2;
    req.groups = {{"rim", 2}};
    const SolidMesh mesh = script.mesh(
        "--annulus 1.0 " + std::to_string(side) + " --size " + std::to_string(size), req);
    const SolidMatrices s = plane_stress_matrices(mesh, mesh.group("rim")->cells, steel(side));
    modal::EigenOptions o;
    o.method = modal::EigenMethod::ShiftInvert;
    o.count = 11;
    const modal::EigenResult e = modal::solve_generalized(s.K, s.M, o);
    std::vector<double> row;
    for (int n = 2; n <= 5; ++n) {
      const double f = std::sqrt(e.omega2(3 + 2 * (n - 2))) / (2 * kPi);
      row.push_back(f / test::ring_flexural_hz(beam, n) - 1);
    }
    err.push_back(row);
  }
  for (int n = 2; n <= 5; ++n) {
    INFO("n = " << n << ": relative to the Timoshenko ring " << err[0][n - 2] << " (size 0.04), "
                << err[1][n - 2] << " (0.02)");
    // Measured: +0.19 % (n = 2) to +0.30 % (n = 5) at size 0.02, falling with the size: the
    // continuum's curvature effects above the beam theory (notes: solids +0.2 % at R/d = 10).
    CHECK(err[1][n - 2] > 0);
    CHECK(err[1][n - 2] < 4e-3);
    CHECK(err[1][n - 2] < err[0][n - 2]);
  }
}
