#include "cases/monitor_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <type_traits>
#include <utility>
#include <variant>

#include "cases/parse_helpers.hpp"

namespace demsph::cases {

namespace {

// ---- the parsers of the rows ------------------------------------------------------------------------------

/// A monitor with no keys of its own.
template <class Kind>
MonitorKind parseBare(const JsonView&, const MonitorContext&) {
  return Kind{};
}

/// The string at `v` if it is one of `names`; otherwise fail, listing them (`none` when there are none).
std::string parseName(const JsonView& v, const std::vector<std::string>& names, const std::string& oneOf,
                      const std::string& none) {
  const std::string name = v.json().is_string() ? v.asString() : std::string();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
    v.expected(names.empty() && !none.empty() ? none : oneOf + list);
  }
  return name;
}

/// A monitor of one body, named by "body".
template <class Kind>
MonitorKind parseBodyMonitor(const JsonView& v, const MonitorContext& context) {
  return Kind{parseName(v.at("body"), context.bodyNames, "the name of a body, one of ", "")};
}

MonitorKind parseWallForce(const JsonView& v, const MonitorContext& context) {
  return WallForceMonitor{parseName(v.at("wall"), context.wallNames,
                                    "the name of a wall of fluid.walls, one of ",
                                    "the name of a wall, but the fluid has no \"walls\"")};
}

ProfileBins parseBins(const JsonView& v) {
  ProfileBins bins;
  bins.axis = parseAxis(v.at("axis"));
  bins.bins = v.requireInt("bins", 1, 100000);
  if (const auto r = v.find("range")) {
    const std::vector<JsonView> ends = r->json().is_array() ? r->items() : std::vector<JsonView>{};
    if (ends.size() != 2) r->expected("[lo, hi] along the axis [m]");
    const double lo = ends[0].asDouble(), hi = ends[1].asDouble();
    if (!(hi > lo)) r->expected("[lo, hi] with hi > lo [m]");
    bins.range = std::array<double, 2>{lo, hi};
  }
  return bins;
}

MonitorKind parseVelocityProfile(const JsonView& v, const MonitorContext&) {
  const ProfileBins bins = parseBins(v);
  return VelocityProfileMonitor{bins, parseAxis(v.at("component"))};
}

MonitorKind parsePressureProfile(const JsonView& v, const MonitorContext&) {
  return PressureProfileMonitor{parseBins(v)};
}

MonitorKind parseContactCount(const JsonView& v, const MonitorContext&) {
  ContactCountMonitor m;
  if (const auto b = v.find("between")) {
    const std::string between = b->json().is_string() ? b->asString() : std::string();
    if (between == "free")
      m.between = ContactsBetween::Free;
    else if (between != "all")
      b->expected("\"all\" (every contact) or \"free\" (between two free bodies)");
  }
  return m;
}

// The slurry's monitors (docs/slurry.md).

MonitorKind parseRelativeViscosity(const JsonView& v, const MonitorContext& context) {
  RelativeViscosityMonitor m;
  m.body = parseName(v.at("body"), context.bodyNames, "the name of a body, one of ", "");
  m.gap = v.requirePositive("gap");
  m.speed = v.requireDouble("speed");
  if (m.speed == 0.0 || !(std::abs(m.speed) < 299792458.0))
    v.at("speed").expected("a non-zero speed [m/s] below the speed of light (V of eta A V / s)");
  m.area = v.requirePositive("area");
  m.axis = parseAxis(v.at("axis"));
  return m;
}

MonitorKind parseBodyLoadSplit(const JsonView& v, const MonitorContext& context) {
  return BodyLoadSplitMonitor{parseName(v.at("body"), context.bodyNames, "the name of a body, one of ", ""),
                              parseAxis(v.at("axis"))};
}

MonitorKind parseContactHistogram(const JsonView& v, const MonitorContext& context) {
  ContactHistogramMonitor m;
  m.body = parseName(v.at("body"), context.bodyNames, "the name of a body, one of ", "");
  m.bins = v.requireInt("bins", 1, 100000);
  const JsonView r = v.at("range");
  const std::vector<JsonView> ends = r.json().is_array() ? r.items() : std::vector<JsonView>{};
  if (ends.size() != 2) r.expected("[lo, hi] of the normal force [N]");
  const double lo = ends[0].asDouble(), hi = ends[1].asDouble();
  if (!(hi > lo)) r.expected("[lo, hi] with hi > lo [N]");
  m.range = {lo, hi};
  return m;
}

MonitorKind parseBodyStatistics(const JsonView& v, const MonitorContext& context) {
  const JsonView list = v.at("bodies");
  if (!list.json().is_array() || list.json().empty())
    list.expected("a non-empty array of body names [\"NAME\", ...]");
  BodyStatisticsMonitor m;
  for (const JsonView& item : list.items()) {
    std::string name = parseName(item, context.bodyNames, "the name of a body, one of ", "");
    if (std::find(m.bodies.begin(), m.bodies.end(), name) != m.bodies.end())
      item.expected("a body not already in the list");
    m.bodies.push_back(std::move(name));
  }
  return m;
}

// ---- the table --------------------------------------------------------------------------------------------

constexpr MonitorKey kBodyKeys[] = {{"body", true}};
constexpr MonitorKey kWallKeys[] = {{"wall", true}};
constexpr MonitorKey kVelocityProfileKeys[] = {
    {"axis", true}, {"component", true}, {"bins", true}, {"range", false}};
constexpr MonitorKey kPressureProfileKeys[] = {{"axis", true}, {"bins", true}, {"range", false}};
constexpr MonitorKey kContactCountKeys[] = {{"between", false}};
constexpr MonitorKey kRelativeViscosityKeys[] = {
    {"body", true}, {"gap", true}, {"speed", true}, {"area", true}, {"axis", true}};
constexpr MonitorKey kBodyLoadSplitKeys[] = {{"body", true}, {"axis", true}};
constexpr MonitorKey kContactHistogramKeys[] = {{"body", true}, {"bins", true}, {"range", true}};
constexpr MonitorKey kBodyStatisticsKeys[] = {{"bodies", true}};

template <class Kind, std::size_t I = 0>
constexpr std::size_t kindIndexOf() {
  if constexpr (std::is_same_v<std::variant_alternative_t<I, MonitorKind>, Kind>) {
    return I;
  } else {
    return kindIndexOf<Kind, I + 1>();
  }
}

template <class Kind>
constexpr MonitorType row(MonitorSide side, std::span<const MonitorKey> keys, MonitorColumns columns,
                          std::string_view unit,
                          MonitorKind (*parse)(const JsonView&, const MonitorContext&)) {
  return MonitorType{Kind::kType, kindIndexOf<Kind>(), side, keys, columns, unit, parse};
}

using enum MonitorSide;
using enum MonitorColumns;

constexpr MonitorType kMonitorTypes[] = {
    row<KineticEnergyMonitor>(Any, {}, Scalar, "J", parseBare<KineticEnergyMonitor>),
    row<TotalMomentumMonitor>(Fluid, {}, Vector, "kg m/s", parseBare<TotalMomentumMonitor>),
    row<DensityRangeMonitor>(Fluid, {}, Range, "kg/m^3", parseBare<DensityRangeMonitor>),
    row<MaxMachMonitor>(Fluid, {}, Scalar, "-", parseBare<MaxMachMonitor>),
    row<VelocityProfileMonitor>(Fluid, kVelocityProfileKeys, Bins, "m/s", parseVelocityProfile),
    row<PressureProfileMonitor>(Fluid, kPressureProfileKeys, Bins, "Pa", parsePressureProfile),
    row<BodyPositionMonitor>(Bodies, kBodyKeys, Vector, "m", parseBodyMonitor<BodyPositionMonitor>),
    row<BodyVelocityMonitor>(Bodies, kBodyKeys, Vector, "m/s", parseBodyMonitor<BodyVelocityMonitor>),
    row<BodyAngularVelocityMonitor>(Bodies, kBodyKeys, Vector, "rad/s",
                                    parseBodyMonitor<BodyAngularVelocityMonitor>),
    row<BodyForceMonitor>(Bodies, kBodyKeys, Vector, "N", parseBodyMonitor<BodyForceMonitor>),
    row<BodyTorqueMonitor>(Bodies, kBodyKeys, Vector, "N m", parseBodyMonitor<BodyTorqueMonitor>),
    row<ContactCountMonitor>(Bodies, kContactCountKeys, Scalar, "-", parseContactCount),
    row<WallForceMonitor>(Walls, kWallKeys, Vector, "N", parseWallForce),
    // the slurry's (docs/slurry.md)
    row<RelativeViscosityMonitor>(Coupled, kRelativeViscosityKeys, Scalar, "-", parseRelativeViscosity),
    row<BodyLoadSplitMonitor>(Bodies, kBodyLoadSplitKeys, Split, "N", parseBodyLoadSplit),
    row<ContactHistogramMonitor>(Bodies, kContactHistogramKeys, Scalar, "-", parseContactHistogram),
    row<BodyStatisticsMonitor>(Bodies, kBodyStatisticsKeys, Statistics, "m/s, rad/s", parseBodyStatistics),
    row<PowerBalanceMonitor>(Bodies, {}, Power, "W (kinetic_*: J)", parseBare<PowerBalanceMonitor>),
};

constexpr bool inKindOrder() {
  for (std::size_t i = 0; i < std::size(kMonitorTypes); ++i)
    if (kMonitorTypes[i].kindIndex != i) return false;
  return true;
}
static_assert(std::size(kMonitorTypes) == std::variant_size_v<MonitorKind>, "one row per MonitorKind");
static_assert(inKindOrder(), "the rows in the order of MonitorKind");

// ---- which cases take a row -------------------------------------------------------------------------------

/// Whether a case with (`fluid`, `bodies`) lists the row in its messages.
bool listedIn(const MonitorType& t, bool fluid, bool bodies) {
  switch (t.side) {
    case Any:
      return true;
    case Fluid:
      return fluid;
    case Walls:
      return fluid && !bodies;  // a case with bodies has no fluid.walls (the reader refuses them)
    case Bodies:
      return bodies;
    case Coupled:
      return fluid && bodies;
  }
  return false;
}

/// "\"kinetic_energy\", \"total_momentum\", ...": the rows a case with (`fluid`, `bodies`) lists.
std::string typeList(bool fluid, bool bodies) {
  std::string names;
  for (const MonitorType& t : kMonitorTypes)
    if (listedIn(t, fluid, bodies)) names.append(names.empty() ? "\"" : ", \"").append(t.type).append("\"");
  return names;
}

MonitorDef parseMonitor(const std::string& name, const JsonView& v, const MonitorContext& context) {
  if (!v.json().is_object()) v.expected("a monitor object {\"type\": ..., ...}");
  const JsonView typeView = v.at("type");
  const std::string type = typeView.asString();
  // A fluid case takes the fluid types, a DEM case (bodies, no fluid) the DEM types, and a coupled case (a
  // fluid and bodies) every type.
  const bool bodies = !context.bodyNames.empty();
  const MonitorType* t = findMonitorType(type);
  if (!t) {
    if (!context.fluid) typeView.expected("a DEM monitor type, one of " + typeList(false, true));
    typeView.expected("a monitor type, one of " + typeList(true, bodies));
  }
  if ((t->side == Fluid || t->side == Walls) && !context.fluid) {
    typeView.expected("a DEM monitor type (this case has bodies and no \"fluid\"), one of " +
                      typeList(false, true));
  }
  if ((t->side == Bodies || t->side == Coupled) && !bodies) {
    typeView.expected("a fluid monitor type (this case has no bodies), one of " + typeList(true, false));
  }
  if (t->side == Coupled && !context.fluid) {  // η A V / s needs the fluid's η
    typeView.expected("a DEM monitor type (\"" + type + "\" needs a fluid: a coupled case), one of " +
                      typeList(false, true));
  }
  std::vector<std::string_view> allowed{"type", "window"};
  for (const MonitorKey& k : t->keys) allowed.push_back(k.name);
  allowed.push_back("reference");
  v.checkObject(allowed);
  for (const MonitorKey& k : t->keys)
    if (k.required) v.at(k.name);  // "missing (required key)"

  MonitorDef monitor;
  monitor.name = name;
  monitor.path = v.path();
  monitor.kind = t->parse(v, context);
  if (const auto w = v.find("window")) {
    monitor.window = w->asDouble();
    if (!(monitor.window > 0.0 && monitor.window <= 1.0)) w->expected("a fraction of the run in (0, 1]");
  }
  if (const auto r = v.find("reference")) {
    r->checkObject({"value", "source"});
    const std::size_t columns = monitorColumns(monitor).size();
    MonitorReference ref;
    const JsonView value = r->at("value");
    if (value.json().is_array()) {
      for (const JsonView& x : value.items()) ref.value.push_back(x.asDouble());
    } else {
      ref.value.push_back(value.asDouble());
    }
    if (ref.value.size() != columns) {
      value.expected(columns == 1 ? std::string("one number (the monitor has one column)")
                                  : "an array of " + std::to_string(columns) +
                                        " numbers, one per column of the monitor");
    }
    ref.source = r->at("source").asNonEmptyString();
    monitor.reference = std::move(ref);
  }
  return monitor;
}

}  // namespace

