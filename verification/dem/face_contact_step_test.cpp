// The automatic DEM step in the stiffest contact a scene can have: a flat face landing on a flat face (issue
// 16). Under the generalised Hertz law a face of area A pressed in by d overlaps Vo = A d, so Fn = E* k
// sqrt(A) d: a linear spring of stiffness K = E* k sqrt(A), far stiffer than the Hertz sphere of the body's
// bounding radius that the step used to be sized by (a cube then got about 12 steps per contact and rebounded
// at e = 1.0067).
//
// The bound the rebound is held to: velocity Verlet on a linear spring (ω² = K/m) conserves
// Q = v² + ω² (1 − ω²h²/4) x² exactly while every position of a step is in contact. The step across the
// contact's start, from a gap to an overlap δ ∈ (0, v h], leaves Q = v² − ω² δ (v h − δ) (a loss of at most
// (ωh)² v²/4); the step across its end, the time reverse, gains at most (ωh)² w²/4 for the rebound speed w.
// So e² = w²/v² ∈ [1 − x, 1/(1 − x)], x = (ωh)²/4 = π²/(4 N²), with N = t_c/h the steps in the contact of
// duration t_c = π/ω. The rule promises N >= 50 √2 here (50 steps of the contact of two equal bodies, reduced
// mass m/2; a body on a fixed floor has m* = m): |e − 1| <= 2.5e-4 at any phase of the steps.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <utility>

#include "dem_scenes.hpp"
#include "kernels/contact/generalized_hertz.hpp"
#include "kernels/contact/linear_volume.hpp"
#include "kernels/contact/smoothed_coulomb.hpp"
#include "kernels/detectors/halfspace_overlap.hpp"

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
namespace g = demsph::geometry;
using g::Vec3;

struct Landing {
  double restitution = 0.0;     ///< rebound speed / impact speed [-]
  double stepsInContact = 0.0;  ///< t_c / dt of the linear spring [-]
};

/// A cube of edge a (2500 kg/m³) at speed v face on onto a fixed box 5 a wide, from a gap of 1e-3 a, no
/// gravity, no friction, stepped by the solver's automatic step until it separates.
template <class Law, class Stiffness>
Landing landCube(double v, double gap, Stiffness springStiffness) {
  using Solver = dem::DemSolver<k::HalfspaceOverlap, Law, k::NoFriction>;
  const double a = 1e-3;
  const k::Material m{1e8, 0.3, 0.0, 0.0};
  std::vector<dem::DemBody> bodies;
  bodies.push_back(makeFloor(Vec3(5 * a, 5 * a, a), 0.0, m));
  bodies.push_back(makeBody("cube", g::shapes::cube(a), 2500,
                            g::Pose{Vec3(0, 0, 0.5 * a + gap * a), g::Quat::Identity()}, m));
  bodies[1].body.v = Vec3(0, 0, -v);
  Solver solver(std::move(bodies), dem::DemParams{});
  const double dt = solver.contactTimeStep(v);
  const double mass = 2500 * a * a * a;
  Landing out;
  out.stepsInContact = std::numbers::pi * std::sqrt(mass / springStiffness(a)) / dt;
  bool started = false;
  for (int step = 0; step < 1000000; ++step) {
    solver.step(dt);
    if (!solver.contacts().empty())
      started = true;
    else if (started)
      break;
  }
  out.restitution = solver.bodies()[1].body.v.z() / v;
  return out;
}

/// |e − 1| bound of velocity Verlet at N steps per linear-spring contact (file comment).
std::pair<double, double> restitutionBounds(double N) {
  const double x = std::numbers::pi * std::numbers::pi / (4.0 * N * N);
  return {std::sqrt(1.0 - x), 1.0 / std::sqrt(1.0 - x)};
}

TEST(FaceContactStep, AnUndampedCubeLandingFaceOnReboundsAtItsImpactSpeed) {
  // The old rule's steps per contact fell as (c/v)^(1/5) with the speed (c = sqrt(E*/ρ)): 10, 16, 26 at 0.01,
  // 0.1, 1 m/s. Each speed at three phases of the steps against the contact (gaps of 1e-3 a + ...).
  const double Estar = 1e8 / (2.0 * (1.0 - 0.09));
  auto K = [&](double a) { return Estar * k::GeneralizedHertz::k * a; };  // Fn = E* k sqrt(a² d · d)
  const auto [lo, hi] = restitutionBounds(50.0 * std::sqrt(2.0));
  for (double v : {0.01, 0.1, 1.0}) {
    for (double gap : {1e-3, 1.0013e-3, 1.0029e-3}) {
      const Landing l = landCube<k::GeneralizedHertz>(v, gap, K);
      SCOPED_TRACE(testing::Message() << "v = " << v << " m/s, gap " << gap << " a: " << l.stepsInContact
                                      << " steps in contact, e = " << l.restitution);
      std::cout << "face on, generalized_hertz, v = " << v << " m/s, gap " << gap
                << " a: " << l.stepsInContact << " steps in contact, e - 1 = " << l.restitution - 1.0
                << " (bound " << hi - 1.0 << ")\n";
      EXPECT_GE(l.stepsInContact, 50.0 * std::sqrt(2.0) * (1.0 - 1e-9));
      EXPECT_GE(l.restitution, lo);
      EXPECT_LE(l.restitution, hi);
    }
  }
}

TEST(FaceContactStep, TheLinearVolumeLawFaceOnIsResolvedToo) {
  // linear_volume: Fn = (E*/R*) Vo = (E*/R*) a² d, R* = r r_floor/(r + r_floor) from the bounding radii (the
  // cube's r = (√3/2) a, the floor box's (1/2) sqrt(5² + 5² + 1) a).
  const double Estar = 1e8 / (2.0 * (1.0 - 0.09));
  auto K = [&](double a) {
    const double r = 0.5 * std::sqrt(3.0) * a, rFloor = 0.5 * std::sqrt(51.0) * a;
    return Estar / (r * rFloor / (r + rFloor)) * a * a;
  };
  const auto [lo, hi] = restitutionBounds(50.0 * std::sqrt(2.0));
  for (double v : {0.01, 1.0}) {
    const Landing l = landCube<k::LinearVolume>(v, 1e-3, K);
    SCOPED_TRACE(testing::Message() << "v = " << v << " m/s: " << l.stepsInContact
                                    << " steps in contact, e = " << l.restitution);
    std::cout << "face on, linear_volume, v = " << v << " m/s: " << l.stepsInContact
              << " steps in contact, e - 1 = " << l.restitution - 1.0 << " (bound " << hi - 1.0 << ")\n";
    EXPECT_GE(l.stepsInContact, 50.0 * std::sqrt(2.0) * (1.0 - 1e-9));
    EXPECT_GE(l.restitution, lo);
    EXPECT_LE(l.restitution, hi);
  }
}

}  // namespace
}  // namespace demsph::verification
