// The DEM at its extremes (issue 7), run in-process through `run` (run::runCase on inline case documents):
// each case either stays stable and accurate against an independent value, or stops with the watchdog's
// diagnostic naming the step, the body and the quantity, and never writes NaN or inf.
//
// The impacts are a free true sphere (R = 1 mm, 2500 kg/m³, ν = 0.3, no friction, e = 1) shot head-on at a
// fixed equal sphere: m* = m (a fixed body is infinitely heavy), R* = R/2, and for hertz_liggghts the law is
// exactly Hertz's F = (4/3) E* sqrt(R*) δ^{3/2} at any depth, so the closed form of Johnson (1985, §11.4;
// verification/analytic/collision.hpp, hertzImpact) is the independent value; for generalized_hertz (the lens
// volume) it is the Dormand–Prince oracle collide() of the same law. The automatic step is t_c(m/2, R/2,
// v)/50 (DemSolver::contactTimeStep: the reduced values of two equal free bodies), so the impact on the fixed
// sphere, t_c(m, R/2, v) = 4^{1/5} times longer, takes 50 · 4^{1/5} = 65.98 steps at any E and v (Hertz is
// self-similar): t_c ∝ (m²/(R* E*² v))^{1/5}, so dt ∝ E^{-2/5} v^{-1/5}.
//
// Tolerances used below (dt/t_c = 1/66 at the automatic step):
// - Contact duration, counted in steps (the trapezoidal mean of contact_count over the run × its length, or
//   the rows of a per-step series): the contact begins and ends between steps, so the count is within one
//   step of the true duration; plus Verlet's O((dt/t_c)²) ~ 2e-4 t_c: 1.5 dt (as
//   verification/dem/sphere_test.cpp).
// - Rebound speed, undamped: velocity Verlet is symplectic and time-reversible; its energy error is bounded,
//   O((ω dt)²) with ω ~ π/t_c, and returns close to zero when the force does; the bound used is
//   (π dt/t_c)² (2.3e-3 at the automatic step; measured 1e-5 or less, see the tests).
// - Peak force, sampled at the steps: the top of a smooth maximum sampled within dt/2, (π dt/t_c)²/8
//   (2.8e-4), plus Verlet's O((π dt/t_c)²) error of the trajectory: (π dt/t_c)² in all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include "analytic/collision.hpp"
#include "cases/case_reader.hpp"
#include "io/vtk.hpp"
#include "kernels/registry.hpp"
#include "run/run_case.hpp"
#include "run/scene.hpp"
#include "run/watchdog.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kR = 1e-3, kRho = 2500.0, kNu = 0.3;

double ballMass() {
  return kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
}
double contactModulus(double E) {
  return E / (2.0 * (1.0 - kNu * kNu));
}

/// Hertz for the ball on the fixed sphere: m* = m, R* = R/2.
analytic::HertzImpact hertzOnAnvil(double E, double v) {
  return analytic::hertzImpact(contactModulus(E), 0.5 * kR, ballMass(), v);
}

/// The automatic limit by hand: 2.8683 (m_h²/(r_h E*² v))^{1/5} / 50 with m_h = m/2, r_h = R/2 (docs/dem.md,
/// "Time step").
double limitByHand(double E, double v) {
  const double m = 0.5 * ballMass(), r = 0.5 * kR, Es = contactModulus(E);
  return 2.8683 * std::pow(m * m / (r * Es * Es * v), 0.2) / 50.0;
}

/// The ball ("ball", free) at x = −(2R + gap) moving at +v towards the fixed "anvil" at the origin. The gap
/// is 0.37 δmax (Hertz): not a whole number of steps' travel, so the first contact does not fall on δ = 0 up
/// to round-off. One output at `end`; monitors: the ball's velocity, position and force, the contact count
/// (mean over the whole run).
json sphereOnAnvil(double E, double v, const std::string& law, double end) {
  const json material = {{"E", E}, {"nu", kNu}};
  const double gap = 0.37 * hertzOnAnvil(E, v).maxDepth;
  return {{"name", "sphere_on_anvil"},
          {"bodies",
           {{{"name", "ball"},
             {"shape", {{"type", "sphere"}, {"radius", kR}}},
             {"position", {-(2.0 * kR + gap), 0.0, 0.0}},
             {"density", kRho},
             {"velocity", {v, 0.0, 0.0}},
             {"material", material}},
            {{"name", "anvil"},
             {"shape", {{"type", "sphere"}, {"radius", kR}}},
             {"density", kRho},
             {"material", material},
             {"motion", "fixed"}}}},
          {"model", {{"normal_law", law}, {"friction", "none"}}},
          {"time", {{"end", end}}},
          {"output", {{"interval", end}, {"vtk", false}}},
          {"monitors",
           {{"v", {{"type", "body_velocity"}, {"body", "ball"}}},
            {"x", {{"type", "body_position"}, {"body", "ball"}}},
            {"f", {{"type", "body_force"}, {"body", "ball"}}},
            {"n", {{"type", "contact_count"}, {"window", 1.0}}}}}};
}

