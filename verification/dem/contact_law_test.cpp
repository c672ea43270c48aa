// DEM contact variants of kernels/ (normal laws, friction, detectors) against independent values. The
// property suites are typed over the registry lists (kernels/registry.hpp: NormalLaws, FrictionLaws,
// ContactDetectors), so that a variant is checked the day it is registered:
//   * every normal law: no force without overlap at any approach rate; undamped, a repulsive force growing
//     with the overlap and independent of the rate; damping adds while closing and takes while opening; its
//     impact duration against a quadrature of the energy integral t = 2 ∫ dd / sqrt(v² − 2U(d)/m);
//   * every friction law: Coulomb's bound |F_t| ≤ μ Fn, opposite to the slip, proportional to Fn;
//   * every detector: no contact beyond the bounding spheres, a well-formed contact, invariance under a
//     rigid translation;
//   * the laws' closed forms: the generalised Hertz law on an exact spherical cap is (4/3) E* sqrt(R) d^1.5
//     sqrt(1 − d/(3R)) (method.md §2); the paper's laws' factor (1 + c ḋ) and Fn ≥ 0; hertz_liggghts is
//     Hertz plus LIGGGHTS' γn ḋ;
//   * the smoothed Coulomb law's limits and the exact creep speed;
//   * the bounding-sphere detector's lens volume against a quadrature of the cross-section areas;
//   * the single-plane detector against the exact overlap: never smaller (its cap holds the overlap), equal
//   for
//     a face contact, touching wherever the exact overlap is (random grain pairs, a representative sample).
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "geometry/geometry_oracles.hpp"
#include "geometry/overlap.hpp"
#include "geometry/shapes.hpp"
#include "kernels/registry.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace k = demsph::kernels;
namespace mp = boost::mp11;
using g::Vec3;

constexpr double kPi = std::numbers::pi;

k::Material steel() {
  return k::Material{2.1e11, 0.29, 0.0, 0.0};
}

TEST(ContactMaterial, ContactModulusCombinesBothBodies) {
  const k::Material a{2e11, 0.3, 0, 0}, b{7e10, 0.25, 0, 0};
  // 1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2 by hand: 4.55e-12 + 1.3392857e-11 = 1.7942857e-11.
  EXPECT_NEAR(k::contactModulus(a, b), 1.0 / 1.7942857142857143e-11, 1e-9 * 5.6e10);
  // Equal bodies: E/(2(1 − ν²)).
  EXPECT_NEAR(k::contactModulus(a, a), 2e11 / (2.0 * 0.91), 1e-4);
}

TEST(GeneralizedHertz, SphericalCapGivesHertzWithTheCapCorrection) {
  // A cap of an exact sphere: Vo = π d² (R − d/3); Eq. 2 gives (4/3) E* sqrt(R) d^1.5 sqrt(1 − d/(3R))
  // (method.md §2). Round-off only: 1e-13 relative.
  const k::GeneralizedHertz::Params p{1e9, 0.0};
  const double R = 2e-6;
  for (double d : {1e-9, 1e-8, 1e-7, 4e-7}) {
    k::ContactGeometry cg{true, closed_form::capVolume(R, d), Vec3::Zero(), Vec3::UnitZ(), d};
    const double expected =
        4.0 / 3.0 * 1e9 * std::sqrt(R) * std::pow(d, 1.5) * std::sqrt(1.0 - d / (3.0 * R));
    EXPECT_NEAR(k::GeneralizedHertz::force(p, cg, 0.0), expected, 1e-13 * expected) << "d = " << d;
  }
  EXPECT_NEAR(k::GeneralizedHertz::k, 0.752253, 5e-7);  // 4/(3 sqrt π), method.md §2
}

/// Suite names from the registry's JSON names (NormalLawProperties/hertz_liggghts, …).
struct RegistryNames {
  template <class T>
  static std::string GetName(int) {
    return std::string(k::nameOf<T>());
  }
};

