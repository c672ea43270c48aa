// A coupling::DemSide test double over plain bodies with their world shapes, which is all the coupling loop
// reads; the loads the loop adds are kept in load_ (verification/coupling/wall_coupling_test.cpp,
// verification/extremes/coupling_extremes_test.cpp).
#pragma once

#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "coupling/dem_side.hpp"

namespace demsph::verification {

/// A DemSide over plain bodies with their world shapes (the loop reads nothing else).
class StaticBodies final : public coupling::DemSide {
 public:
  explicit StaticBodies(std::vector<dem::DemBody> b) : bodies_(std::move(b)) {
    for (const dem::DemBody& d : bodies_) world_.push_back(d.local.transformed(d.body.pose()));
    load_.assign(bodies_.size(), {geometry::Vec3::Zero(), geometry::Vec3::Zero()});
    force_.assign(bodies_.size(), geometry::Vec3::Zero());
  }
  void kickDrift(double) override {}
  void computeForces() override {}
  void kick(double) override {}
  std::span<const dem::DemBody> bodies() const override { return bodies_; }
  const geometry::ConvexPolyhedron& worldShape(std::size_t i) const override { return world_[i]; }
  void addLoad(std::size_t i, const geometry::Vec3& f, const geometry::Vec3& t) override {
    load_[i].first += f;
    load_[i].second += t;
    force_[i] += f;
  }
  std::span<const geometry::Vec3> loadForces() const override { return force_; }
  double contactTimeStep(double) const override { return 0.0; }
  std::size_t contactCount() const override { return 0; }
  std::span<const dem::Contact> contacts() const override { return {}; }
  std::size_t candidateCount() const override { return 0; }
  double kineticEnergy() const override { return 0.0; }
  std::string_view detectorName() const override { return ""; }
  std::string_view lawName() const override { return ""; }
  std::string_view frictionName() const override { return ""; }
  /// Move body i to `pose` (its centroid and orientation; the world shape follows).
  void place(std::size_t i, const geometry::Pose& pose) {
    bodies_[i].body.x = pose.position;
    bodies_[i].body.q = pose.orientation;
    world_[i] = bodies_[i].local.transformed(pose);
  }
  std::vector<std::pair<geometry::Vec3, geometry::Vec3>> load_;

 private:
  std::vector<dem::DemBody> bodies_;
  std::vector<geometry::ConvexPolyhedron> world_;
  std::vector<geometry::Vec3> force_;  ///< loadForces(): load_'s forces [N]
};

}  // namespace demsph::verification
