// demsph: the command-line tool. Verbs: inspect. Exit status: 0 success, 1 an error in the case (message on
// stderr), 2 a usage error or a case file that does not exist. No exception leaves main.
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "cases/case_reader.hpp"
#include "cases/inspect_report.hpp"

#ifndef DEMSPH_VERSION
#error "DEMSPH_VERSION must be defined by the build (PROJECT_VERSION)"
#endif

namespace demsph::app {

namespace {

constexpr int kOk = 0;
constexpr int kCaseError = 1;
constexpr int kUsageError = 2;

constexpr std::string_view kUsage =
    "Usage: demsph <command> [arguments]\n"
    "\n"
    "Coupled DEM-SPH for convex polyhedra (Nassauer, Liedke & Kuna 2016, doi 10.1007/s40571-015-0097-9).\n"
    "\n"
    "Commands:\n"
    "  inspect CASE.json   read a case and print, as JSON on stdout, each body's volume, area, mass,\n"
    "                      centroid and inertia (world frame) and every overlapping pair of bodies\n"
    "\n"
    "Options:\n"
    "  -h, --help          print this help and exit\n"
    "  --version           print the version and exit\n"
    "\n"
    "Exit status: 0 success; 1 an error in the case (message on stderr); 2 a usage error or a missing file.\n"
    "The case format is described in docs/case-format.md.\n";

int usageError(const std::string& message) {
  std::cerr << "demsph: " << message << "\nTry 'demsph --help'.\n";
  return kUsageError;
}

int inspect(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) {
    std::cout << kUsage;
    return kOk;
  }
  if (args.size() != 1) return usageError("inspect takes exactly one argument, the case file");
  const std::filesystem::path file(args[0]);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return usageError(args[0] + ": no such file");
  if (!std::filesystem::is_regular_file(file, ec)) return usageError(args[0] + ": not a regular file");
  const cases::CaseDef def = cases::readCase(file);
  std::cout << cases::inspectReport(def).dump(2) << '\n' << std::flush;
  if (!std::cout) {
    std::cerr << "demsph: cannot write the report to stdout\n";
    return kCaseError;
  }
  return kOk;
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) return usageError("no command given");
  const std::string& verb = args[0];
  if (verb == "-h" || verb == "--help" || verb == "help") {
    std::cout << kUsage;
    return kOk;
  }
  if (verb == "--version") {
    std::cout << "demsph " << DEMSPH_VERSION << '\n';
    return kOk;
  }
  if (verb == "inspect") return inspect(std::vector<std::string>(args.begin() + 1, args.end()));
  return usageError("unknown command '" + verb + "'");
}

}  // namespace

}  // namespace demsph::app

int main(int argc, char** argv) {
  try {
    return demsph::app::run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const demsph::cases::CaseError& e) {
    std::cerr << "demsph: error: " << e.what() << '\n';
    return demsph::app::kCaseError;
  } catch (const std::exception& e) {
    std::cerr << "demsph: internal error: " << e.what() << '\n';
    return demsph::app::kCaseError;
  } catch (...) {
    std::cerr << "demsph: internal error (unknown exception)\n";
    return demsph::app::kCaseError;
  }
}
