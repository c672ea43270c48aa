// The DEM of polyhedral bodies (Nassauer, Liedke & Kuna 2016, §2; doi 10.1007/s40571-015-0097-9):
// DemSolver<Detector, NormalLaw, Friction> owns the bodies and runs one contact loop, written once:
//
//   broad phase (bounding spheres in a cell grid, broad_phase.hpp)
//   → Detector::detect(A, B): Vo, Co, n (A into B), d          (kernels/detectors)
//     (two true spheres: their exact lens, kernels::sphereLens, whatever the detector)
//   → ḋ = (v_A(Co) − v_B(Co))·n, positive while closing
//   → Fn = NormalLaw::force(params, geometry, ḋ)              (kernels/contact; ≥ 0 but for hertz_liggghts)
//   → F_t = Friction::force(params, Fn, v_t) on A, v_t the tangential part of v_A(Co) − v_B(Co)
//   → on B: +Fn n − F_t, on A: −Fn n + F_t, both at Co, with the torques (Co − x)×F about each centroid.
//
// Time integration (rigid_body.hpp): Velocity Verlet for translation, the symmetric free-rotor splitting for
// rotation, as kick–drift–kick so that it shares one step with the SPH solver:
//   kickDrift(dt): v += ½dt F/m, L += ½dt T; x += dt v, rotate;    computeForces();    kick(dt): the second
//   half.
// Pair parameters (Law::Params, Friction::Params) are mixed from the two bodies' materials for every contact
// (a few flops; no per-pair state: the laws are history-free).
//
// A scene pays only for what moves: a fixed body's world shape is placed once; a prescribed one follows its
// motion (placed every step), never searched against other immobile bodies; without a free body there is no
// broad phase at all (broad_phase.hpp: only pairs with a free body are candidates). The broad phase is a
// Verlet list (dem::VerletPairs: pairs within the bounding spheres plus a skin of 0.2 × the median radius,
// listed again when a body moved half the skin; every step tests only those), and the angular velocities are
// those of the bodies in a pair: the same pairs and forces bit for bit, at a fraction of the cost when a few
// grains move among many tiles.
//
// Threads (OpenMP): the bodies are placed in parallel, the broad phase queries in parallel (its list sorted
// after), and the candidate pairs' contacts are evaluated in parallel into one record per pair; the forces
// are then added to the bodies serially in pair order, so the result is the same bit for bit on any number of
// threads.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "dem/broad_phase.hpp"
#include "dem/rigid_body.hpp"
#include "geometry/convex_polyhedron.hpp"
#include "kernels/concepts.hpp"
#include "kernels/contact/smoothed_coulomb.hpp"
#include "kernels/detectors/sphere_lens.hpp"

namespace demsph::dem {

/// One DEM body: its rigid-body state, its shape in its principal frame, its material.
/// A true sphere (sphereRadius > 0) meets another true sphere through their exact lens; its `local`
/// polyhedron is only its picture (VTK output); `run` (run/scene.cpp) lets spheres meet only spheres.
struct DemBody {
  std::string name;
  RigidBody body;
  geometry::ConvexPolyhedron local;  ///< centroid at the origin, axes principal
  kernels::Material material;
  double sphereRadius = 0.0;  ///< > 0: a true sphere of this radius [m]; 0: the polyhedron `local`

