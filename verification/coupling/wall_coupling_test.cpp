// The wall couplings (kernels/coupling/virtual_particle.hpp) and the coupling loop
// (reference/coupling/fluid_body_coupling.hpp) against independent values: the closed-form stand-off of
// Eq. 37, the paper's own constant σ_VP = 2/(3 h l²), the half-space integrals by adaptive quadrature
// (Boost.Math), the continuum identity that makes the wall integral carry the fluid's own stress, a
// brute-force loop over every particle and body, Newton's third law, and the treatment of particles on and
// inside a solid.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "coupling/fluid_body_coupling.hpp"
#include "coupling/static_bodies.hpp"
#include "dem/dem_scenes.hpp"
#include "geometry/shapes.hpp"
#include "kernels/registry.hpp"

namespace demsph {
namespace {

using geometry::Vec3;
using kernels::CubicSpline;
using kernels::WallFluid;
using verification::StaticBodies;

// The paper's fluid at l = 1 µm (method.md §5).
WallFluid paperFluid() {
  const double l = 1e-6;
  return WallFluid{l, 1.5 * l, 1e7, 1.0, 0.09, 1130.0 * l * l * l};
}

TEST(WallRepulsion, ZeroBeyondHalfSpacingAndTheEquilibriumStandOff) {
  const WallFluid f = paperFluid();
  const double l = f.spacing;
  // Eq. 37: F = 0 for 2δ >= l exactly, positive just inside.
  EXPECT_EQ(kernels::wallRepulsion(f, 0.5 * l), 0.0);
  EXPECT_EQ(kernels::wallRepulsion(f, 0.7 * l), 0.0);
  EXPECT_GT(kernels::wallRepulsion(f, 0.5 * l * (1 - 1e-9)), 0.0);
  // Under a pressure p the particle (a cube of face l²) rests where F = p l²: δ = l / (2 (1 + p/B)).
  for (const double p : {1e3, 1e5, 1e6, 5e6}) {
    const double delta = l / (2.0 * (1.0 + p / f.B));
    // Tolerance: round-off of a few operations on numbers of order l² B (1e-12 relative).
    EXPECT_NEAR(kernels::wallRepulsion(f, delta) / (p * l * l), 1.0, 1e-12) << "p = " << p;
  }
  // χ = 7: l² B ((l/2δ)^7 − 1) at δ = l/4 is 127 l² B.
  WallFluid f7 = f;
  f7.chi = 7.0;
  EXPECT_NEAR(kernels::wallRepulsion(f7, 0.25 * l) / (127.0 * l * l * f.B), 1.0, 1e-12);
}

TEST(VirtualParticleWall, ThePapersEquation38WithItsConstant) {
  const WallFluid f = paperFluid();
  const auto p = kernels::VirtualParticleWall::make<CubicSpline>(f);
  const double l = f.spacing, h = f.h;
  // The paper's σ_VP = 2/(3 h l²) for the cubic spline (Eq. 38).
  EXPECT_NEAR(p.sigmaVP * 3.0 * h * l * l / 2.0, 1.0, 1e-14);
  kernels::WallContact c;
  c.normal = Vec3::UnitY();
  c.relativeVelocity = Vec3(2.0, 0.0, -1.0);
  c.density = 1135.0;
  for (const double r : {0.3 * l, 0.6 * l, 1.2 * l, 2.0 * l, 2.9 * l}) {
    c.distance = r;
    const double q = r / h;
    const double fp = q <= 1 ? -3 * q + 2.25 * q * q : q < 2 ? -0.75 * (2 - q) * (2 - q) : 0.0;
    const double dWdr = 2.0 / (3.0 * h * l * l) * fp / h;
    const double morris = 2.0 * f.eta * f.mass * r * dWdr / (c.density * c.density * (r * r + 0.01 * h * h));
    const double rep = r < 0.5 * l ? l * l * f.B * (l / (2 * r) - 1) / f.mass : 0.0;
    const Vec3 expected = rep * c.normal + morris * c.relativeVelocity;
    const Vec3 a = kernels::VirtualParticleWall::acceleration<CubicSpline>(p, c);
    // Tolerance: round-off (the terms are of order 1e10 m/s² and agree to ~1e-15 relative).
    EXPECT_NEAR((a - expected).norm(), 0.0, 1e-12 * expected.norm()) << "r = " << r;
  }
  // Beyond the support nothing.
  c.distance = 3.0 * l + 1e-12;
  EXPECT_EQ(kernels::VirtualParticleWall::acceleration<CubicSpline>(p, c).norm(), 0.0);
}

// g(q) = q f'(q) / (q² + 0.01) of the wall integral, cubic spline.
double cubicG(double q) {
  const double fp = CubicSpline::dfdq<double>(q);
  return q * fp / (q * q + 0.01);
}

/// ∫_{z > d} g(r) (z − d)^k dV over the half-space, dimensionless (h = 1), by Gauss–Kronrod: the slab at
/// depth z holds 2π ∫_z^2 g(r) r dr (the disc integral with ρ dρ = r dr), then the integral over z.
double halfSpaceIntegral(double d, int k) {
  using boost::math::quadrature::gauss_kronrod;
  auto ring = [](double r) { return 2.0 * std::numbers::pi * r * cubicG(r); };
  auto slab = [&](double z) {  // split at the kernel's knot r = 1
    if (z < 1.0)
      return gauss_kronrod<double, 31>::integrate(ring, z, 1.0, 10, 1e-14) +
             gauss_kronrod<double, 31>::integrate(ring, 1.0, 2.0, 10, 1e-14);
    return gauss_kronrod<double, 31>::integrate(ring, z, 2.0, 10, 1e-14);
  };
  auto outer = [&](double z) { return slab(z) * std::pow(z - d, k); };
  if (d < 1.0)
    return gauss_kronrod<double, 31>::integrate(outer, d, 1.0, 10, 1e-12) +
           gauss_kronrod<double, 31>::integrate(outer, 1.0, 2.0, 10, 1e-12);
  return gauss_kronrod<double, 31>::integrate(outer, d, 2.0, 10, 1e-12);
}

TEST(WallIntegralTable, MatchesAdaptiveQuadratureOfTheHalfSpace) {
  const kernels::WallIntegralTable<CubicSpline> table;
  for (const double d : {0.0, 0.05, 1.0 / 3.0, 0.5, 0.9, 1.0, 1.37, 1.8, 1.99}) {
    const double i0 = halfSpaceIntegral(d, 0), i1 = halfSpaceIntegral(d, 1);
    // Tolerance: the table interpolates linearly on 516 intervals of a function with bounded second
    // derivative (error ≈ Δ²/8 · |I''| ≈ 2e-6 · |I''|), 1e-4 relative to Î0(0) covers it.
    EXPECT_NEAR(table.I0(d), i0, 1e-4 * std::abs(halfSpaceIntegral(0.0, 0))) << "d = " << d;
    EXPECT_NEAR(table.I1(d), i1, 1e-4 * std::abs(halfSpaceIntegral(0.0, 1))) << "d = " << d;
  }
  EXPECT_EQ(table.I0(2.0), 0.0);
  EXPECT_EQ(table.I1(2.5), 0.0);
}

TEST(WallIntegralTable, CarriesTheStressTheMorrisTermCarriesInsideTheFluid) {
  // A continuum of fluid in linear shear over the wall: the wall's total force per area, 2 η γ̇ σ_3 ∫_0^2
  // [d Î0(d) + Î1(d)] dd, equals (with the same integrand) the Morris term's momentum flux through any plane
  // inside the fluid, 2 η γ̇ σ_3 (2π/3) ∫_0^2 q⁵ f'(q)/(q² + 0.01) dq, which without the 0.01 h² would be
  // exactly −η γ̇ (a normalised kernel: 4π σ_3 ∫ q² f dq = 1).
  const kernels::WallIntegralTable<CubicSpline> table;
  const double sigma3 = CubicSpline::sigma<double>(3);
  double wall = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {  // midpoint rule on the piecewise-linear table
    const double d = (i + 0.5) * 2.0 / n;
    wall += (d * table.I0(d) + table.I1(d)) * 2.0 / n;
  }
  wall *= 2.0 * sigma3;
  using boost::math::quadrature::gauss_kronrod;
  auto flux = [](double q) { return std::pow(q, 5) * CubicSpline::dfdq<double>(q) / (q * q + 0.01); };
  const double bulk = 2.0 * sigma3 * (2.0 * std::numbers::pi / 3.0) *
                      (gauss_kronrod<double, 31>::integrate(flux, 0.0, 1.0, 15, 1e-13) +
                       gauss_kronrod<double, 31>::integrate(flux, 1.0, 2.0, 15, 1e-13));
  // Tolerance: the table's interpolation error (1e-4 relative, previous test) integrated.
  EXPECT_NEAR(wall / bulk, 1.0, 2e-4);
  // The 0.01 h² regularisation lowers the stress by 0.98 % for the cubic spline at h = 1.5 l (measured
  // −bulk = 0.9902); bounds ±0.3 %: a check that the flux is the integral of a normalised kernel (ε = 0
  // gives exactly 1) lowered by the regularisation, not a tuned number.
  EXPECT_GT(-bulk, 0.987);
  EXPECT_LT(-bulk, 0.993);
}

// ---- the coupling loop ---------------------------------------------------------------------------------

const kernels::Material kMaterial{1e9, 0.3, 0.0, 0.0};

dem::DemBody movingBody(const geometry::ConvexPolyhedron& shape, const Vec3& x, const Vec3& v,
                        const Vec3& w) {
  dem::DemBody b = verification::makeBody("b", shape, 3000.0, geometry::Pose{x, geometry::Quat::Identity()},
                                          kMaterial, dem::Motion::Prescribed);
  b.body.v = v;
  b.body.setOmega(w);
  return b;
}

/// The coupling's accelerations by brute force: every particle against every assembly, the closest point
/// over the assembly's members by a loop, the same law.
template <class Wall>
std::vector<Vec3> bruteForce(const WallFluid& f, const sph::Domain& domain, const StaticBodies& dem,
                             const std::vector<std::uint32_t>& assemblyOf, const sph::FluidState<double>& s) {
  const auto params = Wall::template make<CubicSpline>(f);
  std::vector<Vec3> a(s.size(), Vec3::Zero());
  const std::uint32_t assemblies = *std::max_element(assemblyOf.begin(), assemblyOf.end()) + 1;
  for (std::size_t p = 0; p < s.size(); ++p)
    for (std::uint32_t g = 0; g < assemblies; ++g) {
      double best = 1e300;
      std::size_t bi = 0;
      geometry::SurfacePoint bp;
      Vec3 xp;
      for (std::size_t i = 0; i < assemblyOf.size(); ++i) {
        if (assemblyOf[i] != g) continue;
        const Vec3 c = dem.bodies()[i].body.x;
        const Vec3 img = c + domain.minimumImage<double>(Vec3(s.x[p] - c));
        const geometry::SurfacePoint sp = geometry::closestPoint(dem.worldShape(i), img);
        if (sp.signedDistance < best) {
          best = sp.signedDistance;
          bi = i;
          bp = sp;
          xp = img;
        }
      }
      if (best > 2.0 * f.h) continue;
      const dem::RigidBody& b = dem.bodies()[bi].body;
      kernels::WallContact c;
      c.distance = std::max(best, kernels::kMinDistanceOverL * f.spacing);
      c.normal = best > 0 ? Vec3((xp - bp.point) / best) : Vec3((bp.point - xp).normalized());
      c.relativeVelocity = s.v[p] - (b.v + b.omega().cross(bp.point - b.x));
      c.density = s.rho[p];
      a[p] += Wall::template acceleration<CubicSpline>(params, c);
    }
  return a;
}

/// The brute-force check's scene: a plate of 12 × 10 cubes (one assembly, prescribed), an icosahedron across
/// the periodic x edge and a random grain (one assembly each; `freeGrains`: both free, else prescribed), in a
/// box periodic along x and z.
struct BruteForceScene {
  sph::Domain domain;
  std::vector<dem::DemBody> bodies;
  std::vector<std::uint32_t> assemblyOf;

