#include "cases/case_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>

#include "geometry/shapes.hpp"
#include "io/number_format.hpp"

namespace demsph::cases {

namespace fs = std::filesystem;

namespace {

/// Refuse the speed `speed` [m/s] of the value at `v` if it is not below the speed of light.
void checkSpeed(const JsonView& v, double speed, const std::string& what) {
  if (speed < kSpeedOfLight) return;
  std::ostringstream out;
  out.precision(4);
  out << "expected " << what << " below the speed of light, 2.998e8 m/s (the solvers are Newtonian), found "
      << describeJson(v.json()) << " (" << speed << " m/s)";
  v.fail(out.str());
}

/// The vector at `key` of `v` (a velocity [m/s]), or `fallback`; below the speed of light.
Vec3 optionalVelocity(const JsonView& v, std::string_view key, const Vec3& fallback) {
  const auto x = v.find(key);
  if (!x) return fallback;
  const Vec3 velocity = x->asVec3();
  checkSpeed(*x, velocity.norm(), "a velocity");
  return velocity;
}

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

SphereShape parseKind(std::type_identity<SphereShape>, const JsonView& v) {
  v.checkObject({"type", "radius", "description", "source"});
  return SphereShape{v.requirePositive("radius")};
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

/// A number >= 0 at `key` of `v`, or `fallback` when absent.
double optionalNonNegative(const JsonView& v, std::string_view key, double fallback, std::string_view what) {
  const auto x = v.find(key);
  if (!x) return fallback;
  const double value = x->asDouble();
  if (!(value >= 0.0)) x->expected(what);
  return value;
}

kernels::Material parseMaterial(const JsonView& v) {
  if (!v.json().is_object())
    v.expected("a material object {\"E\": [Pa], \"nu\": [-], \"damping\": [s/m], \"restitution\": [-], "
               "\"friction\": [-]}");
  v.checkObject({"E", "nu", "damping", "restitution", "friction"});
  kernels::Material m;
  m.E = v.requirePositive("E");
  const JsonView nu = v.at("nu");
  m.nu = nu.asDouble();
  if (!(m.nu >= 0.0 && m.nu < 0.5)) nu.expected("a Poisson's ratio in [0, 0.5)");
  m.damping = optionalNonNegative(v, "damping", 0.0, "a damping coefficient c >= 0 [s/m]");
  m.friction = optionalNonNegative(v, "friction", 0.0, "a friction coefficient >= 0");
  if (const auto e = v.find("restitution")) {
    m.restitution = e->asDouble();
    if (!(m.restitution > 0.0 && m.restitution <= 1.0)) e->expected("a coefficient of restitution in (0, 1]");
  }
  return m;
}

MotionDef parseMotion(const JsonView& v) {
  constexpr std::string_view kExpected =
      "\"free\", \"fixed\" or {\"type\": \"prescribed\", \"velocity\": [vx,vy,vz], \"angular_velocity\": "
      "[wx,wy,wz]}";
  if (v.json().is_string()) {
    const std::string name = v.asString();
    if (name == FreeMotion::kType) return FreeMotion{};
    if (name == FixedMotion::kType) return FixedMotion{};
    v.expected(kExpected);
  }
  if (!v.json().is_object()) v.expected(kExpected);
  const JsonView typeView = v.at("type");
  if (!typeView.json().is_string() || typeView.asString() != PrescribedMotion::kType) {
    typeView.expected("\"prescribed\" (a free or fixed body is written \"motion\": \"free\" or \"fixed\")");
  }
  v.checkObject({"type", "velocity", "angular_velocity"});
  return PrescribedMotion{optionalVelocity(v, "velocity", Vec3::Zero()),
                          v.optionalVec3("angular_velocity", Vec3::Zero())};
}

/// The most copies a tile may hold (a guard against a typo such as [2000, 1, 2000]) [-].
constexpr std::int64_t kMaxTileCopies = 1000000;

/// A body's "tile": {"counts": [nx, ny, nz], "pitch": [px, py, pz]} (TileDef); both keys required.
TileDef parseTile(const JsonView& v) {
  if (!v.json().is_object()) {
    v.expected("a tile object {\"counts\": [nx,ny,nz] (integers >= 1), \"pitch\": [px,py,pz] (> 0) [m]}");
  }
  v.checkObject({"counts", "pitch"});
  TileDef tile;
  const JsonView counts = v.at("counts");
  if (!counts.json().is_array() || counts.json().size() != 3) {
    counts.expected("an array of 3 copy counts [nx,ny,nz], integers >= 1");
  }
  const std::vector<JsonView> countItems = counts.items();
  std::int64_t copies = 1;
  for (int k = 0; k < 3; ++k) {
    tile.counts[k] = countItems[k].asInt(1, static_cast<int>(kMaxTileCopies));
    copies *= tile.counts[k];
  }
  if (copies > kMaxTileCopies) {
    counts.fail("expected at most " + std::to_string(kMaxTileCopies) + " copies in all, found " +
                describeJson(counts.json()) + " (" + std::to_string(tile.counts[0]) + " × " +
                std::to_string(tile.counts[1]) + " × " + std::to_string(tile.counts[2]) + " = " +
                std::to_string(copies) + " copies)");
  }
  const JsonView pitch = v.at("pitch");
  if (!pitch.json().is_array() || pitch.json().size() != 3) {
    pitch.expected("an array of 3 offsets [px,py,pz] between neighbouring copies, each > 0 [m]");
  }
  const std::vector<JsonView> pitchItems = pitch.items();
  for (int k = 0; k < 3; ++k) {
    tile.pitch[k] = pitchItems[k].asDouble();
    if (!(tile.pitch[k] > 0.0)) {
      pitchItems[k].expected(std::string("a pitch > 0 [m] along ") + (k == 0 ? "x" : k == 1 ? "y" : "z"));
    }
  }
  return tile;
}

BodyDef parseBody(const JsonView& v, const fs::path& baseDir) {
  v.checkObject({"name", "shape", "position", "orientation", "density", "velocity", "angular_velocity",
                 "material", "motion", "tile"});
  BodyDef body;
  body.name = v.at("name").asNonEmptyString();
  body.shape = parseShape(v.at("shape"), baseDir);
  body.position = v.optionalVec3("position", Vec3::Zero());
  body.orientation = v.optionalUnitQuaternion("orientation", Quat::Identity());
  if (const auto d = v.find("density")) {
    body.density = d->asPositive();
    body.hasDensity = true;
  }
  body.velocity = optionalVelocity(v, "velocity", Vec3::Zero());
  body.angularVelocity = v.optionalVec3("angular_velocity", Vec3::Zero());
  if (const auto m = v.find("material")) body.material = parseMaterial(*m);
  if (const auto m = v.find("motion")) body.motion = parseMotion(*m);
  if (const auto t = v.find("tile")) {
    if (std::holds_alternative<FreeMotion>(body.motion)) {
      t->fail(std::string("a tiled body is a rigid assembly of copies and cannot be free: give \"motion\": "
                          "\"fixed\" or {\"type\": \"prescribed\", ...}, found \"motion\": \"free\"") +
              (v.has("motion") ? "" : " (the default)"));
    }
    body.tile = parseTile(*t);
  }
  if (!std::holds_alternative<FreeMotion>(body.motion)) {
    // A fixed body does not move and a prescribed one moves as its motion says: an initial velocity would be
    // silently ignored.
    for (const char* key : {"velocity", "angular_velocity"}) {
      if (const auto x = v.find(key)) {
        x->fail(
            std::string("a ") + motionName(body.motion) + " body takes no initial \"" + key + "\"" +
            (std::holds_alternative<PrescribedMotion>(body.motion)
                 ? " (give it in \"motion\": {\"type\": \"prescribed\", \"" + std::string(key) + "\": ...})"
                 : std::string(" (it never moves)")) +
            ", found " + describeJson(x->json()));
      }
    }
  }
  return body;
}

// ---- the sections of a fluid case (docs/case-format.md, "Model" to "Monitors") ----------------------------

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

Axis parseAxis(const JsonView& v) {
  if (v.json().is_string()) {
    const std::string name = v.asString();
    for (Axis k = 0; k < 3; ++k)
      if (name == kAxisNames[k]) return k;
  }
  v.expected("an axis, one of \"x\", \"y\", \"z\"");
}

std::string formatLength(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

/// The registry member named by the string at `v`; the error lists the registry's names.
template <class List>
kernels::Choice<List> parseChoice(const JsonView& v) {
  const std::string name = v.asString();
  try {
    return kernels::byName<List>(name);
  } catch (const std::invalid_argument& e) {
    v.fail(e.what());  // "expected one of "a", "b", found "c""
  }
}

ModelDef parseModel(const JsonView& v) {
  v.checkObject({"kernel", "eos", "viscosity", "scalar", "detector", "normal_law", "friction", "wall_coupling",
                 "coupling_torque"});
  ModelDef model;
  if (const auto k = v.find("kernel")) model.kernel = parseChoice<kernels::SmoothingKernels>(*k);
  if (const auto e = v.find("eos")) model.eos = parseChoice<kernels::EquationsOfState>(*e);
  if (const auto m = v.find("viscosity")) model.viscosity = parseChoice<kernels::Viscosities>(*m);
  if (const auto s = v.find("scalar")) model.scalar = parseChoice<kernels::Scalars>(*s);
  if (const auto d = v.find("detector")) model.detector = parseChoice<kernels::ContactDetectors>(*d);
  if (const auto n = v.find("normal_law")) model.normalLaw = parseChoice<kernels::NormalLaws>(*n);
  if (const auto f = v.find("friction")) model.friction = parseChoice<kernels::FrictionLaws>(*f);
  if (const auto w = v.find("wall_coupling")) model.wallCoupling = parseChoice<kernels::WallCouplings>(*w);
  if (const auto t = v.find("coupling_torque")) {
    const std::string name = t->asString();
    std::string allowed;
    bool found = false;
    for (const auto choice : {kernels::CouplingTorque::SymmetricStress, kernels::CouplingTorque::Morris}) {
      const std::string_view n = kernels::couplingTorqueName(choice);
      allowed.append(allowed.empty() ? "\"" : ", \"").append(n).append("\"");
      if (name == n) {
        model.couplingTorque = choice;
        found = true;
      }
    }
    if (!found) t->fail(std::string("expected one of ").append(allowed).append(", found \"").append(name).append("\""));
  }
  return model;
}

DemDef parseDem(const JsonView& v) {
  v.checkObject({"friction_regularization", "impact_speed"});
  DemDef dem;
  dem.frictionRegularization = v.optionalPositive("friction_regularization", 1e-3);
  if (v.has("impact_speed")) {
    dem.impactSpeed = v.requirePositive("impact_speed");
    checkSpeed(v.at("impact_speed"), *dem.impactSpeed, "an impact speed");
  }
  return dem;
}

/// A box's extent along an axis, x1 − x0, must be a finite number of metres (±1e308 corners overflow it).
void checkFiniteExtent(const JsonView& box, double extent, Axis k) {
  if (std::isfinite(extent)) return;
  box.fail(std::string("expected a box of finite extent, found ") + describeJson(box.json()) + " (along " +
           kAxisNames[k] + " x1 − x0 overflows a double)");
}

DomainDef parseDomain(const JsonView& v) {
  v.checkObject({"box", "periodic", "mean_pressure_gradient"});
  DomainDef domain;
  const JsonView box = v.at("box");
  const std::vector<JsonView> corners = box.items();
  if (corners.size() != 2) box.expected("a box [[x0,y0,z0],[x1,y1,z1]]");
  domain.lo = corners[0].asVec3();
  domain.hi = corners[1].asVec3();
  for (Axis k = 0; k < 3; ++k) {
    if (!(domain.hi[k] > domain.lo[k])) {
      box.fail(std::string("expected a box [[x0,y0,z0],[x1,y1,z1]] with x1 > x0, y1 > y0, z1 > z0, found ") +
               describeJson(box.json()) + " (empty along " + kAxisNames[k] + ")");
    }
    checkFiniteExtent(box, domain.hi[k] - domain.lo[k], k);
  }
  if (const auto p = v.find("periodic")) {
    for (const JsonView& a : p->items()) {
      const Axis k = parseAxis(a);
      if (domain.periodic[k]) a.fail(std::string("axis \"") + kAxisNames[k] + "\" is listed twice");
      domain.periodic[k] = true;
    }
  }
  if (const auto g = v.find("mean_pressure_gradient")) {
    if (!(g->json().is_string() && g->asString() == "weight"))
      g->expected("\"weight\" (a mean pressure gradient that carries the weight of the fluid and the free bodies)");
    domain.meanPressureGradientCarriesWeight = true;
  }
  return domain;
}

/// domain.mean_pressure_gradient "weight" needs what it balances: gravity, a fluid, periodic axes along
/// gravity, and no body or wall that carries a load of its own.
void checkMeanPressureGradient(const CaseDef& def, const JsonView& domainView) {
  if (!def.domain || !def.domain->meanPressureGradientCarriesWeight) return;
  const JsonView at = *domainView.find("mean_pressure_gradient");
  if (!def.fluid) at.fail("\"weight\" balances the weight of a fluid and its bodies, and this case has no \"fluid\"");
  if (def.gravity.isZero(0.0))
    at.fail("\"weight\" balances the weight under gravity, and this case has none (\"gravity\" is absent or zero)");
  for (Axis k = 0; k < 3; ++k)
    if (def.gravity[k] != 0.0 && !def.domain->periodic[k])
      at.fail(std::string("\"weight\" is for a box periodic along gravity (nothing else carries the weight), and "
                          "gravity acts along ") + kAxisNames[k] + ", which is not periodic: make it periodic or drop the key");
  for (const BodyDef& b : def.bodies)
    if (!std::holds_alternative<FreeMotion>(b.motion))
      at.fail("\"weight\" balances the weight of a suspension that nothing holds, and body \"" + b.name +
              "\" is " + (std::holds_alternative<FixedMotion>(b.motion) ? "fixed" : "prescribed") +
              ": it would carry a load of its own; make every body free or drop the key");
  if (!def.fluid->walls.empty())
    at.fail("\"weight\" balances the weight of a suspension that nothing holds, and the fluid has walls");
}

TimeDef parseTime(const JsonView& v) {
  v.checkObject({"end", "dt", "safety_factor", "allow_unstable_dt"});
  TimeDef time;
  time.end = v.requirePositive("end");
  if (const auto dt = v.find("dt")) time.dt = dt->asPositive();
  if (const auto s = v.find("safety_factor")) {
    if (time.dt) s->fail("\"safety_factor\" scales the automatic step only; give it or \"dt\", not both");
    time.safetyFactor = s->asPositive();
  }
  time.allowUnstableDt = v.optionalBool("allow_unstable_dt", false);
  return time;
}

OutputDef parseOutput(const JsonView& v, double end) {
  v.checkObject({"interval", "vtk"});
  OutputDef output;
  output.interval = v.optionalPositive("interval", end / 100.0);
  output.vtk = v.optionalBool("vtk", true);
  return output;
}

EosDef parseEos(const JsonView& v, double rho0) {
  v.checkObject({"B", "sound_speed", "chi"});
  EosDef eos;
  eos.chi = v.optionalPositive("chi", 1.0);
  const auto b = v.find("B");
  const auto c = v.find("sound_speed");
  if (b.has_value() == c.has_value()) {
    v.fail(std::string("expected exactly one of \"B\" [Pa] or \"sound_speed\" [m/s], found ") +
           (b ? "both" : "neither"));
  }
  if (b) {
    eos.B = b->asPositive();
  } else {
    const double speed = c->asPositive();
    eos.B = rho0 * speed * speed / eos.chi;  // c² = χ B / ρ0 (Eq. 17)
    eos.fromSoundSpeed = true;
  }
  return eos;
}

ArtificialViscosityDef parseArtificialViscosity(const JsonView& v) {
  v.checkObject({"alpha", "beta", "eta_art"});
  ArtificialViscosityDef av;
  auto nonNegative = [&](std::string_view key, double fallback) {
    const auto x = v.find(key);
    if (!x) return fallback;
    const double value = x->asDouble();
    if (!(value >= 0.0)) x->expected("a number >= 0");
    return value;
  };
  if (!v.has("alpha")) v.at("alpha");  // "missing (required key)"
  av.alpha = nonNegative("alpha", 0.0);
  av.beta = nonNegative("beta", 0.0);
  if (v.has("eta_art")) av.etaArt = v.requirePositive("eta_art");
  return av;
}

BoxRegion parseRegion(const JsonView& v) {
  v.checkObject({"box"});
  const JsonView box = v.at("box");
  const std::vector<JsonView> corners = box.items();
  if (corners.size() != 2) box.expected("a box [[x0,y0,z0],[x1,y1,z1]]");
  BoxRegion region{corners[0].asVec3(), corners[1].asVec3()};
  for (Axis k = 0; k < 3; ++k) {
    if (!(region.hi[k] > region.lo[k])) {
      box.fail(std::string("expected a box [[x0,y0,z0],[x1,y1,z1]] with x1 > x0, y1 > y0, z1 > z0, found ") +
               describeJson(box.json()) + " (empty along " + kAxisNames[k] + ")");
    }
    checkFiniteExtent(box, region.hi[k] - region.lo[k], k);
  }
  return region;
}

/// "component" and "axis" of a shear profile: both required, and different.
std::pair<Axis, Axis> parseComponentAndAxis(const JsonView& v) {
  const Axis component = parseAxis(v.at("component"));
  const JsonView axisView = v.at("axis");
  const Axis axis = parseAxis(axisView);
  if (axis == component) {
    axisView.fail(std::string("expected an axis other than the component \"") + kAxisNames[component] +
                  "\" (the velocity varies across the flow), found " + describeJson(axisView.json()));
  }
  return {component, axis};
}

InitialVelocity parseInitialVelocity(const JsonView& v, const DomainDef& domain) {
  if (!v.json().is_object()) v.expected("an initial velocity object {\"type\": ..., ...}");
  const JsonView typeView = v.at("type");
  const std::string type = typeView.asString();
  if (type == UniformVelocity::kType) {
    v.checkObject({"type", "value"});
    v.at("value");  // "missing (required key)"
    return UniformVelocity{optionalVelocity(v, "value", Vec3::Zero())};
  }
  if (type == ShearWaveVelocity::kType) {
    v.checkObject({"type", "amplitude", "component", "axis", "wavelength"});
    ShearWaveVelocity wave;
    wave.amplitude = v.requireDouble("amplitude");
    checkSpeed(v.at("amplitude"), std::abs(wave.amplitude), "an amplitude");
    std::tie(wave.component, wave.axis) = parseComponentAndAxis(v);
    wave.wavelength = v.optionalPositive("wavelength", domain.hi[wave.axis] - domain.lo[wave.axis]);
    return wave;
  }
  if (type == LinearShearVelocity::kType) {
    v.checkObject({"type", "rate", "component", "axis", "origin"});
    LinearShearVelocity shear;
    shear.rate = v.requireDouble("rate");
    std::tie(shear.component, shear.axis) = parseComponentAndAxis(v);
    shear.origin = v.optionalDouble("origin", 0.5 * (domain.lo[shear.axis] + domain.hi[shear.axis]));
    return shear;
  }
  typeView.expected(std::string("an initial velocity type, one of \"") + UniformVelocity::kType + "\", \"" +
                    ShearWaveVelocity::kType + "\", \"" + LinearShearVelocity::kType + "\"");
}

std::string describeBox(const Vec3& lo, const Vec3& hi) {
  std::ostringstream out;
  out << "[[" << lo[0] << ',' << lo[1] << ',' << lo[2] << "],[" << hi[0] << ',' << hi[1] << ',' << hi[2] << "]]";
  return out.str();
}

/// The lattice of the region and the domain agree: the region fits the domain, holds at least one layer
/// along each axis, and along a periodic axis that it spans it is a whole number of spacings; a periodic
/// axis is at least 3 kernel supports long (the periodic cell list's minimum).
void checkFluidFitsDomain(const FluidDef& fluid, const DomainDef& domain, const ModelDef& model,
                          const JsonView& fluidView, const JsonView& domainView) {
  const JsonView regionBox = fluidView.at("region").at("box");
  const double l = fluid.spacing;
  for (Axis k = 0; k < 3; ++k) {
    const double length = domain.hi[k] - domain.lo[k];
    const double tol = 1e-9 * length;
    const char* axis = kAxisNames[k];
    if (fluid.region.lo[k] < domain.lo[k] - tol || fluid.region.hi[k] > domain.hi[k] + tol) {
      regionBox.fail("the fluid region " + describeBox(fluid.region.lo, fluid.region.hi) +
                     " does not fit the domain " + describeBox(domain.lo, domain.hi) + " along " + axis);
    }
    const double layers = (fluid.region.hi[k] - fluid.region.lo[k]) / l;
    if (layers < 1.0 - 1e-6) {
      regionBox.fail(std::string("the fluid region is thinner than one spacing along ") + axis + " (" +
                     formatLength(fluid.region.hi[k] - fluid.region.lo[k]) + " m < l = " + formatLength(l) +
                     " m): it holds no particle");
    }
    if (!domain.periodic[k]) continue;
    const bool spans = std::abs(fluid.region.lo[k] - domain.lo[k]) <= tol &&
                       std::abs(fluid.region.hi[k] - domain.hi[k]) <= tol;
    const double ratio = length / l;
    if (spans && std::abs(ratio - std::round(ratio)) > 1e-6 * std::max(1.0, ratio)) {
      const double n0 = std::max(1.0, std::floor(ratio)), n1 = std::ceil(ratio);
      fluidView.at("spacing").fail(
          std::string("along the periodic axis ") + axis + " the fluid fills the domain, whose length " +
          formatLength(length) + " m is " + formatLength(ratio) + " spacings: a periodic lattice needs a whole " +
          "number (e.g. spacing " + formatLength(length / n0) + " or " + formatLength(length / n1) +
          " m), otherwise the layers across the periodic boundary are too close or too far apart");
    }
    const double support = std::visit([](auto tag) { return decltype(tag)::type::support; }, model.kernel);
    const double cutoff = support * fluid.h();
    // The cell count exactly as sph::CellList::build computes it (cutoff in the solver's scalar type), so a
    // box of 3 cutoffs that round-off makes 2.9999 cells is caught here and not deep in the run.
    const double cells = std::visit(
        [&](auto tag) {
          using Real = typename decltype(tag)::type;
          return std::floor(length / static_cast<double>(Real(cutoff)));
        },
        model.scalar);
    if (cells < 3.0) {
      domainView.at("box").fail(std::string("along the periodic axis ") + axis + " the domain is " +
                                formatLength(length) + " m long, shorter than 3 kernel supports (3 × " +
                                formatLength(support) + " h = " + formatLength(3.0 * cutoff) +
                                " m, in whole cells of at least one cutoff) that the periodic neighbour search needs; make the box longer or h smaller");
    }
  }
}

InitialDensity parseInitialDensity(const JsonView& v, const Vec3& gravity, const DomainDef& domain) {
  const std::string type = v.json().is_string() ? v.asString() : std::string();
  if (type == "uniform") return InitialDensity::Uniform;
  if (type != "hydrostatic") v.expected("one of \"uniform\", \"hydrostatic\"");
  int axis = -1, count = 0;
  for (Axis k = 0; k < 3; ++k) {
    if (gravity[k] != 0.0) axis = k, ++count;
  }
  if (count != 1) {
    v.fail("\"hydrostatic\" needs gravity along exactly one axis; /gravity is [" + formatLength(gravity[0]) +
           ", " + formatLength(gravity[1]) + ", " + formatLength(gravity[2]) + "] m/s^2");
  }
  if (domain.periodic[axis]) {
    v.fail(std::string("\"hydrostatic\" needs the gravity axis ") + kAxisNames[axis] +
           " closed, but the domain is periodic along it (a periodic column has no hydrostatic balance)");
  }
  return InitialDensity::Hydrostatic;
}

/// Two boxes share a volume (touching faces do not).
bool boxesOverlap(const BoxRegion& a, const BoxRegion& b, double tol) {
  for (Axis k = 0; k < 3; ++k)
    if (a.hi[k] <= b.lo[k] + tol || b.hi[k] <= a.lo[k] + tol) return false;
  return true;
}

std::vector<FluidWallDef> parseFluidWalls(const JsonView& v, const FluidDef& fluid, const DomainDef& domain) {
  if (!v.json().is_array() || v.json().empty())
    v.expected("a non-empty array of walls [{\"name\": ..., \"region\": {\"box\": ...}, \"velocity\": ...}]");
  std::vector<FluidWallDef> walls;
  const double tol = 1e-6 * fluid.spacing;
  for (const JsonView& w : v.items()) {
    w.checkObject({"name", "region", "velocity"});
    FluidWallDef wall;
    wall.name = w.at("name").asNonEmptyString();
    for (const FluidWallDef& other : walls)
      if (other.name == wall.name) w.at("name").fail("\"" + wall.name + "\" names an earlier wall too");
    wall.region = parseRegion(w.at("region"));
    wall.velocity = optionalVelocity(w, "velocity", Vec3::Zero());
    const JsonView box = w.at("region").at("box");
    for (Axis k = 0; k < 3; ++k) {
      const double extent = domain.hi[k] - domain.lo[k];
      if (wall.region.lo[k] < domain.lo[k] - 1e-9 * extent || wall.region.hi[k] > domain.hi[k] + 1e-9 * extent)
        box.fail("the wall region " + describeBox(wall.region.lo, wall.region.hi) + " does not fit the domain " +
                 describeBox(domain.lo, domain.hi) + " along " + kAxisNames[k]);
      if (wall.region.hi[k] - wall.region.lo[k] < fluid.spacing * (1.0 - 1e-6))
        box.fail(std::string("the wall region is thinner than one spacing along ") + kAxisNames[k] +
                 ": it holds no particle");
    }
    if (boxesOverlap(wall.region, fluid.region, tol))
      box.fail("the wall region " + describeBox(wall.region.lo, wall.region.hi) + " overlaps the fluid region " +
               describeBox(fluid.region.lo, fluid.region.hi) + " (their particles would coincide)");
    for (const FluidWallDef& other : walls)
      if (boxesOverlap(wall.region, other.region, tol))
        box.fail("the wall region overlaps the region of the wall \"" + other.name + "\"");
    walls.push_back(std::move(wall));
  }
  return walls;
}

FluidDef parseFluid(const JsonView& v, const ModelDef& model, const DomainDef& domain, const Vec3& gravity) {
  v.checkObject({"density", "viscosity", "eos", "spacing", "h_ratio", "artificial_viscosity", "region",
                 "initial_velocity", "initial_density", "walls"});
  FluidDef fluid;
  fluid.density = v.requirePositive("density");
  const std::string_view viscosityModel = choiceName(model.viscosity);
  const bool morris = viscosityModel == kernels::MorrisViscosity::name;
  if (const auto eta = v.find("viscosity")) {
    if (!morris) {
      eta->fail("\"viscosity\" (η) is read by the model viscosity \"morris\" only; with \"" +
                std::string(viscosityModel) + "\" give \"artificial_viscosity\" instead");
    }
    const double x = eta->asDouble();
    if (!(x >= 0.0)) eta->expected("a dynamic viscosity >= 0 [Pa s]");
    fluid.viscosity = x;
  } else if (morris) {
    throw CaseError(v.where() + "/viscosity: missing (required key for the model viscosity \"morris\")");
  }
  fluid.eos = parseEos(v.at("eos"), fluid.density);
  fluid.spacing = v.requirePositive("spacing");
  fluid.hRatio = v.optionalPositive("h_ratio", 1.5);
  const bool artificial = viscosityModel == kernels::ArtificialViscosityLiggghts::name;
  if (const auto av = v.find("artificial_viscosity")) {
    if (!artificial) {
      av->fail("\"artificial_viscosity\" is read by the model viscosity \"artificial_liggghts\" only; the "
               "model viscosity is \"" + std::string(viscosityModel) + "\"");
    }
    fluid.artificialViscosity = parseArtificialViscosity(*av);
  } else if (artificial) {
    throw CaseError(v.where() +
                    "/artificial_viscosity: missing (required key for the model viscosity \"artificial_liggghts\")");
  }
  fluid.region = parseRegion(v.at("region"));
  if (const auto iv = v.find("initial_velocity")) {
    fluid.initialVelocity = parseInitialVelocity(*iv, domain);
    if (const auto* shear = std::get_if<LinearShearVelocity>(&fluid.initialVelocity)) {
      // The fastest lattice site lies at a face of the region: |γ̇| × its largest distance from the origin.
      const int a = shear->axis;
      const double far =
          std::max(std::abs(fluid.region.lo[a] - shear->origin), std::abs(fluid.region.hi[a] - shear->origin));
      checkSpeed(iv->at("rate"), std::abs(shear->rate) * far, "a shear rate whose fastest velocity in the region is");
    }
  }
  if (const auto id = v.find("initial_density")) fluid.initialDensity = parseInitialDensity(*id, gravity, domain);
  if (const auto w = v.find("walls")) fluid.walls = parseFluidWalls(*w, fluid, domain);
  return fluid;
}

/// What the monitors of a case may measure: the fluid, the bodies (by name), or both.
struct MonitorContext {
  bool fluid = false;
  std::vector<std::string> bodyNames;
  std::vector<std::string> wallNames;  ///< fluid.walls
};

template <class... Kinds>
std::string quotedTypes() {
  std::string names;
  ((names += std::string(names.empty() ? "\"" : ", \"") + Kinds::kType + "\""), ...);
  return names;
}

/// The body named at `v` (a string naming a body of the case).
std::string parseBodyName(const JsonView& v, const MonitorContext& context) {
  const std::string name = v.json().is_string() ? v.asString() : std::string();
  if (std::find(context.bodyNames.begin(), context.bodyNames.end(), name) == context.bodyNames.end()) {
    std::string names;
    for (const std::string& n : context.bodyNames) names += (names.empty() ? "\"" : ", \"") + n + "\"";
    v.expected("the name of a body, one of " + names);
  }
  return name;
}

MonitorDef parseMonitor(const std::string& name, const JsonView& v, const MonitorContext& context) {
  if (!v.json().is_object()) v.expected("a monitor object {\"type\": ..., ...}");
  const JsonView typeView = v.at("type");
  const std::string type = typeView.asString();
  MonitorDef monitor;
  monitor.name = name;
  monitor.path = v.path();
  // A fluid case takes the fluid types, a DEM case (bodies, no fluid) the DEM types, and a coupled case (a
  // fluid and bodies) every type: each check below fails only when its side is absent.
  const bool bodies = !context.bodyNames.empty();
  const std::string fluidTypes =
      quotedTypes<KineticEnergyMonitor, TotalMomentumMonitor, DensityRangeMonitor, MaxMachMonitor,
                  VelocityProfileMonitor, PressureProfileMonitor, WallForceMonitor>();
  const std::string demTypes =
      quotedTypes<KineticEnergyMonitor, BodyPositionMonitor, BodyVelocityMonitor, BodyAngularVelocityMonitor,
                  BodyForceMonitor, BodyTorqueMonitor, ContactCountMonitor>();
  auto needFluid = [&] {
    if (!context.fluid) {
      typeView.expected("a DEM monitor type (this case has bodies and no \"fluid\"), one of " + demTypes);
    }
  };
  auto needBodies = [&] {
    if (!bodies) typeView.expected("a fluid monitor type (this case has no bodies), one of " + fluidTypes);
  };
  auto bodyMonitor = [&]<class Kind>(std::type_identity<Kind>) {
    needBodies();
    v.checkObject({"type", "window", "body", "reference"});
    monitor.kind = Kind{parseBodyName(v.at("body"), context)};
  };
  if (type == WallForceMonitor::kType) {
    needFluid();
    v.checkObject({"type", "window", "wall", "reference"});
    const JsonView wv = v.at("wall");
    const std::string wall = wv.json().is_string() ? wv.asString() : std::string();
    if (std::find(context.wallNames.begin(), context.wallNames.end(), wall) == context.wallNames.end()) {
      std::string names;
      for (const std::string& n : context.wallNames) names += (names.empty() ? "\"" : ", \"") + n + "\"";
      wv.expected(context.wallNames.empty() ? std::string("the name of a wall, but the fluid has no \"walls\"")
                                            : "the name of a wall of fluid.walls, one of " + names);
    }
    monitor.kind = WallForceMonitor{wall};
  } else if (type == VelocityProfileMonitor::kType || type == PressureProfileMonitor::kType) {
    needFluid();
    const bool velocity = type == VelocityProfileMonitor::kType;
    if (velocity)
      v.checkObject({"type", "window", "axis", "component", "bins", "range", "reference"});
    else
      v.checkObject({"type", "window", "axis", "bins", "range", "reference"});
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
    if (velocity)
      monitor.kind = VelocityProfileMonitor{bins, parseAxis(v.at("component"))};
    else
      monitor.kind = PressureProfileMonitor{bins};
  } else if (type == BodyPositionMonitor::kType) {
    bodyMonitor(std::type_identity<BodyPositionMonitor>{});
  } else if (type == BodyVelocityMonitor::kType) {
    bodyMonitor(std::type_identity<BodyVelocityMonitor>{});
  } else if (type == BodyAngularVelocityMonitor::kType) {
    bodyMonitor(std::type_identity<BodyAngularVelocityMonitor>{});
  } else if (type == BodyForceMonitor::kType) {
    bodyMonitor(std::type_identity<BodyForceMonitor>{});
  } else if (type == BodyTorqueMonitor::kType) {
    bodyMonitor(std::type_identity<BodyTorqueMonitor>{});
  } else {
    v.checkObject({"type", "window", "reference"});
    if (type == KineticEnergyMonitor::kType) {
      monitor.kind = KineticEnergyMonitor{};
    } else if (type == TotalMomentumMonitor::kType) {
      needFluid();
      monitor.kind = TotalMomentumMonitor{};
    } else if (type == DensityRangeMonitor::kType) {
      needFluid();
      monitor.kind = DensityRangeMonitor{};
    } else if (type == MaxMachMonitor::kType) {
      needFluid();
      monitor.kind = MaxMachMonitor{};
    } else if (type == ContactCountMonitor::kType) {
      needBodies();
      monitor.kind = ContactCountMonitor{};
    } else if (!bodies) {
      typeView.expected("a monitor type, one of " + fluidTypes);
    } else if (!context.fluid) {
      typeView.expected("a DEM monitor type, one of " + demTypes);
    } else {
      typeView.expected("a monitor type, one of " +
                        quotedTypes<KineticEnergyMonitor, TotalMomentumMonitor, DensityRangeMonitor,
                                    MaxMachMonitor, VelocityProfileMonitor, PressureProfileMonitor, BodyPositionMonitor,
                                    BodyVelocityMonitor, BodyAngularVelocityMonitor, BodyForceMonitor,
                                    BodyTorqueMonitor, ContactCountMonitor>());
    }
  }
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
                                  : "an array of " + std::to_string(columns) + " numbers, one per column of the monitor");
    }
    ref.source = r->at("source").asNonEmptyString();
    monitor.reference = std::move(ref);
  }
  return monitor;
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

namespace {

/// The damping of the paper's laws (c) and LIGGGHTS' restitution (e) are different parameters: a material
/// may not give the one the case's normal law ignores (a value no law reads would be silently dropped).
void checkMaterialsFitLaw(const CaseDef& def, const std::map<std::string, std::string>& pathOf) {
  const std::string law(choiceName(def.model.normalLaw));
  const bool liggghts = law == kernels::HertzLiggghts::name;
  for (const BodyDef& b : def.bodies) {
    if (!b.material) continue;
    const std::string at = def.file + ": " + pathOf.at(b.name) + "/material/";
    if (liggghts && b.material->damping != 0.0) {
      throw CaseError(at + "damping: the normal law \"" + law + "\" takes no damping c; it damps through " +
                      "\"restitution\" e (LIGGGHTS' coefficient of restitution); found damping " +
                      io::formatNumber(b.material->damping) + " s/m");
    }
    if (!liggghts && b.material->restitution != 1.0) {
      throw CaseError(at + "restitution: only the normal law \"hertz_liggghts\" reads a restitution; \"" + law +
                      "\" damps through \"damping\" c [s/m]; found restitution " +
                      io::formatNumber(b.material->restitution));
    }
  }
}

}  // namespace

CaseDef parseCase(const nlohmann::json& document, const std::string& fileName, const fs::path& baseDir) {
  const JsonView root(document, fileName);
  root.checkObject({"name", "description", "bodies", "model", "dem", "fluid", "domain", "gravity", "time",
                    "output", "monitors"});
  CaseDef def;
  def.file = fileName;
  def.name = root.at("name").asNonEmptyString();
  def.description = root.optionalString("description", "");
  std::map<std::string, std::string> firstPath;  // body name → path of the body that has it
  if (const auto bodies = root.find("bodies")) {
    for (const JsonView& b : bodies->items()) {
      BodyDef body = parseBody(b, baseDir);
      const auto [it, inserted] = firstPath.emplace(body.name, b.path());
      if (!inserted) {
        b.at("name").fail("duplicate body name \"" + body.name + "\" (already the name of " + it->second + ")");
      }
      def.bodies.push_back(std::move(body));
    }
  }

  if (const auto m = root.find("model")) def.model = parseModel(*m);
  checkMaterialsFitLaw(def, firstPath);
  if (const auto d = root.find("dem")) def.dem = parseDem(*d);
  def.gravity = root.optionalVec3("gravity", Vec3::Zero());
  const auto fluidView = root.find("fluid");
  auto requiredWithFluid = [&](std::string_view key) {
    if (fluidView && !root.has(key)) {
      throw CaseError(fileName + ": /" + std::string(key) + ": missing (required key when the case has a \"fluid\")");
    }
  };
  requiredWithFluid("domain");
  requiredWithFluid("time");
  if (const auto d = root.find("domain")) def.domain = parseDomain(*d);
  if (const auto t = root.find("time")) def.time = parseTime(*t);
  if (const auto o = root.find("output")) {
    if (!def.time) o->fail("\"output\" needs a \"time\" section (its interval defaults to time.end / 100)");
    def.output = parseOutput(*o, def.time->end);
  } else if (def.time) {
    def.output.interval = def.time->end / 100.0;
  }
  if (fluidView) {
    def.fluid = parseFluid(*fluidView, def.model, *def.domain, def.gravity);
    if (!def.fluid->walls.empty() && !def.bodies.empty()) {
      fluidView->at("walls").fail("boundary-particle walls are for fluid cases; a case with bodies couples "
                                  "the fluid to them through model.wall_coupling (make the walls bodies)");
    }
    checkFluidFitsDomain(*def.fluid, *def.domain, def.model, *fluidView, *root.find("domain"));
  }
  if (const auto d = root.find("domain")) checkMeanPressureGradient(def, *d);
  if (const auto mon = root.find("monitors")) {
    if (!def.fluid && def.bodies.empty()) {
      mon->fail(
          "the monitors measure the fluid or the bodies, and this case has neither a \"fluid\" nor "
          "\"bodies\"");
    }
    MonitorContext context;
    context.fluid = def.fluid.has_value();
    for (const BodyDef& b : def.bodies) context.bodyNames.push_back(b.name);
    if (def.fluid)
      for (const FluidWallDef& w : def.fluid->walls) context.wallNames.push_back(w.name);
    def.monitors = parseMonitors(*mon, context);
  }
  return def;
}

std::vector<std::string> monitorColumns(const MonitorDef& monitor) {
  const std::string& n = monitor.name;
  return std::visit(
      [&]<class Kind>(const Kind& kind) -> std::vector<std::string> {
        if constexpr (std::is_same_v<Kind, TotalMomentumMonitor> ||
                      std::is_same_v<Kind, BodyPositionMonitor> ||
                      std::is_same_v<Kind, BodyVelocityMonitor> ||
                      std::is_same_v<Kind, BodyAngularVelocityMonitor> ||
                      std::is_same_v<Kind, BodyForceMonitor> || std::is_same_v<Kind, BodyTorqueMonitor> ||
                      std::is_same_v<Kind, WallForceMonitor>) {
          return {n + "_x", n + "_y", n + "_z"};
        } else if constexpr (std::is_same_v<Kind, DensityRangeMonitor>) {
          return {n + "_min", n + "_max"};
        } else if constexpr (std::is_base_of_v<ProfileBins, Kind>) {
          std::vector<std::string> columns;
          for (int i = 0; i < kind.bins; ++i) columns.push_back(n + "_" + std::to_string(i));
          return columns;
        } else {
          return {n};
        }
      },
      monitor.kind);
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

const char* axisName(Axis axis) {
  return kAxisNames[axis];
}

CaseDef readCase(const fs::path& file) {
  const nlohmann::json document = loadJsonFile(file);
  return parseCase(document, file.string(), file.parent_path());
}

}  // namespace demsph::cases
