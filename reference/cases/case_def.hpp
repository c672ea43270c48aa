// The definition of a case as read from its JSON file: plain aggregates with defaults, SI units throughout.
// The format (every key, unit, default and allowed value) is documented in docs/case-format.md.
//
// Meant to grow: later issues add top-level sections (fluid, domain, gravity, time, output, monitors, model)
// as new members of CaseDef, and per-body sections (velocity, material, motion) as new members of BodyDef,
// each with its own aggregate and its own key whitelist in case_reader.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "geometry/types.hpp"

namespace demsph::cases {

using geometry::Quat;
using geometry::Vec3;

/// Where a definition was read: the file and the JSON pointer path of its object.
struct SourceLocation {
  std::string file;          ///< file name as given (case file, or the shape file a "file" shape loaded)
  std::string path;          ///< JSON pointer of the object in that file ("" = the file's root)
  std::string referencedBy;  ///< for a shape loaded from a shape file: "<case file>: <path of the shape>"
};

// ---- shapes: one aggregate per JSON "type"; kType is that JSON name ---------------------------------------

/// General half-spaces n·x <= d; n need not be unit (the polyhedron normalises it).
struct PlanesShape {
  static constexpr const char* kType = "planes";
  std::vector<geometry::Plane> planes;  ///< n (any length > 0) and d [|n|·m, i.e. m for a unit n]
};

/// The paper's plane vectors a_α (Eq. 1): (x − a_α)·a_α <= 0, a_α ≠ 0.
struct HalfspacesShape {
  static constexpr const char* kType = "halfspaces";
  std::vector<Vec3> vectors;  ///< [m]
};

/// Axis-aligned box centred on the frame origin.
struct BoxShape {
  static constexpr const char* kType = "box";
  Vec3 size = Vec3::Ones();  ///< edge lengths along x, y, z [m]
};

/// Cube centred on the frame origin.
struct CubeShape {
  static constexpr const char* kType = "cube";
  double edge = 1.0;  ///< [m]
};

/// Regular solids centred on the frame origin, sized by the circumradius.
struct TetrahedronShape {
  static constexpr const char* kType = "tetrahedron";
  double circumradius = 1.0;  ///< [m]
};
struct OctahedronShape {
  static constexpr const char* kType = "octahedron";
  double circumradius = 1.0;  ///< [m]
};
struct IcosahedronShape {
  static constexpr const char* kType = "icosahedron";
  double circumradius = 1.0;  ///< [m]
};
struct DodecahedronShape {
  static constexpr const char* kType = "dodecahedron";
  double circumradius = 1.0;  ///< [m]
};

/// Polyhedron circumscribed about a sphere: 20·4^level tangent planes (geometry::shapes::geodesicSphere).
struct GeodesicSphereShape {
  static constexpr const char* kType = "geodesic_sphere";
  double inradius = 1.0;  ///< [m]
  int level = 1;          ///< subdivision level, 0 … 4 [-]
};

/// The paper's random abrasive grain (geometry::shapes::randomGrain).
struct RandomShape {
  static constexpr const char* kType = "random";
  int planes = 18;         ///< number of planes, 4 … 200 [-]
  std::uint64_t seed = 0;  ///< random stream seed [-]
  double radius = 1.0;     ///< largest plane distance [m]
  double minRatio = 0.7;   ///< smallest plane distance / radius, in (0, 1] [-]
};

/// Every shape type, in the order the documentation lists them. A "file" shape is not a kind of its own:
/// the reader replaces it by the shape object the file holds.
using ShapeKind =
    std::variant<PlanesShape, HalfspacesShape, BoxShape, CubeShape, TetrahedronShape, OctahedronShape,
                 IcosahedronShape, DodecahedronShape, GeodesicSphereShape, RandomShape>;

/// JSON name of the "file" shape type (resolved while reading).
inline constexpr const char* kFileShapeType = "file";

/// A shape, written in its own (body) frame, and where it was read (for error messages).
struct ShapeDef {
  ShapeKind kind = CubeShape{};
  SourceLocation location;
  std::string description;  ///< the optional "description" text
  std::string source;       ///< the optional "source" text: how the shape was made
};

struct BodyDef {
  std::string name;  ///< unique, non-empty
  ShapeDef shape;
  Vec3 position = Vec3::Zero();         ///< origin of the shape's frame in the world [m]
  Quat orientation = Quat::Identity();  ///< body → world rotation, unit [-]
  double density = 1.0;                 ///< [kg/m³]; 1 gives the geometric moments
  bool hasDensity = false;              ///< whether the file gave "density"
};

struct CaseDef {
  std::string name;             ///< the case's "name" [-]
  std::string description;      ///< the optional "description" text
  std::string file;             ///< the case file's name as given (prefix of error messages)
  std::vector<BodyDef> bodies;  ///< in file order (contacts name the earlier body A)
};

}  // namespace demsph::cases
