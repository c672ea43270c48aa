// demsph: the command-line tool. Verbs: inspect, run, export liggghts, study, generate slurry. Exit status: 0
// success, 1 an error in the case or in writing the output (message on stderr), 2 a usage error or a case
// file that does not exist, 3 a run the watchdog stopped as unstable (its last good output is kept). No
// exception leaves main.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "cases/case_reader.hpp"
#include "cases/inspect_report.hpp"
#include "cases/json_reader.hpp"
#include "cases/liggghts_export.hpp"
#include "cases/slurry_generator.hpp"
#include "io/number_format.hpp"
#include "run/run_case.hpp"
#include "run/run_output.hpp"
#include "run/study.hpp"
#include "sph/parallel.hpp"

#ifndef DEMSPH_VERSION
#error "DEMSPH_VERSION must be defined by the build (PROJECT_VERSION)"
#endif

namespace demsph::app {

namespace {

constexpr int kOk = 0;
constexpr int kCaseError = 1;
constexpr int kUsageError = 2;
constexpr int kUnstable = 3;

constexpr std::string_view kUsage =
    "Usage: demsph <command> [arguments]\n"
    "\n"
    "Coupled DEM-SPH for convex polyhedra (Nassauer, Liedke & Kuna 2016, doi 10.1007/s40571-015-0097-9).\n"
    "\n"
    "Commands:\n"
    "  inspect CASE.json   read a case and print, as JSON on stdout, each body's volume, area, mass,\n"
    "                      centroid and inertia (world frame) and every overlapping pair of bodies with its\n"
    "                      normal force when both have a material\n"
    "  run CASE.json --out DIR [--quiet] [--progress-after SECONDS] [--max-memory GIB]\n"
    "                      [--threads N]\n"
    "                      run a fluid case, a DEM case (bodies, no fluid) or a coupled case (both); write\n"
    "                      DIR/summary.json, DIR/series.csv and, unless the case turns VTK off,\n"
    "                      DIR/fluid_NNNNNN.vtp with DIR/fluid.pvd and/or DIR/bodies_NNNNNN.vtp with\n"
    "                      DIR/bodies.pvd (open the .pvd in ParaView).\n"
    "                      Progress goes to stderr once a run has taken SECONDS of wall time (default 2),\n"
    "                      at most once a second; --quiet silences it (warnings still show). Monitors\n"
    "                      with a \"reference\" value print their mean beside it on stdout at the end.\n"
    "                      --threads N runs the parallel loops on N threads (default: OMP_NUM_THREADS,\n"
    "                      else every core); the results are the same bit for bit for every N.\n"
    "                      A run estimated to hold more than GIB GiB (default: the machine's memory)\n"
    "                      or to take more than 1e9 steps is refused before it starts\n"
    "  export liggghts CASE.json DIR\n"
    "                      write DIR/in.liggghts, a LIGGGHTS 3.8 deck of a fluid case (no bodies; kernel\n"
    "                      cubic_spline or wendland_c2, viscosity artificial_liggghts, a fixed time.dt;\n"
    "                      each of fluid.walls an atom group at constant velocity, its force averaged into\n"
    "                      wall_force_<wall>.txt); run it in DIR with 'liggghts -in in.liggghts'. A case\n"
    "                      LIGGGHTS cannot represent is an error naming the key (docs/liggghts.md)\n"
    "  study STUDY.json --out DIR [--max-memory GIB] [--progress-after SECONDS]\n"
    "                      [--threads N]\n"
    "                      run the study's case over the grid of its axes (each a list of settings of\n"
    "                      case keys); write DIR/study.csv and DIR/study.json, one row per run: wall\n"
    "                      time, cost per simulated time, particle-steps/s, the monitor's value, its\n"
    "                      reference and the relative error; each run's output in DIR/runs/NNN\n"
    "                      (docs/study-format.md). An unstable run is a row, not an error. The runs\n"
    "                      are quiet unless --progress-after SECONDS (as run's); --max-memory as run's\n"
    "  generate slurry SPEC.json --out CASE.json\n"
    "                      write a coupled case of random grains in a sheared lapping gap (a fixed\n"
    "                      workpiece plate, a lapping plate at speed V, periodic x and z; the fluid,\n"
    "                      the grains' size spread and volume fraction, the seed: docs/slurry.md).\n"
    "                      The same spec gives the same case, byte for byte; a request the placement\n"
    "                      cannot honour is an error saying what to change\n"
    "\n"
    "Options:\n"
    "  -h, --help          print this help and exit\n"
    "  --version           print the version and exit\n"
    "\n"
    "Exit status: 0 success; 1 an error in the case or in writing the output (message on stderr); 2 a usage\n"
    "error or a missing file; 3 a run stopped as unstable (summary.json says why; the last good output is "
    "kept).\n"
    "The case format is described in docs/case-format.md.\n";

int usageError(const std::string& message) {
  std::cerr << "demsph: " << message << "\nTry 'demsph --help'.\n";
  return kUsageError;
}

/// The value of --max-memory, GiB > 0, in bytes; nullopt (after the usage message) if it is not one.
std::optional<std::size_t> parseMemory(const std::string& verb, const std::string& value) {
  double gib = -1.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), gib);
  if (ec != std::errc() || end != value.data() + value.size() || !(gib > 0.0) || !(gib < 1e9)) {
    usageError(verb + ": --max-memory expects a number of GiB > 0, found '" + value + "'");
    return std::nullopt;
  }
  return static_cast<std::size_t>(gib * double(std::size_t(1) << 30));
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

/// The case file argument: exists and is a regular file (else a usage error, exit 2).
std::optional<int> checkCaseFile(const std::string& arg) {
  const std::filesystem::path file(arg);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return usageError(arg + ": no such file");
  if (!std::filesystem::is_regular_file(file, ec)) return usageError(arg + ": not a regular file");
  return std::nullopt;
}

/// The value of --threads: a whole number >= 1 (else a usage error naming `verb`).
std::optional<int> parseThreads(const std::string& verb, const std::string& value, int& threads) {
  int n = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
  if (ec != std::errc() || end != value.data() + value.size() || n < 1)
    return usageError(verb + ": --threads expects a whole number >= 1, found '" + value + "'");
  threads = n;
  return std::nullopt;
}

/// The window fraction of the monitor called `name`.
double windowOf(const cases::CaseDef& def, const std::string& name) {
  for (const cases::MonitorDef& m : def.monitors)
    if (m.name == name) return m.window;
  return 0.0;
}

int runVerb(const std::vector<std::string>& args) {
  std::optional<std::string> caseFile, outDir;
  run::RunOptions options;
  int threads = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return kOk;
    }
    if (a == "--quiet") {
      options.quiet = true;
    } else if (a == "--threads") {
      if (i + 1 == args.size()) return usageError("run: --threads needs a value");
      if (threads) return usageError("run: --threads given twice");
      if (const auto bad = parseThreads("run", args[++i], threads)) return *bad;
    } else if (a == "--out" || a == "--progress-after" || a == "--max-memory") {
      if (i + 1 == args.size()) return usageError("run: " + a + " needs a value");
      const std::string& value = args[++i];
      if (a == "--max-memory") {
        const auto bytes = parseMemory("run", value);
        if (!bytes) return kUsageError;
        options.memoryBudget = *bytes;
      } else if (a == "--out") {
        if (outDir) return usageError("run: --out given twice");
        if (value.empty()) return usageError("run: --out needs a folder");
        outDir = value;
      } else {
        double seconds = -1.0;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seconds);
        if (ec != std::errc() || end != value.data() + value.size() || !(seconds >= 0.0) ||
            !std::isfinite(seconds)) {
          return usageError("run: --progress-after expects a number of seconds >= 0, found '" + value + "'");
        }
        options.progressAfter = seconds;
      }
    } else if (a.starts_with("-") && a.size() > 1) {
      return usageError("run: unknown option '" + a + "'");
    } else {
      if (caseFile) return usageError("run takes one case file, found '" + *caseFile + "' and '" + a + "'");
      caseFile = a;
    }
  }
  if (!caseFile) return usageError("run: no case file given");
  if (!outDir) return usageError("run: --out DIR is required (the folder for summary.json, series.csv, VTK)");
  // A previous run's summary goes first: if this run is refused, no summary says "ok" about it.
  run::removeStaleSummary(*outDir);
  if (const auto bad = checkCaseFile(*caseFile)) return *bad;
  const cases::CaseDef def = cases::readCase(*caseFile);
  options.outDir = *outDir;
  sph::setThreads(threads);
  const run::RunResult result = run::runCase(def, options);
  if (result.unstable) {
    std::cerr << "demsph: unstable: " << cases::shortenForMessage(result.summary.diagnostic, 4000) << "\n"
              << "demsph: stopped at t = " << result.summary.simTime << " s after " << result.summary.steps
              << " steps; the last good output (" << result.outputs << " output time"
              << (result.outputs == 1 ? "" : "s") << ") and summary.json (status \"unstable\") are in "
              << *outDir << '\n';
    return kUnstable;
  }
  // The monitors the case gives a reference value for: window mean beside the reference, on stdout.
  for (const io::MonitorResult& m : result.summary.monitors) {
    if (m.reference.empty()) continue;
    std::ostringstream line;
    line.precision(5);
    auto list = [&](const std::vector<double>& v) {
      if (v.size() == 1) {
        line << v[0];
        return;
      }
      line << '[';
      for (std::size_t i = 0; i < v.size(); ++i) line << (i ? ", " : "") << v[i];
      line << ']';
    };
    line << m.name << ": ";
    list(m.mean);
    line << ' ' << m.unit << " (mean of the last " << 100.0 * windowOf(def, m.name)
         << " % of the run); reference ";
    list(m.reference);
    line << ' ' << m.unit << " (" << m.referenceSource << "); mean/reference = ";
    std::vector<double> ratio;
    for (std::size_t i = 0; i < m.mean.size(); ++i)
      if (m.reference[i] != 0.0) ratio.push_back(m.mean[i] / m.reference[i]);
    if (ratio.empty())
      line << "- (reference 0)";
    else
      list(ratio);
    std::cout << line.str() << '\n';
  }
  return kOk;
}

