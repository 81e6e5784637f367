#pragma once
// Linear-algebra vocabulary used everywhere. All quantities SI; world frame unless named.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace stemsim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

}  // namespace stemsim