  explicit BruteForceScene(bool freeGrains) {
    const double l = paperFluid().spacing;
    domain.lo = Vec3::Zero();
    domain.hi = Vec3(12e-6, 9e-6, 10e-6);
    domain.periodic = {true, false, true};
    const auto cube = geometry::shapes::cube(l);
    for (int i = 0; i < 12; ++i)
      for (int k = 0; k < 10; ++k) {
        bodies.push_back(
            movingBody(cube, Vec3((i + 0.5) * l, -0.5 * l, (k + 0.5) * l), Vec3(0.3, 0, 0), Vec3::Zero()));
        assemblyOf.push_back(0);
      }
    bodies.push_back(movingBody(geometry::shapes::icosahedron(2e-6), Vec3(0.5e-6, 5e-6, 5e-6),
                                Vec3(0.1, -0.2, 0), Vec3(1e5, 2e5, -3e5)));
    assemblyOf.push_back(1);
    bodies.push_back(movingBody(geometry::shapes::randomGrain({14, 7, 1.8e-6, 0.7}), Vec3(7e-6, 4e-6, 3e-6),
                                Vec3::Zero(), Vec3(0, 0, 4e5)));
    assemblyOf.push_back(2);
    if (freeGrains)
      for (std::size_t i = bodies.size() - 2; i < bodies.size(); ++i)
        bodies[i].body.motion = dem::Motion::Free;
  }
};

/// 1500 particles at random in the scene's box (some below the plate's top face, y < 0), random velocities
/// and densities.
sph::FluidState<double> randomParticles(const WallFluid& f) {
  sph::FluidState<double> s;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 1500; ++i)
    s.x.push_back(Vec3(12e-6 * u(rng), -0.3e-6 + 9.3e-6 * u(rng), 10e-6 * u(rng)));
  s.resize(s.x.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.v[i] = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    s.rho[i] = 1130.0 * (1.0 + 0.01 * (u(rng) - 0.5));
  }
  s.mass = f.mass;
  return s;
}

template <class Wall>
void checkAgainstBruteForce() {
  const WallFluid f = paperFluid();
  const BruteForceScene scene(false);
  const sph::Domain& domain = scene.domain;
  const std::vector<std::uint32_t>& assemblyOf = scene.assemblyOf;
  StaticBodies dem(scene.bodies);
  sph::FluidState<double> s = randomParticles(f);
  coupling::FluidBodyCoupling<CubicSpline, Wall, double> loop(f, domain, assemblyOf,
                                                              kernels::CouplingTorque::SymmetricStress);
  loop.apply(dem, s, s.v);
  const std::vector<Vec3> expected = bruteForce<Wall>(f, domain, dem, assemblyOf, s);
  double scale = 0.0;
  std::size_t touched = 0, inside = 0;
  for (std::size_t p = 0; p < s.size(); ++p) {
    scale = std::max(scale, expected[p].norm());
    touched += expected[p].norm() > 0.0;
  }
  Vec3 onParticles = Vec3::Zero();
  for (std::size_t p = 0; p < s.size(); ++p) {
    // Tolerance: the same arithmetic in another order (round-off relative to the largest acceleration).
    EXPECT_NEAR((s.a[p] - expected[p]).norm(), 0.0, 1e-12 * scale) << "particle " << p;
    onParticles += f.mass * s.a[p];
  }
  (void)inside;
  EXPECT_GT(touched, 300u);           // the scene exercises the loop: a third of the particles touch a body
  EXPECT_GT(loop.insideCount(), 0u);  // and some start inside the grains or the plate
  // Newton's third law: the bodies get the opposite of the particles' total.
  loop.addReactions(dem);
  Vec3 onBodies = Vec3::Zero();
  for (const auto& [force, torque] : dem.load_) onBodies += force;
  EXPECT_NEAR((onBodies + onParticles).norm(), 0.0, 1e-12 * f.mass * scale * double(touched));
}

TEST(FluidBodyCoupling, VirtualParticleLoopEqualsBruteForceAsTheBodiesMove) {
  // The body grids follow the bodies: the plate (prescribed) is carried 0.7 l a step along x, across the
  // periodic face (its cubes wrapped there one by one, as the DEM does), the two grains (free) each along a
  // random path with a turn; after every move the loop equals the brute force. The plate's grid is built once
  // (it moves rigidly); the grains' grid again when they have moved apart by more than half its skin.
  const WallFluid f = paperFluid();
  const double l = f.spacing;
  const BruteForceScene scene(true);
  StaticBodies dem(scene.bodies);
  sph::FluidState<double> s = randomParticles(f);
  coupling::FluidBodyCoupling<CubicSpline, kernels::VirtualParticleWall, double> loop(
      f, scene.domain, scene.assemblyOf, kernels::CouplingTorque::SymmetricStress);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<dem::DemBody> bodies = scene.bodies;
  for (int step = 0; step < 6; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    std::fill(s.a.begin(), s.a.end(), Vec3::Zero());
    loop.apply(dem, s, s.v);
    const std::vector<Vec3> expected =
        bruteForce<kernels::VirtualParticleWall>(f, scene.domain, dem, scene.assemblyOf, s);
    double scale = 0.0, worst = 0.0;
    for (std::size_t p = 0; p < s.size(); ++p) {
      scale = std::max(scale, expected[p].norm());
      worst = std::max(worst, (s.a[p] - expected[p]).norm());
    }
    ASSERT_GT(scale, 0.0);
    // Tolerance: the same arithmetic in another order (round-off relative to the largest acceleration).
    EXPECT_NEAR(worst, 0.0, 1e-12 * scale);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      dem::RigidBody& b = bodies[i].body;
      if (b.motion == dem::Motion::Prescribed) {
        b.x.x() += 0.7 * l;
        if (b.x.x() >= scene.domain.hi.x()) b.x.x() -= scene.domain.length().x();  // the DEM's wrap
      } else {
        b.x += 0.3 * l * Vec3(u(rng), u(rng), u(rng));
        b.q = (geometry::Quat(Eigen::AngleAxisd(0.2, Vec3::UnitZ())) * b.q).normalized();
      }
      dem.place(i, b.pose());
    }
  }
  // The plate's grid once, the grains' at the first apply and again as they drift apart (0.3 l random steps
  // against a half-skin of 0.375 l): 2 + a few.
  RecordProperty("grid_builds", int(loop.gridBuilds()));
  EXPECT_GE(loop.gridBuilds(), 3u);
  EXPECT_LE(loop.gridBuilds(), 7u);
}

