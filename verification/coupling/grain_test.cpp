// A grain in the paper's Couette flow (§5.2; data/cases/paper/icosahedron_*.json). Short variants in the
// default set: a 9 × 9 µm (fixed grain, 0.15 µs) or 16 × 16 µm (free grain, 0.1 µs) periodic cross-section
// instead of 20 × 20 and 5 µs (the fluid starts in the linear profile and the grain responds in
// m/(6πηR_t) = 22 ns).
//
//   - Momentum: the fluid's momentum changes by exactly the impulse the bodies' reactions give it (Newton's
//     third law through the coupling, and the fluid's pair forces cancel): P(t_n+1) − P(t_n) = −½ dt (F_n +
//     F_n+1) summed over every body, with Velocity Verlet's trapezoid. And the grain's share of it is its
//     drag, which only the coupling gives: within a band of the measured value, stated against Stokes' drag.
//   - The free grain, started at rest at the midplane, is carried by the flow: its momentum is the impulse of
//     the force the coupling puts on it (Newton's second law), its speed nears the midplane's 5 m/s, and it
//     spins the shear's way (switched off, the coupling would leave it at rest).
// The full cases (GrainInCouettePaper, label `paper`): the drag and torque on the fixed grain, the speed and
// spin of the free one, and the settling grain's terminal speed, each asserted in a band around demsph's
// measured value (docs/validation.md), with the Stokes value and the paper's beside it: at l = 1 µm (R/l = 2)
// demsph misses Stokes by 15–67 % (the torque and spin converge at first order in l, docs/validation.md); the
// bands pin where the method is, so that a change in either direction shows.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>

#include "cases/case_reader.hpp"
#include "coupling/icosahedron_stokes.hpp"
#include "geometry/shapes.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kEta = 0.09;         // PEG300 [Pa s]
constexpr double kU = 5.0;            // the midplane velocity [m/s]
constexpr double kShearRate = 0.5e6;  // γ̇ = 10 m/s / 20 µm [1/s]

/// Unbounded Stokes drag at the midplane speed, 6π η R_t U = 14.63 µN [N].
double stokesDrag() {
  return 6.0 * std::numbers::pi * kEta * icosahedronRadii().translational * kU;
}
/// Stokes torque on the fixed grain, 8π η R_r³ γ̇/2 = 2.93 µN µm (about −z) [N m].
double stokesTorque() {
  const double r = icosahedronRadii().rotational;
  return 8.0 * std::numbers::pi * kEta * r * r * r * 0.5 * kShearRate;
}

const io::MonitorResult& monitorOf(const run::RunResult& r, const std::string& name) {
  for (const io::MonitorResult& m : r.summary.monitors)
    if (m.name == name) return m;
  throw std::runtime_error("no monitor " + name);
}

/// The shipped case with a cross-section of `lateral` × `lateral` and the given end time.
json shortened(const std::string& name, double lateral, double end) {
  json doc = json::parse(readText(sourcePath("data/cases/paper/" + name + ".json")));
  const double l = doc["fluid"]["spacing"];
  for (json* box : {&doc["domain"]["box"], &doc["fluid"]["region"]["box"]}) {
    (*box)[1][0] = lateral;
    (*box)[1][2] = lateral;
  }
  const int n = static_cast<int>(std::lround(lateral / l));
  for (json& b : doc["bodies"]) {
    if (b.contains("tile")) {
      b["tile"]["counts"] = {n, 1, n};
    } else {
      b["position"][0] = 0.5 * lateral;
      b["position"][2] = 0.5 * lateral;
    }
  }
  doc["time"]["end"] = end;
  return doc;
}

