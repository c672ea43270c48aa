#include "cases/case_checks.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "cases/case_reader.hpp"
#include "cases/parse_helpers.hpp"
#include "io/number_format.hpp"

namespace demsph::cases {

namespace {

/// Two boxes share a volume (touching faces do not).
bool boxesOverlap(const BoxRegion& a, const BoxRegion& b, double tol) {
  for (Axis k = 0; k < 3; ++k)
    if (a.hi[k] <= b.lo[k] + tol || b.hi[k] <= a.lo[k] + tol) return false;
  return true;
}

/// The fastest lattice site of a linear shear lies at a face of the region: |γ̇| × its largest distance from
/// the origin.
void checkShearSpeed(const FluidDef& fluid, const JsonView& fluidView) {
  const auto* shear = std::get_if<LinearShearVelocity>(&fluid.initialVelocity);
  if (!shear) return;
  const int a = shear->axis;
  const double far =
      std::max(std::abs(fluid.region.lo[a] - shear->origin), std::abs(fluid.region.hi[a] - shear->origin));
  checkSpeed(fluidView.at("initial_velocity").at("rate"), std::abs(shear->rate) * far,
             "a shear rate whose fastest velocity in the region is");
}

/// "hydrostatic" needs gravity along exactly one axis, and that axis closed.
void checkHydrostatic(const CaseDef& def, const JsonView& fluidView) {
  if (def.fluid->initialDensity != InitialDensity::Hydrostatic) return;
  const JsonView v = fluidView.at("initial_density");
  const Vec3& gravity = def.gravity;
  int axis = -1, count = 0;
  for (Axis k = 0; k < 3; ++k) {
    if (gravity[k] != 0.0) axis = k, ++count;
  }
  if (count != 1) {
    v.fail("\"hydrostatic\" needs gravity along exactly one axis; /gravity is [" + formatLength(gravity[0]) +
           ", " + formatLength(gravity[1]) + ", " + formatLength(gravity[2]) + "] m/s^2");
  }
  if (def.domain->periodic[axis]) {
    v.fail(std::string("\"hydrostatic\" needs the gravity axis ") + kAxisNames[axis] +
           " closed, but the domain is periodic along it (a periodic column has no hydrostatic balance)");
  }
}

/// Each wall inside the domain, at least one spacing thick, clear of the fluid region and of earlier walls.
void checkFluidWalls(const FluidDef& fluid, const DomainDef& domain, const JsonView& fluidView) {
  if (fluid.walls.empty()) return;
  const std::vector<JsonView> items = fluidView.at("walls").items();
  const double tol = 1e-6 * fluid.spacing;
  for (std::size_t i = 0; i < fluid.walls.size(); ++i) {
    const FluidWallDef& wall = fluid.walls[i];
    const JsonView box = items[i].at("region").at("box");
    for (Axis k = 0; k < 3; ++k) {
      const double extent = domain.hi[k] - domain.lo[k];
      if (wall.region.lo[k] < domain.lo[k] - 1e-9 * extent ||
          wall.region.hi[k] > domain.hi[k] + 1e-9 * extent)
        box.fail("the wall region " + describeBox(wall.region.lo, wall.region.hi) +
                 " does not fit the domain " + describeBox(domain.lo, domain.hi) + " along " + kAxisNames[k]);
      if (wall.region.hi[k] - wall.region.lo[k] < fluid.spacing * (1.0 - 1e-6))
        box.fail(std::string("the wall region is thinner than one spacing along ") + kAxisNames[k] +
                 ": it holds no particle");
    }
    if (boxesOverlap(wall.region, fluid.region, tol))
      box.fail("the wall region " + describeBox(wall.region.lo, wall.region.hi) +
               " overlaps the fluid region " + describeBox(fluid.region.lo, fluid.region.hi) +
               " (their particles would coincide)");
    for (std::size_t j = 0; j < i; ++j)
      if (boxesOverlap(wall.region, fluid.walls[j].region, tol))
        box.fail("the wall region overlaps the region of the wall \"" + fluid.walls[j].name + "\"");
  }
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
          formatLength(length) + " m is " + formatLength(ratio) +
          " spacings: a periodic lattice needs a whole " + "number (e.g. spacing " +
          formatLength(length / n0) + " or " + formatLength(length / n1) +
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
                                " m, in whole cells of at least one cutoff) that the periodic neighbour "
                                "search needs; make the box longer or h smaller");
    }
  }
}

/// A fluid or DEM run has one side only.
void refuseCoupled(const CaseDef& def) {
  if (def.fluid && !def.bodies.empty()) {
    throw CaseError(def.file + ": /bodies: this case has a fluid and " + std::to_string(def.bodies.size()) +
                    " bod" + (def.bodies.size() == 1 ? "y" : "ies") +
                    ": a coupled case (buildCoupledScene), not a fluid-only or DEM-only one");
  }
}

