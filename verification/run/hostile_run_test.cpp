// Hostile cases through `demsph run` (issue 16): what a case asks that cannot be run is refused before the
// first step, naming the file and the JSON path; a refused run leaves no summary saying "ok".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cases/json_reader.hpp"
#include "run/run_case.hpp"
#include "run/study.hpp"
#include "run_test_support.hpp"

#ifndef DEMSPH_EXE
#error "DEMSPH_EXE must name the demsph executable"
#endif

namespace demsph::verification {
namespace {

namespace fs = std::filesystem;

/// `demsph <verb> <file> --out <dir> <options>`, its stderr into `err`; its exit status.
int runCli(const fs::path& caseFile, const fs::path& dir, std::string& err,
           const std::string& options = "--quiet", const std::string& verb = "run") {
  const fs::path errFile = dir.string() + ".err";
  const std::string command = std::string("\"") + DEMSPH_EXE + "\" " + verb + " \"" + caseFile.string() +
                              "\" --out \"" + dir.string() + "\" " + options + " 2> \"" + errFile.string() +
                              "\"";
  const int status = std::system(command.c_str());
  std::ifstream in(errFile);
  std::ostringstream text;
  text << in.rdbuf();
  err = text.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(HostileRun, ARefusedRunLeavesNoSummarySayingOk) {
  // A run of the shipped DEM case writes summary.json "ok"; a second run into the same folder with a case the
  // reader refuses (data/cases/dem/bad/missing_material.json) must not leave it there.
  const fs::path dir = freshDir();
  std::string err;
  ASSERT_EQ(runCli(sourcePath("data/cases/dem/cube_on_incline.json"), dir, err), 0) << err;
  ASSERT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_EQ(runCli(sourcePath("data/cases/dem/bad/missing_material.json"), dir, err), 1);
  EXPECT_NE(err.find("missing_material.json: /bodies/1/material: missing"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
}

using nlohmann::json;

TEST(HostileRun, TheMemoryBudgetAndAStudysProgressAreOptionsOfTheCommandLine) {
  // --max-memory 1e-6 GiB (1.07 kB) refuses the 3600 particles of shear_wave.json; a study of two 2 µs
  // hertz_impact runs with --progress-after 0 reports each run's steps.
  const fs::path dir = freshDir();
  std::string err;
  EXPECT_EQ(
      runCli(sourcePath("data/cases/sph/shear_wave.json"), dir / "run", err, "--quiet --max-memory 1e-6"), 1);
  EXPECT_TRUE(contains(err, "shear_wave.json: /fluid/spacing: the run would hold about ")) << err;
  EXPECT_TRUE(contains(err, "more than the --max-memory limit of 1.07 kB")) << err;
  EXPECT_EQ(runCli(sourcePath("data/cases/sph/shear_wave.json"), dir / "run", err, "--max-memory 0"), 2);
  EXPECT_TRUE(contains(err, "run: --max-memory expects a number of GiB > 0, found '0'")) << err;
  const json study = {{"name", "s"},
                      {"case", sourcePath("data/cases/dem/hertz_impact.json").string()},
                      {"monitor", "contacts"},
                      {"reference", {{"value", 1.0}, {"source", "t"}}},
                      {"set", {{"/time/end", 2e-6}, {"/output/vtk", false}}},
                      {"axes",
                       {{{"name", "law"},
                         {"pointer", "/model/normal_law"},
                         {"values", {"generalized_hertz", "linear_volume"}}}}}};
  const fs::path file = dir / "study.json";
  std::ofstream(file) << study.dump();
  EXPECT_EQ(runCli(file, dir / "study", err, "--progress-after 0", "study"), 0) << err;
  EXPECT_TRUE(contains(err, "demsph: step 1, t = ")) << err;
  EXPECT_TRUE(contains(err, "study s: run 1 (law=linear_volume): ok")) << err;
}

json shippedCase(const std::string& relative) {
  return cases::loadJsonFile(sourcePath("data/cases/" + relative));
}

/// The CaseError message of reading `doc` (as "hostile.json") and running it ("" and a failure if none).
std::string refusal(const json& doc, std::size_t memoryBudget = 0) {
  std::ostringstream log;
  try {
    const cases::CaseDef def = cases::parseCase(doc, "hostile.json", sourcePath("data/cases/dem"));
    run::runCase(def, run::RunOptions{freshDir("_refused"), true, 1e9, &log, memoryBudget});
  } catch (const cases::CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a CaseError";
  return {};
}

::testing::AssertionResult says(const std::string& message, const std::string& part) {
  if (contains(message, part)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "message\n  " << message << "\ndoes not contain\n  " << part;
}

TEST(HostileRun, ADemStepThatCannotAdvanceIsRefusedBeforeTheFirstStep) {
  // The DEM loop ran forever at t = 0 when its step came out 0 or subnormal (the fluid loop refused it).
  json doc = shippedCase("dem/hertz_impact.json");
  doc["bodies"][0]["material"]["E"] = 1e308;  // t_c ∝ E*^(−2/5): 0
  EXPECT_TRUE(says(refusal(doc), "hostile.json: /time: the automatic step = 0 s (t_c/50"));
  EXPECT_TRUE(says(refusal(doc), "is not a positive normal number (at least 2.2e-308 s)"));
  doc = shippedCase("dem/hertz_impact.json");
  doc["time"]["safety_factor"] = 1e-320;
  EXPECT_TRUE(
      says(refusal(doc), "hostile.json: /time/safety_factor: the automatic step safety_factor × limit = "));
  doc = shippedCase("dem/hertz_impact.json");
  doc["time"]["dt"] = 1e-320;
  EXPECT_TRUE(says(refusal(doc), "hostile.json: /time/dt: dt = 1e-320 s is not a positive normal number"));
  // A normal step too small to reach the end: 3e-4 s / 1e-14 s = 3e10 steps > 1e9.
  doc["time"]["dt"] = 1e-14;
  EXPECT_TRUE(says(refusal(doc),
                   "hostile.json: /time/dt: dt = 1e-14 s: reaching end = 0.0003 s takes 3e+10 steps, "
                   "more than the 1e+09 a run may take"));
  // Output times cut the steps to land on them: 4e-7 s / 1e-16 s = 4e9 of them, with VTK beyond the NNNNNN
  // file names, without it beyond the steps (a study of these ran for hours).
  doc = shippedCase("sph/shear_wave.json");
  doc["output"]["interval"] = 1e-16;
  EXPECT_TRUE(says(refusal(doc),
                   "hostile.json: /output/interval: 1e-16 s to end = 4e-07 s is 4e+09 output times, more "
                   "than the 1e+06 VTK files (NNNNNN) a run may write"));
  doc["output"]["vtk"] = false;
  EXPECT_TRUE(says(refusal(doc),
                   "hostile.json: /output/interval: 1e-16 s to end = 4e-07 s is 4e+09 output times, each "
                   "cutting a step to land on it: more than the 1e+09 steps"));
  // The fluid loop's step too, at t = 0.
  doc = shippedCase("sph/shear_wave.json");
  doc["time"]["dt"] = 4e-20;  // 4e-7 s / 4e-20 s = 1e13 steps
  EXPECT_TRUE(
      says(refusal(doc), "hostile.json: /time/dt: dt = 4e-20 s: reaching end = 4e-07 s takes 1e+13 steps"));
}

TEST(HostileRun, SpeedsAreBelowTheSpeedOfLight) {
  // A speed of 1e308 overflowed the kinetic energy at t = 0 (series.csv: column energy is not finite, exit 1
  // against an output file); an angular velocity of 1e308 or a gravity of 1e308 an impact speed of inf.
  json doc = shippedCase("dem/hertz_impact.json");
  doc["bodies"][0]["velocity"] = {0, 0, -1e308};
  EXPECT_TRUE(
      says(refusal(doc), "hostile.json: /bodies/0/velocity: expected a velocity below the speed of light"));
  doc["bodies"][0]["velocity"] = {0, 0, -2.9e8};  // below it: read
  EXPECT_NO_THROW(cases::parseCase(doc, "fast.json", sourcePath("data/cases/dem")));
  doc = shippedCase("dem/hertz_impact.json");
  doc["bodies"][0]["angular_velocity"] = {0, 0, 1e12};  // |ω| r = 1e12 × 1 mm = 1e9 m/s
  EXPECT_TRUE(
      says(refusal(doc), "hostile.json: /bodies/0/angular_velocity: body \"ball\": its surface speed"));
  doc = shippedCase("dem/hertz_impact.json");
  doc["gravity"] = {0, 0, -1e308};
  EXPECT_TRUE(says(refusal(doc), "hostile.json: /gravity: the fastest fall within the scene"));
  doc = shippedCase("dem/hertz_impact.json");
  doc["dem"] = {{"impact_speed", 1e308}};
  EXPECT_TRUE(says(refusal(doc),
                   "hostile.json: /dem/impact_speed: expected an impact speed below the speed of light"));
  doc = shippedCase("sph/periodic_momentum.json");
  doc["fluid"]["initial_velocity"] = {{"type", "uniform"}, {"value", {1e308, 0, 0}}};
  EXPECT_TRUE(says(refusal(doc), "hostile.json: /fluid/initial_velocity/value: expected a velocity below"));
}

TEST(HostileRun, AFluidThatCannotFitIsRefusedWithItsCounts) {
  // shear_wave.json: a 10 × 36 × 10 µm region. At l = 1 nm: 1e4 × 3.6e4 × 1e4 = 3.6e12 particles (was
  // std::bad_alloc); at h_ratio 1e-6 the cells of (2.3 h)/2 = 1.15e-12 m are capped at 1024 per axis, 1024³
  // = 1.07e9 for 3600 particles (was 4 GB and a hang); a periodic box of 2^63 m has 2.7e24 cutoffs along x
  // (was an internal error of the cell list).
  json doc = shippedCase("sph/shear_wave.json");
  doc["fluid"]["spacing"] = 1e-9;
  EXPECT_TRUE(says(refusal(doc),
                   "hostile.json: /fluid/spacing: at spacing 1e-09 m the fluid would have 3.6e+12 "
                   "particles (1e+04 × 3.6e+04 × 1e+04 layers of the region)"));
  doc = shippedCase("sph/shear_wave.json");
  doc["fluid"]["h_ratio"] = 1e-6;
  EXPECT_TRUE(
      says(refusal(doc), "hostile.json: /fluid/h_ratio: the neighbour search would lay 1.07e+09 cells"));
  doc = shippedCase("sph/shear_wave.json");
  doc["fluid"]["h_ratio"] = 1e-310;  // h = 1e-316 m: subnormal (it underflowed to 0 at 1e-320: "VerletList:
                                     // cutoff must be positive")
  EXPECT_TRUE(says(refusal(doc),
                   "hostile.json: /fluid/h_ratio: h = h_ratio × spacing = 1e-310 × 1e-06 m = 1e-316 m is not "
                   "a positive normal number"));
  doc = shippedCase("sph/shear_wave.json");
  doc["domain"]["box"][1][0] = 9223372036854775808.0;
  doc["domain"]["periodic"] = {"y", "z"};
  EXPECT_TRUE(
      says(refusal(doc), "hostile.json: /domain/box: along x the domain is 9.22e+18 m long, 2.67e+24"));
  doc["domain"]["box"] = {{-1e308, 0, 0}, {1e308, 36e-6, 10e-6}};
  EXPECT_TRUE(says(refusal(doc), "hostile.json: /domain/box: expected a box of finite extent"));
  // Within the counts, the memory: the 3600 particles against a budget of 1 kB.
  doc = shippedCase("sph/shear_wave.json");
  EXPECT_TRUE(says(refusal(doc, 1000), "hostile.json: /fluid/spacing: the run would hold about "));
  EXPECT_TRUE(says(refusal(doc, 1000), "(3.6e+03 particles"));
  EXPECT_TRUE(says(refusal(doc, 1000), "more than the --max-memory limit of 1 kB"));
}

TEST(HostileRun, ATileThatCannotFitIsRefusedWithItsBodies) {
  // 100³ copies of a level-4 geodesic sphere (5120 faces): 1e6 bodies of 2 × 5120 × 160 B, 1.6 TB.
  json doc = shippedCase("dem/hertz_impact.json");
  doc["bodies"][1]["shape"] = {{"type", "geodesic_sphere"}, {"inradius", 1e-3}, {"level", 4}};
  doc["bodies"][1]["tile"] = {{"counts", {100, 100, 100}}, {"pitch", {3e-3, 3e-3, 3e-3}}};
  EXPECT_TRUE(says(refusal(doc), "hostile.json: /bodies: the run would hold about 1.64 TB (1e+06 bodies)"));
}

TEST(HostileRun, AStateThatOverflowsAtTheStartIsRefusedAtItsMonitor) {
  // A 1 m cube of 1e308 kg/m³ at 10 m/s: ½ m v² = 5e309 J overflows; the writers refused series.csv (exit 1
  // against an output file).
  const json doc = {{"name", "heavy"},
                    {"bodies",
                     {{{"name", "cube"},
                       {"shape", {{"type", "cube"}, {"edge", 1.0}}},
                       {"density", 1e308},
                       {"velocity", {10, 0, 0}},
                       {"material", {{"E", 1e8}, {"nu", 0.3}}}}}},
                    {"time", {{"end", 1e-3}}},
                    {"monitors", {{"energy", {{"type", "kinetic_energy"}}}}}};
  EXPECT_TRUE(says(refusal(doc),
                   "hostile.json: /monitors/energy: at t = 0 monitor \"energy\" (column energy) is inf J"));
}

/// The CaseError of reading a study of the shipped case data/cases/dem/hertz_impact.json with `study` keys.
std::string studyRefusal(json study) {
  const fs::path file = freshDir("_study") / "study.json";
  study["case"] = sourcePath("data/cases/dem/hertz_impact.json").string();
  std::ofstream(file) << study.dump();
  try {
    const run::StudyDef s = run::readStudy(file);
    run::studyCases(s);
  } catch (const cases::CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a CaseError";
  return {};
}

TEST(HostileStudy, APointerPastAnArraysEndOrTooDeepIsRefusedBeforeAnyAllocation) {
  // "/bodies/100000000" allocated 19 GB (json_pointer resizes the array) before it refused; 100 000 levels of
  // "/a" built a document nested as deep.
  json study = {{"name", "s"},
                {"monitor", "contacts"},
                {"reference", {{"value", 0.3}, {"source", "t"}}},
                {"axes", {{{"name", "x"}, {"pointer", "/bodies/100000000"}, {"values", {1}}}}}};
  EXPECT_TRUE(says(studyRefusal(study), ": cannot set /bodies/100000000 in the case "));
  EXPECT_TRUE(says(studyRefusal(study),
                   "/bodies is an array of 2 elements, and \"100000000\" is not the index of one of them"));
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "/a";
  study["axes"][0]["pointer"] = deep;
  EXPECT_TRUE(
      says(studyRefusal(study),
           "study.json: /axes/0/pointer: expected a JSON pointer into the case of at most 64 levels"));
  // A member the case leaves out may be set (the dem section and its key are made).
  study["axes"][0]["pointer"] = "/dem/impact_speed";
  study["axes"][0]["values"] = {2.0};
  const fs::path file = freshDir("_ok") / "study.json";
  study["case"] = sourcePath("data/cases/dem/hertz_impact.json").string();
  std::ofstream(file) << study.dump();
  EXPECT_EQ(run::studyCases(run::readStudy(file)).at(0)["dem"]["impact_speed"].get<double>(), 2.0);
}

TEST(HostileStudy, ASubnormalReferenceIsRefused) {
  // 5e-324 gave a relative error of inf after all the runs ("formatNumber of a non-finite value").
  json study = {
      {"name", "s"},
      {"monitor", "contacts"},
      {"reference", {{"value", 5e-324}, {"source", "t"}}},
      {"axes", {{{"name", "x"}, {"pointer", "/model/detector"}, {"values", {"halfspace_overlap"}}}}}};
  EXPECT_TRUE(says(
      studyRefusal(study),
      "study.json: /reference/value: a relative error needs a reference of magnitude at least 2.2e-308"));
}

TEST(HostileStudy, ALongLabelIsCutInTheMessagesThatNameTheRun) {
  // Every message about a run names its labels: a 1 MB label was echoed in full (318 970 bytes on stderr).
  json study = {
      {"name", "s"},
      {"monitor", "contacts"},
      {"reference", {{"value", 0.3}, {"source", "t"}}},
      {"axes",
       {{{"name", "x"},
         {"values", {{{"label", std::string(1000000, 'L')}, {"set", {{"/model/detector", "nonsense"}}}}}}}}}};
  const std::string message = studyRefusal(study);
  EXPECT_TRUE(says(message, "run 0 (x=" + std::string(80, 'L') + "...(1000000 characters)): "));
  EXPECT_TRUE(says(message, "/model/detector: expected one of"));
  EXPECT_LT(message.size(), 2000u);
}

}  // namespace
}  // namespace demsph::verification
