// Parsing a case file into its aggregates (case_def.hpp): one reader per section, shape type and body key,
// each checking what one value must be; the checks across fields are case_checks.cpp's, called by parseCase
// as it reads the sections they relate, and the monitors are read from their table (monitor_table.cpp).
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "cases/case_checks.hpp"
#include "cases/case_reader.hpp"
#include "cases/monitor_table.hpp"
#include "cases/parse_helpers.hpp"
#include "io/number_format.hpp"

namespace demsph::cases {

namespace fs = std::filesystem;

// ---- the shared value readers (parse_helpers.hpp) ---------------------------------------------------------

/// Refuse the speed `speed` [m/s] of the value at `v` if it is not below the speed of light.
void checkSpeed(const JsonView& v, double speed, const std::string& what) {
  if (speed < kSpeedOfLight) return;
  v.fail("expected " + what + " below the speed of light, 2.998e8 m/s (the solvers are Newtonian), found " +
         describeJson(v.json()) + " (" + io::formatNumber(speed, 4) + " m/s)");
}

/// The vector at `key` of `v` (a velocity [m/s]), or `fallback`; below the speed of light.
Vec3 optionalVelocity(const JsonView& v, std::string_view key, const Vec3& fallback) {
  const auto x = v.find(key);
  if (!x) return fallback;
  const Vec3 velocity = x->asVec3();
  checkSpeed(*x, velocity.norm(), "a velocity");
  return velocity;
}

Axis parseAxis(const JsonView& v) {
  if (v.json().is_string()) {
    const std::string name = v.asString();
    for (Axis k = 0; k < 3; ++k)
      if (name == kAxisNames[k]) return k;
  }
  v.expected("an axis, one of \"x\", \"y\", \"z\"");
}

BoxRegion parseBox(const JsonView& box) {
  const std::vector<JsonView> corners = box.items();
  if (corners.size() != 2) box.expected("a box [[x0,y0,z0],[x1,y1,z1]]");
  BoxRegion region{corners[0].asVec3(), corners[1].asVec3()};
  for (Axis k = 0; k < 3; ++k) {
    if (!(region.hi[k] > region.lo[k])) {
      box.fail(std::string("expected a box [[x0,y0,z0],[x1,y1,z1]] with x1 > x0, y1 > y0, z1 > z0, found ") +
               describeJson(box.json()) + " (empty along " + kAxisNames[k] + ")");
    }
    // The extent x1 − x0 must be a finite number of metres (±1e308 corners overflow it).
    if (!std::isfinite(region.hi[k] - region.lo[k])) {
      box.fail(std::string("expected a box of finite extent, found ") + describeJson(box.json()) +
               " (along " + kAxisNames[k] + " x1 − x0 overflows a double)");
    }
  }
  return region;
}

std::string formatLength(double x) {
  return io::formatNumber(x, 6);
}

std::string describeBox(const Vec3& lo, const Vec3& hi) {
  std::string text = "[";
  for (const Vec3* corner : {&lo, &hi}) {
    text += corner == &lo ? "[" : ",[";
    for (int k = 0; k < 3; ++k) text.append(k == 0 ? "" : ",").append(formatLength((*corner)[k]));
    text += "]";
  }
  return text + "]";
}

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
    v.expected(
        "a material object {\"E\": [Pa], \"nu\": [-], \"damping\": [s/m], \"restitution\": [-], "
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
  checkBodyMotion(body, v);  // before the tile: a tiled free body is refused whatever its tile
  if (const auto t = v.find("tile")) body.tile = parseTile(*t);
  return body;
}

// ---- the sections of a fluid case (docs/case-format.md, "Model" to "Monitors") ----------------------------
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
  v.checkObject({"kernel", "eos", "viscosity", "scalar", "detector", "normal_law", "friction",
                 "wall_coupling", "coupling_torque"});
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
    if (!found)
      t->fail(std::string("expected one of ").append(allowed).append(", found \"").append(name).append("\""));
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

DomainDef parseDomain(const JsonView& v) {
  v.checkObject({"box", "periodic", "mean_pressure_gradient"});
  DomainDef domain;
  const BoxRegion box = parseBox(v.at("box"));
  domain.lo = box.lo;
  domain.hi = box.hi;
  if (const auto p = v.find("periodic")) {
    for (const JsonView& a : p->items()) {
      const Axis k = parseAxis(a);
      if (domain.periodic[k]) a.fail(std::string("axis \"") + kAxisNames[k] + "\" is listed twice");
      domain.periodic[k] = true;
    }
  }
  if (const auto g = v.find("mean_pressure_gradient")) {
    if (!(g->json().is_string() && g->asString() == "weight"))
      g->expected(
          "\"weight\" (a mean pressure gradient that carries the weight of the fluid and the free bodies)");
    domain.meanPressureGradientCarriesWeight = true;
  }
  return domain;
}

TimeDef parseTime(const JsonView& v) {
  v.checkObject({"end", "dt", "safety_factor", "allow_unstable_dt", "dem_subcycling"});
  TimeDef time;
  time.end = v.requirePositive("end");
  if (const auto dt = v.find("dt")) time.dt = dt->asPositive();
  checkTime(v);
  if (const auto s = v.find("safety_factor")) time.safetyFactor = s->asPositive();
  time.allowUnstableDt = v.optionalBool("allow_unstable_dt", false);
  time.demSubcycling = v.optionalBool("dem_subcycling", false);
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

BoxRegion parseRegion(const JsonView& v) {
  v.checkObject({"box"});
  return parseBox(v.at("box"));
}

InitialDensity parseInitialDensity(const JsonView& v) {
  const std::string type = v.json().is_string() ? v.asString() : std::string();
  if (type == "uniform") return InitialDensity::Uniform;
  if (type != "hydrostatic") v.expected("one of \"uniform\", \"hydrostatic\"");
  return InitialDensity::Hydrostatic;
}

std::vector<FluidWallDef> parseFluidWalls(const JsonView& v) {
  if (!v.json().is_array() || v.json().empty())
    v.expected("a non-empty array of walls [{\"name\": ..., \"region\": {\"box\": ...}, \"velocity\": ...}]");
  std::vector<FluidWallDef> walls;
  for (const JsonView& w : v.items()) {
    w.checkObject({"name", "region", "velocity"});
    FluidWallDef wall;
    wall.name = w.at("name").asNonEmptyString();
    for (const FluidWallDef& other : walls)
      if (other.name == wall.name) w.at("name").fail("\"" + wall.name + "\" names an earlier wall too");
    wall.region = parseRegion(w.at("region"));
    wall.velocity = optionalVelocity(w, "velocity", Vec3::Zero());
    walls.push_back(std::move(wall));
  }
  return walls;
}

/// The fluid section; `domain` gives the defaults of a shear profile's wavelength and origin.
FluidDef parseFluid(const JsonView& v, const DomainDef& domain) {
  v.checkObject({"density", "viscosity", "eos", "spacing", "h_ratio", "artificial_viscosity", "region",
                 "initial_velocity", "initial_density", "walls"});
  FluidDef fluid;
  fluid.density = v.requirePositive("density");
  if (const auto eta = v.find("viscosity")) {
    const double x = eta->asDouble();
    if (!(x >= 0.0)) eta->expected("a dynamic viscosity >= 0 [Pa s]");
    fluid.viscosity = x;
  }
  fluid.eos = parseEos(v.at("eos"), fluid.density);
  fluid.spacing = v.requirePositive("spacing");
  fluid.hRatio = v.optionalPositive("h_ratio", 1.5);
  if (const auto av = v.find("artificial_viscosity"))
    fluid.artificialViscosity = parseArtificialViscosity(*av);
  fluid.region = parseRegion(v.at("region"));
  if (const auto iv = v.find("initial_velocity")) fluid.initialVelocity = parseInitialVelocity(*iv, domain);
  if (const auto id = v.find("initial_density")) fluid.initialDensity = parseInitialDensity(*id);
  if (const auto w = v.find("walls")) fluid.walls = parseFluidWalls(*w);
  return fluid;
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
        b.at("name").fail("duplicate body name \"" + body.name + "\" (already the name of " + it->second +
                          ")");
      }
      def.bodies.push_back(std::move(body));
    }
  }

  if (const auto m = root.find("model")) def.model = parseModel(*m);
  checkMaterialsFitLaw(def, firstPath);
  if (const auto d = root.find("dem")) def.dem = parseDem(*d);
  def.gravity = root.optionalVec3("gravity", Vec3::Zero());
  checkSections(def, root);
  const auto domainView = root.find("domain");
  if (domainView) def.domain = parseDomain(*domainView);
  if (const auto t = root.find("time")) def.time = parseTime(*t);
  if (const auto o = root.find("output")) {
    def.output = parseOutput(*o, def.time->end);
  } else if (def.time) {
    def.output.interval = def.time->end / 100.0;
  }
  if (const auto fluidView = root.find("fluid")) {
    checkFluidKeysFitModel(*fluidView, def.model);
    def.fluid = parseFluid(*fluidView, *def.domain);
    checkFluid(def, *fluidView, *domainView);
  }
  if (domainView) checkMeanPressureGradient(def, *domainView);
  checkDemSubcycling(def, root);
  if (const auto mon = root.find("monitors")) {
    MonitorContext context;
    context.fluid = def.fluid.has_value();
    for (const BodyDef& b : def.bodies) context.bodyNames.push_back(b.name);
    if (def.fluid)
      for (const FluidWallDef& w : def.fluid->walls) context.wallNames.push_back(w.name);
    def.monitors = parseMonitors(*mon, context);
  }
  return def;
}

const char* axisName(Axis axis) {
  return kAxisNames[axis];
}

CaseDef readCase(const fs::path& file) {
  const nlohmann::json document = loadJsonFile(file);
  return parseCase(document, file.string(), file.parent_path());
}

}  // namespace demsph::cases
