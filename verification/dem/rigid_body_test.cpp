// Rigid-body state and the symplectic rotational integrator of reference/dem/rigid_body.hpp (velocity Verlet
// for translation; the symmetric splitting R1 R2 R3 R2 R1 of Dullweber, Leimkuhler & McLachlan, J. Chem.
// Phys. 107, 5840 (1997) / NO_SQUISH, Miller et al., J. Chem. Phys. 116, 8649 (2002) for rotation), against
// independent values:
//  * mass properties wiring: a box a×b×c of density ρ has m = ρabc and moments m(b²+c²)/12, … (closed form);
//    the principal-frame shape placed by the body's pose is the input shape placed by its pose;
//  * the torque-free asymmetric rotor: the energy error of a symplectic scheme stays bounded (no drift), at
//    the measured bound; L (world) and |L| are conserved to round-off;
//  * the intermediate-axis (Dzhanibekov) flip: the time between sign changes of ω₂ (body frame) is half the
//    period of the Jacobi-elliptic solution of Euler's equations (Landau & Lifshitz, Mechanics, §37);
//  * the observed order of the scheme, 2, against exact solutions: the symmetric top's regular precession
//    (closed form for the orientation) and the asymmetric top's body-frame ω (Jacobi elliptic functions);
//    velocity Verlet is exact for a constant force;
//  * prescribed and fixed motion.
// The suites RigidBodyTorqueFreeSlow, RigidBodyDzhanibekovSlow and RigidBodyOrderSlow (label `slow`,
// verification/slow_mode.hpp): 1e5 steps instead of 1e4, more flips, one more refinement.
#include "dem/rigid_body.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"
#include "slow_mode.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
using dem::Motion;
using dem::RigidBody;
using g::Quat;
using g::Vec3;

constexpr double kDensity = 1000.0;   // [kg/m³]
const Vec3 kBoxEdges(1.0, 2.0, 3.0);  // [m]: I = (2500, 5000, 6500) kg m² × (ρ/1000), all distinct

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", x);
  return buf;
}

/// A generic placement, so that the body frame, the shape frame and the world all differ.
g::Pose genericPose() {
  return g::Pose{Vec3(0.3, -1.2, 2.5),
                 Quat(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized())).normalized()};
}

RigidBody asymmetricBox() {
  return dem::makeRigidBody(g::shapes::box(kBoxEdges), kDensity, genericPose(), nullptr);
}

/// One velocity-Verlet step of a torque- and force-free body (the kicks do nothing but are part of the step).
void freeStep(RigidBody& b, double dt) {
  dem::kick(b, 0.5 * dt);
  dem::drift(b, dt);
  dem::kick(b, 0.5 * dt);
}

Vec3 bodyOmega(const RigidBody& b) {
  return b.q.conjugate() * b.omega();
}

// ---------------------------------------------------------------------------------------------------------
// Euler's equations of the torque-free asymmetric top, I1 < I2 < I3 (Landau & Lifshitz, Mechanics, §37).
// With E the energy and M² = |L|², for M² > 2E I2:
//   ω1 = √((2E I3 − M²)/(I1 (I3 − I1))) cn τ,  ω2 = √((2E I3 − M²)/(I2 (I3 − I2))) sn τ,
//   ω3 = √((M² − 2E I1)/(I3 (I3 − I1))) dn τ,
//   τ = t √((I3 − I2)(M² − 2E I1)/(I1 I2 I3)),  k² = (I2 − I1)(2E I3 − M²)/((I3 − I2)(M² − 2E I1)),
// and for M² < 2E I2 the same with the indices 1 and 3 exchanged. sn and cn have period 4K(k) in τ, so
//   T = 4K(k) √(I1 I2 I3 / ((I3 − I2)(M² − 2E I1)))      (1 ↔ 3 for M² < 2E I2),
// and ω2 ∝ sn τ changes sign twice per period: the flips are T/2 apart.
struct EulerTop {
  double I1, I2, I3;  // [kg m²], ascending
  double twoE, M2;    // 2E [J], M² [(kg m²/s)²]

