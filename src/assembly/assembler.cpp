#include "assembly/assembler.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <string>

#include "assembly/point_motion.hpp"
#include "assembly/ring_beam.hpp"
#include "assembly/ring_contact.hpp"
#include "assembly/solid_rim_elements.hpp"
#include "assembly/timoshenko_beam.hpp"

namespace hygear {

namespace {
// Rows of H stacked for the relative motion of body minus other at the body's centre.
struct RelativeMotion {
  std::vector<int> dofs;
  Eigen::Matrix<double, 6, Eigen::Dynamic> map;
};

RelativeMotion relative_motion(const Model& model, const DofMap& dofs, int body, int other,
                               const Configuration& config) {
  const PointMotion pb = point_motion(model, dofs, body, Vec3::Zero(), config);
  RelativeMotion r{pb.dofs, pb.map};
  if (other < 0) return r;
  const Vec3 arm = body_position(model, body, config) - body_position(model, other, config);
  const PointMotion po = point_motion(model, dofs, other, arm, config);
  r.dofs.insert(r.dofs.end(), po.dofs.begin(), po.dofs.end());
  r.map.conservativeResize(6, pb.map.cols() + po.map.cols());
  r.map.rightCols(po.map.cols()) = -po.map;
  return r;
}

Mat spring_matrix(const Eigen::Matrix<double, 6, Eigen::Dynamic>& B, const AxisValues& v) {
  Eigen::Matrix<double, 6, 1> d;
  for (int i = 0; i < 6; ++i) d(i) = v[i];
  return B.transpose() * d.asDiagonal() * B;
}
}  // namespace

Assembler::Assembler(const Model& model, const DofMap& dofs) : model_(model), dofs_(dofs) {
  const int n = dofs_.size();
  std::vector<Triplet> mt;
  for (int i = 0; i < dofs_.lumped_size(); ++i) {
    const Body& b = model_.bodies[dofs_.body_of(i)];
    const Axis a = dofs_.axis_of(i);
    double v = b.mass;
    if (a == Axis::RZ) v = b.polar_inertia;
    if (a == Axis::RX || a == Axis::RY) v = b.transverse_inertia;
    mt.emplace_back(i, i, v);
  }
  // Torsional set: planets ride on their pins, adding m_p R_c^2 to the carrier's inertia.
  for (const PlanetaryStage& st : model_.stages) {
    const int c = dofs_.index(st.carrier, Axis::RZ);
    for (int p : st.planets)
      if (c >= 0 && dofs_.index(p, Axis::X) < 0)
        mt.emplace_back(c, c, model_.bodies[p].mass * st.carrier_radius * st.carrier_radius);
  }
  const Configuration c0 = Configuration::initial(model_);
  for (std::size_t s = 0; s < model_.shafts.size(); ++s) {
    const Element e = shaft_element(static_cast<int>(s), c0);
    for (std::size_t i = 0; i < e.dofs.size(); ++i)
      for (std::size_t j = 0; j < e.dofs.size(); ++j)
        if (e.m(i, j) != 0.0) mt.emplace_back(e.dofs[i], e.dofs[j], e.m(i, j));
  }
  add_ring_elements(ring_elements_);  // constant: built once, copied into each element list
  add_housing_element(ring_elements_);
  for (const Element& e : ring_elements_)
    for (std::size_t i = 0; i < e.dofs.size(); ++i)
      for (std::size_t j = 0; j < e.dofs.size(); ++j)
        if (e.m.size() && e.m(i, j) != 0.0) mt.emplace_back(e.dofs[i], e.dofs[j], e.m(i, j));
  mass_.resize(n, n);
  mass_.setFromTriplets(mt.begin(), mt.end());
  build_pattern();
}

std::vector<int> Assembler::block_slots(const std::vector<int>& dofs) const {
  std::vector<int> s;
  s.reserve(dofs.size() * dofs.size());
  for (int j : dofs)
    for (int i : dofs) {
      const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[j];
      const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[j + 1];
      const int* pos = std::lower_bound(begin, end, i);
      assert(pos != end && *pos == i);
      s.push_back(static_cast<int>(pos - pattern_.innerIndexPtr()));
    }
  return s;
}

void Assembler::build_pattern() {
  const int n = dofs_.size();
  const std::vector<Element> els = elements(Configuration::initial(model_));
  std::vector<Triplet> t;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 0.0);
  for (const Element& e : els)
    for (int i : e.dofs)
      for (int j : e.dofs) t.emplace_back(i, j, 0.0);
  // A mesh on an FE ring may sit on any element: its rigid-body DOFs with every ring DOF it may
  // reach (the ring DOFs among themselves are the ring elements').
  for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
    const int r = model_.flexible_ring_of(model_.meshes[m].body_a);
    if (r < 0) continue;
    const MeshCoupling mc0 =
        mesh_coupling(model_, dofs_, static_cast<int>(m), Configuration::initial(model_),
                      flank(static_cast<int>(m)));
    const FlexibleRing& ring = model_.flexible_rings[r];
    const int first = dofs_.ring_first(r), count = ring.dof_count();
    if (!ring.is_solid()) {
      for (int k = 0; k < mc0.lumped; ++k)
        for (int j = first; j < first + count; ++j)
          t.emplace_back(mc0.dofs[k], j, 0.0), t.emplace_back(j, mc0.dofs[k], 0.0);
      continue;
    }
    // A plane-stress rim: the contact reaches only flank nodes, two flank patches at a time,
    // which no cell holds together.
    for (const std::vector<int>& block : solid_contact_blocks(*ring.solid, first))
      for (int i : block) {
        for (int k = 0; k < mc0.lumped; ++k)
          t.emplace_back(mc0.dofs[k], i, 0.0), t.emplace_back(i, mc0.dofs[k], 0.0);
        for (int j : block) t.emplace_back(i, j, 0.0);
      }
  }
  pattern_.resize(n, n);
  pattern_.setFromTriplets(t.begin(), t.end());
  pattern_.makeCompressed();
  slots_.clear();
  for (const Element& e : els) slots_.push_back(block_slots(e.dofs));
  ring_slots_.assign(model_.meshes.size(), {});
  ring_slots_element_.assign(model_.meshes.size(), -1);
}

