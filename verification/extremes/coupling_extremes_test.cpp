// The fluid–body coupling at its extremes (label `extremes`): one SPH particle driven into a face, onto an
// edge and onto a vertex of a cube, its distance |r_c| from the closest surface point swept from ~h down to
// 1e-12 h, exactly 0 and slightly inside; and many grains touching one particle (6 cubes around it, 8 cubes
// meeting at it). Through the real loop (reference/coupling/fluid_body_coupling.hpp) and both wall laws
// (kernels/coupling/virtual_particle.hpp). verification/coupling/wall_coupling_test.cpp covers the laws'
// closed forms, the loop against brute force on a random scene and a particle inside / on a face; not
// repeated here.
//
// What the code documents, and what is asserted:
//   * outside (signed distance > 1e-12 l): the normal is the unit vector from the closest point to the
//     particle and the force Eq. 37, F = l² B (l/(2δ) − 1) for δ < l/2, δ clamped at δ_min = 0.05 l (χ = 1);
//   * on or inside (signed distance <= 1e-12 l): the largest repulsion 9 l² B, counted in insideCount; the
//     normal is the outward normal of the nearest face (inside), the face's normal (on a face) or the
//     direction from the body's centroid (on an edge or a vertex). closestPoint (closest_point.hpp) puts a
//     point within kClipRelTol·L of the surface ON it (distance 0), so "on" means within that band.
// Independent values: Eq. 37 written out here, the geometry of a cube, and a brute-force sum over the bodies
// one at a time.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "coupling/fluid_body_coupling.hpp"
#include "coupling/static_bodies.hpp"
#include "dem/dem_scenes.hpp"
#include "geometry/shapes.hpp"
#include "kernels/smoothing/cubic_spline.hpp"