/// A spherical cap of depth d [m] on a sphere of radius R [m] pressed into a plane: Vo = π d² (R − d/3).
k::ContactGeometry sphereCap(double R, double d) {
  return k::ContactGeometry{true, closed_form::capVolume(R, d), Vec3::Zero(), Vec3::UnitZ(), d};
}

// ---- every normal law of the registry (kernels::NormalLaws) -----------------------------------------------

template <class Law>
class NormalLawProperties : public ::testing::Test {};
using Laws = mp::mp_rename<k::NormalLaws, ::testing::Types>;
TYPED_TEST_SUITE(NormalLawProperties, Laws, RegistryNames);

TYPED_TEST(NormalLawProperties, ZeroOverlapGivesZeroForceAtAnyApproachRate) {
  // No overlap, no force: with damping on (c = 0.5 s/m, e = 0.5) and the bodies closing, at rest or opening.
  // Exact: every law's force carries a factor of the overlap (volume or depth).
  using Law = TypeParam;
  k::Material m = steel();
  m.damping = 0.5;
  m.restitution = 0.5;
  const typename Law::Params p = Law::mix(m, m, k::PairScale{1e-6, 1e-6, 1e-14, 2e-14});
  const k::ContactGeometry none{true, 0.0, Vec3::Zero(), Vec3::UnitZ(), 0.0};
  for (double rate : {-3.0, 0.0, 3.0}) EXPECT_EQ(Law::force(p, none, rate), 0.0) << "approach rate " << rate;
}

TYPED_TEST(NormalLawProperties, UndampedForceIsRepulsiveGrowsWithOverlapAndIgnoresTheRate) {
  // Without damping (c = 0, e = 1) the force is elastic: positive for any overlap, strictly increasing with
  // the depth of a spherical cap, and a function of the overlap alone (the same, bit for bit, whatever the
  // approach rate: no energy is lost over a loading-unloading cycle).
  using Law = TypeParam;
  const double R = 1e-4;
  const typename Law::Params p = Law::mix(steel(), steel(), k::PairScale{2 * R, 2 * R, 1e-8, 1e-8});
  double previous = 0.0;
  for (double d : {1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5}) {
    const k::ContactGeometry cap = sphereCap(R, d);
    const double F = Law::force(p, cap, 0.0);
    EXPECT_GT(F, previous) << "d = " << d;
    for (double rate : {-2.0, 2.0})
      EXPECT_EQ(Law::force(p, cap, rate), F) << "d = " << d << ", rate " << rate;
    previous = F;
  }
}

TYPED_TEST(NormalLawProperties, DampingAddsToTheForceWhileClosingAndTakesFromItWhileOpening) {
  // With damping the force at a given overlap increases with the approach rate: above the elastic force while
  // the bodies close, below it while they open (the work over a cycle is lost, never gained).
  using Law = TypeParam;
  const double R = 1e-4;
  k::Material m = steel();
  m.damping = 0.5;      // s/m
  m.restitution = 0.5;  // -
  const typename Law::Params damped = Law::mix(m, m, k::PairScale{2 * R, 2 * R, 1e-8, 1e-8});
  const typename Law::Params elasticOnly = Law::mix(steel(), steel(), k::PairScale{2 * R, 2 * R, 1e-8, 1e-8});
  const k::ContactGeometry cap = sphereCap(R, 1e-6);
  const double elastic = Law::force(elasticOnly, cap, 0.0);
  EXPECT_EQ(Law::force(damped, cap, 0.0), elastic);  // at rest damping does nothing (exact)
  EXPECT_GT(Law::force(damped, cap, 0.1), elastic);
  EXPECT_LT(Law::force(damped, cap, -0.1), elastic);
  EXPECT_GT(Law::force(damped, cap, 0.2), Law::force(damped, cap, 0.1));
}