const std::vector<int>& Assembler::mesh_slots(int mesh, const MeshCoupling& coupling) const {
  if (coupling.ring_element < 0) return slots_[mesh];
  return ring_block_slots(mesh, coupling.ring_element, coupling.dofs);
}

const std::vector<int>& Assembler::ring_block_slots(int mesh, int ring_element,
                                                    const std::vector<int>& dofs) const {
  // Looked up when the contact enters another element (rarely), into a vector kept per mesh.
  if (ring_slots_element_[mesh] != ring_element) {
    std::vector<int>& s = ring_slots_[mesh];
    s.resize(dofs.size() * dofs.size());
    std::size_t k = 0;
    for (int j : dofs)
      for (int i : dofs) {
        const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[j];
        const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[j + 1];
        s[k++] = static_cast<int>(std::lower_bound(begin, end, i) - pattern_.innerIndexPtr());
      }
    ring_slots_element_[mesh] = ring_element;
  }
  return ring_slots_[mesh];
}

int Assembler::flank(int mesh) const {
  return model_.meshes[mesh].flank < 0 ? -1 : 1;
}

std::vector<MeshCoupling> Assembler::mesh_couplings(const Configuration& config) const {
  std::vector<MeshCoupling> out;
  for (std::size_t m = 0; m < model_.meshes.size(); ++m)
    out.push_back(
        mesh_coupling(model_, dofs_, static_cast<int>(m), config, flank(static_cast<int>(m))));
  return out;
}

double Assembler::mesh_effective_mass(const MeshCoupling& mc) const {
  double inv = 0;
  for (std::size_t i = 0; i < mc.dofs.size(); ++i)
    inv += mc.g(i) * mc.g(i) / mass_.coeff(mc.dofs[i], mc.dofs[i]);
  return inv > 0 ? 1.0 / inv : 0.0;
}

double Assembler::mesh_damping(int mesh, const MeshCoupling& mc) const {
  const GearMesh& m = model_.meshes[mesh];
  if (m.damping > 0) return m.damping;
  if (m.damping_ratio > 0)
    return 2 * m.damping_ratio * std::sqrt(m.stiffness * mesh_effective_mass(mc));
  return 0.0;
}

