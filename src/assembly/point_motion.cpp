#include "assembly/point_motion.hpp"

#include <cmath>

namespace hygear {

PointMotion point_motion(const Model& model, const DofMap& dofs, int body, const Vec3& arm,
                         const Configuration& config) {
  PointMotion pm;
  const Mat3 frame = body_frame(model, body, config);
  std::vector<Eigen::Matrix<double, 6, 1>> cols;
  for (int axis = 0; axis < 6; ++axis) {  // (a shaft node carries axes beyond the DOF set's)
    const Axis a = static_cast<Axis>(axis);
    const int g = dofs.index(body, a);
    if (g < 0) continue;
    const int k = static_cast<int>(a);
    Eigen::Matrix<double, 6, 1> col = Eigen::Matrix<double, 6, 1>::Zero();
    if (k < 3) {
      col.head<3>() = frame.col(k);
    } else {
      const Vec3 axis = frame.col(k - 3);
      col.head<3>() = axis.cross(arm);
      col.tail<3>() = axis;
    }
    pm.dofs.push_back(g);
    cols.push_back(col);
  }
  // Without translation DOFs (torsional set) a planet's centre rides rigidly on its pin:
  // u_p = theta_c z x r_pin, the carrier rotation's share of the point's motion.
  const Body& b = model.bodies[body];
  if (b.role == BodyRole::Planet && dofs.index(body, Axis::X) < 0 && !b.fixed) {
    const int carrier = model.stages[b.stage].carrier;
    const int gc = dofs.index(carrier, Axis::RZ);
    if (gc >= 0) {
      const Vec3 pin = body_position(model, body, config) - body_position(model, carrier, config);
      Eigen::Matrix<double, 6, 1> col = Eigen::Matrix<double, 6, 1>::Zero();
      col.head<3>() = Vec3::UnitZ().cross(pin);
      pm.dofs.push_back(gc);
      cols.push_back(col);
    }
  }
  pm.map.resize(6, static_cast<int>(cols.size()));
  for (std::size_t c = 0; c < cols.size(); ++c) pm.map.col(static_cast<int>(c)) = cols[c];
  return pm;
}

Vec3 body_position(const Model& model, int body, const Configuration& config) {
  const Body& b = model.bodies[body];
  if (b.role != BodyRole::Planet) return Vec3(0, 0, b.axial_position);
  const double psi = planet_angle(model, body, config);
  const double rc = model.stages[b.stage].carrier_radius;
  return Vec3(rc * std::cos(psi), rc * std::sin(psi), b.axial_position);
}

}  // namespace hygear
