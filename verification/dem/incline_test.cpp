// Friction on an incline (kernels/contact/smoothed_coulomb.hpp through the contact loop): a flat tile
// (2a × 2a × a/4, a = 1 mm) resting face-down on a fixed floor under gravity tilted by θ, g (sin θ, 0, −cos
// θ), μ = 0.5 (friction angle 26.57°), started at rest at the equilibrium overlap of its face (Fn = E* k 2a δ
// = m g cos θ).
//  * Above the friction angle (θ = 35°) it slides with a = g (sin θ − μ cos θ) = 1.6088 m/s² (Coulomb),
//  measured
//    as v(T)/T: the friction reaches μ Fn within microseconds (v ≫ v_r), and the average Fn over the run is
//    m g cos θ within 5e-4. Tolerance 1 % (measured +0.4 %, the same at dt/2 and dt/4).
//    A tile, not a cube: friction acts at the contact, below the centroid, and its torque sets a cube rocking
//    on its front edge, a rocking the paper's damping (c ḋ times the elastic force) hardly damps; the cube
//    then bounces along chaotically and its mean acceleration is off by −2.7 … +5 % depending on dt
//    (docs/dem.md).
//  * Below it (θ = 15°) a history-free law cannot stick: a block under a steady Fn creeps at
//    v_creep = v_r tan θ / sqrt(μ² − tan² θ) = 0.634 v_r: the creep is bounded by the regularisation (→ 0
//    with v_r), while the 35° tile reaches 300 v_r. The mean speed over the second half must be v_creep
//    within 5 % for v_r = 1e-3 and 1e-4 m/s (measured +0.0 % and +3.3 %: the small normal oscillation left
//    modulates it). (The linear part of the law is a damper of rate ~2.5 μ Fn/(m v_r) on the contact point;
//    with v_r = 1e-5 m/s it is beyond this step's explicit stability.)
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "dem/dem_scenes.hpp"
#include "kernels/registry.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace k = demsph::kernels;
using g::Vec3;

struct Slide {
  double v1 = 0.0, v2 = 0.0;  ///< x-velocity at T/2 and T [m/s]
  double meanLate = 0.0;      ///< mean x-velocity over [T/2, T] [m/s]
  double T = 0.0;             ///< length of [T/2, T] [s]
  double end = 0.0;           ///< T [s]
};

Slide slideOnIncline(double thetaDeg, double T, double vr) {
  using Solver = dem::DemSolver<k::HalfspaceOverlap, k::GeneralizedHertz, k::SmoothedCoulomb>;
  const double a = 1e-3, rho = 2500, gmag = 9.81, theta = thetaDeg * std::numbers::pi / 180;
  const k::Material m{1e7, 0.3, 0.5, 0.5};
  const double mass = rho * a * a * a, Estar = k::contactModulus(m, m);  // the tile: 2a · 2a · a/4 = a³
  // Face on face: Vo = (2a)² δ, d = δ, Fn = E* k 2a δ: the equilibrium overlap under m g cos θ.
  const double delta = mass * gmag * std::cos(theta) / (Estar * k::GeneralizedHertz::k * 2 * a);
  std::vector<dem::DemBody> bodies;
  bodies.push_back(makeFloor(Vec3(200 * a, 20 * a, 2 * a), 0.0, m));
  bodies.push_back(makeBody("tile", g::shapes::box(Vec3(2 * a, 2 * a, 0.25 * a)), rho,
                            g::Pose{Vec3(-80 * a, 0, 0.125 * a - delta), g::Quat::Identity()}, m));
  const Vec3 gravity = gmag * Vec3(std::sin(theta), 0, -std::cos(theta));
  Solver solver(std::move(bodies), dem::DemParams{gravity, {}, vr});
  const double dt = solver.contactTimeStep(0.1);
  const auto steps = static_cast<long>(T / dt);

  Slide s;
  s.T = T;
  double sum = 0.0;
  long count = 0;
  for (long n = 1; n <= steps; ++n) {
    solver.step(dt);
    const double v = solver.bodies()[1].body.v.x();
    if (n == steps / 2) s.v1 = v;
    if (n > steps / 2) {
      sum += v;
      ++count;
    }
  }
  s.v2 = solver.bodies()[1].body.v.x();
  s.meanLate = sum / double(count);
  s.T = double(steps - steps / 2) * dt;  // the window of v2 − v1
  s.end = double(steps) * dt;
  return s;
}

TEST(InclineFriction, SlidesWithCoulombAccelerationAboveTheFrictionAngle) {
  const double theta = 35.0 * std::numbers::pi / 180, mu = 0.5, gmag = 9.81;
  const double expected = gmag * (std::sin(theta) - mu * std::cos(theta));  // 1.6088 m/s²
  const Slide s = slideOnIncline(35.0, 0.02, 1e-4);
  const double measured = s.v2 / s.end;
  std::cout << "incline 35°: a = " << measured << " m/s² (Coulomb " << expected << "), v(T) = " << s.v2
            << " m/s\n";
  EXPECT_NEAR(measured, expected, 0.01 * expected);
}

TEST(InclineFriction, CreepsAtTheRegularisedSpeedBelowTheFrictionAngle) {
  const double theta = 15.0 * std::numbers::pi / 180, mu = 0.5;
  for (double vr : {1e-3, 1e-4}) {
    const double creep = vr * std::tan(theta) / std::sqrt(mu * mu - std::tan(theta) * std::tan(theta));
    const Slide s = slideOnIncline(15.0, 0.02, vr);
    std::cout << "incline 15°, v_r = " << vr << ": mean creep " << s.meanLate
              << " m/s = " << s.meanLate / creep
              << " v_creep (v_creep = v_r tan θ / sqrt(μ² − tan² θ) = " << creep << ")\n";
    EXPECT_NEAR(s.meanLate, creep, 0.05 * creep) << "v_r = " << vr;
  }
}

}  // namespace
}  // namespace demsph::verification
