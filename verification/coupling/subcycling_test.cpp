// The DEM sub-cycled inside the fluid's step (time.dem_subcycling, run_coupled_impl.hpp) against the same
// run with one step for both (the DEM's contact limit t_c/50 for the fluid too). The scene: a free cube of
// edge 2 µm (E 1e10 Pa: t_c/50 ≈ 6e-11 s, so about 60 sub-steps per fluid step of 3.5e-9 s) just above a
// fixed plate of 9 × 9 cubes under PEG300 (a fixed lid on top, periodic x and z), close enough that the DEM's
// broad phase has candidate pairs from the start (bounding spheres overlapping) so that the sub-cycling is
// on.
//
//   translating  the cube started at 1 m/s along x, parallel to the plate, slowed by the fluid. The
//                sub-cycled run holds the coupling force over a fluid step (zero-order hold): its velocity
//                lags the trapezoid's by (dt − h)/2 × (F(T) − F(0))/m over the run (the per-step errors
//                telescope; header of run_coupled_impl.hpp), with F the fluid force. The two runs must
//                agree within that lag, taken from the unsub-cycled run's own F, times 2 for the fluid's own
//                time-stepping at the two steps (both second order in time) and the hold's feedback on F.
//   colliding    the cube started at 10 m/s towards the plate, 20 nm above it: it hits, and leaves. Its
//                rebound speed over its impact speed (the restitution) is the DEM's contact, integrated at
//                the same sub-step h ≤ t_c/50 in both runs; they differ by the fluid force's hold over the
//                contact, whose impulse on the cube is at most (dt / 2) max|ΔF| per fluid step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "cases/case_reader.hpp"
#include "run/run_case.hpp"
#include "run/run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kL = 1e-6;                                 // fluid spacing and plate tile edge [m]
constexpr double kEdge = 2e-6;                              // the free cube's edge [m]
constexpr double kDensity = 3210.0;                         // [kg/m³]
constexpr double kMass = kDensity * kEdge * kEdge * kEdge;  // 2.568e-14 kg

/// The scene: the cube's lower face `gap` above the plate, velocity `v`; sub-cycled or not.
json scene(double gap, const json& v, bool subcycled, double end, double interval) {
  const double lx = 9 * kL, ly = 10 * kL;
  const json material = {{"E", 1e10}, {"nu", 0.2}};
  return {{"name", "subcycling"},
          {"bodies",
           {{{"name", "plate"},
             {"shape", {{"type", "cube"}, {"edge", kL}}},
             {"position", {0.5 * kL, 0.5 * kL, 0.5 * kL}},
             {"density", kDensity},
             {"material", material},
             {"motion", "fixed"},
             {"tile", {{"counts", {9, 1, 9}}, {"pitch", {kL, kL, kL}}}}},
            {{"name", "lid"},
             {"shape", {{"type", "cube"}, {"edge", kL}}},
             {"position", {0.5 * kL, ly - 0.5 * kL, 0.5 * kL}},
             {"density", kDensity},
             {"material", material},
             {"motion", "fixed"},
             {"tile", {{"counts", {9, 1, 9}}, {"pitch", {kL, kL, kL}}}}},
            {{"name", "grain"},
             {"shape", {{"type", "cube"}, {"edge", kEdge}}},
             {"position", {0.5 * lx, kL + gap + 0.5 * kEdge, 0.5 * lx}},
             {"velocity", v},
             {"density", kDensity},
             {"material", material}}}},
          {"model", {{"wall_coupling", "virtual_particle"}}},
          {"fluid",
           {{"density", 1130.0},
            {"viscosity", 0.09},
            {"eos", {{"B", 1e7}}},
            {"spacing", kL},
            {"region", {{"box", {{0.0, kL, 0.0}, {lx, ly - kL, lx}}}}}}},
          {"domain", {{"box", {{0.0, 0.0, 0.0}, {lx, ly, lx}}}, {"periodic", {"x", "z"}}}},
          {"time", {{"end", end}, {"dem_subcycling", subcycled}}},
          {"output", {{"interval", interval}, {"vtk", false}}},
          {"monitors",
           {{"v", {{"type", "body_velocity"}, {"body", "grain"}}},
            {"f", {{"type", "body_force"}, {"body", "grain"}}},
            {"contacts", {{"type", "contact_count"}}}}}};
}

struct SceneRun {
  run::RunResult result;
  std::map<std::string, std::vector<double>> series;
};

SceneRun runScene(const json& doc, const std::string& tag) {
  const cases::CaseDef def = cases::parseCase(doc, "subcycling.json", ".");
  const fs::path dir = freshDir(tag);
  std::ostringstream log;
  SceneRun r{run::runCase(def, run::RunOptions{dir, true, 2.0, &log}), {}};
  EXPECT_FALSE(r.result.unstable) << tag << ": " << r.result.summary.diagnostic;
  r.series = readSeries(dir / "series.csv");
  return r;
}

