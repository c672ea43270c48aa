// The DEM contact loop (reference/dem/dem_solver.hpp) against independent values:
//   * Newton's third law and the angular-momentum balance of every contact, for random grain pairs in
//   contact,
//     every detector (exact to round-off: the loop applies one force at one point to both bodies);
//   * Hertz (Johnson, Contact Mechanics, 1985, §4.2 and §11.4): a geodesic "sphere" refined in steps and
//   pressed
//     into a large box approaches F = (4/3) E* sqrt(R) d^1.5 (the law's exact-sphere form has the extra
//     factor sqrt(1 − d/(3R))); a dynamic impact without damping gives Hertz's contact duration and peak
//     force and rebounds at the impact speed;
//   * damping: the restitution coefficient falls with c, and (the law's scaling) depends on c·v only.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "dem/dem_scenes.hpp"
#include "geometry/geometry_oracles.hpp"
#include "kernels/registry.hpp"
#include "slow_mode.hpp"

// HertzContactSlow (label `slow`, verification/slow_mode.hpp): the two refinement tests one level finer and
// over more orientations.

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace k = demsph::kernels;
using g::Vec3;
constexpr double kPi = std::numbers::pi;

template <class Detector>
class ContactBalance : public ::testing::Test {};
/// Suite names from the registry's JSON names (ContactBalance/single_plane, …).
struct RegistryNames {
  template <class T>
  static std::string GetName(int) {
    return std::string(k::nameOf<T>());
  }
};
// Every detector of the registry, so that a new one is checked the day it is registered.
using Detectors = boost::mp11::mp_rename<k::ContactDetectors, ::testing::Types>;
TYPED_TEST_SUITE(ContactBalance, Detectors, RegistryNames);

TYPED_TEST(ContactBalance, NewtonsThirdLawAndAngularMomentumBalanceHoldForRandomGrainPairs) {
  // One force at one point on both bodies: Σ F = 0 and Σ (T + x × F) = 0 to round-off (1e-12 of |F| and
  // |F|·R), with damping and friction on and random velocities; 30–70 % of the sampled pairs must touch.
  using Solver = dem::DemSolver<TypeParam, k::GeneralizedHertz, k::SmoothedCoulomb>;
  Rng rng(4242);
  const k::Material m{1e9, 0.25, 0.05, 0.5};
  int touching = 0;
  const int pairs = 200;
  // The dummy spheres reach farther than the grains (vertices up to ~1.6 radii out): sample farther for them.
  const double farthest = std::is_same_v<TypeParam, k::BoundingSphere> ? 4.4e-3 : 2.6e-3;
  for (int i = 0; i < pairs; ++i) {
    const g::ConvexPolyhedron a =
        g::shapes::randomGrain({18, std::uint64_t(rng.uniformInt(0, 1 << 30)), 1e-3, 0.7});
    const g::ConvexPolyhedron b =
        g::shapes::randomGrain({18, std::uint64_t(rng.uniformInt(0, 1 << 30)), 1e-3, 0.7});
    std::vector<dem::DemBody> bodies;
    bodies.push_back(makeBody("a", a, 2500, g::Pose{Vec3::Zero(), rng.rotation()}, m));
    bodies.push_back(
        makeBody("b", b, 2500, g::Pose{rng.uniform(1.5e-3, farthest) * rng.unitVector(), rng.rotation()}, m));
    for (dem::DemBody& body : bodies) {
      body.body.v = 0.1 * rng.unitVector();
      body.body.setOmega(100.0 * rng.unitVector());
    }
    Solver solver(std::move(bodies), dem::DemParams{});
    if (solver.contacts().empty()) continue;
    ++touching;
    const dem::RigidBody& A = solver.bodies()[0].body;
    const dem::RigidBody& B = solver.bodies()[1].body;
    const double F = std::max(A.force.norm(), 1e-300);
    EXPECT_NEAR((A.force + B.force).norm(), 0.0, 1e-12 * F) << "pair " << i;
    const Vec3 Ltot = A.torque + A.x.cross(A.force) + B.torque + B.x.cross(B.force);
    EXPECT_NEAR(Ltot.norm(), 0.0, 1e-12 * F * 2e-3) << "pair " << i;
    EXPECT_GE(solver.contacts()[0].normalForce, 0.0);
  }
  EXPECT_GE(touching, 0.3 * pairs);
  EXPECT_LE(touching, 0.7 * pairs);
}

