// Stability at the extremes, fluid runs (issue 7, label `extremes`): `demsph run` on a periodic shear wave of
// PEG300 (ρ0 1130 kg/m³, η 0.09 Pa s, B 1e7 Pa, l = 1 µm, h = 1.5 l, λ = 24 l) pushed to the edge of each
// model parameter. Every run asserts one defined behaviour: it stays stable and decays at the analytic rate,
// or the watchdog stops it with a diagnostic naming the step, the particle and the quantity, keeping the last
// good output and writing no NaN.
//
// The reference: u_x = U sin(k y) decays as exp(−ν k² t), so E(t) = E0 exp(−2 ν k² t), ν = η/ρ0, k = 2π/λ.
// The measured decay rate −ln(E/E0)/(2t) is ν k² (1 − 1.07 %) for every run below that stays stable: the
// lattice's error at λ = 16 h (run_loop_test's ShearWaveKineticEnergyDecaysAtTwiceTheViscousRate, 0.6–1 %).
// The tolerance on the rate, ±2 %, is that test's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include "cases/case_reader.hpp"
#include "run/run_case.hpp"
#include "run/run_model.hpp"
#include "run/watchdog.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kRho0 = 1130.0, kL = 1e-6, kH = 1.5e-6;
constexpr int kNy = 24;  // λ = 24 l
constexpr double kRateTolerance = 0.02;

struct Fluid {
  double eta = 0.09;  ///< [Pa s]
  double B = 1e7;     ///< [Pa]
  double U = 1.0;     ///< shear-wave amplitude [m/s]
};

double soundSpeed(const Fluid& f) {
  return std::sqrt(f.B / kRho0);
}
double viscousLimit(const Fluid& f) {
  return 0.125 * kH * kH / (f.eta / kRho0);
}
double acousticLimit(const Fluid& f) {
  return 0.25 * kH / (soundSpeed(f) + f.U);
}
double analyticRate(const Fluid& f) {
  const double k = 2.0 * std::numbers::pi / (kNy * kL);
  return f.eta / kRho0 * k * k;
}

/// A 10 × 24 × 10 periodic box of the fluid with the shear wave, run for `end` seconds, `outputs` outputs.
json shearWave(const Fluid& f, double end, int outputs = 1) {
  const json box = {{0.0, 0.0, 0.0}, {10 * kL, kNy * kL, 10 * kL}};
  return {{"name", "extreme_shear_wave"},
          {"fluid",
           {{"density", kRho0},
            {"viscosity", f.eta},
            {"eos", {{"B", f.B}}},
            {"spacing", kL},
            {"h_ratio", 1.5},
            {"region", {{"box", box}}},
            {"initial_velocity",
             {{"type", "shear_wave"}, {"amplitude", f.U}, {"component", "x"}, {"axis", "y"}}}}},
          {"domain", {{"box", box}, {"periodic", {"x", "y", "z"}}}},
          {"time", {{"end", end}}},
          {"output", {{"interval", end / outputs}, {"vtk", true}}},
          {"monitors",
           {{"e", {{"type", "kinetic_energy"}}},
            {"rho", {{"type", "density_range"}}},
            {"m", {{"type", "max_mach"}}}}}};
}

/// Force dt = factor × `limit` for `steps` steps.
json withStep(json doc, double dt, int steps) {
  doc["time"] = {{"end", steps * dt}, {"dt", dt}, {"allow_unstable_dt", true}};
  doc["output"]["interval"] = 10 * dt;
  return doc;
}

/// before, x, after as one string (a GCC 12 -Wrestrict false positive hides in "literal" + std::to_string).
std::string text(const char* before, double x, const char* after = "") {
  std::ostringstream out;
  out << before << x << after;
  return out.str();
}

struct FluidRun {
  run::RunResult result;
  fs::path dir;
  std::string log;
};

FluidRun runDoc(const json& doc, const std::string& tag) {
  FluidRun r;
  r.dir = freshDir(tag);
  std::ostringstream log;
  r.result = run::runCase(parseInline(doc), run::RunOptions{r.dir, true, 2.0, &log});
  r.log = log.str();
  return r;
}

const io::MonitorResult& monitor(const FluidRun& r, const std::string& name) {
  for (const io::MonitorResult& m : r.result.summary.monitors)
    if (m.name == name) return m;
  throw std::runtime_error("no monitor " + name);
}

