// `demsph study STUDY.json --out DIR`: one case run over a grid of choices, each run's cost and error side by
// side (issue 7, docs/accuracy-vs-cost.md; the format is docs/study-format.md).
//
// A study names a case file, a monitor of it and the value that monitor should reach (the monitor's own
// "reference", or the study's), and a list of axes; each axis is a list of labelled settings, each setting a
// set of JSON-pointer → value replacements in the case document. The runs are the Cartesian product of the
// axes, in order (the last axis fastest). Each run is the case with its settings applied, read by the case
// reader (so a bad setting is the case reader's error, prefixed with the run), run quietly into
// DIR/runs/NNN/, and measured:
//   wall time [s], simulated time [s], cost = wall / simulated time [-], particle-steps/s (fluid particles
//   and bodies × steps / wall), the monitor's value (window mean or final, one component), the reference,
//   and rel_error = |value − reference| / |reference|.
// DIR/study.csv and DIR/study.json hold one row per run, written after every run (a long study can be read as
// it goes). A run the watchdog stops is a row with status "unstable" and no error; the study goes on.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace demsph::run {

/// One labelled choice on an axis: the replacements it makes in the case document.
struct StudySetting {
  std::string label;
  std::vector<std::pair<std::string, nlohmann::json>> set;  ///< JSON pointer in the case → value
};

struct StudyAxis {
  std::string name;
  std::vector<StudySetting> settings;
};

/// What a run's value is: the monitor's window mean, its final value, or the least-squares slope d/dt of its
/// series.csv column over the monitor's window (an acceleration from a velocity, ...).
enum class StudyStatistic { Mean, Final, Slope };

struct StudyDef {
  std::string file;  ///< the study file, for messages
  std::string name;
  std::filesystem::path caseFile;  ///< resolved against the study file's folder
  std::string monitor;             ///< the monitor whose value is measured
  int component = 0;               ///< which of its values [-]
  StudyStatistic statistic = StudyStatistic::Mean;
  std::optional<double> reference;  ///< absent: the monitor's own reference, that component
  std::string referenceSource;      ///< where the study's reference comes from
  StudySetting common;              ///< "set": replacements made in every run, before the axes'
  std::vector<StudyAxis> axes;
};

/// Read and check a study file. Throws cases::CaseError "<file>: <JSON path>: ..." for a bad one.
StudyDef readStudy(const std::filesystem::path& file);

struct StudyRun {
  std::vector<std::string> labels;  ///< one per axis
  std::string status;               ///< "ok" or "unstable"
  std::string diagnostic;           ///< why it stopped (unstable only)
  std::uint64_t steps = 0;
  double simTime = 0.0, wallSeconds = 0.0;
  double particleStepsPerSecond = 0.0;
  double value = 0.0, reference = 0.0;
  std::optional<double> relError;  ///< absent for an unstable run
};

/// The case of every run, in grid order, each read by the case reader and checked to have the study's
/// monitor, component and a reference. Throws cases::CaseError naming the run for the first that fails.
/// runStudy calls it before the first run, so a bad setting anywhere in the grid costs no run.
std::vector<nlohmann::json> studyCases(const StudyDef& study);

/// The number of runs: the product of the axes' sizes.
std::size_t studyRunCount(const StudyDef& study);

/// The labels of run i, one per axis (the last axis fastest).
std::vector<std::string> studyRunLabels(const StudyDef& study, std::size_t i);

/// How the runs of a study are made.
struct StudyRunOptions {
  std::size_t memoryBudget = 0;  ///< each run's RunOptions::memoryBudget [B]; 0: the physical memory
  std::optional<double>
      progressAfter;  ///< each run reports its progress after this wall time [s]; absent: quiet
};

/// Run i of the grid (its case from studyCases) into `runDir`, quietly unless `options` say (warnings to
/// `log`), and measure it.
StudyRun runStudyPoint(const StudyDef& study, const nlohmann::json& caseDoc, std::size_t i,
                       const std::filesystem::path& runDir, std::ostream& log,
                       const StudyRunOptions& options = {});

/// Run every combination; write DIR/study.csv, DIR/study.json and DIR/runs/NNN/. One line per run on `log`.
/// Throws cases::CaseError for a setting the case reader refuses or a monitor the case lacks, and
/// io::OutputError if DIR cannot be written.
std::vector<StudyRun> runStudy(const StudyDef& study, const std::filesystem::path& outDir, std::ostream& log,
                               const StudyRunOptions& options = {});

}  // namespace demsph::run
