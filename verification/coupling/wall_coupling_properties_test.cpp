// Every wall coupling of the registry (kernels::WallCouplings) with every smoothing kernel
// (kernels::SmoothingKernels), typed over their product, so that a coupling is checked the day it is
// registered. The scene: a fixed plate (a box spanning the periodic x–y cross-section, its top face at z = 0)
// under a fluid at rest on a lattice of spacing l at the uniform pressure p, its first layer at the contact
// laws' rest distance under p, δ0 = l / (2 (1 + p/B)) (Eq. 37, χ = 1). The coupled loop the run uses for that
// coupling (coupling::FluidBodyCoupling for a contact law, coupling::DummyParticleCoupling for the dummy
// particles; reference/run/run_coupled_impl.hpp) applied once. Against independent values:
//   * the plate carries the fluid's pressure: the force on the fluid is p A along +z (A the plate's area; the
//     continuum value of both kinds: Eq. 37's cubes of face l² pushed with p l² each, and for the dummy
//     particles the pressure term over the fluid × wall half-spaces, 2 p ∫∫ ∇W = p A), no tangential force;
//   * Newton's third law, pair by pair summed: the plate gets minus the force on the fluid (round-off);
//   * a fluid sliding at u over the plate is dragged back (F·u < 0) and its normal force is unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "coupling/dummy_particle_coupling.hpp"
#include "coupling/fluid_body_coupling.hpp"
#include "coupling/static_bodies.hpp"
#include "geometry/shapes.hpp"
#include "kernels/registry.hpp"

