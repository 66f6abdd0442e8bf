// FusedProduct (src/assembly/fused_product.hpp): r = base + M a + C v + K u row by row equals
// Eigen's products, for a non-symmetric pattern, with a diagonal and with a full mass matrix;
// mismatched patterns are refused.
#include <catch2/catch.hpp>
#include <random>
#include <stdexcept>
#include <vector>

#include "assembly/fused_product.hpp"

using namespace hygear;

namespace {

// Values on one random non-symmetric pattern (every diagonal entry present); m_off scales the
// off-diagonal values of M (0: M is diagonal, stored on the shared pattern).
void random_matrices(int n, unsigned seed, double m_off, SpMat& M, SpMat& C, SpMat& K) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> col(0, n - 1);
  std::vector<Triplet> tm, tc, tk;
  auto add = [&](int i, int j) {
    tm.emplace_back(i, j, i == j ? 2.0 + u(rng) : m_off * u(rng));
    tc.emplace_back(i, j, u(rng));
    tk.emplace_back(i, j, u(rng));
  };
  for (int i = 0; i < n; ++i) {
    add(i, i);
    for (int e = 0; e < 3; ++e) add(i, col(rng));
  }
  for (SpMat* A : {&M, &C, &K}) A->resize(n, n);
  M.setFromTriplets(tm.begin(), tm.end());
  C.setFromTriplets(tc.begin(), tc.end());
  K.setFromTriplets(tk.begin(), tk.end());
  for (SpMat* A : {&M, &C, &K}) A->makeCompressed();
}

Vec random_vector(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec x(n);
  for (int i = 0; i < n; ++i) x(i) = u(rng);
  return x;
}

}  // namespace

TEST_CASE("the row-wise fused product equals M a + C v + K u", "[assembly]") {
  const int n = 500;
  for (const double m_off : {0.0, 0.3}) {
    SpMat M, C, K;
    random_matrices(n, 5, m_off, M, C, K);
    const FusedProduct product(M, C, K);
    CHECK(product.size() == n);
    CHECK(product.mass_is_diagonal() == (m_off == 0.0));
    std::mt19937 rng(9);
    const Vec base = random_vector(n, rng), u = random_vector(n, rng), v = random_vector(n, rng),
              a = random_vector(n, rng);
    Vec r;
    product.apply(base, u, v, a, r);
    const Vec ref = base + M * a + C * v + K * u;
    INFO("off-diagonal mass scale " << m_off);
    CHECK((r - ref).norm() <= 1e-14 * ref.norm());
  }
}

TEST_CASE("the fused product refuses matrices on different patterns", "[assembly]") {
  SpMat M, C, K;
  random_matrices(50, 1, 0.0, M, C, K);
  SpMat K2, unused1, unused2;
  random_matrices(50, 2, 0.0, unused1, unused2, K2);
  CHECK_THROWS_AS(FusedProduct(M, C, K2), std::invalid_argument);
  const SpMat transposed = SpMat(K.transpose());  // the non-symmetric pattern, transposed
  CHECK_THROWS_AS(FusedProduct(M, C, transposed), std::invalid_argument);
  const SpMat rectangular(50, 49);
  CHECK_THROWS_AS(FusedProduct(rectangular, rectangular, rectangular), std::invalid_argument);
}