  bool isSphere() const { return sphereRadius > 0.0; }
  /// The radius of the body's bounding sphere about its centroid [m] (a sphere's own radius).
  double radius() const { return isSphere() ? sphereRadius : local.boundingRadius(); }
  /// Its mass as the laws see it: infinite for a body that forces do not move [kg].
  double contactMass() const { return body.motion == Motion::Free ? body.mass : INFINITY; }
};

struct DemParams {
  Vec3 gravity = Vec3::Zero();           ///< body force per unit mass on free bodies [m/s²]
  PeriodicBox box;                       ///< periodic axes (others unbounded)
  double frictionRegularization = 1e-3;  ///< v_r of the smoothed Coulomb law [m/s]
};

/// One contact of the last force evaluation.
struct Contact {
  std::uint32_t a = 0, b = 0;           ///< body indices, a < b
  Vec3 point = Vec3::Zero();            ///< Co [m], next to body a (b's periodic image is met there)
  Vec3 normal = Vec3::Zero();           ///< unit, from a into b [-]
  double volume = 0.0;                  ///< Vo [m³]
  double depth = 0.0;                   ///< d [m]
  double approachRate = 0.0;            ///< ḋ [m/s]
  double normalForce = 0.0;             ///< Fn [N] (on b along +normal)
  Vec3 tangentialForce = Vec3::Zero();  ///< friction force on a [N]
};

/// The powers of the contacts of one force evaluation [W] (DemSolver::contactPower; the power_balance
/// monitor, docs/validation.md "Power balance"). Each normal force is split into its elastic part Fe (the
/// law at ḋ = 0) and the rest, the damping Fn − Fe (with the clip at Fn = 0 of the volume laws: all of the
/// rest). The relative velocity (ḋ its normal part, v_t the rest) is the bodies' when it is called: after a
/// step's second kick, the full-step velocity, with which the trapezoidal rule over the steps gives the
/// step's kinetic energy change exactly (Velocity Verlet: −½dt F·v at the half step telescopes); the
/// half-step rate the law saw would leave an O(dt/t_c) bias (8 % of the energy lost at t_c/50).
struct ContactPower {
  double damping = 0.0;   ///< Σ (Fn − Fe) ḋ: the energy the damping takes [W]
  double friction = 0.0;  ///< Σ −F_t·v_t: the energy friction takes [W]
  double elastic = 0.0;   ///< Σ Fe ḋ: the rate at which the contacts' elastic forces store energy [W]
};

/// The area of the largest face of a body's polyhedron [m²]; 0 for a true sphere (it has no face).
inline double largestFaceArea(const DemBody& b) {
  if (b.isSphere()) return 0.0;
  const std::vector<geometry::Vec3>& v = b.local.vertices();
  double largest = 0.0;
  for (const geometry::Face& f : b.local.faces()) {
    Vec3 twice = Vec3::Zero();  // Σ v_k × v_(k+1): twice the area vector of the planar loop
    for (std::size_t k = 0; k < f.loop.size(); ++k)
      twice += v[f.loop[k]].cross(v[f.loop[(k + 1) % f.loop.size()]]);
    largest = std::max(largest, 0.5 * twice.norm());
  }
  return largest;
}

/// Impacts are resolved by this many steps in the automatic DEM step (dt = t_c / kStepsPerContact) [-].
inline constexpr double kStepsPerContact = 50.0;

template <kernels::ContactDetector Detector, kernels::NormalLaw Law, kernels::FrictionLaw Friction>
class DemSolver {
 public:
  DemSolver(std::vector<DemBody> bodies, DemParams params) : bodies_(std::move(bodies)), params_(params) {
    world_.resize(bodies_.size());
    spheres_.resize(bodies_.size());
    placed_.assign(bodies_.size(), 0);
    placedPose_.resize(bodies_.size());
    updateWorldShapes();
    computeForces();
  }

  /// The first half kick with the current forces, then the drift over dt; periodic positions are wrapped.
  void kickDrift(double dt) {
    for (DemBody& b : bodies_) {
      dem::kick(b.body, 0.5 * dt);
      dem::drift(b.body, dt);
      b.body.x = params_.box.wrap(b.body.x);
    }
    updateWorldShapes();
  }

  /// The second half kick with the forces of computeForces().
  void kick(double dt) {
    for (DemBody& b : bodies_) dem::kick(b.body, 0.5 * dt);
  }