std::span<const MonitorType> monitorTypes() {
  return kMonitorTypes;
}

const MonitorType* findMonitorType(std::string_view type) {
  for (const MonitorType& t : kMonitorTypes)
    if (t.type == type) return &t;
  return nullptr;
}

const MonitorType& monitorType(const MonitorKind& kind) {
  return kMonitorTypes[kind.index()];  // the rows are in the order of MonitorKind (static_assert above)
}

std::vector<std::string> monitorColumns(const MonitorDef& monitor) {
  const std::string& n = monitor.name;
  switch (monitorType(monitor.kind).columns) {
    case Scalar:
      return {n};
    case Vector:
      return {n + "_x", n + "_y", n + "_z"};
    case Range:
      return {n + "_min", n + "_max"};
    case Split:
      return {n + "_contact", n + "_fluid"};
    case Statistics: {
      std::vector<std::string> columns;
      for (const char* q : {"_v_mean_", "_v_std_", "_w_mean_", "_w_std_"})
        for (const char* k : {"x", "y", "z"}) columns.push_back(n + q + k);
      return columns;
    }
    case Bins: {
      const int bins = std::visit(
          []<class Kind>(const Kind& k) {
            if constexpr (std::is_base_of_v<ProfileBins, Kind>) {
              return k.bins;
            } else {
              return 0;  // a Bins row is a ProfileBins kind
            }
          },
          monitor.kind);
      std::vector<std::string> columns;
      for (int i = 0; i < bins; ++i) columns.push_back(n + "_" + std::to_string(i));
      return columns;
    }
    case Power: {
      std::vector<std::string> columns;
      for (std::string_view suffix : kPowerBalanceColumns) columns.push_back(n + "_" + std::string(suffix));
      return columns;
    }
  }
  return {};
}

std::vector<MonitorDef> parseMonitors(const JsonView& v, const MonitorContext& context) {
  if (!v.json().is_object()) v.expected("an object of monitors {NAME: {\"type\": ...}, ...}");
  std::vector<MonitorDef> monitors;
  std::map<std::string, std::string> columnOwner{{"time", "the time column"}};
  for (const auto& [name, value] : v.json().items()) {
    const JsonView m(value, v.file(), v.path() + "/" + escapePointerToken(name));
    const bool valid = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    });
    if (!valid)
      m.fail("a monitor name (a series.csv column) must be letters, digits and '_', found \"" +
             shortenForMessage(name) + "\"");
    // Its columns would read "time_x" ... beside the time column: a reader of series.csv could not tell them
    // apart.
    if (name == "time") m.fail("a monitor may not be named \"time\": series.csv's first column is the time");
    MonitorDef monitor = parseMonitor(name, m, context);
    for (const std::string& column : monitorColumns(monitor)) {
      const auto [it, inserted] = columnOwner.emplace(column, m.path());
      if (!inserted) m.fail("its series.csv column \"" + column + "\" is already " + it->second);
    }
    monitors.push_back(std::move(monitor));
  }
  return monitors;
}

}  // namespace demsph::cases