// The paper's two laws clip at Fn ≥ 0 and damp by the factor (1 + c ḋ) (Eq. 2; hertz_liggghts, like
// LIGGGHTS, adds γn ḋ and turns tensile instead): a property of these two laws, not of the axis.
template <class Law>
class PapersDampedLaw : public ::testing::Test {};
using PapersLaws = ::testing::Types<k::GeneralizedHertz, k::LinearVolume>;
TYPED_TEST_SUITE(PapersDampedLaw, PapersLaws, RegistryNames);

TYPED_TEST(PapersDampedLaw, DampingIsTheFactorOnePlusCTimesTheRateAndNeverPulls) {
  using Law = TypeParam;
  k::Material m = steel();
  m.damping = 0.5;  // s/m
  const typename Law::Params p = Law::mix(m, m, k::PairScale{1e-6, 1e-6});
  const k::ContactGeometry some{true, 1e-21, Vec3::Zero(), Vec3::UnitZ(), 1e-8};
  const double elastic = Law::force(p, some, 0.0);
  EXPECT_GT(elastic, 0.0);
  // Closing at ḋ adds the factor (1 + c ḋ) exactly (round-off); opening fast enough clips at zero (Fn ≥ 0).
  EXPECT_NEAR(Law::force(p, some, 1.0), elastic * 1.5, 1e-14 * elastic);
  EXPECT_NEAR(Law::force(p, some, -1.0), elastic * 0.5, 1e-14 * elastic);
  EXPECT_EQ(Law::force(p, some, -10.0), 0.0);
}

TEST(HertzLiggghts, SphereOnAPlaneIsHertzAndTheDampingIsLiggghtsGammaN) {
  // On a sphere (depth d, R* the reduced radius) the elastic term is Hertz, (4/3) E* sqrt(R*) d^1.5
  // (Johnson 1985, §4.2), and the damping term γn ḋ with γn = −2 sqrt(5/6) β sqrt(2 E* sqrt(R* d) m*),
  // β = ln e / sqrt(ln² e + π²) (LIGGGHTS' normal_model_hertz.h). Round-off: 1e-13 relative.
  const double R = 1e-4, d = 1e-6, mA = 3e-8, mB = 1e-8;
  k::Material m = steel();
  m.restitution = 0.6;
  const k::PairScale s{R, 3 * R, mA, mB};
  const k::HertzLiggghts::Params p = k::HertzLiggghts::mix(m, m, s);
  const double Estar = k::contactModulus(m, m), Rstar = R * 3 * R / (4 * R), mstar = mA * mB / (mA + mB);
  const k::ContactGeometry g{true, 0.0, Vec3::Zero(), Vec3::UnitZ(), d};
  const double hertz = 4.0 / 3.0 * Estar * std::sqrt(Rstar) * std::pow(d, 1.5);
  EXPECT_NEAR(k::HertzLiggghts::force(p, g, 0.0), hertz, 1e-13 * hertz);
  const double beta = std::log(0.6) / std::sqrt(std::log(0.6) * std::log(0.6) + kPi * kPi);
  const double gamma =
      -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * Estar * std::sqrt(Rstar * d) * mstar);
  // The difference of two forces 12 x larger than it: round-off 1e-15, sqrt(5/6) written to 20 digits.
  EXPECT_NEAR(k::HertzLiggghts::force(p, g, 0.3) - hertz, gamma * 0.3, 1e-12 * gamma * 0.3);
}

/// t = 2 ∫₀^dmax dd / sqrt(v² − 2 U(d)/m) for a sphere of radius R (Vo = π d² R, the law's small-d limit).
template <class Law>
double impactDurationByQuadrature(const typename Law::Params& p, double m, double R, double v) {
  auto force = [&](double d) {
    const k::ContactGeometry cg{true, kPi * d * d * R, Vec3::Zero(), Vec3::UnitZ(), d};
    return Law::force(p, cg, 0.0);
  };
  auto energy = [&](double d) {
    return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(force, 0.0, d, 0, 1e-14);
  };
  // d_max: U(d_max) = ½ m v², by bisection.
  double lo = 0.0, hi = R;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (energy(mid) < 0.5 * m * v * v ? lo : hi) = mid;
  }
  const double dmax = 0.5 * (lo + hi);
  // Substitute d = dmax (1 − s²) to take the 1/sqrt singularity at dmax out: dd = −2 dmax s ds.
  auto integrand = [&](double s) {
    const double d = dmax * (1.0 - s * s);
    const double rest = v * v - 2.0 * energy(d) / m;
    return rest > 0.0 ? 2.0 * dmax * s / std::sqrt(rest) : 0.0;
  };
  return 2.0 * boost::math::quadrature::gauss_kronrod<double, 61>::integrate(integrand, 0.0, 1.0, 8, 1e-10);
}