/// The geodesic ball of inradius R and 20·4^level faces, built once per (R, level): construction is
/// O(faces²), ~1 s for 5120 faces, more than the contacts it is used for.
const g::ConvexPolyhedron& geodesicBall(double R, int level) {
  static std::map<std::pair<double, int>, g::ConvexPolyhedron> cache;
  auto it = cache.find({R, level});
  if (it == cache.end())
    it = cache.emplace(std::make_pair(R, level), g::shapes::geodesicSphere(R, level)).first;
  return it->second;
}

/// Fn of a geodesic sphere (inradius R, 20·4^level faces, orientation q) pressed d into a large fixed box,
/// d measured from the ball's lowest point.
double pressedSphereForce(const g::ConvexPolyhedron& ball, double R, double d, const g::Quat& q,
                          const k::Material& m) {
  using Solver = dem::DemSolver<k::HalfspaceOverlap, k::GeneralizedHertz, k::NoFriction>;
  std::vector<dem::DemBody> bodies;
  bodies.push_back(makeFloor(Vec3(40 * R, 40 * R, 4 * R), 0.0, m));
  double low = 0.0;
  for (const Vec3& v : ball.vertices()) low = std::min(low, (q * v).z());
  bodies.push_back(makeBody("ball", ball, 1000, g::Pose{Vec3(0, 0, -low - d), q}, m));
  Solver solver(std::move(bodies), dem::DemParams{});
  return solver.contacts().empty() ? 0.0 : solver.contacts()[0].normalForce;
}

DEMSPH_TEST_AND_SLOW(HertzContact, RefinedPolyhedralSphereApproachesHertzForceIndentation) {
  // Mean |F/F_ref − 1| over random orientations at d/R = 0.05 and 0.1, F_ref = (4/3) E* sqrt(R) d^1.5
  // sqrt(1 − d/(3R)) (the law on an exact sphere; plain Hertz is reported too). The faceted ball's lowest
  // vertex or face differs from the sphere by the facets' sagitta s ∝ 4^−level, which enters as ~s/d: each
  // refinement from 320 faces on must cut the error by more than 2 (4 in the limit; measured 11.4, 1.9, 0.45
  // % at 320, 1280, 5120 faces; 80 → 320 is irregular, 14.8 → 11.4 %), and the finest must be within 2.5 %
  // (1280 faces, default) or 1.5 % (5120 faces, slow: the 5120-face ball takes ~1 s to build in Release).
  const k::Material m{1e9, 0.3, 0.0, 0.0};
  const double Estar = k::contactModulus(m, m), R = 1e-3;
  const int levels = slowRun() ? 5 : 4, orientations = slowRun() ? 24 : 6;
  std::vector<double> errLaw;
  for (int level = 0; level < levels; ++level) {
    Rng rng(99);
    const g::ConvexPolyhedron& ball = geodesicBall(R, level);
    double sumLaw = 0.0, sumHertz = 0.0;
    int n = 0;
    for (int o = 0; o < orientations; ++o) {
      const g::Quat q = rng.rotation();
      for (double dr : {0.05, 0.1}) {
        const double d = dr * R;
        const double F = pressedSphereForce(ball, R, d, q, m);
        const double hertz = 4.0 / 3.0 * Estar * std::sqrt(R) * std::pow(d, 1.5);
        sumLaw += std::abs(F / (hertz * std::sqrt(1.0 - d / (3.0 * R))) - 1.0);
        sumHertz += std::abs(F / hertz - 1.0);
        ++n;
      }
    }
    errLaw.push_back(sumLaw / n);
    std::cout << "geodesic level " << level << " (" << 20 * (1 << (2 * level))
              << " faces): mean |error| vs the "
              << "exact-sphere law " << 100 * errLaw.back() << " %, vs Hertz " << 100 * sumHertz / n
              << " %\n";
  }
  for (int level = 3; level < levels; ++level)
    EXPECT_LT(errLaw[level], 0.5 * errLaw[level - 1]) << "level " << level;
  EXPECT_LT(errLaw[levels - 1], slowRun() ? 0.015 : 0.025);
}

struct Impact {
  double duration = 0.0;   ///< time in contact [s]
  double peakForce = 0.0;  ///< [N]
  double vOut = 0.0;       ///< rebound normal speed [m/s]
  double vOutNorm = 0.0;   ///< |v| after [m/s]
};