TEST(FluidBodyCoupling, VirtualParticleLoopEqualsBruteForce) {
  checkAgainstBruteForce<kernels::VirtualParticleWall>();
}
TEST(FluidBodyCoupling, WallIntegralLoopEqualsBruteForce) {
  checkAgainstBruteForce<kernels::WallIntegral>();
}

TEST(FluidBodyCoupling, ATiledPlateCouplesOnceLikeOneBox) {
  // A particle above a plate of 4 × 4 cubes sees one contact, the one a single 4l × l × 4l box would give.
  const WallFluid f = paperFluid();
  const double l = f.spacing;
  sph::Domain domain;
  domain.lo = Vec3(-10e-6, -10e-6, -10e-6);
  domain.hi = Vec3(10e-6, 10e-6, 10e-6);
  std::vector<dem::DemBody> cubes;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k)
      cubes.push_back(movingBody(geometry::shapes::cube(l), Vec3((i - 1.5) * l, -0.5 * l, (k - 1.5) * l),
                                 Vec3(1, 0, 0), Vec3::Zero()));
  StaticBodies tiled(cubes);
  StaticBodies box({movingBody(geometry::shapes::box(Vec3(4 * l, l, 4 * l)), Vec3(0, -0.5 * l, 0),
                               Vec3(1, 0, 0), Vec3::Zero())});
  sph::FluidState<double> s;
  s.x = {Vec3(0.3 * l, 0.4 * l, 0.2 * l), Vec3(-1.0 * l, 1.1 * l, 0.9 * l),
         Vec3(0.5 * l, 0.45 * l, -0.5 * l)};
  s.resize(3);
  for (auto& r : s.rho) r = 1130.0;
  s.mass = f.mass;
  coupling::FluidBodyCoupling<CubicSpline, kernels::VirtualParticleWall, double> a(
      f, domain, std::vector<std::uint32_t>(16, 0), kernels::CouplingTorque::SymmetricStress);
  a.apply(tiled, s, s.v);
  const auto tiledA = s.a;
  EXPECT_EQ(a.contactCount(), 3u);  // one per particle, not one per cube within 2h
  std::fill(s.a.begin(), s.a.end(), Vec3::Zero());
  coupling::FluidBodyCoupling<CubicSpline, kernels::VirtualParticleWall, double> b(
      f, domain, {0}, kernels::CouplingTorque::SymmetricStress);
  b.apply(box, s, s.v);
  for (std::size_t p = 0; p < 3; ++p) {
    ASSERT_GT(s.a[p].norm(), 0.0);
    // Tolerance: the closest point on a shared face (x = 0.5 l lies on the face between two cubes) is the
    // same point to round-off.
    EXPECT_NEAR((tiledA[p] - s.a[p]).norm(), 0.0, 1e-12 * s.a[p].norm()) << "particle " << p;
  }
}

