// Every coupled instantiation (kernel × EOS × wall coupling × scalar: kernels/registry.hpp, instantiated in
// reference/run/run_coupled_instantiate.hpp, 36 today) runs a short plane Couette cell through run::runCase.
// The combinations are the product of the registry lists, so a variant added to a registry is run here the
// day it is added (a new wall coupling must be given its Couette band first: couetteBand does not compile
// without one).
//
// The cell: PEG300 (ρ0 1130 kg/m³, η 0.09 Pa s) in a gap s = 5 l (l = 1 µm) between two plates of one box
// each, 5 l thick (the dummy-particle coupling needs a plate at least a kernel support deep: 3 l for the
// cubic spline and Wendland C2, 4.5 l for the quintic spline at h = 1.5 l), periodic along x and z over the
// smallest length the neighbour search takes in both scalars (10 l, or 14 l for the quintic spline). The top
// plate moves at V along +x. Tait with χ = 7 (B = c² ρ0/7), so that it is not the linear EOS in disguise (at
// χ = 1 the two are the same law). 30 steps of a fixed dt, every step an output row. Two runs per
// combination:
//   - from rest (the start-up): the momentum balance, P(t_N) − P(0) = −Σ_n ½ dt (F_n + F_n+1) over both
//     plates, to round-off;
//   - from the steady linear profile u = V y/s: the fixed plate's force against η A V / s (paper Eq. 39),
//     within a band per wall coupling, and the momentum balance again.
// Each run also: ends ok, names the combination's own types in summary.json (kernels::nameOf<...>()), writes
// no non-finite number in any output (summary.json, series.csv, VTK), fills the gap with (L/l)² s/l particles
// and lets none into a plate. 72 tests, about 10 s in Release on one thread (the quintic spline's runs, 980
// particles, take ~0.25 s each, the dummy-particle ones ~0.5 s; the others 0.05–0.25 s).
#include <gtest/gtest.h>

#include <boost/mp11.hpp>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "kernels/registry.hpp"
#include "run/run_case.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

namespace mp = boost::mp11;
using nlohmann::json;

/// One coupled instantiation.
template <class K, class E, class W, class R>
struct Coupled {
  using Kernel = K;
  using Eos = E;
  using Wall = W;
  using Real = R;
};

/// Every kernel × EOS × wall coupling × scalar of the registries, as ::testing::Types.
using CoupledCases =
    mp::mp_rename<mp::mp_product<Coupled, kernels::SmoothingKernels, kernels::EquationsOfState,
                                 kernels::WallCouplings, kernels::Scalars>,
                  ::testing::Types>;

struct CoupledNames {
  template <class T>
  static std::string GetName(int) {
    std::string name(kernels::nameOf<typename T::Kernel>());
    for (std::string_view part : {kernels::nameOf<typename T::Eos>(), kernels::nameOf<typename T::Wall>(),
                                  kernels::nameOf<typename T::Real>()})
      (name += "_") += part;
    return name;
  }
};

constexpr double kL = 1e-6;                    // lattice spacing l [m]
constexpr double kHRatio = 1.5;                // h / l [-]
constexpr double kGap = 5 * kL;                // s [m]
constexpr double kPlate = 5 * kL;              // plate thickness [m]
constexpr double kV = 2.5;                     // top plate speed [m/s] (γ̇ = V/s = 5e5 1/s, Mach 0.027)
constexpr double kEta = 0.09, kRho0 = 1130.0;  // [Pa s], [kg/m³]
constexpr double kSound = 94.0;                // c [m/s]
constexpr double kChi = 7.0;                   // [-]
// dt [s]: 0.85 × the viscous limit 0.125 h²/ν = 3.53e-9 s (acoustic: 0.25 h/(c + V) = 3.9e-9 s).
constexpr double kDt = 3e-9;
constexpr int kSteps = 30;