/// The time to reach the anvil plus 1.5 Hertz contact times.
double impactEnd(double E, double v) {
  const analytic::HertzImpact h = hertzOnAnvil(E, v);
  return 0.37 * h.maxDepth / v + 1.5 * h.contactTime;
}

struct CaseRun {
  run::RunResult result;
  std::map<std::string, io::MonitorResult> m;
  std::string log;
  fs::path dir;
  /// series.csv, when written every step.
  std::map<std::string, std::vector<double>> series() const { return readSeries(dir / "series.csv"); }
};

CaseRun runDoc(const json& doc, const std::string& tag) {
  CaseRun r;
  r.dir = freshDir(tag);
  std::ostringstream log;
  r.result = run::runCase(parseInline(doc), run::RunOptions{r.dir, true, 2.0, &log});
  r.log = log.str();
  for (const io::MonitorResult& x : r.result.summary.monitors) r.m[x.name] = x;
  return r;
}

/// The same case at a forced step dt with an output every step (the automatic run's step sequence, without
/// the shortened last step).
json everyStep(json doc, double dt) {
  const double end = doc["time"]["end"].get<double>();
  const double steps = std::ceil(end / dt);
  doc["time"] = {{"end", steps * dt}, {"dt", dt}, {"allow_unstable_dt", true}};
  doc["output"] = {{"interval", dt}, {"vtk", false}};
  return doc;
}

/// What a per-step series says about the contact: duration (rows in contact × dt), peak force, max depth.
struct Measured {
  double duration = 0.0, peakForce = 0.0, maxDepth = 0.0;
};
Measured measure(const std::map<std::string, std::vector<double>>& s, double dt) {
  Measured out;
  for (std::size_t i = 0; i < s.at("n").size(); ++i) {
    if (s.at("n")[i] > 0.0) out.duration += dt;
    out.peakForce = std::max(out.peakForce, std::abs(s.at("f_x")[i]));
    out.maxDepth = std::max(out.maxDepth, 2.0 * kR - std::abs(s.at("x_x")[i]));
  }
  return out;
}

void report(const std::string& what) {
  std::printf("[ measured ] %s\n", what.c_str());
}
std::string num(double x) {
  std::ostringstream out;
  out.precision(4);
  out << x;
  return out.str();
}

// ---- very stiff materials
// -----------------------------------------------------------------------------------

TEST(DemExtremesStiffness, TheAutomaticStepShrinksAsTheHertzContactTimeAndTheImpactStaysElastic) {
  // E from 1e9 to 1e14 Pa at 1 m/s (δmax/R from 1.5e-2 to 1.5e-4... 3.6e-4): the automatic step follows
  // t_c ∝ E*^{-2/5} exactly (the closed form, to round-off: 1e-12), the impact lasts t_c(m, R/2, v) of Hertz
  // (1.5 dt) and the ball rebounds at −v ((π dt/t_c)²): see the file comment.
  const double v = 1.0;
  double dt0 = 0.0;
  for (const double E : {1e9, 1e12, 1e14}) {
    SCOPED_TRACE(E);
    const CaseRun r =
        runDoc(sphereOnAnvil(E, v, "hertz_liggghts", impactEnd(E, v)), num(E).insert(0, 1, '_'));
    ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
    EXPECT_EQ(r.log, "");  // no warning
    const double dt = r.result.summary.dt;
    EXPECT_NEAR(dt, limitByHand(E, v), 1e-12 * dt);
    if (E == 1e9) dt0 = dt;
    EXPECT_NEAR(dt / dt0, std::pow(E / 1e9, -0.4), 1e-12 * dt / dt0);
    const analytic::HertzImpact h = hertzOnAnvil(E, v);
    const double duration = r.m.at("n").mean[0] * r.result.summary.simTime;
    EXPECT_NEAR(duration, h.contactTime, 1.5 * dt);
    const double bound = std::pow(std::numbers::pi * dt / h.contactTime, 2);
    EXPECT_NEAR(r.m.at("v").final[0], -v, bound * v);
    EXPECT_EQ(r.m.at("n").final[0], 0.0);  // the contact is over
    report("E = " + num(E) + " Pa: dt = " + num(dt) + " s (dt/dt(1e9) = " + num(dt / dt0) +
           ", E^-2/5: " + num(std::pow(E / 1e9, -0.4)) + "), t_c/dt = " + num(h.contactTime / dt) +
           ", duration/t_c − 1 = " + num(duration / h.contactTime - 1) +
           ", rebound/v + 1 = " + num(r.m.at("v").final[0] / v + 1) + ", δmax/R = " + num(h.maxDepth / kR));
    fs::remove_all(r.dir);
  }
}

