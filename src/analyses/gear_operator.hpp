#pragma once
// The gearbox as the integrator sees it (a SecondOrderOperator): elastic deflections q measured
// from the nominal rigid rotation (Lin & Parker 1999), so long runs stay accurate,
//   M q'' + C(t) q' + K(t, q) q = f(t) + sum_m k_m(t) e_m(t) g_m(t) - C v_kin omega_in,
// with k_m(t) = k(theta_m(t)) (mesh stiffness variation), e_m(t) the transmission error, g_m(t)
// the line-of-action coupling at the current carrier angle omega_c t, and contact loss (a mesh
// never pulls: k_m -> 0 while g.q - e < 0). The Newton matrix m M + c C + k K_t lives on the
// assembler's fixed pattern: the symbolic analysis happens once, a numeric factorization per
// prepare_jacobian() ("refactor" strategy).
// "low-rank" strategy: J = J0 + sum_e W_e, J0 = m M + c C_c + k K_c from the elements that never
// change in time (shafts and bearings between non-planet bodies, output slope, Rayleigh alpha M),
// factored once per distinct (m, c, k); the time-varying elements (meshes, planet bearings,
// carrier-frame terms) W_e = c C_e + k K_e enter by a Woodbury update (low_rank_update.hpp).
#include <memory>
#include <string>
#include <vector>

#include "analyses/gear_system.hpp"
#include "analyses/low_rank_update.hpp"
#include "analyses/mesh_excitation.hpp"
#include "excitation/loads_in_time.hpp"
#include "integrators/second_order_operator.hpp"
#include "linsolve/sparse_solver.hpp"

namespace hygear {

struct GearOperatorOptions {
  bool contact_loss = true;
  std::string solver = "cholmod";
  /// "refactor": factor J at every prepare_jacobian(); "low-rank": factor the time-invariant
  /// part J0 once per (m, c, k) and apply the time-varying elements by a Woodbury update.
  /// The constructor throws std::invalid_argument for any other value.
  std::string strategy = "refactor";
};

/// State of every mesh at one instant.
struct MeshState {
  std::vector<double> force;       ///< [N] (>= 0 with contact loss)
  std::vector<double> deflection;  ///< g.q - e [m]
  std::vector<double> stiffness;   ///< k_m(t) [N/m]
  std::vector<bool> in_contact;
};

class GearOperator : public SecondOrderOperator {
 public:
  GearOperator(const GearSystem& system, GearOperatorOptions options);

  int size() const override { return system_.dofs().size(); }
  void residual(double t, const Vec& u, const Vec& v, const Vec& a, Vec& r) override;
  void prepare_jacobian(double t, const Vec& u, const Vec& v, double m, double c,
                        double k) override;
  Vec solve(const Vec& b) override;

  MeshState mesh_state(double t, const Vec& u, const Vec& v) const;
  /// Force of every bearing on its body at (t, u, v): radial magnitude (in the transverse
  /// plane) and axial component [N], from the bearing element's k u + c v.
  struct BearingForces {
    std::vector<double> radial, axial;
  };
  BearingForces bearing_forces(double t, const Vec& u, const Vec& v) const;
  Configuration configuration(double t) const;
  const std::vector<MeshExcitation>& excitations() const { return excitations_; }
  /// Input torque applied at time t [N m].
  double input_torque(double t) const { return input_->value(t); }
  /// Numeric factorizations so far (of J for "refactor", of J0 for "low-rank").
  int factorizations() const { return solver_->factorizations(); }
  /// Rank r of the last low-rank update (0 for "refactor").
  int update_rank() const { return low_rank_ ? low_rank_->rank() : 0; }
  /// Nominal rotation angle of every body at time t [rad].
  std::vector<double> body_rotations(double t) const;

 private:
  /// One mesh at (t, u, v): k(theta), total error e, deflection d = g.q - e, its rate g.v,
  /// damping c(t), and the contact state: with contact loss the mesh pushes only, F =
  /// max(0, k d + c d') while d > 0, and F = 0 when d <= 0.
  struct MeshPoint {
    double stiffness = 0, error = 0, deflection = 0, rate = 0, damping = 0;
    bool contact = true;
    double force() const { return contact ? stiffness * deflection + damping * rate : 0.0; }
  };
  /// Evaluates every mesh at (t, u, v); fills mcs with the couplings at config.
  std::vector<MeshPoint> mesh_points(double t, const Vec& u, const Vec& v,
                                     const Configuration& config,
                                     std::vector<MeshCoupling>& mcs) const;
  // Assembles K, C at (t, u, v) with its contact state, and the load vector.
  void assemble(double t, const Vec& u, const Vec& v, SpMat& K, SpMat& C, Vec& f) const;
  // Elements at (t, u, v) with the mesh factors of its contact state; adds the error loads to
  // f when f is not null.
  std::vector<Element> elements_at(double t, const Vec& u, const Vec& v, Vec* f) const;
  void prepare_low_rank(double t, const Vec& u, const Vec& v, double m, double c, double k);

  const GearSystem& system_;
  GearOperatorOptions options_;
  std::vector<MeshExcitation> excitations_;
  std::unique_ptr<excitation::TorqueSignal> input_;
  double output_mean_ = 0;  ///< magnitude of the mean generator torque [N m]
  double output_slope_ = 0;
  double input_speed_ = 0;  ///< [rad/s]
  Vec drag_;                ///< -C v_kin omega_in, the damping force of the nominal motion
  std::unique_ptr<linsolve::SparseSolver> solver_;
  bool analysed_ = false;
  // "low-rank" strategy.
  std::vector<bool> varying_;  ///< per element (elements() order): changes in time
  SpMat K_const_, C_const_;    ///< K_c, C_c of the time-invariant elements
  bool base_valid_ = false;
  double base_m_ = 0, base_c_ = 0, base_k_ = 0;  ///< (m, c, k) of the factored J0
  double prepared_t_ = 0;
  std::unique_ptr<LowRankUpdate> low_rank_;
};

}  // namespace hygear