namespace demsph {
namespace {

namespace k = demsph::kernels;
namespace mp = boost::mp11;
using geometry::Vec3;

constexpr double kL = 1e-6;  // lattice spacing l [m]
constexpr int kSites = 10;   // sites across the periodic box: 10 l ≥ 2 × the widest support (3 h = 4.5 l)
constexpr int kLayers = 8;   // fluid layers: 8 l ≥ the widest support
constexpr double kPressure = 1e5;  // p [Pa]
const k::WallFluid kFluid{kL, 1.5 * kL, 1e7, 1.0, 0.09, 1130.0 * kL* kL* kL};
const k::TaitEos::Params kEos{1130.0, 1e7, 1.0};

template <class Wall, class Kernel>
struct WallWithKernel {
  using W = Wall;
  using K = Kernel;
};
template <class Wall, class Kernel>
using Pairing = WallWithKernel<Wall, Kernel>;
using Pairings =
    mp::mp_rename<mp::mp_product<Pairing, k::WallCouplings, k::SmoothingKernels>, ::testing::Types>;

struct RegistryNames {
  template <class T>
  static std::string GetName(int) {
    return std::string(k::nameOf<typename T::W>()) + "_" + std::string(k::nameOf<typename T::K>());
  }
};

/// The coupling loop the coupled run uses for Wall (run_coupled_impl.hpp): the dummy particles have their
/// own.
template <class Kernel, class Wall>
auto makeCoupling(const sph::Domain& domain, const verification::StaticBodies& dem) {
  if constexpr (std::is_same_v<Wall, k::DummyParticleWall>)
    return coupling::DummyParticleCoupling<Kernel, k::TaitEos, double>(
        kFluid, domain, {0}, k::CouplingTorque::Morris, kEos, Vec3::Zero(), dem);
  else
    return coupling::FluidBodyCoupling<Kernel, Wall, double>(kFluid, domain, {0}, k::CouplingTorque::Morris);
}

struct PlateScene {
  sph::Domain domain;
  std::vector<dem::DemBody> bodies;
  sph::FluidState<double> state;
  double area = 0.0;  ///< the plate's top face [m²]
};

PlateScene plateUnderFluid() {
  PlateScene s;
  const double side = kSites * kL, thickness = 5.0 * kL;  // thicker than the widest support: a full shell
  s.domain.lo = Vec3(0, 0, -thickness - kL);
  s.domain.hi = Vec3(side, side, (kLayers + 2) * kL);
  s.domain.periodic = {true, true, false};
  dem::DemBody plate;
  plate.name = "plate";
  plate.body = dem::makeRigidBody(
      geometry::shapes::box(Vec3(side, side, thickness)), 3000.0,
      geometry::Pose{Vec3(0.5 * side, 0.5 * side, -0.5 * thickness), geometry::Quat::Identity()},
      &plate.local);
  plate.body.motion = dem::Motion::Fixed;
  s.bodies.push_back(plate);
  s.area = side * side;
  const double rho = kEos.rho0 * (1.0 + kPressure / kEos.B);  // Tait, χ = 1
  const double delta0 = kL / (2.0 * (1.0 + kPressure / kFluid.B));
  for (int z = 0; z < kLayers; ++z)
    for (int y = 0; y < kSites; ++y)
      for (int x = 0; x < kSites; ++x)
        s.state.x.push_back(Vec3((x + 0.5) * kL, (y + 0.5) * kL, delta0 + z * kL));
  s.state.resize(s.state.x.size());
  s.state.mass = kFluid.mass;
  for (std::size_t i = 0; i < s.state.size(); ++i) {
    s.state.rho[i] = rho;
    s.state.p[i] = k::TaitEos::pressure(kEos, rho);
    s.state.v[i] = Vec3::Zero();
    s.state.a[i] = Vec3::Zero();
    s.state.drho[i] = 0.0;
  }
  return s;
}

struct Forces {
  Vec3 onFluid = Vec3::Zero(), onPlate = Vec3::Zero();
};

/// One apply of Wall's loop with the fluid moving at `u`; the force on the fluid, Σ m a, and on the plate.
template <class Kernel, class Wall>
Forces applyOnce(const Vec3& u) {
  PlateScene s = plateUnderFluid();
  verification::StaticBodies dem(s.bodies);
  auto loop = makeCoupling<Kernel, Wall>(s.domain, dem);
  for (auto& v : s.state.v) v = u;
  loop.apply(dem, s.state, s.state.v);
  loop.addReactions(dem);
  Forces f;
  for (std::size_t i = 0; i < s.state.size(); ++i) f.onFluid += s.state.mass * s.state.a[i];
  f.onPlate = dem.load_[0].first;
  return f;
}

template <class T>
class WallCouplingProperties : public ::testing::Test {};
TYPED_TEST_SUITE(WallCouplingProperties, Pairings, RegistryNames);

TYPED_TEST(WallCouplingProperties, AStaticPlateCarriesTheFluidsPressureAndTheThirdLawHolds) {
  using Kernel = typename TypeParam::K;
  using Wall = typename TypeParam::W;
  const Forces f = applyOnce<Kernel, Wall>(Vec3::Zero());
  const double pA = kPressure * kSites * kSites * kL * kL;
  this->RecordProperty("normal_force_over_pA", [&] {
    std::ostringstream o;
    o.precision(10);
    o << f.onFluid.z() / pA;
    return o.str();
  }());
  // Tolerances: the contact laws give each first-layer particle exactly p l² (Eq. 37 at δ0), so p A to
  // round-off (1e-12); the dummy particles' force is a lattice sum of ∇W standing in for the half-space
  // integral (and the first layer sits at δ0 = 0.495 l, not at the dummies' mirror distance l/2): measured
  // +0.50 % (cubic spline), −0.55 % (quintic), −0.35 % (Wendland C2) at h = 1.5 l, in a band of 1 % (the
  // property normal_force_over_pA of the XML output records the value).
  const double tol = std::is_same_v<Wall, k::DummyParticleWall> ? 1e-2 : 1e-12;
  EXPECT_NEAR(f.onFluid.z() / pA, 1.0, tol);
  // No tangential force on a fluid at rest over a plate that spans the periodic cross-section (symmetry;
  // round-off of a sum of ~10² terms of size p l²).
  EXPECT_NEAR(f.onFluid.x(), 0.0, 1e-12 * pA);
  EXPECT_NEAR(f.onFluid.y(), 0.0, 1e-12 * pA);
  // Newton's third law: every pair force reaches the plate with the opposite sign (round-off).
  EXPECT_NEAR((f.onFluid + f.onPlate).norm(), 0.0, 1e-12 * pA);
}

TYPED_TEST(WallCouplingProperties, AFluidSlidingOverTheStaticPlateIsDraggedBackAndPressesAsBefore) {
  using Kernel = typename TypeParam::K;
  using Wall = typename TypeParam::W;
  const Vec3 u(0.3, -0.1, 0.0);  // m/s, tangential
  const Forces rest = applyOnce<Kernel, Wall>(Vec3::Zero());
  const Forces sliding = applyOnce<Kernel, Wall>(u);
  const double pA = kPressure * kSites * kSites * kL * kL;
  // The wall's viscous term opposes the slip (it dissipates: F·u < 0), along u (a plate isotropic in x–y:
  // no force across u beyond round-off), and is tangential: the normal force is that at rest (round-off).
  const Vec3 drag = sliding.onFluid - rest.onFluid;
  EXPECT_LT(drag.dot(u), 0.0);
  EXPECT_NEAR(drag.cross(u).norm(), 0.0, 1e-9 * drag.norm() * u.norm());
  EXPECT_NEAR(sliding.onFluid.z(), rest.onFluid.z(), 1e-12 * pA);
  EXPECT_NEAR((sliding.onFluid + sliding.onPlate).norm(), 0.0, 1e-12 * pA);
}

}  // namespace
}  // namespace demsph
