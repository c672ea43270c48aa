// The step loop of `demsph run` (reference/run): what it writes (series.csv columns and rows, the VTK
// collection), that it is deterministic, that its watchdog stops an unstable run and keeps the last good
// output, that it refuses an unstable time step, warns about the Mach number, and that --quiet silences the
// progress. Two statements of physics check that the scene, the loop and the monitors agree: a shear wave
// decays at the viscous rate, and gravity's impulse is the total momentum.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include "cases/case_reader.hpp"
#include "io/vtk.hpp"
#include "mini_xml.hpp"
#include "run/run_case.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

run::RunResult runQuiet(const cases::CaseDef& def, const fs::path& dir, std::ostringstream& log) {
  return run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
}

std::vector<std::vector<std::string>> readCsv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readText(file));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream fields(line);
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

/// A small periodic shear wave u_x = U sin(2π y / L_y), U = 1 m/s.
json shearWave(int nx, int ny, int nz, double end) {
  json doc = periodicFluidCase(nx, ny, nz, end);
  doc["fluid"]["initial_velocity"] = {
      {"type", "shear_wave"}, {"amplitude", 1.0}, {"component", "x"}, {"axis", "y"}};
  return doc;
}

TEST(RunOutputFiles, SeriesHasTimeThenOneColumnPerMonitorComponentAndOneRowPerOutputTime) {
  json doc = shearWave(10, 10, 10, 1e-8);
  doc["output"]["interval"] = 3e-9;  // outputs at 0, 3, 6, 9 ns and at the end, 10 ns
  doc["monitors"] = {{"u", {{"type", "velocity_profile"}, {"axis", "y"}, {"component", "x"}, {"bins", 5}}},
                     {"e", {{"type", "kinetic_energy"}}},
                     {"r", {{"type", "density_range"}}},
                     {"p", {{"type", "total_momentum"}}},
                     {"m", {{"type", "max_mach"}}}};
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(parseInline(doc), dir, log);
  ASSERT_FALSE(result.unstable) << result.summary.diagnostic;
  const auto rows = readCsv(dir / "series.csv");
  ASSERT_EQ(rows.size(), 1u + 5u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"time", "e", "m", "p_x", "p_y", "p_z", "r_min", "r_max", "u_0",
                                               "u_1", "u_2", "u_3", "u_4"}));
  const double expectedTimes[] = {0.0, 3e-9, 6e-9, 9e-9, 1e-8};
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), rows[0].size()) << "row " << r;
    EXPECT_EQ(std::stod(rows[r][0]), expectedTimes[r - 1]) << "row " << r;  // steps land on the output times
  }
  EXPECT_EQ(result.outputs, 5u);
  // Row 1 is t = 0: ρ = ρ0 everywhere, the kinetic energy of the wave is ½ M U² ⟨sin²⟩ = ¼ M U².
  const double mass = 1000 * 1130.0 * 1e-18;
  EXPECT_EQ(std::stod(rows[1][6]), 1130.0);
  EXPECT_EQ(std::stod(rows[1][7]), 1130.0);
  EXPECT_NEAR(std::stod(rows[1][1]), 0.25 * mass,
              1e-12 * mass);  // exact for a whole number of lattice layers

  // The collection lists every .vtp of the folder, in order, with its time, and each file reads back.
  const XmlElement pvd = parseXml(readText(dir / "fluid.pvd"));
  const auto sets = pvd.one("Collection").all("DataSet");
  ASSERT_EQ(sets.size(), 5u);
  std::size_t vtpFiles = 0;
  for (const auto& e : fs::directory_iterator(dir)) vtpFiles += e.path().extension() == ".vtp";
  EXPECT_EQ(vtpFiles, sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    EXPECT_EQ(sets[i]->attr("file"), io::fluidVtpName(i));
    EXPECT_EQ(std::stod(sets[i]->attr("timestep")), expectedTimes[i]);
    const XmlElement vtp = parseXml(readText(dir / sets[i]->attr("file")));
    EXPECT_EQ(vtp.one("PolyData").one("Piece").attr("NumberOfPoints"), "1000");
  }

  // summary.json: the documented keys in the documented order.
  const auto summary = nlohmann::ordered_json::parse(readText(dir / "summary.json"));
  std::vector<std::string> keys;
  for (const auto& [key, value] : summary.items()) keys.push_back(key);
  EXPECT_EQ(keys,
            (std::vector<std::string>{"case", "model", "steps", "sim_time", "wall_seconds", "threads",
                                      "particles", "dt", "dt_limits", "max_mach", "status", "monitors"}));
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["sim_time"], 1e-8);
  EXPECT_EQ(summary["monitors"]["p"]["unit"], "kg m/s");
  EXPECT_EQ(summary["monitors"]["p"]["final"].size(), 3u);
  EXPECT_EQ(summary["monitors"]["u"]["mean"].size(), 5u);
  EXPECT_TRUE(summary["monitors"]["e"]["final"].is_number());
  EXPECT_EQ(summary["dt_limits"].size(), 3u);
}

