#pragma once
// Small fixed-size vector types used across simcore's public interface.
// Eigen's fixed-size types are used directly: no wrapper, no conversion cost.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace simcore {

using Vec3 = Eigen::Vector3d;  // mm unless a field says otherwise
using Vec2 = Eigen::Vector2d;
using Quat = Eigen::Quaterniond;

}  // namespace simcore
