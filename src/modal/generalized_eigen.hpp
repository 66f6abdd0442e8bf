#pragma once
// Generalized symmetric eigenproblem K phi = omega^2 M phi, dense for small models and sparse
// shift-invert (Spectra Lanczos on (K - sigma M)^{-1} M, factorised by a linsolve backend) for
// large ones, or (builds with SLEPc) SLEPc's Krylov-Schur on the same transformation with a
// MUMPS factor. Rigid-body modes (omega = 0) are allowed: the shift sigma < 0 keeps K - sigma M
// positive definite.
#include <string>

#include "core/types.hpp"

namespace hygear::modal {

/// Auto: Dense up to dense_limit DOFs; above it Slepc when solver is "petsc" and SLEPc is in the
/// build, ShiftInvert otherwise. Slepc without SLEPc in the build is std::invalid_argument.
enum class EigenMethod { Auto, Dense, ShiftInvert, Slepc };

/// True when this build has SLEPc (EigenMethod::Slepc).
bool slepc_available();

struct EigenOptions {
  EigenMethod method = EigenMethod::Auto;
  int dense_limit = 1500;  ///< Auto uses Dense up to this many DOFs
  int count = 0;           ///< modes wanted; 0 = all (Dense) or min(n-1, 20) (ShiftInvert, Slepc)
  double shift = -1.0;     ///< sigma [rad^2/s^2]; < 0 below the lowest eigenvalue
  std::string solver = "cholmod";  ///< linsolve backend for ShiftInvert (Slepc uses MUMPS)
  double tolerance = 1e-10;        ///< Lanczos / Krylov-Schur convergence tolerance
};

struct EigenResult {
  Vec omega2;          ///< eigenvalues omega^2 [rad^2/s^2], ascending; tiny negatives clipped to 0
  Mat modes;           ///< columns phi_i, mass-normalised: phi_i^T M phi_j = delta_ij
  std::string method;  ///< "dense", "shift-invert/<backend>" or "slepc/mumps"
};

/// Throws NumericalError if M is not positive definite or the iteration does not converge,
/// std::invalid_argument for inconsistent sizes or options.
EigenResult solve_generalized(const SpMat& K, const SpMat& M, const EigenOptions& options);

}  // namespace hygear::modal