namespace demsph {
namespace {

using geometry::Vec3;
using kernels::CubicSpline;
using kernels::WallFluid;
using verification::StaticBodies;

// The paper's fluid at l = 1 µm (method.md §5): l, h = 1.5 l, B = 1e7 Pa, χ = 1, η = 0.09 Pa s, m = ρ l³.
WallFluid paperFluid() {
  const double l = 1e-6;
  return WallFluid{l, 1.5 * l, 1e7, 1.0, 0.09, 1130.0 * l * l * l};
}
constexpr double kRho = 1130.0;

/// Eq. 37 written out (χ = 1), with the documented clamp δ >= 0.05 l: the force on the particle [N].
double eq37(const WallFluid& f, double delta) {
  const double l = f.spacing;
  const double d = std::max(delta, 0.05 * l);
  return 2.0 * d < l ? l * l * f.B * (l / (2.0 * d) - 1.0) : 0.0;
}

const kernels::Material kMaterial{1e9, 0.3, 0.0, 0.0};

dem::DemBody cubeAt(double edge, const Vec3& x) {
  return verification::makeBody("cube", geometry::shapes::cube(edge), 3000.0,
                                geometry::Pose{x, geometry::Quat::Identity()}, kMaterial,
                                dem::Motion::Prescribed);
}

/// One particle at x with velocity v against `bodies` grouped by `assemblyOf`: its acceleration, the
/// counts and the loads handed to the bodies.
struct Probe {
  Vec3 a = Vec3::Zero();
  std::size_t contacts = 0, inside = 0;
  std::vector<std::pair<Vec3, Vec3>> loads;
};
template <class Wall>
Probe probe(const std::vector<dem::DemBody>& bodies, const std::vector<std::uint32_t>& assemblyOf,
            const Vec3& x, const Vec3& v) {
  const WallFluid f = paperFluid();
  sph::Domain domain;
  domain.lo = Vec3::Constant(-10e-6);
  domain.hi = Vec3::Constant(10e-6);
  StaticBodies dem(bodies);
  sph::FluidState<double> s;
  s.x = {x};
  s.resize(1);
  s.v[0] = v;
  s.rho[0] = kRho;
  s.mass = f.mass;
  coupling::FluidBodyCoupling<CubicSpline, Wall, double> loop(f, domain, assemblyOf,
                                                              kernels::CouplingTorque::SymmetricStress);
  loop.apply(dem, s, s.v);
  loop.addReactions(dem);
  return Probe{s.a[0], loop.contactCount(), loop.insideCount(), dem.load_};
}

/// The law's acceleration for a contact built by hand (the loop's job is to build it right).
template <class Wall>
Vec3 lawAcceleration(double distance, const Vec3& normal, const Vec3& v) {
  const WallFluid f = paperFluid();
  const auto params = Wall::template make<CubicSpline>(f);
  kernels::WallContact c;
  c.distance = std::max(distance, kernels::kMinDistanceOverL * f.spacing);
  c.normal = normal;
  c.relativeVelocity = v;
  c.density = kRho;
  return Wall::template acceleration<CubicSpline>(params, c);
}

// ------------------------------------------------------------------ a particle driven onto a feature
/// One approach: the particle at x = p0 + d·u for every d of the sweep (d < 0: inside, along −u).
struct Approach {
  std::string name;
  Vec3 p0;        ///< the surface point approached [m]
  Vec3 u;         ///< unit approach direction, outward [-]
  Vec3 onNormal;  ///< the documented normal when ON the surface (d within the on-surface band)
  std::vector<Vec3> insideNormals;  ///< the documented normals slightly inside (out through a nearest face)
  std::vector<Vec3> faceNormals;    ///< the outward normals of the faces that meet at the feature
};

// The cube of edge 2l centred at the origin; its on-surface band is kClipRelTol·L, L = 2√3 l, = 3.5e-17 m
// = 2.3e-11 h.
// Sweep (units of h): 1, 0.5, 1/3 (= l/2, where Eq. 37 starts), 0.3, 0.2, 0.1, 1/30 (= δ_min), 1e-2, 1e-4,
// 1e-8, 1e-10, 5e-11, 1e-12, 0, then inside −1e-12, −1e-6, −1e-2.
// Asserted at every d, with zero velocity (the repulsion only):
//   * a finite; one contact;
//   * outside, every face plane of the feature more than the band away (d·u·n_i > kClipRelTol·L):
//     a = F(d)/m along u (Eq. 37; the direction from the closest point p0). Tolerance 1e-12 relative plus
//     1e-21 m / d: the closest point on an edge (p1 + t·p12, t a quotient) carries a few ulps of its ~1e-6 m
//     coordinates (ulp 2e-22 m; ≤ 1e-21 m), which tilts the normal by ≤ 1e-21 m / d; F itself is exact
//     where d is that small, δ being clamped at δ_min;
//   * outside, but some plane of the feature within the band (near an edge or vertex, d ~ 1e-11 h): that
//     plane counts as passed, closestPoint returns the foot point on the other face and the normal is that
//     face's: |a| = F(d)/m (clamped, 9 l² B/m), along u or one of the feature's face normals;
//   * in the band (|d| <= kClipRelTol·L) and inside: |a| = 9 l² B/m, insideCount 1, along the documented
//     normal; outside: insideCount 0;
//   * |a| non-decreasing as d decreases (the law: F grows as δ falls, constant below δ_min);
//   * with a velocity, a equals the law evaluated on the contact built by hand (same tolerance), finite.
template <class Wall>
void sweepApproach(const Approach& ap) {
  SCOPED_TRACE(ap.name);
  const WallFluid f = paperFluid();
  const double l = f.spacing, h = f.h;
  const std::vector<dem::DemBody> bodies{cubeAt(2 * l, Vec3::Zero())};
  const double band = geometry::kClipRelTol * bodies[0].local.lengthScale();
  ASSERT_NEAR(band / (geometry::kClipRelTol * 2.0 * std::sqrt(3.0) * l), 1.0, 1e-12);
  const double aMax = 9.0 * l * l * f.B / f.mass;
  const Vec3 v(0.3, -0.2, 0.15);
  double previous = 0.0;
  for (const double dh : {1.0, 0.5, 1.0 / 3.0, 0.3, 0.2, 0.1, 1.0 / 30.0, 1e-2, 1e-4, 1e-8, 1e-10, 5e-11,
                          1e-12, 0.0, -1e-12, -1e-6, -1e-2}) {
    const double d = dh * h;
    SCOPED_TRACE(::testing::Message() << "d/h = " << dh);
    const Vec3 x = ap.p0 + d * ap.u;
    const Probe p = probe<Wall>(bodies, {0}, x, Vec3::Zero());
    ASSERT_TRUE(p.a.allFinite());
    EXPECT_EQ(p.contacts, 1u);
    const bool on = std::abs(d) <= band;
    double minComponent = 1.0;
    for (const Vec3& n : ap.faceNormals) minComponent = std::min(minComponent, n.dot(ap.u));
    const double dirTol = 1e-12 + (d > 0 ? 1e-21 / d : 0.0);
    if (d * minComponent > band) {
      const Vec3 expected = eq37(f, d) / f.mass * ap.u;
      EXPECT_LE((p.a - expected).norm(), dirTol * std::max(expected.norm(), aMax))
          << "a = " << p.a.transpose() << ", expected " << expected.transpose();
      EXPECT_EQ(p.inside, 0u);
    } else if (d > band) {
      EXPECT_EQ(p.inside, 0u);
      EXPECT_LE(std::abs(p.a.norm() / (eq37(f, d) / f.mass) - 1.0), 1e-12);
      double best = (p.a.normalized() - ap.u).norm();
      for (const Vec3& n : ap.faceNormals) best = std::min(best, (p.a.normalized() - n).norm());
      EXPECT_LE(best, dirTol) << "a/|a| = " << p.a.normalized().transpose();
    } else {
      EXPECT_EQ(p.inside, 1u);
      EXPECT_LE(std::abs(p.a.norm() / aMax - 1.0), 1e-12);
      if (on) {
        EXPECT_LE((p.a / aMax - ap.onNormal).norm(), 1e-12) << "a/|a| = " << (p.a / p.a.norm()).transpose();
      } else {
        double best = 1e300;
        for (const Vec3& n : ap.insideNormals) best = std::min(best, (p.a / aMax - n).norm());
        EXPECT_LE(best, 1e-12) << "a/|a| = " << (p.a / p.a.norm()).transpose();
      }
    }
    EXPECT_GE(p.a.norm(), previous * (1.0 - 1e-12)) << "not monotonic";
    if (d > 0.05 * l && d < 0.5 * l) {
      EXPECT_GT(p.a.norm(), previous * (1.0 + 1e-6)) << "not growing";
    }
    previous = p.a.norm();
    // with a velocity: the law on the contact the documentation says the loop builds
    const Probe pv = probe<Wall>(bodies, {0}, x, v);
    ASSERT_TRUE(pv.a.allFinite());
    const Vec3 normal = d * minComponent > band ? ap.u : Vec3(p.a / p.a.norm());
    const Vec3 expected = lawAcceleration<Wall>(d, normal, v);
    EXPECT_LE((pv.a - expected).norm(), dirTol * expected.norm());
  }
}

template <class Wall>
void faceEdgeVertexSweeps() {
  const double l = paperFluid().spacing;
  const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
  // Face +y of the cube [−l, l]³ at (0.3 l, l, −0.2 l): the normal is +y on, outside and inside.
  sweepApproach<Wall>({"face", Vec3(0.3 * l, l, -0.2 * l), Y, Y, {Y}, {Y}});
  // The edge x = y = l at its midpoint, along the bisector: "away from the centroid" is the bisector too.
  const Vec3 bis = Vec3(1, 1, 0).normalized();
  sweepApproach<Wall>({"edge midpoint, bisector", Vec3(l, l, 0), bis, bis, {X, Y}, {X, Y}});
  // The edge at z = 0.6 l, approached at 20° from the x face: the normal outside is the approach direction
  // (from the closest point, on the edge); ON the edge the documented normal is from the centroid,
  // (1, 1, 0.6)/|..|, which has a component along the edge; inside, the nearest face is y (sin 20° < cos
  // 20°).
  const double t = 20.0 * std::numbers::pi / 180.0;
  sweepApproach<Wall>({"edge off-centre, 20 degrees",
                       Vec3(l, l, 0.6 * l),
                       Vec3(std::cos(t), std::sin(t), 0),
                       Vec3(1, 1, 0.6).normalized(),
                       {Y},
                       {X, Y}});
  // The vertex (l, l, l) along the diagonal; and along (1, 0.5, 0.8) (inside its normal cone): ON the
  // vertex the normal is the diagonal, inside the nearest face is y (the smallest component).
  const Vec3 diag = Vec3(1, 1, 1).normalized();
  sweepApproach<Wall>({"vertex, diagonal", Vec3(l, l, l), diag, diag, {X, Y, Z}, {X, Y, Z}});
  sweepApproach<Wall>(
      {"vertex, oblique", Vec3(l, l, l), Vec3(1, 0.5, 0.8).normalized(), diag, {Y}, {X, Y, Z}});
}

TEST(ParticleOnAFeature, VirtualParticleWallIsFiniteOutwardAndMonotonicToTheSurface) {
  faceEdgeVertexSweeps<kernels::VirtualParticleWall>();
}
TEST(ParticleOnAFeature, WallIntegralIsFiniteOutwardAndMonotonicToTheSurface) {
  faceEdgeVertexSweeps<kernels::WallIntegral>();
}

// ------------------------------------------------------------------ many grains touching one particle
/// The particle's acceleration from the bodies one at a time (each alone in its own loop), summed.
template <class Wall>
Vec3 oneByOne(const std::vector<dem::DemBody>& bodies, const Vec3& x, const Vec3& v) {
  Vec3 sum = Vec3::Zero();
  for (const dem::DemBody& b : bodies) sum += probe<Wall>({b}, {0}, x, v).a;
  return sum;
}

/// Newton's third law: the loads on the bodies add up to −m a (round-off, 1e-12 of the largest term).
void expectThirdLaw(const Probe& p, double scale) {
  const WallFluid f = paperFluid();
  Vec3 onBodies = Vec3::Zero();
  for (const auto& [force, torque] : p.loads) onBodies += force;
  EXPECT_LE((onBodies + f.mass * p.a).norm(), 1e-12 * f.mass * scale);
}

// Six cubes of edge 2l, each its own grain, their faces at distance g = 0.3 l from the particle on ±x, ±y,
// ±z. At the centre the six repulsions F(g) cancel: |Σ a| <= 1e-12 · 6 F(g)/m (round-off; the six world
// shapes are the same local shape translated by ±(l + g), mirror-exact to ~1e-16 relative). Displaced by
// p = (0.05, −0.03, 0.02) l: Σ_k [F(g + p_k) − F(g − p_k)]/m e_k (Eq. 37: the face at g − p_k pushes
// along −e_k, the one at g + p_k along +e_k), and the loop's total equals the
// bodies' sum one by one (with a velocity too: then the six drags add up instead of cancelling).
// Tolerance 1e-12 relative to the largest single term (round-off).
template <class Wall>
void sixCubes() {
  const WallFluid f = paperFluid();
  const double l = f.spacing, g = 0.3 * l;
  std::vector<dem::DemBody> bodies;
  for (int k = 0; k < 3; ++k)
    for (const double s : {1.0, -1.0}) bodies.push_back(cubeAt(2 * l, s * (l + g) * Vec3::Unit(k)));
  const std::vector<std::uint32_t> grains{0, 1, 2, 3, 4, 5};
  const double aG = eq37(f, g) / f.mass;
  ASSERT_GT(aG, 0.0);
  {
    const Probe p = probe<Wall>(bodies, grains, Vec3::Zero(), Vec3::Zero());
    EXPECT_EQ(p.contacts, 6u);
    EXPECT_EQ(p.inside, 0u);
    EXPECT_LE(p.a.norm(), 1e-12 * 6 * aG) << p.a.transpose();
    for (const auto& [force, torque] : p.loads)
      EXPECT_LE(std::abs(force.norm() / (f.mass * aG) - 1.0), 1e-12);
    expectThirdLaw(p, 6 * aG);
  }
  const Vec3 shift = Vec3(0.05, -0.03, 0.02) * l;
  Vec3 expected;
  for (int k = 0; k < 3; ++k) expected[k] = (eq37(f, g + shift[k]) - eq37(f, g - shift[k])) / f.mass;
  const Probe p = probe<Wall>(bodies, grains, shift, Vec3::Zero());
  EXPECT_LE((p.a - expected).norm(), 1e-12 * 6 * aG) << p.a.transpose() << " vs " << expected.transpose();
  EXPECT_LE((p.a - oneByOne<Wall>(bodies, shift, Vec3::Zero())).norm(), 1e-12 * 6 * aG);
  const Vec3 v(0.4, 0.1, -0.25);
  const Probe pv = probe<Wall>(bodies, grains, shift, v);
  ASSERT_TRUE(pv.a.allFinite());
  EXPECT_LE((pv.a - oneByOne<Wall>(bodies, shift, v)).norm(), 1e-12 * pv.a.norm());
  expectThirdLaw(pv, 6 * pv.a.norm());
}

TEST(ManyGrainsOneParticle, SixCubesAroundAParticleVirtualParticle) {
  sixCubes<kernels::VirtualParticleWall>();
}
TEST(ManyGrainsOneParticle, SixCubesAroundAParticleWallIntegral) {
  sixCubes<kernels::WallIntegral>();
}

// Eight cubes of edge 2l centred at (±l, ±l, ±l): the particle at the origin is a vertex of all eight. Each
// grain sees it ON its vertex: insideCount 8, the largest repulsion 9 l² B along the documented normal, away
// from that cube's centroid, −c/|c|; the eight cancel, |Σ a| <= 1e-12 · 8 · 9 l² B/m (round-off). Each body
// gets +9 l² B c/|c| (pushed away from the particle). With a velocity, the repulsions cancel and the total is
// the eight drags at δ_min (the law on hand-built contacts, summed), finite. Slightly off the vertex (on the
// edges or faces of some cubes, inside others): the total equals the one-by-one sum.
// The same eight cubes as ONE assembly (a tiled block): one contact, the nearest member's (ties: the
// first), so the particle gets 9 l² B/m along one of the eight diagonals — documented, though the choice is
// arbitrary for a particle at an interior seam.
template <class Wall>
void eightCubes() {
  const WallFluid f = paperFluid();
  const double l = f.spacing;
  std::vector<dem::DemBody> bodies;
  std::vector<Vec3> centres;
  for (int i = 0; i < 8; ++i) {
    centres.emplace_back(i & 1 ? l : -l, i & 2 ? l : -l, i & 4 ? l : -l);
    bodies.push_back(cubeAt(2 * l, centres.back()));
  }
  const std::vector<std::uint32_t> grains{0, 1, 2, 3, 4, 5, 6, 7};
  const double aMax = 9.0 * l * l * f.B / f.mass;
  {
    const Probe p = probe<Wall>(bodies, grains, Vec3::Zero(), Vec3::Zero());
    EXPECT_EQ(p.contacts, 8u);
    EXPECT_EQ(p.inside, 8u);
    ASSERT_TRUE(p.a.allFinite());
    EXPECT_LE(p.a.norm(), 1e-12 * 8 * aMax) << p.a.transpose();
    for (std::size_t i = 0; i < 8; ++i)
      EXPECT_LE((p.loads[i].first - f.mass * aMax * centres[i].normalized()).norm(), 1e-12 * f.mass * aMax)
          << "body " << i;
    expectThirdLaw(p, 8 * aMax);
  }
  {
    const Vec3 v(0.4, 0.1, -0.25);
    const Probe p = probe<Wall>(bodies, grains, Vec3::Zero(), v);
    Vec3 expected = Vec3::Zero();
    for (const Vec3& c : centres) expected += lawAcceleration<Wall>(0.0, -c.normalized(), v);
    ASSERT_TRUE(p.a.allFinite());
    EXPECT_LE((p.a - expected).norm(), 1e-12 * 8 * aMax);
  }
  for (const Vec3& off :
       {Vec3(1e-3 * l, 0, 0), Vec3(0.01 * l, 0.02 * l, -0.015 * l), Vec3(0, 1e-13 * l, 0)}) {
    SCOPED_TRACE("offset " + std::to_string(off.x() / l) + ", " + std::to_string(off.y() / l) + ", " +
                 std::to_string(off.z() / l));
    const Vec3 v(0.4, 0.1, -0.25);
    const Probe p = probe<Wall>(bodies, grains, off, v);
    ASSERT_TRUE(p.a.allFinite());
    EXPECT_EQ(p.contacts, 8u);
    EXPECT_LE((p.a - oneByOne<Wall>(bodies, off, v)).norm(), 1e-12 * 8 * aMax);
    expectThirdLaw(p, 8 * aMax);
  }
  {
    const Probe p = probe<Wall>(bodies, std::vector<std::uint32_t>(8, 0), Vec3::Zero(), Vec3::Zero());
    EXPECT_EQ(p.contacts, 1u);
    EXPECT_EQ(p.inside, 1u);
    double best = 1e300;
    for (const Vec3& c : centres) best = std::min(best, (p.a / aMax + c.normalized()).norm());
    EXPECT_LE(best, 1e-12) << p.a.transpose();
  }
}

TEST(ManyGrainsOneParticle, EightCubesMeetingAtTheParticleVirtualParticle) {
  eightCubes<kernels::VirtualParticleWall>();
}
TEST(ManyGrainsOneParticle, EightCubesMeetingAtTheParticleWallIntegral) {
  eightCubes<kernels::WallIntegral>();
}

}  // namespace
}  // namespace demsph
