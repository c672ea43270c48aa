// demsph_fuzz: the command line under hostile input (issue 16). Seeded mutants of the shipped cases, studies
// and shapes (json_mutator.hpp) are run through the CLI verbs as child processes (inspect; run with a short
// end time; export liggghts; study), each with a wall-time limit, and every run must:
//   - exit with a documented code, 0 … 3 (docs/case-format.md), and not on a signal (a crash);
//   - finish within the time limit (a run still stepping at the limit is "slow", not a failure, when its
//     progress line shows it would finish within demsph's step limit; anything else is a hang);
//   - print no "internal error" (an exception the reader or the scene should have turned into a refusal);
//   - when it refuses (exit 1 or 2), name a file and, for an error in a JSON file, the place in it (a JSON
//     pointer, "(root)", or a line and column), in a message of at most 64 KiB;
//   - write no NaN or infinity into any output file (or, for inspect, on stdout);
//   - not leave a summary.json saying "ok" after a refusal (the fuzzer puts a stale one there first), and
//     leave one that says "ok" (exit 0) or "unstable" (exit 3) after a run;
//   - (export) write a deck whose `run N` is round(time.end / dt).
// Mutant i draws from std::mt19937_64 seeded with (seed, i): `--only i` reproduces it. Failures are kept in
// WORK/failures/m<i>/ (the mutant, the command and its stderr). Exit status 0 when nothing failed.
//
//   demsph_fuzz --demsph build/bin/demsph --data data --work /some/dir [--seed 16] [--count 300]
//               [--first 0] [--only I] [--timeout 10] [--memory-mb 4096] [--budget-gib 1] [--verbose]
// --memory-mb limits each child's address space (RLIMIT_AS; 0: none); --budget-gib is passed to run and study
// as
// --max-memory, below it, so that demsph refuses what the limit would make a bad_alloc. --no-study-progress
// (and
// --budget-gib 0) for a demsph without those options (main before issue 16).
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/child_process.hpp"
#include "fuzz/json_mutator.hpp"

namespace demsph::verification::fuzz {

namespace {

namespace fs = std::filesystem;

/// The step count above which demsph refuses a run (docs/case-format.md, "Time"): a run still stepping at the
/// time limit whose projected step count is within it is slow, not hung [-].
constexpr double kMaxSteps = 1e9;
/// A refusal message longer than this is a failure (an echoed value not cut) [B].
constexpr std::size_t kMaxMessageBytes = 64 * 1024;

struct Options {
  fs::path demsph, data, work;
  std::uint64_t seed = 16;
  std::size_t first = 0, count = 300;
  std::optional<std::size_t> only;
  double timeout = 10.0;
  std::size_t memoryMb = 4096;
  double budgetGib = 0.0;     ///< passed as run's and study's --max-memory (0: not passed)
  bool studyProgress = true;  ///< pass study --progress-after 0 (a demsph before it had no such option)
  bool verbose = false;
};

struct Base {
  fs::path file;  ///< in the work tree
  DocKind kind = DocKind::Case;
  Json doc;               ///< shortened for a run (cases, studies)
  double shortEnd = 0.0;  ///< the end time mutants of a case or a shape run to [s]
};

struct Failure {
  std::size_t mutant = 0;
  std::string base, verb, category, detail;
  std::vector<std::string> what;
};

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  return line.size() > 300 ? line.substr(0, 300) + "..." : line;
}

/// True if `text` holds nan, inf or infinity as a word (any case, with a sign or not).
bool hasNonFinite(const std::string& text) {
  auto alnum = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 0; i + 3 <= text.size(); ++i) {
    if (i > 0 && alnum(text[i - 1])) continue;
    const std::string w{lower(text[i]), lower(text[i + 1]), lower(text[i + 2])};
    if (w != "nan" && w != "inf") continue;
    std::size_t end = i + 3;
    if (w == "inf" && text.size() >= i + 8) {
      std::string rest;
      for (std::size_t k = i + 3; k < i + 8; ++k) rest += lower(text[k]);
      if (rest == "inity") end = i + 8;
    }
    if (end == text.size() || !alnum(text[end])) return true;
  }
  return false;
}

/// The files under `dir` (recursively) and their first 256 MiB, scanned for non-finite numbers.
std::optional<std::string> nonFiniteFile(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    if (hasNonFinite(readFile(e.path()))) return e.path().filename().string();
  }
  return std::nullopt;
}

