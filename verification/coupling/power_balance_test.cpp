// The power balance (the power_balance monitor, reference/run/power_balance.hpp; docs/validation.md
// "Slurry", "Power balance"), term by term against independent values:
//   (a) plane Couette between two plates of cubes, no grains (couette_test's shortened couette_s5_l1): at
//       steady state the moving plate's input power equals the fluid's dissipation (plus the compression
//       power and the kinetic energy's change, both small), and both equal η A V² / s;
//   (b) the Morris pair sum's dissipation of a uniform shear on a lattice (no stepping) against the
//       continuum η γ̇² per unit volume;
//   (c) a damped two-sphere collision: the contact damping integrated over the impact equals the kinetic
//       energy lost, ½ m* v² (1 − e²), and the elastic part's integral vanishes.
#include "run/power_balance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "cases/case_reader.hpp"
#include "dem/dem_solver.hpp"
#include "geometry/shapes.hpp"
#include "kernels/contact/generalized_hertz.hpp"
#include "kernels/contact/hertz_liggghts.hpp"
#include "kernels/contact/linear_volume.hpp"
#include "kernels/detectors/halfspace_overlap.hpp"
#include "kernels/registry.hpp"
#include "kernels/smoothing/cubic_spline.hpp"
#include "kernels/smoothing/quintic_spline.hpp"
#include "kernels/smoothing/wendland_c2.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
namespace k = kernels;
using geometry::Vec3;

// ---- (a) Couette ------------------------------------------------------------------------------------------

constexpr double kEta = 0.09;

struct CouettePower {
  double input = 0.0, viscous = 0.0, compression = 0.0;  ///< window means / (η A V² / s) [-]
  double kineticRate = 0.0;  ///< (E_f(end) − E_f(window start)) / window / (η A V² / s) [-]
  double residual = 0.0;     ///< input − viscous − compression − kineticRate [-]
};

/// couette_s5_l1 shortened as couette_test shortens it (9 × 9 µm, 0.5 µs, window the last half) with a
/// power_balance monitor; the dummy particles get plates three cubes thick (their shell must fill the
/// kernel's support, 3 l at h = 1.5 l).
CouettePower runCouettePower(const std::string& wall) {
  json doc = json::parse(readText(sourcePath("data/cases/paper/couette_s5_l1.json")));
  doc["model"]["wall_coupling"] = wall;
  const double l = doc["fluid"]["spacing"];
  const double s = doc["domain"]["box"][1][1];
  const double V = doc["bodies"][1]["motion"]["velocity"][0];
  const double lx = 9.0 * l, lz = 9.0 * l;
  for (json* box : {&doc["domain"]["box"], &doc["fluid"]["region"]["box"]}) {
    (*box)[1][0] = lx;
    (*box)[1][2] = lz;
  }
  const int layers = wall == "dummy_particles" ? 3 : 1;
  for (json& b : doc["bodies"]) b["tile"]["counts"] = {9, layers, 9};
  doc["bodies"][0]["position"][1] =
      -(double(layers) - 0.5) * l;  // the bottom plate's top face stays at y = 0
  doc["time"]["end"] = 0.5e-6;
  doc["monitors"] = {{"power", {{"type", "power_balance"}, {"window", 0.5}}}};
  const cases::CaseDef def = cases::parseCase(doc, "couette_s5_l1.json", sourcePath("data/cases/paper"));
  const fs::path dir = freshDir("_power_" + wall);
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic;
  const double P0 = kEta * lx * lz * V * V / s;
  CouettePower out;
  for (const io::MonitorResult& m : r.summary.monitors) {
    if (m.name != "power") continue;
    out.input = m.mean.at(0) / P0;
    out.viscous = m.mean.at(1) / P0;
    out.compression = m.mean.at(3) / P0;
  }
  // The window [0.25, 0.5] µs: its ends are output times (every 0.05 µs).
  const auto series = readSeries(dir / "series.csv");
  const std::vector<double>& t = series.at("time");
  const std::vector<double>& e = series.at("power_kinetic_fluid");
  std::size_t first = 0;
  while (first < t.size() && t[first] < 0.25e-6 * (1.0 - 1e-9)) ++first;
  EXPECT_LT(first + 1, t.size());
  if (first + 1 < t.size()) out.kineticRate = (e.back() - e[first]) / (t.back() - t[first]) / P0;
  out.residual = out.input - out.viscous - out.compression - out.kineticRate;
  std::cout << "couette_s5_l1 (short) " << wall << ", over eta A V^2/s: input " << out.input << ", viscous "
            << out.viscous << ", compression " << out.compression << ", dE/dt " << out.kineticRate
            << ", residual " << out.residual << "\n";
  fs::remove_all(dir);
  return out;
}