// ---- fast impacts and deep overlaps ---------------------------------------------------------------------

TEST(DemExtremesSpeed, FastImpactsAreHertzAtTheAutomaticStepUpToAnOverlapOfOneAndAHalfRadii) {
  // E = 1e8 Pa at 0.1, 10 and 100 m/s under hertz_liggghts: δmax/R = 0.0058, 0.23, 1.45. The law is δ^{3/2}
  // at any depth (it is the law, not Hertz's theory, that is checked at 100 m/s: Hertz assumes δ ≪ R), so
  // Hertz's closed form is exact for it: duration (1.5 dt), peak force and maximum depth ((π dt/t_c)²),
  // rebound ((π dt/t_c)²). Above δ = 0.1 R (run::kDeepOverlapWarning) the run warns once that the laws
  // assume small overlaps: at 10 and 100 m/s, not at 0.1 m/s.
  const double E = 1e8;
  for (const double v : {0.1, 10.0, 100.0}) {
    SCOPED_TRACE(v);
    const json doc = sphereOnAnvil(E, v, "hertz_liggghts", impactEnd(E, v));
    const CaseRun automatic = runDoc(doc, "_auto");
    ASSERT_FALSE(automatic.result.unstable) << automatic.result.summary.diagnostic;
    const bool deep = hertzOnAnvil(E, v).maxDepth > run::kDeepOverlapWarning * kR;
    EXPECT_EQ(automatic.log.empty(), !deep) << automatic.log;
    if (deep) {
      EXPECT_TRUE(contains(automatic.log, "demsph: warning: bodies \"ball\" and \"anvil\" overlap by d = "))
          << automatic.log;
    }
    const double dt = automatic.result.summary.dt;
    EXPECT_NEAR(dt, limitByHand(E, v), 1e-12 * dt);
    const analytic::HertzImpact h = hertzOnAnvil(E, v);
    const double bound = std::pow(std::numbers::pi * dt / h.contactTime, 2);
    EXPECT_NEAR(automatic.m.at("v").final[0], -v, bound * v);
    const CaseRun steps = runDoc(everyStep(doc, dt), "_steps");
    ASSERT_FALSE(steps.result.unstable) << steps.result.summary.diagnostic;
    const Measured got = measure(steps.series(), dt);
    EXPECT_NEAR(got.duration, h.contactTime, 1.5 * dt);
    EXPECT_NEAR(got.peakForce, h.peakForce, bound * h.peakForce);
    EXPECT_NEAR(got.maxDepth, h.maxDepth, bound * h.maxDepth);
    EXPECT_NEAR(steps.m.at("v").final[0], -v, bound * v);
    expectNoNonFiniteOutput(steps.dir);
    report("v = " + num(v) + " m/s: δmax/R = " + num(h.maxDepth / kR) +
           ", rebound/v + 1 = " + num(automatic.m.at("v").final[0] / v + 1) +
           ", peak/Hertz − 1 = " + num(got.peakForce / h.peakForce - 1) +
           ", depth/Hertz − 1 = " + num(got.maxDepth / h.maxDepth - 1) + ", duration/t_c − 1 = " +
           num(got.duration / h.contactTime - 1) + " (bound (π dt/t_c)² = " + num(bound) + ")");
    fs::remove_all(automatic.dir);
    fs::remove_all(steps.dir);
  }
}

