// Sparse direct solver backends (src/linsolve): every backend named by solver_names() is run
// through the same SPD / non-symmetric / refactorization / failure cases.
#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "linsolve/sparse_solver.hpp"
#include "support/random_vector.hpp"

using hygear::NumericalError;
using hygear::SpMat;
using hygear::Triplet;
using hygear::Vec;
using hygear::linsolve::make_solver;
using hygear::linsolve::solver_names;
using hygear::test::random_vector;

namespace {

// 1-D Laplacian (Dirichlet) + random positive diagonal: SPD, both triangles stored.
SpMat spd_matrix(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::vector<Triplet> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + u(rng));
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0);
      t.emplace_back(i + 1, i, -1.0);
    }
  }
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// Convection-diffusion-like matrix: asymmetric off-diagonals plus a few random long-range
// couplings, diagonally dominant (nonsingular) but clearly non-symmetric.
SpMat nonsymmetric_matrix(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> col(0, n - 1);
  std::vector<Triplet> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 6.0);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0 + 0.6);
      t.emplace_back(i + 1, i, -1.0 - 0.6);
    }
    if (i % 5 == 0) t.emplace_back(i, col(rng), u(rng));
  }
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

double relative_residual(const SpMat& A, const Vec& x, const Vec& b) {
  return (A * x - b).norm() / b.norm();
}

}  // namespace

TEST_CASE("solver_names lists the backends of this build and make_solver creates each",
          "[linsolve]") {
  const auto names = solver_names();
  std::vector<std::string> expected{"cholmod", "umfpack", "klu", "eigen"};
  if (HYGEAR_HAVE_PETSC) expected.push_back("petsc");
  REQUIRE(names == expected);
  for (const auto& name : names) {
    auto s = make_solver(name);
    CHECK(s->name() == name);
    CHECK(s->requires_spd() == (name == "cholmod"));
    CHECK(s->factorizations() == 0);
    CHECK(s->analyses() == 0);
  }
}

TEST_CASE("make_solver rejects an unknown name and lists the valid ones", "[linsolve]") {
  if (!HYGEAR_HAVE_PETSC)
    CHECK_THROWS_WITH(make_solver("petsc"), Catch::Contains("HYGEAR_WITH_PETSC"));
  REQUIRE_THROWS_AS(make_solver("nope"), std::invalid_argument);
  try {
    make_solver("nope");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK(msg.find("nope") != std::string::npos);
    for (const auto& name : solver_names()) CHECK(msg.find(name) != std::string::npos);
  }
}

TEST_CASE("every backend solves an SPD system", "[linsolve]") {
  const int n = 200;
  const SpMat A = spd_matrix(n, 1);
  const Vec b = random_vector(n, 2);
  for (const auto& name : solver_names()) {
    SECTION(name) {
      auto s = make_solver(name);
      s->analyze_pattern(A);
      s->factorize(A);
      const Vec x = s->solve(b);
      CHECK(relative_residual(A, x, b) < 1e-10);
      CHECK(s->factorizations() == 1);
      CHECK(s->analyses() == 1);
      // several solves on one factorization
      const Vec b2 = random_vector(n, 3);
      CHECK(relative_residual(A, s->solve(b2), b2) < 1e-10);
      CHECK(s->factorizations() == 1);
    }
  }
}

TEST_CASE("LU backends solve a non-symmetric system; cholmod refuses it", "[linsolve]") {
  const int n = 200;
  const SpMat A = nonsymmetric_matrix(n, 4);
  const Vec b = random_vector(n, 5);
  for (const auto& name : solver_names()) {
    SECTION(name) {
      auto s = make_solver(name);
      s->analyze_pattern(A);
      if (s->requires_spd()) {
        CHECK_THROWS_AS(s->factorize(A), NumericalError);
        CHECK_THROWS_AS(s->solve(b), NumericalError);
      } else {
        s->factorize(A);
        CHECK(relative_residual(A, s->solve(b), b) < 1e-10);
      }
    }
  }
}

TEST_CASE("refactorizing on a fixed pattern reuses the analysis", "[linsolve]") {
  const int n = 200;
  const SpMat A1 = spd_matrix(n, 6);
  SpMat A2 = A1;  // same pattern, new values (still SPD: scaled + shifted diagonal)
  for (int j = 0; j < A2.outerSize(); ++j)
    for (SpMat::InnerIterator it(A2, j); it; ++it)
      it.valueRef() *= (it.row() == it.col()) ? 3.0 : 0.5;
  const Vec b = random_vector(n, 7);
  for (const auto& name : solver_names()) {
    SECTION(name) {
      auto s = make_solver(name);
      s->analyze_pattern(A1);
      s->factorize(A1);
      const Vec x1 = s->solve(b);
      s->factorize(A2);
      const Vec x2 = s->solve(b);
      CHECK(relative_residual(A2, x2, b) < 1e-10);
      CHECK((x2 - x1).norm() > 1e-3 * x1.norm());  // really the new system
      CHECK(s->factorizations() == 2);
      CHECK(s->analyses() == 1);
      s->factorize(A1);
      CHECK((s->solve(b) - x1).norm() <= 1e-12 * x1.norm());
      CHECK(s->factorizations() == 3);
      CHECK(s->analyses() == 1);
    }
  }
}

