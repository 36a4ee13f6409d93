#include "tool/tool.h"

#include <utility>

namespace stalk::tool {

Tool::Tool(std::string name, std::unique_ptr<Shape> shape, int material, const Vec3& position,
           const Eigen::Quaterniond& rotation)
    : name_(std::move(name)),
      shape_(std::move(shape)),
      material_(material),
      position_(position),
      rotation_(rotation.normalized()),
      matrix_(rotation_.toRotationMatrix()) {}

SurfacePoint Tool::closest(const Vec3& x) const {
  SurfacePoint s = shape_->closest(matrix_.transpose() * (x - position_));
  s.normal = matrix_ * s.normal;
  return s;
}

void Tool::advance(double dt) {
  position_ += motion_.velocity * dt;
  const Vec3 turn = motion_.angular_velocity * dt;
  if (const double angle = turn.norm(); angle > 0) {
    rotation_ = Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle)) * rotation_;
    rotation_.normalize();
    matrix_ = rotation_.toRotationMatrix();
  }
}

}  // namespace stalk::tool
