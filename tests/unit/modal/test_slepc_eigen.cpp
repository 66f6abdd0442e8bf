// SLEPc path of the generalized eigensolver (EigenMethod::Slepc, src/modal/slepc_eigen.cpp)
// against the dense solver and Spectra's shift-invert Lanczos: a free-free spring-mass chain
// (closed form, one rigid-body mode), the lumped Lin & Parker planetary (a rigid-body mode and
// degenerate pairs) and the same gearbox with a small FE ring. Builds without SLEPc check
// instead that the method is refused with the build option named.
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "analyses/gear_system.hpp"
#include "analyses/modal_analysis.hpp"
#include "core/errors.hpp"
#include "modal/generalized_eigen.hpp"
#include "model/configuration.hpp"
#include "support/case_text.hpp"
#include "support/planetary_cases.hpp"

namespace {

using hygear::Mat;
using hygear::SpMat;
using hygear::Vec;
using hygear::modal::EigenMethod;
using hygear::modal::EigenOptions;
using hygear::modal::EigenResult;
using hygear::modal::solve_generalized;

struct Pencil {
  SpMat K, M;
};

// Free-free chain of n masses m joined by springs k.
Pencil free_chain(int n, double k, double m) {
  std::vector<hygear::Triplet> tk, tm;
  for (int i = 0; i + 1 < n; ++i) {
    tk.emplace_back(i, i, k);
    tk.emplace_back(i + 1, i + 1, k);
    tk.emplace_back(i, i + 1, -k);
    tk.emplace_back(i + 1, i, -k);
  }
  for (int i = 0; i < n; ++i) tm.emplace_back(i, i, m);
  Pencil p{SpMat(n, n), SpMat(n, n)};
  p.K.setFromTriplets(tk.begin(), tk.end());
  p.M.setFromTriplets(tm.begin(), tm.end());
  return p;
}

EigenOptions options(EigenMethod method, int count, const std::string& solver = "cholmod") {
  EigenOptions o;
  o.method = method;
  o.count = count;
  o.solver = solver;
  o.shift = -std::pow(2 * hygear::kPi, 2);  // compute_modes's shift: -(2 pi 1 Hz)^2
  return o;
}

#if HYGEAR_HAVE_SLEPC

// K (mean stiffnesses, initial configuration) and M of a case, as compute_modes takes them.
Pencil gearbox_pencil(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  const hygear::GearSystem system(hygear::test::case_from_yaml(yaml, overrides).model);
  const hygear::Assembler& as = system.assembler();
  Pencil p;
  as.assemble(as.elements(hygear::Configuration::initial(system.model())), p.K, nullptr);
  p.M = as.mass();
  return p;
}

// Eigenvalues below this are rigid-body modes: finalize's clipping threshold, 1e-8 of the
// spectral scale (here the largest eigenvalue of the complete dense reference).
double rigid_threshold(const EigenResult& all) {
  return 1e-8 * all.omega2.maxCoeff();
}

// Compares r (the lowest modes) with ref (every mode, dense), after the same finalize:
// eigenvalues to `relative` (`repeated` for a member of a repeated eigenvalue: ref's cluster
// within a relative 1e-6), rigid-body modes as rigid. Modes of a simple eigenvalue must be
// equal, sign included; a mode of a repeated (or rigid) eigenvalue must lie in ref's eigenspace:
// a - B B^T M a = 0 for B the cluster's M-orthonormal columns, in the M-norm (the modes have
// unit M-norm).
void check_against(const EigenResult& r, const EigenResult& ref, const SpMat& M, double relative,
                   double repeated, double mode_tolerance) {
  REQUIRE(r.omega2.size() <= ref.omega2.size());
  const double rigid = rigid_threshold(ref);
  const auto same_cluster = [&](Eigen::Index i, Eigen::Index k) {
    const double a = ref.omega2[i], b = ref.omega2[k];
    return (a <= rigid && b <= rigid) || std::abs(a - b) <= 1e-6 * std::max(a, b);
  };
  for (Eigen::Index j = 0; j < r.omega2.size(); ++j) {
    INFO(r.method << " mode " << j + 1 << ": " << r.omega2[j] << " against " << ref.omega2[j]);
    Eigen::Index lo = j, hi = j + 1;
    while (lo > 0 && same_cluster(lo - 1, j)) --lo;
    while (hi < ref.omega2.size() && same_cluster(hi, j)) ++hi;
    if (ref.omega2[j] <= rigid)
      CHECK(r.omega2[j] <= rigid);
    else
      CHECK(std::abs(r.omega2[j] - ref.omega2[j]) <=
            (hi - lo == 1 ? relative : repeated) * ref.omega2[j]);
    const Vec a = r.modes.col(j);
    const Mat B = ref.modes.middleCols(lo, hi - lo);
    const Vec rest = hi - lo == 1 ? Vec(a - B.col(0)) : Vec(a - B * (B.transpose() * (M * a)));
    INFO("eigenspace of modes " << lo + 1 << " to " << hi);
    CHECK(std::sqrt(rest.dot(M * rest)) < mode_tolerance);
  }
}

// Spectra's modes as a reference for check_against: its eigenpairs, the rest of dense's after
// them (they only delimit the clusters and the spectral scale).
EigenResult spectra_as_reference(const EigenResult& spectra, const EigenResult& dense) {
  EigenResult ref = dense;
  const Eigen::Index m = spectra.omega2.size();
  ref.omega2.head(m) = spectra.omega2;
  ref.modes.leftCols(m) = spectra.modes;
  ref.method = spectra.method;
  return ref;
}

#endif  // HYGEAR_HAVE_SLEPC

}  // namespace

