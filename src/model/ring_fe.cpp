#include "model/ring_fe.hpp"

namespace hygear {

Vec ring_nodal_displacements(const FlexibleRing& ring, int first, const Vec& q) {
  if (ring.reduced()) return ring.basis->modes * q.segment(first, ring.retained_modes);
  return q.segment(first, ring.dof_count());
}

}  // namespace hygear