/// `export liggghts CASE.json DIR`: DIR/in.liggghts, and how to run it on stdout.
int exportVerb(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) {
    std::cout << kUsage;
    return kOk;
  }
  if (args.empty()) return usageError("export needs a format: export liggghts CASE.json DIR");
  if (args[0] != "liggghts") return usageError("export: unknown format '" + args[0] + "' (known: liggghts)");
  if (args.size() != 3)
    return usageError("export liggghts takes a case file and a folder: export liggghts CASE.json DIR");
  if (const auto bad = checkCaseFile(args[1])) return *bad;
  if (args[2].empty()) return usageError("export liggghts: the folder name is empty");
  const cases::CaseDef def = cases::readCase(args[1]);
  const cases::LiggghtsDeck deck = cases::exportLiggghts(def);
  const std::filesystem::path file = cases::writeLiggghtsDeck(deck, args[2]);
  std::size_t atoms = 0;
  int types = 0;
  for (const cases::LiggghtsGroup& g : deck.groups) {
    atoms += g.atoms();
    types = std::max(types, g.type);
  }
  std::cout << "wrote " << file.string() << ": " << atoms << " atoms (" << types << " type"
            << (types == 1 ? "" : "s") << "), " << deck.steps << " steps of " << deck.dt << " s\n"
            << "run it serially:  cd " << args[2] << " && liggghts -in in.liggghts\n"
            << "or under MPI:     cd " << args[2] << " && mpirun -np 4 liggghts -in in.liggghts\n";
  if (!deck.files.empty()) {
    std::cout << "it writes log.liggghts";
    for (const std::string& f : deck.files) std::cout << ", " << f;
    std::cout << " (formats in the deck's comments)\n";
  }
  return kOk;
}

