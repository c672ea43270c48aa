// The DEM as the coupled run sees it: one type-erased interface over DemSolver<Detector, Law, Friction>, so
// that a coupled run is instantiated per fluid variant × wall coupling (not × the 18 DEM combinations too).
// The virtual calls are per step (kick, drift, force evaluation) and per body, never per particle pair.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "dem/dem_solver.hpp"
#include "kernels/registry.hpp"

namespace demsph::coupling {

using geometry::Vec3;

class DemSide {
 public:
  virtual ~DemSide() = default;
  /// DemSolver's step in its three parts: kickDrift(dt), computeForces(), kick(dt).
  virtual void kickDrift(double dt) = 0;
  virtual void computeForces() = 0;
  virtual void kick(double dt) = 0;
  virtual std::span<const dem::DemBody> bodies() const = 0;
  virtual const geometry::ConvexPolyhedron& worldShape(std::size_t i) const = 0;
  /// Add a force [N] and a torque about the centroid [N m] to body i (after computeForces, before kick).
  virtual void addLoad(std::size_t i, const Vec3& force, const Vec3& torque) = 0;
  /// Per body, the sum of the forces addLoad added since the last computeForces [N]: the fluid's part of
  /// each body's force (the coupling's reactions, a mean pressure gradient's force), kept apart from the
  /// contacts' for the monitors (body_load_split). Recorded beside the bodies' forces, it changes none.
  virtual std::span<const Vec3> loadForces() const = 0;
  virtual double contactTimeStep(double speed) const = 0;
  virtual std::size_t contactCount() const = 0;
  /// The contacts of the last force evaluation.
  virtual std::span<const dem::Contact> contacts() const = 0;
  /// Broad-phase pairs (overlapping bounding spheres, one body free) of the last force evaluation [-].
  virtual std::size_t candidateCount() const = 0;
  virtual double kineticEnergy() const = 0;
  /// The powers of the contacts of the last force evaluation [W] (dem::ContactPower; zero for a side
  /// without contacts).
  virtual dem::ContactPower contactPower() const { return {}; }
  virtual std::string_view detectorName() const = 0;
  virtual std::string_view lawName() const = 0;
  virtual std::string_view frictionName() const = 0;
};

template <class Detector, class Law, class Friction>
class DemSideOf final : public DemSide {
 public:
  DemSideOf(std::vector<dem::DemBody> bodies, const dem::DemParams& params)
      : solver_(std::move(bodies), params), loads_(solver_.bodies().size(), Vec3::Zero()) {}
  void kickDrift(double dt) override { solver_.kickDrift(dt); }
  void computeForces() override {
    solver_.computeForces();
    std::fill(loads_.begin(), loads_.end(), Vec3::Zero());
  }
  void kick(double dt) override { solver_.kick(dt); }
  std::span<const dem::DemBody> bodies() const override { return solver_.bodies(); }
  const geometry::ConvexPolyhedron& worldShape(std::size_t i) const override { return solver_.worldShape(i); }
  void addLoad(std::size_t i, const Vec3& force, const Vec3& torque) override {
    dem::RigidBody& b = solver_.bodies()[i].body;
    b.force += force;
    b.torque += torque;
    loads_[i] += force;
  }
  std::span<const Vec3> loadForces() const override { return loads_; }
  double contactTimeStep(double speed) const override { return solver_.contactTimeStep(speed); }
  std::size_t contactCount() const override { return solver_.contacts().size(); }
  std::span<const dem::Contact> contacts() const override { return solver_.contacts(); }
  std::size_t candidateCount() const override { return solver_.candidateCount(); }
  double kineticEnergy() const override { return solver_.kineticEnergy(); }
  dem::ContactPower contactPower() const override { return solver_.contactPower(); }
  std::string_view detectorName() const override { return kernels::nameOf<Detector>(); }
  std::string_view lawName() const override { return kernels::nameOf<Law>(); }
  std::string_view frictionName() const override { return kernels::nameOf<Friction>(); }

 private:
  dem::DemSolver<Detector, Law, Friction> solver_;
  std::vector<Vec3> loads_;  ///< loadForces() [N]
};

}  // namespace demsph::coupling