  bool aboveIntermediate() const { return M2 > twoE * I2; }
  // The roles of axes 1 and 3 (exchanged below the intermediate-axis separatrix).
  double Ia() const { return aboveIntermediate() ? I1 : I3; }
  double Ic() const { return aboveIntermediate() ? I3 : I1; }
  double rate() const {  // dτ/dt [1/s]
    return std::sqrt((Ic() - I2) * (M2 - twoE * Ia()) / (I1 * I2 * I3));
  }
  double modulus() const {
    return std::sqrt((I2 - Ia()) * (twoE * Ic() - M2) / ((Ic() - I2) * (M2 - twoE * Ia())));
  }
  double period() const { return 4.0 * boost::math::ellint_1(modulus()) / rate(); }

  /// Body-frame ω at time t for the state that has ω2 = 0, ωa > 0, ωc > 0 at t = 0 (the amplitudes are the
  /// initial values: 2E Ic − M² = Ia (Ic − Ia) ωa(0)², M² − 2E Ia = Ic (Ic − Ia) ωc(0)²; ω2 grows, since
  /// I2 dω2/dt = (I3 − I1) ω3 ω1 > 0).
  Vec3 omega(double t) const {
    const double k = modulus(), tau = rate() * t;
    const double sn = boost::math::jacobi_sn(k, tau), cn = boost::math::jacobi_cn(k, tau),
                 dn = boost::math::jacobi_dn(k, tau);
    const double wa = std::sqrt((twoE * Ic() - M2) / (Ia() * (Ic() - Ia()))) * cn;
    const double w2 = std::sqrt((twoE * Ic() - M2) / (I2 * (Ic() - I2))) * sn;
    const double wc = std::sqrt((M2 - twoE * Ia()) / (Ic() * (Ic() - Ia()))) * dn;
    return aboveIntermediate() ? Vec3(wa, w2, wc) : Vec3(wc, w2, wa);
  }
};

EulerTop eulerTop(const RigidBody& b) {
  const Vec3 Lb = b.q.conjugate() * b.L;
  const Vec3 wb = bodyOmega(b);
  return EulerTop{b.inertia[0], b.inertia[1], b.inertia[2], Lb.dot(wb), Lb.squaredNorm()};
}

// ---------------------------------------------------------------------------------------------------------
// Mass properties wiring

