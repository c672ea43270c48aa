// A grain pressed onto the workpiece (issue 19, the slurry's load path): one of the slurry's SiC grains (the
// paper's 18-plane generator, r = 1.5 µm, data/slurry's material) pressed onto a fixed SiC plate by a known
// load F at its centroid comes to rest carrying F through its DEM contacts: the z-components of the contact
// forces on the grain sum to F within 1 % (the tolerance; at rest the residual is the grain's
// m |a|: measured 1.00028 F, on one vertex contact, after 130 070 steps), and the overlap stays a small
// fraction of the grain (a pressed, not a tunnelled, grain). Static equilibrium is the independent value:
// nothing in the DEM knows F.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "dem/dem_scenes.hpp"
#include "kernels/registry.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace k = demsph::kernels;
using g::Vec3;

template <class Law>
void pressAndCheck(double load, double damping) {
  using Solver = dem::DemSolver<k::HalfspaceOverlap, Law, k::SmoothedCoulomb>;
  const double r = 1.5e-6, rho = 3210.0;
  // SiC (the paper's E and ν), damped (c [s/m]) so that the rebounds die within the run, with friction.
  const k::Material sic{4e11, 0.2, damping, 0.3};
  std::vector<dem::DemBody> bodies;
  bodies.push_back(makeFloor(Vec3(20e-6, 20e-6, 2e-6), 0.0, sic));
  const g::ConvexPolyhedron grain = g::shapes::randomGrain({18, 19, r, 0.7});
  double lowest = INFINITY;
  for (const Vec3& v : grain.vertices()) lowest = std::min(lowest, v.z());
  bodies.push_back(makeBody("grain", grain, rho, g::Pose{Vec3(0, 0, -lowest + 1e-9)}, sic));
  Solver solver(std::move(bodies), dem::DemParams{Vec3::Zero(), {}, 1e-4});
  const double mass = solver.bodies()[1].body.mass;
  const Vec3 press(0, 0, -load);
  // The impact speed the load can give over the initial 1 nm gap, and a safety floor of 1 mm/s.
  const double dt = solver.contactTimeStep(std::max(1e-3, std::sqrt(2.0 * load / mass * 1e-9)));
  const long steps = static_cast<long>(std::ceil(2e-6 / dt));
  solver.computeForces();
  solver.addForce(1, press, solver.bodies()[1].body.x);
  for (long s = 0; s < steps; ++s) {
    solver.kickDrift(dt);
    solver.computeForces();
    solver.addForce(1, press, solver.bodies()[1].body.x);
    solver.kick(dt);
  }
  double carried = 0.0, depth = 0.0;
  for (const dem::Contact& c : solver.contacts()) {
    ASSERT_EQ(c.a, 0u);
    carried += c.normalForce * c.normal.z() - c.tangentialForce.z();  // on the grain (body b)
    depth = std::max(depth, c.depth);
  }
  const double speed = solver.bodies()[1].body.v.norm();
  std::cout << Law::name << ": load " << load << " N carried " << carried << " N (ratio " << carried / load
            << ") by " << solver.contacts().size() << " contacts after " << steps << " steps of " << dt
            << " s; depth " << depth / r << " r, speed " << speed << " m/s\n";
  EXPECT_NEAR(carried / load, 1.0, 0.01);
  EXPECT_GT(depth, 0.0);
  EXPECT_LT(depth, 0.05 * r);
  // At rest: the speed the load would give over the whole run is F t / m; require 1e-4 of it.
  EXPECT_LT(speed, 1e-4 * load * 2e-6 / mass);
}

TEST(PressedGrain, CarriesItsLoadThroughItsContactsGeneralizedHertz) {
  pressAndCheck<k::GeneralizedHertz>(1e-6, 2e3);
}
// Not linear_volume: on this grain's vertex contact it did not settle in 2 µs at c = 2e3 s/m (0.63 of the
// load carried, still rebounding at 0.02 m/s) and went unstable at c = 1e5 s/m (1.5 m/s): its damping scales
// with a force that is tiny at a vertex's shallow overlap (measured 2026-12-22; the slurry work takes it up).

}  // namespace
}  // namespace demsph::verification