TYPED_TEST(NormalLawProperties, ContactTimeMatchesTheEnergyIntegral) {
  // The law's closed-form impact duration (used for the DEM time step) against a quadrature of the energy
  // integral with the law's own force on a sphere-sized cap Vo = π R d². The quadrature is good to ~1e-6; the
  // closed forms carry 5-digit constants (2.8683, 1.4021821): 2e-4 relative.
  using Law = TypeParam;
  const k::Material m = steel();
  const double R = 1e-4, mass = 7800.0 * 4.0 / 3.0 * kPi * R * R * R;
  const typename Law::Params p = Law::mix(m, m, k::PairScale{2 * R, 2 * R});  // R* = R
  for (double v : {0.1, 1.0, 10.0}) {
    const double expected = impactDurationByQuadrature<Law>(p, mass, R, v);
    EXPECT_NEAR(Law::contactTime(p, mass, R, v), expected, 2e-4 * expected) << "v = " << v;
  }
}

TEST(SmoothedCoulomb, ReachesCoulombAndIsLinearBelowTheRegularisation) {
  const k::SmoothedCoulomb::Params p{0.4, 1e-3};
  const double Fn = 2.0;
  // |F| = μ Fn s / sqrt(1 + s²), s = |v_t|/v_r, opposite to v_t: closed form to round-off.
  for (double s : {1e-3, 0.5, 1.0, 7.0, 1e3}) {
    const Vec3 vt = s * 1e-3 * Vec3(0.6, -0.8, 0.0);
    const Vec3 F = k::SmoothedCoulomb::force(p, Fn, vt);
    EXPECT_NEAR(F.norm(), 0.4 * Fn * s / std::sqrt(1 + s * s), 1e-14);
    EXPECT_NEAR(F.normalized().dot(vt.normalized()), -1.0, 1e-14);
  }
  EXPECT_EQ(k::SmoothedCoulomb::force(p, Fn, Vec3::Zero()), Vec3::Zero());
  EXPECT_EQ(k::NoFriction::force({}, Fn, Vec3(1, 0, 0)), Vec3::Zero());
}

TEST(SmoothedCoulomb, CreepSpeedOnAnInclineBalancesGravity) {
  // Below the friction angle the law holds a block only while it creeps: μ g cos θ s/sqrt(1+s²) = g sin θ
  // at v = v_r tan θ / sqrt(μ² − tan² θ) (the formula of kernels/contact/smoothed_coulomb.hpp). Round-off.
  const double mu = 0.5, vr = 1e-3, gmag = 9.81, mass = 2.0;
  for (double theta : {0.1, 0.3, 0.45}) {
    const double t = std::tan(theta);
    const double creep = vr * t / std::sqrt(mu * mu - t * t);
    const Vec3 F = k::SmoothedCoulomb::force({mu, vr}, mass * gmag * std::cos(theta), Vec3(creep, 0, 0));
    EXPECT_NEAR(-F.x(), mass * gmag * std::sin(theta), 1e-12 * mass * gmag) << "theta = " << theta;
  }
}

// ---- every friction law of the registry (kernels::FrictionLaws) -------------------------------------------

template <class Friction>
class FrictionLawProperties : public ::testing::Test {};
using Frictions = mp::mp_rename<k::FrictionLaws, ::testing::Types>;
TYPED_TEST_SUITE(FrictionLawProperties, Frictions, RegistryNames);