/// A refusal names a file and, in it, a place: "<file>.json: /json/pointer: ...", "(root)", "line L, column
/// C", or a statement about the whole file ("cannot open", "not a regular file", ...).
bool located(const std::string& err) {
  static const std::regex kPlace(
      R"((\.json|/dev/[a-z]+|special/[a-z_.]+|/|\.\.\.\([0-9]+ characters\))(: | \()((/[^ \n]*|\(root\)|line [0-9]+, column [0-9]+)[:, )]|cannot |not a |no such |is a |is [0-9]|read error|holds |contains ))");
  return std::regex_search(err, kPlace);
}

struct Check {
  std::string category, detail;
};

/// Run `args` and check it; `outDir` is where it writes (may be empty).
std::optional<Check> runAndCheck(const Options& o, const std::vector<std::string>& args, const fs::path& cwd,
                                 const fs::path& outDir, const std::string& verb, bool& slow) {
  ChildLimits limits;
  limits.seconds = o.timeout;
  limits.addressSpaceBytes = o.memoryMb << 20;
  std::vector<std::string> argv{o.demsph.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const ChildResult r = runChild(argv, cwd, o.work / "child", limits);
  if (r.timedOut) {
    // The last progress line: "demsph: step S, t = T s of E s ...": projected steps S E / T.
    static const std::regex kProgress(R"(demsph: step ([0-9]+), t = ([^ ]+) s of ([^ ]+) s)");
    double projected = INFINITY;
    for (auto it = std::sregex_iterator(r.err.begin(), r.err.end(), kProgress); it != std::sregex_iterator();
         ++it) {
      const double s = std::atof((*it)[1].str().c_str()), t = std::atof((*it)[2].str().c_str()),
                   e = std::atof((*it)[3].str().c_str());
      projected = t > 0.0 ? s * e / t : INFINITY;
    }
    if (projected <= kMaxSteps) {
      slow = true;
      return std::nullopt;
    }

    return Check{"hang", "no result after " + std::to_string(o.timeout) + " s; " + firstLine(r.err)};
  }
  if (r.signal != 0) return Check{"crash", "signal " + std::to_string(r.signal) + "; " + firstLine(r.err)};
  if (r.exitCode < 0 || r.exitCode > 3)
    return Check{"exit code", "exit " + std::to_string(r.exitCode) + "; " + firstLine(r.err)};
  if (r.err.find("internal error") != std::string::npos || r.err.find("internal:") != std::string::npos ||
      r.err.find("terminate called") != std::string::npos)
    return Check{"internal error",
                 firstLine(r.err.substr(r.err.find("internal") == std::string::npos
                                            ? 0
                                            : r.err.rfind('\n', r.err.find("internal")) + 1))};
  if (r.errBytes > kMaxMessageBytes)
    return Check{"long message", std::to_string(r.errBytes) + " bytes on stderr"};
  const bool refused = r.exitCode == 1 || r.exitCode == 2;
  if (refused && !located(r.err)) return Check{"unlocated", firstLine(r.err)};
  if (const auto f = nonFiniteFile(outDir)) return Check{"non-finite output", *f};
  if (verb == "inspect" && hasNonFinite(r.out)) return Check{"non-finite output", "stdout"};
  if (verb == "run") {
    const fs::path summary = outDir / "summary.json";
    const std::string text = fs::exists(summary) ? readFile(summary) : std::string();
    const bool ok = text.find("\"status\": \"ok\"") != std::string::npos;
    const bool stale = text.find("\"case\": \"stale\"") != std::string::npos;
    if (refused && ok)
      return Check{"stale summary", "a refused run (exit " + std::to_string(r.exitCode) +
                                        ") left summary.json saying ok; " + firstLine(r.err)};
    if (r.exitCode == 0 && (!ok || stale))
      return Check{"bad summary", "exit 0 without a fresh summary.json saying ok"};
    if (r.exitCode == 3 && text.find("\"status\": \"unstable\"") == std::string::npos)
      return Check{"bad summary", "exit 3 without a summary.json saying unstable"};
  }
  if (verb == "export" && r.exitCode == 0) {
    // "run           N   # round(time.end / dt) = round(E / D)"
    static const std::regex kRun(
        R"(\nrun +([0-9]+) +# round\(time\.end / dt\) = round\(([^ ]+) / ([^ )]+)\))");
    std::smatch m;
    const std::string deck = readFile(outDir / "in.liggghts");
    if (!std::regex_search(deck, m, kRun)) return Check{"bad deck", "no run line"};
    const double steps = std::strtod(m[1].str().c_str(), nullptr);
    const double want = std::strtod(m[2].str().c_str(), nullptr) / std::strtod(m[3].str().c_str(), nullptr);
    if (!(want < 2147483647.5) || std::abs(steps - std::max(1.0, std::round(want))) > 0.5)
      return Check{"bad deck", "run " + m[1].str() + " for time.end / dt = " + std::to_string(want)};
  }
  return std::nullopt;
}

/// "m<i>" (GCC 12 warns falsely, -Wrestrict, about "m" + std::to_string(i)).
std::string mutantName(std::size_t i) {
  std::string name = std::to_string(i);
  name.insert(name.begin(), 'm');
  return name;
}

std::vector<std::string> kCategories = {"crash",       "hang",         "internal error",    "exit code",
                                        "unlocated",   "long message", "non-finite output", "stale summary",
                                        "bad summary", "bad deck"};

/// The end time a run of `caseFile` reaches in about three steps: the step of a run of 1e-9 of its end time,
/// as summary.json reports it, × 3 (at most the case's end); 1e-3 of the end if that run fails.
double calibrate(const Options& o, const fs::path& caseFile, const Json& doc) {
  const double end = doc["time"]["end"].get<double>();
  Json probe = doc;
  probe["time"]["end"] = end * 1e-9;
  probe["output"] = Json{{"interval", end * 1e-9}, {"vtk", false}};
  const fs::path file = caseFile.parent_path() / (caseFile.stem().string() + "~probe.json");
  writeFile(file, probe.dump());
  const fs::path out = o.work / "probe";
  fs::remove_all(out);
  ChildLimits limits;
  limits.seconds = 60.0;
  const ChildResult r = runChild({o.demsph.string(), "run", file.string(), "--out", out.string(), "--quiet"},
                                 o.work, o.work / "child", limits);
  fs::remove(file);
  double shortEnd = end * 1e-3;
  if (r.exitCode == 0) {
    try {
      const double dt = Json::parse(readFile(out / "summary.json"))["dt"].get<double>();
      if (dt > 0.0) shortEnd = std::min(end, 3.0 * dt);
    } catch (const std::exception&) {
    }
  }
  fs::remove_all(out);
  return shortEnd;
}

/// The case of a shape: one free body of that shape (`path`, relative to the case) moving at 0.1 m/s.
Json shapeCase(const std::string& path, double end) {
  Json body = {{"name", "grain"},
               {"shape", {{"type", "file"}, {"path", path}}},
               {"density", 2500},
               {"velocity", {0, 0, -0.1}},
               {"material", {{"E", 1e8}, {"nu", 0.3}}}};
  return Json{{"name", "shape_fuzz"},
              {"bodies", Json::array({body})},
              {"model", {{"friction", "none"}}},
              {"time", {{"end", end}}},
              {"output", {{"interval", end / 2}, {"vtk", true}}}};
}

std::vector<Base> loadBases(const Options& o) {
  std::vector<Base> bases;
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(o.work / "tree"))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    Base b;
    b.file = f;
    const std::string rel = fs::relative(f, o.work / "tree").string();
    b.kind = rel.starts_with("studies/")              ? DocKind::Study
             : f.parent_path().filename() == "shapes" ? DocKind::Shape
                                                      : DocKind::Case;
    try {
      b.doc = Json::parse(readFile(f));
    } catch (const std::exception&) {
      continue;  // a deliberately broken file of data/cases/bad
    }
    if (b.kind == DocKind::Case && b.doc.is_object() && b.doc.contains("time") && b.doc["time"].is_object() &&
        b.doc["time"].contains("end") && b.doc["time"]["end"].is_number() &&
        b.doc["time"]["end"].get<double>() > 0) {
      b.shortEnd = calibrate(o, f, b.doc);
      b.doc["time"]["end"] = b.shortEnd;
      if (!b.doc.contains("output") || !b.doc["output"].is_object()) b.doc["output"] = Json::object();
      b.doc["output"]["interval"] = b.shortEnd / 2;
    } else if (b.kind == DocKind::Shape) {
      const fs::path probe = f.parent_path() / "shape~probe.json";
      const Json c = shapeCase(f.filename().string(), 1.0);
      writeFile(probe, c.dump());
      b.shortEnd = calibrate(o, probe, c);
      fs::remove(probe);
    } else if (b.kind == DocKind::Study && b.doc.is_object() && b.doc.contains("case") &&
               b.doc["case"].is_string()) {
      const fs::path caseFile = (f.parent_path() / b.doc["case"].get<std::string>()).lexically_normal();
      try {
        const Json c = Json::parse(readFile(caseFile));
        const double end = calibrate(o, caseFile, c);
        if (!b.doc.contains("set")) b.doc["set"] = Json::object();
        b.doc["set"]["/time/end"] = end;
        b.doc["set"]["/output/interval"] = end / 10;
      } catch (const std::exception&) {
      }
      // At most 2 × 2 runs: the first two values of the first two axes, the first of the others.
      if (b.doc.contains("axes") && b.doc["axes"].is_array()) {
        for (std::size_t a = 0; a < b.doc["axes"].size(); ++a) {
          Json& values = b.doc["axes"][a]["values"];
          if (values.is_array() && values.size() > (a < 2 ? 2u : 1u))
            values.erase(values.begin() + (a < 2 ? 2 : 1), values.end());
        }
      }
    }
    bases.push_back(std::move(b));
  }
  return bases;
}