TEST(RunOutputFiles, AnotherRunInTheSameFolderReplacesThePreviousOutput) {
  const fs::path dir = freshDir();
  std::ostringstream log;
  json doc = shearWave(10, 10, 10, 1e-8);
  doc["output"]["interval"] = 2.5e-9;
  runQuiet(parseInline(doc), dir, log);
  EXPECT_TRUE(fs::exists(dir / "fluid_000004.vtp"));
  std::ofstream(dir / "notes.txt") << "mine";
  doc["output"]["interval"] = 1e-8;
  runQuiet(parseInline(doc), dir, log);
  EXPECT_TRUE(fs::exists(dir / "fluid_000001.vtp"));
  EXPECT_FALSE(fs::exists(dir / "fluid_000002.vtp"));  // a stale file of the first run would confuse ParaView
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));          // what the run did not write is left alone
}

class RunDeterminism : public ::testing::TestWithParam<const char*> {};

TEST_P(RunDeterminism, SameCaseGivesBitIdenticalOutput) {
  json doc = shearWave(10, 10, 10, 2e-8);
  doc["model"]["scalar"] = GetParam();
  doc["output"]["interval"] = 5e-9;
  doc["monitors"] = {{"e", {{"type", "kinetic_energy"}}}, {"r", {{"type", "density_range"}}}};
  const fs::path a = freshDir("_a"), b = freshDir("_b");
  std::ostringstream log;
  const run::RunResult ra = runQuiet(parseInline(doc), a, log);
  const run::RunResult rb = runQuiet(parseInline(doc), b, log);
  ASSERT_EQ(ra.outputs, 5u);
  for (const std::string name :
       {"series.csv", "fluid.pvd", "fluid_000000.vtp", "fluid_000002.vtp", "fluid_000004.vtp"}) {
    EXPECT_EQ(readText(a / name), readText(b / name)) << name;
  }
  json sa = json::parse(readText(a / "summary.json")), sb = json::parse(readText(b / "summary.json"));
  sa.erase("wall_seconds");
  sb.erase("wall_seconds");
  EXPECT_EQ(sa, sb);
}

INSTANTIATE_TEST_SUITE_P(Scalars, RunDeterminism, ::testing::Values("double", "float"));

