#pragma once
// The force of a bearing on its body from the bearing element's k u + c v (fixed frame): used
// by the transient's bearing outputs, the static bearing loads and the linearisation of
// load-dependent bearings (bearing_linearisation.hpp).
#include <vector>

#include "assembly/element.hpp"
#include "core/types.hpp"
#include "model/dof_map.hpp"

namespace hygear {

/// Force on `body` [N] (fixed frame; the spring pulls it back: -(k u + c v) on its translations
/// in the body frame `frame`). v may be null (static).
Vec3 bearing_force_on_body(const DofMap& dofs, const Element& e, int body, const Mat3& frame,
                           const Vec& u, const Vec* v);

class GearSystem;
struct Configuration;
/// Every bearing's force on its body at a static state q (fixed frame) [N].
std::vector<Vec3> static_bearing_forces(const GearSystem& system, const Configuration& config,
                                        const Vec& q);

}  // namespace hygear
