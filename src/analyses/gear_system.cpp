#include "analyses/gear_system.hpp"

#include <algorithm>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "analyses/ring_reduction.hpp"
#include "analyses/static_analysis.hpp"
#include "core/errors.hpp"
#include "linsolve/sparse_solver.hpp"

namespace hygear {

GearSystem::GearSystem(Model model, bool resolve_flanks) : model_(std::move(model)) {
  reduce_flexible_rings(model_);
  dofs_ = std::make_unique<DofMap>(model_);
  if (dofs_->size() == 0)
    throw InputError(model_.source_file, 0, "bodies", "the model has no free degree of freedom");
  assembler_ = std::make_unique<Assembler>(model_, *dofs_);
  compute_kinematics();
  check_fe_rings_held();
  if (resolve_flanks) resolve_loaded_flanks();
}

void GearSystem::check_fe_rings_held() const {
  // The contacts sit at the planets' angles on a rim that stays put: an FE ring turning with
  // the train (a rotating ring gear) is not modelled.
  if (!has_kinematics()) return;
  for (std::size_t r = 0; r < model_.flexible_rings.size(); ++r) {
    const FlexibleRing& ring = model_.flexible_rings[r];
    const Vec x =
        ring_nodal_displacements(ring, dofs_->ring_first(static_cast<int>(r)), kinematics_);
    double turn = 0;  // mean u / R per unit input rotation
    if (ring.is_solid()) {
      const std::vector<Vec3>& nodes = ring.solid->mesh.nodes;
      const int d = ring.solid->dimension();
      for (std::size_t j = 0; j < nodes.size(); ++j)
        turn += (nodes[j].x() * x(d * j + 1) - nodes[j].y() * x(d * j)) /
                nodes[j].head<2>().squaredNorm() / static_cast<double>(nodes.size());
    } else {
      for (int j = 0; j < ring.mesh.elements; ++j) turn += x(3 * j + 1) / ring.mesh.radius;
      turn /= ring.mesh.elements;
    }
    if (std::abs(turn) > 1e-9)
      throw InputError(model_.source_file, 0, "flexible_rings",
                       "the FE ring of '" + model_.bodies[ring.body].name +
                           "' turns with the train (" + std::to_string(turn) +
                           " rad per input rad): an FE ring must be held by its supports or "
                           "foundation (a rotating FE ring gear is not modelled)");
  }
}

void GearSystem::resolve_loaded_flanks() {
  bool any_auto = false;
  for (const GearMesh& m : model_.meshes) any_auto |= m.flank == 0;
  if (!any_auto || !model_.loads.input || !model_.loads.output || !has_kinematics()) return;
  // Error-free linear equilibrium: a mesh in tension is loaded on its other flank. (This
  // system, its errors left out: no second system to build.)
  StaticSettings linear;
  linear.contact_loss = false;
  linear.solver = "umfpack";
  const StaticState s =
      StaticSolver(*this, linear, false).solve(Configuration::initial(model_), {});
  for (std::size_t m = 0; m < model_.meshes.size(); ++m)
    if (model_.meshes[m].flank == 0) model_.meshes[m].flank = s.mesh_force[m] < 0 ? -1 : 1;
}

void GearSystem::compute_kinematics() {
  if (!model_.loads.input) return;
  const int in = rotation_dof(model_.loads.input->body);
  if (in < 0) return;
  SpMat K;
  assembler_->assemble(assembler_->elements(Configuration::initial(model_)), K, nullptr);
  // Partition K v = 0 with v[in] = 1: K_oo v_o = -K_oi.
  const int n = dofs_->size();
  std::vector<int> other;
  for (int i = 0; i < n; ++i)
    if (i != in) other.push_back(i);
  std::vector<int> pos(n, -1);
  for (std::size_t k = 0; k < other.size(); ++k) pos[other[k]] = static_cast<int>(k);
  std::vector<Triplet> t;
  Vec rhs = Vec::Zero(n - 1);
  for (int j = 0; j < K.outerSize(); ++j)
    for (SpMat::InnerIterator it(K, j); it; ++it) {
      if (it.row() == in || it.value() == 0) continue;  // (the pattern's unused slots)
      if (j == in)
        rhs(pos[it.row()]) -= it.value();
      else
        t.emplace_back(pos[it.row()], pos[j], it.value());
    }
  SpMat Koo(n - 1, n - 1);
  Koo.setFromTriplets(t.begin(), t.end());
  Vec vo;
  if (n > 1) {
    auto solver = linsolve::make_solver("umfpack");
    try {
      solver->analyze_pattern(Koo);
      solver->factorize(Koo);
      vo = solver->solve(rhs);
    } catch (const NumericalError&) {
      vo.resize(0);
    }
  }
  kinematics_ = Vec::Zero(n);
  kinematics_(in) = 1.0;
  for (int k = 0; k + 1 < n; ++k) kinematics_(other[k]) = vo.size() ? vo(k) : NAN;
  const double residual = (K * kinematics_).norm() / std::max(1.0, K.norm());
  if (!kinematics_.allFinite() || residual > 1e-8) {
    kinematics_.resize(0);
    // Not a one-DOF mechanism: leave kinematics empty; analyses that need it report why.
    return;
  }
  const double w_in = model_.loads.input->speed_rpm * 2 * kPi / 60;
  for (PlanetaryStage& st : model_.stages) {
    const int c = rotation_dof(st.carrier);
    st.carrier_speed = c >= 0 ? kinematics_(c) * w_in : 0.0;
  }
}

Vec GearSystem::gravity_load(const Configuration& config) const {
  const int n = dofs_->size();
  const Vec3& g = model_.loads.gravity;
  if (g.isZero()) return Vec::Zero(n);
  Vec u = Vec::Zero(n);
  for (int i = 0; i < dofs_->lumped_size(); ++i) {
    const int k = static_cast<int>(dofs_->axis_of(i));
    if (k < 3) u(i) = body_frame(model_, dofs_->body_of(i), config).col(k).dot(g);
  }
  if (model_.housing)
    for (const HousingInterface& h : model_.housing->interface) {
      const int k = static_cast<int>(h.direction);
      if (k < 3) u(dofs_->housing_first() + h.row) = g(k);
    }
  return assembler_->mass() * u;
}

std::vector<double> GearSystem::body_rotations(double input_angle) const {
  std::vector<double> r(model_.bodies.size(), 0.0);
  if (!has_kinematics()) return r;
  for (std::size_t b = 0; b < r.size(); ++b) {
    const int d = rotation_dof(static_cast<int>(b));
    if (d >= 0) r[b] = kinematics_(d) * input_angle;
  }
  return r;
}

Configuration GearSystem::configuration_at(double carrier_angle) const {
  Configuration c = Configuration::initial(model_);
  configuration_at(carrier_angle, c);
  return c;
}

void GearSystem::configuration_at(double carrier_angle, Configuration& c) const {
  std::fill(c.carrier_angle.begin(), c.carrier_angle.end(), 0.0);
  if (model_.stages.empty()) return;
  if (!has_kinematics()) {
    c.carrier_angle[0] = carrier_angle;
    return;
  }
  const int c0 = rotation_dof(model_.stages[0].carrier);
  const double ratio = c0 >= 0 ? kinematics_(c0) : 0.0;
  const double input = ratio != 0 ? carrier_angle / ratio : 0.0;
  for (std::size_t s = 0; s < model_.stages.size(); ++s) {
    const int d = rotation_dof(model_.stages[s].carrier);
    c.carrier_angle[s] = d >= 0 ? kinematics_(d) * input : 0.0;
  }
}

std::string describe_null_space(const SpMat& K, const DofMap& dofs) {
  const int n = dofs.size();
  if (n > 3000) return "(model too large to list the free components)";
  Eigen::SelfAdjointEigenSolver<Mat> es{Mat(K)};
  const double scale = std::max(1.0, es.eigenvalues().cwiseAbs().maxCoeff());
  std::ostringstream out;
  int shown = 0;
  for (int m = 0; m < n && shown < 3; ++m) {
    if (std::abs(es.eigenvalues()(m)) > 1e-10 * scale) break;
    const Vec v = es.eigenvectors().col(m);
    out << (shown ? "; " : "") << "free motion of";
    for (int i = 0; i < n; ++i)
      if (std::abs(v(i)) > 0.2 * v.cwiseAbs().maxCoeff()) out << " " << dofs.label(i);
    ++shown;
  }
  return shown ? out.str() : "no free motion found";
}

}  // namespace hygear