/// `study STUDY.json --out DIR`.
int studyVerb(const std::vector<std::string>& args) {
  std::optional<std::string> studyFile, outDir;
  int threads = 0;
  run::StudyRunOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return kOk;
    }
    if (a == "--out") {
      if (i + 1 == args.size() || args[i + 1].empty()) return usageError("study: --out needs a folder");
      if (outDir) return usageError("study: --out given twice");
      outDir = args[++i];
    } else if (a == "--threads") {
      if (i + 1 == args.size()) return usageError("study: --threads needs a value");
      if (threads) return usageError("study: --threads given twice");
      if (const auto bad = parseThreads("study", args[++i], threads)) return *bad;
    } else if (a == "--max-memory") {
      if (i + 1 == args.size()) return usageError("study: --max-memory needs a value");
      const auto bytes = parseMemory("study", args[++i]);
      if (!bytes) return kUsageError;
      options.memoryBudget = *bytes;
    } else if (a == "--progress-after") {
      if (i + 1 == args.size()) return usageError("study: --progress-after needs a value");
      const std::string& value = args[++i];
      double seconds = -1.0;
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seconds);
      if (ec != std::errc() || end != value.data() + value.size() || !(seconds >= 0.0) ||
          !std::isfinite(seconds))
        return usageError("study: --progress-after expects a number of seconds >= 0, found '" + value + "'");
      options.progressAfter = seconds;
    } else if (a.starts_with("-") && a.size() > 1) {
      return usageError("study: unknown option '" + a + "'");
    } else {
      if (studyFile)
        return usageError("study takes one study file, found '" + *studyFile + "' and '" + a + "'");
      studyFile = a;
    }
  }
  if (!studyFile) return usageError("study: no study file given");
  if (!outDir)
    return usageError("study: --out DIR is required (the folder for study.csv, study.json, runs/)");
  if (const auto bad = checkCaseFile(*studyFile)) return *bad;
  const run::StudyDef study = run::readStudy(*studyFile);
  sph::setThreads(threads);
  const std::vector<run::StudyRun> runs = run::runStudy(study, *outDir, std::cerr, options);
  std::size_t unstable = 0;
  for (const run::StudyRun& r : runs) unstable += r.status != "ok";
  std::cout << "study " << cases::shortenForMessage(study.name) << ": " << runs.size() << " runs ("
            << unstable << " unstable); " << *outDir << "/study.csv\n";
  return kOk;
}

