// The dummy-particle wall coupling (kernels/coupling/dummy_particles.hpp, reference/coupling/
// dummy_particle_coupling.hpp; Adami, Hu & Adams 2012) against independent values: a brute-force loop over
// every fluid particle and every dummy particle written here from the equations (positions from
// geometry::shellParticles and the body's pose, minimum image), Newton's third law for the force and the
// pair torques, the exact extrapolation of a hydrostatic pressure field, and a fluid moving rigidly with the
// wall, which feels no viscous or continuity term.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "coupling/dummy_particle_coupling.hpp"
#include "coupling/static_bodies.hpp"
#include "geometry/shapes.hpp"
#include "geometry/shell_particles.hpp"
#include "kernels/registry.hpp"

namespace demsph {
namespace {

using geometry::Vec3;
using kernels::CubicSpline;
using kernels::TaitEos;
using kernels::WallFluid;
using verification::StaticBodies;
using Coupling = coupling::DummyParticleCoupling<CubicSpline, TaitEos, double>;

constexpr double kL = 1e-6;  // lattice spacing [m]
const WallFluid kFluid{kL, 1.5 * kL, 1e7, 1.0, 0.09, 1130.0 * kL* kL* kL};
const TaitEos::Params kEos{1130.0, 1e7, 1.0};

/// A body of `shape` (centred) at `x` turned by `q`, with velocity v and angular velocity ω.
dem::DemBody body(const geometry::ConvexPolyhedron& shape, const Vec3& x, const geometry::Quat& q,
                  dem::Motion motion, const Vec3& v = Vec3::Zero(), const Vec3& omega = Vec3::Zero()) {
  dem::DemBody b;
  b.name = "body";
  b.body = dem::makeRigidBody(shape, 3210.0, geometry::Pose{x, q}, &b.local);
  b.body.motion = motion;
  b.body.v = v;
  b.body.setOmega(omega);
  return b;
}

/// A fluid on the lattice of a periodic 10 × 12 × 10 µm box outside the bodies (sites whose centre lies
/// outside every body), each site moved by up to 0.2 l, with random densities and velocities.
struct Scene {
  sph::Domain domain;
  sph::FluidState<double> state;
  std::vector<Vec3> vel;
};
Scene fluidAround(const std::vector<dem::DemBody>& bodies, std::uint64_t seed, bool randomFields = true) {
  Scene s;
  s.domain.lo = Vec3::Zero();
  s.domain.hi = Vec3(10e-6, 12e-6, 10e-6);
  s.domain.periodic = {true, false, true};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<geometry::ConvexPolyhedron> world;
  for (const dem::DemBody& b : bodies) world.push_back(b.local.transformed(b.body.pose()));
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 10; ++i) {
        Vec3 x((i + 0.5) * kL, (j + 0.5) * kL, (k + 0.5) * kL);
        bool inside = false;
        for (const auto& w : world) {
          const Vec3 d = s.domain.minimumImage<double>(Vec3(x - w.centroid()));
          bool in = true;
          for (const geometry::Face& f : w.faces()) in = in && f.plane.signedDistance(w.centroid() + d) < 0.0;
          inside = inside || in;
        }
        if (inside) continue;
        if (randomFields) x += 0.2 * kL * Vec3(u(rng), u(rng), u(rng));
        s.state.x.push_back(x);
      }
  s.state.resize(s.state.x.size());
  s.state.mass = kFluid.mass;
  for (std::size_t i = 0; i < s.state.size(); ++i) {
    s.state.rho[i] = randomFields ? 1130.0 * (1.0 + 0.01 * u(rng)) : 1130.0;
    s.state.p[i] = TaitEos::pressure(kEos, s.state.rho[i]);
    s.state.a[i] = Vec3::Zero();
    s.state.drho[i] = 0.0;
    s.vel.push_back(randomFields ? Vec3(u(rng), u(rng), u(rng)) : Vec3::Zero());
  }
  return s;
}

struct Oracle {
  std::vector<Vec3> a;
  std::vector<double> drho;
  std::vector<Vec3> force, torque;
};

/// The coupling's equations, pair by pair, over all fluid × dummy pairs (no grid), written from the header
/// comment of kernels/coupling/dummy_particles.hpp.
Oracle bruteForce(const std::vector<dem::DemBody>& bodies, const Scene& s, const Vec3& g) {
  const double h = kFluid.h, cut = 2.0 * h, m = kFluid.mass;
  Oracle o;
  o.a.assign(s.state.size(), Vec3::Zero());
  o.drho.assign(s.state.size(), 0.0);
  for (const dem::DemBody& b : bodies) {
    const std::vector<geometry::ShellParticle> shell = geometry::shellParticles(b.local, kL, cut + 0.5 * kL);
    Vec3 F = Vec3::Zero(), T = Vec3::Zero();
    const Vec3 omega = b.body.omega();
    for (const geometry::ShellParticle& w : shell) {
      const Vec3 r = b.body.q * w.position;
      const Vec3 xw = b.body.x + r;
      const Vec3 vWall = b.body.v + omega.cross(r);
      const Vec3 aWall = omega.cross(omega.cross(r));  // not free: no linear or angular acceleration
      double sw = 0.0, spw = 0.0;
      Vec3 srel = Vec3::Zero(), srho = Vec3::Zero();
      for (std::size_t f = 0; f < s.state.size(); ++f) {
        const Vec3 d = s.domain.minimumImage<double>(Vec3(s.state.x[f] - xw));
        const double rr = d.norm();
        if (!(rr < cut) || rr == 0.0) continue;
        const double W = kernels::kernelW<CubicSpline>(rr, h);
        sw += W;
        spw += s.state.p[f] * W;
        srho += s.state.rho[f] * W * (-d);
        srel +=
            W * (s.vel[f] - (b.body.v + omega.cross(Vec3(r + d))));  // relative to the body's rigid motion
      }
      if (sw == 0.0) continue;
      const double pw = (spw + (g - aWall).dot(srho)) / sw;
      const double rhow = kEos.rho0 * (1.0 + pw / kEos.B);  // Tait, χ = 1
      const Vec3 vt = vWall - srel / sw;
      const double mw = rhow * w.volume;
      Vec3 fw = Vec3::Zero();
      for (std::size_t f = 0; f < s.state.size(); ++f) {
        const Vec3 d = s.domain.minimumImage<double>(Vec3(s.state.x[f] - xw));
        const double rr = d.norm();
        if (!(rr < cut) || rr == 0.0) continue;
        const double dWdr = kernels::kernelDWdr<CubicSpline>(rr, h);
        const Vec3 gradW = dWdr / rr * d;
        const double rhoA = s.state.rho[f], pa = s.state.p[f];
        const Vec3 acc =
            -mw * (pa / (rhoA * rhoA) + pw / (rhow * rhow)) * gradW +
            mw * 2.0 * kFluid.eta * rr * dWdr / (rhoA * rhow * (rr * rr + 0.01 * h * h)) * (s.vel[f] - vt);
        o.a[f] += acc;
        o.drho[f] += mw * (s.vel[f] - vWall).dot(gradW);
        fw -= m * acc;
      }
      F += fw;
      T += r.cross(fw);
    }
    o.force.push_back(F);
    o.torque.push_back(T);
  }
  return o;
}

std::vector<dem::DemBody> twoBodies() {
  const geometry::Quat q(Eigen::AngleAxisd(0.4, Vec3(1, 2, -0.5).normalized()));
  // A grain across the periodic boundary in x, turned and spinning; a fixed box plate below.
  return {body(geometry::shapes::icosahedron(2e-6), Vec3(0.3e-6, 7e-6, 5.2e-6), q, dem::Motion::Prescribed,
               Vec3(1.0, -0.5, 0.2), Vec3(1e5, -2e5, 3e5)),
          body(geometry::shapes::box(Vec3(10e-6, 4e-6, 10e-6)), Vec3(5e-6, -2e-6, 5e-6),
               geometry::Quat::Identity(), dem::Motion::Fixed)};
}

// The loop (cell grid, CSR pairs) and the brute force give the same accelerations, density rates, forces and
// torques: the sums run in different orders, so they agree to round-off (1e-12 of each quantity's scale).
TEST(DummyParticleCoupling, EqualsTheBruteForceSumOverEveryPair) {
  const std::vector<dem::DemBody> bodies = twoBodies();
  Scene s = fluidAround(bodies, 11);
  StaticBodies dem(bodies);
  const Vec3 g(0.0, -1e6, 0.0);
  Coupling c(kFluid, s.domain, {0, 1}, kernels::CouplingTorque::Morris, kEos, g, dem);
  c.apply(dem, s.state, s.vel);
  const Oracle o = bruteForce(bodies, s, g);
  double aScale = 0.0, rScale = 0.0;
  std::size_t touched = 0;
  for (std::size_t f = 0; f < s.state.size(); ++f) {
    aScale = std::max(aScale, o.a[f].norm());
    rScale = std::max(rScale, std::abs(o.drho[f]));
    touched += o.a[f].norm() > 0.0;
  }
  ASSERT_GT(touched, 300u);  // the sample is representative: a few hundred particles near the two bodies
  for (std::size_t f = 0; f < s.state.size(); ++f) {
    ASSERT_NEAR((s.state.a[f] - o.a[f]).norm(), 0.0, 1e-12 * aScale) << f;
    ASSERT_NEAR(s.state.drho[f] - o.drho[f], 0.0, 1e-12 * rScale) << f;
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    EXPECT_NEAR((c.fluidForce(i) - o.force[i]).norm(), 0.0, 1e-12 * o.force[i].norm()) << i;
    EXPECT_NEAR((c.fluidTorque(i) - o.torque[i]).norm(), 0.0, 1e-12 * o.torque[i].norm()) << i;
  }
  // The jitter moves some particles into the bodies: the loop counts those (each once) as a plane test does.
  std::size_t inside = 0;
  for (std::size_t f = 0; f < s.state.size(); ++f) {
    bool in = false;
    for (const dem::DemBody& b : bodies) {
      const Vec3 local = b.body.q.conjugate() * s.domain.minimumImage<double>(Vec3(s.state.x[f] - b.body.x));
      bool all = true;
      for (const geometry::Face& face : b.local.faces()) all = all && face.plane.signedDistance(local) < 0.0;
      in = in || all;
    }
    inside += in;
  }
  EXPECT_EQ(c.insideCount(), inside);
}

// Newton's third law: the bodies get minus what the fluid gets, Σ m a_f + Σ F_body = 0, and the torques
// balance pair by pair about the centroids: Σ_f (x_f − c) × m a_f + T_body = Σ_pairs (x_f − x_w) × (m
// a_pair), which the oracle gives; here checked as the force balance and the torque oracle of the test above.
// Round-off of sums over a few thousand pairs of forces of order 1e-8 N: 1e-12 relative.
TEST(DummyParticleCoupling, TheBodiesGetMinusWhatTheFluidGets) {
  const std::vector<dem::DemBody> bodies = twoBodies();
  Scene s = fluidAround(bodies, 5);
  StaticBodies dem(bodies);
  Coupling c(kFluid, s.domain, {0, 1}, kernels::CouplingTorque::Morris, kEos, Vec3::Zero(), dem);
  c.apply(dem, s.state, s.vel);
  Vec3 fluid = Vec3::Zero(), body = Vec3::Zero();
  double scale = 0.0;
  for (std::size_t f = 0; f < s.state.size(); ++f) {
    fluid += kFluid.mass * s.state.a[f];
    scale = std::max(scale, kFluid.mass * s.state.a[f].norm());
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) body += c.fluidForce(i);
  EXPECT_NEAR((fluid + body).norm(), 0.0, 1e-12 * scale * double(s.state.size()));
  c.addReactions(dem);
  EXPECT_EQ(dem.load_[0].first, c.fluidForce(0));
  EXPECT_EQ(dem.load_[1].second, c.fluidTorque(1));
}

// Adami's Eq. 27 continues a hydrostatic field exactly: with p_f = p0 + ρ0 g·(x_f − x0) at a uniform density
// ρ0, the Shepard mean of p_f is p0 + ρ0 g·(x̄ − x0) (x̄ the W-weighted mean position) and g·Σ ρ0 (x_w − x_f)
// W / Σ W adds ρ0 g·(x_w − x̄): p_w = p0 + ρ0 g·(x_w − x0), the same field at the dummy particle, whatever the
// neighbours' positions. Checked on every wetted dummy particle of a fixed body (a_w = 0), to round-off
// relative to ρ0 |g| × the box height (1e-10).
TEST(DummyParticleCoupling, AHydrostaticPressureIsContinuedExactlyIntoTheWall) {
  const std::vector<dem::DemBody> bodies{
      body(geometry::shapes::icosahedron(2e-6), Vec3(5e-6, 6e-6, 5e-6),
           geometry::Quat(Eigen::AngleAxisd(1.1, Vec3(0.2, 1, 0.3).normalized())), dem::Motion::Fixed)};
  Scene s = fluidAround(bodies, 3);
  const Vec3 g(0.0, -1e6, 0.0);
  const Vec3 x0(0.0, 12e-6, 0.0);
  for (std::size_t f = 0; f < s.state.size(); ++f) {
    s.state.rho[f] = kEos.rho0;
    s.state.p[f] = 1e4 + kEos.rho0 * g.dot(s.state.x[f] - x0);
  }
  StaticBodies dem(bodies);
  Coupling c(kFluid, s.domain, {0}, kernels::CouplingTorque::Morris, kEos, g, dem);
  c.apply(dem, s.state, s.vel);
  std::size_t wet = 0;
  for (std::size_t w = 0; w < c.dummyCount(); ++w) {
    if (c.dry(w)) continue;
    ++wet;
    const double expected = 1e4 + kEos.rho0 * g.dot(c.dummyPositions()[w] - x0);
    EXPECT_NEAR(c.dummyPressures()[w] - expected, 0.0, 1e-10 * kEos.rho0 * 1e6 * 12e-6) << w;
  }
  EXPECT_GT(wet, 15u);  // the icosahedron's shell at l = 1 µm: about 20 particles, every one wetted
}

// A fluid moving with the wall (a uniform translation of fluid and body together) feels no viscous and no
// continuity term: the no-slip velocity 2 v − Shepard(v) is v, and v_a − v_wall = 0. Only the pressure term
// remains, and with a uniform pressure and density it is the same as at rest. Exact to round-off.
TEST(DummyParticleCoupling, AFluidMovingWithTheWallFeelsNoViscousOrContinuityTerm) {
  const Vec3 v(3.0, -1.0, 0.5);
  const std::vector<dem::DemBody> moving{body(geometry::shapes::cube(4e-6), Vec3(5e-6, 6e-6, 5e-6),
                                              geometry::Quat::Identity(), dem::Motion::Prescribed, v)};
  const std::vector<dem::DemBody> still{body(geometry::shapes::cube(4e-6), Vec3(5e-6, 6e-6, 5e-6),
                                             geometry::Quat::Identity(), dem::Motion::Fixed)};
  Scene a = fluidAround(moving, 1, false), b = fluidAround(still, 1, false);
  for (Vec3& u : a.vel) u = v;
  for (Scene* s : {&a, &b})  // a uniform pressure of 44 kPa, so that the pressure term is not zero
    for (std::size_t f = 0; f < s->state.size(); ++f) {
      s->state.rho[f] = 1135.0;
      s->state.p[f] = TaitEos::pressure(kEos, 1135.0);
    }
  StaticBodies demA(moving), demB(still);
  Coupling ca(kFluid, a.domain, {0}, kernels::CouplingTorque::Morris, kEos, Vec3::Zero(), demA);
  Coupling cb(kFluid, b.domain, {0}, kernels::CouplingTorque::Morris, kEos, Vec3::Zero(), demB);
  ca.apply(demA, a.state, a.vel);
  cb.apply(demB, b.state, b.vel);
  double scale = 0.0;
  for (std::size_t f = 0; f < b.state.size(); ++f) scale = std::max(scale, b.state.a[f].norm());
  ASSERT_GT(scale, 1e6);  // m/s²: the pressure term is there
  for (std::size_t f = 0; f < a.state.size(); ++f) {
    ASSERT_NEAR((a.state.a[f] - b.state.a[f]).norm(), 0.0, 1e-12 * scale) << f;
    ASSERT_NEAR(a.state.drho[f], 0.0, 1e-6) << f;  // kg/m³/s: the terms are m V ∇W ~ 1e12 each
  }
}

// A fluid that moves rigidly with a translating and rotating body, v_f = v + ω × (x_f − c), has no velocity
// relative to it: the no-slip velocity of every wetted dummy particle is the body's own there, v + ω × r_w
// (Adami's Eq. 23 as written would give it ω × (x_w − x̄_f) on top, up to |ω| 2.5 l deep in a small grain).
// Round-off of Shepard sums of velocities of order |ω| 10 µm: 1e-12 of that.
TEST(DummyParticleCoupling, AFluidRotatingWithTheBodyHasTheBodysVelocityAtTheWall) {
  const Vec3 v(1.0, -2.0, 0.5), omega(2e5, -1e5, 3e5);
  const std::vector<dem::DemBody> bodies{body(
      geometry::shapes::icosahedron(2e-6), Vec3(5e-6, 6e-6, 5e-6),
      geometry::Quat(Eigen::AngleAxisd(0.3, Vec3(1, 0, 1).normalized())), dem::Motion::Prescribed, v, omega)};
  Scene s = fluidAround(bodies, 9);
  for (std::size_t f = 0; f < s.state.size(); ++f)
    s.vel[f] = v + omega.cross(s.domain.minimumImage<double>(Vec3(s.state.x[f] - bodies[0].body.x)));
  StaticBodies dem(bodies);
  Coupling c(kFluid, s.domain, {0}, kernels::CouplingTorque::Morris, kEos, Vec3::Zero(), dem);
  c.apply(dem, s.state, s.vel);
  const double scale = omega.norm() * 10e-6;
  std::size_t wet = 0;
  for (std::size_t w = 0; w < c.dummyCount(); ++w) {
    if (c.dry(w)) continue;
    ++wet;
    EXPECT_NEAR((c.dummyNoSlipVelocities()[w] - c.dummyWallVelocities()[w]).norm(), 0.0, 1e-12 * scale) << w;
  }
  EXPECT_GT(wet, 15u);
}

/// The largest difference between the loop's and the oracle's accelerations, relative to the largest of them.
double worstAccelerationError(const Scene& s, const Oracle& o) {
  double scale = 0.0, worst = 0.0;
  for (std::size_t f = 0; f < s.state.size(); ++f) scale = std::max(scale, o.a[f].norm());
  for (std::size_t f = 0; f < s.state.size(); ++f) worst = std::max(worst, (s.state.a[f] - o.a[f]).norm());
  return worst / scale;
}

// The candidate list (the dummy particles within the support plus a skin of 0.3 h) is reused while the
// particles move less than half the skin and listed again when they move more; either way the pairs are the
// brute force's. The grain moves across the periodic face in x. Tolerance as above (round-off, 1e-12).
TEST(DummyParticleCoupling, TheCandidateListFollowsTheParticlesAsTheyMove) {
  std::vector<dem::DemBody> bodies = twoBodies();
  Scene s = fluidAround(bodies, 21);
  const Vec3 g(0.0, -1e6, 0.0);
  StaticBodies first(bodies);
  Coupling c(kFluid, s.domain, {0, 1}, kernels::CouplingTorque::Morris, kEos, g, first);
  c.apply(first, s.state, s.vel);
  EXPECT_EQ(c.listBuilds(), 1u);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double skin = Coupling::kSkinOverH * kFluid.h;
  for (const double move :
       {0.05 * skin, 0.1 * skin, 0.8 * skin}) {  // the last one lists the candidates again
    for (Vec3& x : s.state.x) {
      x += move * Vec3(u(rng), u(rng), u(rng)).normalized();
      s.domain.wrap<double>(x);
    }
    bodies[0].body.x += Vec3(-0.5 * move, 0.0, 0.0);  // toward and across x = 0
    StaticBodies dem(bodies);
    for (std::size_t f = 0; f < s.state.size(); ++f) {
      s.state.a[f] = Vec3::Zero();
      s.state.drho[f] = 0.0;
    }
    c.apply(dem, s.state, s.vel);
    EXPECT_LT(worstAccelerationError(s, bruteForce(bodies, s, g)), 1e-12) << "move " << move;
  }
  EXPECT_EQ(c.listBuilds(), 2u);  // 0.05 + 0.1 of the skin stay within half of it; 0.8 more does not
}

}  // namespace
}  // namespace demsph
