#pragma once
// Numeric types shared by every layer.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>

namespace hygear {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Triplet = Eigen::Triplet<double, int>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;  ///< one degree [rad]
inline double deg2rad(double deg) {
  return deg * kPi / 180.0;
}
inline double rad2deg(double rad) {
  return rad * 180.0 / kPi;
}

}  // namespace hygear
