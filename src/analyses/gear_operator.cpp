#include "analyses/gear_operator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analyses/bearing_force.hpp"
#include "assembly/rigid_body_modes.hpp"
#include "assembly/shared_pattern.hpp"
#include "core/errors.hpp"

namespace hygear {

namespace {
bool is_planet(const Model& model, int body) {
  return body >= 0 && model.bodies[body].role == BodyRole::Planet;
}

// Non-mesh elements that turn with a carrier: bearings and shafts of planets. Everything else
// (bearings and shafts between fixed-axis bodies, carrier-frame terms) never changes.
bool turns_with_carrier(const Model& model, const Element& e) {
  if (e.kind == ElementKind::Bearing) {
    const Bearing& b = model.bearings[e.source];
    return is_planet(model, b.body) || is_planet(model, b.other);
  }
  if (e.kind == ElementKind::Shaft) {
    const Shaft& s = model.shafts[e.source];
    return is_planet(model, s.body_a) || is_planet(model, s.body_b);
  }
  return false;
}

double dot(const std::vector<int>& dofs, const Vec& g, const Vec& x) {
  double s = 0;
  for (std::size_t i = 0; i < dofs.size(); ++i) s += g(static_cast<int>(i)) * x(dofs[i]);
  return s;
}

void scatter_add(const std::vector<int>& dofs, double alpha, const Vec& g, Vec& r) {
  for (std::size_t i = 0; i < dofs.size(); ++i) r(dofs[i]) += alpha * g(static_cast<int>(i));
}

std::string at_time(double t) {
  std::ostringstream s;
  s << "Newton matrix at t = " << t << " s: ";
  return s.str();
}
}  // namespace

GearOperator::GearOperator(const GearSystem& system, GearOperatorOptions options)
    : system_(system), options_(std::move(options)), excitations_(build_mesh_excitations(system)) {
  const Model& model = system_.model();
  const Assembler& as = system_.assembler();
  const linsolve::Strategy strategy = linsolve::parse_strategy(options_.strategy);
  const TorqueLoad& in = *model.loads.input;
  input_speed_ = in.speed_rpm * 2 * kPi / 60;
  input_dof_ = system_.rotation_dof(in.body);
  if (!in.csv_file.empty())
    input_ = excitation::csv_torque(in.csv_file);
  else if (in.amplitude != 0)
    input_ = excitation::sinusoidal_torque(in.torque, in.amplitude, in.frequency_hz, in.phase);
  else
    input_ = excitation::constant_torque(in.torque);
  beta_ = model.options.rayleigh_beta;

  // Constant loads: the generator reaction (balancing the mean input torque unless given) and
  // the damping forces of the nominal rigid motion (bearing dampers to ground, Rayleigh alpha M).
  const Configuration c0 = Configuration::initial(model);
  std::vector<Element> els = as.elements(c0);
  SpMat K, C;
  as.assemble(els, K, &C);
  speed_ = input_speed_profile(model);
  drag_ = -(C * system_.kinematics()) * input_speed_;
  f0_ = drag_;
  const int out = system_.rotation_dof(model.loads.output->body);
  const double ratio = system_.kinematics()(out);
  const double balancing = -in.torque / ratio;
  const double output_mean = model.loads.output->torque_given
                                 ? (balancing < 0 ? -1.0 : 1.0) * model.loads.output->torque
                                 : balancing;
  if (out >= 0) f0_(out) += output_mean;
  if (!model.loads.gravity.isZero()) {  // weight: constant, except the planets' in their frame
    f0_ += system_.gravity_load(c0);
    for (const PlanetaryStage& st : model.stages)
      for (std::size_t n = 0; n < st.planets.size(); ++n) {
        const int p = st.planets[n];
        const int ix = system_.dofs().index(p, Axis::X), iy = system_.dofs().index(p, Axis::Y);
        if (ix < 0 || iy < 0) continue;
        const PlanetWeight w{ix, iy, model.bodies[p].mass, st.planet_angles[n], st.carrier_speed};
        planet_weights_.push_back(w);
        const Vec3& g = model.loads.gravity;
        f0_(ix) -= w.mass * (g.x() * std::cos(w.psi0) + g.y() * std::sin(w.psi0));
        f0_(iy) -= w.mass * (-g.x() * std::sin(w.psi0) + g.y() * std::cos(w.psi0));
      }
  }

  // M, C0, K0 on the fixed pattern: every element that never changes.
  const std::size_t nm = model.meshes.size();
  std::vector<int> moving, support;
  for (std::size_t e = 0; e < els.size(); ++e) {
    const bool mesh = els[e].kind == ElementKind::Mesh;
    if (!mesh && !turns_with_carrier(model, els[e])) continue;
    support.insert(support.end(), els[e].dofs.begin(), els[e].dofs.end());
    if (!mesh) moving.push_back(static_cast<int>(e)), element_slots_.push_back(as.slots(e));
    els[e].k.setZero();
    els[e].c.setZero();
  }
  SpMat M, C0, K0;
  as.assemble(els, K0, &C0);
  if (out >= 0 && model.loads.output->slope != 0)
    C0.coeffRef(out, out) += model.loads.output->slope;
  M = as.mass_on_pattern();
  if (speed_.ramped()) {
    // d'Alembert load of the nominal acceleration, -M v_kin alpha, with the input torque raised
    // by the train's inertia torque J_eq alpha (J_eq = v_kin' M v_kin at the input) that makes the
    // nominal motion follow the ramp: no net load on the rigid-body mode.
    ramp_load_ = M * system_.kinematics();
    const double j_eq = system_.kinematics().dot(ramp_load_);
    if (input_dof_ >= 0) ramp_load_(input_dof_) -= j_eq;
    reduced_inertia_ = j_eq;
  }
  M.makeCompressed(), C0.makeCompressed(), K0.makeCompressed();
  if (M.nonZeros() != K0.nonZeros() || C0.nonZeros() != K0.nonZeros())
    throw std::logic_error("GearOperator: M, C0 and K0 must share the assembler's pattern");
  // The constant parts without the time-varying terms' zero blocks: for the residual and for
  // every strategy that does not refactor J on the assembler's pattern.
  SpMat Mp = M, Cp = C0, Kp = K0;
  prune_shared_pattern(Mp, Cp, Kp);
  constant_ = FusedProduct(Mp, Cp, Kp);
  minus_f0_ = -f0_;
  for (std::size_t m = 0; m < nm; ++m)
    separable_.push_back(options_.contact_loss && model.meshes[m].contact_loss);
  // A mesh on an FE ring may touch any of the ring's DOFs as its contact moves.
  for (std::size_t r = 0; r < model.flexible_rings.size(); ++r) {
    const int first = system_.dofs().ring_first(static_cast<int>(r));
    for (int i = 0; i < model.flexible_rings[r].dof_count(); ++i) support.push_back(first + i);
  }
  terms_ = std::make_unique<TimeVaryingTerms>(system_, excitations_, speed_, moving);
  // Bearing forces (outputs): the fixed ones once, the moving ones from terms_.
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    const int e = static_cast<int>(nm + b);
    const auto it = std::find(moving.begin(), moving.end(), e);
    if (it != moving.end()) {
      bearing_source_.push_back(-1 - static_cast<int>(it - moving.begin()));
    } else {
      bearing_source_.push_back(static_cast<int>(fixed_bearings_.size()));
      fixed_bearings_.push_back(as.element(e, c0));
    }
  }
  const bool on_pattern = strategy == linsolve::Strategy::Refactor;
  newton_ = std::make_unique<linsolve::NewtonMatrix>(
      on_pattern ? M : Mp, on_pattern ? C0 : Cp, on_pattern ? K0 : Kp, std::move(support), strategy,
      options_.solver, !model.options.carrier_frame_terms);
  if (options_.solver == "petsc")  // its Krylov solvers' multigrid (doc/petsc.md)
    newton_->set_near_null_space(rigid_body_modes(model, system.dofs()),
                                 node_block_size(model, system.dofs()));
}

