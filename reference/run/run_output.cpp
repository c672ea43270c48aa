#include "run/run_output.hpp"

#include <regex>
#include <system_error>

#include "io/number_format.hpp"

namespace demsph::run {

namespace fs = std::filesystem;

void removeStaleSummary(const fs::path& dir) {
  std::error_code ec;
  const fs::path summary = dir / "summary.json";
  if (!fs::is_regular_file(summary, ec)) return;
  if (!fs::remove(summary, ec) || ec)
    throw io::OutputError(summary.string() + ": cannot remove the previous run's summary" +
                          (ec ? ": " + ec.message() : std::string()));
}

fs::path RunOutput::prepare(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) {
    throw io::OutputError(dir.string() + ": cannot create the output folder" +
                          (ec ? ": " + ec.message() : std::string(": a file of that name exists")));
  }
  static const std::regex kOwn(
      R"(summary\.json|series\.csv|(fluid|bodies|scene)\.pvd|(fluid|bodies)_[0-9]{6}\.vtp)"
      R"(|[A-Za-z0-9_]+_histogram\.csv)");
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), kOwn))
      stale.push_back(e.path());
  }
  for (const fs::path& p : stale) {
    if (!fs::remove(p, ec) || ec)
      throw io::OutputError(p.string() + ": cannot remove the previous run's file");
  }
  return dir;
}

RunOutput::RunOutput(const fs::path& dir, std::vector<std::string> columns, bool vtk, Vtk what)
    : dir_(prepare(dir)), series_(dir_ / "series.csv", std::move(columns)) {
  if (!vtk) return;
  pvd_.emplace(dir_ / (what == Vtk::Bodies ? "bodies.pvd" : "fluid.pvd"));
  if (what == Vtk::Both) {
    bodiesPvd_.emplace(dir_ / "bodies.pvd");
    scenePvd_.emplace(dir_ / "scene.pvd");
  }
}

void RunOutput::writeSummary(const io::RunSummary& summary) const {
  io::writeSummary(dir_ / "summary.json", summary);
}

}  // namespace demsph::run