TEST(FluidBodyCoupling, ParticlesOnAndInsideASolidArePushedOutAndCounted) {
  const WallFluid f = paperFluid();
  const double l = f.spacing;
  sph::Domain domain;
  domain.lo = Vec3(-5e-6, -5e-6, -5e-6);
  domain.hi = Vec3(5e-6, 5e-6, 5e-6);
  StaticBodies dem({movingBody(geometry::shapes::cube(2 * l), Vec3::Zero(), Vec3::Zero(), Vec3::Zero())});
  sph::FluidState<double> s;
  // Inside, nearest to the +y face; exactly on the +x face; at the centre (every face equally near).
  s.x = {Vec3(0.1 * l, 0.8 * l, -0.2 * l), Vec3(l, 0.3 * l, 0.0), Vec3::Zero()};
  s.resize(3);
  for (auto& r : s.rho) r = 1130.0;
  s.mass = f.mass;
  coupling::FluidBodyCoupling<CubicSpline, kernels::WallIntegral, double> loop(
      f, domain, {0}, kernels::CouplingTorque::SymmetricStress);
  loop.apply(dem, s, s.v);
  EXPECT_EQ(loop.insideCount(), 3u);
  // The largest repulsion, 9 l² B at δ = 0.05 l (χ = 1), out through the nearest face.
  const double a9 = 9.0 * l * l * f.B / f.mass;
  EXPECT_NEAR((s.a[0] - a9 * Vec3::UnitY()).norm(), 0.0, 1e-12 * a9);
  EXPECT_NEAR((s.a[1] - a9 * Vec3::UnitX()).norm(), 0.0, 1e-12 * a9);
  for (const Vec3& a : s.a) {
    EXPECT_TRUE(a.allFinite());
    EXPECT_NEAR(a.norm(), a9, 1e-12 * a9);  // at rest: the repulsion only, of full size, never NaN
  }
}

