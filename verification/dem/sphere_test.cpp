// True spheres in the DEM (shape "sphere", issue 6): the exact lens of two spheres (kernels::sphereLens)
// against the sum of two spherical caps; a sphere's closed-form mass properties against the polyhedra
// inscribed in and circumscribed about it; and head-on collisions of two equal spheres run by DemSolver under
// hertz_liggghts and under the paper's generalized_hertz, against Hertz theory (Johnson 1985, §11.4) and
// against the brute-force oracle of verification/analytic/collision.hpp (the same law integrated by an
// adaptive Dormand–Prince method to 1e-10), across a periodic boundary too.
//
// The collision is data/cases/liggghts/sphere_collision.json (its LIGGGHTS 3.8 deck: `demsph export
// liggghts`): R = 1 mm, ρ = 2500 kg/m³, E = 1e8 Pa, ν = 0.3, dt = 5e-8 s (t_c/dt ≈ 1200–1800 steps).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analytic/collision.hpp"
#include "dem/dem_solver.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"
#include "kernels/registry.hpp"

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
using geometry::Vec3;

constexpr double kR = 1e-3, kRho = 2500.0, kE = 1e8, kNu = 0.3, kDt = 5e-8;
/// Half the initial gap [m]: 0.51 µm, so that the gap is no whole number of steps' travel at any speed here
/// (with 0.5 µm the contact would begin at a step where δ = 0 up to round-off, and which step it is would
/// depend on the round-off: 1e-7 changes in the peak force between equivalent set-ups).
constexpr double kHalfGap = 0.51e-6;

// ---- geometry ---------------------------------------------------------------------------------------------

/// Volume of the cap of height h of a sphere of radius r: π h² (3r − h)/3 [m³].
double capVolume(double r, double h) {
  return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
}

TEST(SphereLens, IsTheSumOfTheTwoCapsCutByTheRadicalPlane) {
  // The radical plane of two spheres at distance D lies at a = (D² + rA² − rB²)/(2D) from A's centre; the
  // lens is A's cap of height rA − a plus B's cap of height rB − (D − a). Two independent formulas: round-off
  // only.
  for (const auto& [rA, rB] : std::vector<std::pair<double, double>>{{1.0, 1.0}, {1.0, 0.3}, {0.5, 2.0}}) {
    for (double f : {0.01, 0.2, 0.6, 0.95}) {
      const double D = std::abs(rA - rB) + f * (rA + rB - std::abs(rA - rB));
      const Vec3 cA(0.1, -0.2, 0.3), n = Vec3(1.0, 2.0, -2.0).normalized();
      const k::ContactGeometry g = k::sphereLens(cA, rA, cA + D * n, rB);
      const double a = (D * D + rA * rA - rB * rB) / (2.0 * D);
      const double expected = capVolume(rA, rA - a) + capVolume(rB, rB - (D - a));
      ASSERT_TRUE(g.touching);
      EXPECT_NEAR(g.volume, expected, 1e-12 * expected) << rA << ' ' << rB << ' ' << D;
      EXPECT_NEAR(g.depth, rA + rB - D, 1e-14);
      EXPECT_NEAR((g.normal - n).norm(), 0.0, 1e-14);
      // On the centre line, in the middle of the overlap [cA + n (D − rB), cA + n rA].
      EXPECT_NEAR((g.point - (cA + n * (0.5 * (D - rB + rA)))).norm(), 0.0, 1e-14);
    }
  }
  // One sphere inside the other: the smaller one's volume; apart or just touching: no contact.
  EXPECT_NEAR(k::sphereLens(Vec3::Zero(), 1.0, Vec3(0.2, 0, 0), 0.5).volume,
              4.0 / 3.0 * std::numbers::pi * 0.125, 1e-15);
  EXPECT_FALSE(k::sphereLens(Vec3::Zero(), 1.0, Vec3(2.0, 0, 0), 1.0).touching);
  EXPECT_FALSE(k::sphereLens(Vec3::Zero(), 1.0, Vec3(0, 2.5, 0), 1.0).touching);
}

TEST(SphereMassProperties, LieBetweenThoseOfTheInscribedAndTheCircumscribedPolyhedron) {
  // A polyhedron with every vertex inside the sphere is inside it, and one with every face tangent contains
  // it: volume, mass and moments are bracketed (the bracket of a 1280-face geodesic sphere is ~1 % wide).
  const double r = 2e-3, rho = 3000.0;
  const geometry::MassProperties s = geometry::sphereMassProperties(r, rho);
  const geometry::ConvexPolyhedron outer = geometry::shapes::geodesicSphere(r, 3);
  const geometry::ConvexPolyhedron inner =
      geometry::shapes::geodesicSphere(r * r / outer.boundingRadius(), 3);
  const geometry::MassProperties o = geometry::massProperties(outer, rho),
                                 i = geometry::massProperties(inner, rho);
  EXPECT_LT(i.volume, s.volume);
  EXPECT_GT(o.volume, s.volume);
  EXPECT_LT(i.area, s.area);
  EXPECT_GT(o.area, s.area);
  EXPECT_NEAR(s.mass, rho * s.volume, 1e-15 * s.mass);
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(i.principalMoments[a], s.principalMoments[a]);
    EXPECT_GT(o.principalMoments[a], s.principalMoments[a]);
  }
  EXPECT_LT((o.volume - i.volume) / s.volume, 0.02);  // the bracket is tight, so the test can fail
  EXPECT_EQ(s.boundingRadius, r);
  EXPECT_EQ(s.centroid, Vec3::Zero());
}

