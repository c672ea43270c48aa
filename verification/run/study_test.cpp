// `demsph study` (reference/run/study.cpp, docs/study-format.md): the runs are the Cartesian product of the
// axes, last axis fastest; each row's value is the run's own summary.json (read back independently), its
// rel_error |value − reference|/|reference| recomputed here; an unstable run is a row, and the study goes on;
// every problem of a study file, and a setting the case reader refuses, is an error naming the file, the JSON
// path or the run.
#include "run/study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "cases/case_reader.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// The shipped shear wave, 4e-8 s (about 10 steps), no VTK, written into `dir` as shear_wave.json.
fs::path writeShortShearWave(const fs::path& dir) {
  json doc = json::parse(readText(sourcePath("data/cases/sph/shear_wave.json")));
  doc["time"]["end"] = 4e-8;
  doc["output"] = {{"interval", 4e-8}, {"vtk", false}};
  const fs::path file = dir / "shear_wave.json";
  std::ofstream(file) << doc.dump(2);
  return file;
}

json studyDoc() {
  return {{"name", "t"},
          {"case", "shear_wave.json"},
          {"monitor", "energy"},
          {"statistic", "final"},
          {"reference", {{"value", 1e-12}, {"source", "test"}}},
          {"axes",
           {{{"name", "kernel"}, {"pointer", "/model/kernel"}, {"values", {"cubic_spline", "wendland_c2"}}},
            {{"name", "h"},
             {"values",
              {{{"label", "1.2"}, {"set", {{"/fluid/h_ratio", 1.2}}}},
               {{"label", "1.5"}, {"set", {{"/fluid/h_ratio", 1.5}}}}}}}}}};
}

fs::path writeStudy(const fs::path& dir, const json& doc) {
  const fs::path file = dir / "study.json";
  std::ofstream(file) << doc.dump(2);
  return file;
}

std::string studyErrorOf(const fs::path& dir, const json& doc, bool run = false) {
  try {
    const run::StudyDef s = run::readStudy(writeStudy(dir, doc));
    if (run) {
      std::ostringstream log;
      run::runStudy(s, dir / "out", log);
    }
  } catch (const cases::CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a CaseError for " << doc.dump();
  return "";
}

TEST(Study, RunsTheProductOfTheAxesAndMeasuresEachFromItsOwnSummary) {
  const fs::path dir = freshDir();
  writeShortShearWave(dir);
  const run::StudyDef s = run::readStudy(writeStudy(dir, studyDoc()));
  std::ostringstream log;
  const std::vector<run::StudyRun> runs = run::runStudy(s, dir / "out", log);
  ASSERT_EQ(runs.size(), 4u);
  const std::vector<std::vector<std::string>> labels{
      {"cubic_spline", "1.2"}, {"cubic_spline", "1.5"}, {"wendland_c2", "1.2"}, {"wendland_c2", "1.5"}};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(runs[i].labels, labels[i]);
    EXPECT_EQ(runs[i].status, "ok");
    const std::string name = std::string(i < 10 ? "00" : "0") + std::to_string(i);
    const json summary = json::parse(readText(dir / "out" / "runs" / name / "summary.json"));
    EXPECT_EQ(summary["model"]["kernel"], labels[i][0]);
    EXPECT_NEAR(summary["sim_time"].get<double>(), 4e-8, 1e-20);
    const double value = summary["monitors"]["energy"]["final"].get<double>();
    EXPECT_EQ(runs[i].value, value);
    EXPECT_EQ(runs[i].reference, 1e-12);
    ASSERT_TRUE(runs[i].relError.has_value());
    EXPECT_DOUBLE_EQ(*runs[i].relError, std::abs(value - 1e-12) / 1e-12);
    EXPECT_EQ(runs[i].steps, summary["steps"].get<std::uint64_t>());
    EXPECT_GT(runs[i].wallSeconds, 0.0);
    EXPECT_NEAR(runs[i].simTime, 4e-8, 1e-20);
  }
  // The two h of one kernel are different runs (the setting reached the case).
  EXPECT_NE(runs[0].value, runs[1].value);
  // The tables: a header and one row per run, in order.
  std::istringstream csv(readText(dir / "out" / "study.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(
      line,
      "run,kernel,h,status,steps,sim_time_s,wall_s,cost,particle_steps_per_s,value,reference,rel_error");
  std::getline(csv, line);
  EXPECT_EQ(line.substr(0, 22), "0,cubic_spline,1.2,ok,");
  int rows = 1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 4);
  const json table = json::parse(readText(dir / "out" / "study.json"));
  EXPECT_EQ(table["runs"].size(), 4u);
  EXPECT_EQ(table["runs"][3]["labels"], (json{{"kernel", "wendland_c2"}, {"h", "1.5"}}));
  EXPECT_EQ(table["runs"][3]["value"].get<double>(), runs[3].value);
  fs::remove_all(dir);
}

