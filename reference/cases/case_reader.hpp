// Reading a case file (docs/case-format.md) into a CaseDef, and building the shapes it defines. Every problem
// is a CaseError naming the file and the JSON path (see json_reader.hpp for the format). The work is split by
// job: case_parse.cpp parses the sections into the aggregates of case_def.hpp, case_checks.cpp checks them
// against each other (and what `run` needs), monitor_table.cpp holds the monitor types, case_build.cpp builds
// the shapes and a body's initial velocities.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cases/case_def.hpp"
#include "cases/json_reader.hpp"
#include "cases/monitor_table.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace demsph::cases {

/// Every speed a case gives or implies is below the speed of light [m/s]: the solvers are Newtonian, and a
/// speed near 1e308 overflows the kinetic energy (½ m v²) at t = 0.
inline constexpr double kSpeedOfLight = 299792458.0;

/// Read and check the case file `file`; shape files it names are read relative to its folder.
CaseDef readCase(const std::filesystem::path& file);

/// Check an already parsed case document. `fileName` prefixes the messages; `baseDir` is the folder
/// relative "file" shape paths are resolved against.
CaseDef parseCase(const nlohmann::json& document, const std::string& fileName,
                  const std::filesystem::path& baseDir);

/// Read one shape object (the value of a body's "shape", or a shape file's root). `baseDir` resolves a
/// "file" shape's path; `allowFile` is false inside a shape file (a shape file cannot name another).
ShapeDef parseShape(const JsonView& shape, const std::filesystem::path& baseDir, bool allowFile = true);

/// The JSON "type" name of a shape.
const char* shapeTypeName(const ShapeDef& shape);

/// A body's velocities at t = 0: its "velocity" and "angular_velocity" when free, zero when fixed, the
/// motion's when prescribed.
struct BodyVelocities {
  Vec3 velocity = Vec3::Zero();         ///< of the centroid, world [m/s]
  Vec3 angularVelocity = Vec3::Zero();  ///< world [rad/s]
};
BodyVelocities initialVelocities(const BodyDef& body);

/// "x", "y" or "z".
const char* axisName(Axis axis);

/// The polyhedron of `shape` in its own frame. A GeometryError (empty, unbounded, flat, ...) becomes a
/// CaseError "<file>: <path of the shape>: body "<bodyName>": <geometry message>".
geometry::ConvexPolyhedron buildShape(const ShapeDef& shape, const std::string& bodyName);

/// buildShape once per distinct shape (the same type and numbers, bit for bit): a case of 500 bodies of one
/// level-3 geodesic sphere (1280 planes clipped, ~0.1 s) built it 500 times. The polyhedra live as long as
/// the cache.
class ShapeCache {
 public:
  const geometry::ConvexPolyhedron& build(const ShapeDef& shape, const std::string& bodyName);

 private:
  std::map<std::string, geometry::ConvexPolyhedron> built_;
};

/// The radius of a "sphere" shape [m]; nullopt for every polyhedral shape.
std::optional<double> sphereRadius(const ShapeDef& shape);

}  // namespace demsph::cases
