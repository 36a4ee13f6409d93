// Small fixed-size vector type used throughout (Eigen, no dynamic allocation).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace stalk::base {
using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
}  // namespace stalk::base