/// The periodic length: the smallest whole number of spacings that holds 3 kernel supports [m], the support
/// rounded to float as the case reader and the cell list round it for the float solver (3 × 2 h = 9 l is
/// 2.99999… cells of float(2 h)), so that both scalars run the same case: 10 l, or 14 l for the quintic
/// spline.
template <class Kernel>
double periodicLength() {
  const double cutoff = static_cast<double>(static_cast<float>(Kernel::support * kHRatio * kL));
  int n = 1;
  while (std::floor(n * kL / cutoff) < 3.0) ++n;
  return n * kL;
}

json plate(const std::string& name, double length, double yCentre, const json& motion) {
  return {{"name", name},
          {"shape", {{"type", "box"}, {"size", {length, kPlate, length}}}},
          {"position", {0.5 * length, yCentre, 0.5 * length}},
          {"density", 3210.0},
          {"material", {{"E", 4e11}, {"nu", 0.2}}},
          {"motion", motion}};
}

/// The Couette cell for the combination C, periodic length `length` [m]; the fluid in the steady linear
/// profile (`steady`) or at rest (the start-up).
template <class C>
json couetteCase(double length, bool steady) {
  const json box = {{0.0, 0.0, 0.0}, {length, kGap, length}};
  json doc = {
      {"name", "coupled_variant"},
      {"model",
       {{"kernel", kernels::nameOf<typename C::Kernel>()},
        {"eos", kernels::nameOf<typename C::Eos>()},
        {"scalar", kernels::nameOf<typename C::Real>()},
        {"wall_coupling", kernels::nameOf<typename C::Wall>()}}},
      {"bodies",
       {plate("bottom", length, -0.5 * kPlate, "fixed"),
        plate("top", length, kGap + 0.5 * kPlate, {{"type", "prescribed"}, {"velocity", {kV, 0.0, 0.0}}})}},
      {"fluid",
       {{"density", kRho0},
        {"viscosity", kEta},
        {"eos", {{"sound_speed", kSound}, {"chi", kChi}}},
        {"spacing", kL},
        {"h_ratio", kHRatio},
        {"region", {{"box", box}}}}},
      {"domain", {{"box", box}, {"periodic", {"x", "z"}}}},
      {"time", {{"end", kSteps * kDt}, {"dt", kDt}}},
      {"output", {{"interval", kDt}, {"vtk", true}}},
      {"monitors",
       {{"p", {{"type", "total_momentum"}}},
        {"bottom", {{"type", "body_force"}, {"body", "bottom"}, {"window", 0.5}}},
        {"top", {{"type", "body_force"}, {"body", "top"}}}}}};
  if (steady)
    doc["fluid"]["initial_velocity"] = {
        {"type", "linear_shear"}, {"rate", kV / kGap}, {"component", "x"}, {"axis", "y"}, {"origin", 0.0}};
  return doc;
}

/// The band of F / (η A V / s) for a wall coupling, a two-sided tolerance for every kernel, EOS and scalar
/// (the measured values are the window means of this case, the same to 6 digits for both EOS and both
/// scalars: the x force is viscous, and the density departs from ρ0 by 1.5e-5 at most, where the two EOS
/// differ by (χ − 1)/2 · δ² = 3 δ² ≈ 7e-10 of c² ρ0). Switched off, a coupling would give ~0; counted twice,
/// ~2. A coupling added to the registry fails to compile here until it is given a band.
struct Band {
  double lo, hi;
};
template <class Wall>
constexpr Band couetteBand() {
  if constexpr (std::is_same_v<Wall, kernels::VirtualParticleWall>) {
    // The paper's scheme: its wall term misses by an amount that falls as l/s and whose sign depends on the
    // kernel (the s = 10 l study of docs/accuracy-vs-cost.md: cubic +3.75 %, quintic −1.42 %, Wendland
    // +0.98 %; so at s = 5 l about twice that). Measured here: cubic 1.0777, quintic 0.9722, Wendland 1.0315
    // (the first two still rising by 0.01 % and 0.03 % a step at the end: the slip's start-up). Upper bound
    // the coupling issue's +12 % for the paper's scheme (couette_test.cpp: +7.8 % for the cubic spline on the
    // full s = 5 l case); lower bound −6 %, twice the quintic spline's −2.8 %.
    return {0.94, 1.12};
  } else if constexpr (std::is_same_v<Wall, kernels::WallIntegral>) {
    // Ours: the coupling issue's target, 2 % at s/l >= 5 (couette_test.cpp). Measured: cubic +1.15 %,
    // quintic +0.61 %, Wendland +0.30 %.
    return {0.98, 1.02};
  } else if constexpr (std::is_same_v<Wall, kernels::DummyParticleWall>) {
    // The Stokes suite's 2 % for plates of dummy particles (stokes_test.cpp, Couette at s/l = 5 and 10).
    // Measured: cubic +0.03 %, quintic −0.08 %, Wendland −1.16 %.
    return {0.98, 1.02};
  } else {
    static_assert(sizeof(Wall) == 0, "a new wall coupling: measure its Couette band and give it here");
    return {0.0, 0.0};
  }
}