TEST(DemSubcycling, ATranslatingGrainAgreesWithOneStepWithinTheHeldForcesLag) {
  const double end = 4e-8;
  const json v0 = {1.0, 0.0, 0.0};
  const SceneRun sub = runScene(scene(0.4 * kL, v0, true, end, 2e-9), "_sub");
  const SceneRun one = runScene(scene(0.4 * kL, v0, false, end, 2e-9), "_one");
  const io::RunSummary& s = sub.result.summary;
  // The sub-cycled run took the fluid's step, never above its viscous limit 0.125 h²/ν (constant), and
  // ceil(dt / (t_c/50)) sub-steps in it while the broad phase had a pair: at most ceil(viscous / h), and more
  // than 20 (that is the point); the other run took the DEM's step, t_c/50, throughout.
  ASSERT_TRUE(s.demSubcycling);
  const double h = s.dtContact, dtMax = s.dtViscous;
  EXPECT_LE(s.demSubstepsMax, std::uint64_t(std::ceil(dtMax / h)));
  EXPECT_GT(s.demSubstepsMax, 20u);
  EXPECT_LE(one.result.summary.dt, h * (1.0 + 1e-12));
  EXPECT_GT(one.result.summary.steps, 20 * s.steps);
  const auto& vs = sub.series.at("v_x");
  const auto& vo = one.series.at("v_x");
  const auto& fo = one.series.at("f_x");
  ASSERT_EQ(vs.size(), vo.size());
  // Physics first: the fluid slows the grain, from 1 m/s to below 0.1 m/s in 40 ns: its Stokes relaxation
  // m/(6πηR) ≈ 12 ns (R ≈ 1.24 µm, the cube's; the plate only adds drag) leaves e^(−40/12) = 0.04 of its
  // speed, and the fluid it sets moving takes at most its momentum share m/(m + M_fluid) = 0.034 of it. And
  // not past rest (overdamped).
  EXPECT_LT(vo.back(), 0.1);
  EXPECT_GT(vo.back(), 0.0);
  // The lag bound, from the unsub-cycled run's force at the start and at each output, with dt − h ≤ (n_max −
  // 1) h (n_max the most sub-steps in one fluid step).
  double worst = 0.0, ratio = 0.0;
  for (std::size_t i = 1; i < vs.size(); ++i) {
    const double lag = 0.5 * double(s.demSubstepsMax - 1) * h * std::abs(fo[i] - fo.front()) / kMass;
    const double diff = std::abs(vs[i] - vo[i]);
    worst = std::max(worst, diff);
    ratio = std::max(ratio, diff / (2.0 * lag));
    EXPECT_LE(diff, 2.0 * lag) << "output " << i;
  }
  std::cout << "translating grain: v(T) = " << vo.back() << " m/s (one step), " << vs.back()
            << " m/s (sub-cycled, " << s.demSubstepsMax << " sub-steps); largest difference " << worst
            << " m/s, " << ratio << " of the bound\n";
}

