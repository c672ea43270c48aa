#include "run/study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "cases/case_reader.hpp"
#include "cases/json_reader.hpp"
#include "io/number_format.hpp"
#include "io/summary.hpp"
#include "run/run_case.hpp"
#include "sph/parallel.hpp"

namespace demsph::run {

namespace fs = std::filesystem;
using cases::CaseError;
using cases::JsonView;
using nlohmann::json;

namespace {

/// A JSON pointer into the case document ("/model/kernel"), checked for syntax.
std::string parsePointer(const JsonView& where, const std::string& pointer) {
  try {
    (void)json::json_pointer(pointer);
  } catch (const json::exception&) {
    where.expected("a JSON pointer into the case (\"/model/kernel\", \"/fluid/spacing\", ...)");
  }
  if (pointer.empty()) where.expected("a JSON pointer below the case's root (\"/model/kernel\", ...)");
  if (std::count(pointer.begin(), pointer.end(), '/') > std::ptrdiff_t(cases::kMaxJsonDepth)) {
    where.fail("expected a JSON pointer into the case of at most " + std::to_string(cases::kMaxJsonDepth) +
               " levels (a case nests 6), found one of " +
               std::to_string(std::count(pointer.begin(), pointer.end(), '/')));
  }
  return pointer;
}

std::string labelOf(const json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

StudyAxis parseAxis(const JsonView& v) {
  if (!v.json().is_object()) v.expected("an axis {\"name\": ..., \"pointer\": ..., \"values\": [...]}");
  v.checkObject({"name", "pointer", "values"});
  StudyAxis axis;
  axis.name = v.at("name").asNonEmptyString();
  const std::optional<JsonView> pointer = v.find("pointer");
  const std::string ptr = pointer ? parsePointer(*pointer, pointer->asString()) : std::string();
  for (const JsonView& value : v.at("values").items(1)) {
    StudySetting s;
    if (pointer) {
      // Shorthand: every value goes to the one pointer, labelled by itself.
      s.label = labelOf(value.json());
      s.set.emplace_back(ptr, value.json());
    } else {
      if (!value.json().is_object())
        value.expected(
            "a setting {\"label\": ..., \"set\": {\"/json/pointer\": value, ...}} (or give the axis a "
            "\"pointer\" and plain values)");
      value.checkObject({"label", "set"});
      s.label = value.at("label").asNonEmptyString();
      const JsonView set = value.at("set");
      if (!set.json().is_object() || set.json().empty())
        set.expected("an object of at least one JSON pointer → value");
      for (const auto& [key, val] : set.json().items()) {
        const JsonView entry = set.at(key);
        s.set.emplace_back(parsePointer(entry, key), val);
      }
    }
    axis.settings.push_back(std::move(s));
  }
  std::set<std::string> labels;
  for (const StudySetting& s : axis.settings)
    if (!labels.insert(s.label).second)
      v.at("values").fail("two values of axis \"" + cases::shortenForMessage(axis.name) +
                          "\" have the label \"" + cases::shortenForMessage(s.label) + "\"");
  return axis;
}

std::string number(double x) {
  return io::formatNumber(x);
}

/// The labels of a run, "axis=label, axis=label" (each cut for a message).
std::string describe(const StudyDef& s, const std::vector<std::string>& labels) {
  std::string out;
  for (std::size_t a = 0; a < labels.size(); ++a)
    out += (a ? ", " : "") + cases::shortenForMessage(s.axes[a].name) + "=" +
           cases::shortenForMessage(labels[a]);
  return out;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

const char* statisticName(StudyStatistic st) {
  switch (st) {
    case StudyStatistic::Mean:
      return "mean";
    case StudyStatistic::Final:
      return "final";
    case StudyStatistic::Slope:
      return "slope";
  }
  return "";
}

/// The least-squares slope d/dt of the study's monitor column in a run's series.csv over the monitor's
/// window (the rows at t >= (1 − window) × the last row's time); NaN if fewer than two rows are there (a run
/// the watchdog stopped early).
double seriesSlope(const StudyDef& s, const cases::CaseDef& def, const fs::path& file) {
  const auto it = std::find_if(def.monitors.begin(), def.monitors.end(),
                               [&](const cases::MonitorDef& m) { return m.name == s.monitor; });
  const std::string column = cases::monitorColumns(*it).at(std::size_t(s.component));
  std::ifstream in(file);
  if (!in) throw io::OutputError(file.string() + ": cannot open the run's series");
  std::string line, cell;
  std::getline(in, line);
  std::size_t col = 0, found = std::string::npos;
  for (std::istringstream header(line); std::getline(header, cell, ','); ++col)
    if (cell == column) found = col;
  if (found == std::string::npos) throw io::OutputError(file.string() + ": no column \"" + column + "\"");
  std::vector<double> t, y;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double time = NAN, value = NAN;
    for (std::size_t c = 0; std::getline(row, cell, ','); ++c) {
      if (c == 0) time = std::stod(cell);
      if (c == found) value = std::stod(cell);
    }
    t.push_back(time);
    y.push_back(value);
  }
  if (t.empty()) return NAN;
  const double from = (1.0 - it->window) * t.back() * (1.0 - 1e-9);
  double n = 0, st = 0, sy = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) n += 1, st += t[i], sy += y[i];
  if (n < 2) return NAN;
  const double tm = st / n, ym = sy / n;
  double stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from) continue;
    stt += (t[i] - tm) * (t[i] - tm);
    sty += (t[i] - tm) * (y[i] - ym);
  }
  return sty / stt;
}