/// What the bodies of a DEM or coupled run need: a "time", a material each, and spheres with spheres only.
void checkRunBodies(const CaseDef& def) {
  if (def.bodies.empty()) throw CaseError(def.file + ": /bodies: missing (a DEM run needs bodies)");
  if (!def.time) {
    throw CaseError(def.file +
                    ": /time: missing (required by `run`: \"end\" [s] is the simulated time to reach)");
  }
  for (std::size_t i = 0; i < def.bodies.size(); ++i) {
    if (!def.bodies[i].material) {
      throw CaseError(
          def.file + ": /bodies/" + std::to_string(i) +
          "/material: missing (required by `run`: the contact law needs the body's \"E\" [Pa] and " +
          "\"nu\" [-])");
    }
  }
  // The exact sphere contact is sphere–sphere only: a sphere never meets a polyhedron.
  const auto sphere = std::find_if(def.bodies.begin(), def.bodies.end(),
                                   [](const BodyDef& d) { return sphereRadius(d.shape).has_value(); });
  const auto poly = std::find_if(def.bodies.begin(), def.bodies.end(),
                                 [](const BodyDef& d) { return !sphereRadius(d.shape).has_value(); });
  if (sphere != def.bodies.end() && poly != def.bodies.end()) {
    throw CaseError(def.file + ": /bodies/" + std::to_string(poly - def.bodies.begin()) + "/shape: body \"" +
                    poly->name + "\" is a polyhedron (\"" + shapeTypeName(poly->shape) + "\") and body \"" +
                    sphere->name +
                    "\" a \"sphere\": demsph's sphere contact is exact between two spheres only; " +
                    "make every body a sphere, or use \"geodesic_sphere\" polyhedra");
  }
}

}  // namespace

void checkBodyMotion(const BodyDef& body, const JsonView& v) {
  if (const auto t = v.find("tile"); t && std::holds_alternative<FreeMotion>(body.motion)) {
    t->fail(std::string("a tiled body is a rigid assembly of copies and cannot be free: give \"motion\": "
                        "\"fixed\" or {\"type\": \"prescribed\", ...}, found \"motion\": \"free\"") +
            (v.has("motion") ? "" : " (the default)"));
  }
  if (std::holds_alternative<FreeMotion>(body.motion)) return;
  // A fixed body does not move and a prescribed one moves as its motion says: an initial velocity would be
  // silently ignored.
  for (const char* key : {"velocity", "angular_velocity"}) {
    if (const auto x = v.find(key)) {
      x->fail(std::string("a ") + motionName(body.motion) + " body takes no initial \"" + key + "\"" +
              (std::holds_alternative<PrescribedMotion>(body.motion)
                   ? " (give it in \"motion\": {\"type\": \"prescribed\", \"" + std::string(key) + "\": ...})"
                   : std::string(" (it never moves)")) +
              ", found " + describeJson(x->json()));
    }
  }
}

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
      throw CaseError(at + "restitution: only the normal law \"hertz_liggghts\" reads a restitution; \"" +
                      law + "\" damps through \"damping\" c [s/m]; found restitution " +
                      io::formatNumber(b.material->restitution));
    }
  }
}

void checkSections(const CaseDef& def, const JsonView& root) {
  const auto fluid = root.find("fluid");
  for (const char* key : {"domain", "time"}) {
    if (fluid && !root.has(key)) {
      throw CaseError(def.file + ": /" + key + ": missing (required key when the case has a \"fluid\")");
    }
  }
  if (const auto o = root.find("output"); o && !root.has("time")) {
    o->fail("\"output\" needs a \"time\" section (its interval defaults to time.end / 100)");
  }
  if (fluid && fluid->json().is_object() && !def.bodies.empty()) {
    if (const auto walls = fluid->find("walls")) {
      walls->fail(
          "boundary-particle walls are for fluid cases; a case with bodies couples "
          "the fluid to them through model.wall_coupling (make the walls bodies)");
    }
  }
  if (const auto mon = root.find("monitors"); mon && !fluid && def.bodies.empty()) {
    mon->fail(
        "the monitors measure the fluid or the bodies, and this case has neither a \"fluid\" nor "
        "\"bodies\"");
  }
}

void checkTime(const JsonView& time) {
  if (time.json().is_object() && time.has("dt") && time.has("safety_factor")) {
    time.at("safety_factor")
        .fail("\"safety_factor\" scales the automatic step only; give it or \"dt\", not both");
  }
}

