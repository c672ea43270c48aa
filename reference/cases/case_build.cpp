// Building what a case defines: the polyhedron of each shape (once per distinct shape), and the velocities a
// body starts with.
#include <stdexcept>
#include <type_traits>

#include "cases/case_reader.hpp"
#include "geometry/shapes.hpp"

namespace demsph::cases {

namespace {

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
ConvexPolyhedron build(const SphereShape& s, const std::string&) {
  return shapes::geodesicSphere(s.radius, 2);  // the picture; the DEM uses the sphere itself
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

std::optional<double> sphereRadius(const ShapeDef& shape) {
  if (const auto* s = std::get_if<SphereShape>(&shape.kind)) return s->radius;
  return std::nullopt;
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

namespace {

/// The bytes of every number of a shape, after its type: equal keys, equal shapes.
std::string shapeKey(const ShapeDef& shape) {
  std::string key = shapeTypeName(shape);
  auto add = [&](auto x) { key.append(reinterpret_cast<const char*>(&x), sizeof x); };
  auto addVec = [&](const Vec3& v) { add(v[0]), add(v[1]), add(v[2]); };
  std::visit(
      [&]<class Kind>(const Kind& k) {
        if constexpr (std::is_same_v<Kind, PlanesShape>) {
          for (const geometry::Plane& p : k.planes) addVec(p.normal), add(p.offset);
        } else if constexpr (std::is_same_v<Kind, HalfspacesShape>) {
          for (const Vec3& a : k.vectors) addVec(a);
        } else if constexpr (std::is_same_v<Kind, BoxShape>) {
          addVec(k.size);
        } else if constexpr (std::is_same_v<Kind, CubeShape>) {
          add(k.edge);
        } else if constexpr (std::is_same_v<Kind, GeodesicSphereShape>) {
          add(k.inradius), add(k.level);
        } else if constexpr (std::is_same_v<Kind, SphereShape>) {
          add(k.radius);
        } else if constexpr (std::is_same_v<Kind, RandomShape>) {
          add(k.planes), add(k.seed), add(k.radius), add(k.minRatio);
        } else {
          add(k.circumradius);  // the regular solids
        }
      },
      shape.kind);
  return key;
}

}  // namespace

const geometry::ConvexPolyhedron& ShapeCache::build(const ShapeDef& shape, const std::string& bodyName) {
  const std::string key = shapeKey(shape);
  if (const auto it = built_.find(key); it != built_.end()) return it->second;
  return built_.emplace(key, buildShape(shape, bodyName)).first->second;
}

BodyVelocities initialVelocities(const BodyDef& body) {
  return std::visit(
      [&]<class Motion>(const Motion& m) -> BodyVelocities {
        if constexpr (std::is_same_v<Motion, FreeMotion>) {
          return {body.velocity, body.angularVelocity};
        } else if constexpr (std::is_same_v<Motion, FixedMotion>) {
          return {Vec3::Zero(), Vec3::Zero()};
        } else {
          return {m.velocity, m.angularVelocity};
        }
      },
      body.motion);
}

}  // namespace demsph::cases
