#pragma once
// The ring side of a ring-planet mesh when the ring is an FE rim (issue 10): the contact sits
// where the planet meshes, on the ray of the planet centre, and moves along the rim as the
// carrier turns. Its six DOFs are those of the element under it and its row is
// ring_contact_row at the mesh's pitch point (the ring's working pitch radius) along the
// in-plane part of the mesh normal; the element's bubble compliance along the same load goes in
// series with the mesh spring (doc/theory.md §14). On a plane-stress rim the contact takes the
// two flank patches either side of it (solid_rim_elements.hpp).
#include "assembly/mesh_coupling.hpp"

namespace hygear {

/// Entries a ring-planet mesh takes from its FE ring: the six DOFs of the element under the
/// contact, or every retained mode of a reduced ring (their row: modes^T times the element's,
/// the element's residual flexibility joining the bubble in series).
int ring_contact_size(const FlexibleRing& ring);

/// Writes the ring entries of mc in place (after its mc.lumped rigid-body entries, which with
/// mc.normal must be current): dofs, g, ring_element, series_compliance. theta: the contact's
/// angle (the line of centres ring -> planet) [rad]. No allocation.
void update_ring_contact(const Model& model, const DofMap& dofs, int mesh, double theta,
                         MeshCoupling& mc);

}  // namespace hygear