GearOperator::~GearOperator() = default;

std::vector<double> GearOperator::body_rotations(double t) const {
  return system_.body_rotations(input_speed_ * speed_.nominal_time(t));
}

Configuration GearOperator::configuration(double t) const {
  const Model& model = system_.model();
  if (model.stages.empty()) return Configuration::initial(model);
  const int c0 = system_.rotation_dof(model.stages[0].carrier);
  const double carrier_speed = c0 >= 0 ? system_.kinematics()(c0) * input_speed_ : 0.0;
  return system_.configuration_at(carrier_speed * speed_.nominal_time(t));
}

GearOperator::MeshPoint GearOperator::mesh_point(std::size_t m, const Vec& u, const Vec& v) const {
  const MeshAtTime& x = terms_->meshes()[m];
  const std::vector<int>& dofs = x.coupling.dofs;
  MeshPoint p;
  p.deflection = dot(dofs, x.coupling.g, u) - x.error;
  p.rate = dot(dofs, x.coupling.g, v);
  p.contact =
      !separable_[m] || (p.deflection > 0 && x.stiffness * p.deflection + x.damping * p.rate > 0);
  p.factor = p.contact ? 1.0 : kSeparatedMeshFactor;
  return p;
}

void GearOperator::residual(double t, const Vec& u, const Vec& v, const Vec& a, Vec& r) {
  terms_->update(t);
  constant_.apply(minus_f0_, u, v, a, r);  // M a + C0 v + K0 u - f0, one pass
  if (input_dof_ >= 0) r(input_dof_) -= input_->value(t);
  if (speed_.ramped()) {  // the drag follows the speed; the nominal acceleration loads
    r.noalias() -= (speed_.speed_ratio(t) - 1) * drag_;
    r.noalias() += speed_.acceleration(t) * ramp_load_;
  }
  const Model& model = system_.model();
  const double tau = speed_.nominal_time(t);
  for (const PlanetWeight& w : planet_weights_) {
    const double psi = w.psi0 + w.rate * tau;
    const Vec3& g = model.loads.gravity;
    r(w.x) -= w.mass * (g.x() * std::cos(psi) + g.y() * std::sin(psi));
    r(w.y) -= w.mass * (-g.x() * std::sin(psi) + g.y() * std::cos(psi));
  }
  for (std::size_t m = 0; m < terms_->meshes().size(); ++m) {
    const MeshAtTime& x = terms_->meshes()[m];
    const MeshCoupling& mc = x.coupling;
    const MeshPoint p = mesh_point(m, u, v);
    const double kf = x.stiffness * p.factor, cf = x.damping * p.factor;
    // k (g.q - e) + (c + beta k) g.v along g: elastic force, error load and damping.
    scatter_add(mc.dofs, kf * (p.deflection + beta_ * p.rate) + cf * p.rate, mc.g, r);
    const double b2 = model.meshes[m].face_width * model.meshes[m].face_width / 12;
    if (b2 > 0 && mc.h.squaredNorm() > 0)
      scatter_add(mc.dofs, kf * b2 * (dot(mc.dofs, mc.h, u) + beta_ * dot(mc.dofs, mc.h, v)), mc.h,
                  r);
  }
  for (const ElementAtTime& x : terms_->elements()) {
    const Element& e = x.element;
    for (std::size_t i = 0; i < e.dofs.size(); ++i) {
      double s = 0;
      for (std::size_t j = 0; j < e.dofs.size(); ++j)
        s += e.k(i, j) * (u(e.dofs[j]) + beta_ * v(e.dofs[j])) + e.c(i, j) * v(e.dofs[j]);
      r(e.dofs[i]) += s;
    }
  }
}

