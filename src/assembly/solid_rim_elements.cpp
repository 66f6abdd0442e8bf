#include "assembly/solid_rim_elements.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "assembly/plane_stress.hpp"
#include "assembly/solid_hex.hpp"

namespace hygear {

namespace {

// Springs k_r e_r e_r^T + k_t e_t e_t^T (+ k_a e_z e_z^T in 3-D) at each node (times its share)
// over the nodes' x, y (, z).
Mat polar_springs(const SolidRim& rim, const std::vector<int>& nodes,
                  const std::vector<double>& share, double kr, double kt, double ka) {
  const int n = static_cast<int>(nodes.size()), d = rim.dimension();
  Mat k = Mat::Zero(d * n, d * n);
  for (int i = 0; i < n; ++i) {
    const double t = polar_angle(rim.mesh.nodes[nodes[i]]), c = std::cos(t), s = std::sin(t);
    Mat3 b = Mat3::Zero();
    b << kr * c * c + kt * s * s, (kr - kt) * c * s, 0, (kr - kt) * c * s, kr * s * s + kt * c * c,
        0, 0, 0, ka;
    k.block(d * i, d * i, d, d) = share[i] * b.topLeftCorner(d, d);
  }
  return k;
}

}  // namespace

void add_solid_rim_elements(const FlexibleRing& ring, int ring_index, int first,
                            const std::string& body, std::vector<Element>& out) {
  const SolidRim& rim = *ring.solid;
  const int d = rim.dimension();
  auto element = [&](ElementKind kind, std::string name, const std::vector<int>& nodes) {
    Element el;
    el.kind = kind;
    el.source = ring_index;
    el.name = body + std::move(name);
    for (const int n : nodes)
      for (int c = 0; c < d; ++c) el.dofs.push_back(first + d * n + c);
    return el;
  };
  const PlaneStressMaterial plane{rim.youngs_modulus, rim.poisson_ratio, rim.density,
                                  rim.thickness};
  const SolidMaterial solid{rim.youngs_modulus, rim.poisson_ratio, rim.density};
  for (const int c : rim.cells) {
    const MeshCell& cell = rim.mesh.cells[static_cast<std::size_t>(c)];
    Element el = element(ElementKind::Ring, ".c" + std::to_string(cell.tag), cell.nodes);
    if (d == 3) {
      Eigen::Matrix<double, 8, 3> x;
      for (int i = 0; i < 8; ++i) x.row(i) = rim.mesh.nodes[cell.nodes[i]].transpose();
      const HexMatrices h = solid_hex(x, solid);
      el.k = h.K, el.m = h.M;
    } else {
      Eigen::Matrix<double, 4, 2> x;
      for (int i = 0; i < 4; ++i) x.row(i) = rim.mesh.nodes[cell.nodes[i]].head<2>().transpose();
      const QuadMatrices q = plane_stress_quad(x, plane);
      el.k = q.K, el.m = q.M;
    }
    out.push_back(std::move(el));
  }
  const std::vector<std::vector<int>> sets = support_node_sets(ring);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const RingSupport& s = ring.supports[k];
    std::vector<int> nodes;
    std::vector<double> share;
    double total = 0;
    for (const int i : sets[k]) total += rim.supports.length[i];
    for (const int i : sets[k])
      nodes.push_back(rim.supports.nodes[i]), share.push_back(rim.supports.length[i] / total);
    Element el = element(ElementKind::RingSupport, ".support" + std::to_string(k + 1), nodes);
    el.k = polar_springs(rim, nodes, share, s.k_radial, s.k_tangential, s.k_axial);
    el.c = polar_springs(rim, nodes, share, s.c_radial, s.c_tangential, s.c_axial);
    out.push_back(std::move(el));
  }
  const RingFoundation& f = ring.foundation;
  if (f.k_radial == 0 && f.k_tangential == 0 && (d == 2 || f.k_axial == 0)) return;
  for (std::size_t i = 0; i < rim.outer.nodes.size(); ++i) {
    const std::vector<int> node{rim.outer.nodes[i]};
    Element el = element(ElementKind::RingSupport, ".foundation", node);
    el.k = polar_springs(rim, node, {rim.outer.length[i]}, f.k_radial, f.k_tangential, f.k_axial);
    out.push_back(std::move(el));
  }
}

