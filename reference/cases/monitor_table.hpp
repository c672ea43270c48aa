// The monitor types of a case's "monitors" (docs/case-format.md, "Monitors"), one row each in one table:
// the JSON "type", the side of the case it measures (hence which cases take it), its own keys (required or
// not), its parser, its series.csv columns and its unit. The reader parses a monitor from its row, the
// "expected one of ..." messages list the rows, `run` takes the columns, the unit and the side from it, and a
// test holds docs/case-format.md's monitor tables to it. A new monitor type is one aggregate in case_def.hpp
// (its kType, in MonitorKind) and one row.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cases/case_def.hpp"
#include "cases/json_reader.hpp"

namespace demsph::cases {

/// What a monitor measures, and so which cases take it.
enum class MonitorSide {
  Any,    ///< the fluid or the bodies, whichever the case has (kinetic_energy): every case
  Fluid,  ///< the fluid: fluid and coupled cases
  Walls,  ///< fluid.walls, which only a fluid case (no bodies) can have: taken where there is a fluid, listed
          ///< in the messages of fluid cases only
  Bodies,   ///< the bodies: DEM and coupled cases
  Coupled,  ///< the bodies in the fluid (relative_viscosity): coupled cases only, sampled with the bodies
};

/// The series.csv columns of a monitor named NAME.
enum class MonitorColumns {
  Scalar,      ///< NAME
  Vector,      ///< NAME_x, NAME_y, NAME_z
  Range,       ///< NAME_min, NAME_max
  Bins,        ///< NAME_0 … NAME_<bins−1>
  Split,       ///< NAME_contact, NAME_fluid
  Statistics,  ///< NAME_v_mean_{x,y,z}, NAME_v_std_{x,y,z}, NAME_w_mean_{x,y,z}, NAME_w_std_{x,y,z}
  Power,       ///< NAME_input, NAME_viscous, NAME_contact, NAME_compression, NAME_contact_elastic,
               ///< NAME_kinetic_fluid, NAME_kinetic_bodies (power_balance; kPowerBalanceColumns)
};

/// The column suffixes of a power_balance monitor, in order: five powers [W], then two energies [J].
inline constexpr std::string_view kPowerBalanceColumns[] = {
    "input", "viscous", "contact", "compression", "contact_elastic", "kinetic_fluid", "kinetic_bodies"};

/// What the monitors of a case may name: whether it has a fluid, its bodies, its fluid's walls.
struct MonitorContext {
  bool fluid = false;
  std::vector<std::string> bodyNames;
  std::vector<std::string> wallNames;  ///< fluid.walls
};

/// A key of a monitor type besides "type", "window" and "reference" (which every monitor takes).
struct MonitorKey {
  std::string_view name;
  bool required;
};

/// One monitor type.
struct MonitorType {
  std::string_view type;  ///< the JSON "type" (the aggregate's kType)
  std::size_t kindIndex;  ///< its alternative in MonitorKind
  MonitorSide side;
  std::span<const MonitorKey> keys;  ///< in the order the "allowed keys" message lists them
  MonitorColumns columns;
  std::string_view unit;  ///< as summary.json writes it
  /// The monitor's kind from its object: called with every required key present and no unknown key.
  MonitorKind (*parse)(const JsonView& monitor, const MonitorContext& context);
};

/// Every monitor type, in the order of MonitorKind (the order in which messages and the docs list them).
std::span<const MonitorType> monitorTypes();

/// The row of a JSON "type", or nullptr.
const MonitorType* findMonitorType(std::string_view type);

/// The row of a parsed monitor.
const MonitorType& monitorType(const MonitorKind& kind);

/// The CSV column names of a monitor, one per component: "<name>" for a scalar, "<name>_x" … for a vector,
/// "<name>_min", "<name>_max" for a density range, "<name>_0" … "<name>_<bins−1>" for a profile.
std::vector<std::string> monitorColumns(const MonitorDef& monitor);

/// The "monitors" object of a case: each name checked (letters, digits, '_'; not "time"; no column shared),
/// each monitor read from its row.
std::vector<MonitorDef> parseMonitors(const JsonView& monitors, const MonitorContext& context);

}  // namespace demsph::cases