TYPED_TEST(FrictionLawProperties, BoundedByCoulombOpposesTheSlipAndScalesWithTheNormalForce) {
  // Whatever the law, with the pair's μ (the materials' mean, 0.4): 0 ≤ |F_t| ≤ μ Fn (Coulomb's bound; 1e-14
  // relative for round-off), F_t anti-parallel to the slip velocity or zero (dissipative: F_t · v_t ≤ 0, no
  // component across it beyond round-off), zero without slip, and proportional to Fn (round-off).
  using Friction = TypeParam;
  k::Material a = steel(), b = steel();
  a.friction = 0.3;
  b.friction = 0.5;
  const double mu = 0.4;
  const typename Friction::Params p = Friction::mix(a, b, 1e-3);
  Rng rng(77);
  for (double Fn : {1e-6, 1.0, 3e4}) {
    EXPECT_EQ(Friction::force(p, Fn, Vec3::Zero()).norm(), 0.0);
    for (double speed : {1e-7, 1e-4, 1e-3, 1e-2, 10.0}) {
      const Vec3 vt = speed * rng.unitVector();
      const Vec3 F = Friction::force(p, Fn, vt);
      EXPECT_LE(F.norm(), mu * Fn * (1.0 + 1e-14)) << "Fn " << Fn << ", |v_t| " << speed;
      EXPECT_LE(F.dot(vt), 0.0);
      EXPECT_NEAR(F.cross(vt).norm(), 0.0, 1e-14 * F.norm() * speed);
      EXPECT_NEAR((Friction::force(p, 2.0 * Fn, vt) - 2.0 * F).norm(), 0.0, 1e-14 * F.norm());
    }
  }
}

// ---- detectors
// ---------------------------------------------------------------------------------------------

// ---- every detector of the registry (kernels::ContactDetectors) ------------------------------------------

template <class Detector>
class ContactDetectorProperties : public ::testing::Test {};
using DetectorTypes = mp::mp_rename<k::ContactDetectors, ::testing::Types>;
TYPED_TEST_SUITE(ContactDetectorProperties, DetectorTypes, RegistryNames);

TYPED_TEST(ContactDetectorProperties, ApartIsNoContactAndAContactIsWellFormedAndMovesWithTheBodies) {
  // Random grain pairs (radius 1, 18 planes): beyond the sum of the bounding radii no contact; a contact has
  // a positive volume and depth and a unit normal (1e-12), and a rigid translation of both bodies by t
  // changes nothing but the point, which moves by t (the detectors see only relative geometry). Tolerance:
  // round-off of clips on coordinates of order 1 that moved by ~1 (1e-10 of the grain's size and volume).
  using Detector = TypeParam;
  Rng rng(9090);
  const Vec3 t(0.3, -0.7, 1.1);
  int touching = 0;
  const int pairs = 60;
  for (int i = 0; i < pairs; ++i) {
    const g::ConvexPolyhedron a =
        g::shapes::randomGrain({18, std::uint64_t(rng.uniformInt(0, 1 << 30)), 1.0, 0.7});
    const g::ConvexPolyhedron b0 =
        g::shapes::randomGrain({18, std::uint64_t(rng.uniformInt(0, 1 << 30)), 1.0, 0.7});
    const Vec3 dir = rng.unitVector();
    const g::Quat q = rng.rotation();
    const double reach = a.boundingRadius() + b0.boundingRadius();
    // b's centroid just beyond the reach from a's (the bounding radii are about the centroids).
    const Vec3 farPosition = a.centroid() + (reach * (1 + 1e-9)) * dir - q * b0.centroid();
    const g::ConvexPolyhedron far = b0.transformed(g::Pose{farPosition, q});
    EXPECT_FALSE(Detector::detect(a, far).touching) << "pair " << i;
    const g::ConvexPolyhedron b = b0.transformed(g::Pose{rng.uniform(1.4, 2.4) * dir, q});
    const k::ContactGeometry cg = Detector::detect(a, b);
    if (!cg.touching) continue;
    ++touching;
    EXPECT_GT(cg.volume, 0.0) << "pair " << i;
    EXPECT_GT(cg.depth, 0.0) << "pair " << i;
    EXPECT_NEAR(cg.normal.norm(), 1.0, 1e-12) << "pair " << i;
    const g::Pose shift{t, g::Quat::Identity()};
    const k::ContactGeometry moved = Detector::detect(a.transformed(shift), b.transformed(shift));
    ASSERT_TRUE(moved.touching) << "pair " << i;
    EXPECT_NEAR(moved.volume, cg.volume, 1e-10) << "pair " << i;
    EXPECT_NEAR(moved.depth, cg.depth, 1e-10) << "pair " << i;
    EXPECT_NEAR((moved.normal - cg.normal).norm(), 0.0, 1e-10) << "pair " << i;
    EXPECT_NEAR((moved.point - cg.point - t).norm(), 0.0, 1e-10) << "pair " << i;
  }
  // The sample exercises the contact branch: at least 20 % of the placements touch (the bounding spheres,
  // which reach farther than the grains, see all 60; every pair's `far` placement exercises the other
  // outcome).
  EXPECT_GE(touching, 0.2 * pairs);
}