void writeTables(const StudyDef& s, const std::vector<StudyRun>& runs, const fs::path& dir) {
  std::ostringstream csv;
  csv << "run";
  for (const StudyAxis& a : s.axes) csv << ',' << csvField(a.name);
  csv << ",status,steps,sim_time_s,wall_s,cost,particle_steps_per_s,value,reference,rel_error\n";
  json rows = json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const StudyRun& r = runs[i];
    csv << i;
    for (const std::string& l : r.labels) csv << ',' << csvField(l);
    // The cost per simulated second; none (null) when it overflows (a simulated time near 5e-324 s).
    const double cost = r.simTime > 0.0 ? r.wallSeconds / r.simTime : 0.0;
    const bool costFinite = std::isfinite(cost);
    csv << ',' << r.status << ',' << r.steps << ',' << number(r.simTime) << ',' << number(r.wallSeconds)
        << ',' << (costFinite ? number(cost) : std::string()) << ',' << number(r.particleStepsPerSecond)
        << ',' << (std::isfinite(r.value) ? number(r.value) : std::string()) << ',' << number(r.reference)
        << ',' << (r.relError ? number(*r.relError) : std::string()) << '\n';
    json row;
    row["run"] = i;
    json labels = json::object();
    for (std::size_t a = 0; a < s.axes.size(); ++a) labels[s.axes[a].name] = r.labels[a];
    row["labels"] = labels;
    row["status"] = r.status;
    if (!r.diagnostic.empty()) row["diagnostic"] = r.diagnostic;
    row["steps"] = r.steps;
    row["sim_time_s"] = r.simTime;
    row["wall_s"] = r.wallSeconds;
    row["cost"] = costFinite ? json(cost) : json(nullptr);
    row["particle_steps_per_s"] = r.particleStepsPerSecond;
    row["value"] = std::isfinite(r.value) ? json(r.value) : json(nullptr);
    row["reference"] = r.reference;
    row["rel_error"] = r.relError ? json(*r.relError) : json(nullptr);
    rows.push_back(row);
  }
  json out;
  out["study"] = s.name;
  out["case"] = s.caseFile.string();
  out["monitor"] = s.monitor;
  out["component"] = s.component;
  out["statistic"] = statisticName(s.statistic);
  out["threads"] = sph::maxThreads();
  out["runs"] = rows;
  io::writeFileAtomically(dir / "study.csv", csv.str());
  io::writeFileAtomically(dir / "study.json", out.dump(2) + "\n");
}