/// A run of the Couette cell and what every run must show: it ends ok after kSteps steps, summary.json names
/// the combination's own types, no output holds a non-finite number, the lattice fills the gap ((L/l)² × s/l
/// sites, none left out: the plates' faces are l/2 from the first layer) and no particle enters a plate.
struct VariantRun {
  run::RunResult result;
  std::map<std::string, std::vector<double>> series;
  double length = 0.0;  ///< periodic length L [m]
};
template <class C>
VariantRun runVariant(bool steady) {
  VariantRun out;
  out.length = periodicLength<typename C::Kernel>();
  const auto dir = freshDir();
  std::ostringstream log;
  out.result =
      run::runCase(parseInline(couetteCase<C>(out.length, steady)), run::RunOptions{dir, true, 2.0, &log});
  const run::RunResult& r = out.result;
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic << "\n" << log.str();
  EXPECT_EQ(r.summary.steps, std::uint64_t(kSteps));
  const double perSide = std::round(out.length / kL);
  EXPECT_EQ(r.summary.fluidParticles, std::uint64_t(perSide * perSide * std::round(kGap / kL)));
  EXPECT_EQ(r.summary.insideSolidsMax, 0u);
  const json summary = json::parse(readText(dir / "summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["model"]["kernel"], kernels::nameOf<typename C::Kernel>());
  EXPECT_EQ(summary["model"]["eos"], kernels::nameOf<typename C::Eos>());
  EXPECT_EQ(summary["model"]["viscosity"], kernels::nameOf<kernels::MorrisViscosity>());
  EXPECT_EQ(summary["model"]["scalar"], kernels::nameOf<typename C::Real>());
  EXPECT_EQ(summary["model"]["wall_coupling"], kernels::nameOf<typename C::Wall>());
  // summary.json, series.csv and the VTK files of the fluid and the bodies, every step.
  expectNoNonFiniteOutput(dir);
  out.series = readSeries(dir / "series.csv");
  EXPECT_EQ(out.series.at("time").size(), std::size_t(kSteps + 1));
  std::filesystem::remove_all(dir);
  return out;
}

/// The momentum balance of a run: max over the axes of |P(t_N) − P(0) + Σ_n ½ dt (F_n + F_n+1)| (F the sum of
/// both plates' forces) over the plates' gross impulse Σ_n ½ dt (|F_n| + |F_n+1|) summed over the plates (the
/// largest axis: x); and the round-off tolerance for it (see the test).
template <class C>
std::pair<double, double> momentumResidual(const VariantRun& run) {
  const auto& s = run.series;
  const std::vector<double>& t = s.at("time");
  double scale = 0.0, worst = 0.0;
  for (const char* k : {"_x", "_y", "_z"}) {
    const std::vector<double>& fb = s.at(std::string("bottom") + k);
    const std::vector<double>& ft = s.at(std::string("top") + k);
    double impulse = 0.0, gross = 0.0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      const double half = 0.5 * (t[i + 1] - t[i]);
      impulse -= half * (fb[i] + ft[i] + fb[i + 1] + ft[i + 1]);
      gross += half * (std::abs(fb[i]) + std::abs(ft[i]) + std::abs(fb[i + 1]) + std::abs(ft[i + 1]));
    }
    scale = std::max(scale, gross);
    worst = std::max(
        worst, std::abs(s.at(std::string("p") + k).back() - s.at(std::string("p") + k).front() - impulse));
  }
  const double n = double(run.result.summary.fluidParticles), mass = kRho0 * kL * kL * kL;
  const double tolerance = (kSteps * double(std::numeric_limits<typename C::Real>::epsilon()) +
                            n * std::numeric_limits<double>::epsilon()) *
                           n * mass * kV / scale;
  return {worst / scale, tolerance};
}

template <class C>
class CoupledVariants : public ::testing::Test {};
TYPED_TEST_SUITE(CoupledVariants, CoupledCases, CoupledNames);

// Momentum, in the start-up from rest (the fluid gains the top plate's drag: the net force on the fluid is
// large and falls as 1/sqrt(t)): the fluid's momentum changes by minus the plates' impulse, P(t_N) − P(0) =
// −Σ_n ½ dt (F_n + F_n+1), along x, y and z (Newton's third law through the coupling; the fluid's own pair
// forces cancel; Velocity Verlet's two half kicks), relative to the plates' gross impulse (~1e-12 kg m/s).
// Tolerance: the worst-case round-off, (K ε + N ε_d) N m V over the gross impulse: each of the 2K half kicks
// rounds each of the N particles' velocities (|v| <= V) to the solver's scalar, by at most ε/2 relative (ε
// its machine epsilon), and the momentum monitor sums N terms of at most m V in double (ε_d) at both
// ends: 1.5e-13 to 3.4e-13 (double), 4.7e-6 to 5.4e-6 (float); the fluid's pair sums, ε times their gross
// (~1e-15 and ~5e-7 of the impulse), lie within. Measured: at most 6.6e-15 (double) and 4.5e-8 (float). A
// missing or doubled reaction misses by O(1); the reactions handed to the bodies one step late (the DEM's
// force evaluation moved before the fluid's step) missed by 0.048 to 0.10 in every combination.
TYPED_TEST(CoupledVariants, TheFluidsMomentumChangesByThePlatesImpulse) {
  using C = TypeParam;
  const VariantRun run = runVariant<C>(false);
  if (run.series.at("time").size() != std::size_t(kSteps + 1)) return;
  const auto [residual, tolerance] = momentumResidual<C>(run);
  EXPECT_NEAR(residual, 0.0, tolerance);
  std::cout << CoupledNames::GetName<C>(0)
            << ": start-up momentum residual / impulse = " << std::setprecision(3) << residual
            << " (tolerance " << tolerance << ")\n";
}

// Couette, the fluid started in the steady linear profile: the fixed plate's mean x force over the last half
// of the run (15 steps) against η A V / s (paper Eq. 39), within the coupling's band (couetteBand). The
// momentum balance holds here too, to the same tolerance (measured: at most 1.5e-14, double, and 1.1e-7,
// float); it is weaker here, the two plates' forces nearly cancel (the late reactions above passed it).
TYPED_TEST(CoupledVariants, TheFixedPlateCarriesTheCouetteStress) {
  using C = TypeParam;
  const VariantRun run = runVariant<C>(true);
  if (run.series.at("time").size() != std::size_t(kSteps + 1)) return;
  double ratio = 0.0;
  for (const io::MonitorResult& m : run.result.summary.monitors)
    if (m.name == "bottom") ratio = m.mean.at(0) / (kEta * run.length * run.length * kV / kGap);
  constexpr Band band = couetteBand<typename C::Wall>();
  EXPECT_GT(ratio, band.lo);
  EXPECT_LT(ratio, band.hi);
  const auto [residual, tolerance] = momentumResidual<C>(run);
  EXPECT_NEAR(residual, 0.0, tolerance);
  std::cout << CoupledNames::GetName<C>(0) << ": F/(eta A V/s) = " << std::setprecision(7) << ratio
            << ", momentum residual / impulse = " << std::setprecision(3) << residual << " (tolerance "
            << tolerance << ")\n";
}

}  // namespace
}  // namespace demsph::verification
