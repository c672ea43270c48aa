// Basic geometric types of demsph: Eigen vectors, planes, poses, and the geometry error.
// SI units: lengths in metres unless a caller works in another consistent unit (geometry is scale-free).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace demsph::geometry {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Half-space n·x <= offset with a unit outward normal n (the paper's Eq. 1 with n = a/|a|, offset = |a|).
struct Plane {
  Vec3 normal = Vec3::UnitZ();  ///< unit outward normal [-]
  double offset = 0.0;          ///< signed distance of the plane from the frame origin [m]

  /// n·x − offset: negative inside, zero on the plane, positive outside [m].
  double signedDistance(const Vec3& x) const { return normal.dot(x) - offset; }
};

/// Rigid placement of a body frame in the world: x_world = position + orientation * x_body.
/// Write Pose{p} or Pose{p, Quat::Identity()}, never Pose{p, {}}: the `{}` value-initialises Eigen's
/// quaternion, whose default constructor leaves it uninitialised (the Identity default below only applies to
/// an omitted member).
struct Pose {
  Vec3 position = Vec3::Zero();         ///< origin of the body frame in the world [m]
  Quat orientation = Quat::Identity();  ///< unit quaternion, body → world

  Vec3 toWorld(const Vec3& x) const { return position + orientation * x; }
  Vec3 rotate(const Vec3& v) const { return orientation * v; }
  Plane toWorld(const Plane& p) const {
    const Vec3 n = orientation * p.normal;
    return Plane{n, p.offset + n.dot(position)};
  }
};

/// Thrown for shapes that are not a bounded convex polyhedron with volume; the message names the shape.
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace demsph::geometry
