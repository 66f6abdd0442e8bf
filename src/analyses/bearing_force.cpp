#include "analyses/bearing_force.hpp"

#include "analyses/gear_system.hpp"

namespace hygear {

Vec3 bearing_force_on_body(const DofMap& dofs, const Element& e, int body, const Mat3& frame,
                           const Vec& u, const Vec* v) {
  Vec3 f = Vec3::Zero();
  const bool damped = v && e.c.size() > 0;
  for (std::size_t i = 0; i < e.dofs.size(); ++i) {
    if (dofs.body_of(e.dofs[i]) != body) continue;
    const int axis = static_cast<int>(dofs.axis_of(e.dofs[i]));
    if (axis > 2 || (dofs.housing_first() >= 0 && e.dofs[i] >= dofs.housing_first())) continue;
    double gi = 0;
    for (std::size_t j = 0; j < e.dofs.size(); ++j)
      gi += e.k(i, j) * u(e.dofs[j]) + (damped ? e.c(i, j) * (*v)(e.dofs[j]) : 0.0);
    f -= gi * frame.col(axis);
  }
  return f;
}

std::vector<Vec3> static_bearing_forces(const GearSystem& system, const Configuration& config,
                                        const Vec& q) {
  const Model& model = system.model();
  const int nm = static_cast<int>(model.meshes.size());
  std::vector<Vec3> out;
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    const int body = model.bearings[b].body;
    const Element e = system.assembler().element(nm + static_cast<int>(b), config);
    out.push_back(
        bearing_force_on_body(system.dofs(), e, body, body_frame(model, body, config), q, nullptr));
  }
  return out;
}

}  // namespace hygear