TEST(Study, AnUnstableRunIsARowAndTheStudyGoesOn) {
  // dt = 1e-7 s, 28 × the viscous limit (3.5e-9 s), allowed, over 1 µs: the watchdog stops that run at step 9
  // (a density outside [0.7 ρ0, 1.3 ρ0]).
  const fs::path dir = freshDir();
  writeShortShearWave(dir);
  json doc = studyDoc();
  doc["axes"] = {{{"name", "dt"},
                  {"values",
                   {{{"label", "1e-7"},
                     {"set", {{"/time/dt", 1e-7}, {"/time/allow_unstable_dt", true}, {"/time/end", 1e-6}}}},
                    {{"label", "auto"}, {"set", {{"/time/safety_factor", 1.0}}}}}}}};
  std::ostringstream log;
  const std::vector<run::StudyRun> runs =
      run::runStudy(run::readStudy(writeStudy(dir, doc)), dir / "out", log);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].status, "unstable");
  EXPECT_FALSE(runs[0].diagnostic.empty());
  EXPECT_FALSE(runs[0].relError.has_value());
  EXPECT_EQ(runs[1].status, "ok");
  EXPECT_TRUE(runs[1].relError.has_value());
  EXPECT_TRUE(json::parse(readText(dir / "out" / "study.json"))["runs"][0]["rel_error"].is_null());
  fs::remove_all(dir);
}

/// A true sphere falling freely under g = 9.81 m/s² for 10 ms, its velocity sampled every 1 ms, written into
/// `dir` as free_fall.json.
fs::path writeFreeFall(const fs::path& dir) {
  const json doc = {
      {"name", "free_fall"},
      {"bodies",
       {{{"name", "ball"},
         {"shape", {{"type", "sphere"}, {"radius", 1e-3}}},
         {"position", {0.0, 0.0, 0.0}},
         {"density", 2500},
         {"material", {{"E", 1e8}, {"nu", 0.3}}}}}},
      {"gravity", {0.0, 0.0, -9.81}},
      {"time", {{"end", 0.01}, {"dt", 1e-4}, {"allow_unstable_dt", true}}},  // no contact to resolve
      {"output", {{"interval", 1e-3}, {"vtk", false}}},
      {"monitors", {{"v", {{"type", "body_velocity"}, {"body", "ball"}, {"window", 0.5}}}}}};
  const fs::path file = dir / "free_fall.json";
  std::ofstream(file) << doc.dump(2);
  return file;
}

TEST(Study, TheSlopeStatisticIsTheLeastSquaresRateOfTheSeriesOverTheWindow) {
  // Velocity Verlet integrates a constant force exactly: v_z(t_n) = −g t_n at every step, so the slope of
  // the sampled v_z over the last half (6 rows, t = 5 … 10 ms) is −g to round-off (1e-12 relative), at any
  // step.
  const fs::path dir = freshDir();
  writeFreeFall(dir);
  const json doc = {{"name", "fall"},
                    {"case", "free_fall.json"},
                    {"monitor", "v"},
                    {"component", 2},
                    {"statistic", "slope"},
                    {"reference", {{"value", -9.81}, {"source", "g"}}},
                    {"axes", {{{"name", "dt"}, {"pointer", "/time/dt"}, {"values", {1e-4, 2.5e-5}}}}}};
  std::ostringstream log;
  const std::vector<run::StudyRun> runs =
      run::runStudy(run::readStudy(writeStudy(dir, doc)), dir / "out", log);
  ASSERT_EQ(runs.size(), 2u);
  for (const run::StudyRun& r : runs) {
    EXPECT_NEAR(r.value, -9.81, 1e-12 * 9.81);
    ASSERT_TRUE(r.relError.has_value());
    EXPECT_LT(*r.relError, 1e-12);
  }
  EXPECT_EQ(json::parse(readText(dir / "out" / "study.json"))["statistic"], "slope");
  // The fit needs two output times in the window, and the study's own reference.
  json one = doc;
  one["axes"][0]["values"] = {1e-4};
  one["set"] = {{"/output/interval", 0.01}};
  std::string message = studyErrorOf(dir, one, true);
  EXPECT_TRUE(contains(message,
                       ": /statistic: run 0 (dt=0.0001): \"slope\" needs at least 2 output times in "
                       "monitor \"v\"'s window"))
      << message;
  json unreferenced = doc;
  unreferenced.erase("reference");
  message = studyErrorOf(dir, unreferenced, true);
  EXPECT_TRUE(
      contains(message, ": /reference: missing: the statistic \"slope\" needs the study's own reference"))
      << message;
  fs::remove_all(dir);
}