TEST(DemExtremesDeepOverlap, TheGeneralizedHertzLensLawFollowsItsOracleBeyondTheRadiusWithAWarning) {
  // generalized_hertz on the exact lens, E = 1e8 Pa, at 10, 30 and 100 m/s: the overlap reaches a large part
  // of R, far outside Hertz's small-strain validity, and the run warns of it once; the law is a
  // function of δ alone on two spheres, so the impact is still elastic and follows its own ODE oracle
  // (collide(), to 1e-10): duration (1.5 dt), peak force, maximum depth and rebound ((π dt/t_c)²).
  const double E = 1e8, Es = contactModulus(E);
  for (const double v : {10.0, 30.0, 100.0}) {
    SCOPED_TRACE(v);
    const analytic::CollisionResult o =
        analytic::collide(ballMass(), v, analytic::generalizedHertzSphereForce(Es, kR, kR, 0.0));
    const double end = 0.37 * hertzOnAnvil(E, v).maxDepth / v + 1.5 * o.contactTime;
    const json doc = sphereOnAnvil(E, v, "generalized_hertz", end);
    const CaseRun automatic = runDoc(doc, "_auto");
    ASSERT_FALSE(automatic.result.unstable) << automatic.result.summary.diagnostic;
    EXPECT_TRUE(contains(automatic.log, "× the smaller bounding radius")) << automatic.log;  // δ ~ R
    const double dt = automatic.result.summary.dt;
    const double bound = std::pow(std::numbers::pi * dt / o.contactTime, 2);
    EXPECT_NEAR(automatic.m.at("v").final[0], -o.reboundSpeed, bound * v);
    const CaseRun steps = runDoc(everyStep(doc, dt), "_steps");
    ASSERT_FALSE(steps.result.unstable) << steps.result.summary.diagnostic;
    const Measured got = measure(steps.series(), dt);
    EXPECT_NEAR(got.duration, o.contactTime, 1.5 * dt);
    EXPECT_NEAR(got.peakForce, o.peakForce, bound * o.peakForce);
    EXPECT_NEAR(got.maxDepth, o.maxDepth, bound * o.maxDepth);
    expectNoNonFiniteOutput(steps.dir);
    report("generalized_hertz v = " + num(v) + " m/s: δmax/R = " + num(o.maxDepth / kR) + " (Hertz " +
           num(hertzOnAnvil(E, v).maxDepth / kR) + "), t_c/dt = " + num(o.contactTime / dt) +
           ", rebound/oracle − 1 = " + num(-automatic.m.at("v").final[0] / o.reboundSpeed - 1) +
           ", peak/oracle − 1 = " + num(got.peakForce / o.peakForce - 1) +
           ", depth/oracle − 1 = " + num(got.maxDepth / o.maxDepth - 1));
    fs::remove_all(automatic.dir);
    fs::remove_all(steps.dir);
  }
}

// ---- the step against its estimated limit ---------------------------------------------------------------

TEST(DemExtremesTimeStep, AtHalfToTwiceTheEstimatedLimitTheImpactStaysElastic) {
  // Forced steps at 0.5, 0.9, 1.1 and 2 × the limit (allow_unstable_dt: a warning above 1.1 ×): all stable,
  // rebound within (π dt/t_c)², duration within 1.5 dt. The limit is an accuracy choice (t_c/50 for two equal
  // free bodies, 66 steps per impact on a fixed one), far inside Verlet's stability (ω dt < 2).
  const double E = 1e8, v = 1.0;
  const double limit = limitByHand(E, v);
  const analytic::HertzImpact h = hertzOnAnvil(E, v);
  for (const double factor : {0.5, 0.9, 1.1, 2.0}) {
    SCOPED_TRACE(factor);
    json doc = sphereOnAnvil(E, v, "hertz_liggghts", impactEnd(E, v));
    const double dt = factor * limit;
    doc = everyStep(doc, dt);
    const CaseRun r = runDoc(doc, num(factor).insert(0, 1, '_'));
    ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
    EXPECT_NEAR(r.result.summary.dtContact, limit, 1e-12 * limit);
    // The warning above 1.1 ×; exactly at 1.1 × the comparison is decided by the round-off of the limit.
    if (factor != 1.1) {
      EXPECT_EQ(contains(r.log, "warning: "), factor > 1.1) << r.log;
    }
    const double bound = std::pow(std::numbers::pi * dt / h.contactTime, 2);
    EXPECT_NEAR(r.m.at("v").final[0], -v, bound * v);
    const Measured got = measure(r.series(), dt);
    EXPECT_NEAR(got.duration, h.contactTime, 1.5 * dt);
    EXPECT_NEAR(got.peakForce, h.peakForce, bound * h.peakForce);
    report("dt = " + num(factor) + " × limit: rebound/v + 1 = " + num(r.m.at("v").final[0] / v + 1) +
           ", peak/Hertz − 1 = " + num(got.peakForce / h.peakForce - 1) + " (bound " + num(bound) + ")");
    fs::remove_all(r.dir);
  }
}