  /// One full step: kickDrift, computeForces, kick.
  void step(double dt) {
    kickDrift(dt);
    computeForces();
    kick(dt);
  }

  /// Gravity and the contact forces at the current positions (replacing the previous forces).
  void computeForces() {
    for (DemBody& b : bodies_) {
      b.body.force = b.body.motion == Motion::Free ? Vec3(b.body.mass * params_.gravity) : Vec3::Zero();
      b.body.torque = Vec3::Zero();
    }
    contacts_.clear();
    const bool anyFree = std::any_of(bodies_.begin(), bodies_.end(),
                                     [](const DemBody& b) { return b.body.motion == Motion::Free; });
    if (!anyFree) {  // no body that forces move: nothing can come into contact
      pairs_.clear();
      return;
    }
    pairs_.clear();
    verlet_.find(spheres_, params_.box, pairs_);
    omega_.resize(bodies_.size());  // the bodies of a pair only (a plate of many tiles has few in reach)
    for (const CandidatePair& pair : pairs_) {
      omega_[pair.a] = bodies_[pair.a].body.omega();
      omega_[pair.b] = bodies_[pair.b].body.omega();
    }
    // Each pair's contact in parallel (one record per pair), then the forces in pair order.
    results_.resize(pairs_.size());
    touching_.assign(pairs_.size(), 0);
    const std::ptrdiff_t count = std::ptrdiff_t(pairs_.size());
#pragma omp parallel if (count > kParallelPairs)
    {
      // Periodic images, per thread and per body b (one body's image keeps its sizes: thread_local storage
      // that is reused from step to step without allocating).
      thread_local std::vector<geometry::ConvexPolyhedron> images;
      if (images.size() < bodies_.size()) images.resize(bodies_.size());
#pragma omp for schedule(dynamic, 1)
      for (std::ptrdiff_t k = 0; k < count; ++k) results_[std::size_t(k)] = contact(std::size_t(k), images);
    }
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const CandidatePair& pair = pairs_[k];
      const Contact& c = results_[k];
      if (!touching_[k]) continue;
      const Vec3 onB = c.normalForce * c.normal - c.tangentialForce;
      addForce(pair.b, onB, c.point - pair.shift);
      addForce(pair.a, Vec3(-onB), c.point);
      contacts_.push_back(c);
    }
  }

  /// Add an external force [N] at a world point [m] to body i (for the coupling).
  void addForce(std::size_t i, const Vec3& force, const Vec3& point) {
    RigidBody& b = bodies_[i].body;
    b.force += force;
    b.torque += (point - b.x).cross(force);
  }

  /// The automatic step: min over the free bodies of t_c / kStepsPerContact, with the body's reduced values
  /// of two equal bodies (mass m/2, radius r/2; a conservative bound for a body on a wall) against every
  /// material present, and t_c the shorter of the law's impact duration at `speed` [m/s] (contactTime: a
  /// sphere) and the duration of its largest face landing flat on a face (faceContactTime: the stiffest
  /// contact a polyhedron can have; a cube's is about 1/4 of its sphere's, which left 12 steps in it).
  /// Infinite if no body is free.
  double contactTimeStep(double speed) const {
    double dt = std::numeric_limits<double>::infinity();
    for (const DemBody& a : bodies_) {
      if (a.body.motion != Motion::Free) continue;
      const double r = 0.5 * a.radius(), m = 0.5 * a.body.mass, area = largestFaceArea(a);
      for (const DemBody& b : bodies_) {
        if (&b != &a && b.material.E == a.material.E && b.material.nu == a.material.nu) continue;
        const typename Law::Params p = Law::mix(a.material, b.material, kernels::PairScale{r, r, m, m});
        dt = std::min({dt, Law::contactTime(p, m, r, speed) / kStepsPerContact,
                       Law::faceContactTime(p, m, area) / kStepsPerContact});
      }
    }
    return dt;
  }

