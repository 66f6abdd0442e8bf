#pragma once
// Small dense SecondOrderOperator implementations for the integrator tests:
//   M a + C v + s(t) K u + sum_c [u_i > g_c] (k_c (u_i - g_c) + c_c v_i) + sum_d k3_d u_j^3
//     - f(t) = 0,
// s(t) an optional stiffness factor (time-varying stiffness), the first sum unilateral
// "contact" springs (with optional dampers, active in contact only, as the gear meshes) that act
// once u_i exceeds the gap g_c, the second hardening (Duffing) springs. The Newton matrix is
// assembled densely and factored by partial-pivoting LU; counters record how the integrator uses
// the operator.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "integrators/second_order_operator.hpp"

namespace hygear::test {

class DenseOperator : public SecondOrderOperator {
 public:
  struct Contact {
    int dof;
    double stiffness, gap, damping;
  };

  DenseOperator(Mat M, Mat C, Mat K) : M_(std::move(M)), C_(std::move(C)), K_(std::move(K)) {}

  /// K(t) = factor(t) K.
  void set_stiffness_factor(std::function<double(double)> f) { factor_ = std::move(f); }
  /// External force f(t) (enters F with a minus sign).
  void set_load(std::function<Vec(double)> f) { load_ = std::move(f); }
  void add_contact(int dof, double stiffness, double gap, double damping = 0) {
    contacts_.push_back({dof, stiffness, gap, damping});
  }
  void add_cubic_spring(int dof, double k3) { cubics_.push_back({dof, k3}); }

  const Mat& mass() const { return M_; }
  const Mat& damping() const { return C_; }
  const Mat& stiffness() const { return K_; }

  int size() const override { return static_cast<int>(M_.rows()); }

  void residual(double t, const Vec& u, const Vec& v, const Vec& a, Vec& r) override {
    ++residual_calls;
    r = M_ * a + C_ * v + factor(t) * (K_ * u);
    if (load_) r -= load_(t);
    for (const Contact& c : contacts_) {
      if (u[c.dof] > c.gap) r[c.dof] += c.stiffness * (u[c.dof] - c.gap) + c.damping * v[c.dof];
    }
    for (const Cubic& c : cubics_) r[c.dof] += c.k3 * u[c.dof] * u[c.dof] * u[c.dof];
  }

  void prepare_jacobian(double t, const Vec& u, const Vec&, double m, double c, double k) override {
    ++jacobian_calls;
    last_jacobian_time = t;
    last_coefficients = {m, c, k};
    Mat Kt = factor(t) * K_, Ct = C_;
    for (const Contact& ct : contacts_) {
      if (u[ct.dof] > ct.gap) Kt(ct.dof, ct.dof) += ct.stiffness, Ct(ct.dof, ct.dof) += ct.damping;
    }
    for (const Cubic& cu : cubics_) Kt(cu.dof, cu.dof) += 3 * cu.k3 * u[cu.dof] * u[cu.dof];
    lu_.compute(jacobian_scale * (m * M_ + c * Ct + k * Kt));
  }

  void solve(const Vec& b, Vec& x) override {
    ++solves;
    x = lu_.solve(b);
  }

  /// != 1 makes the Newton matrix wrong (a "pathological" operator: Newton converges linearly).
  double jacobian_scale = 1.0;
  int residual_calls = 0, jacobian_calls = 0, solves = 0;
  double last_jacobian_time = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> last_coefficients;

 private:
  double factor(double t) const { return factor_ ? factor_(t) : 1.0; }

  Mat M_, C_, K_;
  std::function<double(double)> factor_;
  std::function<Vec(double)> load_;
  struct Cubic {
    int dof;
    double k3;
  };
  std::vector<Contact> contacts_;
  std::vector<Cubic> cubics_;
  Eigen::PartialPivLU<Mat> lu_;
};

/// Single DOF m x'' + c x' + k x = f(t).
inline DenseOperator sdof(double m, double c, double k) {
  return DenseOperator(Mat::Constant(1, 1, m), Mat::Constant(1, 1, c), Mat::Constant(1, 1, k));
}

/// Fixed-free chain of n equal masses m joined by equal springs k (the first mass is tied to
/// ground), no damping.
inline DenseOperator chain(int n, double m, double k) {
  Mat K = Mat::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    K(i, i) += k;  // spring from mass i to mass i-1 (ground for i = 0)
    if (i > 0) {
      K(i - 1, i - 1) += k;
      K(i - 1, i) -= k;
      K(i, i - 1) -= k;
    }
  }
  return DenseOperator(m * Mat::Identity(n, n), Mat::Zero(n, n), K);
}

}  // namespace hygear::test