/// A geodesic ball (inradius R) at speed v straight down onto a fixed floor, no gravity, until it separates.
Impact dropBall(int level, double R, double v, const k::Material& m, double stepsPerContact = 1.0) {
  using Solver = dem::DemSolver<k::HalfspaceOverlap, k::GeneralizedHertz, k::NoFriction>;
  const g::ConvexPolyhedron& ball = geodesicBall(R, level);
  std::vector<dem::DemBody> bodies;
  bodies.push_back(makeFloor(Vec3(20 * R, 20 * R, 2 * R), 0.0, m));
  double low = 0.0;
  for (const Vec3& p : ball.vertices()) low = std::min(low, p.z());
  bodies.push_back(
      makeBody("ball", ball, 2500, g::Pose{Vec3(0, 0, -low + 1e-3 * R), g::Quat::Identity()}, m));
  bodies[1].body.v = Vec3(0, 0, -v);
  Solver solver(std::move(bodies), dem::DemParams{});
  const double dt = solver.contactTimeStep(v) / stepsPerContact;
  Impact out;
  bool started = false;
  for (int step = 0; step < 100000; ++step) {
    solver.step(dt);
    const bool touching = !solver.contacts().empty();
    if (touching) {
      started = true;
      out.duration += dt;
      out.peakForce = std::max(out.peakForce, solver.contacts()[0].normalForce);
    } else if (started) {
      break;
    }
  }
  out.vOut = solver.bodies()[1].body.v.z();
  out.vOutNorm = solver.bodies()[1].body.v.norm();
  return out;
}

DEMSPH_TEST_AND_SLOW(HertzContact, UndampedImpactHasHertzDurationPeakForceAndRebound) {
  // Hertz for a sphere of radius R, mass m at speed v on a rigid-free half-space pair of modulus E*:
  // d_max = (15 m v² / (16 E* sqrt R))^(2/5), F_max = (4/3) E* sqrt(R) d_max^1.5, t_c = 2.868 (m²/(R E*²
  // v))^(1/5). E = 1e7 Pa gives d_max/R ≈ 7 %, deep against the facets' sagitta (0.4 % of R at 1280 faces,
  // 0.1 % at 5120). Tolerances: the faceted ball is 1.9 % (1280 faces) / 0.45 % (5120) off the law statically
  // (previous test), the law is off Hertz by sqrt(1 − d/3R) ≈ 1 − d/(6R) (−1.2 % at d_max), and the contact
  // time is counted in whole steps of t_c/50 (2 %): 4 % on t_c and F_max. Without damping the rebound speed
  // equals the impact speed to the energy error of Verlet at 50 steps per contact (measured 1e-5): 1e-3.
  const int level = slowRun() ? 4 : 3;
  const k::Material m{1e7, 0.3, 0.0, 0.0};
  const double R = 1e-3, v = 1.0, Estar = k::contactModulus(m, m);
  const Impact im = dropBall(level, R, v, m);
  // The ball's mass (it is not a sphere: use its own volume) and R: the inradius.
  const double mass = 2500 * geodesicBall(R, level).volume();
  const double dmax = std::pow(15 * mass * v * v / (16 * Estar * std::sqrt(R)), 0.4);
  const double Fmax = 4.0 / 3.0 * Estar * std::sqrt(R) * std::pow(dmax, 1.5);
  const double tc = 2.868 * std::pow(mass * mass / (R * Estar * Estar * v), 0.2);
  std::cout << "impact (" << 20 * (1 << (2 * level)) << " faces): t_c " << im.duration << " s (Hertz " << tc
            << ", " << 100 * (im.duration / tc - 1) << " %), F_max " << im.peakForce << " N (Hertz " << Fmax
            << ", " << 100 * (im.peakForce / Fmax - 1) << " %), rebound " << im.vOut << " m/s, d_max/R "
            << dmax / R << "\n";
  EXPECT_NEAR(im.duration, tc, 0.04 * tc);
  EXPECT_NEAR(im.peakForce, Fmax, 0.04 * Fmax);
  EXPECT_NEAR(im.vOut, v, 1e-3 * v);
  EXPECT_NEAR(im.vOutNorm, v, 1e-3 * v);
}

