// linsolve::is_symmetric (src/linsolve/matrix_checks.hpp), the check before every CHOLMOD
// factorisation: entry against mirror within a tolerance relative to the largest entry,
// missing mirrors, explicit zeros, uncompressed storage.
#include <catch2/catch.hpp>

#include <vector>

#include "linsolve/matrix_checks.hpp"

using hygear::SpMat;
using hygear::Triplet;

namespace {

SpMat from(int n, const std::vector<Triplet>& t) {
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace

TEST_CASE("is_symmetric compares every entry with its mirror", "[linsolve]") {
  using hygear::linsolve::is_symmetric;
  const std::vector<Triplet> sym = {{0, 0, 4},  {1, 1, 5},   {2, 2, 6},  {0, 2, -1},
                                    {2, 0, -1}, {1, 2, 0.5}, {2, 1, 0.5}};
  CHECK(is_symmetric(from(3, sym)));
  CHECK(is_symmetric(SpMat(4, 4)));  // empty
  SECTION("an unequal pair") {
    std::vector<Triplet> t = sym;
    t.emplace_back(2, 1, 1e-3);  // (2, 1) = 0.501
    CHECK_FALSE(is_symmetric(from(3, t)));
    CHECK(is_symmetric(from(3, t), 1e-3));  // within 1e-3 of the largest entry, 6
  }
  SECTION("a lower entry without a mirror, and an upper one") {
    for (const Triplet& extra : {Triplet(1, 0, 2.0), Triplet(0, 1, 2.0)}) {
      std::vector<Triplet> t = sym;
      t.push_back(extra);
      CHECK_FALSE(is_symmetric(from(3, t)));
    }
  }
  SECTION("an explicit zero against a missing mirror is symmetric") {
    SpMat A = from(3, sym);
    A.coeffRef(1, 0) = 0.0;  // inserts a stored zero
    A.makeCompressed();
    CHECK(is_symmetric(A));
    A.coeffRef(0, 1) = 1.0;
    CHECK_FALSE(is_symmetric(A));
  }
  SECTION("uncompressed storage") {
    SpMat A = from(3, sym);
    A.coeffRef(1, 0) = 3.0;  // leaves A uncompressed
    REQUIRE_FALSE(A.isCompressed());
    CHECK_FALSE(is_symmetric(A));
    A.coeffRef(0, 1) = 3.0;
    CHECK(is_symmetric(A));
  }
  CHECK_FALSE(is_symmetric(SpMat(2, 3)));
}