/// Files to put where a "path" or "case" names a file: a FIFO, a character device, a folder, a 100 MB file,
/// an empty file, a missing one.
SpecialFiles makeSpecialFiles(const Options& o) {
  const fs::path dir = o.work / "special";
  fs::create_directories(dir / "folder");
  mkfifo((dir / "fifo").c_str(), 0644);
  writeFile(dir / "empty.json", "");
  { std::ofstream big(dir / "big.json"); }
  fs::resize_file(dir / "big.json", 100u << 20);  // sparse: zeros
  SpecialFiles s;
  s.paths = {(dir / "fifo").string(),
             "/dev/zero",
             "/dev/null",
             (dir / "folder").string(),
             (dir / "big.json").string(),
             (dir / "empty.json").string(),
             (dir / "missing.json").string(),
             "/",
             ""};
  return s;
}

int fuzz(const Options& o) {
  std::error_code ec;
  fs::remove_all(o.work, ec);
  fs::create_directories(o.work / "tree");
  for (const char* sub : {"cases", "shapes", "studies"})
    fs::copy(o.data / sub, o.work / "tree" / sub, fs::copy_options::recursive);
  const SpecialFiles special = makeSpecialFiles(o);
  const std::vector<Base> bases = loadBases(o);
  std::cout << "demsph_fuzz: " << bases.size() << " base documents from " << o.data.string() << ", seed "
            << o.seed << '\n'
            << std::flush;

  std::map<std::string, std::size_t> counts, exits;
  std::vector<Failure> failures;
  std::size_t invocations = 0, slowCount = 0;
  const std::size_t from = o.only ? *o.only : o.first, to = o.only ? *o.only + 1 : o.first + o.count;
  for (std::size_t i = from; i < to; ++i) {
    std::seed_seq seq{std::uint64_t(o.seed), std::uint64_t(i)};
    std::mt19937_64 rng(seq);
    const Base& base = bases[std::uniform_int_distribution<std::size_t>(0, bases.size() - 1)(rng)];
    const Mutant m = mutate(base.doc, base.kind, special, rng);
    const std::string name = mutantName(i);
    const std::string tag = "~" + name;
    const fs::path mutantFile = base.file.parent_path() / (base.file.stem().string() + tag + ".json");
    writeFile(mutantFile, m.text);
    fs::path caseFile = mutantFile;
    if (base.kind == DocKind::Shape) {
      caseFile = base.file.parent_path() / ("shape" + tag + ".json");
      writeFile(caseFile, shapeCase(mutantFile.filename().string(), base.shortEnd).dump());
    }
    const fs::path out = o.work / "out" / name;
    struct Call {
      std::string verb;
      std::vector<std::string> args;
      fs::path dir;
    };
    std::vector<Call> calls;
    if (base.kind == DocKind::Study) {
      calls.push_back(
          {"study", {"study", mutantFile.string(), "--out", (out / "study").string()}, out / "study"});
      if (o.studyProgress) calls.back().args.insert(calls.back().args.end(), {"--progress-after", "0"});
    } else {
      calls.push_back({"inspect", {"inspect", caseFile.string()}, fs::path()});
      calls.push_back({"run",
                       {"run", caseFile.string(), "--out", (out / "run").string(), "--progress-after", "0"},
                       out / "run"});
      const std::string rel = fs::relative(base.file, o.work / "tree").string();
      if (base.kind == DocKind::Case && (rel.find("liggghts") != std::string::npos || rng() % 4 == 0))
        calls.push_back(
            {"export", {"export", "liggghts", caseFile.string(), (out / "export").string()}, out / "export"});
    }
    if (o.budgetGib > 0.0) {
      for (Call& c : calls) {
        if (c.verb != "run" && c.verb != "study") continue;
        std::ostringstream gib;
        gib << o.budgetGib;
        c.args.push_back("--max-memory");
        c.args.push_back(gib.str());
      }
    }
    bool failed = false;
    for (const Call& c : calls) {
      if (c.verb == "run") {  // a stale summary of an earlier run, saying ok
        fs::create_directories(c.dir);
        writeFile(c.dir / "summary.json", "{\n  \"case\": \"stale\",\n  \"status\": \"ok\"\n}\n");
      }
      bool slow = false;
      const std::optional<Check> bad = runAndCheck(o, c.args, o.work, c.dir, c.verb, slow);
      ++invocations;
      slowCount += slow;
      if (!bad) continue;
      failed = true;
      ++counts[bad->category];
      failures.push_back(Failure{i, fs::relative(base.file, o.work / "tree").string(), c.verb, bad->category,
                                 bad->detail, m.what});
      const fs::path keep = o.work / "failures" / name;
      fs::create_directories(keep);
      if (m.text.size() < (8u << 20)) writeFile(keep / mutantFile.filename(), m.text);
      std::ostringstream note;
      note << "base " << failures.back().base << "\n";
      for (const std::string& w : m.what) note << "mutation " << w << "\n";
      note << "command demsph";
      for (const std::string& a : c.args) note << ' ' << a;
      note << "\n" << bad->category << ": " << bad->detail << "\n";
      writeFile(keep / (c.verb + ".txt"), note.str());
    }
    if (o.verbose || failed) {
      std::cout << "mutant " << i << " (" << fs::relative(base.file, o.work / "tree").string() << "): ";
      for (std::size_t k = 0; k < m.what.size(); ++k) std::cout << (k ? "; " : "") << m.what[k];
      std::cout << (failed ? "  FAILED" : "") << '\n';
      if (failed)
        for (std::size_t k = failures.size(); k-- > 0 && failures[k].mutant == i;)
          std::cout << "    " << failures[k].verb << ": " << failures[k].category << ": "
                    << failures[k].detail << '\n';
      std::cout << std::flush;
    }
    fs::remove(mutantFile, ec);
    if (caseFile != mutantFile) fs::remove(caseFile, ec);
    fs::remove_all(out, ec);
  }

  std::cout << "demsph_fuzz: " << (to - from) << " mutants, " << invocations << " runs of demsph, "
            << slowCount << " slow (still stepping at the " << o.timeout
            << " s limit, within the step limit)\n";
  std::size_t total = 0;
  for (const std::string& c : kCategories) {
    std::cout << "  " << c << ": " << counts[c] << '\n';
    total += counts[c];
  }
  std::cout << "demsph_fuzz: " << total << " failures"
            << (total ? " (kept in " + (o.work / "failures").string() + ")" : "") << '\n';
  return total == 0 ? 0 : 1;
}

}  // namespace

}  // namespace demsph::verification::fuzz