int generateVerb(const std::vector<std::string>& args) {
  if (args.empty() || args[0] != "slurry")
    return usageError("generate: expected 'generate slurry SPEC.json --out CASE.json'");
  std::optional<std::string> specFile, outFile;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out") {
      if (i + 1 == args.size()) return usageError("generate slurry: --out needs a file name");
      if (outFile) return usageError("generate slurry: --out given twice");
      outFile = args[++i];
      if (outFile->empty()) return usageError("generate slurry: --out needs a file name");
    } else if (a.starts_with("-")) {
      return usageError("generate slurry: unknown option '" + a + "'");
    } else {
      if (specFile)
        return usageError("generate slurry takes one spec file, found '" + *specFile + "' and '" + a + "'");
      specFile = a;
    }
  }
  if (!specFile) return usageError("generate slurry: no spec file given");
  if (!outFile) return usageError("generate slurry: --out CASE.json is required");
  if (const auto bad = checkCaseFile(*specFile)) return *bad;
  const cases::SlurrySpec spec = cases::readSlurrySpec(*specFile);
  const nlohmann::json doc =
      cases::generateSlurryCase(spec, std::filesystem::path(*specFile).filename().string());
  const std::string text = cases::slurryCaseText(doc);
  std::ofstream out(*outFile, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw io::OutputError(*outFile + ": cannot write the case");
  std::cout << "generate slurry: " << doc.at("bodies").size() - 2 << " grains; " << *outFile << '\n';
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
  if (verb == "run") return runVerb(std::vector<std::string>(args.begin() + 1, args.end()));
  if (verb == "export") return exportVerb(std::vector<std::string>(args.begin() + 1, args.end()));
  if (verb == "generate") return generateVerb(std::vector<std::string>(args.begin() + 1, args.end()));
  if (verb == "study") return studyVerb(std::vector<std::string>(args.begin() + 1, args.end()));
  return usageError("unknown command '" + verb + "'");
}

}  // namespace

}  // namespace demsph::app

int main(int argc, char** argv) {
  // A message is cut at 4000 characters: the readers cut what they echo (keys, names, values), this is the
  // net for what a case repeats (a long name in several places).
  auto cut = [](const char* what) { return demsph::cases::shortenForMessage(what, 4000); };
  try {
    return demsph::app::run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const demsph::cases::CaseError& e) {
    std::cerr << "demsph: error: " << cut(e.what()) << '\n';
    return demsph::app::kCaseError;
  } catch (const demsph::io::OutputError& e) {
    std::cerr << "demsph: error: " << cut(e.what()) << '\n';
    return demsph::app::kCaseError;
  } catch (const std::exception& e) {
    std::cerr << "demsph: internal error: " << cut(e.what()) << '\n';
    return demsph::app::kCaseError;
  } catch (...) {
    std::cerr << "demsph: internal error (unknown exception)\n";
    return demsph::app::kCaseError;
  }
}
