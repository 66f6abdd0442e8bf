#include "model/ring_fe.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hygear {

Vec ring_nodal_displacements(const FlexibleRing& ring, int first, const Vec& q) {
  if (ring.reduced()) return ring.basis->modes * q.segment(first, ring.retained_modes);
  return q.segment(first, ring.dof_count());
}

std::vector<std::vector<int>> support_node_sets(const FlexibleRing& ring) {
  const SolidRim& rim = *ring.solid;
  const std::size_t count = ring.supports.size();
  std::vector<std::vector<int>> sets(count);
  if (count == 0) return sets;
  for (std::size_t i = 0; i < rim.supports.nodes.size(); ++i) {
    const double t = polar_angle(rim.mesh.nodes[rim.supports.nodes[i]]);
    std::size_t best = 0;
    double gap = 1e300;
    for (std::size_t k = 0; k < count; ++k) {
      const double d = std::abs(std::remainder(t - ring.supports[k].theta, 2 * kPi));
      if (d < gap) gap = d, best = k;
    }
    sets[best].push_back(static_cast<int>(i));  // index into rim.supports
  }
  for (std::size_t k = 0; k < count; ++k)
    if (sets[k].empty())
      throw std::invalid_argument(
          "support " + std::to_string(k + 1) + " at " +
          std::to_string(ring.supports[k].theta * 180 / kPi) +
          " deg has no node of the mesh's 'supports' group near it (the mesh has " +
          std::to_string(rim.supports.nodes.size()) + " support nodes)");
  return sets;
}

}  // namespace hygear