TEST(DemExtremesTimeStep, TheImpactFailsOnlyFarAboveTheEstimatedLimitAndTheWatchdogCatchesIt) {
  // The forced step from 1 × the limit up in steps of 2^{1/4}: the first factor at which the rebound is more
  // than 1 % off, and the first at which the watchdog stops the run. Both must be > 2 (the estimate is on
  // the safe side: the previous test runs 2 × accurately); every run either ends ok or is stopped, and never
  // writes NaN.
  const double E = 1e8, v = 1.0;
  const double limit = limitByHand(E, v);
  double inaccurate = 0.0, stopped = 0.0;
  for (double factor = 1.0; factor <= 4096.0 && stopped == 0.0; factor *= std::pow(2.0, 0.25)) {
    SCOPED_TRACE(factor);
    json doc = sphereOnAnvil(E, v, "hertz_liggghts", impactEnd(E, v));
    doc["time"] = {{"end", std::max(impactEnd(E, v), 4.0 * factor * limit)},
                   {"dt", factor * limit},
                   {"allow_unstable_dt", true}};
    const CaseRun r = runDoc(doc, "_scan");
    expectNoNonFiniteOutput(r.dir);
    std::string what = r.result.unstable ? "stopped: " + r.result.summary.diagnostic
                                         : "ok, rebound/v + 1 = " + num(r.m.at("v").final[0] / v + 1);
    report("dt = " + num(factor) + " × limit: " + what);
    if (r.result.unstable) {
      stopped = factor;
      if (inaccurate == 0.0) inaccurate = factor;
    } else if (inaccurate == 0.0 && std::abs(r.m.at("v").final[0] / v + 1) > 0.01) {
      inaccurate = factor;
    }
    fs::remove_all(r.dir);
  }
  report("first factor off by > 1 %: " + num(inaccurate) +
         ", first stopped by the watchdog: " + num(stopped));
  EXPECT_GT(inaccurate, 2.0);
  EXPECT_GE(stopped, inaccurate);
  EXPECT_GT(stopped, 0.0);  // the watchdog does stop it somewhere
}

TEST(DemExtremesTimeStep, AStepFarAboveTheLimitIsStoppedByTheWatchdogWhichKeepsTheLastGoodOutput) {
  // 100 × the limit, an output every step, the ball 3.5 steps' travel from the anvil: three steps of free
  // flight, then step 4 drifts it 0.5 v dt = 4 δmax deep and its closing kick throws it back at ~18 m/s;
  // step 5 carries it 2.9 mm, and the watchdog stops the run there, naming the step, the body and the
  // quantity; the outputs of the four good steps are kept, nothing is NaN.
  const double E = 1e8, v = 1.0;
  const double dt = 100.0 * limitByHand(E, v);
  json doc = sphereOnAnvil(E, v, "hertz_liggghts", 20.0 * dt);
  doc["bodies"][0]["position"] = {-(2.0 * kR + 3.5 * v * dt), 0.0, 0.0};
  doc["time"] = {{"end", 20.0 * dt}, {"dt", dt}, {"allow_unstable_dt", true}};
  doc["output"] = {{"interval", dt}};  // with the VTK files
  const CaseRun r = runDoc(doc, "");
  ASSERT_TRUE(r.result.unstable);
  report("100 × the limit: " + r.result.summary.diagnostic);
  const std::regex diagnostic(R"(^step ([0-9]+) \(t = [0-9.e+-]+ s, dt = [0-9.e+-]+ s\): body "ball": )"
                              R"((speed \|v\| \+ \|ω\| r = [0-9.e+]+ m/s exceeds|its surface moved))");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.result.summary.diagnostic, match, diagnostic))
      << r.result.summary.diagnostic;
  EXPECT_EQ(std::stoul(match[1].str()), r.result.summary.steps + 1);
  EXPECT_EQ(r.result.summary.steps, 4u);  // three of free flight, and the one into the anvil
  EXPECT_TRUE(contains(r.log, "warning: ")) << r.log;
  const json summary = json::parse(readText(r.dir / "summary.json"));
  EXPECT_EQ(summary["status"], "unstable");
  EXPECT_EQ(summary["diagnostic"], r.result.summary.diagnostic);
  EXPECT_EQ(r.result.outputs, r.result.summary.steps + 1);  // t = 0 and every good step, nothing else
  EXPECT_TRUE(fs::exists(r.dir / io::bodiesVtpName(r.result.outputs - 1)));
  EXPECT_FALSE(fs::exists(r.dir / io::bodiesVtpName(r.result.outputs)));
  EXPECT_EQ(readSeries(r.dir / "series.csv").at("time").size(), r.result.outputs);
  expectNoNonFiniteOutput(r.dir);
  fs::remove_all(r.dir);
}

// ---- a ball past the law's validity ---------------------------------------------------------------------