  std::span<const DemBody> bodies() const {
    return bodies_;
  }
  std::span<DemBody> bodies() {
    return bodies_;
  }
  /// Body i's shape placed in the world at its current pose.
  const geometry::ConvexPolyhedron& worldShape(std::size_t i) const {
    return world_[i];
  }
  const std::vector<Contact>& contacts() const {
    return contacts_;
  }
  /// Broad-phase candidate pairs of the last force evaluation.
  std::size_t candidateCount() const {
    return pairs_.size();
  }
  const DemParams& params() const {
    return params_;
  }

  /// The powers of the contacts of the last force evaluation (ContactPower) [W]: a pass over contacts() that
  /// re-evaluates each law at ḋ = 0, apart from the force loop (which it leaves alone).
  ContactPower contactPower() const {
    ContactPower p;
    for (const Contact& c : contacts_) {
      const DemBody& A = bodies_[c.a];
      const DemBody& B = bodies_[c.b];
      const kernels::PairScale scale{A.radius(), B.radius(), A.contactMass(), B.contactMass()};
      const kernels::ContactGeometry g{true, c.volume, c.point, c.normal, c.depth};
      const double elastic = Law::force(Law::mix(A.material, B.material, scale), g, 0.0);
      // v_A − v_B at the contact point now, B's lever by minimum image (b met through a periodic image).
      const Vec3 vA = A.body.v + A.body.omega().cross(c.point - A.body.x);
      const Vec3 vB = B.body.v + B.body.omega().cross(params_.box.minimumImage(B.body.x, c.point));
      const Vec3 vrel = vA - vB;
      const double rate = vrel.dot(c.normal);
      p.damping += (c.normalForce - elastic) * rate;
      p.elastic += elastic * rate;
      if constexpr (!std::is_same_v<Friction, kernels::NoFriction>) {
        const Vec3 vt = vrel - rate * c.normal;
        p.friction -= c.tangentialForce.dot(vt);
      }
    }
    return p;
  }

  /// Total kinetic energy of the free bodies, translational and rotational [J].
  double kineticEnergy() const {
    double e = 0.0;
    for (const DemBody& b : bodies_) e += b.body.motion == Motion::Free ? b.body.kineticEnergy() : 0.0;
    return e;
  }