/// The reference of the study's monitor and component in a run's case.
double referenceOf(const StudyDef& s, const cases::CaseDef& def, const std::string& run) {
  const auto it = std::find_if(def.monitors.begin(), def.monitors.end(),
                               [&](const cases::MonitorDef& m) { return m.name == s.monitor; });
  if (it == def.monitors.end()) {
    std::string names;
    for (const cases::MonitorDef& m : def.monitors) names += (names.empty() ? "\"" : ", \"") + m.name + "\"";
    throw CaseError(s.file + ": /monitor: " + run + ": the case has no monitor \"" + s.monitor +
                    "\" (its monitors: " + (names.empty() ? std::string("none") : names) + ")");
  }
  const std::size_t columns = cases::monitorColumns(*it).size();
  if (std::size_t(s.component) >= columns) {
    throw CaseError(s.file + ": /component: monitor \"" + s.monitor + "\" has " + std::to_string(columns) +
                    " value(s), so component " + std::to_string(s.component) + " does not exist");
  }
  if (s.statistic == StudyStatistic::Slope) {
    // The fit needs two output times in the window [(1 − window) end, end]: the outputs are k × interval.
    const double end = def.time->end, from = (1.0 - it->window) * end, interval = def.output.interval;
    int outputs = 1;  // the end
    for (double k = std::ceil(from / interval - 1e-9); k * interval < end * (1.0 - 1e-9) && outputs < 2;
         k += 1.0)
      ++outputs;
    if (outputs < 2) {
      throw CaseError(s.file + ": /statistic: " + run +
                      ": \"slope\" needs at least 2 output times in monitor \"" + s.monitor +
                      "\"'s window (the last " + number(it->window * end) + " s of the run), found " +
                      std::to_string(outputs) + "; lower output.interval or widen the window");
    }
    if (!s.reference) {
      throw CaseError(s.file +
                      ": /reference: missing: the statistic \"slope\" needs the study's own reference "
                      "(a monitor's reference is for its mean)");
    }
  }
  if (s.reference) return *s.reference;
  if (!it->reference) {
    throw CaseError(
        s.file + ": /reference: missing: monitor \"" + s.monitor +
        "\" of the case has no \"reference\"; give the study one, {\"value\": ..., \"source\": ...}");
  }
  if (std::size_t(s.component) >= it->reference->value.size()) {
    throw CaseError(s.file + ": /component: the reference of monitor \"" + s.monitor +
                    "\" has no component " + std::to_string(s.component));
  }
  return it->reference->value[std::size_t(s.component)];
}

}  // namespace

StudyDef readStudy(const fs::path& file) {
  const json doc = cases::loadJsonFile(file);
  const JsonView root(doc, file.string());
  if (!doc.is_object()) root.expected("a study object {\"name\", \"case\", \"monitor\", \"axes\", ...}");
  root.checkObject(
      {"name", "description", "case", "monitor", "component", "statistic", "reference", "set", "axes"});
  StudyDef s;
  s.file = file.string();
  s.name = root.at("name").asNonEmptyString();
  const JsonView caseView = root.at("case");
  s.caseFile = file.parent_path() / caseView.asNonEmptyString();
  std::error_code ec;
  if (!fs::is_regular_file(s.caseFile, ec)) caseView.fail("no such case file: " + s.caseFile.string());
  s.monitor = root.at("monitor").asNonEmptyString();
  s.component = root.optionalInt("component", 0, 0, 1 << 20);
  if (const auto st = root.find("statistic")) {
    const std::string v = st->asString();
    if (v == "mean")
      s.statistic = StudyStatistic::Mean;
    else if (v == "final")
      s.statistic = StudyStatistic::Final;
    else if (v == "slope")
      s.statistic = StudyStatistic::Slope;
    else
      st->expected(
          "\"mean\" (the monitor's window mean), \"final\" (its value at the end) or \"slope\" (the "
          "least-squares d/dt of its output series over its window)");
  }
  if (const auto ref = root.find("reference")) {
    if (!ref->json().is_object()) ref->expected("a reference {\"value\": [number], \"source\": [text]}");
    ref->checkObject({"value", "source"});
    s.reference = ref->at("value").asDouble();
    s.referenceSource = ref->optionalString("source", "");
    if (*s.reference == 0.0) ref->at("value").fail("a relative error needs a reference other than 0");
    if (!(std::abs(*s.reference) >= std::numeric_limits<double>::min())) {
      ref->at("value").fail(
          "a relative error needs a reference of magnitude at least 2.2e-308 (a normal double), found " +
          number(*s.reference));
    }
  }
  if (const auto set = root.find("set")) {
    if (!set->json().is_object()) set->expected("an object of JSON pointer → value, made in every run");
    for (const auto& [key, val] : set->json().items())
      s.common.set.emplace_back(parsePointer(set->at(key), key), val);
  }
  std::set<std::string> names;
  for (const JsonView& a : root.at("axes").items(1)) {
    StudyAxis axis = parseAxis(a);
    if (!names.insert(axis.name).second) a.at("name").fail("duplicate axis name \"" + axis.name + "\"");
    s.axes.push_back(std::move(axis));
  }
  return s;
}

