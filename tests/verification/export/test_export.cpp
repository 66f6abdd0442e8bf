// Requirement: `hygear export` writes M, K and the mesh coupling vectors in Matrix Market form
// such that an outside tool recovers the model: the exported pencil has Lin & Parker's
// frequencies, and K minus sum_m k_m g_m g_m^T leaves only the supports (no mesh terms).
#include <unistd.h>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analyses/export_matrices.hpp"
#include "support/case_text.hpp"
#include "support/matrix_market_reader.hpp"

using namespace hygear;
using hygear::test::read_mtx;
namespace fs = std::filesystem;

namespace {}  // namespace

TEST_CASE("exported matrices reproduce the model outside HyGear", "[export]") {
  const fs::path dir = fs::temp_directory_path() / ("hygear-export-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  io::Case c = io::read_case(test::source_path("cases/lin-parker-1999"));
  GearSystem system(std::move(c.model));
  const nlohmann::json j = export_matrices(system, dir.string());
  CHECK(j["dofs"] == 18);

  const Mat M = read_mtx((dir / "M.mtx").string()), K = read_mtx((dir / "K.mtx").string());
  REQUIRE(K.rows() == 18);
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(K, M);
  const Vec f = es.eigenvalues().cwiseMax(0).cwiseSqrt() / (2 * M_PI);
  CHECK(f(1) == Approx(743.2).epsilon(5e-4));
  CHECK(f(2) == Approx(743.2).epsilon(5e-4));
  CHECK(f(17) == Approx(11775.3).epsilon(5e-4));

  // K - sum k g g^T: only bearings remain, so the sun's rotation (no torsional support, touched
  // only by meshes) has an empty row.
  Mat supports = K;
  std::ifstream meshes((dir / "meshes.csv").string());
  std::string row;
  std::getline(meshes, row);
  int count = 0;
  while (std::getline(meshes, row)) {
    std::vector<std::string> cells;
    std::stringstream ss(row);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() == 6);
    const Mat g = read_mtx((dir / cells[3]).string());
    supports -= std::stod(cells[4]) * g * g.transpose();
    ++count;
  }
  CHECK(count == 6);
  std::ifstream map((dir / "dof_map.csv").string());
  std::getline(map, row);
  int sun_rz = -1;
  while (std::getline(map, row))
    if (row.find(",sun,rz,") != std::string::npos) sun_rz = std::stoi(row.substr(0, row.find(',')));
  REQUIRE(sun_rz >= 0);
  CHECK(supports.row(sun_rz).norm() <= 1e-9 * K.norm());
  CHECK(K.row(sun_rz).norm() > 0);
  fs::remove_all(dir);
}