// The balance: for the semi-discrete equations P_in = D_visc + Π + dE_f/dt holds exactly at one state
// (power_balance.hpp); a sample evaluates it at v(t + dt) while the plate's force was evaluated at
// v_est = v + dt a, a difference ½ dt (a(t) − a(t + dt)) that vanishes at steady state, and the window's
// dE/dt is a difference of two samples. Measured: |residual| 3e-7 of η A V²/s with each of the three
// couplings; bound 1e-3, a tenth of the smallest physical term asserted here (the wall integral's 1.2 %
// Couette excess), so that a missing term of that size cannot pass.
constexpr double kBalance = 1e-3;
// dE_f/dt and Π at steady state: the fluid's energy and its density are stationary over the window, each
// term below 1e-3 of the input (measured dE/dt 1.4e-4 … 1.8e-4, Π 1e-6 … 1e-5, 3 × t99 into the run).
constexpr double kStationary = 1e-3;

TEST(PowerBalanceCouette, WallIntegralPlateInputEqualsDissipationEqualsEtaAV2OverS) {
  const CouettePower p = runCouettePower("wall_integral");
  EXPECT_NEAR(p.residual, 0.0, kBalance);
  EXPECT_NEAR(p.kineticRate, 0.0, kStationary);
  EXPECT_NEAR(p.compression, 0.0, kStationary);
  // η A V²/s within the wall integral's Couette force target, 2 % (measured +1.2 % here, +1.1 % on the full
  // case; the input is that force times V).
  EXPECT_NEAR(p.input, 1.0, 0.02);
  EXPECT_NEAR(p.viscous, 1.0, 0.02);
}

TEST(PowerBalanceCouette, VirtualParticlePlateInputEqualsDissipationWithinThePapersBias) {
  const CouettePower p = runCouettePower("virtual_particle");
  EXPECT_NEAR(p.residual, 0.0, kBalance);
  EXPECT_NEAR(p.kineticRate, 0.0, kStationary);
  EXPECT_NEAR(p.compression, 0.0, kStationary);
  // The paper's coupling is biased high: its Couette force is in +0 … +12 % (couette_test; +7.8 % on the
  // full case, +7.9 % here), and so is the power the plate puts in, which the fluid dissipates.
  EXPECT_GT(p.input, 1.0);
  EXPECT_LT(p.input, 1.12);
  EXPECT_GT(p.viscous, 1.0);
  EXPECT_LT(p.viscous, 1.12);
}

TEST(PowerBalanceCouette, DummyParticlesPlateInputEqualsDissipation) {
  const CouettePower p = runCouettePower("dummy_particles");
  EXPECT_NEAR(p.residual, 0.0, kBalance);
  EXPECT_NEAR(p.kineticRate, 0.0, kStationary);
  EXPECT_NEAR(p.compression, 0.0, kStationary);
  // η A V²/s within the Couette force target, 2 % (measured +0.10 %).
  EXPECT_NEAR(p.input, 1.0, 0.02);
  EXPECT_NEAR(p.viscous, 1.0, 0.02);
}

// ---- (b) the pair sum on a lattice ------------------------------------------------------------------------

/// The Morris pair sum's dissipation [W] of v = (γ̇ y, 0, 0) on a simple cubic lattice of spacing l, h = 1.5
/// l, `layers` layers along y (not periodic), 15 × 15 along the periodic x and z (3 supports of the quintic).
template <class Kernel>
double latticeShearDissipation(int layers, double l, double eta, double gammaDot) {
  const int n = 15;
  sph::FluidState<double> s;
  s.mass = 1130.0 * l * l * l;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < layers; ++j)
      for (int q = 0; q < n; ++q) {
        const Vec3 x((i + 0.5) * l, (j + 0.5) * l, (q + 0.5) * l);
        s.x.push_back(x);
        s.v.push_back(Vec3(gammaDot * x.y(), 0.0, 0.0));
        s.a.push_back(Vec3::Zero());
        s.rho.push_back(1130.0);
        s.drho.push_back(0.0);
        s.p.push_back(0.0);
      }
  sph::Domain d;
  d.lo = Vec3::Zero();
  d.hi = Vec3(n * l, layers * l, n * l);
  d.periodic = {true, false, true};
  const run::FluidPairPower p = run::fluidPairPower<Kernel>(s, d, 1.5 * l, eta);
  EXPECT_EQ(p.compression, 0.0);  // p = 0
  return p.viscous;
}