TEST(RunWatchdog, StopsAnUnstableRunAndKeepsTheLastGoodOutputWithoutNaN) {
  // dt = 20 × the viscous limit, forced: the shear wave grows by orders of magnitude per step.
  const cases::CaseDef def = cases::readCase(sourcePath("data/cases/sph/unstable_dt.json"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(def, dir, log);
  ASSERT_TRUE(result.unstable);
  const std::regex diagnostic(R"(^step ([0-9]+) \(t = [0-9.e+-]+ s, dt = [0-9.e+-]+ s\): particle [0-9]+: )"
                              R"((density|velocity|position) )");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(result.summary.diagnostic, m, diagnostic)) << result.summary.diagnostic;
  EXPECT_EQ(std::stoul(m[1].str()), result.summary.steps + 1);  // the failing step follows the last good one
  EXPECT_TRUE(contains(log.str(), "unstable_dt.json: /time/dt: dt = 7.062e-08 s is 20 ×"));

  const json summary = json::parse(readText(dir / "summary.json"));
  EXPECT_EQ(summary["status"], "unstable");
  EXPECT_EQ(summary["diagnostic"], result.summary.diagnostic);
  EXPECT_EQ(summary["steps"], result.summary.steps);
  // Every output of the good steps is there (the fixed step lands on every output time), nothing else.
  const auto rows = readCsv(dir / "series.csv");
  EXPECT_EQ(rows.size(), 1 + result.outputs);
  EXPECT_EQ(result.outputs, result.summary.steps + 1);
  EXPECT_EQ(parseXml(readText(dir / "fluid.pvd")).one("Collection").all("DataSet").size(), result.outputs);
  EXPECT_TRUE(fs::exists(dir / io::fluidVtpName(result.outputs - 1)));
  EXPECT_FALSE(fs::exists(dir / io::fluidVtpName(result.outputs)));
  expectNoNonFiniteOutput(dir);
}

TEST(RunTimeStep, AStepAboveTheStabilityLimitIsRefusedWithTheLimitItsPartsAndTheMargin) {
  const cases::CaseDef def = cases::readCase(sourcePath("data/cases/sph/refused_dt.json"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  try {
    runQuiet(def, dir, log);
    FAIL() << "expected a CaseError";
  } catch (const cases::CaseError& e) {
    const std::string message = e.what();
    // h = 1.5 µm, c = sqrt(B/ρ0) = 94.07 m/s, ν = η/ρ0 = 7.965e-5 m²/s: acoustic 3.986 ns, viscous 3.531 ns.
    EXPECT_TRUE(contains(message,
                         "refused_dt.json: /time/dt: dt = 7.063e-09 s is 2 × the stability limit "
                         "3.531e-09 s at t = 0"))
        << message;
    EXPECT_TRUE(contains(message, "acoustic 0.25 h/(c + max|v|) = 3.986e-09 s")) << message;
    EXPECT_TRUE(contains(message, "viscous 0.125 h²/ν = 3.531e-09 s")) << message;
    EXPECT_TRUE(contains(message, "force 0.25 sqrt(h/max|a|) = none (no acceleration)")) << message;
    EXPECT_TRUE(contains(message, "above the allowed margin of 1.1 ×")) << message;
    EXPECT_TRUE(contains(message, "\"allow_unstable_dt\": true")) << message;
  }
  EXPECT_FALSE(fs::exists(dir / "summary.json"));  // refused before anything is written

  json doc = periodicFluidCase(10, 10, 10, 1e-8);
  doc["time"]["safety_factor"] = 2.0;
  try {
    runQuiet(parseInline(doc), dir, log);
    FAIL() << "expected a CaseError";
  } catch (const cases::CaseError& e) {
    EXPECT_TRUE(
        contains(e.what(), "inline.json: /time/safety_factor: the automatic step safety_factor × limit"))
        << e.what();
  }
  doc["time"]["safety_factor"] = 1.15;  // just above the margin of 1.1: refused too
  EXPECT_THROW(runQuiet(parseInline(doc), dir, log), cases::CaseError);
  doc["time"]["safety_factor"] = 1.05;  // within the margin: runs, no warning
  std::ostringstream quietLog;
  EXPECT_FALSE(runQuiet(parseInline(doc), dir, quietLog).unstable);
  EXPECT_EQ(quietLog.str(), "");
}

TEST(RunWarnings, MachAboveOneTenthIsWarnedOnceWithTimeAndValue) {
  const cases::CaseDef def = cases::readCase(sourcePath("data/cases/sph/fast_flow.json"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(def, dir, log);
  ASSERT_FALSE(result.unstable);
  const std::string text = log.str();
  EXPECT_TRUE(contains(text, "demsph: warning: Mach number max|v|/c = 0.2126 > 0.1 at t = 0 s (step 0)"))
      << text;
  EXPECT_EQ(text.find("Mach number"), text.rfind("Mach number"));  // once
  // A uniform flow on a periodic lattice is Galilean-invariant: |v| stays 20 m/s, c = 94.07 m/s.
  EXPECT_NEAR(result.summary.maxMach, 20.0 / 94.07, 1e-9);
  EXPECT_FALSE(fs::exists(dir / "fluid.pvd"));  // "vtk": false
}

TEST(RunProgress, ProgressLinesGoToTheLogAndQuietSilencesThem) {
  const cases::CaseDef def = parseInline(shearWave(10, 10, 10, 1e-8));
  const fs::path dir = freshDir();
  std::ostringstream loud, quiet;
  run::runCase(def, run::RunOptions{dir, false, 0.0, &loud});  // progress from the first step
  EXPECT_TRUE(std::regex_search(
      loud.str(), std::regex(R"(demsph: step 1, t = \S+ s of 1e-08 s \([0-9]+ %\), \S+ steps/s, ETA \S+ s)")))
      << loud.str();
  EXPECT_TRUE(contains(loud.str(), "demsph: done: ")) << loud.str();
  run::runCase(def, run::RunOptions{dir, true, 0.0, &quiet});
  EXPECT_EQ(quiet.str(), "");
}

TEST(RunRefuses, ACoupledCaseWithABodyWithoutMaterial) {
  const cases::CaseDef def = cases::readCase(sourcePath("data/cases/sph/fluid_with_body.json"));
  std::ostringstream log;
  try {
    runQuiet(def, freshDir(), log);
    FAIL() << "expected a CaseError";
  } catch (const cases::CaseError& e) {
    // A coupled run builds the DEM too, whose contact law needs every body's material.
    EXPECT_TRUE(contains(e.what(), "fluid_with_body.json: /bodies/0/material: missing (required by `run`"))
        << e.what();
  }
}

TEST(RunPhysics, ShearWaveKineticEnergyDecaysAtTwiceTheViscousRate) {
  // u_x = U sin(k y) decays as exp(−ν k² t) (ν = η/ρ0), so E(t)/E(0) = exp(−2 ν k² t). L = λ = 24 l, t ≈ 0.55
  // decay times (28 steps). Tolerance 2 %: SPH with h = 1.5 l resolves λ = 16 h to about 1 % in the decay
  // rate (measured 0.6 %), and the weakly compressible fluid adds O(Ma²) = 1e-4.
  json doc = shearWave(10, 24, 10, 1e-7);
  doc["monitors"] = {{"e", {{"type", "kinetic_energy"}}}, {"p", {{"type", "total_momentum"}}}};
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(parseInline(doc), dir, log);
  ASSERT_FALSE(result.unstable) << result.summary.diagnostic;
  const double nu = 0.09 / 1130.0, k = 2.0 * std::numbers::pi / 24e-6, t = 1e-7;
  const double mass = 10 * 24 * 10 * 1130.0 * 1e-18;
  const double e0 = 0.25 * mass;  // ½ M U² ⟨sin²⟩
  const double expected = e0 * std::exp(-2.0 * nu * k * k * t);
  const double measured = result.summary.monitors[0].final[0];
  EXPECT_NEAR(measured / expected, 1.0, 0.02) << "E(t)/E_analytic";
  // Pair forces are antisymmetric: the total momentum stays zero to round-off (|p| << M U = 2.4e-12 kg m/s).
  for (double p : result.summary.monitors[1].final) EXPECT_LE(std::abs(p), 1e-12 * mass);
}

TEST(RunPhysics, GravityImpulseIsTheTotalMomentumAndItsMeanIsTheWindowAverage) {
  // From rest under a uniform g, internal forces cancel pair by pair: P_x(t) = M g t. Its time average over
  // the last half of the run is M g T (1 − ½·½) = ¾ M g T (trapezoidal rule: exact for a linear function).
  json doc = periodicFluidCase(10, 10, 10, 1e-8);
  doc["gravity"] = {1000.0, 0.0, 0.0};
  doc["monitors"] = {{"p", {{"type", "total_momentum"}, {"window", 0.5}}}};
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(parseInline(doc), dir, log);
  ASSERT_FALSE(result.unstable);
  const double mg = 1000 * 1130.0 * 1e-18 * 1000.0, T = 1e-8;
  const io::MonitorResult& p = result.summary.monitors[0];
  EXPECT_NEAR(p.final[0], mg * T, 1e-12 * mg * T);
  EXPECT_NEAR(p.mean[0], 0.75 * mg * T, 1e-12 * mg * T);
  EXPECT_LE(std::abs(p.final[1]) + std::abs(p.final[2]), 1e-12 * mg * T);
}

}  // namespace
}  // namespace demsph::verification