TEST(DemExtremesDeepOverlap, AHertzBallFasterThanTheEscapeSpeedPassesThroughTheAnvilWithOnlyAWarning) {
  // hertz_liggghts stores (8/15) E* sqrt(R*) δ^{5/2} up to δ = 2R (centres met): 0.117 J, an escape speed of
  // 149.6 m/s for the 1 mm ball. At 200 m/s (and the automatic step) the ball is not stopped: it passes the
  // anvil's centre, the normal flips and the same law pushes it out the far side, onward. The run ends "ok";
  // its only diagnostic is the deep-overlap warning (δ > 0.1 R), which does not stop it. The force
  // jumps by 2 F(2R) as the normal flips at the centre, inside one step: Verlet's energy error there is first
  // order, at most that jump times one step's travel, 2 F(2R) v dt, so |v_out/v − 1| ≤ F(2R) v dt / (½ m v²).
  const double E = 1e8, v = 200.0, Es = contactModulus(E);
  const double stiffness = 4.0 / 3.0 * Es * std::sqrt(0.5 * kR);  // F = stiffness δ^{3/2} [N/m^{3/2}]
  const double escape = std::sqrt(2.0 * 0.4 * stiffness * std::pow(2.0 * kR, 2.5) / ballMass());
  EXPECT_NEAR(escape, 149.6, 0.1);  // the number quoted above
  const CaseRun r = runDoc(sphereOnAnvil(E, v, "hertz_liggghts", impactEnd(E, v)), "");
  ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
  EXPECT_TRUE(contains(r.log, "demsph: warning: bodies \"ball\" and \"anvil\" overlap by d = ")) << r.log;
  EXPECT_EQ(r.log.find("warning"), r.log.rfind("warning"));  // once
  const double dt = r.result.summary.dt;
  const double bound = stiffness * std::pow(2.0 * kR, 1.5) * v * dt / (0.5 * ballMass() * v * v);
  EXPECT_NEAR(r.m.at("v").final[0], v, bound * v);  // onward, not back
  EXPECT_GT(r.m.at("x").final[0], 2.0 * kR);        // beyond the anvil, clear of it
  EXPECT_EQ(r.m.at("n").final[0], 0.0);
  report("200 m/s through the anvil: v_final/v − 1 = " + num(r.m.at("v").final[0] / v - 1) + " (bound " +
         num(bound) + "), x_final/R = " + num(r.m.at("x").final[0] / kR));
  fs::remove_all(r.dir);
}

// ---- energy over many bounces ---------------------------------------------------------------------------

TEST(DemExtremesEnergy, TwoBallsBouncingInAPeriodicBoxForManyImpactsDoNotDriftInEnergy) {
  // Two equal spheres (E = 1e6 Pa, hertz_liggghts, e = 1) at ±0.5 m/s in a periodic box of 8.2 mm along x
  // (the shortest allowed, 2 × 4R, plus 0.2 mm) meet head on every (L − 4R)/(1 m/s) + t_c = 4.71 ms: 200
  // impacts in 0.94 s, at the automatic step. Without a force the step is exact (x += v dt), so between
  // impacts the kinetic energy is the total energy; each impact leaves the error of velocity Verlet's exit
  // from the contact (bounded: the method is symplectic; (π dt/t_c)² per impact, the bound of the single
  // impact above). No secular drift: over all ~200 impacts |E/E0 − 1| stays within that one-impact bound
  // (a drift of the one-impact error, ~1e-4 at this resolution, would reach 2e-2), and the energy changes of
  // the single impacts have a mean within 3 standard errors of 0 (a drift is a non-zero mean).
  const double E = 1e6, v = 0.5, L = 8.2e-3;
  const json material = {{"E", E}, {"nu", kNu}};
  const json ball = {
      {"shape", {{"type", "sphere"}, {"radius", kR}}}, {"density", kRho}, {"material", material}};
  json a = ball, b = ball;
  a["name"] = "a";
  a["position"] = {0.25 * L, 0.0, 0.0};
  a["velocity"] = {v, 0.0, 0.0};
  b["name"] = "b";
  b["position"] = {0.75 * L - 0.013e-3, 0.0, 0.0};  // not symmetric: the two gaps close at different phases
  b["velocity"] = {-v, 0.0, 0.0};
  // t_c of this impact: m* = m/2, R* = R/2, relative speed 2 v; an output every t_c/4 samples every contact.
  const analytic::HertzImpact h =
      analytic::hertzImpact(contactModulus(E), 0.5 * kR, 0.5 * ballMass(), 2.0 * v);
  const double tc = h.contactTime;
  const double period = (L - 4.0 * kR) / (2.0 * v) + tc;  // from one impact to the next
  const double end = 200.0 * period;
  const json doc = {{"name", "periodic_bounces"},
                    {"bodies", {a, b}},
                    {"domain", {{"box", {{0.0, -5e-3, -5e-3}, {L, 5e-3, 5e-3}}}, {"periodic", {"x"}}}},
                    {"model", {{"normal_law", "hertz_liggghts"}, {"friction", "none"}}},
                    {"time", {{"end", end}}},
                    {"output", {{"interval", 0.25 * tc}, {"vtk", false}}},
                    {"monitors", {{"e", {{"type", "kinetic_energy"}}}, {"n", {{"type", "contact_count"}}}}}};
  const CaseRun r = runDoc(doc, "");
  ASSERT_FALSE(r.result.unstable) << r.result.summary.diagnostic;
  const auto s = r.series();
  const std::vector<double>& e = s.at("e");
  const std::vector<double>& n = s.at("n");
  const double e0 = e.front();
  EXPECT_NEAR(e0, ballMass() * v * v, 1e-12 * e0);  // 2 × ½ m v²
  // The energy of every free flight (consecutive rows without a contact; they agree to round-off, the flight
  // being exact), in order.
  std::vector<double> flights;
  bool inFlight = false;
  double firstHalf = 0.0, secondHalf = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (n[i] > 0.0) {
      inFlight = false;
      continue;
    }
    if (!inFlight) flights.push_back(e[i]);
    EXPECT_NEAR(e[i], flights.back(), 1e-13 * e0) << "row " << i;
    inFlight = true;
    double& half = s.at("time")[i] < 0.5 * end ? firstHalf : secondHalf;
    half = std::max(half, std::abs(e[i] / e0 - 1.0));
  }
  // The sample is representative: each of the 200 impacts (the first at 2.09 ms, then one every period)
  // lies between two sampled flights.
  EXPECT_EQ(flights.size(), 201u);
  const double dt = r.result.summary.dt;
  const double bound = std::pow(std::numbers::pi * dt / h.contactTime, 2);
  EXPECT_LE(std::max(firstHalf, secondHalf), bound);
  // The energy change of each impact: a secular drift is a non-zero mean; none within 3 standard errors.
  std::vector<double> jumps;
  for (std::size_t k = 1; k < flights.size(); ++k) jumps.push_back((flights[k] - flights[k - 1]) / e0);
  double mean = 0.0, var = 0.0;
  for (double j : jumps) mean += j / double(jumps.size());
  for (double j : jumps) var += (j - mean) * (j - mean) / double(jumps.size() - 1);
  const double sigma = std::sqrt(var), standardError = sigma / std::sqrt(double(jumps.size()));
  EXPECT_LE(std::abs(mean), 3.0 * standardError);
  EXPECT_GT(sigma, 0.0);  // the impacts do leave an error (the test can see one)
  report("periodic bounces: " + std::to_string(r.result.summary.steps) + " steps, " +
         std::to_string(jumps.size()) + " impacts between sampled flights, t_c/dt = " +
         num(h.contactTime / dt) + ", per impact ΔE/E: mean " + num(mean) + ", σ " + num(sigma) +
         " (3 σ/√N = " + num(3 * standardError) + "); max |ΔE/E| first half " + num(firstHalf) +
         ", second half " + num(secondHalf) + ", final " + num(e.back() / e0 - 1) + " (bound " + num(bound) +
         "), wall " + num(r.result.summary.wallSeconds) + " s");
  fs::remove_all(r.dir);
}

