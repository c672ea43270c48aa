// C++20 concepts that the header-only variants of kernels/ satisfy. Each axis of variation (smoothing kernel,
// EOS, viscosity, normal law, friction, wall coupling, contact detector) gets one concept here as it arrives;
// the per-axis registries (Boost.Mp11 type lists + JSON names) live in registry.hpp.
#pragma once

#include <concepts>
#include <string_view>

#include "geometry/convex_polyhedron.hpp"

namespace demsph::kernels {

/// What a polyhedron–polyhedron detector emits, and nothing else (laws never see shapes).
/// Conventions as geometry::OverlapResult: normal from A into B, force on B = +Fn·normal.
struct ContactGeometry {
  bool touching = false;                            ///< false: no contact (separated or zero volume)
  double volume = 0.0;                              ///< overlap volume Vo [m³]
  geometry::Vec3 point = geometry::Vec3::Zero();    ///< where the force acts (overlap centroid Co) [m]
  geometry::Vec3 normal = geometry::Vec3::Zero();   ///< unit, from A into B [-]
  double depth = 0.0;                               ///< indentation depth d [m]
};

/// A contact detector: a stateless type with a JSON name and a pure detect(A, B) on world-placed bodies.
template <class D>
concept ContactDetector = requires(const geometry::ConvexPolyhedron& a, const geometry::ConvexPolyhedron& b) {
  { D::name } -> std::convertible_to<std::string_view>;
  { D::detect(a, b) } -> std::same_as<ContactGeometry>;
};

}  // namespace demsph::kernels
