// The slurry case generator (slurry_generator.hpp, docs/slurry.md).
#include "cases/slurry_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <variant>
#include <vector>

#include "cases/case_reader.hpp"
#include "cases/json_reader.hpp"
#include "geometry/overlap.hpp"
#include "geometry/shapes.hpp"
#include "io/number_format.hpp"
#include "kernels/registry.hpp"

namespace demsph::cases {

namespace {

/// Random sequential addition jams near φ = 0.38 for spheres (Cooper 1988, Torquato 2002 §11); the grains'
/// bounding spheres hold more than the grains, so above 0.3 the placement would fail or take very long.
constexpr double kMaxVolumeFraction = 0.3;

std::string num(double v) {
  return io::formatNumber(v, 6);
}

/// `length` as a whole number of spacings (within 1e-9 relative), else a CaseError at `where`.
int wholeSpacings(const JsonView& where, double length, double spacing, const char* what) {
  const double n = length / spacing;
  const double rounded = std::round(n);
  if (rounded < 1.0 || std::abs(n - rounded) > 1e-9 * rounded)
    where.fail(std::string("expected ") + what + " a whole number of fluid spacings l = " + num(spacing) +
               " m, found " + num(length) + " m = " + num(n) + " l: make it " +
               num(std::max(1.0, rounded) * spacing) + " m or change the spacing");
  return static_cast<int>(rounded);
}

double kernelSupport(const JsonView& model) {
  std::string name = "cubic_spline";
  if (auto k = model.find("kernel")) name = k->asString();
  try {
    return std::visit([](auto tag) { return decltype(tag)::type::support; },
                      kernels::byName<kernels::SmoothingKernels>(name));
  } catch (const std::invalid_argument& e) {
    model.at("kernel").fail(e.what());
  }
}

}  // namespace

SlurrySpec parseSlurrySpec(const nlohmann::json& document, const std::string& fileName) {
  const JsonView root(document, fileName);
  root.checkObject({"name", "description", "gap", "grains", "fluid", "model", "time", "output"});
  SlurrySpec s;
  s.name = root.at("name").asNonEmptyString();
  s.description = root.optionalString("description", "");

  const JsonView gap = root.at("gap");
  gap.checkObject({"height", "length", "plate_speed", "plate_layers"});
  s.gap = gap.requirePositive("height");
  const auto length = gap.at("length").asNumbers(2, "[Lx, Lz] in m");
  for (int i = 0; i < 2; ++i)
    if (!(length[i] > 0.0)) gap.at("length").expected("[Lx, Lz], both > 0 m");
  s.lengthX = length[0];
  s.lengthZ = length[1];
  s.plateSpeed = gap.requireDouble("plate_speed");
  if (std::abs(s.plateSpeed) >= kSpeedOfLight)
    gap.at("plate_speed").expected("a speed below the speed of light");
  s.plateLayers = gap.optionalInt("plate_layers", 0, 1, 1000);

  const JsonView grains = root.at("grains");
  grains.checkObject({"volume_fraction", "planes", "min_ratio", "radius", "density", "material", "clearance",
                      "seed", "max_attempts"});
  s.volumeFraction = grains.requirePositive("volume_fraction");
  if (s.volumeFraction > kMaxVolumeFraction)
    grains.at("volume_fraction")
        .fail("expected a volume fraction in (0, " + num(kMaxVolumeFraction) + "], found " +
              num(s.volumeFraction) +
              ": random sequential addition jams near 0.38 for spheres and the grains' bounding spheres hold "
              "more than the grains; lower volume_fraction");
  s.planes = grains.optionalInt("planes", 18, 4, 200);
  s.minRatio = grains.optionalPositive("min_ratio", 0.7);
  if (s.minRatio > 1.0) grains.at("min_ratio").expected("a ratio in (0, 1]");
  const JsonView radius = grains.at("radius");
  if (radius.json().is_object()) {
    radius.checkObject({"min", "max"});
    s.radiusMin = radius.requirePositive("min");
    s.radiusMax = radius.requirePositive("max");
    if (s.radiusMax < s.radiusMin) radius.at("max").expected("max >= min (" + num(s.radiusMin) + " m)");
  } else {
    s.radiusMin = s.radiusMax = radius.asPositive();
  }
  s.grainDensity = grains.optionalPositive("density", 3210.0);
  s.material =
      grains.has("material") ? grains.at("material").json() : nlohmann::json{{"E", 4e11}, {"nu", 0.2}};
  s.seed = grains.has("seed") ? grains.requireUInt64("seed") : 1;
  s.maxAttempts = grains.optionalInt("max_attempts", 100000, 1, 100000000);

  const JsonView fluid = root.at("fluid");
  fluid.checkObject({"density", "viscosity", "eos", "spacing", "h_ratio"});
  s.spacing = fluid.requirePositive("spacing");
  s.hRatio = fluid.optionalPositive("h_ratio", 1.5);
  s.clearance = grains.optionalPositive("clearance", 0.25 * s.spacing);
  s.fluid = {
      {"density", 1130.0}, {"viscosity", 0.09}, {"eos", {{"B", 1e7}, {"chi", 1}}}};  // PEG300 (paper §5)
  for (const char* key : {"density", "viscosity", "eos"})
    if (fluid.has(key)) s.fluid[key] = fluid.at(key).json();
  if (fluid.has("viscosity")) fluid.requirePositive("viscosity");

  s.model = root.has("model") ? root.at("model").json() : nlohmann::json::object();
  if (!s.model.is_object()) root.at("model").expected("an object (the case's model section)");
  if (!s.model.contains("wall_coupling")) s.model["wall_coupling"] = "dummy_particles";
  s.time = root.has("time") ? root.at("time").json() : nlohmann::json{{"end", 1e-5}};
  // The DEM sub-cycled inside the fluid's step (a case's time.dem_subcycling), unless the spec says
  // otherwise: SiC grains need steps 300 × shorter than the fluid's.
  if (s.time.is_object() && !s.time.contains("dem_subcycling")) s.time["dem_subcycling"] = true;
  s.output =
      root.has("output") ? root.at("output").json() : nlohmann::json{{"interval", 1e-7}, {"vtk", false}};

  // What the geometry allows, before any grain is drawn.
  const double support = kernelSupport(JsonView(s.model, fileName, "/model")) * s.hRatio * s.spacing;
  if (s.plateLayers == 0) s.plateLayers = static_cast<int>(std::ceil(support / s.spacing - 1e-9));
  wholeSpacings(gap.at("height"), s.gap, s.spacing, "a gap height of");
  wholeSpacings(gap.at("length"), s.lengthX, s.spacing, "a length Lx of");
  wholeSpacings(gap.at("length"), s.lengthZ, s.spacing, "a length Lz of");
  for (double l : {s.lengthX, s.lengthZ})
    if (l < 2.0 * support)
      gap.at("length").fail("expected periodic lengths of at least twice the kernel support " + num(support) +
                            " m (so that no particle meets its own image), found " + num(l) +
                            " m: lengthen the box or refine the spacing");
  const double grainSpan = 2.0 * s.radiusMax + 2.0 * s.clearance;
  if (s.gap < grainSpan)
    gap.at("height").fail("expected a gap wider than the largest grain (2 x radius max " + num(s.radiusMax) +
                          " m) plus twice the clearance " + num(s.clearance) + " m, at least " +
                          num(grainSpan) + " m, found " + num(s.gap) +
                          " m: widen the gap or draw smaller grains");
  return s;
}

SlurrySpec readSlurrySpec(const std::filesystem::path& file) {
  return parseSlurrySpec(loadJsonFile(file), file.filename().string());
}

nlohmann::json generateSlurryCase(const SlurrySpec& s, const std::string& fileName) {
  using geometry::Vec3;
  const nlohmann::json none = nlohmann::json::object();  // the view below names a place, it reads nothing
  const JsonView where(none, fileName, "/grains");
  const double l = s.spacing;
  const double gapVolume = s.lengthX * s.gap * s.lengthZ;
  const double target = s.volumeFraction * gapVolume;
  const double eta = s.fluid.at("viscosity").get<double>();
  const double shearRate = s.plateSpeed / s.gap;

  // A grain is kept where its polyhedron, dilated by half the clearance (every face plane moved out by c/2,
  // which holds the grain's Minkowski sum with a ball of radius c/2), overlaps no other grain's dilation at
  // any periodic image (the exact overlap of geometry::overlap; the bounding spheres only skip the far
  // pairs), and its vertices stay c from both plates. So every placed pair is at least c apart, and a grain
  // is not rejected for its bounding sphere (which holds 4 to 5 times its volume).
  struct Grain {
    std::uint64_t seed;
    double radius, reach,
        volume;             // largest plane distance, bounding radius about the origin [m], volume [m^3]
    double centroidRadius;  // bounding radius about the centroid [m]
    geometry::ConvexPolyhedron dilated;  // body frame (origin = the planes' centre)
    Vec3 centre;
  };
  std::vector<Grain> placed;
  std::mt19937_64 rng(s.seed);
  double volume = 0.0;
  while (true) {
    Grain g;
    // A grain's seed below 2^53: JSON numbers beyond it are not interoperable (RFC 8259, section 6), and jq
    // 1.6, which the docs' scripts use to edit cases, rounds them to a double, silently giving the grain
    // another shape than the one placed here.
    g.seed = rng() >> 11;
    g.radius = s.radiusMin + (s.radiusMax - s.radiusMin) * geometry::shapes::uniform01(rng);
    std::vector<geometry::Plane> planes =
        geometry::shapes::randomGrainPlanes({s.planes, g.seed, g.radius, s.minRatio});
    const auto shape = geometry::ConvexPolyhedron::fromPlanes(planes, "grain");
    for (geometry::Plane& p : planes) p.offset += 0.5 * s.clearance;
    g.dilated = geometry::ConvexPolyhedron::fromPlanes(planes, "grain");
    g.reach = 0.0;
    double yMin = 0.0, yMax = 0.0;
    for (const Vec3& v : g.dilated.vertices()) g.reach = std::max(g.reach, v.norm());
    for (const Vec3& v : shape.vertices()) {
      yMin = std::min(yMin, v.y());
      yMax = std::max(yMax, v.y());
    }
    g.volume = shape.volume();
    g.centroidRadius = shape.boundingRadius();
    // Stop at the count that brings the grain volume closest to φ V (within half a grain).
    if (volume + 0.5 * g.volume > target) break;
    const double yLow = s.clearance - yMin, yHigh = s.gap - s.clearance - yMax;
    if (yHigh < yLow || 2.0 * g.reach > std::min(s.lengthX, s.lengthZ))
      where.fail("grain " + std::to_string(placed.size()) + " (plane distance " + num(g.radius) +
                 " m) spans " + num(yMax - yMin) + " m across the gap and reaches " + num(g.reach) +
                 " m from its centre: it does not fit a gap of " + num(s.gap) + " m and a box of " +
                 num(s.lengthX) + " x " + num(s.lengthZ) +
                 " m with the clearance: widen the gap or the box, or draw smaller grains");
    bool ok = false;
    for (int attempt = 0; attempt < s.maxAttempts && !ok; ++attempt) {
      g.centre = Vec3(s.lengthX * geometry::shapes::uniform01(rng),
                      yLow + (yHigh - yLow) * geometry::shapes::uniform01(rng),
                      s.lengthZ * geometry::shapes::uniform01(rng));
      ok = true;
      const auto mine = g.dilated.transformed(geometry::Pose{g.centre});
      for (std::size_t j = 0; j < placed.size() && ok; ++j) {
        const Grain& o = placed[j];
        for (int ix = -1; ix <= 1 && ok; ++ix)
          for (int iz = -1; iz <= 1 && ok; ++iz) {
            const Vec3 image = o.centre + Vec3(ix * s.lengthX, 0.0, iz * s.lengthZ);
            const double reach = g.reach + o.reach;
            if ((g.centre - image).squaredNorm() >= reach * reach) continue;
            ok = !geometry::overlap(mine, o.dilated.transformed(geometry::Pose{image})).overlapping;
          }
      }
    }
    if (!ok)
      where.fail(
          "could not place grain " + std::to_string(placed.size() + 1) + " in " +
          std::to_string(s.maxAttempts) + " draws, with " + std::to_string(placed.size()) +
          " grains placed (volume fraction " + num(volume / gapVolume) +
          "): lower volume_fraction or the clearance, widen the gap or the box, or raise max_attempts");
    volume += g.volume;
    placed.push_back(std::move(g));
  }
  // The DEM's minimum-image contact search (run/scene.cpp) asks each periodic length to be at least the
  // largest sum of two bounding diameters about the centroids, a body with its own image included: 4 r_max.
  double rMax = 0.0;
  std::size_t widest = 0;
  for (std::size_t i = 0; i < placed.size(); ++i)
    if (placed[i].centroidRadius > rMax) {
      rMax = placed[i].centroidRadius;
      widest = i;
    }
  if (std::min(s.lengthX, s.lengthZ) < 4.0 * rMax)
    JsonView(none, fileName, "/gap/length")
        .fail(
            "expected periodic lengths of at least 4 x the largest grain's bounding radius (the DEM's "
            "minimum-image search: the sum of two bounding diameters), found " +
            num(std::min(s.lengthX, s.lengthZ)) + " m < 4 x " + num(rMax) + " m = " + num(4.0 * rMax) +
            " m (grain_" + std::to_string(widest) + "): lengthen the box or draw smaller grains");
  if (placed.empty())
    JsonView(none, fileName, "/grains/volume_fraction")
        .fail("expected a volume fraction that holds at least one grain: phi V = " + num(target) +
              " m^3 is less than half a grain; raise volume_fraction or enlarge the box");

  const int nx = static_cast<int>(std::round(s.lengthX / l)),
            nz = static_cast<int>(std::round(s.lengthZ / l));
  auto plate = [&](const char* name, double yFirst, nlohmann::json motion) {
    return nlohmann::json{{"name", name},
                          {"shape", {{"type", "cube"}, {"edge", l}}},
                          {"position", {0.5 * l, yFirst, 0.5 * l}},
                          {"tile", {{"counts", {nx, s.plateLayers, nz}}, {"pitch", {l, l, l}}}},
                          {"density", s.grainDensity},
                          {"material", s.material},
                          {"motion", std::move(motion)}};
  };
  nlohmann::json bodies = nlohmann::json::array();
  bodies.push_back(plate("workpiece", -(s.plateLayers - 0.5) * l, "fixed"));
  bodies.push_back(plate("lapping_plate", s.gap + 0.5 * l,
                         {{"type", "prescribed"}, {"velocity", {s.plateSpeed, 0.0, 0.0}}}));
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const Grain& g = placed[i];
    // Each grain starts with the fluid's undisturbed motion at its centre: the linear profile's velocity and
    // its rotation, -γ̇/2 about z (the free spin of a sphere in shear), so the start-up transient is short.
    bodies.push_back({{"name", "grain_" + std::to_string(i)},
                      {"shape",
                       {{"type", "random"},
                        {"planes", s.planes},
                        {"seed", g.seed},
                        {"radius", g.radius},
                        {"min_ratio", s.minRatio}}},
                      {"position", {g.centre.x(), g.centre.y(), g.centre.z()}},
                      {"density", s.grainDensity},
                      {"material", s.material},
                      {"velocity", {shearRate * g.centre.y(), 0.0, 0.0}},
                      {"angular_velocity", {0.0, 0.0, -0.5 * shearRate}}});
  }