#if HYGEAR_HAVE_SLEPC

TEST_CASE("slepc: free-free chain, closed form and exactly one rigid-body mode", "[modal][slepc]") {
  const int n = 30;
  const double k = 1.0e3, m = 2.0;
  const Pencil p = free_chain(n, k, m);
  const EigenResult r = solve_generalized(p.K, p.M, options(EigenMethod::Slepc, 8));
  CHECK(r.method == "slepc/mumps");
  REQUIRE(r.omega2.size() == 8);
  CHECK(r.omega2[0] >= 0.0);
  CHECK(r.omega2[0] <= 1e-8 * 4 * k / m);
  for (int j = 1; j < 8; ++j) {
    const double exact = 2 * std::sqrt(k / m) * std::sin(j * hygear::kPi / (2.0 * n));
    CHECK(std::sqrt(r.omega2[j]) == Approx(exact).epsilon(1e-10));
  }
  // the uniform translation, mass-normalised, positive (finalize's sign convention)
  CHECK((r.modes.col(0) - Vec::Constant(n, 1 / std::sqrt(n * m))).cwiseAbs().maxCoeff() < 1e-9);
  const Mat G = r.modes.transpose() * (p.M * r.modes);
  CHECK((G - Mat::Identity(8, 8)).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("slepc agrees with dense and Spectra on the lumped Lin & Parker planetary",
          "[modal][slepc]") {
  // 18 DOFs: a rigid-body mode (the gear train turns freely) and the translational pairs of
  // three equally spaced planets.
  const Pencil p = gearbox_pencil(hygear::test::lin_parker_loaded(false, "planar"));
  const int n = static_cast<int>(p.K.rows());
  REQUIRE(n == 18);
  const EigenResult dense = solve_generalized(p.K, p.M, options(EigenMethod::Dense, 0));
  const EigenResult slepc = solve_generalized(p.K, p.M, options(EigenMethod::Slepc, n - 1));
  const EigenResult spectra = solve_generalized(p.K, p.M, options(EigenMethod::ShiftInvert, n - 1));
  CHECK(slepc.method == "slepc/mumps");
  REQUIRE(slepc.omega2.size() == n - 1);
  REQUIRE(dense.omega2[0] <= rigid_threshold(dense));  // one rigid-body mode
  REQUIRE(dense.omega2[1] > rigid_threshold(dense));
  check_against(slepc, dense, p.M, 1e-10, 1e-10, 1e-7);
  check_against(spectra, dense, p.M, 1e-10, 1e-10, 1e-7);
  check_against(slepc, spectra_as_reference(spectra, dense), p.M, 1e-10, 1e-10, 1e-7);
}

TEST_CASE("slepc agrees with dense and Spectra on a gearbox with a small FE ring",
          "[modal][slepc]") {
  // Lin & Parker's planetary with its ring as 72 curved-beam elements on six supports: ring
  // modes come in nodal-diameter pairs.
  const Pencil p = gearbox_pencil(hygear::test::lin_parker_loaded(false, "planar") +
                                      hygear::test::lin_parker_fe_ring(2.06e11, 72),
                                  {"model.ring=fe"});
  const int count = 30;
  const EigenResult dense = solve_generalized(p.K, p.M, options(EigenMethod::Dense, 0));
  const EigenResult slepc = solve_generalized(p.K, p.M, options(EigenMethod::Slepc, count));
  const EigenResult spectra = solve_generalized(p.K, p.M, options(EigenMethod::ShiftInvert, count));
  REQUIRE(slepc.omega2.size() == count);
  REQUIRE(dense.omega2[0] <= rigid_threshold(dense));
  // Measured: SLEPc within 7e-12 of dense on every eigenvalue. Spectra's second member of a
  // nodal-diameter pair is up to 1.8e-10 off (6e-12 on simple ones), at tolerance 1e-10 and
  // 1e-12 alike (Lanczos builds the second copy of a repeated eigenvalue from rounding).
  check_against(slepc, dense, p.M, 1e-10, 1e-10, 1e-7);
  check_against(spectra, dense, p.M, 1e-10, 5e-10, 1e-7);
  check_against(slepc, spectra_as_reference(spectra, dense), p.M, 1e-10, 5e-10, 1e-7);
}

TEST_CASE("slepc through compute_modes, method auto with the petsc solver, and failures",
          "[modal][slepc]") {
  const Pencil p = free_chain(40, 1.0e3, 2.0);
  EigenOptions o;  // auto: dense up to dense_limit, then slepc for the petsc solver
  o.dense_limit = 10;
  o.solver = "petsc";
  o.count = 5;
  CHECK(solve_generalized(p.K, p.M, o).method == "slepc/mumps");
  o.solver = "cholmod";
  CHECK(solve_generalized(p.K, p.M, o).method == "shift-invert/cholmod");
  // at most n - 1 modes, as shift-invert
  CHECK_THROWS_AS(solve_generalized(p.K, p.M, options(EigenMethod::Slepc, 40)),
                  std::invalid_argument);
  // a shift above the lowest eigenvalues: the inertia of K - sigma M says so
  EigenOptions above = options(EigenMethod::Slepc, 5);
  above.shift = 20.0;  // above 0, 3.08 and 12.3 rad^2/s^2, below 27.6
  CHECK_THROWS_AS(solve_generalized(p.K, p.M, above), hygear::NumericalError);
  CHECK_THROWS_WITH(solve_generalized(p.K, p.M, above),
                    Catch::Contains("slepc/mumps") && Catch::Contains("above 3 eigenvalues") &&
                        Catch::Contains("shift below the lowest eigenvalue"));
  // a mass matrix that is not positive definite
  SpMat M = p.M;
  M.coeffRef(7, 7) = -1.0;
  CHECK_THROWS_WITH(solve_generalized(p.K, M, options(EigenMethod::Slepc, 5)),
                    Catch::Contains("slepc") && Catch::Contains("not positive definite"));

  // M coupling DOFs that K does not (K on the union of the patterns): the same as dense
  {
    const int n = 30;
    std::vector<hygear::Triplet> tk, tm;
    for (int i = 0; i < n; ++i) {
      tk.emplace_back(i, i, 1.0e3 * (1 + i));
      tm.emplace_back(i, i, 2.0);
      if (i + 1 < n) tm.emplace_back(i, i + 1, 0.5), tm.emplace_back(i + 1, i, 0.5);
    }
    SpMat Kd(n, n), Mt(n, n);
    Kd.setFromTriplets(tk.begin(), tk.end());
    Mt.setFromTriplets(tm.begin(), tm.end());
    const EigenResult d = solve_generalized(Kd, Mt, options(EigenMethod::Dense, 0));
    const EigenResult s = solve_generalized(Kd, Mt, options(EigenMethod::Slepc, 10));
    check_against(s, d, Mt, 1e-10, 1e-10, 1e-7);
  }

  // the analysis maps the case's method slepc onto it
  const hygear::GearSystem system(
      hygear::test::case_from_yaml(hygear::test::lin_parker_loaded(false, "planar")).model);
  hygear::ModalSettings settings;
  settings.method = "slepc";
  settings.count = 10;
  const hygear::ModalResult r =
      hygear::compute_modes(system, hygear::Configuration::initial(system.model()), settings);
  CHECK(r.method == "slepc/mumps");
  CHECK(r.frequencies_hz.size() == 10);
}

#else

TEST_CASE("without SLEPc the slepc method is refused, naming the build option", "[modal]") {
  const Pencil p = free_chain(20, 1.0e3, 2.0);
  CHECK_FALSE(hygear::modal::slepc_available());
  CHECK_THROWS_AS(solve_generalized(p.K, p.M, options(EigenMethod::Slepc, 5)),
                  std::invalid_argument);
  CHECK_THROWS_WITH(solve_generalized(p.K, p.M, options(EigenMethod::Slepc, 5)),
                    Catch::Contains("HYGEAR_WITH_PETSC"));
  CHECK_THROWS_WITH(hygear::test::case_from_yaml(hygear::test::lin_parker_loaded(false) +
                                                 "analyses: {modal: {method: slepc}}\n"),
                    Catch::Contains("analyses.modal.method") && Catch::Contains("SLEPc"));
}

#endif