TEST(HertzContact, RestitutionFallsWithDampingAndDependsOnDampingTimesSpeedOnly) {
  // e = v_out / v_in. With Fn = K d^1.5 (1 + c ḋ), scaling d by d_max(v) and t by d_max/v leaves
  // x'' = −x^1.5 (1 + (c v) x'): e depends on c·v alone. The faceted ball breaks the power law slightly, and
  // the steps resolve the contact to ~1e-3; measured: pairs with equal c·v agree to 5e-6, asserted to 1e-4.
  // e falls strictly with c.
  const double R = 1e-3;
  std::vector<double> cvs = {0.0, 0.05, 0.1, 0.2, 0.4, 0.8};
  double previous = 2.0;
  std::cout << "restitution table (generalized_hertz, halfspace_overlap, 1280-face ball):\n  c*v    e(v=0.5) "
               " e(v=2)\n";
  for (double cv : cvs) {
    const double e1 = dropBall(3, R, 0.5, k::Material{1e8, 0.3, cv / 0.5, 0.0}).vOut / 0.5;
    const double e2 = dropBall(3, R, 2.0, k::Material{1e8, 0.3, cv / 2.0, 0.0}).vOut / 2.0;
    std::cout << "  " << cv << "   " << e1 << "   " << e2 << "\n";
    EXPECT_NEAR(e1, e2, 1e-4) << "c v = " << cv;
    EXPECT_LT(e1, previous) << "c v = " << cv;
    previous = e1;
  }
}

// The world shapes follow the poses (DemSolver places a fixed body once and shifts a prescribed one that only
// translates, instead of placing it anew from its local shape): after 2000 steps a translating and a turning
// prescribed grain, a fixed one and a free one have every vertex where local.transformed(pose) puts it, to
// 1.4e-14 m (the shift of each step rounds each coordinate, below 1 cm, by at most a few ulp of 1.7e-18 m:
// 2000 × 4 ulp; measured 3e-16 m for the sliding grain, 0 for the others).
TEST(DemPlacement, EveryBodysWorldShapeFollowsItsPose) {
  using Solver = dem::DemSolver<k::HalfspaceOverlap, k::GeneralizedHertz, k::NoFriction>;
  const k::Material m{1e9, 0.25, 0.0, 0.0};
  const g::ConvexPolyhedron grain = g::shapes::randomGrain({18, 7, 1e-3, 0.7});
  std::vector<dem::DemBody> bodies;
  bodies.push_back(makeBody("sliding", grain, 2500, g::Pose{Vec3(0, 0, 0), g::Quat::Identity()}, m,
                            dem::Motion::Prescribed));
  bodies[0].body.prescribedV = Vec3(0.3, -0.1, 0.05);
  bodies.push_back(makeBody("turning", grain, 2500, g::Pose{Vec3(0.01, 0, 0), g::Quat::Identity()}, m,
                            dem::Motion::Prescribed));
  bodies[1].body.prescribedV = Vec3(0, 0.2, 0);
  bodies[1].body.prescribedOmega = Vec3(30, 10, -20);
  bodies.push_back(
      makeBody("fixed", grain, 2500, g::Pose{Vec3(0, 0.01, 0), g::Quat::Identity()}, m, dem::Motion::Fixed));
  bodies.push_back(makeBody("free", grain, 2500, g::Pose{Vec3(0, 0, 0.01), g::Quat::Identity()}, m));
  bodies[3].body.v = Vec3(0.1, 0.2, 0.3);
  bodies[3].body.setOmega(Vec3(5, -4, 3));
  Solver solver(bodies, dem::DemParams{});
  for (int step = 0; step < 2000; ++step) solver.step(1e-5);
  for (std::size_t i = 0; i < 4; ++i) {
    const dem::DemBody& b = solver.bodies()[i];
    const g::ConvexPolyhedron expected = b.local.transformed(b.body.pose());
    const auto& got = solver.worldShape(i).vertices();
    ASSERT_EQ(got.size(), expected.vertices().size());
    double worst = 0.0;
    for (std::size_t v = 0; v < got.size(); ++v)
      worst = std::max(worst, (got[v] - expected.vertices()[v]).norm());
    EXPECT_NEAR(worst, 0.0, 1.4e-14) << b.name;
    std::ostringstream text;
    text << worst;
    RecordProperty("vertex_error_m_" + b.name, text.str());
  }
  // The sample moved: the sliding grain by 2000 × 1e-5 s × 0.32 m/s = 6.4 mm, the turning one by 0.75 rad.
  EXPECT_GT((solver.bodies()[0].body.x - bodies[0].body.x).norm(), 6e-3);
  EXPECT_GT(solver.bodies()[1].body.q.angularDistance(bodies[1].body.q), 0.5);
}

}  // namespace
}  // namespace demsph::verification