// ---- collisions -------------------------------------------------------------------------------------------

k::Material material(double restitution, double damping) {
  k::Material m;
  m.E = kE;
  m.nu = kNu;
  m.restitution = restitution;
  m.damping = damping;
  return m;
}

dem::DemBody sphere(const char* name, const Vec3& x, const Vec3& v, const k::Material& m) {
  dem::DemBody b;
  b.name = name;
  b.body = dem::makeSphereBody(kR, kRho, x);
  b.body.v = v;
  b.local = geometry::shapes::geodesicSphere(kR, 1);  // the picture only
  b.sphereRadius = kR;
  b.material = m;
  return b;
}

struct Measured {
  double contactTime = 0.0;  ///< steps with a contact × dt [s]
  double peakForce = 0.0;    ///< max Fn [N]
  double rebound = 0.0;      ///< relative separation speed after the contact [m/s]
};

/// Two spheres at ±(R + kHalfGap) along x (or across the periodic boundary x = 0 ≡ 10 mm) closing at vRel.
template <class Law>
Measured collide(double vRel, const k::Material& m, bool periodic = false) {
  dem::DemParams params;
  double xa = -kR - kHalfGap, xb = kR + kHalfGap;
  if (periodic) {
    params.box = dem::PeriodicBox{Vec3(0, -5e-3, -5e-3), Vec3(10e-3, 5e-3, 5e-3), {true, false, false}};
    xa = 10e-3 - kR - kHalfGap;  // a next to the upper face moving up, b next to the lower one moving down
    xb = kR + kHalfGap;
  }
  std::vector<dem::DemBody> bodies{sphere("a", Vec3(xa, 0, 0), Vec3(0.5 * vRel, 0, 0), m),
                                   sphere("b", Vec3(xb, 0, 0), Vec3(-0.5 * vRel, 0, 0), m)};
  dem::DemSolver<k::HalfspaceOverlap, Law, k::NoFriction> solver(std::move(bodies), params);
  Measured out;
  long steps = 0, contactSteps = 0;
  bool met = false;
  for (; steps < 100000; ++steps) {
    solver.step(kDt);
    const bool touching = !solver.contacts().empty();
    if (touching) {
      met = true;
      ++contactSteps;
      out.peakForce = std::max(out.peakForce, std::abs(solver.contacts()[0].normalForce));
    } else if (met) {
      break;
    }
  }
  EXPECT_TRUE(met);
  out.contactTime = double(contactSteps) * kDt;
  out.rebound = solver.bodies()[1].body.v.x() - solver.bodies()[0].body.v.x();
  EXPECT_NEAR(solver.bodies()[0].body.v.x() + solver.bodies()[1].body.v.x(), 0.0, 1e-12);  // momentum
  return out;
}

double Estar() {
  return k::contactModulus(material(1, 0), material(1, 0));
}
double mStar() {
  return 0.5 * geometry::sphereMassProperties(kR, kRho).mass;
}

// The tolerances. The contact time is counted in whole steps, so it is within one step of the oracle's plus
// Verlet's O(dt²) error: 1.5 dt/t_c (≤ 1.3e-3 here). Undamped, the peak force and the rebound carry Verlet's
// O((dt/t_c)²) ≈ 1e-6 plus the sampling of the peak at steps (a parabola's top sampled within dt/2:
// (π dt/t_c)²/8 ≈ 1e-6 relative): 2e-5 relative covers both (measured: peak ≤ 7.6e-7, rebound ≤ 1e-8).
// Damped, the error is first order: the damping force sees the half-step velocity v(n+½), a lag of dt/2
// (LIGGGHTS' nve/sphere does the same: docs/cross-check.md), and LIGGGHTS' γn ∝ δ^¼ is not smooth at first
// touch. Measured at dt = 5e-8 s: the peak up to 3.9e-4 high (0.5 dt/t_c; c = 0.1 s/m at 5 m/s), the rebound
// up to 1.4e-4 low (e = 0.5); halving dt takes the peak's 3.5e-4 at e = 0.5, 5 m/s to 1.6e-4. The bound is
// dt/t_c.
void expectMatchesOracle(const Measured& m, const analytic::CollisionResult& o, bool damped) {
  const double rel = damped ? kDt / o.contactTime : 2e-5;
  EXPECT_NEAR(m.contactTime, o.contactTime, 1.5 * kDt);
  EXPECT_NEAR(m.peakForce, o.peakForce, rel * o.peakForce);
  EXPECT_NEAR(m.rebound, o.reboundSpeed, rel * o.reboundSpeed);
}

