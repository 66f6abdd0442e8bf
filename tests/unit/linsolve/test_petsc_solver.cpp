// The PETSc backend beyond the shared backend tests (test_solvers.cpp runs every name in
// solver_names(), so MUMPS LU is checked there): Krylov solvers with algebraic multigrid chosen
// by PETSc options, agreement with the direct solvers, and a KSP that does not converge.
#if HYGEAR_HAVE_PETSC
#include <petsclog.h>

#include <catch2/catch.hpp>
#include <vector>

#include "core/errors.hpp"
#include "linsolve/petsc/petsc_solver.hpp"
#include "linsolve/sparse_solver.hpp"
#include "support/random_vector.hpp"

using hygear::Mat;
using hygear::NumericalError;
using hygear::SpMat;
using hygear::Vec;
using hygear::linsolve::make_solver;
using hygear::linsolve::PetscSolver;
using hygear::linsolve::set_petsc_options;
using hygear::test::random_vector;

namespace {

using Entry = Eigen::Triplet<double>;

// 7-point 3-D Laplacian on an m^3 grid with Dirichlet walls, plus a first-order upwind
// convection term c along x (c = 0: SPD; c > 0: non-symmetric).
SpMat grid_operator(int m, double c) {
  const auto id = [m](int i, int j, int k) { return (i * m + j) * m + k; };
  std::vector<Entry> t;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        const int a = id(i, j, k);
        t.emplace_back(a, a, 6.0 + c);
        if (i > 0) t.emplace_back(a, id(i - 1, j, k), -1.0 - c);
        if (i + 1 < m) t.emplace_back(a, id(i + 1, j, k), -1.0);
        if (j > 0) t.emplace_back(a, id(i, j - 1, k), -1.0);
        if (j + 1 < m) t.emplace_back(a, id(i, j + 1, k), -1.0);
        if (k > 0) t.emplace_back(a, id(i, j, k - 1), -1.0);
        if (k + 1 < m) t.emplace_back(a, id(i, j, k + 1), -1.0);
      }
  SpMat A(m * m * m, m * m * m);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Vec solve_with(hygear::linsolve::SparseSolver& s, const SpMat& A, const Vec& b) {
  s.analyze_pattern(A);
  s.factorize(A);
  return s.solve(b);
}

}  // namespace

TEST_CASE("petsc: CG with GAMG chosen by prefixed options agrees with MUMPS and CHOLMOD",
          "[linsolve][petsc]") {
  const SpMat A = grid_operator(14, 0.0);  // 2744 unknowns, SPD
  const Vec b = random_vector(static_cast<int>(A.rows()), 1);
  set_petsc_options("-amg_ksp_type cg -amg_pc_type gamg -amg_ksp_rtol 1e-13");
  PetscSolver amg("amg_");
  const Vec x_amg = solve_with(amg, A, b);
  auto mumps = make_solver("petsc");
  const Vec x_lu = solve_with(*mumps, A, b);
  auto cholmod = make_solver("cholmod");
  const Vec x_ref = solve_with(*cholmod, A, b);
  CHECK((x_lu - x_ref).norm() <= 1e-12 * x_ref.norm());
  CHECK((x_amg - x_ref).norm() <= 1e-10 * x_ref.norm());
  // new values on the same pattern: the preconditioner is set up again
  const SpMat A2 = 2.0 * A;
  amg.factorize(A2);
  CHECK((amg.solve(b) - 0.5 * x_ref).norm() <= 1e-10 * x_ref.norm());
  CHECK(amg.analyses() == 1);
  CHECK(amg.factorizations() == 2);
  SECTION("with a near-null space (given unnormalised) and a block size") {
    PetscSolver hinted("amg_");
    hinted.set_near_null_space(Mat::Constant(A.rows(), 1, 3.0), 2);  // 2744 = 2 x 1372
    CHECK((solve_with(hinted, A, b) - x_ref).norm() <= 1e-10 * x_ref.norm());
  }
}

TEST_CASE("petsc: GMRES with hypre BoomerAMG solves a non-symmetric system like UMFPACK",
          "[linsolve][petsc]") {
  const SpMat A = grid_operator(12, 0.8);
  const Vec b = random_vector(static_cast<int>(A.rows()), 2);
  set_petsc_options(
      "-hyp_ksp_type gmres -hyp_pc_type hypre -hyp_pc_hypre_type boomeramg -hyp_ksp_rtol 1e-13");
  PetscSolver hypre("hyp_");
  const Vec x = solve_with(hypre, A, b);
  auto umfpack = make_solver("umfpack");
  const Vec x_ref = solve_with(*umfpack, A, b);
  CHECK((x - x_ref).norm() <= 1e-10 * x_ref.norm());
}

TEST_CASE("petsc: MUMPS analyses a pattern once and refactors on it (PETSc's own event log)",
          "[linsolve][petsc]") {
  const SpMat A = grid_operator(8, 0.3);
  const Vec b = random_vector(static_cast<int>(A.rows()), 4);
  PetscSolver lu;  // starts PETSc; then its event log
  REQUIRE(PetscLogDefaultBegin() == 0);
  const auto count = [](const char* event) {
    PetscLogEvent id = 0;
    PetscEventPerfInfo info{};
    REQUIRE(PetscLogEventGetId(event, &id) == 0);
    REQUIRE(PetscLogEventGetPerfInfo(0, id, &info) == 0);  // stage 0: the main stage
    return info.count;
  };
  const int symbolic0 = count("MatLUFactorSym"), numeric0 = count("MatLUFactorNum");
  lu.analyze_pattern(A);
  for (int k = 1; k <= 4; ++k) {
    const SpMat Ak = static_cast<double>(k) * A;
    lu.factorize(Ak);
    CHECK((Ak * lu.solve(b) - b).norm() <= 1e-12 * b.norm());
  }
  CHECK(count("MatLUFactorSym") - symbolic0 == 1);
  CHECK(count("MatLUFactorNum") - numeric0 == 4);
}

TEST_CASE("petsc: a Krylov solve that does not converge is a NumericalError with the reason",
          "[linsolve][petsc]") {
  const SpMat A = grid_operator(10, 0.0);
  const Vec b = random_vector(static_cast<int>(A.rows()), 3);
  set_petsc_options("-few_ksp_type cg -few_pc_type none -few_ksp_max_it 2");
  PetscSolver few("few_");
  few.analyze_pattern(A);
  few.factorize(A);  // nothing to factor: the "factorisation" is the PC's set-up
  CHECK_THROWS_WITH(few.solve(b), Catch::Contains("petsc") && Catch::Contains("diverged") &&
                                      Catch::Contains("DIVERGED_ITS") &&
                                      Catch::Contains("2 iterations"));
}

TEST_CASE("petsc: MUMPS reports a singular matrix at the factorisation, not in a solve",
          "[linsolve][petsc]") {
  SpMat A = grid_operator(6, 0.0);
  for (int j = 0; j < A.outerSize(); ++j)  // row and column 40 zero, pattern kept
    for (SpMat::InnerIterator it(A, j); it; ++it)
      if (it.row() == 40 || it.col() == 40) it.valueRef() = 0.0;
  PetscSolver lu;
  lu.analyze_pattern(A);
  CHECK_THROWS_WITH(lu.factorize(A), Catch::Contains("petsc") && Catch::Contains("singular"));
}
#endif