// ---- tunnelling -----------------------------------------------------------------------------------------

/// A free cube (edge 0.2 mm, bounding radius 0.1732 mm) at 10 m/s along +x, 0.64 mm from a fixed plate 20 µm
/// thin (2 × 2 mm across), generalized_hertz on the exact overlap, no friction, no gravity.
json grainAtPlate() {
  const json material = {{"E", 1e8}, {"nu", kNu}};
  return {{"name", "tunnelling"},
          {"bodies",
           {{{"name", "grain"},
             {"shape", {{"type", "cube"}, {"edge", 2e-4}}},
             {"position", {-7.5e-4, 0.0, 0.0}},
             {"density", kRho},
             {"velocity", {10.0, 0.0, 0.0}},
             {"material", material}},
            {{"name", "plate"},
             {"shape", {{"type", "box"}, {"size", {2e-5, 2e-3, 2e-3}}}},
             {"material", material},
             {"motion", "fixed"}}}},
          {"model",
           {{"detector", "halfspace_overlap"}, {"normal_law", "generalized_hertz"}, {"friction", "none"}}},
          {"time", {{"end", 2e-4}}},
          {"output", {{"interval", 2e-4}, {"vtk", false}}},
          {"monitors",
           {{"v", {{"type", "body_velocity"}, {"body", "grain"}}},
            {"x", {{"type", "body_position"}, {"body", "grain"}}}}}};
}

