// Rigid-body state of a polyhedral grain and its time integrator.
//
// State: centroid x, orientation q (unit quaternion, principal frame → world), linear velocity v and the
// angular momentum L in the WORLD frame; the inertia is diagonal in the body (principal) frame,
// I = diag(I1, I2, I3). The contact loop accumulates a world force F and a world torque T about the centroid.
//
// Integrator: velocity Verlet (kick–drift–kick), so one DEM step shares its structure with the SPH solver's:
//   kick(dt/2)   v += dt/2 · F/m,  L += dt/2 · T            (F, T from the previous force evaluation)
//   drift(dt)    x += dt · v;  q ← free-rotor flow of (q, L) over dt
//   recompute F, T at the new positions
//   kick(dt/2)
// The rotational drift is the symmetric splitting of the free-rotor Hamiltonian H = Σ_i Lb_i² / (2 I_i)
// (Lb = q⁻¹ L, body frame) into its three exactly integrable parts, composed as
//   R1(dt/2) R2(dt/2) R3(dt) R2(dt/2) R1(dt/2)
// (Dullweber, Leimkuhler & McLachlan, J. Chem. Phys. 107, 5840 (1997), doi 10.1063/1.474310; the quaternion
// form NO_SQUISH of Miller, Eleftheriou, Pattnaik, Ndirango, Newns & Martyna, J. Chem. Phys. 116, 8649
// (2002), doi 10.1063/1.1473654). The sub-flow Ri(τ) is the exact rotation about principal axis e_i by
// φ = τ Lb_i / I_i:  q ← q · AngleAxis(φ, e_i),  Lb ← AngleAxis(−φ, e_i) · Lb. Each sub-flow is a rotation,
// so the scheme is symplectic, time-reversible and second order; the energy error is bounded (no drift) and
// q·Lb = L is preserved up to round-off: the world L is not touched by the drift, and |L| is exactly
// conserved without torque. q is renormalised once per drift.
//
// Motion kinds: Free (the above), Fixed (kick and drift do nothing: the body keeps its pose and velocities,
// zero for a body made by makeRigidBody), Prescribed (x += dt · prescribedV, q ← AngleAxis(|ω| dt, ω̂) · q
// with ω = prescribedOmega; v and L are set from the prescribed values; forces are accumulated but ignored).
// Zero principal moments are treated defensively (the axis neither rotates nor contributes 1/I), although
// makeRigidBody rejects them: every real body has I1, I2, I3 > 0.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/convex_polyhedron.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/types.hpp"

namespace demsph::dem {

using geometry::Mat3;
using geometry::Quat;
using geometry::Vec3;

enum class Motion { Free, Fixed, Prescribed };

namespace detail {
/// 1/I for I > 0, else 0 (a massless axis takes no angular velocity) [1/(kg m²)].
inline double inverseOrZero(double inertia) {
  return inertia > 0.0 ? 1.0 / inertia : 0.0;
}
inline Vec3 inverseOrZero(const Vec3& inertia) {
  return Vec3(inverseOrZero(inertia.x()), inverseOrZero(inertia.y()), inverseOrZero(inertia.z()));
}
}  // namespace detail

struct RigidBody {
  double mass = 0.0;            ///< [kg]
  Vec3 inertia = Vec3::Zero();  ///< principal moments I1, I2, I3 (body frame = principal frame) [kg m²]
  Vec3 x = Vec3::Zero();        ///< centroid in the world [m]
  Quat q = Quat::Identity();    ///< unit, principal frame → world
  Vec3 v = Vec3::Zero();        ///< centroid velocity [m/s]
  Vec3 L = Vec3::Zero();        ///< angular momentum about the centroid, world frame [kg m²/s]
  Vec3 force = Vec3::Zero();    ///< accumulated by the contact loop, world [N]
  Vec3 torque = Vec3::Zero();   ///< accumulated by the contact loop, world, about the centroid [N m]
  Motion motion = Motion::Free;
  Vec3 prescribedV = Vec3::Zero();      ///< Prescribed only: centroid velocity, world [m/s]
  Vec3 prescribedOmega = Vec3::Zero();  ///< Prescribed only: angular velocity, world [rad/s]

