// C++20 concepts that the header-only variants of kernels/ satisfy. Each axis of variation (smoothing kernel,
// EOS, viscosity, normal law, friction, wall coupling, contact detector) gets one concept here as it arrives;
// the per-axis registries (Boost.Mp11 type lists + JSON names) live in registry.hpp.
#pragma once

#include <concepts>
#include <string_view>

#include "geometry/convex_polyhedron.hpp"
#include "kernels/contact/material.hpp"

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

/// A normal force law (kernels/contact): stateless, Params mixed from the two bodies' materials, and the
/// normal force Fn [N] (positive: repulsive) from the contact geometry and the approach rate ḋ [m/s] (positive
/// while closing). The paper's laws clip at Fn ≥ 0; hertz_liggghts, like LIGGGHTS, does not.
/// contactTime(params, mass, radius, speed) estimates the duration of an impact, for the DEM time step;
/// faceContactTime(params, mass, area) the duration of a flat face of `area` [m²] landing on a flat face (the
/// stiffest contact a polyhedron can have; +inf for a law that does not see the overlap's shape).
template <class L>
concept NormalLaw = requires(const typename L::Params& p, const Material& m, const PairScale& s,
                             const ContactGeometry& g, double x) {
  { L::name } -> std::convertible_to<std::string_view>;
  { L::mix(m, m, s) } -> std::same_as<typename L::Params>;
  { L::force(p, g, x) } -> std::same_as<double>;
  { L::contactTime(p, x, x, x) } -> std::same_as<double>;
  { L::faceContactTime(p, x, x) } -> std::same_as<double>;
};

/// A friction law (kernels/contact): the tangential force on body A [N] from the normal force Fn [N] and the
/// tangential velocity of A relative to B at the contact point [m/s].
template <class F>
concept FrictionLaw = requires(const typename F::Params& p, const Material& m, double x,
                               const geometry::Vec3& v) {
  { F::name } -> std::convertible_to<std::string_view>;
  { F::mix(m, m, x) } -> std::same_as<typename F::Params>;
  { F::force(p, x, v) } -> std::same_as<geometry::Vec3>;
};

}  // namespace demsph::kernels