TEST(BoundingSphereDetector, LensVolumeMatchesCrossSectionQuadrature) {
  // Two dummy spheres at distance D: the lens volume as ∫ π min(ρ_A², ρ_B²) dz along the centre line
  // (Gauss–Kronrod with the kink at the radical plane as a break point): 1e-10 relative.
  const g::ConvexPolyhedron a = g::shapes::icosahedron(1.0), b = g::shapes::cube(1.2);
  const double ra = a.boundingRadius(), rb = b.boundingRadius();
  for (double D : {0.2, 0.9, 1.3, 1.5, 1.8}) {
    const Vec3 dir = Vec3(1, 2, 2).normalized();
    const g::ConvexPolyhedron bb = b.transformed(g::Pose{D * dir, g::Quat::Identity()});
    const k::ContactGeometry cg = k::BoundingSphere::detect(a, bb);
    ASSERT_TRUE(cg.touching);
    auto area = [&](double z) {
      const double qa = ra * ra - z * z, qb = rb * rb - (z - D) * (z - D);
      return kPi * std::max(0.0, std::min(qa, qb));
    };
    const double zr = (D * D + ra * ra - rb * rb) / (2 * D);  // radical plane
    const double lo = std::max(-ra, D - rb), hi = std::min(ra, D + rb);
    using GK = boost::math::quadrature::gauss_kronrod<double, 61>;
    double v = 0.0;
    if (zr > lo && zr < hi)
      v = GK::integrate(area, lo, zr, 10, 1e-13) + GK::integrate(area, zr, hi, 10, 1e-13);
    else
      v = GK::integrate(area, lo, hi, 10, 1e-13);
    EXPECT_NEAR(cg.volume, v, 1e-10 * v) << "D = " << D;
    EXPECT_NEAR(cg.depth, ra + rb - D, 1e-14);
    EXPECT_NEAR(cg.normal.dot(dir), 1.0, 1e-14);
  }
  const g::ConvexPolyhedron far = b.transformed(g::Pose{Vec3(ra + rb + 1e-9, 0, 0), g::Quat::Identity()});
  EXPECT_FALSE(k::BoundingSphere::detect(a, far).touching);
}