double Assembler::mesh_stiffness(int mesh, const MeshCoupling& mc, double factor) const {
  return in_series(model_.meshes[mesh].stiffness * factor, mc.series_compliance);
}

Element Assembler::mesh_element(int mesh, const MeshCoupling& mc, double factor) const {
  const GearMesh& m = model_.meshes[mesh];
  Element e;
  e.kind = ElementKind::Mesh;
  e.source = mesh;
  e.name = m.name;
  e.dofs = mc.dofs;
  e.ring_element = mc.ring_element;
  const Mat ggt = mc.g * mc.g.transpose();
  const double b2 = m.face_width * m.face_width / 12;
  const double k = mesh_stiffness(mesh, mc, factor);
  e.k = k * (ggt + b2 * mc.h * mc.h.transpose());
  e.c = (mesh_damping(mesh, mc) * k / m.stiffness) * ggt;
  return e;
}

Element Assembler::bearing_element(int bearing, const Configuration& config) const {
  const Bearing& b = model_.bearings[bearing];
  RelativeMotion r = relative_motion(model_, dofs_, b.body, b.other, config);
  // A bearing in the housing: its seat moves with the superelement's interface rows (gearbox
  // frame), so those directions' springs act on the relative motion body - seat.
  if (model_.housing && b.other < 0)
    for (int k = 0; k < 6; ++k) {
      const int row = model_.housing->row(bearing, static_cast<Axis>(k));
      if (row < 0) continue;
      r.dofs.push_back(dofs_.housing_first() + row);
      r.map.conservativeResize(6, r.map.cols() + 1);
      r.map.col(r.map.cols() - 1).setZero();
      r.map(k, r.map.cols() - 1) = -1.0;
    }
  // Bearing frame: the body's local frame turned by b.angle about z.
  const Mat3 frame = body_frame(model_, b.body, config) *
                     Eigen::AngleAxisd(b.angle, Vec3::UnitZ()).toRotationMatrix();
  Eigen::Matrix<double, 6, 6> rot = Eigen::Matrix<double, 6, 6>::Zero();
  rot.topLeftCorner<3, 3>() = frame.transpose();
  rot.bottomRightCorner<3, 3>() = frame.transpose();
  const Eigen::Matrix<double, 6, Eigen::Dynamic> B = rot * r.map;
  Element e;
  e.kind = ElementKind::Bearing;
  e.source = bearing;
  e.name = b.name;
  e.dofs = r.dofs;
  e.k = spring_matrix(B, b.stiffness);
  e.c = spring_matrix(B, b.damping);
  return e;
}

Element Assembler::shaft_element(int shaft, const Configuration& config) const {
  const Shaft& s = model_.shafts[shaft];
  Element e;
  e.kind = ElementKind::Shaft;
  e.source = shaft;
  e.name = s.name;
  if (!s.beam) {
    RelativeMotion r = relative_motion(model_, dofs_, s.body_a, s.body_b, config);
    e.dofs = r.dofs;
    e.k = spring_matrix(r.map, s.stiffness);
    e.c = spring_matrix(r.map, s.damping);
    e.m = Mat::Zero(e.dofs.size(), e.dofs.size());
    return e;
  }
  // Beam nodes at the two body centres; T maps body DOFs to the 12 node DOFs.
  const PointMotion pa = point_motion(model_, dofs_, s.body_a, Vec3::Zero(), config);
  const PointMotion pb = point_motion(model_, dofs_, s.body_b, Vec3::Zero(), config);
  const int na = static_cast<int>(pa.dofs.size()), nb = static_cast<int>(pb.dofs.size());
  Mat T = Mat::Zero(12, na + nb);
  T.block(0, 0, 6, na) = pa.map;
  T.block(6, na, 6, nb) = pb.map;
  e.dofs = pa.dofs;
  e.dofs.insert(e.dofs.end(), pb.dofs.begin(), pb.dofs.end());
  e.k = T.transpose() * timoshenko_beam_stiffness(*s.beam) * T;
  // Damping of a beam shaft: dampers on the relative motion of its ends (same DOF order).
  e.c = spring_matrix(relative_motion(model_, dofs_, s.body_a, s.body_b, config).map, s.damping);
  e.m = T.transpose() * lumped_beam_mass(*s.beam) * T;
  return e;
}

