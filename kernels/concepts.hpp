// C++20 concepts that the header-only variants of kernels/ satisfy. Each axis of variation (smoothing kernel,
// EOS, viscosity, normal law, friction, wall coupling, contact detector) gets one concept here as it arrives;
// the per-axis registries (Boost.Mp11 type lists + JSON names) live in registry.hpp.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <string_view>

#include "geometry/convex_polyhedron.hpp"
#include "kernels/contact/material.hpp"
#include "kernels/coupling/wall_contact.hpp"
#include "kernels/smoothing/kernel.hpp"

namespace demsph::kernels {

/// What a polyhedron–polyhedron detector emits, and nothing else (laws never see shapes).
/// Conventions as geometry::OverlapResult: normal from A into B, force on B = +Fn·normal.
struct ContactGeometry {
  bool touching = false;                           ///< false: no contact (separated or zero volume)
  double volume = 0.0;                             ///< overlap volume Vo [m³]
  geometry::Vec3 point = geometry::Vec3::Zero();   ///< where the force acts (overlap centroid Co) [m]
  geometry::Vec3 normal = geometry::Vec3::Zero();  ///< unit, from A into B [-]
  double depth = 0.0;                              ///< indentation depth d [m]
};

/// A contact detector: a stateless type with a JSON name and a pure detect(A, B) on world-placed bodies.
template <class D>
concept ContactDetector = requires(const geometry::ConvexPolyhedron& a, const geometry::ConvexPolyhedron& b) {
  { D::name } -> std::convertible_to<std::string_view>;
  { D::detect(a, b) } -> std::same_as<ContactGeometry>;
};

/// A normal force law (kernels/contact): stateless, Params mixed from the two bodies' materials, and the
/// normal force Fn [N] (positive: repulsive) from the contact geometry and the approach rate ḋ [m/s]
/// (positive while closing). The paper's laws clip at Fn ≥ 0; hertz_liggghts, like LIGGGHTS, does not.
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

/// A wall coupling (kernels/coupling): how the SPH fluid and a solid body act on each other. What the case
/// builder and the coupled loop need of every one: a JSON name, and the stand-off kFluidStandOffOverL in
/// [0, 1) [-]: the fluid's lattice sites are kept more than this × l outside a body (the contact laws' rest
/// distance at zero pressure; 0 where the fluid may start at the surface). The coupled loop
/// (reference/run/run_coupled_impl.hpp) runs one of two kinds: a contact law (WallContactLaw, applied by
/// coupling::FluidBodyCoupling) or the dummy particles (DummyParticleWall, coupling::DummyParticleCoupling);
/// registry.hpp checks that every member of WallCouplings is one of them for every smoothing kernel.
template <class W>
concept WallCoupling = requires {
  { W::name } -> std::convertible_to<std::string_view>;
  { W::kFluidStandOffOverL } -> std::convertible_to<double>;
}
&&(W::kFluidStandOffOverL >= 0.0 && W::kFluidStandOffOverL < 1.0);

/// A contact-law wall coupling for kernel K: per SPH particle and the closest point of a body's surface, the
/// particle's acceleration [m/s²] from a WallContact (distance, normal, relative velocity, density), with
/// Params made once from the fluid's constants. The body gets −m_a times it at the surface point (Newton's
/// third law, pair by pair), so the law must be a function of the contact alone: the loop relies on it, and
/// the property suite (verification/coupling/wall_coupling_properties_test.cpp) checks what follows from it.
template <class W, class K>
concept WallContactLaw = WallCoupling<W> && SmoothingKernel<K> &&
    requires(const WallFluid& f, const typename W::template Params<K>& p, const WallContact& c) {
  { W::template make<K>(f) } -> std::same_as<typename W::template Params<K>>;
  { W::template acceleration<K>(p, c) } -> std::same_as<Eigen::Vector3d>;
};

}  // namespace demsph::kernels