// The symmetric-stress torque term (kernels/coupling/coupling_torque.hpp) against the surface integral it
// stands for, η ∮ (r − c) × (n × ω) dA, face by face (each face's first moment ∫ r dA by triangle fans), on
// bodies of every kind placed anywhere: the divergence theorem's −2 η V ω.
TEST(CouplingTorque, TheSymmetricStressTermIsTheTorqueOfTheTractionItAdds) {
  const double eta = 0.09;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<geometry::ConvexPolyhedron> shapes = {
      geometry::shapes::cube(1e-6), geometry::shapes::icosahedron(2e-6),
      geometry::shapes::geodesicSphere(1e-6, 2), geometry::shapes::randomGrain({14, 7, 1.8e-6, 0.7}),
      geometry::shapes::randomGrain({30, 3, 1e-6, 0.9})};
  for (const geometry::ConvexPolyhedron& local : shapes) {
    geometry::Pose pose;
    pose.position = Vec3(u(rng), u(rng), u(rng)) * 1e-5;
    pose.orientation = geometry::Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    const geometry::ConvexPolyhedron body = local.transformed(pose);
    const Vec3 omega = Vec3(u(rng), u(rng), u(rng)) * 3e5;
    Vec3 integral = Vec3::Zero();
    for (const geometry::Face& face : body.faces()) {
      const Vec3 n = face.plane.normal;
      Vec3 moment = Vec3::Zero();  // ∫ (r − c) dA over the face
      const Vec3 v0 = body.vertices()[face.loop[0]] - body.centroid();
      for (std::size_t k = 1; k + 1 < face.loop.size(); ++k) {
        const Vec3 v1 = body.vertices()[face.loop[k]] - body.centroid();
        const Vec3 v2 = body.vertices()[face.loop[k + 1]] - body.centroid();
        moment += 0.5 * (v1 - v0).cross(v2 - v0).norm() * (v0 + v1 + v2) / 3.0;
      }
      integral += eta * moment.cross(n.cross(omega));
    }
    const Vec3 term = kernels::symmetricStressTorque(eta, body.volume(), omega);
    // Tolerance: round-off of the face sums, relative to the term (exact identity).
    EXPECT_NEAR((term - integral).norm(), 0.0, 1e-12 * term.norm()) << body.faces().size() << " faces";
  }
}