template <class Kernel>
double latticeShearError() {
  // The pair power depends on the separations only (v_ij = γ̇ y_ij): two slabs of 20 and 10 layers have the
  // same deficit at their ends, and their difference is the dissipation of 10 interior layers, against
  // η γ̇² times their volume.
  const double l = 1e-6, eta = 0.09, gammaDot = 5e5;
  const double diff = latticeShearDissipation<Kernel>(20, l, eta, gammaDot) -
                      latticeShearDissipation<Kernel>(10, l, eta, gammaDot);
  const double exact = eta * gammaDot * gammaDot * (15 * l) * (10 * l) * (15 * l);
  const double error = diff / exact - 1.0;
  std::cout << k::nameOf<Kernel>() << ": lattice shear dissipation / (eta gamma_dot^2 V) - 1 = " << error
            << "\n";
  return error;
}

TEST(PowerBalancePairSum, UniformShearDissipationIsEtaGammaDotSquaredOnALattice) {
  // The Morris term reproduces η ∇²v for a linear field in the continuum; on the lattice at h = 1.5 l two
  // errors remain: the lattice sum of the kernel's second moment r W'(r) in place of its integral, and the
  // regularisation r² + 0.01 h², which weakens the nearest pairs (r = l) by 0.01 h²/l² = 2.25 % and the
  // farther ones less; they partly cancel. Measured: cubic_spline +0.10 %, wendland_c2 −0.94 %,
  // quintic_spline −0.59 %; bound ±2 %, the Couette force target that this error enters.
  for (const double e : {latticeShearError<k::CubicSpline>(), latticeShearError<k::WendlandC2>(),
                         latticeShearError<k::QuinticSpline>()}) {
    EXPECT_NEAR(e, 0.0, 0.02);
  }
}

// ---- (c) a damped collision -------------------------------------------------------------------------------

struct Collision {
  double lost = 0.0;                                    ///< kinetic energy lost [J]
  double expected = 0.0;                                ///< ½ m* v² (1 − e²) from the rebound [J]
  double damping = 0.0, friction = 0.0, elastic = 0.0;  ///< ∫ power dt over the impact [J]
  double initial = 0.0;                                 ///< kinetic energy before [J]
};

/// Two free true spheres of radius R (SiC-like density) approaching at relative speed v along x, offset by
/// `offset` R along y (0: head on), until they separate; `dt` t_c / `steps`.
template <class Law, class Friction>
Collision collide(const k::Material& m, double v, double offset, double steps) {
  using Solver = dem::DemSolver<k::HalfspaceOverlap, Law, Friction>;
  const double R = 1e-6;
  std::vector<dem::DemBody> bodies;
  for (int i = 0; i < 2; ++i) {
    dem::DemBody b;
    b.name = i == 0 ? "a" : "b";
    const Vec3 x(i == 0 ? -1.01 * R : 1.01 * R, i == 0 ? 0.0 : offset * R, 0.0);
    b.body = dem::makeRigidBody(geometry::shapes::geodesicSphere(R, 1), 3210.0,
                                geometry::Pose{x, geometry::Quat::Identity()}, &b.local);
    b.body.v = Vec3(i == 0 ? 0.5 * v : -0.5 * v, 0.0, 0.0);
    b.material = m;
    b.sphereRadius = R;
    bodies.push_back(std::move(b));
  }
  const double mass = bodies[0].body.mass;
  Solver solver(std::move(bodies), dem::DemParams{});
  const double dt = solver.contactTimeStep(v) * dem::kStepsPerContact / steps;
  Collision out;
  out.initial = solver.kineticEnergy();
  dem::ContactPower before = solver.contactPower();
  bool started = false;
  for (int step = 0; step < 1000000; ++step) {
    solver.step(dt);
    const dem::ContactPower now = solver.contactPower();
    // The trapezoidal rule over the steps' force evaluations.
    out.damping += 0.5 * dt * (before.damping + now.damping);
    out.friction += 0.5 * dt * (before.friction + now.friction);
    out.elastic += 0.5 * dt * (before.elastic + now.elastic);
    before = now;
    if (!solver.contacts().empty())
      started = true;
    else if (started)
      break;
  }
  out.lost = out.initial - solver.kineticEnergy();
  const auto b = solver.bodies();
  const double vOut = (b[1].body.v - b[0].body.v).x();  // separating: positive
  const double e = vOut / v;
  out.expected = 0.5 * (0.5 * mass) * v * v * (1.0 - e * e);
  return out;
}