TEST(DemExtremesTunnelling, AGrainFasterThanHalfItsRadiusPerStepWouldCrossAThinPlateUnseen) {
  // The independent value is the geometry: with dt = 5e-5 s the grain moves 0.5 mm per step, more than its
  // own size plus the plate's (0.22 mm), and from 0.75 mm before the plate's mid-plane its centre lands
  // at −0.25 and +0.25 mm, each clear of the plate by 0.14 mm: it crosses the plate without an overlap ever
  // being detected. Driven by DemSolver directly (no watchdog): the grain ends beyond
  // the plate at its initial velocity, untouched — what `run` would report as a good run without the travel
  // rule. At the automatic step the plate stops it and throws it back (undamped: at −10 m/s within 2 %, the
  // energy error of Verlet on the face contact at its ~20 steps, (π/20)²).
  const json doc = grainAtPlate();
  const run::DemScene scene = run::buildDemScene(parseInline(doc));
  dem::DemSolver<kernels::HalfspaceOverlap, kernels::GeneralizedHertz, kernels::NoFriction> solver(
      scene.bodies, scene.params);
  std::size_t contacts = 0;
  for (int i = 0; i < 4; ++i) {
    solver.step(5e-5);
    contacts += solver.contacts().size();
  }
  EXPECT_EQ(contacts, 0u);
  EXPECT_NEAR(solver.bodies()[0].body.x.x(), -7.5e-4 + 4 * 5e-4, 1e-15);  // 1.25 mm: through the plate
  EXPECT_EQ(solver.bodies()[0].body.v.x(), 10.0);
  // The travel rule sees it: 0.5 mm per step against half the bounding radius, 0.0866 mm.
  EXPECT_TRUE(run::checkBodies(solver.bodies(), scene.impactSpeed, 5e-5).has_value());
  EXPECT_FALSE(
      run::checkBodies(solver.bodies(), scene.impactSpeed, 0.0).has_value());  // the other rules do not

  const CaseRun automatic = runDoc(doc, "_auto");
  ASSERT_FALSE(automatic.result.unstable) << automatic.result.summary.diagnostic;
  EXPECT_NEAR(automatic.m.at("v").final[0], -10.0, 0.02 * 10.0);
  EXPECT_LT(automatic.m.at("x").final[0], -1e-5 - 1e-4);  // back on the near side
  report("grain on the plate at the automatic step (dt = " + num(automatic.result.summary.dt) +
         " s): v_final = " + num(automatic.m.at("v").final[0]) + " m/s");
  fs::remove_all(automatic.dir);
}

TEST(DemExtremesTunnelling, TheWatchdogStopsARunWhoseStepLetsAGrainTunnel) {
  // The same grain at the forced step 5e-5 s (allow_unstable_dt): the watchdog stops the run at step 1,
  // naming the body, its travel (10 m/s × 5e-5 s = 0.0005 m), its speed and its bounding radius
  // (sqrt(3) × 0.1 mm); status "unstable", the output at t = 0 kept, nothing NaN.
  json doc = grainAtPlate();
  doc["time"] = {{"end", 2e-4}, {"dt", 5e-5}, {"allow_unstable_dt", true}};
  doc["output"] = {{"interval", 5e-5}};
  const CaseRun r = runDoc(doc, "");
  ASSERT_TRUE(r.result.unstable);
  EXPECT_EQ(
      r.result.summary.diagnostic,
      "step 1 (t = 5e-05 s, dt = 5e-05 s): body \"grain\": its surface moved (|v| + |ω| r) dt = 0.0005 m in "
      "one step (|v| = 10 m/s at the half step), more than 0.5 × its bounding radius r = 0.000173205 m: "
      "contacts can be "
      "missed (tunnelling); lower the step");
  EXPECT_EQ(r.result.summary.steps, 0u);
  EXPECT_EQ(r.result.outputs, 1u);
  EXPECT_TRUE(fs::exists(r.dir / io::bodiesVtpName(0)));
  EXPECT_FALSE(fs::exists(r.dir / io::bodiesVtpName(1)));
  EXPECT_EQ(json::parse(readText(r.dir / "summary.json"))["status"], "unstable");
  expectNoNonFiniteOutput(r.dir);
  fs::remove_all(r.dir);
}

TEST(DemExtremesTunnelling, TheTravelRuleTripsJustAboveHalfTheBoundingRadiusPerStep) {
  // checkBodies on the grain at rest-frame speed 10 m/s: a step of 0.99 × (r/2)/|v| passes, 1.01 × stops; a
  // fixed body is never checked (the plate does not move); dt = 0 switches the rule off.
  const run::DemScene scene = run::buildDemScene(parseInline(grainAtPlate()));
  const double r = scene.bodies[0].radius();
  EXPECT_NEAR(r, std::sqrt(3.0) * 1e-4, 1e-15);
  const double limit = run::kMaxStepTravel * r / 10.0;
  EXPECT_FALSE(run::checkBodies(scene.bodies, scene.impactSpeed, 0.99 * limit).has_value());
  const auto bad = run::checkBodies(scene.bodies, scene.impactSpeed, 1.01 * limit);
  ASSERT_TRUE(bad.has_value());
  EXPECT_TRUE(contains(*bad, "body \"grain\": its surface moved")) << *bad;
  std::vector<dem::DemBody> fixed(scene.bodies.begin(), scene.bodies.end());
  fixed[0].body.motion = dem::Motion::Fixed;
  EXPECT_FALSE(run::checkBodies(fixed, scene.impactSpeed, 100.0 * limit).has_value());
}

}  // namespace
}  // namespace demsph::verification