// Closed form against the tetrahedral decomposition: both exact, 1e-12 covers the O(100) rounded operations
// of the decomposition on O(1) numbers.
TEST(RigidBodyMassProperties, BoxMassAndPrincipalMomentsMatchClosedForm) {
  const double a = kBoxEdges.x(), b = kBoxEdges.y(), c = kBoxEdges.z();
  const g::Pose pose = genericPose();
  const RigidBody body = asymmetricBox();
  const double m = kDensity * a * b * c;
  EXPECT_NEAR(body.mass, m, 1e-12 * m);
  // Ascending: the z axis (edge c = 3) has the smallest moment, then y, then x.
  const Vec3 expected(m * (a * a + b * b) / 12.0, m * (a * a + c * c) / 12.0, m * (b * b + c * c) / 12.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(body.inertia[i], expected[i], 1e-12 * expected[i]) << i;
  // Centroid: the box is centred on its frame origin, so x = the pose's position.
  EXPECT_NEAR((body.x - pose.position).norm(), 0.0, 1e-12);
  // Principal axes in the world: body axis 1 ∥ world image of z, 2 ∥ y, 3 ∥ x (up to sign).
  const std::array<Vec3, 3> shapeAxes{Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(std::abs((body.q * Vec3::Unit(i)).dot(pose.orientation * shapeAxes[i])), 1.0, 1e-12) << i;
  EXPECT_EQ(body.motion, Motion::Free);
  EXPECT_EQ(body.v, Vec3::Zero());
  EXPECT_EQ(body.L, Vec3::Zero());
}

// The principal-frame shape: centroid at the origin, diagonal inertia equal to the body's moments, and placed
// by body.pose() it is the input shape placed by the input pose, vertex by vertex. 1e-12 × the length scale:
// two compositions of O(1) rotations and translations (~1e-15 each); the inertia off-diagonals 1e-12 × I3.
TEST(RigidBodyMassProperties, PrincipalFrameShapeRoundTrip) {
  const std::vector<g::ConvexPolyhedron> shapes{
      g::shapes::box(kBoxEdges), g::shapes::tetrahedron(1.5),
      g::shapes::randomGrain({.planes = 18, .seed = 7, .radius = 1.0, .minRatio = 0.5}),
      // off-centre: a translated shape frame
      g::shapes::randomGrain({.planes = 12, .seed = 11, .radius = 2.0, .minRatio = 0.7})
          .transformed(g::Pose{Vec3(0.4, -0.3, 0.9), Quat::Identity()})};
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    SCOPED_TRACE("shape " + std::to_string(s));
    const g::ConvexPolyhedron& shape = shapes[s];
    const double L = shape.lengthScale();
    g::ConvexPolyhedron local;
    const RigidBody body = dem::makeRigidBody(shape, kDensity, genericPose(), &local);
    const g::MassProperties mp = g::massProperties(local, kDensity);
    EXPECT_NEAR(mp.centroid.norm(), 0.0, 1e-12 * L);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(mp.inertia(i, j), i == j ? body.inertia[i] : 0.0, 1e-12 * body.inertia[2]) << i << j;
    EXPECT_NEAR(body.q.norm(), 1.0, 1e-15);
    EXPECT_GT(body.q.toRotationMatrix().determinant(), 0.0);
    const g::ConvexPolyhedron a = local.transformed(body.pose());
    const g::ConvexPolyhedron b = shape.transformed(genericPose());
    ASSERT_EQ(a.vertices().size(), b.vertices().size());
    double worst = 0.0;
    for (std::size_t v = 0; v < a.vertices().size(); ++v)
      worst = std::max(worst, (a.vertices()[v] - b.vertices()[v]).norm());
    EXPECT_LE(worst, 1e-12 * L);
  }
}

TEST(RigidBodyMassProperties, RejectsNonPositiveDensity) {
  EXPECT_THROW(dem::makeRigidBody(g::shapes::cube(1.0), 0.0, g::Pose{}, nullptr), std::invalid_argument);
  EXPECT_THROW(dem::makeRigidBody(g::shapes::cube(1.0), -1.0, g::Pose{}, nullptr), std::invalid_argument);
  EXPECT_THROW(dem::makeRigidBody(g::shapes::cube(1.0), NAN, g::Pose{}, nullptr), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------------
// State accessors: ω = I_w⁻¹ L, T = ½ m v² + ½ Σ I_i ω_bi², v(p) = v + ω × r.
// Round-off on O(1) numbers: 1e-13.
TEST(RigidBodyState, OmegaEnergyAndPointVelocityAreConsistent) {
  RigidBody b = asymmetricBox();
  const Vec3 w(0.3, -0.7, 0.5), v(1.0, 0.5, -2.0);
  b.v = v;
  b.setOmega(w);
  EXPECT_NEAR((b.omega() - w).norm(), 0.0, 1e-13 * w.norm());
  EXPECT_NEAR((b.inverseInertiaWorld() * b.L - w).norm(), 0.0, 1e-13 * w.norm());
  const Vec3 wb = b.q.conjugate() * w;
  const double T = 0.5 * b.mass * v.squaredNorm() + 0.5 * b.inertia.dot(wb.cwiseProduct(wb));
  EXPECT_NEAR(b.kineticEnergy(), T, 1e-13 * T);
  const Vec3 p = b.x + Vec3(0.2, -0.4, 1.1);
  EXPECT_NEAR((b.velocityAt(p) - (v + w.cross(p - b.x))).norm(), 0.0, 1e-13 * v.norm());
}

// A zero principal moment (not a real body: makeRigidBody rejects it) is handled without NaN: that axis takes
// no angular velocity and does not rotate.
TEST(RigidBodyState, ZeroInertiaComponentStaysFinite) {
  RigidBody b;
  b.mass = 1.0;
  b.inertia = Vec3(0.0, 1.0, 2.0);
  b.L = Vec3(1.0, 1.0, 1.0);
  for (int i = 0; i < 100; ++i) freeStep(b, 0.01);
  EXPECT_TRUE(b.q.coeffs().allFinite());
  EXPECT_TRUE(b.omega().allFinite());
  EXPECT_TRUE(std::isfinite(b.kineticEnergy()));
  EXPECT_NEAR(b.q.norm(), 1.0, 1e-14);
}

// ---------------------------------------------------------------------------------------------------------
// Torque-free asymmetric rotor

/// 1e4 steps, 1e5 in the slow test.
int torqueFreeSteps() {
  return slowRun() ? 100000 : 10000;
}

struct TorqueFreeRun {
  double maxErrE = 0, maxErrFirstTenth = 0, maxErrLastTenth = 0;  // max |E − E0|/E0 [-]
  double maxQLb = 0, maxLbNorm = 0;                               // see below [-]
  Vec3 L0, L;                                                     // world L, start and end [kg m²/s]
};

TorqueFreeRun runTorqueFree(double dt, int steps) {
  RigidBody b = asymmetricBox();
  b.setOmega(Vec3(0.3, -0.7, 0.5));  // |ω| = 0.91 rad/s, generic: not near a principal axis
  TorqueFreeRun r;
  r.L0 = b.L;
  const double E0 = b.kineticEnergy();
  // The body-frame momentum carried through the splitting itself, not recomputed from q⁻¹ L each step: q · Lb
  // must stay L0 (each sub-flow rotates q and Lb oppositely) and |Lb| = |L0| (each sub-flow rotates Lb).
  Quat q = b.q;
  Vec3 Lb = q.conjugate() * r.L0;
  const int tenth = steps / 10;
  for (int n = 1; n <= steps; ++n) {
    freeStep(b, dt);
    dem::freeRotorFlow(q, Lb, b.inertia, dt);
    const double e = std::abs(b.kineticEnergy() - E0) / E0;
    r.maxErrE = std::max(r.maxErrE, e);
    if (n <= tenth) r.maxErrFirstTenth = std::max(r.maxErrFirstTenth, e);
    if (n > steps - tenth) r.maxErrLastTenth = std::max(r.maxErrLastTenth, e);
    r.maxQLb = std::max(r.maxQLb, (q * Lb - r.L0).norm() / r.L0.norm());
    r.maxLbNorm = std::max(r.maxLbNorm, std::abs(Lb.norm() - r.L0.norm()) / r.L0.norm());
  }
  r.L = b.L;
  return r;
}

// dt = 0.02 s, |ω| dt = 0.018, over 1e4 steps (200 s ≈ 30 rotations) or 1e5 (slow).
DEMSPH_TEST_AND_SLOW(RigidBodyTorqueFree, EnergyErrorBoundedAndAngularMomentumConserved) {
  const TorqueFreeRun r = runTorqueFree(0.02, torqueFreeSteps());
  const TorqueFreeRun half = runTorqueFree(0.01, torqueFreeSteps());
  RecordProperty("max_rel_energy_error", sci(r.maxErrE));
  RecordProperty("max_rel_energy_error_half_dt", sci(half.maxErrE));
  RecordProperty("max_rel_energy_error_first_tenth", sci(r.maxErrFirstTenth));
  RecordProperty("max_rel_energy_error_last_tenth", sci(r.maxErrLastTenth));
  RecordProperty("max_rel_qLb_minus_L", sci(r.maxQLb));
  RecordProperty("max_rel_Lb_norm_change", sci(r.maxLbNorm));
  // Energy: the scheme conserves a modified Hamiltonian H + O(dt²), so |ΔE/E| oscillates with a bounded
  // amplitude ∝ dt². Measured max 3.815e-6 over 1e4 and 1e5 steps (reached in the first tenth of the run):
  // bound 5e-6. No drift: the last tenth's maximum is the first tenth's (measured equal to 4 digits; 1 %
  // allows round-off, a secular drift would grow 10× from the first tenth to the last).
  EXPECT_LE(r.maxErrE, 5e-6);
  EXPECT_GT(r.maxErrE, 0.0);
  EXPECT_NEAR(r.maxErrLastTenth, r.maxErrFirstTenth, 0.01 * r.maxErrFirstTenth);
  // The bound is the O(dt²) oscillation: halving dt divides it by 4 (measured 4.00; ±5 %).
  EXPECT_NEAR(r.maxErrE / half.maxErrE, 4.0, 0.2);
  // World L: the drift does not touch it and the kicks add zero torque, so it is conserved exactly.
  EXPECT_EQ(r.L, r.L0);
  // The splitting's own body-frame momentum: measured 2.1e-14 (q·Lb vs L0) and 1.1e-14 (|Lb| vs |L0|) over
  // 1e4 steps, a random walk of ~1e-16 per step: 1e-12 over the 1e5 steps of the slow run.
  EXPECT_LE(r.maxQLb, 1e-12);
  EXPECT_LE(r.maxLbNorm, 1e-12);
}

// ---------------------------------------------------------------------------------------------------------
// Intermediate-axis (Dzhanibekov) flip

/// Times [s] at which ω2 (body frame) changes sign, linearly interpolated within the step.
std::vector<double> flipTimes(RigidBody b, double dt, double tEnd) {
  std::vector<double> flips;
  double prev = bodyOmega(b)[1];
  const long steps = std::lround(tEnd / dt);
  for (long n = 1; n <= steps; ++n) {
    freeStep(b, dt);
    const double cur = bodyOmega(b)[1];
    if ((prev < 0.0) != (cur < 0.0)) flips.push_back(dt * (double(n - 1) + prev / (prev - cur)));
    prev = cur;
  }
  return flips;
}

/// Mean interval between consecutive flips [s] (the first flip's phase depends on the start; the intervals
/// do not).
double meanFlipInterval(const std::vector<double>& flips) {
  return (flips.back() - flips.front()) / double(flips.size() - 1);
}

/// The run length in units of T/2: 6.2, 20.2 in the slow test.
double flipHalfPeriods() {
  return slowRun() ? 20.2 : 6.2;
}

// A spin of 1 rad/s about the intermediate axis, perturbed by ε = 1e-3 on the others, on both sides of the
// separatrix M² = 2E I2: (ε, 1, ε) has M² > 2E I2, (2ε, 1, ε/2) has M² < 2E I2. T/2 = 35.139 s and
// 31.260 s (k = 1 − 3.7e-7 and 1 − 2.4e-6). dt = 0.02 s (|ω| dt = 0.02) and dt/2.
DEMSPH_TEST_AND_SLOW(RigidBodyDzhanibekov, FlipIntervalMatchesEllipticHalfPeriod) {
  const double eps = 1e-3;
  const std::array<Vec3, 2> starts{Vec3(eps, 1.0, eps), Vec3(2 * eps, 1.0, 0.5 * eps)};
  const std::array<bool, 2> above{true, false};
  for (int c = 0; c < 2; ++c) {
    SCOPED_TRACE(c);
    RigidBody b = asymmetricBox();
    b.setOmega(b.q * starts[c]);
    const EulerTop top = eulerTop(b);
    ASSERT_EQ(top.aboveIntermediate(), above[c]);
    const double halfPeriod = 0.5 * top.period();
    const std::vector<double> flips = flipTimes(b, 0.02, flipHalfPeriods() * halfPeriod);
    const std::vector<double> flipsHalf = flipTimes(b, 0.01, flipHalfPeriods() * halfPeriod);
    ASSERT_GE(flips.size(), 5u);
    ASSERT_EQ(flips.size(), flipsHalf.size());
    const double err = meanFlipInterval(flips) / halfPeriod - 1.0;
    const double errHalf = meanFlipInterval(flipsHalf) / halfPeriod - 1.0;
    RecordProperty("case" + std::to_string(c) + "_analytic_half_period", sci(halfPeriod));
    RecordProperty("case" + std::to_string(c) + "_rel_error", sci(err));
    RecordProperty("case" + std::to_string(c) + "_rel_error_half_dt", sci(errHalf));
    // Measured relative errors at dt = 0.04, 0.02, 0.01, 0.005 s: −3.54e-5, −8.87e-6, −2.22e-6, −5.53e-7
    // (case 0) and +3.16e-6, +7.81e-7, +1.94e-7, +4.81e-8 (case 1): second order (ratios 3.99–4.05) towards
    // the analytic value, which is therefore right to < 1e-7. Tolerance at dt = 0.02 s: 2e-5 (twice the
    // larger measured error); the ratio of the errors at dt and dt/2 is 4 ± 0.25 (order 2 ± 0.09).
    EXPECT_NEAR(err, 0.0, 2e-5);
    EXPECT_NEAR(err / errHalf, 4.0, 0.25);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Observed order against exact solutions

/// The steps of the order tests [s]: 0.04, 0.02, 0.01, and 0.005 in the slow test.
std::vector<double> orderSteps() {
  if (slowRun()) return {0.04, 0.02, 0.01, 0.005};
  return {0.04, 0.02, 0.01};
}
constexpr double kOrderEndTime = 20.0;  // [s], ≈ 1.5–3 rotations at |ω| ≈ 1 rad/s

/// log2 of the error ratios of consecutive halvings of dt.
std::vector<double> observedOrders(const std::vector<double>& errors) {
  std::vector<double> p;
  for (std::size_t i = 1; i < errors.size(); ++i) p.push_back(std::log2(errors[i - 1] / errors[i]));
  return p;
}

/// Symmetric top (I_s about body axis s, I_⊥ about the other two): ω = L/I_⊥ + L_s (1/I_s − 1/I_⊥) e_s
/// (e_s the symmetry axis in the world), so the orientation is
///   q(t) = AngleAxis(|L| t / I_⊥, L̂) · q0 · AngleAxis(L_s (1/I_s − 1/I_⊥) t, e_s):
/// the regular precession, in which the body-frame ω turns about e_s at Ω = ω_s (I_s − I_⊥)/I_⊥
/// (Landau & Lifshitz, Mechanics, §§33, 36).
Quat symmetricTopOrientation(const RigidBody& b0, int s, double t) {
  const int p = (s + 1) % 3;
  const double Is = b0.inertia[s], Ip = b0.inertia[p];
  const Vec3 Lb = b0.q.conjugate() * b0.L;
  const Quat spin(Eigen::AngleAxisd(Lb[s] * (1.0 / Is - 1.0 / Ip) * t, Vec3::Unit(s)));
  const Quat precession(Eigen::AngleAxisd(b0.L.norm() / Ip * t, b0.L.normalized()));
  return precession * b0.q * spin;
}

// Measured orientation errors at t = 20 s for dt = 0.04, 0.02, 0.01, 0.005 s: 1.2289e-4, 3.0718e-5,
// 7.6794e-6, 1.9198e-6 rad: orders 2.0001, 2.0000, 2.0000. Required: 2 ± 0.1 (the tolerance).
DEMSPH_TEST_AND_SLOW(RigidBodyOrder, SymmetricTopOrientationIsSecondOrder) {
  // A 1 × 1 × 3 m prism: symmetry axis = body axis 1 (smallest moment). The two equal moments, equal to
  // round-off from the decomposition, are set exactly equal so that the closed form applies.
  RigidBody b0 = dem::makeRigidBody(g::shapes::box(Vec3(1.0, 1.0, 3.0)), kDensity, genericPose(), nullptr);
  const double Ip = 0.5 * (b0.inertia[1] + b0.inertia[2]);
  b0.inertia[1] = b0.inertia[2] = Ip;
  b0.setOmega(b0.q * Vec3(0.8, 0.5, -0.3));
  const Quat exact = symmetricTopOrientation(b0, 0, kOrderEndTime);
  std::vector<double> errors;
  for (double dt : orderSteps()) {
    RigidBody b = b0;
    for (long n = 0, steps = std::lround(kOrderEndTime / dt); n < steps; ++n) freeStep(b, dt);
    errors.push_back(b.q.angularDistance(exact));
  }
  const std::vector<double> orders = observedOrders(errors);
  for (std::size_t i = 0; i < orders.size(); ++i) {
    RecordProperty("order_" + std::to_string(i), sci(orders[i]));
    EXPECT_NEAR(orders[i], 2.0, 0.1) << "dt " << orderSteps()[i] << " → " << orderSteps()[i + 1];
  }
}

// Body-frame ω against the Jacobi-elliptic solution, both sides of the separatrix: (0.6, 0, 0.8) rad/s has
// M² > 2E I2 (k = 0.6005, T = 12.64 s), (0.9, 0, 0.3) rad/s has M² < 2E I2 (k = 0.4163, T = 13.19 s).
// Measured |Δω|/|ω0| at t = 20 s for dt = 0.04 … 0.005 s: 1.3750e-4, 3.4378e-5, 8.5948e-6, 2.1487e-6 and
// 4.4252e-5, 1.1061e-5, 2.7650e-6, 6.9125e-7: orders 2.0000 ± 0.0003. Required: 2 ± 0.1.
DEMSPH_TEST_AND_SLOW(RigidBodyOrder, AsymmetricTopBodyOmegaIsSecondOrder) {
  for (const Vec3& w0 : {Vec3(0.6, 0.0, 0.8), Vec3(0.9, 0.0, 0.3)}) {
    SCOPED_TRACE(w0.transpose());
    RigidBody b0 = asymmetricBox();
    b0.setOmega(b0.q * w0);
    const EulerTop top = eulerTop(b0);
    ASSERT_NEAR((top.omega(0.0) - w0).norm(), 0.0, 1e-14);  // the elliptic solution starts where we start
    const Vec3 exact = top.omega(kOrderEndTime);
    std::vector<double> errors;
    for (double dt : orderSteps()) {
      RigidBody b = b0;
      for (long n = 0, steps = std::lround(kOrderEndTime / dt); n < steps; ++n) freeStep(b, dt);
      errors.push_back((bodyOmega(b) - exact).norm() / w0.norm());
    }
    for (double p : observedOrders(errors)) EXPECT_NEAR(p, 2.0, 0.1);
  }
}

// Velocity Verlet integrates a constant force exactly: x = x0 + v0 t + F t²/(2m), v = v0 + F t/m; and a
// constant torque gives L = L0 + T t. Only round-off of the 1000 summed increments: 1e-12 relative.
TEST(RigidBodyOrder, ConstantForceAndTorqueAreIntegratedExactly) {
  RigidBody b = asymmetricBox();
  const Vec3 x0 = b.x, v0(0.5, -1.0, 2.0), F(3e3, -1e3, 2e3), T(10.0, 20.0, -5.0);
  b.v = v0;
  b.setOmega(Vec3(0.1, 0.2, 0.3));
  const Vec3 L0 = b.L;
  const double dt = 1e-3;
  const int steps = 1000;
  for (int n = 0; n < steps; ++n) {
    b.force = F;  // "recompute forces": constant
    b.torque = T;
    freeStep(b, dt);
  }
  const double t = dt * steps;
  const Vec3 x = x0 + v0 * t + F * (t * t / (2.0 * b.mass));
  const Vec3 v = v0 + F * (t / b.mass);
  EXPECT_NEAR((b.x - x).norm(), 0.0, 1e-12 * x.norm());
  EXPECT_NEAR((b.v - v).norm(), 0.0, 1e-12 * v.norm());
  EXPECT_NEAR((b.L - (L0 + T * t)).norm(), 0.0, 1e-12 * (L0 + T * t).norm());
}

// ---------------------------------------------------------------------------------------------------------
// Prescribed and fixed motion

// A prescribed body turns by exactly |ω| t about ω̂ and moves by V t, whatever the forces; its v and ω are the
// prescribed ones. 2000 compositions of rotations, each rounded to ~1e-16: 1e-12 rad; positions 1e-12
// relative.
TEST(RigidBodyPrescribed, RotatesByOmegaTimesTime) {
  RigidBody b = asymmetricBox();
  b.motion = Motion::Prescribed;
  b.prescribedV = Vec3(0.1, -0.2, 0.05);
  b.prescribedOmega = Vec3(0.2, -0.5, 0.4);  // |ω| = 0.67 rad/s
  const Vec3 x0 = b.x;
  const Quat q0 = b.q;
  const double dt = 1e-3;
  const int steps = 2000;  // |ω| t = 1.34 rad < π
  for (int n = 0; n < steps; ++n) {
    b.force = Vec3(1e6, 2e6, -3e6);
    b.torque = Vec3(-1e6, 1e6, 5e5);
    freeStep(b, dt);
  }
  const double t = dt * steps;
  const Eigen::AngleAxisd turned(b.q * q0.conjugate());
  EXPECT_NEAR(turned.angle(), b.prescribedOmega.norm() * t, 1e-12);
  EXPECT_NEAR((turned.axis() - b.prescribedOmega.normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((b.x - (x0 + b.prescribedV * t)).norm(), 0.0, 1e-12 * x0.norm());
  EXPECT_EQ(b.v, b.prescribedV);
  EXPECT_NEAR((b.omega() - b.prescribedOmega).norm(), 0.0, 1e-13 * b.prescribedOmega.norm());
}

// A fixed body ignores forces and torques: pose and momenta bit-for-bit unchanged.
TEST(RigidBodyFixed, IgnoresForcesAndTorques) {
  RigidBody b = asymmetricBox();
  b.motion = Motion::Fixed;
  const RigidBody start = b;
  for (int n = 0; n < 100; ++n) {
    b.force = Vec3(1e6, 2e6, -3e6);
    b.torque = Vec3(-1e6, 1e6, 5e5);
    freeStep(b, 1e-3);
  }
  EXPECT_EQ(b.x, start.x);
  EXPECT_EQ(b.q.coeffs(), start.q.coeffs());
  EXPECT_EQ(b.v, start.v);
  EXPECT_EQ(b.L, start.L);
}

}  // namespace
}  // namespace demsph::verification