TEST_CASE("a singular matrix throws NumericalError naming the backend", "[linsolve]") {
  const int n = 50;
  const SpMat A = spd_matrix(n, 8);
  SpMat S = A;  // zero row and column 17, pattern kept (explicit zeros)
  for (int j = 0; j < S.outerSize(); ++j)
    for (SpMat::InnerIterator it(S, j); it; ++it)
      if (it.row() == 17 || it.col() == 17) it.valueRef() = 0.0;
  const Vec b = random_vector(n, 9);
  for (const auto& name : solver_names()) {
    SECTION(name) {
      auto s = make_solver(name);
      s->analyze_pattern(A);
      try {
        s->factorize(S);
        FAIL("no exception for a singular matrix");
      } catch (const NumericalError& e) {
        CHECK(std::string(e.what()).find(name) != std::string::npos);
      }
      CHECK(s->factorizations() == 0);
      CHECK_THROWS_AS(s->solve(b), NumericalError);  // the failed factor is not usable
      s->factorize(A);                               // but the solver recovers
      CHECK(relative_residual(A, s->solve(b), b) < 1e-10);
    }
  }
}

TEST_CASE("a numerically singular free-free chain stiffness throws NumericalError", "[linsolve]") {
  const int n = 50;  // rows sum to zero: singular in exact arithmetic, not in floating point
  std::vector<Triplet> t;
  for (int i = 0; i + 1 < n; ++i) {
    t.emplace_back(i, i, 1.3e5);
    t.emplace_back(i + 1, i + 1, 1.3e5);
    t.emplace_back(i, i + 1, -1.3e5);
    t.emplace_back(i + 1, i, -1.3e5);
  }
  SpMat K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  for (const auto& name : solver_names()) {
    SECTION(name) {
      auto s = make_solver(name);
      s->analyze_pattern(K);
      CHECK_THROWS_AS(s->factorize(K), NumericalError);
    }
  }
}

TEST_CASE("cholmod refuses a symmetric indefinite matrix (simplicial and supernodal)",
          "[linsolve]") {
  SECTION("1-D, simplicial LL'") {
    SpMat A = spd_matrix(30, 10);
    A.coeffRef(12, 12) = -5.0;
    auto s = make_solver("cholmod");
    s->analyze_pattern(A);
    CHECK_THROWS_WITH(s->factorize(A),
                      Catch::Contains("cholmod") && Catch::Contains("not positive definite"));
  }
  SECTION("3-D Laplacian, supernodal") {
    const int m = 12;  // 7-point stencil: enough fill for CHOLMOD to pick supernodal
    const auto id = [m](int i, int j, int k) { return (i * m + j) * m + k; };
    std::vector<Triplet> t;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int k = 0; k < m; ++k) {
          const int a = id(i, j, k);
          t.emplace_back(a, a, 6.0);
          for (int b : {i + 1 < m ? id(i + 1, j, k) : -1, j + 1 < m ? id(i, j + 1, k) : -1,
                        k + 1 < m ? id(i, j, k + 1) : -1})
            if (b >= 0) {
              t.emplace_back(a, b, -1.0);
              t.emplace_back(b, a, -1.0);
            }
        }
    SpMat A(m * m * m, m * m * m);
    A.setFromTriplets(t.begin(), t.end());
    const Vec b = random_vector(m * m * m, 13);
    auto s = make_solver("cholmod");
    s->analyze_pattern(A);
    s->factorize(A);  // SPD (Dirichlet Laplacian)
    CHECK(relative_residual(A, s->solve(b), b) < 1e-10);
    SpMat shifted = A;
    shifted.diagonal().array() -= 1.0;  // lowest eigenvalue 6 - 6 cos(pi/13) - 1 < 0
    CHECK_THROWS_WITH(s->factorize(shifted), Catch::Contains("not positive definite"));
    CHECK(s->factorizations() == 1);
    CHECK_THROWS_AS(s->solve(b), NumericalError);
    s->factorize(A);  // the supernodal factor recovers after the failure
    CHECK(relative_residual(A, s->solve(b), b) < 1e-10);
    CHECK(s->analyses() == 1);
  }
}

TEST_CASE("solve before factorize, misuse and bad input", "[linsolve]") {
  const SpMat A = spd_matrix(20, 11);
  const Vec b = random_vector(20, 12);
  for (const auto& name : solver_names()) {
    SECTION(name) {
      auto s = make_solver(name);
      CHECK_THROWS_AS(s->solve(b), NumericalError);
      CHECK_THROWS_AS(s->factorize(A), NumericalError);  // no analysis yet
      s->analyze_pattern(A);
      CHECK_THROWS_AS(s->solve(b), NumericalError);  // analysed but not factorized
      CHECK_THROWS_AS(s->factorize(spd_matrix(21, 11)), std::invalid_argument);
      SpMat nan = A;
      nan.coeffRef(3, 3) = std::numeric_limits<double>::quiet_NaN();
      CHECK_THROWS_AS(s->factorize(nan), NumericalError);
      s->factorize(A);
      CHECK_THROWS_AS(s->solve(Vec::Ones(19)), std::invalid_argument);
      CHECK_THROWS_AS(s->analyze_pattern(SpMat(3, 4)), std::invalid_argument);
    }
  }
}

TEST_CASE("solve into a vector equals solve and keeps the vector's storage", "[linsolve]") {
  const int n = 300;
  const SpMat A = spd_matrix(n, 21);
  for (const auto& name : solver_names()) {
    SECTION(name) {
      auto s = make_solver(name);
      s->analyze_pattern(A);
      s->factorize(A);
      Vec x;
      s->solve(random_vector(n, 1), x);  // sizes x
      const double* storage = x.data();
      for (unsigned k = 2; k < 6; ++k) {
        const Vec b = random_vector(n, k);
        s->solve(b, x);
        CHECK(x.data() == storage);  // no reallocation in a time loop
        CHECK((x - s->solve(b)).norm() <= 1e-14 * x.norm());
        CHECK(relative_residual(A, x, b) < 1e-12);
      }
      Vec b = random_vector(n, 9);
      CHECK_THROWS_AS(s->solve(b, b), std::invalid_argument);  // x must not alias b
    }
  }
}