TEST(SinglePlaneDetector, FaceContactIsExact) {
  // A geodesic sphere (320 faces) pressed into a large box face: the overlap is bounded by one face of the
  // box, so the single clip is the exact overlap (volume, centroid, normal, depth) to round-off (1e-12).
  const g::ConvexPolyhedron ball = g::shapes::geodesicSphere(1.0, 2);
  const g::ConvexPolyhedron floor =
      g::shapes::box(Vec3(20, 20, 2)).transformed(g::Pose{Vec3(0, 0, -1), g::Quat::Identity()});
  for (double d : {0.01, 0.05, 0.2}) {
    const g::ConvexPolyhedron b = ball.transformed(g::Pose{Vec3(0.1, -0.2, 1.0 - d), g::Quat::Identity()});
    const g::OverlapResult exact = g::overlap(b, floor);
    const k::ContactGeometry cg = k::SinglePlane::detect(b, floor);
    ASSERT_TRUE(cg.touching && exact.overlapping);
    EXPECT_NEAR(cg.volume, exact.volume, 1e-12 * exact.volume);
    EXPECT_NEAR((cg.point - exact.centroid).norm(), 0.0, 1e-12);
    EXPECT_NEAR(cg.normal.dot(exact.normal), 1.0, 1e-12);
    EXPECT_NEAR(cg.depth, exact.depth, 1e-12);
  }
}

TEST(SinglePlaneDetector, NeverUnderestimatesTheExactOverlapOfRandomGrains) {
  // Its cap (one body ∩ one half-space of the other) contains the exact overlap: V_single ≥ V_exact for every
  // pair (to the clip tolerance, 1e-9 relative), and every exactly overlapping pair is seen. The sample must
  // be representative: 30–70 % of the pairs overlap.
  Rng rng(20261216);
  int overlapping = 0, pairs = 300, falsePositives = 0;
  std::vector<double> ratios;
  for (int i = 0; i < pairs; ++i) {
    const g::ConvexPolyhedron a =
        g::shapes::randomGrain({18, std::uint64_t(rng.uniformInt(0, 1 << 30)), 1.0, 0.7});
    const g::ConvexPolyhedron b0 =
        g::shapes::randomGrain({18, std::uint64_t(rng.uniformInt(0, 1 << 30)), 1.0, 0.7});
    const g::ConvexPolyhedron b =
        b0.transformed(g::Pose{rng.uniform(1.4, 2.4) * rng.unitVector(), rng.rotation()});
    const g::OverlapResult exact = g::overlap(a, b);
    const k::ContactGeometry cg = k::SinglePlane::detect(a, b);
    if (exact.overlapping) {
      ++overlapping;
      ASSERT_TRUE(cg.touching) << "pair " << i;
      EXPECT_GE(cg.volume, exact.volume * (1.0 - 1e-9)) << "pair " << i;
      ratios.push_back(cg.volume / exact.volume);
    } else if (cg.touching) {
      ++falsePositives;
    }
  }
  EXPECT_GE(overlapping, 0.3 * pairs);
  EXPECT_LE(overlapping, 0.7 * pairs);
  std::sort(ratios.begin(), ratios.end());
  const auto within = std::count_if(ratios.begin(), ratios.end(), [](double r) { return r < 1.1; });
  std::cout << "single_plane: " << overlapping << " overlapping pairs, V_single/V_exact median "
            << ratios[ratios.size() / 2] << ", 90th percentile " << ratios[ratios.size() * 9 / 10] << ", "
            << within << " within 10 %; " << falsePositives << " touching without exact overlap\n";
  // The single plane's accuracy on this fixed sample (seeded, so deterministic): measured 2026-12-22 on 174
  // overlapping pairs, median 1.78057, 90th percentile 5.11445, 25 within 10 %, 5 false positives. The bands
  // (±5 % of the median and of the 90th percentile) catch a change of the clip rule or of the plane choice,
  // either way; the detector's known cost is that it overestimates a grain's overlap ~1.8-fold.
  EXPECT_NEAR(ratios[ratios.size() / 2], 1.781, 0.09);
  EXPECT_NEAR(ratios[ratios.size() * 9 / 10], 5.11, 0.26);
  EXPECT_LE(falsePositives, 8);
  EXPECT_GE(within, 15);
  EXPECT_LE(within, 35);
}

}  // namespace
}  // namespace demsph::verification
