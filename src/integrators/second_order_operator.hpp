#pragma once
// The physics seen by a time integrator: M a + F(u, v, t) = 0, with F the internal forces
// minus the external ones (for the gearbox: C v + K(t) u - mesh error loads - torques, with
// contact loss making F nonlinear). Modelled on MFEM's SecondOrderTimeDependentOperator: the
// integrator never sees a matrix; it asks the operator to factor and apply the Newton matrix
//   J = m M + c dF/dv + k dF/du
// whose coefficients (m, c, k) are what the Newmark family contributes (OpenSees' c1, c2, c3).
#include "core/types.hpp"

namespace hygear {

class SecondOrderOperator {
 public:
  virtual ~SecondOrderOperator() = default;
  virtual int size() const = 0;
  /// r = M a + F(u, v, t).
  virtual void residual(double t, const Vec& u, const Vec& v, const Vec& a, Vec& r) = 0;
  /// Prepares J = m M + c dF/dv + k dF/du at (t, u, v) for solve(). The operator decides
  /// whether this needs a new numeric factorization (its refactorisation policy).
  virtual void prepare_jacobian(double t, const Vec& u, const Vec& v, double m, double c,
                                double k) = 0;
  /// x = J^{-1} b with the last prepared J (x is resized if needed).
  virtual void solve(const Vec& b, Vec& x) = 0;
  /// True when F is affine in (u, v) on a region holding both the point of the last
  /// prepare_jacobian() and (u, v) at the same t, with that J as its exact derivative: a Newton
  /// correction from there has then solved the balance, and no residual needs checking (a
  /// gear mesh whose contact state did not change). The default, false, is always safe.
  virtual bool correction_is_exact(double t, const Vec& u, const Vec& v) {
    (void)t, (void)u, (void)v;
    return false;
  }
};

}  // namespace hygear