TEST(GrainInCouette, TheFluidsMomentumChangesByTheBodiesReactions) {
  json doc = shortened("icosahedron_fixed", 9e-6, 1.5e-7);
  doc["time"]["dt"] = 3e-9;  // fixed, so that every step is an output row
  doc["output"]["interval"] = 3e-9;
  doc["monitors"] = {{"p", {{"type", "total_momentum"}}},
                     {"grain", {{"type", "body_force"}, {"body", "grain"}}},
                     {"top", {{"type", "body_force"}, {"body", "top"}}},
                     {"bottom", {{"type", "body_force"}, {"body", "bottom"}}},
                     {"grain_torque", {{"type", "body_torque"}, {"body", "grain"}, {"window", 0.5}}}};
  const cases::CaseDef def = cases::parseCase(doc, "icosahedron_fixed.json", sourcePath("data/cases/paper"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  ASSERT_FALSE(r.unstable) << r.summary.diagnostic;
  const auto s = readSeries(dir / "series.csv");
  const auto& t = s.at("time");
  ASSERT_EQ(t.size(), 51u);
  double scale = 0.0;  // the top plate's impulse along x, the largest
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    scale += 0.5 * (t[i + 1] - t[i]) * (std::abs(s.at("top_x")[i]) + std::abs(s.at("top_x")[i + 1]));
  for (const char* k : {"x", "y", "z"}) {
    const std::string c = std::string("_") + k;
    auto bodies = [&](std::size_t i) {
      return s.at("grain" + c)[i] + s.at("top" + c)[i] + s.at("bottom" + c)[i];
    };
    double impulse = 0.0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
      impulse -= 0.5 * (t[i + 1] - t[i]) * (bodies(i) + bodies(i + 1));
    const double dp = s.at("p" + c).back() - s.at("p" + c).front();
    // Tolerance: round-off of ~1e5 pair forces per step summed over 50 steps, relative to the top plate's
    // impulse (the largest): 1e-9. The series is written with 17 significant digits.
    EXPECT_NEAR(dp, impulse, 1e-9 * scale) << "component " << k;
  }
  // The balance above holds with the coupling switched off too (no force anywhere, no change of momentum).
  // What needs the coupling: the grain's drag, the mean of its x force over the last half of the run
  // (0.075 … 0.15 µs), which the fluid's momentum above carries as its reaction.
  const auto& gx = s.at("grain_x");
  double drag = 0.0;
  for (std::size_t i = gx.size() / 2; i < gx.size(); ++i) drag += gx[i];
  drag /= double(gx.size() - gx.size() / 2);
  std::cout << "fixed grain (9 µm box, 0.15 µs): drag " << drag * 1e6 << " µN = " << drag / stokesDrag()
            << " × 6πηR_tU (14.63 µN; with Faxén's walls 17.65 µN)\n";
  // Measured 0.9661 (14.14 µN): 20 % below Stokes' drag with Faxén's wall factor, 17.65 µN, which is where
  // the full case misses too (16.27 µN at 20 × 20 µm and 5 µs, docs/validation.md; in a narrow box the grain
  // and its images slow the midplane layer only over the gap's diffusion time, ~5 µs, so 0.15 µs is not yet
  // affected). Band ±5 % of the measured value: the run is deterministic, and 5 % is a change of the
  // coupling's wall term, not noise (off: 0; counted twice: ~2 ×).
  EXPECT_NEAR(drag / stokesDrag(), 0.9661, 0.05 * 0.9661);
  // And the torque that holds it from spinning, over the same half: measured 1.451 × Stokes' 2.93 µN µm
  // (about −z; the full case 1.67 ×, docs/validation.md: the torque converges at first order in l). Band
  // ±5 % of the measured value, as the drag's.
  const double torque = monitorOf(r, "grain_torque").mean.at(2);
  std::cout << "fixed grain (9 µm box, 0.15 µs): torque " << torque * 1e12
            << " µN µm = " << -torque / stokesTorque() << " × 8πηR_r³γ̇/2 (2.93 µN µm)\n";
  EXPECT_NEAR(-torque / stokesTorque(), 1.451, 0.05 * 1.451);
  fs::remove_all(dir);
}

TEST(GrainInCouette, AFreeGrainStartedAtRestIsCarriedAndSpunByTheFlow) {
  // 16 µm: a short periodic length the DEM accepts for this grain (at least twice its bounding diameter; 8 µm
  // is the least since the margin of 2 was dropped, 2026-12-22), kept at 16 µm so the measured bands stay. 33
  // steps of 3 ns (0.099 µs, 4.4 response times m/(6πηR_t) = 22 ns), a row every step.
  json doc = shortened("icosahedron_free", 16e-6, 33 * 3e-9);
  doc["time"]["dt"] = 3e-9;
  doc["output"]["interval"] = 3e-9;
  doc["monitors"]["grain_force"] = {{"type", "body_force"}, {"body", "grain"}};
  double density = 0.0;
  for (json& b : doc["bodies"])
    if (b["name"] == "grain") {
      b["velocity"] = {0.0, 0.0, 0.0};  // at rest in the moving fluid: only the coupling can move it
      density = b["density"].get<double>();
    }
  const cases::CaseDef def = cases::parseCase(doc, "icosahedron_free.json", sourcePath("data/cases/paper"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  ASSERT_FALSE(r.unstable) << r.summary.diagnostic;
  const auto s = readSeries(dir / "series.csv");
  const auto& t = s.at("time");
  ASSERT_EQ(t.size(), 34u);
  const double mass = density * geometry::shapes::icosahedron(2e-6).volume();
  // Newton's second law for the grain: its momentum is the impulse of the force the coupling puts on it,
  // m v(T) = ∫ F dt (trapezoid over the rows, Velocity Verlet's own rule).
  double impulse = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    impulse += 0.5 * (t[i + 1] - t[i]) * (s.at("grain_force_x")[i] + s.at("grain_force_x")[i + 1]);
  const double v = s.at("body_velocity_x").back();
  std::cout << "free grain from rest (16 µm box, 0.099 µs): v_x " << v << " m/s, m v " << mass * v
            << ", impulse " << impulse << ", spin " << s.at("body_angular_velocity_z").back()
            << " rad/s (window mean " << monitorOf(r, "body_angular_velocity").mean.at(2) << ")\n";
  // Measured to 7e-16 relative; tolerance 1e-12 (the series' 17 digits summed over 33 rows). Off: both 0,
  // which the speed below excludes.
  EXPECT_NEAR(mass * v, impulse, 1e-12 * mass * kU);
  // Its speed: quasi-steady Stokes relaxation would give U (1 − exp(−T/τ)) = 4.94 m/s at T = 4.4 τ; the
  // fluid next to the grain is slowed by it as well and recovers over the gap's diffusion time, so the grain
  // lags more (the shipped case: 4.93 m/s at 0.25 µs, docs/validation.md). Measured 4.9065 m/s. Band
  // ±0.02 m/s: U − v = 0.093 m/s falls as exp(−T/τ), so a 5 % change of the drag (of 1/τ) moves v by
  // 0.093 × 4.4 × 0.05 = 0.02 m/s. Off: 0.
  EXPECT_NEAR(v, 4.9065, 0.02);
  // Its spin: the shear's way (−z), measured −3.598e5 rad/s at the end against Stokes' −γ̇/2 = −2.5e5
  // (1.43 × in the shipped case at 5 µs: docs/validation.md). Band ±10 % of the measured value: the spin is
  // still settling in (its response time 0.2618 m a² / (8πηR_r³) = 6.4 ns, but the fluid around it spins up
  // more slowly), and 10 % is the suite's target.
  EXPECT_NEAR(s.at("body_angular_velocity_z").back(), -3.598e5, 0.1 * 3.598e5);
  // No drift across the gap or spanwise: below 2 % of 5 m/s.
  EXPECT_NEAR(s.at("body_velocity_y").back(), 0.0, 0.1);
  EXPECT_NEAR(s.at("body_velocity_z").back(), 0.0, 0.1);
  EXPECT_EQ(r.summary.insideSolidsMax, 0u);
  fs::remove_all(dir);
}

// ---- the full cases of the paper (label `paper`) -------------------------------------------------------

/// The shipped case `name` run to its end (5 µs for the icosahedron in Couette flow, 4 µs for the settling
/// grain).
run::RunResult runShipped(const std::string& name) {
  const json doc = json::parse(readText(sourcePath("data/cases/paper/" + name + ".json")));
  const cases::CaseDef def = cases::parseCase(doc, name + ".json", sourcePath("data/cases/paper"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  run::RunResult r = run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic;
  EXPECT_EQ(r.summary.insideSolidsMax, 0u);
  fs::remove_all(dir);
  return r;
}

// Paper §5.2, the grain held fixed in the Couette cell (20 × 20 µm, l = 1 µm, `virtual_particle`, 5 µs, means
// over the last 2.5 µs). Drag: Stokes 6πηR_tU = 14.63 µN, with Faxén's walls 17.65 µN (±5 %); the paper
// quotes none. Torque: Stokes 8πηR_r³γ̇/2 = 2.93 µN µm about −z; the paper's Eq. 41 gives 5.86 (2 × too high).
// demsph measured (docs/validation.md): drag 16.265 µN (−7.8 % against 17.65), torque −4.894 µN µm (1.67 ×
// Stokes: first order in l, −6.89, −4.89, −3.81 at l = 2, 1, 0.5 µm). The bands pin these: ±3 % (the run is
// deterministic; 3 % is about the change one halving of l makes to the drag, a fifth of the torque's).
TEST(GrainInCouettePaper, TheFixedGrainsDragAndTorque) {
  const run::RunResult r = runShipped("icosahedron_fixed");
  const double drag = monitorOf(r, "body_force").mean.at(0), torque = monitorOf(r, "body_torque").mean.at(2);
  std::cout << "paper §5.2 fixed grain: drag " << drag * 1e6
            << " µN (Stokes 14.63, with walls 17.65; paper: none), torque " << torque * 1e12
            << " µN µm (Stokes −2.93, paper Eq. 41 −5.86) = " << -torque / stokesTorque() << " × Stokes\n";
  EXPECT_NEAR(drag, 16.265e-6, 0.03 * 16.265e-6);
  EXPECT_NEAR(torque, -4.894e-12, 0.03 * 4.894e-12);
}

// Paper §5.2–5.3, the free grain (Figs. 15–16): speed 5.0 m/s (symmetry; the paper's too), spin −γ̇/2 =
// −0.25 µs⁻¹ (Stokes; the paper's Fig. 16 expects −γ̇ = −0.5 µs⁻¹). demsph measured: 4.9977 m/s (−0.05 %;
// docs/validation.md's 4.992 is the paper's `morris` torque), spin −0.3938 µs⁻¹ with the default
// `symmetric_stress` torque (1.58 × Stokes, docs/validation.md; −0.546 with the paper's `morris` torque).
// Bands: the speed within 2 % of 5 m/s (the suite's target, met) and within 0.005 m/s of the measured value
// (twice its gap to 5 m/s), the spin ±5 % of the measured value (a change of the torque term or of the wall
// coupling moves it by more: the two torque forms differ by 39 %).
TEST(GrainInCouettePaper, TheFreeGrainsSpeedAndSpin) {
  const run::RunResult r = runShipped("icosahedron_free");
  const double v = monitorOf(r, "body_velocity").mean.at(0),
               spin = monitorOf(r, "body_angular_velocity").mean.at(2);
  std::cout << "paper §5.2 free grain: speed " << v << " m/s (Stokes and paper 5.0), spin " << spin * 1e-6
            << " 1/µs (Stokes −0.25, paper Fig. 16 −0.5) = " << spin / (-0.5 * kShearRate) << " × Stokes\n";
  EXPECT_NEAR(v, kU, 0.02 * kU);
  EXPECT_NEAR(v, 4.9977, 0.005);
  EXPECT_NEAR(spin, -0.3938e6, 0.05 * 0.3938e6);
}

// The settling grain (beyond the paper; docs/validation.md "Settling grain"): a WC icosahedron in a 16 × 16
// µm periodic column, its terminal speed averaged over 2 … 4 µs. Reference: Stokes 2(ρ_s − ρ_f) g R_t²/(9η) =
// 1.00 m/s × Hasimoto's array factor 0.700 = 0.700 m/s (the case's monitor). demsph measured 0.534 m/s (−24
// %: the lid 8 µm above, about +12 % drag, and the coupling's drag; measured again here: 0.5340). Band ±3 %
// of the measured value, about the spread of the velocity over the averaging window (0.52 … 0.54 m/s).
TEST(GrainInCouettePaper, TheSettlingGrainsTerminalSpeed) {
  const run::RunResult r = runShipped("settling_icosahedron");
  const io::MonitorResult& m = monitorOf(r, "grain_velocity");
  std::cout << "settling grain: v_y " << m.mean.at(1) << " m/s (Stokes × Hasimoto " << m.reference.at(1)
            << ")\n";
  EXPECT_NEAR(m.reference.at(1), -0.7004, 1e-4);  // the case's reference, as documented
  EXPECT_NEAR(m.mean.at(1), -0.5340, 0.03 * 0.5340);
}

}  // namespace
}  // namespace demsph::verification