 private:
  // Below these counts a sub-step's loop runs on one thread: measured on the slurry's sub-cycled DEM
  // (docs/slurry.md), a parallel region per sub-step over cheap items (a prescribed tile's translation, a
  // pair whose bounding spheres barely meet) cost more than it saved, two threads slower than one. The
  // results do not depend on it (one record per item, summed in order).
  static constexpr std::ptrdiff_t kParallelPairs = 8;
  static constexpr std::ptrdiff_t kParallelPlacements = 4096;
  /// Place the bodies' shapes at their poses: a free body from its local shape every step; a fixed one once
  /// (again only if its pose was changed from outside, through bodies()); a prescribed one that only
  /// translated by shifting its world shape, else from its local shape.
  void updateWorldShapes() {
    moved_.clear();  // the bodies to place (a serial scan; the placing in parallel when there are many)
    for (std::uint32_t i = 0; i < bodies_.size(); ++i) {
      const geometry::Pose pose = bodies_[i].body.pose();
      if (!placed_[i] || bodies_[i].body.motion == Motion::Free || pose.position != placedPose_[i].position ||
          pose.orientation.coeffs() != placedPose_[i].orientation.coeffs())
        moved_.push_back(i);
    }
    const std::ptrdiff_t count = std::ptrdiff_t(moved_.size());
#pragma omp parallel for schedule(dynamic, 16) if (count > kParallelPlacements)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
      const std::size_t i = moved_[std::size_t(k)];
      const DemBody& b = bodies_[i];
      const geometry::Pose pose = b.body.pose();
      const bool turned = !placed_[i] || pose.orientation.coeffs() != placedPose_[i].orientation.coeffs();
      if (!turned && b.body.motion != Motion::Free) {
        // A prescribed body that moved without turning (its known motion, a translation): shift the shape
        // (no copy of its faces; the shift of every step rounds in the vertices, ~1e-16 of their
        // coordinates).
        world_[i].assignTransformed(world_[i], geometry::Pose{Vec3(pose.position - placedPose_[i].position),
                                                              geometry::Quat::Identity()});
      } else {
        world_[i].assignTransformed(b.local, pose);
      }
      spheres_[i] = dem::BoundingSphere{b.body.x, b.radius(), b.body.motion == Motion::Free};
      placed_[i] = 1;
      placedPose_[i] = pose;
    }
  }

  /// The contact geometry of a candidate pair (b met through its periodic image shifted by pair.shift).
  kernels::ContactGeometry geometryOf(const CandidatePair& pair,
                                      std::vector<geometry::ConvexPolyhedron>& images) const {
    const DemBody& A = bodies_[pair.a];
    const DemBody& B = bodies_[pair.b];
    if (A.isSphere() && B.isSphere())
      return kernels::sphereLens(A.body.x, A.sphereRadius, B.body.x + pair.shift, B.sphereRadius);
    const bool shifted = pair.shift.squaredNorm() > 0.0;
    geometry::ConvexPolyhedron& image = images[pair.b];
    if (shifted)
      image.assignTransformed(world_[pair.b], geometry::Pose{pair.shift, geometry::Quat::Identity()});
    return Detector::detect(world_[pair.a], shifted ? image : world_[pair.b]);
  }

  /// The contact of candidate pair k (touching_[k] records whether there is one); nothing is added to the
  /// bodies.
  Contact contact(std::size_t k, std::vector<geometry::ConvexPolyhedron>& images) {
    const CandidatePair& pair = pairs_[k];
    const DemBody& A = bodies_[pair.a];
    const DemBody& B = bodies_[pair.b];
    const kernels::ContactGeometry g = geometryOf(pair, images);
    touching_[k] = g.touching;
    if (!g.touching) return Contact{};
    const Vec3 vA = A.body.v + omega_[pair.a].cross(g.point - A.body.x);
    const Vec3 vB = B.body.v + omega_[pair.b].cross(g.point - pair.shift - B.body.x);
    const Vec3 vrel = vA - vB;
    const double rate = vrel.dot(g.normal);
    const kernels::PairScale scale{A.radius(), B.radius(), A.contactMass(), B.contactMass()};
    const double Fn = Law::force(Law::mix(A.material, B.material, scale), g, rate);
    Vec3 Ft = Vec3::Zero();
    if constexpr (!std::is_same_v<Friction, kernels::NoFriction>) {
      const Vec3 vt = vrel - rate * g.normal;
      Ft = Friction::force(Friction::mix(A.material, B.material, params_.frictionRegularization), Fn, vt);
    }
    return Contact{pair.a, pair.b, g.point, g.normal, g.volume, g.depth, rate, Fn, Ft};
  }

  std::vector<DemBody> bodies_;
  DemParams params_;
  std::vector<geometry::ConvexPolyhedron> world_;
  std::vector<dem::BoundingSphere> spheres_;
  std::vector<CandidatePair> pairs_;
  dem::VerletPairs verlet_;       ///< the broad phase, listed again only when a body moved skin/2
  std::vector<Contact> results_;  ///< per candidate pair: its contact (valid where touching_)
  std::vector<char> touching_;    ///< per candidate pair
  std::vector<Contact> contacts_;
  std::vector<Vec3> omega_;           ///< world angular velocities at the force evaluation [rad/s]
  std::vector<char> placed_;          ///< per body: its world shape placed at placedPose_
  std::vector<std::uint32_t> moved_;  ///< updateWorldShapes: the bodies it places
  std::vector<geometry::Pose> placedPose_;
};

}  // namespace demsph::dem