  const double area = s.lengthX * s.lengthZ;
  const double plateForce = eta * area * s.plateSpeed / s.gap;  // the pure fluid's, η A V / s [N]
  const nlohmann::json box = {{0.0, 0.0, 0.0}, {s.lengthX, s.gap, s.lengthZ}};
  nlohmann::json fluid = s.fluid;
  fluid["spacing"] = l;
  fluid["h_ratio"] = s.hRatio;
  fluid["region"] = {{"box", box}};
  fluid["initial_velocity"] = {
      {"type", "linear_shear"}, {"rate", shearRate}, {"component", "x"}, {"axis", "y"}, {"origin", 0.0}};

  const std::string source =
      "eta A V / s of the fluid alone (plane Couette), A = Lx Lz; the slurry's ratio to it "
      "is its relative viscosity";
  nlohmann::json monitors = {{"workpiece_force",
                              {{"type", "body_force"},
                               {"body", "workpiece"},
                               {"window", 0.5},
                               {"reference", {{"value", {plateForce, 0.0, 0.0}}, {"source", source}}}}},
                             {"lapping_plate_force",
                              {{"type", "body_force"},
                               {"body", "lapping_plate"},
                               {"window", 0.5},
                               {"reference", {{"value", {-plateForce, 0.0, 0.0}}, {"source", source}}}}},
                             {"velocity_profile",
                              {{"type", "velocity_profile"},
                               {"axis", "y"},
                               {"component", "x"},
                               {"bins", static_cast<int>(std::round(s.gap / l))},
                               {"window", 0.5}}},
                             {"density", {{"type", "density_range"}}}};
  // The process monitors (docs/slurry.md, "Monitors"): each plate's relative viscosity (`speed` the other
  // plate's velocity relative to it, so both read +1 for the pure fluid), the workpiece's normal load in its
  // contact and fluid parts, its contacts with their normal forces binned, the grains' mean and spread of
  // velocity and spin, and the grain–grain contacts.
  const std::string etaSource = "1: the pure fluid's plane Couette force eta A V / s";
  auto relativeViscosity = [&](const char* body, double speed) {
    return nlohmann::json{{"type", "relative_viscosity"},
                          {"body", body},
                          {"gap", s.gap},
                          {"speed", speed},
                          {"area", area},
                          {"axis", "x"},
                          {"window", 0.5},
                          {"reference", {{"value", 1.0}, {"source", etaSource}}}};
  };
  monitors["eta_r_workpiece"] = relativeViscosity("workpiece", s.plateSpeed);
  monitors["eta_r_lapping_plate"] = relativeViscosity("lapping_plate", -s.plateSpeed);
  monitors["workpiece_load"] = {
      {"type", "body_load_split"}, {"body", "workpiece"}, {"axis", "y"}, {"window", 0.5}};
  // The histogram's scale: the Stokes drag of the largest grain at the plate speed, 6 π η r V, the order of
  // the fluid's push on a grain (forces beyond it count in the last bin).
  const double forceScale = 6.0 * std::numbers::pi * eta * s.radiusMax * std::abs(s.plateSpeed);
  monitors["workpiece_contacts"] = {{"type", "contact_histogram"},
                                    {"body", "workpiece"},
                                    {"bins", 10},
                                    {"range", {0.0, forceScale}},
                                    {"window", 0.5}};
  nlohmann::json grainNames = nlohmann::json::array();
  for (std::size_t i = 0; i < placed.size(); ++i) grainNames.push_back("grain_" + std::to_string(i));
  monitors["grains"] = {{"type", "body_statistics"}, {"bodies", grainNames}, {"window", 0.5}};
  monitors["grain_contacts"] = {{"type", "contact_count"}, {"between", "free"}, {"window", 0.5}};

