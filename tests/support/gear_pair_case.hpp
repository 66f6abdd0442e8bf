#pragma once
// The single spur pair of the transient verification tests, as YAML text: m_eq = 1013 kg,
// k = 1e8 N/m (natural frequency 50 Hz), zeta = 0.1, F0 = T / r_b1, driven so that the mesh
// frequency is r times the natural frequency, with a transmission error of amplitude
// error_ratio F0 / k.
#include <cmath>
#include <sstream>
#include <string>

namespace hygear::test {

namespace gear_pair {
constexpr double kStiffness = 1e8, kMeq = 1013.0, kTorque = 1000.0, kZeta = 0.1;
const double kRb1 = 0.05 * std::cos(20 * M_PI / 180), kRb2 = 0.1 * std::cos(20 * M_PI / 180);
inline double natural_frequency() {
  return std::sqrt(kStiffness / kMeq);
}  ///< [rad/s]
}  // namespace gear_pair

inline std::string gear_pair_case(double r, double error_ratio, const std::string& name = "pair") {
  using namespace gear_pair;
  const double omega_pinion = r * natural_frequency() / 20;  // mesh frequency Z1 w1 = r wn
  const double f0 = kTorque / kRb1;
  std::ostringstream y;
  y.precision(12);
  y << "name: " << name << "\nmodel: {dof_set: torsional}\nbodies:\n"
    << "  - {name: pinion, mass: 10, inertia: " << 2 * kMeq * kRb1 * kRb1 << "}\n"
    << "  - {name: wheel, mass: 20, inertia: " << 2 * kMeq * kRb2 * kRb2 << "}\n"
    << "meshes:\n  - {name: mesh, gears: [pinion, wheel], teeth: [20, 40], normal_module: 0.005,"
    << " face_width: 0.05, stiffness: " << kStiffness << ", damping_ratio: " << kZeta
    << ", error_amplitude: " << error_ratio * f0 / kStiffness << "}\n"
    << "loads:\n  input: {body: pinion, torque: " << kTorque
    << ", speed_rpm: " << omega_pinion * 60 / (2 * M_PI) << "}\n  output: {body: wheel}\n";
  return y.str();
}

}  // namespace hygear::test
