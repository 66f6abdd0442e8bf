#include "assembly/solid_rim_elements.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "assembly/plane_stress.hpp"

namespace hygear {

namespace {

// Springs k_r e_r e_r^T + k_t e_t e_t^T at each node (times its share) over the nodes' x, y.
Mat polar_springs(const SolidRim& rim, const std::vector<int>& nodes,
                  const std::vector<double>& share, double kr, double kt) {
  const int n = static_cast<int>(nodes.size());
  Mat k = Mat::Zero(2 * n, 2 * n);
  for (int i = 0; i < n; ++i) {
    const double t = polar_angle(rim.mesh.nodes[nodes[i]]), c = std::cos(t), s = std::sin(t);
    Eigen::Matrix2d b;
    b << kr * c * c + kt * s * s, (kr - kt) * c * s, (kr - kt) * c * s, kr * s * s + kt * c * c;
    k.block<2, 2>(2 * i, 2 * i) = share[i] * b;
  }
  return k;
}

}  // namespace

void add_solid_rim_elements(const FlexibleRing& ring, int ring_index, int first,
                            const std::string& body, std::vector<Element>& out) {
  const SolidRim& rim = *ring.solid;
  const PlaneStressMaterial mat{rim.youngs_modulus, rim.poisson_ratio, rim.density, rim.thickness};
  auto element = [&](ElementKind kind, std::string name, const std::vector<int>& nodes) {
    Element el;
    el.kind = kind;
    el.source = ring_index;
    el.name = body + std::move(name);
    for (const int n : nodes)
      el.dofs.push_back(first + 2 * n), el.dofs.push_back(first + 2 * n + 1);
    return el;
  };
  for (const int c : rim.cells) {
    const MeshCell& cell = rim.mesh.cells[static_cast<std::size_t>(c)];
    Eigen::Matrix<double, 4, 2> x;
    for (int i = 0; i < 4; ++i) x.row(i) = rim.mesh.nodes[cell.nodes[i]].head<2>().transpose();
    const QuadMatrices q = plane_stress_quad(x, mat);
    Element el = element(ElementKind::Ring, ".c" + std::to_string(cell.tag), cell.nodes);
    el.k = q.K, el.m = q.M;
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
    el.k = polar_springs(rim, nodes, share, s.k_radial, s.k_tangential);
    el.c = polar_springs(rim, nodes, share, s.c_radial, s.c_tangential);
    out.push_back(std::move(el));
  }
  const RingFoundation& f = ring.foundation;
  if (f.k_radial == 0 && f.k_tangential == 0) return;
  for (std::size_t i = 0; i < rim.outer.nodes.size(); ++i) {
    const std::vector<int> node{rim.outer.nodes[i]};
    Element el = element(ElementKind::RingSupport, ".foundation", node);
    el.k = polar_springs(rim, node, {rim.outer.length[i]}, f.k_radial, f.k_tangential);
    out.push_back(std::move(el));
  }
}

int solid_contact_size(const SolidRim& rim) {
  std::size_t most = 0;
  for (const auto& side : rim.flanks)
    for (std::size_t j = 0; j < side.size(); ++j)
      most = std::max(most, side[j].nodes.size() + side[(j + 1) % side.size()].nodes.size());
  return 2 * static_cast<int>(most);
}

int solid_contact_row(const SolidRim& rim, double theta, double pitch_radius, double nx, double ny,
                      int first, int size, int* dofs, double* g) {
  const double t = std::fmod(std::fmod(theta, 2 * kPi) + 2 * kPi, 2 * kPi);
  const int s = -std::sin(t) * nx + std::cos(t) * ny > 0 ? 1 : -1;
  const std::vector<FlankPatch>& p = rim.side(s);
  const int n = static_cast<int>(p.size());
  // The last patch at or before t (cyclic) and the next one.
  const auto after = std::upper_bound(p.begin(), p.end(), t,
                                      [](double a, const FlankPatch& b) { return a < b.theta; });
  int j = static_cast<int>(after - p.begin()) - 1;
  if (j < 0) j = n - 1;
  const int next = (j + 1) % n;
  const double span = std::fmod(p[next].theta - p[j].theta + 4 * kPi, 2 * kPi);
  const double lin = span > 0 ? std::fmod(t - p[j].theta + 4 * kPi, 2 * kPi) / span : 0;
  const double u = lin * lin * (3 - 2 * lin);  // smoothstep: the row is C1 in theta
  const double cx = pitch_radius * std::cos(t), cy = pitch_radius * std::sin(t);
  int k = 0;
  for (const auto& [patch, share] : {std::pair{j, 1 - u}, std::pair{next, u}}) {
    const FlankPatch& f = p[patch];
    // n . (z x (c - x_f)) / J: how the patch's rotation moves c along n.
    const double lever = (nx * -(cy - f.centre.y()) + ny * (cx - f.centre.x())) / f.spread;
    for (std::size_t i = 0; i < f.nodes.size(); ++i) {
      const Vec3& x = rim.mesh.nodes[f.nodes[i]];
      const double rx = -(x.y() - f.centre.y()), ry = x.x() - f.centre.x();  // z x (x_i - x_f)
      const double w = share * f.weights[i];
      dofs[k] = first + 2 * f.nodes[i], g[k++] = w * (nx + lever * rx);
      dofs[k] = first + 2 * f.nodes[i] + 1, g[k++] = w * (ny + lever * ry);
    }
  }
  for (; k < size; ++k) dofs[k] = dofs[0], g[k] = 0;  // padding
  return j + (s > 0 ? n : 0);
}

std::vector<std::vector<int>> solid_contact_blocks(const SolidRim& rim, int first) {
  std::vector<std::vector<int>> out;
  for (const auto& side : rim.flanks)
    for (std::size_t j = 0; j < side.size(); ++j) {
      std::vector<int> d;
      for (const FlankPatch* f : {&side[j], &side[(j + 1) % side.size()]})
        for (const int node : f->nodes)
          d.push_back(first + 2 * node), d.push_back(first + 2 * node + 1);
      out.push_back(std::move(d));
    }
  return out;
}

}  // namespace hygear