  std::string description = s.description.empty() ? std::string() : s.description + " ";
  description += "Generated by demsph generate slurry (seed " + std::to_string(s.seed) +
                 "): " + std::to_string(placed.size()) + " random " + std::to_string(s.planes) +
                 "-plane grains, volume fraction " + num(volume / gapVolume) + " (asked " +
                 num(s.volumeFraction) + "), in a gap s = " + num(s.gap) +
                 " m between a fixed workpiece (y < 0) and a lapping plate at V = " + num(s.plateSpeed) +
                 " m/s along +x (y > s), periodic " + num(s.lengthX) + " x " + num(s.lengthZ) +
                 " m in x and z; pure-fluid plate force eta A V / s = " + num(plateForce) + " N.";
  nlohmann::json doc = {{"name", s.name},      {"description", description},
                        {"bodies", bodies},    {"model", s.model},
                        {"fluid", fluid},      {"domain", {{"box", box}, {"periodic", {"x", "z"}}}},
                        {"time", s.time},      {"output", s.output},
                        {"monitors", monitors}};
  // The case must read back: a model, time or output section the spec passed through is checked here, at the
  // same JSON path as in the spec.
  parseCase(doc, fileName, std::filesystem::path("."));
  return doc;
}

std::string slurryCaseText(const nlohmann::json& caseDocument) {
  return caseDocument.dump(2) + "\n";
}

}  // namespace demsph::cases
