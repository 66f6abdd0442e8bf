#include "analyses/gear_operator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"

namespace hygear {

namespace {
// Woodbury capacitance matrices with a smaller reciprocal condition number are refused.
constexpr double kMinCapacitanceRcond = 1e-12;
// Eigenvalues of W_e below this fraction of the largest are dropped.
constexpr double kRankDrop = 1e-14;

bool is_planet(const Model& model, int body) {
  return body >= 0 && model.bodies[body].role == BodyRole::Planet;
}

// Elements whose matrices never change in time: shafts and bearings between bodies whose frames
// and positions are fixed (not planets, which turn with the carrier).
bool time_invariant(const Model& model, const Element& e) {
  switch (e.kind) {
    case ElementKind::Bearing: {
      const Bearing& b = model.bearings[e.source];
      return !is_planet(model, b.body) && !is_planet(model, b.other);
    }
    case ElementKind::Shaft: {
      const Shaft& s = model.shafts[e.source];
      return !is_planet(model, s.body_a) && !is_planet(model, s.body_b);
    }
    default:
      return false;  // meshes and carrier-frame (inertial) terms
  }
}
}  // namespace

GearOperator::GearOperator(const GearSystem& system, GearOperatorOptions options)
    : system_(system), options_(std::move(options)), excitations_(build_mesh_excitations(system)) {
  const Model& model = system_.model();
  const TorqueLoad& in = *model.loads.input;
  input_speed_ = in.speed_rpm * 2 * kPi / 60;
  if (!in.csv_file.empty())
    input_ = excitation::csv_torque(in.csv_file);
  else if (in.amplitude != 0)
    input_ = excitation::sinusoidal_torque(in.torque, in.amplitude, in.frequency_hz, in.phase);
  else
    input_ = excitation::constant_torque(in.torque);
  // Generator reaction: balances the mean input torque (power balance) unless given.
  const int out = system_.rotation_dof(model.loads.output->body);
  const double ratio = system_.kinematics()(out);
  const double balancing = -in.torque / ratio;
  output_mean_ = model.loads.output->torque_given
                     ? (balancing < 0 ? -1.0 : 1.0) * model.loads.output->torque
                     : balancing;
  output_slope_ = model.loads.output->slope;
  // Damping forces of the nominal rigid motion (bearing dampers to ground, Rayleigh alpha M).
  SpMat K, C;
  system_.assembler().assemble(system_.assembler().elements(Configuration::initial(model)), K, &C);
  drag_ = -(C * system_.kinematics()) * input_speed_;
  solver_ = linsolve::make_solver(options_.solver);
  if (options_.strategy == "low-rank") {
    std::vector<Element> els = system_.assembler().elements(Configuration::initial(model));
    std::vector<int> support;
    for (Element& e : els) {
      varying_.push_back(!time_invariant(model, e));
      if (!varying_.back()) continue;
      support.insert(support.end(), e.dofs.begin(), e.dofs.end());
      e.k.setZero();
      e.c.setZero();
    }
    system_.assembler().assemble(els, K_const_, &C_const_);
    if (out >= 0 && output_slope_ != 0) C_const_.coeffRef(out, out) += output_slope_;
    low_rank_ = std::make_unique<LowRankUpdate>(size(), std::move(support));
  } else if (options_.strategy != "refactor") {
    throw std::invalid_argument("unknown solver strategy '" + options_.strategy +
                                "' (valid: refactor, low-rank)");
  }
}

std::vector<double> GearOperator::body_rotations(double t) const {
  return system_.body_rotations(input_speed_ * t);
}

Configuration GearOperator::configuration(double t) const {
  const Model& model = system_.model();
  if (model.stages.empty()) return Configuration::initial(model);
  const int c0 = system_.rotation_dof(model.stages[0].carrier);
  const double carrier_speed = c0 >= 0 ? system_.kinematics()(c0) * input_speed_ : 0.0;
  return system_.configuration_at(carrier_speed * t);
}

std::vector<GearOperator::MeshPoint> GearOperator::mesh_points(
    double t, const Vec& u, const Vec& v, const Configuration& config,
    std::vector<MeshCoupling>& mcs) const {
  const Model& model = system_.model();
  mcs = system_.assembler().mesh_couplings(config);
  const std::vector<double> rot = body_rotations(t);
  std::vector<MeshPoint> out(mcs.size());
  for (std::size_t m = 0; m < mcs.size(); ++m) {
    const MeshExcitation& x = excitations_[m];
    const double theta = x.theta(t);
    MeshPoint& p = out[m];
    p.stiffness = x.stiffness->value(theta);
    p.error =
        x.error.value(theta) + mesh_position_error(model, static_cast<int>(m), mcs[m], config, rot);
    p.deflection = -p.error;
    for (std::size_t i = 0; i < mcs[m].dofs.size(); ++i) {
      p.deflection += mcs[m].g(i) * u(mcs[m].dofs[i]);
      p.rate += mcs[m].g(i) * v(mcs[m].dofs[i]);
    }
    p.damping = system_.assembler().mesh_damping(static_cast<int>(m), mcs[m]) * p.stiffness /
                model.meshes[m].stiffness;
    const bool may_separate = options_.contact_loss && model.meshes[m].contact_loss;
    p.contact =
        !may_separate || (p.deflection > 0 && p.stiffness * p.deflection + p.damping * p.rate > 0);
  }
  return out;
}

MeshState GearOperator::mesh_state(double t, const Vec& u, const Vec& v) const {
  std::vector<MeshCoupling> mcs;
  const std::vector<MeshPoint> pts = mesh_points(t, u, v, configuration(t), mcs);
  MeshState s;
  for (const MeshPoint& p : pts) {
    s.stiffness.push_back(p.stiffness);
    s.deflection.push_back(p.deflection);
    s.in_contact.push_back(p.contact);
    s.force.push_back(p.force());
  }
  return s;
}

GearOperator::BearingForces GearOperator::bearing_forces(double t, const Vec& u,
                                                         const Vec& v) const {
  BearingForces out;
  const DofMap& dofs = system_.dofs();
  const Configuration config = configuration(t);
  for (const Element& e : elements_at(t, u, v, nullptr)) {
    if (e.kind != ElementKind::Bearing) continue;
    const int body = system_.model().bearings[e.source].body;
    const Mat3 frame = body_frame(system_.model(), body, config);
    Vec3 f = Vec3::Zero();  // fixed frame, on the body (the spring pulls it back: -k u)
    for (std::size_t i = 0; i < e.dofs.size(); ++i) {
      if (dofs.body_of(e.dofs[i]) != body) continue;
      const int axis = static_cast<int>(dofs.axis_of(e.dofs[i]));
      if (axis > 2) continue;
      double gi = 0;
      for (std::size_t j = 0; j < e.dofs.size(); ++j)
        gi += e.k(i, j) * u(e.dofs[j]) + (e.c.size() ? e.c(i, j) * v(e.dofs[j]) : 0.0);
      f -= gi * frame.col(axis);
    }
    out.radial.push_back(std::hypot(f.x(), f.y()));
    out.axial.push_back(f.z());
  }
  return out;
}

std::vector<Element> GearOperator::elements_at(double t, const Vec& u, const Vec& v, Vec* f) const {
  const Model& model = system_.model();
  const Configuration config = configuration(t);
  std::vector<MeshCoupling> mcs;
  const std::vector<MeshPoint> pts = mesh_points(t, u, v, config, mcs);
  std::vector<double> factor(mcs.size());
  if (f) {
    *f = drag_;
    const int in = system_.rotation_dof(model.loads.input->body);
    const int out = system_.rotation_dof(model.loads.output->body);
    if (in >= 0) (*f)(in) += input_->value(t);
    if (out >= 0) (*f)(out) += output_mean_;
  }
  for (std::size_t m = 0; m < mcs.size(); ++m) {
    factor[m] = pts[m].stiffness / model.meshes[m].stiffness *
                (pts[m].contact ? 1.0 : kSeparatedMeshFactor);
    if (!f) continue;
    // Error load k(t) e(t) g (K q - this = the mesh's elastic force).
    const double load = model.meshes[m].stiffness * factor[m] * pts[m].error;
    for (std::size_t i = 0; i < mcs[m].dofs.size(); ++i) (*f)(mcs[m].dofs[i]) += load * mcs[m].g(i);
  }
  return system_.assembler().elements(config, factor);
}

void GearOperator::assemble(double t, const Vec& u, const Vec& v, SpMat& K, SpMat& C,
                            Vec& f) const {
  const int out = system_.rotation_dof(system_.model().loads.output->body);
  system_.assembler().assemble(elements_at(t, u, v, &f), K, &C);
  if (out >= 0 && output_slope_ != 0) C.coeffRef(out, out) += output_slope_;
}

void GearOperator::residual(double t, const Vec& u, const Vec& v, const Vec& a, Vec& r) {
  SpMat K, C;
  Vec f;
  assemble(t, u, v, K, C, f);
  r = system_.assembler().mass() * a + C * v + K * u - f;
}

void GearOperator::prepare_jacobian(double t, const Vec& u, const Vec& v, double m, double c,
                                    double k) {
  if (low_rank_) return prepare_low_rank(t, u, v, m, c, k);
  SpMat K, C;
  Vec f;
  assemble(t, u, v, K, C, f);
  const SpMat J = m * system_.assembler().mass() + c * C + k * K;
  try {
    if (!analysed_) solver_->analyze_pattern(J), analysed_ = true;
    solver_->factorize(J);
  } catch (const NumericalError& e) {
    std::ostringstream msg;
    msg << "Newton matrix at t = " << t << " s: " << e.what();
    throw NumericalError(msg.str());
  }
}

void GearOperator::prepare_low_rank(double t, const Vec& u, const Vec& v, double m, double c,
                                    double k) {
  prepared_t_ = t;
  if (!base_valid_ || m != base_m_ || c != base_c_ || k != base_k_) {
    base_valid_ = false;
    const SpMat J0 = m * system_.assembler().mass() + c * C_const_ + k * K_const_;
    try {
      if (!analysed_) solver_->analyze_pattern(J0), analysed_ = true;
      solver_->factorize(J0);
    } catch (const NumericalError& e) {
      std::ostringstream msg;
      msg << "time-invariant part J0 of the Newton matrix at t = " << t << " s: " << e.what();
      throw NumericalError(msg.str());
    }
    low_rank_->set_base(*solver_);
    base_valid_ = true, base_m_ = m, base_c_ = c, base_k_ = k;
  }
  const std::vector<Element> els = elements_at(t, u, v, nullptr);
  const double beta = system_.model().options.rayleigh_beta;
  low_rank_->clear();
  for (std::size_t i = 0; i < els.size(); ++i) {
    if (!varying_[i]) continue;
    const Element& e = els[i];
    // Newton matrix share: c (C_e + beta K_e) + k K_e (Rayleigh beta acts per element).
    Mat W = (k + c * beta) * e.k;
    if (c != 0 && e.c.size() > 0) W += c * e.c;
    low_rank_->add(e.dofs, W, kRankDrop);
  }
  const double rc = low_rank_->factor();
  if (!(rc >= kMinCapacitanceRcond)) {
    std::ostringstream msg;
    msg << "Newton matrix at t = " << t << " s: low-rank update (rank " << low_rank_->rank()
        << ") has an ill-conditioned capacitance matrix (rcond " << rc
        << "); use the refactor strategy";
    throw NumericalError(msg.str());
  }
}

Vec GearOperator::solve(const Vec& b) {
  if (!low_rank_) return solver_->solve(b);
  Vec x = low_rank_->solve(b);
  if (!x.allFinite()) {
    std::ostringstream msg;
    msg << "Newton matrix at t = " << prepared_t_ << " s: low-rank solve is not finite";
    throw NumericalError(msg.str());
  }
  return x;
}

}  // namespace hygear