int main(int argc, char** argv) {
  using namespace demsph::verification::fuzz;
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "demsph_fuzz: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--demsph")
      o.demsph = value();
    else if (a == "--data")
      o.data = value();
    else if (a == "--work")
      o.work = value();
    else if (a == "--seed")
      o.seed = std::stoull(value());
    else if (a == "--count")
      o.count = std::stoull(value());
    else if (a == "--first")
      o.first = std::stoull(value());
    else if (a == "--only")
      o.only = std::stoull(value());
    else if (a == "--timeout")
      o.timeout = std::stod(value());
    else if (a == "--memory-mb")
      o.memoryMb = std::stoull(value());
    else if (a == "--budget-gib")
      o.budgetGib = std::stod(value());
    else if (a == "--no-study-progress")
      o.studyProgress = false;
    else if (a == "--verbose")
      o.verbose = true;
    else {
      std::cerr << "demsph_fuzz: unknown argument '" << a << "'\n";
      return 2;
    }
  }
  if (o.demsph.empty() || o.data.empty() || o.work.empty()) {
    std::cerr << "usage: demsph_fuzz --demsph DEMSPH --data DATA_DIR --work WORK_DIR [--seed S] [--count N] "
                 "[--first I] [--only I] [--timeout SECONDS] [--memory-mb MB] [--budget-gib GIB] "
                 "[--no-study-progress] "
                 "[--verbose]\n";
    return 2;
  }
  o.demsph = std::filesystem::absolute(o.demsph);
  o.data = std::filesystem::absolute(o.data);
  o.work = std::filesystem::absolute(o.work);
  try {
    return fuzz(o);
  } catch (const std::exception& e) {
    std::cerr << "demsph_fuzz: " << e.what() << '\n';
    return 2;
  }
}