TEST(SphereCollision, HertzLiggghtsWithoutDampingIsHertz) {
  for (double v : {0.2, 1.0, 5.0}) {
    SCOPED_TRACE(v);
    const Measured m = collide<k::HertzLiggghts>(v, material(1.0, 0.0));
    const analytic::HertzImpact h = analytic::hertzImpact(Estar(), 0.5 * kR, mStar(), v);
    EXPECT_NEAR(m.contactTime, h.contactTime, 1.5 * kDt);
    EXPECT_NEAR(m.peakForce, h.peakForce, 2e-5 * h.peakForce);
    EXPECT_NEAR(m.rebound, v, 2e-5 * v);  // energy: Verlet's bounded error
  }
}

TEST(SphereCollision, HertzLiggghtsDampingMatchesItsOracleAndTheInputRestitution) {
  for (double e : {0.9, 0.5})
    for (double v : {1.0, 5.0}) {
      SCOPED_TRACE(std::to_string(e) + " at " + std::to_string(v) + " m/s");
      const Measured m = collide<k::HertzLiggghts>(v, material(e, 0.0));
      const analytic::CollisionResult o =
          analytic::collide(mStar(), v, analytic::hertzLiggghtsForce(Estar(), 0.5 * kR, mStar(), e));
      expectMatchesOracle(m, o, true);
      // LIGGGHTS' β(e) gives exactly the input restitution in continuous time (verification/analytic:
      // collision_test, to 1e-8); the step's first-order error above (≤ dt/t_c < 1e-3) is what remains.
      EXPECT_NEAR(m.rebound / v, e, 1e-3);
    }
}

TEST(SphereCollision, GeneralizedHertzOnTrueSpheresMatchesItsOracle) {
  // The paper's law on the exact lens: Hertz to O(δ/R) (a few % at 5 m/s, where δmax/R* = 0.16), so the
  // independent value is the same law integrated by the oracle; with c > 0 it damps (Hunt–Crossley form).
  for (double c : {0.0, 0.1})
    for (double v : {1.0, 5.0}) {
      SCOPED_TRACE(std::to_string(c) + " s/m at " + std::to_string(v) + " m/s");
      const Measured m = collide<k::GeneralizedHertz>(v, material(1.0, c));
      const analytic::CollisionResult o =
          analytic::collide(mStar(), v, analytic::generalizedHertzSphereForce(Estar(), kR, kR, c));
      expectMatchesOracle(m, o, c > 0.0);
      if (c == 0.0) {
        EXPECT_NEAR(m.rebound, v, 2e-5 * v);
      }
    }
}

TEST(SphereCollision, OnAFixedSphereTheReducedMassIsTheFreeSpheresMass) {
  // A fixed body is infinitely heavy for the law (PairScale: m* = m of the free one): a sphere at 1 m/s on a
  // fixed equal sphere is the oracle's collision with m* = m, and rebounds at e v itself.
  std::vector<dem::DemBody> bodies{
      sphere("a", Vec3(-kR - kHalfGap, 0, 0), Vec3(1.0, 0, 0), material(0.9, 0.0)),
      sphere("b", Vec3(kR, 0, 0), Vec3::Zero(), material(0.9, 0.0))};
  bodies[1].body.motion = dem::Motion::Fixed;
  dem::DemSolver<k::HalfspaceOverlap, k::HertzLiggghts, k::NoFriction> solver(std::move(bodies),
                                                                              dem::DemParams{});
  long contactSteps = 0;
  double peak = 0.0;
  for (long step = 0; step < 100000; ++step) {
    solver.step(kDt);
    if (!solver.contacts().empty()) {
      ++contactSteps;
      peak = std::max(peak, solver.contacts()[0].normalForce);
    } else if (contactSteps > 0) {
      break;
    }
  }
  const double m = 2.0 * mStar();
  const analytic::CollisionResult o =
      analytic::collide(m, 1.0, analytic::hertzLiggghtsForce(Estar(), 0.5 * kR, m, 0.9));
  expectMatchesOracle(Measured{double(contactSteps) * kDt, peak, -solver.bodies()[0].body.v.x()}, o, true);
  EXPECT_EQ(solver.bodies()[1].body.v, Vec3::Zero());
}

TEST(SphereCollision, AcrossAPeriodicBoundaryIsTheSameCollision) {
  const Measured open = collide<k::HertzLiggghts>(1.0, material(0.9, 0.0));
  const Measured wrapped = collide<k::HertzLiggghts>(1.0, material(0.9, 0.0), true);
  // Positions differ by the box length (1e-2 m): their round-off (1e-18 m) against δ ~ 3e-5 m is ~1e-13.
  EXPECT_EQ(wrapped.contactTime, open.contactTime);
  EXPECT_NEAR(wrapped.peakForce, open.peakForce, 1e-9 * open.peakForce);
  EXPECT_NEAR(wrapped.rebound, open.rebound, 1e-9);
}

}  // namespace
}  // namespace demsph::verification
