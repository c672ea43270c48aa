#include "cases/case_reader.hpp"

#include <map>
#include <optional>
#include <type_traits>
#include <utility>

#include "geometry/shapes.hpp"

namespace demsph::cases {

namespace fs = std::filesystem;

namespace {

// ---- one reader per shape type (the JSON keys of each are listed in docs/case-format.md) ------------------

PlanesShape parseKind(std::type_identity<PlanesShape>, const JsonView& v) {
  v.checkObject({"type", "description", "source", "planes"});
  PlanesShape s;
  for (const JsonView& p : v.requireArray("planes", 1)) {
    const std::vector<double> c = p.asNumbers(4, "[nx,ny,nz,d]");
    const Vec3 n(c[0], c[1], c[2]);
    if (n.squaredNorm() == 0.0) p.expected("a plane [nx,ny,nz,d] with a non-zero normal");
    s.planes.push_back(geometry::Plane{n, c[3]});
  }
  return s;
}

HalfspacesShape parseKind(std::type_identity<HalfspacesShape>, const JsonView& v) {
  v.checkObject({"type", "description", "source", "vectors"});
  HalfspacesShape s;
  for (const JsonView& a : v.requireArray("vectors", 1)) {
    const Vec3 x = a.asVec3();
    if (x.squaredNorm() == 0.0) a.expected("a non-zero plane vector [ax,ay,az]");
    s.vectors.push_back(x);
  }
  return s;
}

BoxShape parseKind(std::type_identity<BoxShape>, const JsonView& v) {
  v.checkObject({"type", "description", "source", "size"});
  return BoxShape{v.at("size").asPositiveVec3()};
}

CubeShape parseKind(std::type_identity<CubeShape>, const JsonView& v) {
  v.checkObject({"type", "description", "source", "edge"});
  return CubeShape{v.requirePositive("edge")};
}

template <class Regular>
Regular parseRegular(const JsonView& v) {
  v.checkObject({"type", "description", "source", "circumradius"});
  return Regular{v.requirePositive("circumradius")};
}
TetrahedronShape parseKind(std::type_identity<TetrahedronShape>, const JsonView& v) {
  return parseRegular<TetrahedronShape>(v);
}
OctahedronShape parseKind(std::type_identity<OctahedronShape>, const JsonView& v) {
  return parseRegular<OctahedronShape>(v);
}
IcosahedronShape parseKind(std::type_identity<IcosahedronShape>, const JsonView& v) {
  return parseRegular<IcosahedronShape>(v);
}
DodecahedronShape parseKind(std::type_identity<DodecahedronShape>, const JsonView& v) {
  return parseRegular<DodecahedronShape>(v);
}

GeodesicSphereShape parseKind(std::type_identity<GeodesicSphereShape>, const JsonView& v) {
  v.checkObject({"type", "description", "source", "inradius", "level"});
  return GeodesicSphereShape{v.requirePositive("inradius"), v.requireInt("level", 0, 4)};
}

RandomShape parseKind(std::type_identity<RandomShape>, const JsonView& v) {
  v.checkObject({"type", "description", "source", "planes", "seed", "radius", "min_ratio"});
  RandomShape s;
  s.planes = v.requireInt("planes", 4, 200);
  s.seed = v.requireUInt64("seed");
  s.radius = v.requirePositive("radius");
  if (const auto r = v.find("min_ratio")) {
    s.minRatio = r->asDouble();
    if (!(s.minRatio > 0.0 && s.minRatio <= 1.0)) r->expected("a number in (0, 1]");
  }
  return s;
}

/// "type" → the matching ShapeKind alternative, or nullopt (one pass over the variant's alternatives).
template <std::size_t... I>
std::optional<ShapeKind> parseByType(const std::string& type, const JsonView& v, std::index_sequence<I...>) {
  std::optional<ShapeKind> out;
  auto tryKind = [&]<class Kind>(std::type_identity<Kind> tag) {
    if (type != Kind::kType) return false;
    out.emplace(parseKind(tag, v));
    return true;
  };
  (tryKind(std::type_identity<std::variant_alternative_t<I, ShapeKind>>{}) || ...);
  return out;
}

/// "planes", "halfspaces", ..., "file": every accepted "type", for the error message.
template <std::size_t... I>
std::string allTypeNames(std::index_sequence<I...>) {
  std::string names;
  auto add = [&](const char* name) { names += std::string(names.empty() ? "" : ", ") + '"' + name + '"'; };
  (add(std::variant_alternative_t<I, ShapeKind>::kType), ...);
  add(kFileShapeType);
  return names;
}

constexpr auto kShapeIndices = std::make_index_sequence<std::variant_size_v<ShapeKind>>{};

ShapeDef loadShapeFile(const JsonView& v, const fs::path& baseDir) {
  v.checkObject({"type", "description", "source", "path"});
  const JsonView pathView = v.at("path");
  fs::path file(pathView.asNonEmptyString());
  if (file.is_relative()) file = baseDir / file;
  file = file.lexically_normal();
  try {
    const nlohmann::json document = loadJsonFile(file);
    ShapeDef shape = parseShape(JsonView(document, file.string()), file.parent_path(), false);
    shape.location.referencedBy = v.where();
    if (const auto d = v.find("description")) shape.description = d->asString();
    return shape;
  } catch (const CaseError& e) {
    throw CaseError(std::string(e.what()) + " (in the shape file named at " + pathView.where() + ")");
  }
}

BodyDef parseBody(const JsonView& v, const fs::path& baseDir) {
  v.checkObject({"name", "shape", "position", "orientation", "density"});
  BodyDef body;
  body.name = v.at("name").asNonEmptyString();
  body.shape = parseShape(v.at("shape"), baseDir);
  body.position = v.optionalVec3("position", Vec3::Zero());
  body.orientation = v.optionalUnitQuaternion("orientation", Quat::Identity());
  if (const auto d = v.find("density")) {
    body.density = d->asPositive();
    body.hasDensity = true;
  }
  return body;
}

// ---- building ---------------------------------------------------------------------------------------------

using geometry::ConvexPolyhedron;
namespace shapes = geometry::shapes;

ConvexPolyhedron build(const PlanesShape& s, const std::string& name) {
  return ConvexPolyhedron::fromPlanes(s.planes, name);
}
ConvexPolyhedron build(const HalfspacesShape& s, const std::string& name) {
  return ConvexPolyhedron::fromPlaneVectors(s.vectors, name);
}
ConvexPolyhedron build(const BoxShape& s, const std::string&) {
  return shapes::box(s.size);
}
ConvexPolyhedron build(const CubeShape& s, const std::string&) {
  return shapes::cube(s.edge);
}
ConvexPolyhedron build(const TetrahedronShape& s, const std::string&) {
  return shapes::tetrahedron(s.circumradius);
}
ConvexPolyhedron build(const OctahedronShape& s, const std::string&) {
  return shapes::octahedron(s.circumradius);
}
ConvexPolyhedron build(const IcosahedronShape& s, const std::string&) {
  return shapes::icosahedron(s.circumradius);
}
ConvexPolyhedron build(const DodecahedronShape& s, const std::string&) {
  return shapes::dodecahedron(s.circumradius);
}
ConvexPolyhedron build(const GeodesicSphereShape& s, const std::string&) {
  return shapes::geodesicSphere(s.inradius, s.level);
}
ConvexPolyhedron build(const RandomShape& s, const std::string&) {
  return shapes::randomGrain(shapes::RandomGrainParams{s.planes, s.seed, s.radius, s.minRatio});
}

std::string shapeWhere(const ShapeDef& shape) {
  const SourceLocation& at = shape.location;
  return at.file + ": " + (at.path.empty() ? std::string("(root)") : at.path);
}

std::string shapeSuffix(const ShapeDef& shape) {
  return shape.location.referencedBy.empty()
             ? std::string()
             : " (in the shape file named at " + shape.location.referencedBy + ")";
}

}  // namespace

ShapeDef parseShape(const JsonView& v, const fs::path& baseDir, bool allowFile) {
  if (!v.json().is_object()) v.expected("a shape object {\"type\": ..., ...}");
  const JsonView typeView = v.at("type");
  const std::string type = typeView.asString();
  if (type == kFileShapeType) {
    if (!allowFile) typeView.fail("a shape file cannot itself be a \"file\" shape");
    return loadShapeFile(v, baseDir);
  }
  std::optional<ShapeKind> kind = parseByType(type, v, kShapeIndices);
  if (!kind) typeView.expected("a shape type, one of " + allTypeNames(kShapeIndices));
  ShapeDef shape;
  shape.kind = std::move(*kind);
  shape.location = SourceLocation{v.file(), v.path(), {}};
  shape.description = v.optionalString("description", "");
  shape.source = v.optionalString("source", "");
  return shape;
}

const char* shapeTypeName(const ShapeDef& shape) {
  return std::visit([](const auto& kind) { return std::decay_t<decltype(kind)>::kType; }, shape.kind);
}

geometry::ConvexPolyhedron buildShape(const ShapeDef& shape, const std::string& bodyName) {
  const std::string context = shapeWhere(shape) + ": body \"" + bodyName + "\": ";
  try {
    // The geometry library prefixes its messages with 'shape "<name>"': give it the shape type, the context
    // above already names the body.
    const std::string typeName = shapeTypeName(shape);
    ConvexPolyhedron poly = std::visit([&](const auto& kind) { return build(kind, typeName); }, shape.kind);
    if (poly.empty() || !(poly.volume() > 0.0)) {
      throw CaseError(context + "the " + shapeTypeName(shape) + " shape has no volume" + shapeSuffix(shape));
    }
    return poly;
  } catch (const geometry::GeometryError& e) {
    throw CaseError(context + e.what() + shapeSuffix(shape));
  } catch (const std::logic_error& e) {  // invalid_argument, domain_error, out_of_range from a generator
    throw CaseError(context + e.what() + shapeSuffix(shape));
  }
}

CaseDef parseCase(const nlohmann::json& document, const std::string& fileName, const fs::path& baseDir) {
  const JsonView root(document, fileName);
  root.checkObject({"name", "description", "bodies"});
  CaseDef def;
  def.file = fileName;
  def.name = root.at("name").asNonEmptyString();
  def.description = root.optionalString("description", "");
  std::map<std::string, std::string> firstPath;  // body name → path of the body that has it
  for (const JsonView& b : root.requireArray("bodies")) {
    BodyDef body = parseBody(b, baseDir);
    const auto [it, inserted] = firstPath.emplace(body.name, b.path());
    if (!inserted) {
      b.at("name").fail("duplicate body name \"" + body.name + "\" (already the name of " + it->second + ")");
    }
    def.bodies.push_back(std::move(body));
  }
  return def;
}

CaseDef readCase(const fs::path& file) {
  const nlohmann::json document = loadJsonFile(file);
  return parseCase(document, file.string(), file.parent_path());
}

}  // namespace demsph::cases