// Planet translations are measured in the carrier frame turning at Omega: Coriolis
// G = 2 m Omega [0 -1; 1 0] on (zeta, eta) and centripetal softening -m Omega^2 I
// (Lin & Parker 1999, eq 1; the steady centripetal load itself is not modelled).
void Assembler::add_carrier_frame_terms(const Configuration&, std::vector<Element>& out) const {
  for (const PlanetaryStage& st : model_.stages) {
    const double w = st.carrier_speed;
    for (int p : st.planets) {
      const int ix = dofs_.index(p, Axis::X), iy = dofs_.index(p, Axis::Y);
      if (ix < 0 || iy < 0) continue;
      const double m = model_.bodies[p].mass;
      Element e;
      e.kind = ElementKind::Inertial;
      e.source = p;
      e.name = model_.bodies[p].name + ".carrier-frame";
      e.dofs = {ix, iy};
      e.k = -m * w * w * Mat::Identity(2, 2);
      e.c = Mat(2, 2);
      e.c << 0, -2 * m * w, 2 * m * w, 0;
      out.push_back(std::move(e));
    }
  }
}

void Assembler::add_housing_element(std::vector<Element>& out) const {
  if (!model_.housing) return;
  const Housing& h = *model_.housing;
  Element el;
  el.kind = ElementKind::Housing;
  el.source = h.body;
  el.name = "housing";
  for (int i = 0; i < h.size(); ++i) el.dofs.push_back(dofs_.housing_first() + i);
  el.k = h.stiffness;
  el.m = h.mass;
  el.c = h.damping;
  out.push_back(std::move(el));
}

void Assembler::add_ring_elements(std::vector<Element>& out) const {
  for (std::size_t r = 0; r < model_.flexible_rings.size(); ++r) {
    const FlexibleRing& ring = model_.flexible_rings[r];
    const std::string& body = model_.bodies[ring.body].name;
    const int first = dofs_.ring_first(static_cast<int>(r));
    auto global = [&](const int(&local)[6]) {
      std::vector<int> d(6);
      for (int i = 0; i < 6; ++i) d[i] = first + local[i];
      return d;
    };
    if (ring.reduced()) {  // the retained modes: K = Lambda, M = I (mass-normalised)
      const RingBasis& b = *ring.basis;
      const int m = ring.retained_modes;
      Element el;
      el.kind = ElementKind::Ring;
      el.source = static_cast<int>(r);
      el.name = body + ".modes";
      for (int i = 0; i < m; ++i) el.dofs.push_back(first + i);
      el.k = b.omega2.asDiagonal();
      el.m = Mat::Identity(m, m);
      el.c = b.damping;
      out.push_back(std::move(el));
      continue;
    }
    if (ring.is_solid()) {
      add_solid_rim_elements(ring, static_cast<int>(r), first, body, out);
      continue;
    }
    auto add = [&](ElementKind kind, std::string name, const int(&local)[6], const Mat6& k,
                   const Mat6& c, const Mat6* m) {
      Element el;
      el.kind = kind;
      el.source = static_cast<int>(r);
      el.name = body + std::move(name);
      el.dofs = global(local);
      el.k = k, el.c = c;
      if (m) el.m = *m;
      out.push_back(std::move(el));
    };
    char tag[32];
    for (int e = 0; e < ring.mesh.elements; ++e) {
      const RingElementMatrices em = ring_element_matrices(ring.mesh, e);
      std::snprintf(tag, sizeof tag, ".e%03d", e);
      add(ElementKind::Ring, tag, em.dofs, em.K, Mat6::Zero(), &em.M);
    }
    for (std::size_t k = 0; k < ring.supports.size(); ++k) {
      const RingSupportMatrices sm = ring_support_matrices(ring.mesh, ring.supports[k]);
      add(ElementKind::RingSupport, ".support" + std::to_string(k + 1), sm.dofs, sm.K, sm.C,
          nullptr);
    }
    const RingFoundation& f = ring.foundation;
    if (f.k_radial == 0 && f.k_tangential == 0) continue;
    for (int e = 0; e < ring.mesh.elements; ++e) {
      const RingSupportMatrices sm = ring_foundation_matrices(ring.mesh, f, e);
      std::snprintf(tag, sizeof tag, ".foundation.e%03d", e);
      add(ElementKind::RingSupport, tag, sm.dofs, sm.K, sm.C, nullptr);
    }
  }
}