  /// World angular velocity ω = q · (I⁻¹ (q⁻¹ L)) [rad/s].
  Vec3 omega() const {
    const Vec3 Lb = q.conjugate() * L;
    return q * detail::inverseOrZero(inertia).cwiseProduct(Lb).eval();
  }
  /// I⁻¹ in the world frame: R diag(1/I) Rᵀ [1/(kg m²)].
  Mat3 inverseInertiaWorld() const {
    const Mat3 R = q.toRotationMatrix();
    return R * detail::inverseOrZero(inertia).asDiagonal() * R.transpose();
  }
  /// ½ m v² + ½ L·ω [J].
  double kineticEnergy() const { return 0.5 * mass * v.squaredNorm() + 0.5 * L.dot(omega()); }
  /// Velocity of the material point at `worldPoint`: v + ω × (p − x) [m/s].
  Vec3 velocityAt(const Vec3& worldPoint) const { return v + omega().cross(worldPoint - x); }
  /// Sets L so that omega() returns `worldOmega`: L = q · (I (q⁻¹ ω)) [kg m²/s].
  void setOmega(const Vec3& worldOmega) {
    const Vec3 wb = q.conjugate() * worldOmega;
    L = q * inertia.cwiseProduct(wb).eval();
  }
  geometry::Pose pose() const { return geometry::Pose{x, q}; }
};

/// A free body at rest for `shapeInShapeFrame` of uniform `density` [kg/m³], placed in the world by
/// `shapePose`. The body frame is the principal frame (origin at the centroid, axes the principal axes in the
/// order of geometry::massProperties: I1 <= I2 <= I3), made right-handed. If `localOut` is not null, it
/// receives the shape in the body frame, so that localOut->transformed(body.pose()) is
/// shapeInShapeFrame.transformed( shapePose). Throws std::invalid_argument for a density or principal moment
/// that is not positive and finite.
inline RigidBody makeRigidBody(const geometry::ConvexPolyhedron& shapeInShapeFrame, double density,
                               const geometry::Pose& shapePose, geometry::ConvexPolyhedron* localOut) {
  if (!(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("makeRigidBody: density must be positive and finite, got " +
                                std::to_string(density));
  // A Pose written as Pose{p, {}} value-initialises Eigen's quaternion, whose default constructor leaves it
  // uninitialised (it is not Pose's Identity default): refuse anything that is not a unit quaternion.
  if (!(std::abs(shapePose.orientation.norm() - 1.0) < 1e-6))
    throw std::invalid_argument("makeRigidBody: the pose's orientation is not a unit quaternion (|q| = " +
                                std::to_string(shapePose.orientation.norm()) + ")");
  const geometry::MassProperties mp = geometry::massProperties(shapeInShapeFrame, density);
  for (int i = 0; i < 3; ++i)
    if (!(mp.principalMoments[i] > 0.0) || !std::isfinite(mp.principalMoments[i]))
      throw std::invalid_argument("makeRigidBody: principal moment I" + std::to_string(i + 1) +
                                  " must be positive and finite, got " +
                                  std::to_string(mp.principalMoments[i]));
  Mat3 R = mp.principalAxes;  // columns: principal axes in the shape frame
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  const Quat principalToShape = Quat(R).normalized();

  RigidBody body;
  body.mass = mp.mass;
  body.inertia = mp.principalMoments;
  body.x = shapePose.toWorld(mp.centroid);
  body.q = (shapePose.orientation * principalToShape).normalized();
  if (localOut) {
    // p_body = Rᵀ (p_shape − c)
    const Quat shapeToPrincipal = principalToShape.conjugate();
    *localOut =
        shapeInShapeFrame.transformed(geometry::Pose{-(shapeToPrincipal * mp.centroid), shapeToPrincipal});
  }
  return body;
}

/// A free true sphere at rest of `radius` [m] and uniform `density` [kg/m³] centred at `centre` [m]: the
/// exact mass properties (geometry::sphereMassProperties), orientation `orientation` (which only turns its
/// picture). Throws std::invalid_argument for a radius or density that is not positive and finite.
inline RigidBody makeSphereBody(double radius, double density, const Vec3& centre,
                                const Quat& orientation = Quat::Identity()) {
  if (!(radius > 0.0) || !std::isfinite(radius) || !(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("makeSphereBody: radius and density must be positive and finite, got " +
                                std::to_string(radius) + " m, " + std::to_string(density) + " kg/m^3");
  const geometry::MassProperties mp = geometry::sphereMassProperties(radius, density);
  RigidBody body;
  body.mass = mp.mass;
  body.inertia = mp.principalMoments;
  body.x = centre;
  body.q = orientation.normalized();
  return body;
}

/// Exact rotation about body axis `axis` (0, 1, 2) over `tau` [s] of the free rotor: q ← q·AngleAxis(φ, e_i),
/// Lb ← AngleAxis(−φ, e_i)·Lb with φ = τ Lb_i / I_i (nothing for I_i <= 0).
inline void freeRotorAxisFlow(Quat& q, Vec3& Lb, const Vec3& inertia, int axis, double tau) {
  if (!(inertia[axis] > 0.0)) return;
  const double phi = tau * Lb[axis] / inertia[axis];
  const Vec3 e = Vec3::Unit(axis);
  q = q * Quat(Eigen::AngleAxisd(phi, e));
  Lb = Eigen::AngleAxisd(-phi, e) * Lb;
}

/// The free-rotor flow over dt [s] of (q, Lb) by the symmetric splitting R1(dt/2) R2(dt/2) R3(dt) R2(dt/2)
/// R1(dt/2) (Dullweber et al. 1997; NO_SQUISH, Miller et al. 2002); q is renormalised at the end.
inline void freeRotorFlow(Quat& q, Vec3& Lb, const Vec3& inertia, double dt) {
  const double h = 0.5 * dt;
  freeRotorAxisFlow(q, Lb, inertia, 0, h);
  freeRotorAxisFlow(q, Lb, inertia, 1, h);
  freeRotorAxisFlow(q, Lb, inertia, 2, dt);
  freeRotorAxisFlow(q, Lb, inertia, 1, h);
  freeRotorAxisFlow(q, Lb, inertia, 0, h);
  q.normalize();
}

/// Half kick: v += halfDt · F/m, L += halfDt · T (Free only) [halfDt in s].
inline void kick(RigidBody& b, double halfDt) {
  if (b.motion != Motion::Free) return;
  b.v += (halfDt / b.mass) * b.force;
  b.L += halfDt * b.torque;
}

/// Drift over dt [s]: position and orientation (see the header comment); the world L of a free body is kept.
inline void drift(RigidBody& b, double dt) {
  switch (b.motion) {
    case Motion::Fixed:
      return;
    case Motion::Free: {
      b.x += dt * b.v;
      Vec3 Lb = b.q.conjugate() * b.L;
      freeRotorFlow(b.q, Lb, b.inertia, dt);
      return;
    }
    case Motion::Prescribed: {
      b.x += dt * b.prescribedV;
      const double w = b.prescribedOmega.norm();
      if (w > 0.0) b.q = (Quat(Eigen::AngleAxisd(w * dt, b.prescribedOmega / w)) * b.q).normalized();
      b.v = b.prescribedV;
      b.setOmega(b.prescribedOmega);
      return;
    }
  }
}

}  // namespace demsph::dem