/// The measured decay rate −ln(E(t)/E0)/(2 t) over the run [1/s].
double measuredRate(const FluidRun& r, const Fluid& f) {
  const double mass = 10 * kNy * 10 * kRho0 * kL * kL * kL;
  const double e0 = 0.25 * mass * f.U * f.U;  // ½ M U² ⟨sin²⟩
  return -std::log(monitor(r, "e").final.at(0) / e0) / (2.0 * r.result.summary.simTime);
}

/// The watchdog stopped the run: a diagnostic "step N (t = .., dt = ..): particle I: density ρ kg/m^3 is
/// outside [..]" for the step after the last good one, status "unstable" in summary.json, the outputs of the
/// good steps kept, and no non-finite number in any file.
void expectCaughtByTheWatchdog(const FluidRun& r) {
  ASSERT_TRUE(r.result.unstable) << "the run was expected to blow up";
  const std::string& d = r.result.summary.diagnostic;
  const std::regex diagnostic(R"(^step ([0-9]+) \(t = [0-9.e+-]+ s, dt = [0-9.e+-]+ s\): particle [0-9]+: )"
                              R"((density [0-9.]+ kg/m\^3 is outside \[791, 1469\]|velocity|position))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(d, m, diagnostic)) << d;
  EXPECT_EQ(std::stoul(m[1].str()), r.result.summary.steps + 1);
  EXPECT_EQ(json::parse(readText(r.dir / "summary.json"))["status"], "unstable");
  EXPECT_GE(r.result.outputs, 1u);
  EXPECT_TRUE(fs::exists(r.dir / "fluid.pvd"));
  expectNoNonFiniteOutput(r.dir);
}

void expectStableAtTheAnalyticRate(const FluidRun& r, const Fluid& f) {
  ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
  EXPECT_NEAR(measuredRate(r, f) / analyticRate(f), 1.0, kRateTolerance);
}

// ---- the time step: 0.5 ×, 0.9 ×, 1.1 × and 2 × the estimated limit
// ------------------------------------------

// PEG300 at l = 1 µm is viscous-limited (0.125 h²/ν = 3.531 ns < the acoustic 3.985 ns). The integrator's
// true viscous threshold is 1.34 × that limit for the cubic spline (docs/sph-validation.md, from the lattice
// spectrum): 0.5, 0.9 and 1.1 × decay at the analytic rate over 100 limits of simulated time, at rates within
// 1e-3 of each other (the time error is second order; measured spread 1.5e-4), and 2 × is caught by the
// watchdog (measured: step 77 of 300; 3 ×: step 35).
TEST(ExtremeTimeStep, ViscousLimitIsOnTheSafeSideAndTwiceItIsCaught) {
  const Fluid f;
  const double limit = viscousLimit(f);
  ASSERT_LT(limit, acousticLimit(f));
  std::vector<double> rates;
  for (double factor : {0.5, 0.9, 1.1}) {
    SCOPED_TRACE(text("dt = ", factor, " x the viscous limit"));
    const int steps = int(std::lround(100 / factor));
    const FluidRun r = runDoc(withStep(shearWave(f, 0.0), factor * limit, steps), text("_", factor));
    expectStableAtTheAnalyticRate(r, f);
    // A forced step within the refusal margin (1.1 ×) is run without a warning.
    if (factor < 1.0) {
      EXPECT_EQ(r.log, "");
    }
    rates.push_back(measuredRate(r, f));
    fs::remove_all(r.dir);
  }
  const auto [lo, hi] = std::minmax_element(rates.begin(), rates.end());
  EXPECT_LE((*hi - *lo) / analyticRate(f), 1e-3);

  const FluidRun r = runDoc(withStep(shearWave(f, 0.0), 2.0 * limit, 300), "_2");
  expectCaughtByTheWatchdog(r);
  EXPECT_TRUE(
      contains(r.log, "inline.json: /time/dt: dt = 7.063e-09 s is 2 × the stability limit 3.531e-09 s"))
      << r.log;                            // the warning
  EXPECT_GT(r.result.summary.steps, 10u);  // it grows from round-off: not at once
  fs::remove_all(r.dir);
}

// The acoustic limit, in a fluid whose viscous limit is 8 × above it (η = 0.01 Pa s). The measured threshold
// is 1.40 × 0.25 h/c for the cubic spline (docs/sph-validation.md): 0.9 and 1.1 × stay stable for 400 steps
// (the energy decays: the run ends below its start), 2 × is caught (measured: step 337).
TEST(ExtremeTimeStep, AcousticLimitIsOnTheSafeSideAndTwiceItIsCaught) {
  const Fluid f{0.01, 1e7, 1.0};
  const double limit = acousticLimit(f);
  ASSERT_LT(8.0 * limit, viscousLimit(f));
  for (double factor : {0.9, 1.1}) {
    SCOPED_TRACE(text("dt = ", factor, " x the acoustic limit"));
    const FluidRun r = runDoc(withStep(shearWave(f, 0.0), factor * limit, 400), text("_", factor));
    expectStableAtTheAnalyticRate(r, f);
    fs::remove_all(r.dir);
  }
  const FluidRun r = runDoc(withStep(shearWave(f, 0.0), 2.0 * limit, 600), "_2");
  expectCaughtByTheWatchdog(r);
  fs::remove_all(r.dir);
}

// ---- stiffness: B large, dt shrinks with it --------------------------------------------------------------

// B from 1e7 to 1e11 Pa (c from 94 to 9407 m/s): the automatic step follows the acoustic limit 0.25 h/(c +
// max|v|) once it binds (B >= 1e9), so it lies in [0.25 h/(c + U), 0.25 h/c]; the run stays stable and decays
// at the analytic rate. Measured rates: −1.07 % (1e7), −1.05 % (1e9, 1e11).
TEST(ExtremeStiffness, TheAutomaticStepShrinksWithTheSoundSpeedAndTheRunStaysAccurate) {
  for (double B : {1e7, 1e9, 1e11}) {
    SCOPED_TRACE(text("B = ", B, ""));
    const Fluid f{0.09, B, 1.0};
    const FluidRun r = runDoc(shearWave(f, 2e-8), text("_", B));
    expectStableAtTheAnalyticRate(r, f);
    const double dt = r.result.summary.dt;
    if (acousticLimit(f) < viscousLimit(f)) {
      EXPECT_GE(dt, acousticLimit(f) * (1 - 1e-12));
      EXPECT_LE(dt, 0.25 * kH / soundSpeed(f) * (1 + 1e-12));
    } else {
      // 0.125 h²/ν by hand for PEG300 (η = 0.09 Pa s, ρ0 = 1130 kg/m³, h = 1.5 µm): 3.53125e-9 s exactly.
      EXPECT_NEAR(dt / 3.53125e-9, 1.0, 1e-12);
    }
    fs::remove_all(r.dir);
  }
}

// ---- viscosity from Re >> 1 to the viscous limit ---------------------------------------------------------

// η = 100 Pa s (ν = 0.088 m²/s): the viscous limit, 3.18 ps, binds (1250 × below the acoustic one); the
// wave decays by e^-6 in 157 steps at the analytic rate (measured −1.07 %).
TEST(ExtremeViscosity, VeryViscousFluidRunsAtTheViscousLimitAndDecaysAtTheAnalyticRate) {
  const Fluid f{100.0, 1e7, 1.0};
  const FluidRun r = runDoc(shearWave(f, 5e-10), "");
  expectStableAtTheAnalyticRate(r, f);
  // 0.125 h²/ν by hand (η = 100 Pa s, ρ0 = 1130 kg/m³, h = 1.5 µm): 0.125 × 2.25e-12 × 1130 / 100 =
  // 3.178125e-12 s, an exact decimal; the solver's rounding only (1e-12 relative).
  EXPECT_NEAR(r.result.summary.dt / 3.178125e-12, 1.0, 1e-12);
  EXPECT_NEAR(r.result.summary.dtViscous / 3.178125e-12, 1.0, 1e-12);
  fs::remove_all(r.dir);
}

// η = 1e-5 Pa s (Re = U λ / ν = 2700): over 80 steps at the automatic (acoustic) step the wave keeps its
// energy as the analytic solution does, exp(−2 ν k² t) = 0.99998, to 1e-4 (measured 1.5e-5).
TEST(ExtremeViscosity, NearlyInviscidFluidKeepsItsEnergyOverAShortRun) {
  const Fluid f{1e-5, 1e7, 1.0};
  const FluidRun r = runDoc(shearWave(f, 3e-7), "");
  ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
  const double mass = 10 * kNy * 10 * kRho0 * kL * kL * kL;
  const double expected = 0.25 * mass * std::exp(-2.0 * analyticRate(f) * r.result.summary.simTime);
  EXPECT_NEAR(monitor(r, "e").final.at(0) / expected, 1.0, 1e-4);
  EXPECT_NEAR(r.result.summary.dt / acousticLimit(f), 1.0, 0.02);  // max|v| at the end is U within 2 %
  fs::remove_all(r.dir);
}

// The same fluid over 2000 steps: this integrator amplifies undamped sound at every step size (growth ~0.3
// (ω dt)² per step, docs/sph-validation.md), and at ν this low nothing damps it. The defined behaviour is the
// watchdog's stop, not a silent blow-up (measured: step 1045, density 1.32 ρ0).
TEST(ExtremeViscosity, NearlyInviscidFluidBlowsUpOverALongRunAndIsCaught) {
  const Fluid f{1e-5, 1e7, 1.0};
  json doc = shearWave(f, 2000 * acousticLimit(f), 20);
  const FluidRun r = runDoc(doc, "");
  expectCaughtByTheWatchdog(r);
  EXPECT_GT(r.result.summary.steps, 200u);
  fs::remove_all(r.dir);
}

// ---- Mach number: from 0.01 to 0.9 -----------------------------------------------------------------------

// B set so that U/c = 0.01, 0.1, 0.5, 0.9. The wave is divergence-free, so its decay does not depend on Ma:
// it decays at the analytic rate at every Ma. The run reports max|v|/c (summary max_mach) exactly: the
// largest |sin k y| over the lattice rows y = (j + ½) l is sin(2π 5.5/24), so max_mach = 0.99144 U/c at t =
// 0; and it warns once, with the value and the Ma² density error, when Ma > 0.1. The density stays within
// 1e-4 of ρ0 (measured 5e-6 at every Ma: a lattice effect, not a compressibility one).
TEST(ExtremeMach, TheRunReportsAndWarnsTheMachNumberAndStaysAccurate) {
  const double rowMax = std::sin(2.0 * std::numbers::pi * 5.5 / kNy);
  for (double mach : {0.01, 0.1, 0.5, 0.9}) {
    SCOPED_TRACE(text("U/c = ", mach, ""));
    const Fluid f{0.09, kRho0 / (mach * mach), 1.0};
    const FluidRun r = runDoc(shearWave(f, 1e-7), text("_", mach));
    expectStableAtTheAnalyticRate(r, f);
    EXPECT_NEAR(r.result.summary.maxMach / (rowMax * mach), 1.0, 1e-9);
    const bool warned = contains(r.log, "warning: Mach number max|v|/c = ");
    EXPECT_EQ(warned, rowMax * mach > run::kMachWarning) << r.log;
    if (warned) {
      EXPECT_TRUE(contains(r.log, "its density error grows as Ma^2")) << r.log;
    }
    for (double rho : monitor(r, "rho").final) EXPECT_NEAR(rho / kRho0, 1.0, 1e-4);
    fs::remove_all(r.dir);
  }
}

// ---- coupled runs ----------------------------------------------------------------------------------------

/// couette_s10_l1 (plates of 1 µm cubes, gap 10 µm, wall_integral or virtual_particle) cut to a 9 × 9 µm
/// periodic cross-section, its top plate driven at `v` [m/s] (world), `end` [s], outputs every end/10.
json plates(const std::string& wall, const json& v, double end) {
  json doc = json::parse(readText(sourcePath("data/cases/paper/couette_s10_l1.json")));
  doc["model"]["wall_coupling"] = wall;
  for (json* box : {&doc["domain"]["box"], &doc["fluid"]["region"]["box"]}) {
    (*box)[1][0] = 9 * kL;
    (*box)[1][2] = 9 * kL;
  }
  for (json& b : doc["bodies"]) b["tile"]["counts"] = {9, 1, 9};
  doc["bodies"][1]["motion"]["velocity"] = v;
  doc["time"] = {{"end", end}};
  doc["output"] = {{"interval", end / 10}, {"vtk", true}};
  doc["monitors"] = {{"rho", {{"type", "density_range"}}}};
  return doc;
}

/// The density behind a piston driven at V into a fluid of linear EOS p = c² (ρ − ρ0) (Tait with χ = 1):
/// Rankine–Hugoniot across the front, ρ1 (U_s − V) = ρ0 U_s and p1 = ρ0 U_s V, give U_s = c sqrt(x) and
/// (x − 1)/sqrt(x) = V/c for x = ρ1/ρ0; so sqrt(x) = (M + sqrt(M² + 4))/2, M = V/c. x − 1 = M + M²/2 + ...
double pistonDensityRatio(double mach) {
  const double s = 0.5 * (mach + std::sqrt(mach * mach + 4.0));
  return s * s;
}

// A plate driven into the fluid (a piston) at Ma = V/c from 0.01 to 1. It compresses the fluid ahead of it
// to the Rankine–Hugoniot density ρ1 (pistonDensityRatio), which the watchdog's band [0.7, 1.3] ρ0 admits up
// to Ma = 0.26: Ma = 0.01, 0.1 and 0.2 run and reach ρ1 (the density maximum at 60 ns, before the front, at
// c, reaches the far plate). Measured (ρmax − ρ0)/(ρ1 − ρ0) at Ma = 0.01, 0.1, 0.2: 1.000, 0.943, 0.953 with
// wall_integral, 0.968, 0.911, 0.884 with virtual_particle: the front is still steepening, over a viscous
// length sqrt(ν t) = 2.2 µm, and the virtual particles let the fluid slip; the tolerance is −15 % … +3 %. Ma
// = 0.3 (ρ1 = 1.35 ρ0) and Ma = 1 (a plate as fast as sound: the fluid cannot get out of the way) are stopped
// by the watchdog, naming the density. Above Ma = 0.1 the run warns of the Mach number.
TEST(ExtremeCoupling, APistonCompressesTheFluidToTheShockDensityAndTooFastAPistonIsCaught) {
  const double c = std::sqrt(1e7 / kRho0);
  for (const std::string wall : {"wall_integral", "virtual_particle"}) {
    for (double mach : {0.01, 0.1, 0.2}) {
      SCOPED_TRACE(wall + text(" Ma = ", mach));
      const FluidRun r = runDoc(plates(wall, {0.0, -mach * c, 0.0}, 6e-8), "_" + wall + text("_", mach));
      ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
      const double rise = (monitor(r, "rho").final.at(1) / kRho0 - 1.0) / (pistonDensityRatio(mach) - 1.0);
      EXPECT_GE(rise, 0.85);
      EXPECT_LE(rise, 1.03);
      EXPECT_EQ(contains(r.log, "warning: Mach number"), mach >= 0.1)
          << r.log;  // the fluid at the plate overshoots V
      fs::remove_all(r.dir);
    }
    for (double mach : {0.3, 1.0}) {
      SCOPED_TRACE(wall + text(" Ma = ", mach));
      const FluidRun r = runDoc(plates(wall, {0.0, -mach * c, 0.0}, 6e-8), "_" + wall + text("_", mach));
      expectCaughtByTheWatchdog(r);
      EXPECT_TRUE(contains(r.result.summary.diagnostic, "density")) << r.result.summary.diagnostic;
      fs::remove_all(r.dir);
    }
  }
}

/// A 16 µm fully periodic box of PEG300 at rest with a free 2 µm cube of density `density` started at 5 m/s
/// along x from x = `x`; 50 ns (20 steps), outputs every 5 ns.
json grainInAPeriodicBox(const std::string& wall, double x, double density) {
  const double side = 16 * kL;
  const json box = {{0.0, 0.0, 0.0}, {side, side, side}};
  return {{"name", "periodic_grain"},
          {"model", {{"wall_coupling", wall}}},
          {"fluid",
           {{"density", kRho0},
            {"viscosity", 0.09},
            {"eos", {{"B", 1e7}}},
            {"spacing", kL},
            {"region", {{"box", box}}}}},
          {"domain", {{"box", box}, {"periodic", {"x", "y", "z"}}}},
          {"bodies",
           {{{"name", "grain"},
             {"shape", {{"type", "cube"}, {"edge", 2 * kL}}},
             {"position", {x, 8 * kL, 8 * kL}},
             {"density", density},
             {"velocity", {5.0, 0.0, 0.0}},
             {"material", {{"E", 4e11}, {"nu", 0.2}}}}}},
          {"time", {{"end", 5e-8}}},
          {"output", {{"interval", 5e-9}, {"vtk", true}}},
          {"monitors",
           {{"v", {{"type", "body_velocity"}, {"body", "grain"}}},
            {"x", {{"type", "body_position"}, {"body", "grain"}}},
            {"p", {{"type", "total_momentum"}}}}}};
}

// A grain crossing a periodic boundary: the same run translated by 8 l along x (a symmetry of the periodic
// lattice) is the oracle. The grain starts 0.01 µm before x = 16 µm (straddling the boundary, half of it seen
// through the image) and crosses it in the first 5 ns; the copy starts at 7.99 µm and stays inside. Velocity
// series equal to 1e-12 m/s (round-off of different coordinates; measured 1e-15), positions to 1e-15 m after
// unwrapping; the same particles removed at start. And the momentum of fluid + grain is conserved: the grain
// gives its 1.28e-13 kg m/s to the fluid, the sum stays put to 1e-12 relative (measured 6e-15).
TEST(ExtremeCoupling, AGrainCrossingAPeriodicBoundaryMovesAsItsTranslatedCopy) {
  for (const std::string wall : {"wall_integral", "virtual_particle"}) {
    SCOPED_TRACE(wall);
    const FluidRun inside = runDoc(grainInAPeriodicBox(wall, 7.99 * kL, 3210.0), "_in_" + wall);
    const FluidRun across = runDoc(grainInAPeriodicBox(wall, 15.99 * kL, 3210.0), "_across_" + wall);
    ASSERT_FALSE(inside.result.unstable) << inside.result.summary.diagnostic;
    ASSERT_FALSE(across.result.unstable) << across.result.summary.diagnostic;
    EXPECT_EQ(inside.log, "");
    EXPECT_EQ(inside.result.summary.removedFluidParticles, across.result.summary.removedFluidParticles);
    const auto a = readSeries(inside.dir / "series.csv"), b = readSeries(across.dir / "series.csv");
    ASSERT_EQ(a.at("time").size(), 11u);
    ASSERT_EQ(b.at("time").size(), 11u);
    EXPECT_LT(b.at("x_x").back(), 1 * kL);  // it crossed
    const double mass = 8 * kL * kL * kL * 3210.0, p0 = mass * 5.0;
    for (std::size_t i = 0; i < 11; ++i) {
      for (const std::string k : {"v_x", "v_y", "v_z"})
        EXPECT_NEAR(a.at(k)[i], b.at(k)[i], 1e-12) << k << " " << i;
      const double xb = b.at("x_x")[i] < 8 * kL ? b.at("x_x")[i] + 16 * kL : b.at("x_x")[i];
      EXPECT_NEAR(a.at("x_x")[i] + 8 * kL, xb, 1e-15) << i;
      EXPECT_NEAR((a.at("p_x")[i] + mass * a.at("v_x")[i]) / p0, 1.0, 1e-12) << i;
    }
    EXPECT_LT(a.at("v_x").back(), 0.1);  // the fluid took nearly all of it (measured 0.078 m/s)
    fs::remove_all(inside.dir);
    fs::remove_all(across.dir);
  }
}

// Light grains (the density ratio's bound). At 2.84 × ρ_fluid (SiC in PEG300) the grain above decelerates
// monotonically from 5 m/s, without a warning. Below kLightBodyRatio = 1.5 the run warns (the explicit
// coupling's added-mass instability): at 1 × it runs but goes wrong with wall_integral, at 0.1 × and 0.01 ×
// the watchdog stops it at the first step, naming the grain's speed.
TEST(ExtremeCoupling, LightGrainsAreWarnedAndTheirBlowUpIsCaught) {
  {
    const FluidRun r = runDoc(grainInAPeriodicBox("wall_integral", 7.99 * kL, 3210.0), "_sic");
    ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
    EXPECT_FALSE(contains(r.log, "added mass"));
    const auto v = readSeries(r.dir / "series.csv").at("v_x");
    for (std::size_t i = 1; i < v.size(); ++i) {
      EXPECT_LT(v[i], v[i - 1]) << i;
      EXPECT_GT(v[i], 0.0) << i;
    }
    fs::remove_all(r.dir);
  }
  {
    const FluidRun r = runDoc(grainInAPeriodicBox("wall_integral", 7.99 * kL, kRho0), "_neutral");
    EXPECT_TRUE(contains(r.log, "warning: body \"grain\": its density is 1 × the fluid's, below 1.5 ×"))
        << r.log;
    fs::remove_all(r.dir);
  }
  for (double ratio : {0.1, 0.01}) {
    SCOPED_TRACE(text("density ratio ", ratio));
    const FluidRun r =
        runDoc(grainInAPeriodicBox("wall_integral", 7.99 * kL, ratio * kRho0), text("_", ratio));
    EXPECT_TRUE(contains(r.log, "warning: body \"grain\": its density is")) << r.log;
    ASSERT_TRUE(r.result.unstable);
    EXPECT_TRUE(contains(r.result.summary.diagnostic, "step 1 (")) << r.result.summary.diagnostic;
    EXPECT_TRUE(contains(r.result.summary.diagnostic, "body \"grain\": speed"))
        << r.result.summary.diagnostic;
    expectNoNonFiniteOutput(r.dir);
    fs::remove_all(r.dir);
  }
}

}  // namespace
}  // namespace demsph::verification
