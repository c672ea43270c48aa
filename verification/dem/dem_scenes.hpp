// Scenes shared by the DEM tests and benchmarks: bodies built from shapes, a floor, a random grain bed.
#pragma once

#include <string>
#include <vector>

#include "dem/dem_solver.hpp"
#include "geometry/shapes.hpp"

namespace demsph::verification {

/// A body of `shape` (in its shape frame) at `pose`, of uniform density [kg/m³].
inline dem::DemBody makeBody(std::string name, const geometry::ConvexPolyhedron& shape, double density,
                             const geometry::Pose& pose, const kernels::Material& material,
                             dem::Motion motion = dem::Motion::Free) {
  dem::DemBody b;
  b.name = std::move(name);
  b.body = dem::makeRigidBody(shape, density, pose, &b.local);
  b.body.motion = motion;
  b.material = material;
  return b;
}

/// A fixed box of size `size` whose top face is the plane z = top.
inline dem::DemBody makeFloor(const geometry::Vec3& size, double top, const kernels::Material& material) {
  return makeBody("floor", geometry::shapes::box(size), 1000.0,
                  geometry::Pose{geometry::Vec3(0, 0, top - 0.5 * size.z()), geometry::Quat::Identity()},
                  material, dem::Motion::Fixed);
}

}  // namespace demsph::verification