void GearOperator::prepare_jacobian(double t, const Vec& u, const Vec& v, double m, double c,
                                    double k) {
  terms_->update(t);
  const Model& model = system_.model();
  const std::size_t nm = terms_->meshes().size();
  prepared_t_ = t;
  prepared_contact_.resize(nm);
  try {
    newton_->begin(m, c, k);
    for (std::size_t i = 0; i < nm; ++i) {
      const MeshAtTime& x = terms_->meshes()[i];
      const MeshPoint p = mesh_point(i, u, v);
      prepared_contact_[i] = p.contact;
      const double kf = x.stiffness * p.factor, cf = x.damping * p.factor;
      // Newton share: c (C_m + beta K_m) + k K_m = [(k + c beta) k_m + c c_m] g g^T + ...
      const std::vector<int>& slots = system_.assembler().mesh_slots(int(i), x.coupling);
      newton_->add_rank_one(x.coupling.dofs, slots, x.coupling.g, (k + c * beta_) * kf + c * cf);
      const double b2 = model.meshes[i].face_width * model.meshes[i].face_width / 12;
      if (b2 > 0 && x.coupling.h.squaredNorm() > 0)
        newton_->add_rank_one(x.coupling.dofs, slots, x.coupling.h, (k + c * beta_) * kf * b2);
    }
    for (std::size_t i = 0; i < terms_->elements().size(); ++i) {
      const Element& e = terms_->elements()[i].element;
      W_ = (k + c * beta_) * e.k;
      if (c != 0) W_ += c * e.c;
      newton_->add_block(e.dofs, element_slots_[i], W_);
    }
    newton_->factor();
  } catch (const NumericalError& e) {
    throw NumericalError(at_time(t) + e.what());
  }
}