// The loop adds the term once per body the fluid touches, to the torque only; the particles' accelerations
// and the forces are those of "morris"; an untouched body gets nothing.
TEST(FluidBodyCoupling, TheSymmetricStressTermGoesToTheTouchedBodiesTorqueOnly) {
  const WallFluid f = paperFluid();
  sph::Domain domain;
  domain.lo = Vec3(-1e-5, -1e-5, -1e-5);
  domain.hi = Vec3(1e-5, 1e-5, 1e-5);
  const Vec3 omega(1e5, -2e5, 3e5);
  const auto grain = geometry::shapes::icosahedron(2e-6);
  StaticBodies dem({movingBody(grain, Vec3::Zero(), Vec3(0.1, 0, 0), omega),
                    movingBody(grain, Vec3(7e-6, 7e-6, 7e-6), Vec3::Zero(), omega)});  // no particle near
  sph::FluidState<double> s;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-4e-6, 4e-6);
  for (int i = 0; i < 400; ++i) s.x.push_back(Vec3(u(rng), u(rng), u(rng)));
  s.resize(s.x.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.v[i] = Vec3(0.3, -0.1, 0.2) * (u(rng) * 1e6);
    s.rho[i] = 1130.0;
  }
  s.mass = f.mass;
  sph::FluidState<double> t = s;
  coupling::FluidBodyCoupling<CubicSpline, kernels::VirtualParticleWall, double> morris(
      f, domain, {0, 1}, kernels::CouplingTorque::Morris);
  coupling::FluidBodyCoupling<CubicSpline, kernels::VirtualParticleWall, double> symmetric(
      f, domain, {0, 1}, kernels::CouplingTorque::SymmetricStress);
  morris.apply(dem, s, s.v);
  symmetric.apply(dem, t, t.v);
  ASSERT_GT(morris.contactCount(), 50u);
  for (std::size_t p = 0; p < s.size(); ++p) EXPECT_EQ(s.a[p], t.a[p]) << "particle " << p;
  const Vec3 term = kernels::symmetricStressTorque(f.eta, grain.volume(), omega);
  EXPECT_EQ(symmetric.fluidForce(0), morris.fluidForce(0));
  // Tolerance: one addition's round-off relative to the larger of the two torques.
  const double scale = std::max(morris.fluidTorque(0).norm(), term.norm());
  EXPECT_NEAR((symmetric.fluidTorque(0) - morris.fluidTorque(0) - term).norm(), 0.0, 1e-14 * scale);
  EXPECT_EQ(symmetric.fluidTorque(1), Vec3::Zero());  // out of the fluid's reach: no term
  EXPECT_EQ(symmetric.fluidForce(1), Vec3::Zero());
}

}  // namespace
}  // namespace demsph
