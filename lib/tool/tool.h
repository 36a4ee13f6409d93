// A rigid tool: a Shape placed in the world by a pose that moves with a prescribed velocity and
// spin, made of a material (for the contact parameters), with a sensor of the force and torque
// the specimen exerts on it and the work the tool has done on the specimen.
//
// Pose: world point x = position + R·p for a point p of the shape's frame; the pose advances
// each step by position += v Δt and R ← Q(ω Δt)·R (ω about the tool's position). The velocity
// of the tool's material point at x is v + ω × (x − position). Tools have infinite mass and
// radius in the contact law (DESIGN §5).
#pragma once

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "base/vec3.h"
#include "tool/shape.h"

namespace stalk::tool {

struct ToolMotion {
  Vec3 velocity = Vec3::Zero();          ///< m/s
  Vec3 angular_velocity = Vec3::Zero();  ///< rad/s, about the tool's position
};

struct ToolSensor {
  Vec3 force = Vec3::Zero();   ///< N, exerted by the specimen on the tool (last step)
  Vec3 torque = Vec3::Zero();  ///< N·m, about the tool's position
  double work = 0.0;           ///< J, done by the tool on the specimen since the start
  int n_contacts = 0;          ///< touching particles (last step)
};

class Tool {
 public:
  Tool(std::string name, std::unique_ptr<Shape> shape, int material, const Vec3& position,
       const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity());

  const std::string& name() const { return name_; }
  const Shape& shape() const { return *shape_; }
  int material() const { return material_; }
  const Vec3& position() const { return position_; }
  const Eigen::Quaterniond& rotation() const { return rotation_; }
  ToolMotion& motion() { return motion_; }
  const ToolMotion& motion() const { return motion_; }
  ToolSensor& sensor() { return sensor_; }
  const ToolSensor& sensor() const { return sensor_; }

  /// Signed distance and outward normal (world frame) for a world point.
  SurfacePoint closest(const Vec3& x) const;
  /// Velocity of the tool's material point at world point x.
  Vec3 velocity_at(const Vec3& x) const {
    return motion_.velocity + motion_.angular_velocity.cross(x - position_);
  }
  /// Moves the pose on by one step of the current motion.
  void advance(double dt);

 private:
  std::string name_;
  std::unique_ptr<Shape> shape_;
  int material_;
  Vec3 position_;
  Eigen::Quaterniond rotation_;
  Eigen::Matrix3d matrix_;  ///< R, kept with rotation_
  ToolMotion motion_;
  ToolSensor sensor_;
};

}  // namespace stalk::tool