int solid_contact_size(const SolidRim& rim) {
  std::size_t most = 0;
  for (const auto& side : rim.flanks)
    for (std::size_t j = 0; j < side.size(); ++j)
      most = std::max(most, side[j].nodes.size() + side[(j + 1) % side.size()].nodes.size());
  return rim.dimension() * static_cast<int>(most);
}

int solid_contact_row(const SolidRim& rim, double theta, double pitch_radius, const Vec3& n,
                      int first, int size, int* dofs, double* g, double* h) {
  const double t = std::fmod(std::fmod(theta, 2 * kPi) + 2 * kPi, 2 * kPi);
  const int s = -std::sin(t) * n.x() + std::cos(t) * n.y() > 0 ? 1 : -1;
  const std::vector<FlankPatch>& p = rim.side(s);
  const int count = static_cast<int>(p.size()), d = rim.dimension();
  // The last patch at or before t (cyclic) and the next one.
  const auto after = std::upper_bound(p.begin(), p.end(), t,
                                      [](double a, const FlankPatch& b) { return a < b.theta; });
  int j = static_cast<int>(after - p.begin()) - 1;
  if (j < 0) j = count - 1;
  const int next = (j + 1) % count;
  const double span = std::fmod(p[next].theta - p[j].theta + 4 * kPi, 2 * kPi);
  const double lin = span > 0 ? std::fmod(t - p[j].theta + 4 * kPi, 2 * kPi) / span : 0;
  const double u = lin * lin * (3 - 2 * lin);  // smoothstep: the row is C1 in theta
  const Vec3 c(pitch_radius * std::cos(t), pitch_radius * std::sin(t), 0);
  const Vec3 twist = Vec3::UnitZ().cross(n);  // the twist row's axis (mesh_coupling.hpp)
  int k = 0;
  for (const auto& [patch, share] : {std::pair{j, 1 - u}, std::pair{next, u}}) {
    const FlankPatch& f = p[patch];
    // n . (omega x a) = omega . (a x n), a = c - x_f; omega . b = sum w_i u_i . ((J^-1 b) x r_i).
    const Vec3 b = (c - f.centre).cross(n);
    const Vec3 lever = d == 3 ? Vec3(f.spread_inverse * b) : Vec3(0, 0, b.z() / f.spread);
    const Vec3 tilt = d == 3 ? Vec3(f.spread_inverse * twist) : Vec3::Zero();
    for (std::size_t i = 0; i < f.nodes.size(); ++i) {
      const Vec3 r = rim.mesh.nodes[f.nodes[i]] - f.centre;
      const double w = share * f.weights[i];
      const Vec3 gi = w * (n + lever.cross(r)), hi = w * tilt.cross(r);
      for (int a = 0; a < d; ++a, ++k) {
        dofs[k] = first + d * f.nodes[i] + a, g[k] = gi(a);
        if (h) h[k] = hi(a);
      }
    }
  }
  for (; k < size; ++k) {  // padding
    dofs[k] = dofs[0], g[k] = 0;
    if (h) h[k] = 0;
  }
  return j + (s > 0 ? count : 0);
}

std::vector<std::vector<int>> solid_contact_blocks(const SolidRim& rim, int first) {
  std::vector<std::vector<int>> out;
  for (const auto& side : rim.flanks)
    for (std::size_t j = 0; j < side.size(); ++j) {
      std::vector<int> d;
      for (const FlankPatch* f : {&side[j], &side[(j + 1) % side.size()]})
        for (const int node : f->nodes)
          for (int c = 0; c < rim.dimension(); ++c) d.push_back(first + rim.dimension() * node + c);
      out.push_back(std::move(d));
    }
  return out;
}

}  // namespace hygear
