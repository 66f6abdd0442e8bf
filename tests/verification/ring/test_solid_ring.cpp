// The incompatible-mode hexahedron (src/assembly/solid_hex.hpp): six rigid-body modes, the
// patch test on a distorted element, pure bending of a box exact; and a 3-D annulus (the
// meshes/make_ring_mesh.py annulus extruded over the face width) whose in-plane modes lie just
// above the Timoshenko ring of its square section (shared/notes/fe-ring.md: solids about
// +0.2 % for R/d = 10).
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "assembly/solid_hex.hpp"
#include "modal/generalized_eigen.hpp"
#include "support/ring_mesh_script.hpp"
#include "support/ring_theory.hpp"

using namespace hygear;

namespace {

const SolidMaterial kSteel{200e9, 0.3, 8000};

Eigen::Matrix<double, 8, 3> box(double a, double b, double c) {
  Eigen::Matrix<double, 8, 3> x;
  const double s[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  for (int i = 0; i < 8; ++i) x.row(i) << s[i][0] * a, s[i][1] * b, s[i][2] * c;
  return x;
}

}  // namespace

TEST_CASE("the incompatible-mode hexahedron: rigid modes, patch test, exact pure bending",
          "[ring][solid]") {
  Eigen::Matrix<double, 8, 3> x = box(1.0, 0.7, 0.5);
  x.row(2) += Eigen::RowVector3d(0.2, 0.1, -0.05);  // distorted
  x.row(4) += Eigen::RowVector3d(-0.1, 0.05, 0.1);
  const HexMatrices h = solid_hex(x, kSteel);
  const Eigen::SelfAdjointEigenSolver<Mat24> es(h.K);
  CHECK(std::abs(es.eigenvalues()(5)) <= 1e-10 * es.eigenvalues()(23));
  CHECK(es.eigenvalues()(6) > 1e-4 * es.eigenvalues()(23));
  // Patch test: a linear field's energy is exact on the distorted element (volume by the
  // energy of a unit hydrostatic... here directly: 1/2 eps . D eps times the volume).
  const double E = kSteel.youngs_modulus, nu = kSteel.poisson_ratio;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const Eigen::Matrix3d grad =
      (Eigen::Matrix3d() << 1e-3, 2e-4, -3e-4, 5e-4, -6e-4, 1e-4, 0, 3e-4, 8e-4).finished();
  const Eigen::Matrix3d eps = 0.5 * (grad + grad.transpose());
  const double density =
      0.5 * lambda * eps.trace() * eps.trace() + mu * (eps.array().square()).sum();
  Eigen::Matrix<double, 24, 1> u, ones = Eigen::Matrix<double, 24, 1>::Zero();
  for (int i = 0; i < 8; ++i) u.segment<3>(3 * i) = grad * x.row(i).transpose();
  for (int i = 0; i < 8; ++i) ones(3 * i) = 1;
  const double volume = ones.dot(h.M * ones) / kSteel.density;  // the mass of a translation
  CHECK(0.5 * u.dot(h.K * u) == Approx(density * volume).epsilon(1e-10));
  // Pure bending of a box about z: u = k x y, v = -k (x^2 + nu (y^2 - z^2)) / 2, w = -nu k y z,
  // sigma_x = E k y: energy E k^2 (2a)(2c)(2b^3/3) / 2.
  const double a = 0.4, b = 0.06, c = 0.05, k = 1e-3;
  const Eigen::Matrix<double, 8, 3> bx = box(a, b, c);
  const HexMatrices hb = solid_hex(bx, kSteel);
  for (int i = 0; i < 8; ++i) {
    const double X = bx(i, 0), Y = bx(i, 1), Z = bx(i, 2);
    u.segment<3>(3 * i) << k * X * Y, -k * (X * X + nu * (Y * Y - Z * Z)) / 2, -nu * k * Y * Z;
  }
  CHECK(0.5 * u.dot(hb.K * u) ==
        Approx(0.5 * E * k * k * 2 * a * 2 * c * 2 * b * b * b / 3).epsilon(1e-10));
}

TEST_CASE("a solid annulus lies just above the Timoshenko ring of its section",
          "[ring][solid][gmsh]") {
  test::RingMeshScript script;
  const double side = std::sqrt(kPi) * 0.05;  // the NAFEMS square section of equal area
  const RingMesh beam = test::nafems_ring(144, true);
  std::vector<std::vector<double>> err;  // per mesh, per n = 2..5
  for (const auto& [size, layers] : std::vector<std::pair<double, int>>{{0.09, 1}, {0.06, 1}}) {
    io::GmshRequirements req;
    req.dimension = 3;
    req.groups = {{"rim", 3}};
    const SolidMesh mesh = script.mesh(
        "--annulus 1.0 " + std::to_string(side) + " --size " + std::to_string(size) +
            " --dim 3 --face-width " + std::to_string(side) + " --layers " + std::to_string(layers),
        req);
    const SolidMatrices s = solid_matrices(mesh, mesh.group("rim")->cells, kSteel);
    modal::EigenOptions o;
    o.method = modal::EigenMethod::ShiftInvert;
    o.count = 24;
    const modal::EigenResult e = modal::solve_generalized(s.K, s.M, o);
    // In-plane modes: (almost) no z motion; six rigid-body modes first.
    std::vector<double> in_plane;
    for (int i = 6; i < o.count; ++i) {
      double z = 0, all = 0;
      for (Eigen::Index d = 0; d < e.modes.rows(); ++d) {
        const double m2 = e.modes(d, i) * e.modes(d, i);
        all += m2;
        if (d % 3 == 2) z += m2;
      }
      if (z < 0.05 * all) in_plane.push_back(std::sqrt(e.omega2(i)) / (2 * kPi));
    }
    REQUIRE(in_plane.size() >= 8);
    std::vector<double> row;
    for (int n = 2; n <= 5; ++n) {
      const double f1 = in_plane[2 * (n - 2)], f2 = in_plane[2 * (n - 2) + 1];
      INFO("size " << size << ", n = " << n << ": " << f1 << ", " << f2 << " Hz");
      if (err.size() == 1) CHECK(std::abs(f2 - f1) < 5e-3 * f1);  // a pair (split by the mesh)
      row.push_back(0.5 * (f1 + f2) / test::ring_flexural_hz(beam, n) - 1);
    }
    err.push_back(row);
  }
  for (int n = 2; n <= 5; ++n) {
    // Measured: +0.42 % (n = 2) to +0.74 % (n = 5) at size 0.06 m, one layer (subdivided:
    // 0.03 m, two layers), +0.83 ... +1.40 % at 0.09 m, +0.28 ... +0.49 % at 0.04 m and two
    // layers (not run here: 2.5 min under the sanitizers): falling with the mesh towards the
    // continuum's +0.2 % of the notes.
    INFO("n = " << n << ": " << err[0][n - 2] << " (coarse), " << err[1][n - 2] << " (finer)");
    CHECK(err[1][n - 2] > 0);
    CHECK(err[1][n - 2] < 1e-2);
    CHECK(err[1][n - 2] < err[0][n - 2]);
  }
}