namespace {

/// The settings of run i, one per axis, the last axis fastest.
std::vector<const StudySetting*> settingsOf(const StudyDef& s, std::size_t i) {
  std::vector<const StudySetting*> out(s.axes.size());
  for (std::size_t a = s.axes.size(); a-- > 0;) {
    out[a] = &s.axes[a].settings[i % s.axes[a].settings.size()];
    i /= s.axes[a].settings.size();
  }
  return out;
}

/// doc[pointer] = value, or a CaseError naming the study file, `who` (the setting) and the pointer when the
/// case has no place for it. An object may gain a member (a key the case leaves out, "/time/dt"; a missing
/// object on the way is made); an array only has its elements: an index past its end, or "-", is refused
/// (nlohmann's json_pointer would resize the array: "/bodies/100000000" allocated 19 GB before it refused).
void setAt(const StudyDef& s, json& doc, const std::string& pointer, const json& value,
           const std::string& who) {
  auto refuse = [&](const std::string& why) {
    throw CaseError(s.file + ": " + who + ": cannot set " + cases::shortenForMessage(pointer) +
                    " in the case " + s.caseFile.string() + ": " + why);
  };
  json* at = &doc;
  std::string done;  // the pointer up to `at`
  for (std::size_t from = 1; from <= pointer.size();) {
    const std::size_t to = std::min(pointer.find('/', from), pointer.size());
    std::string token;
    for (std::size_t i = from; i < to; ++i) {  // RFC 6901: ~1 is '/', ~0 is '~'
      if (pointer[i] == '~' && i + 1 < to && (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
        token += pointer[++i] == '1' ? '/' : '~';
      } else {
        token += pointer[i];
      }
    }
    if (at->is_null()) *at = json::object();
    if (at->is_object()) {
      at = &(*at)[token];
    } else if (at->is_array()) {
      auto digit = [](char c) { return c >= '0' && c <= '9'; };
      const bool digits = !token.empty() && token.size() <= 18 &&
                          std::all_of(token.begin(), token.end(), digit) &&
                          (token.size() == 1 || token[0] != '0');
      if (!digits || std::stoull(token) >= at->size()) {
        refuse((done.empty() ? std::string("the case's root") : cases::shortenForMessage(done)) +
               " is an array of " + std::to_string(at->size()) + " elements, and \"" +
               cases::shortenForMessage(token) +
               "\" is not the index of one of them (a study sets values; it does not add elements)");
      }
      at = &(*at)[std::stoull(token)];
    } else {
      refuse(cases::shortenForMessage(done) + " is " + cases::describeJson(*at) +
             ", not an object or an array");
    }
    done += pointer.substr(from - 1, to - from + 1);
    from = to + 1;
  }
  *at = value;
}

/// The case document of run i: the common settings, then the axes'.
json runCaseDoc(const StudyDef& s, const json& base, std::size_t i) {
  json doc = base;
  for (const auto& [pointer, value] : s.common.set) setAt(s, doc, pointer, value, "/set");
  const std::vector<const StudySetting*> settings = settingsOf(s, i);
  for (std::size_t a = 0; a < settings.size(); ++a)
    for (const auto& [pointer, value] : settings[a]->set)
      setAt(s, doc, pointer, value, "axis \"" + s.axes[a].name + "\", value \"" + settings[a]->label + "\"");
  return doc;
}

}  // namespace

std::size_t studyRunCount(const StudyDef& s) {
  std::size_t total = 1;
  for (const StudyAxis& a : s.axes) total *= a.settings.size();
  return total;
}

std::vector<std::string> studyRunLabels(const StudyDef& s, std::size_t i) {
  std::vector<std::string> labels;
  for (const StudySetting* setting : settingsOf(s, i)) labels.push_back(setting->label);
  return labels;
}

namespace {

std::string runName(const StudyDef& s, std::size_t i, const std::vector<std::string>& labels) {
  return "run " + std::to_string(i) + " (" + describe(s, labels) + ")";
}

cases::CaseDef readRunCase(const StudyDef& s, const json& doc, const std::string& what) {
  try {
    return cases::parseCase(doc, s.caseFile.string(), s.caseFile.parent_path());
  } catch (const CaseError& e) {
    throw CaseError(s.file + ": " + what + ": " + e.what());
  }
}

}  // namespace

std::vector<json> studyCases(const StudyDef& s) {
  const json base = cases::loadJsonFile(s.caseFile);
  std::vector<json> docs;
  for (std::size_t i = 0; i < studyRunCount(s); ++i) {
    json doc = runCaseDoc(s, base, i);
    const std::string what = runName(s, i, studyRunLabels(s, i));
    (void)referenceOf(s, readRunCase(s, doc, what), what);
    docs.push_back(std::move(doc));
  }
  return docs;
}

StudyRun runStudyPoint(const StudyDef& s, const json& caseDoc, std::size_t i, const fs::path& runDir,
                       std::ostream& log, const StudyRunOptions& options) {
  StudyRun row;
  row.labels = studyRunLabels(s, i);
  const std::string what = runName(s, i, row.labels);
  const cases::CaseDef def = readRunCase(s, caseDoc, what);
  row.reference = referenceOf(s, def, what);
  RunResult r;
  try {
    r = runCase(def, RunOptions{runDir, !options.progressAfter, options.progressAfter.value_or(2.0), &log,
                                options.memoryBudget});
  } catch (const CaseError& e) {
    throw CaseError(s.file + ": " + what + ": " + e.what());
  }
  const io::RunSummary& sum = r.summary;
  row.status = sum.status;
  row.diagnostic = sum.diagnostic;
  row.steps = sum.steps;
  row.simTime = sum.simTime;
  row.wallSeconds = sum.wallSeconds;
  row.particleStepsPerSecond =
      sum.wallSeconds > 0.0 ? double(sum.fluidParticles + sum.bodies) * double(sum.steps) / sum.wallSeconds
                            : 0.0;
  row.value = NAN;
  if (s.statistic == StudyStatistic::Slope) {
    row.value = seriesSlope(s, def, runDir / "series.csv");
  } else {
    for (const io::MonitorResult& m : sum.monitors) {
      if (m.name != s.monitor) continue;
      const std::vector<double>& v = s.statistic == StudyStatistic::Mean ? m.mean : m.final;
      if (std::size_t(s.component) < v.size()) row.value = v[std::size_t(s.component)];
    }
  }
  if (!r.unstable && std::isfinite(row.value)) {
    const double rel = std::abs(row.value - row.reference) / std::abs(row.reference);
    if (std::isfinite(rel)) {
      row.relError = rel;
    } else {
      row.diagnostic = "the relative error of value " + number(row.value) + " against the reference " +
                       number(row.reference) + " overflows a double";
    }
  }
  return row;
}

std::vector<StudyRun> runStudy(const StudyDef& s, const fs::path& outDir, std::ostream& log,
                               const StudyRunOptions& options) {
  const std::vector<json> docs = studyCases(s);  // every run's case, checked before the first run
  const std::size_t total = docs.size();
  std::error_code ec;
  fs::create_directories(outDir / "runs", ec);
  if (ec) throw io::OutputError((outDir / "runs").string() + ": cannot create the folder: " + ec.message());

  std::vector<StudyRun> runs;
  for (std::size_t i = 0; i < total; ++i) {
    std::string name = std::to_string(i);
    if (name.size() < 3) name.insert(0, 3 - name.size(), '0');  // runs/000, runs/001, ...
    runs.push_back(runStudyPoint(s, docs[i], i, outDir / "runs" / name, log, options));
    writeTables(s, runs, outDir);
    const StudyRun& row = runs.back();
    log << "study " << cases::shortenForMessage(s.name) << ": " << runName(s, i, row.labels) << ": "
        << row.status;
    if (row.relError) log << ", rel_error " << number(*row.relError);
    log << ", " << number(row.wallSeconds) << " s wall (" << i + 1 << "/" << total << ")\n";
  }
  return runs;
}

}  // namespace demsph::run