int Assembler::inertial_count() const {
  if (!model_.options.carrier_frame_terms) return 0;
  int count = 0;
  for (const PlanetaryStage& st : model_.stages)
    for (int p : st.planets) count += dofs_.index(p, Axis::X) >= 0 && dofs_.index(p, Axis::Y) >= 0;
  return count;
}

std::vector<Element> Assembler::elements(const Configuration& config,
                                         const std::vector<double>& mesh_factor) const {
  std::vector<Element> out;
  const std::vector<MeshCoupling> mcs = mesh_couplings(config);
  for (std::size_t m = 0; m < mcs.size(); ++m)
    out.push_back(
        mesh_element(static_cast<int>(m), mcs[m], mesh_factor.empty() ? 1.0 : mesh_factor[m]));
  for (std::size_t b = 0; b < model_.bearings.size(); ++b)
    out.push_back(bearing_element(static_cast<int>(b), config));
  for (std::size_t s = 0; s < model_.shafts.size(); ++s)
    out.push_back(shaft_element(static_cast<int>(s), config));
  if (model_.options.carrier_frame_terms) add_carrier_frame_terms(config, out);
  out.insert(out.end(), ring_elements_.begin(), ring_elements_.end());
  return out;
}

Element Assembler::element(int index, const Configuration& config) const {
  const int nm = static_cast<int>(model_.meshes.size());
  const int nb = static_cast<int>(model_.bearings.size());
  const int ns = static_cast<int>(model_.shafts.size());
  if (index < nm) {
    const MeshCoupling mc = mesh_coupling(model_, dofs_, index, config, flank(index));
    return mesh_element(index, mc, 1.0);
  }
  if (index < nm + nb) return bearing_element(index - nm, config);
  if (index < nm + nb + ns) return shaft_element(index - nm - nb, config);
  const int ni = inertial_count();
  std::vector<Element> extra;
  if (index < nm + nb + ns + ni) {
    add_carrier_frame_terms(config, extra);
    return extra.at(index - nm - nb - ns);
  }
  return ring_elements_.at(static_cast<std::size_t>(index - nm - nb - ns - ni));
}

SpMat Assembler::mass_on_pattern() const {
  SpMat M = pattern_;
  for (int k = 0; k < mass_.outerSize(); ++k)
    for (SpMat::InnerIterator it(mass_, k); it; ++it) M.coeffRef(it.row(), it.col()) += it.value();
  assert(M.nonZeros() == pattern_.nonZeros());
  return M;
}

void Assembler::assemble(const std::vector<Element>& els, SpMat& K, SpMat* C) const {
  assert(els.size() == slots_.size());
  K = pattern_;
  if (C) *C = pattern_;
  double* kv = K.valuePtr();
  double* cv = C ? C->valuePtr() : nullptr;
  for (std::size_t e = 0; e < els.size(); ++e) {
    const Element& el = els[e];
    const int n = static_cast<int>(el.dofs.size());
    const std::vector<int>& s =
        el.ring_element >= 0 ? ring_block_slots(el.source, el.ring_element, el.dofs) : slots_[e];
    const bool has_c = cv && el.c.size() > 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        kv[s[j * n + i]] += el.k(i, j);
        if (has_c) cv[s[j * n + i]] += el.c(i, j);
      }
  }
  if (C) {
    const double a = model_.options.rayleigh_alpha, b = model_.options.rayleigh_beta;
    if (a != 0 || b != 0) {
      // The mass lies on the pattern (bodies' diagonals, shaft and ring elements' blocks).
      for (int k = 0; k < mass_.outerSize(); ++k)
        for (SpMat::InnerIterator it(mass_, k); it; ++it)
          C->coeffRef(it.row(), it.col()) += a * it.value();
      *C += b * K;
    }
  }
}

}  // namespace hygear
