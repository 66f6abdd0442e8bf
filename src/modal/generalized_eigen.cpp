// solve_generalized: input validation, Dense / ShiftInvert / Slepc dispatch and the common
// post-processing (ordering, clipping, mass normalisation, sign convention).
#include "modal/generalized_eigen.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "linsolve/matrix_checks.hpp"
#include "modal/generalized_eigen_detail.hpp"

namespace hygear::modal {

namespace detail {

void finalize(const SpMat& K, const SpMat& M, double sigma, EigenResult& result) {
  const Eigen::Index n = result.modes.rows();
  const Eigen::Index m = result.omega2.size();
  // Ascending order (both backends already sort; this makes it a guarantee).
  std::vector<Eigen::Index> order(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return result.omega2[a] < result.omega2[b];
  });
  Vec omega2(m);
  Mat modes(n, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    omega2[j] = result.omega2[order[static_cast<std::size_t>(j)]];
    modes.col(j) = result.modes.col(order[static_cast<std::size_t>(j)]);
  }
  // Spectral scale: the Rayleigh quotients K_ii / M_ii lie inside [lambda_min, lambda_max].
  double scale = std::abs(sigma);
  for (Eigen::Index i = 0; i < n; ++i)
    scale = std::max(scale, std::abs(K.coeff(i, i) / M.coeff(i, i)));
  const double tiny = 1e-8 * scale;
  for (Eigen::Index j = 0; j < m; ++j) {
    if (omega2[j] < 0.0 && -omega2[j] <= tiny) omega2[j] = 0.0;
    auto phi = modes.col(j);
    const double modal_mass = phi.dot(M * phi);
    if (!(modal_mass > 0.0)) throw NumericalError("eigen: mode with non-positive modal mass");
    phi /= std::sqrt(modal_mass);
    // Sign convention: the first component within a relative 1e-6 of the largest magnitude
    // (the tolerance keeps the choice stable when symmetric modes have tied extremes).
    const double peak = phi.cwiseAbs().maxCoeff();
    Eigen::Index k = 0;
    while (std::abs(phi[k]) < (1.0 - 1e-6) * peak) ++k;
    if (phi[k] < 0.0) phi = -phi;
  }
  result.omega2 = std::move(omega2);
  result.modes = std::move(modes);
}

}  // namespace detail

bool slepc_available() {
  return HYGEAR_HAVE_SLEPC != 0;
}

EigenResult solve_generalized(const SpMat& K, const SpMat& M, const EigenOptions& options) {
  const Eigen::Index n = K.rows();
  if (K.cols() != n || M.rows() != n || M.cols() != n)
    throw std::invalid_argument("eigen: K and M must be square and of the same size");
  if (n == 0) throw std::invalid_argument("eigen: empty matrices");
  if (options.count < 0) throw std::invalid_argument("eigen: count must be >= 0");
  if (!(options.tolerance > 0.0)) throw std::invalid_argument("eigen: tolerance must be > 0");
  if (!linsolve::all_finite(K) || !linsolve::all_finite(M))
    throw NumericalError("eigen: K or M has non-finite entries");
  if (!linsolve::is_symmetric(K)) throw std::invalid_argument("eigen: K is not symmetric");
  if (!linsolve::is_symmetric(M)) throw std::invalid_argument("eigen: M is not symmetric");

  EigenMethod method = options.method;
  if (method == EigenMethod::Auto)
    method = n <= options.dense_limit                         ? EigenMethod::Dense
             : options.solver == "petsc" && slepc_available() ? EigenMethod::Slepc
                                                              : EigenMethod::ShiftInvert;
  if (method == EigenMethod::Slepc && !slepc_available())
    throw std::invalid_argument(
        "eigen: method slepc is not in this build (it needs SLEPc with PETSc, "
        "HYGEAR_WITH_PETSC; install libslepc-real3.18-dev (scripts/install-deps.sh) and rebuild)");

  EigenResult result;
  double sigma = 0.0;
  if (method == EigenMethod::Dense) {
    const int count = options.count == 0 ? static_cast<int>(n) : options.count;
    if (count > n) throw std::invalid_argument("eigen: count exceeds the number of DOFs");
    result = detail::solve_dense(K, M, count);
  } else {
    const char* name = method == EigenMethod::Slepc ? "slepc" : "shift-invert";
    if (n < 2)
      throw std::invalid_argument(std::string("eigen: ") + name + " needs at least 2 DOFs");
    const int count =
        options.count == 0 ? static_cast<int>(std::min<Eigen::Index>(n - 1, 20)) : options.count;
    if (count > n - 1)
      throw std::invalid_argument(std::string("eigen: ") + name +
                                  " computes at most n-1 modes (use dense)");
#if HYGEAR_HAVE_SLEPC
    if (method == EigenMethod::Slepc)
      result = detail::solve_slepc(K, M, count, options);
    else
#endif
      result = detail::solve_shift_invert(K, M, count, options);
    sigma = options.shift;
  }
  detail::finalize(K, M, sigma, result);
  return result;
}

}  // namespace hygear::modal