TEST(Study, EveryShippedStudyBuildsTheCaseOfEachRun) {
  // data/studies/*.json: every grid point is a case the reader takes, with the monitor and a reference.
  int studies = 0;
  for (const auto& entry : fs::directory_iterator(sourcePath("data/studies"))) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const run::StudyDef s = run::readStudy(entry.path());
    std::size_t product = 1;
    for (const run::StudyAxis& a : s.axes) product *= a.settings.size();
    EXPECT_EQ(run::studyCases(s).size(), product);
    ++studies;
  }
  EXPECT_GE(studies, 2);
}

TEST(StudyErrors, EachNamesTheFileAndThePathOrTheRun) {
  const fs::path dir = freshDir();
  writeShortShearWave(dir);
  const std::string file = (dir / "study.json").string();
  auto expectError = [&](const json& doc, const std::string& part, bool run = false) {
    const std::string message = studyErrorOf(dir, doc, run);
    EXPECT_NE(message.find(part), std::string::npos) << "message: " << message << "\nexpected: " << part;
  };
  json doc = studyDoc();
  doc["axes"][0]["pointer"] = "model/kernel";
  expectError(doc, file + ": /axes/0/pointer: expected a JSON pointer into the case");
  doc = studyDoc();
  doc["axes"][1]["values"][1]["label"] = "1.2";
  expectError(doc, file + ": /axes/1/values: two values of axis \"h\" have the label \"1.2\"");
  doc = studyDoc();
  doc["axes"][1]["name"] = "kernel";
  expectError(doc, file + ": /axes/1/name: duplicate axis name \"kernel\"");
  doc = studyDoc();
  doc["axes"] = json::array();
  expectError(doc, file + ": /axes: expected");
  doc = studyDoc();
  doc["statistic"] = "max";
  expectError(doc, file + ": /statistic: expected \"mean\"");
  doc = studyDoc();
  doc["case"] = "nowhere.json";
  expectError(doc, file + ": /case: no such case file");
  doc = studyDoc();
  doc["colour"] = "red";
  expectError(doc, file + ": /colour: unknown key");
  // Found only when the runs are built: a setting the case reader refuses, a monitor the case lacks, a
  // component it does not have, a monitor without a reference.
  doc = studyDoc();
  doc["axes"][0]["values"][1] = "cubic";
  expectError(doc,
              file + ": run 2 (kernel=cubic, h=1.2): " + (dir / "shear_wave.json").string() +
                  ": /model/kernel: expected one of",
              true);
  doc = studyDoc();
  doc["monitor"] = "force";
  expectError(doc, file + ": /monitor: run 0 (kernel=cubic_spline, h=1.2): the case has no monitor \"force\"",
              true);
  doc = studyDoc();
  doc["component"] = 3;
  expectError(doc, file + ": /component: monitor \"energy\" has 1 value(s), so component 3 does not exist",
              true);
  doc = studyDoc();
  doc.erase("reference");
  expectError(doc, file + ": /reference: missing: monitor \"energy\" of the case has no \"reference\"", true);
  // A pointer through a number (fluid.spacing is one) names the setting, not an internal error.
  doc = studyDoc();
  doc["axes"][1]["values"][1]["set"] = {{"/fluid/spacing/x", 1e-6}};
  expectError(doc, file + ": axis \"h\", value \"1.5\": cannot set /fluid/spacing/x in the case", true);
  doc = studyDoc();
  doc["set"] = {{"/time/end/0", 1.0}};
  expectError(doc, file + ": /set: cannot set /time/end/0 in the case", true);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace demsph::verification
