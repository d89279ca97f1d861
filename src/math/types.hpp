// Fixed-size Eigen types used everywhere (STYLE.md: fixed sizes for 3- and 6-blocks).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace colibri {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

}  // namespace colibri