void GearOperator::solve(const Vec& b, Vec& x) {
  try {
    newton_->solve(b, x);
  } catch (const NumericalError& e) {
    throw NumericalError(at_time(prepared_t_) + e.what());
  }
}

bool GearOperator::correction_is_exact(double t, const Vec& u, const Vec& v) {
  if (t != prepared_t_ || prepared_contact_.size() != terms_->meshes().size()) return false;
  terms_->update(t);
  for (std::size_t m = 0; m < prepared_contact_.size(); ++m)
    if (mesh_point(m, u, v).contact != prepared_contact_[m]) return false;
  return true;
}

void GearOperator::mesh_state(double t, const Vec& u, const Vec& v, MeshState& s) {
  terms_->update(t);
  const std::size_t nm = terms_->meshes().size();
  s.force.resize(nm), s.deflection.resize(nm), s.stiffness.resize(nm), s.in_contact.resize(nm);
  for (std::size_t m = 0; m < nm; ++m) {
    const MeshAtTime& x = terms_->meshes()[m];
    const MeshPoint p = mesh_point(m, u, v);
    s.stiffness[m] = x.stiffness;
    s.deflection[m] = p.deflection;
    s.in_contact[m] = p.contact;
    s.force[m] = p.contact ? x.stiffness * p.deflection + x.damping * p.rate : 0.0;
  }
}

MeshState GearOperator::mesh_state(double t, const Vec& u, const Vec& v) {
  MeshState s;
  mesh_state(t, u, v, s);
  return s;
}

std::vector<Vec3> GearOperator::mesh_normals(double t) {
  terms_->update(t);
  std::vector<Vec3> n;
  for (const MeshAtTime& x : terms_->meshes()) n.push_back(x.coupling.normal);
  return n;
}

void GearOperator::bearing_forces(double t, const Vec& u, const Vec& v, BearingForces& out) {
  terms_->update(t);
  const Model& model = system_.model();
  const DofMap& dofs = system_.dofs();
  const std::size_t nb = model.bearings.size();
  out.radial.resize(nb), out.axial.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const int src = bearing_source_[b];
    const Element& e = src >= 0 ? fixed_bearings_[src] : terms_->elements()[-1 - src].element;
    const int body = model.bearings[b].body;
    const Mat3 frame = body_frame(model, body, terms_->configuration());
    const Vec3 f = bearing_force_on_body(dofs, e, body, frame, u, &v);
    out.radial[b] = std::hypot(f.x(), f.y());
    out.axial[b] = f.z();
  }
}

GearOperator::BearingForces GearOperator::bearing_forces(double t, const Vec& u, const Vec& v) {
  BearingForces out;
  bearing_forces(t, u, v, out);
  return out;
}

}  // namespace hygear