void reportCollision(const char* name, const Collision& c) {
  std::cout << name << ": KE lost " << c.lost << " J (1/2 m* v^2 (1 - e^2) " << c.expected
            << "), integrated damping " << c.damping << ", friction " << c.friction << ", elastic "
            << c.elastic << " J, initial KE " << c.initial << " J\n";
}

// Tolerance: the powers use the bodies' full-step velocities, with which the trapezoidal rule over the steps
// is Velocity Verlet's own kinetic energy change but for terms that telescope (ContactPower); what remains
// is the contact's start and end between two steps, a step's work at the ends of the impact where the force
// is small: O((dt/t_c)²). Measured at t_c/50: |damping − lost| 0.09 % of the energy lost (0.07 % with
// friction), the elastic integral 0.1 %; bound 1 % of the energy lost.
constexpr double kCollision = 0.01;

TEST(PowerBalanceCollision, DampingIntegratedOverAHeadOnImpactIsTheKineticEnergyLost) {
  const double v = 1.0;
  const Collision gh =
      collide<k::GeneralizedHertz, k::NoFriction>(k::Material{4e11, 0.2, 0.5, 0.0}, v, 0.0, 50);
  const Collision lv = collide<k::LinearVolume, k::NoFriction>(k::Material{4e11, 0.2, 0.5, 0.0}, v, 0.0, 50);
  k::Material liggghts{4e11, 0.2, 0.0, 0.0};
  liggghts.restitution = 0.7;
  const Collision hl = collide<k::HertzLiggghts, k::NoFriction>(liggghts, v, 0.0, 50);
  reportCollision("generalized_hertz", gh);
  reportCollision("linear_volume", lv);
  reportCollision("hertz_liggghts", hl);
  for (const Collision* c : {&gh, &lv, &hl}) {
    EXPECT_GT(c->lost, 0.05 * c->initial);                 // a damped impact: e well below 1
    EXPECT_NEAR(c->lost, c->expected, 1e-9 * c->initial);  // head on: the KE lost is ½ m* v² (1 − e²)
    EXPECT_NEAR(c->damping, c->lost, kCollision * c->lost);
    EXPECT_NEAR(c->elastic, 0.0, kCollision * c->lost);  // the elastic part returns what it took
  }
  // hertz_liggghts with e = 0.7: ½ m* v² (1 − 0.49) exactly, to the same tolerance.
  EXPECT_NEAR(hl.lost, 0.51 * hl.initial, kCollision * hl.initial);
  // The error is the step's: at t_c/100 it falls.
  const Collision fine =
      collide<k::GeneralizedHertz, k::NoFriction>(k::Material{4e11, 0.2, 0.5, 0.0}, v, 0.0, 100);
  EXPECT_LT(std::abs(fine.damping - fine.lost), std::abs(gh.damping - gh.lost) + 1e-12 * gh.initial);
}

TEST(PowerBalanceCollision, DampingAndFrictionOfAGlancingImpactAreTheKineticEnergyLost) {
  // Offset by 0.5 R: friction (μ 0.3, smoothed Coulomb) slides and spins the spheres; translational and
  // rotational kinetic energy lost equals the damping and the friction dissipated.
  const Collision c =
      collide<k::GeneralizedHertz, k::SmoothedCoulomb>(k::Material{4e11, 0.2, 0.5, 0.3}, 1.0, 0.5, 50);
  reportCollision("generalized_hertz + smoothed_coulomb, glancing", c);
  EXPECT_GT(c.friction, 0.01 * c.initial);  // friction took a share that counts
  EXPECT_NEAR(c.damping + c.friction, c.lost, kCollision * c.lost);
  EXPECT_NEAR(c.elastic, 0.0, kCollision * c.lost);
}

}  // namespace
}  // namespace demsph::verification
