#include "assembly/ring_contact.hpp"

#include "assembly/ring_beam.hpp"
#include "assembly/solid_rim_elements.hpp"

namespace hygear {

int ring_contact_size(const FlexibleRing& ring) {
  if (ring.is_solid()) return solid_contact_size(*ring.solid);
  return ring.reduced() ? ring.retained_modes : 6;
}

void update_ring_contact(const Model& model, const DofMap& dofs, int mesh, double theta,
                         MeshCoupling& mc) {
  const GearMesh& m = model.meshes[mesh];
  const int r = model.flexible_ring_of(m.body_a);
  const FlexibleRing& ring = model.flexible_rings[r];
  if (ring.is_solid()) {  // the flank patches either side of the contact; no bubble
    const int size = static_cast<int>(mc.dofs.size()) - mc.lumped;
    mc.ring_element =
        solid_contact_row(*ring.solid, theta, m.radius_a, mc.normal, dofs.ring_first(r), size,
                          mc.dofs.data() + mc.lumped, mc.g.data() + mc.lumped,
                          mc.h.size() ? mc.h.data() + mc.lumped : nullptr);
    mc.series_compliance = 0;
    return;
  }
  const RingPoint p = ring_point(ring.mesh, theta);
  const double nx = mc.normal.x(), ny = mc.normal.y();
  const Eigen::Matrix<double, 6, 1> row = ring_contact_row(p, m.radius_a, nx, ny);
  const int first = dofs.ring_first(r);
  mc.ring_element = p.element;
  mc.series_compliance = ring.bubble ? ring_bubble_compliance(ring.mesh, p, m.radius_a, nx, ny) : 0;
  if (ring.reduced()) {  // g = modes^T row over every mode; the residual in series
    const RingBasis& b = *ring.basis;
    for (int k = 0; k < ring.retained_modes; ++k) {
      double gk = 0;
      for (int i = 0; i < 6; ++i) gk += b.modes(p.dofs[i], k) * row(i);
      mc.dofs[mc.lumped + k] = first + k;
      mc.g(mc.lumped + k) = gk;
    }
    mc.series_compliance += row.dot(b.residual[p.element] * row);
    return;
  }
  for (int i = 0; i < 6; ++i) {
    mc.dofs[mc.lumped + i] = first + p.dofs[i];
    mc.g(mc.lumped + i) = row(i);  // the ring is gear a: + its motion along n
  }
}

}  // namespace hygear