void checkFluidKeysFitModel(const JsonView& v, const ModelDef& model) {
  if (!v.json().is_object()) return;  // the fluid's reader says what it expected
  const std::string_view viscosityModel = choiceName(model.viscosity);
  const bool morris = viscosityModel == kernels::MorrisViscosity::name;
  if (const auto eta = v.find("viscosity")) {
    if (!morris) {
      eta->fail("\"viscosity\" (η) is read by the model viscosity \"morris\" only; with \"" +
                std::string(viscosityModel) + "\" give \"artificial_viscosity\" instead");
    }
  } else if (morris) {
    throw CaseError(v.where() + "/viscosity: missing (required key for the model viscosity \"morris\")");
  }
  const bool artificial = viscosityModel == kernels::ArtificialViscosityLiggghts::name;
  if (const auto av = v.find("artificial_viscosity")) {
    if (!artificial) {
      av->fail(
          "\"artificial_viscosity\" is read by the model viscosity \"artificial_liggghts\" only; the "
          "model viscosity is \"" +
          std::string(viscosityModel) + "\"");
    }
  } else if (artificial) {
    throw CaseError(
        v.where() +
        "/artificial_viscosity: missing (required key for the model viscosity \"artificial_liggghts\")");
  }
}

void checkFluid(const CaseDef& def, const JsonView& fluidView, const JsonView& domainView) {
  checkShearSpeed(*def.fluid, fluidView);
  checkHydrostatic(def, fluidView);
  checkFluidWalls(*def.fluid, *def.domain, fluidView);
  checkFluidFitsDomain(*def.fluid, *def.domain, def.model, fluidView, domainView);
}

void checkDemSubcycling(const CaseDef& def, const JsonView& root) {
  if (!def.time || !def.time->demSubcycling || (def.fluid && !def.bodies.empty())) return;
  root.at("time")
      .at("dem_subcycling")
      .fail(std::string("true sub-cycles the DEM inside the fluid's step, and this case has ") +
            (def.fluid ? "no bodies" : "no fluid") + ": drop the key or set it false");
}

void checkMeanPressureGradient(const CaseDef& def, const JsonView& domainView) {
  if (!def.domain || !def.domain->meanPressureGradientCarriesWeight) return;
  const JsonView at = *domainView.find("mean_pressure_gradient");
  if (!def.fluid)
    at.fail("\"weight\" balances the weight of a fluid and its bodies, and this case has no \"fluid\"");
  if (def.gravity.isZero(0.0))
    at.fail(
        "\"weight\" balances the weight under gravity, and this case has none (\"gravity\" is absent or "
        "zero)");
  for (Axis k = 0; k < 3; ++k)
    if (def.gravity[k] != 0.0 && !def.domain->periodic[k])
      at.fail(
          std::string("\"weight\" is for a box periodic along gravity (nothing else carries the weight), and "
                      "gravity acts along ") +
          kAxisNames[k] + ", which is not periodic: make it periodic or drop the key");
  for (const BodyDef& b : def.bodies)
    if (!std::holds_alternative<FreeMotion>(b.motion))
      at.fail("\"weight\" balances the weight of a suspension that nothing holds, and body \"" + b.name +
              "\" is " + (std::holds_alternative<FixedMotion>(b.motion) ? "fixed" : "prescribed") +
              ": it would carry a load of its own; make every body free or drop the key");
  if (!def.fluid->walls.empty())
    at.fail("\"weight\" balances the weight of a suspension that nothing holds, and the fluid has walls");
}

void checkFluidRun(const CaseDef& def) {
  refuseCoupled(def);
  if (!def.fluid)
    throw CaseError(def.file + ": /fluid: missing (`run` needs a fluid or bodies: there is nothing to run)");
}

void checkDemRun(const CaseDef& def) {
  refuseCoupled(def);
  checkRunBodies(def);
  const bool anyFree = std::any_of(def.bodies.begin(), def.bodies.end(), [](const BodyDef& b) {
    return std::holds_alternative<FreeMotion>(b.motion);
  });
  if (!def.time->dt && !anyFree) {
    throw CaseError(def.file +
                    ": /time/dt: missing (the automatic DEM step resolves the impacts of the free " +
                    "bodies, and this case has none: give \"dt\" [s])");
  }
}

void checkCoupledRun(const CaseDef& def) {
  if (!std::holds_alternative<boost::mp11::mp_identity<kernels::MorrisViscosity>>(def.model.viscosity)) {
    throw CaseError(def.file +
                    ": /model/viscosity: expected \"morris\" in a coupled case (the wall couplings " +
                    "take the fluid's dynamic viscosity η), found \"" +
                    std::string(choiceName(def.model.viscosity)) + "\"");
  }
  for (std::size_t i = 0; i < def.bodies.size(); ++i) {
    if (sphereRadius(def.bodies[i].shape)) {
      throw CaseError(def.file + ": /bodies/" + std::to_string(i) + "/shape: body \"" + def.bodies[i].name +
                      "\" is a \"sphere\", which is DEM-only: the fluid couples to polyhedra (use " +
                      "\"geodesic_sphere\")");
    }
  }
  if (!def.fluid)
    throw CaseError(def.file + ": /fluid: missing (`run` needs a fluid or bodies: there is nothing to run)");
  checkRunBodies(def);
}

}  // namespace demsph::cases