TEST(DemSubcycling, ACollisionInTheFluidRestitutesAsWithOneStep) {
  const double end = 2e-8;
  const json v0 = {0.0, -10.0, 0.0};
  const SceneRun sub = runScene(scene(0.02 * kL, v0, true, end, 1e-9), "_sub");
  const SceneRun one = runScene(scene(0.02 * kL, v0, false, end, 1e-9), "_one");
  // The restitution from the grain's velocity: its impact speed (the most negative v_y before the first
  // contact) and its rebound (the largest v_y after), sampled every 1 ns (the contact lasts t_c ≈ 3 ns; both
  // runs at the same times); and the fluid force on it just before the contact and just after it (no contact:
  // body_force is the fluid's alone).
  struct Bounce {
    double impact = 0.0, rebound = 0.0, fluidBefore = 0.0, fluidAfter = 0.0;
    double restitution() const { return -rebound / impact; }
  };
  auto bounce = [](const SceneRun& r) {
    const auto& vy = r.series.at("v_y");
    const auto& c = r.series.at("contacts");
    const auto& fy = r.series.at("f_y");
    Bounce b;
    std::size_t first = vy.size(), last = 0;
    for (std::size_t i = 0; i < vy.size(); ++i)
      if (c[i] > 0) {
        first = std::min(first, i);
        last = i;
      }
    EXPECT_LT(first, vy.size()) << "no contact";
    EXPECT_LT(last + 1, vy.size()) << "still in contact at the end";
    if (first >= vy.size() || first == 0 || last + 1 >= vy.size()) return b;
    for (std::size_t i = 0; i < first; ++i) b.impact = std::min(b.impact, vy[i]);
    for (std::size_t i = first; i < vy.size(); ++i) b.rebound = std::max(b.rebound, vy[i]);
    b.fluidBefore = fy[first - 1];
    b.fluidAfter = fy[last + 1];
    return b;
  };
  const Bounce bs = bounce(sub), bo = bounce(one);
  ASSERT_LT(bo.impact, 0.0);
  ASSERT_LT(bs.impact, 0.0);
  const io::RunSummary& s = sub.result.summary;
  EXPECT_GE(s.demSubstepsMax, 10u);  // the fluid's force limit shortens its step at the impact
  // The fluid's hold: over the contact the fluid force changes by ΔF = F_after − F_before, and the sub-cycled
  // run gives the grain up to (dt − h)/2 |ΔF| less or more of it (header of run_coupled_impl.hpp), with
  // dt − h ≤ (n_max − 1) h (n_max the most sub-steps in a fluid step); on the restitution that is
  // (dt − h)/2 |ΔF| / (m |v_impact|), times 2 as in the test above for the fluid's own steps and the hold's
  // feedback (measured: 0.002 against a bound of 0.15; without the held reactions in the sub-steps the
  // fluid's whole impulse over the contact, ~t_c |F| / (m v) = 0.2 of e at most, would be missing).
  const double h = s.dtContact;
  const double bound = 2.0 * 0.5 * double(s.demSubstepsMax - 1) * h *
                       std::abs(bo.fluidAfter - bo.fluidBefore) / (kMass * std::abs(bo.impact));
  std::cout << "collision: impact " << bo.impact << " / " << bs.impact << " m/s, restitution "
            << bo.restitution() << " (one step) / " << bs.restitution() << " (sub-cycled, "
            << s.demSubstepsMax << " sub-steps); the fluid force " << bo.fluidBefore << " N before, "
            << bo.fluidAfter << " N after; bound on the difference " << bound << "\n";
  // The DEM's contact is undamped (damping 0): the DEM alone rebounds at e = 1 (within 2.5e-4, docs/dem.md);
  // here the fluid takes a third of the speed in the 20 ns of the run.
  EXPECT_GT(bo.restitution(), 0.3);
  EXPECT_LT(bo.restitution(), 1.0);
  EXPECT_NEAR(bs.restitution(), bo.restitution(), bound);
}

// The key is read with the case format's errors (file, JSON path, what was expected, what was found), is only
// for a case with a fluid and bodies, and the DEM's sub-step is checked at t = 0 as a DEM step is: a
// safety_factor of 2 makes it 2 × t_c/50, above the 1.1 × margin, and is refused at /time/safety_factor.
TEST(DemSubcycling, TheKeyIsCheckedAndTheSubStepIsRefusedAboveTheDemLimit) {
  json doc = scene(0.4 * kL, json{1.0, 0.0, 0.0}, true, 1e-9, 1e-9);
  doc["time"]["dem_subcycling"] = "yes";
  std::string e = caseErrorOf(doc);
  EXPECT_TRUE(contains(e, "inline.json: /time/dem_subcycling: expected true or false")) << e;
  json fluidOnly = periodicFluidCase(9, 9, 9, 1e-9);
  fluidOnly["time"]["dem_subcycling"] = true;
  e = caseErrorOf(fluidOnly);
  EXPECT_TRUE(contains(e,
                       "inline.json: /time/dem_subcycling: true sub-cycles the DEM inside the fluid's step, "
                       "and this case has no bodies"))
      << e;
  fluidOnly["time"]["dem_subcycling"] = false;  // false is what absent means: accepted
  EXPECT_NO_THROW(parseInline(fluidOnly));
  // With allow_unstable_dt both checks only warn, so each says its own (the fluid's step is 2 × its limit
  // too).
  doc = scene(0.4 * kL, json{1.0, 0.0, 0.0}, true, 1e-10, 1e-10);
  doc["time"]["safety_factor"] = 2.0;
  doc["time"]["allow_unstable_dt"] = true;
  const cases::CaseDef def = cases::parseCase(doc, "subcycling.json", ".");
  std::ostringstream log;
  run::runCase(def, run::RunOptions{freshDir(), true, 2.0, &log});
  EXPECT_TRUE(contains(log.str(),
                       "subcycling.json: /time/safety_factor: the automatic step safety_factor × "
                       "limit"))
      << log.str();
  EXPECT_TRUE(contains(log.str(), "× the DEM contact limit")) << log.str();
  EXPECT_TRUE(contains(log.str(), "the DEM sub-step of time.dem_subcycling")) << log.str();
  // Without it, refused (by the first check to see it, the fluid's; the DEM's would say the same path).
  doc["time"].erase("allow_unstable_dt");
  e = "";
  try {
    run::runCase(cases::parseCase(doc, "subcycling.json", "."),
                 run::RunOptions{freshDir("_refused"), true, 2.0, &log});
  } catch (const cases::CaseError& err) {
    e = err.what();
  }
  EXPECT_TRUE(contains(e, "subcycling.json: /time/safety_factor: ")) << e;
}

}  // namespace
}  // namespace demsph::verification
