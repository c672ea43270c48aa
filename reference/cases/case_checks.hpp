// The checks of a case across fields, sections and what `run` needs: every rule that relates two values of a
// case file (a key to the model it is read by, a region to the domain, a monitor to the side it measures, a
// body's motion to its initial velocities ...) is here, in one place. What one value must be (a number > 0,
// an axis, a known name) is checked where it is parsed (case_parse.cpp, monitor_table.cpp, json_reader.cpp);
// what depends on the built scene (particle counts, bounding radii, memory) where the scene is built
// (run/scene.cpp, run/scene_limits.cpp).
//
// The parse checks (parseCase calls them as it reads the sections they relate) throw CaseError at the JSON
// path of the offending value; the run checks (run/scene.cpp calls them before it builds a scene) name the
// key `run` needs: "<file>: /bodies/0/material: missing (required by `run`: ...)".
#pragma once

#include <map>
#include <string>

#include "cases/case_def.hpp"
#include "cases/json_reader.hpp"

namespace demsph::cases {

// ---- while parsing (parseCase) ----------------------------------------------------------------------------

/// A body's motion and its other keys agree: a tiled body is not free; a fixed or prescribed body takes no
/// initial "velocity" or "angular_velocity" (`v` is the body's object; its motion read, its tile not yet).
void checkBodyMotion(const BodyDef& body, const JsonView& v);

/// Each body's material gives only the damping parameter the case's normal law reads (`pathOf`: body name →
/// the JSON path of its object).
void checkMaterialsFitLaw(const CaseDef& def, const std::map<std::string, std::string>& pathOf);

/// The sections that need others are there: a "fluid" needs a "domain" and a "time", an "output" a "time",
/// "monitors" a fluid or bodies; fluid.walls are for cases without bodies (`def` holds the bodies read).
void checkSections(const CaseDef& def, const JsonView& root);

/// time.safety_factor scales the automatic step only: not with a time.dt.
void checkTime(const JsonView& time);

/// The fluid's keys fit the model's viscosity: "viscosity" η with "morris" only (and required by it),
/// "artificial_viscosity" with "artificial_liggghts" only (and required by it). Before the fluid is read.
void checkFluidKeysFitModel(const JsonView& fluid, const ModelDef& model);

/// The fluid, read, fits the rest of the case: a linear shear below the speed of light over the region, a
/// hydrostatic density along a closed gravity axis, each wall inside the domain, one spacing thick and
/// clear of the fluid and of the other walls, and the fluid region's lattice fits the domain (the region
/// inside it and at least one spacing thick, a whole number of spacings along a periodic axis it spans,
/// each periodic axis at least 3 kernel supports long).
void checkFluid(const CaseDef& def, const JsonView& fluid, const JsonView& domain);

/// domain.mean_pressure_gradient "weight" has what it balances: gravity, a fluid, periodic axes along
/// gravity, and no body or wall that carries a load of its own.
void checkMeanPressureGradient(const CaseDef& def, const JsonView& domain);

/// time.dem_subcycling true sub-cycles the DEM inside the fluid's step: only a case with a fluid and bodies.
void checkDemSubcycling(const CaseDef& def, const JsonView& root);

// ---- before a run (run/scene.cpp) -------------------------------------------------------------------------

/// A fluid run: a fluid and no bodies.
void checkFluidRun(const CaseDef& def);

/// A DEM run: bodies and no fluid, a "time", a material for every body, spheres with spheres only, and a
/// time.dt unless a free body sets the automatic step.
void checkDemRun(const CaseDef& def);

/// A coupled run: the viscosity "morris" (the wall couplings take η), no sphere among the bodies, and what
/// the fluid and DEM runs need of their parts.
void checkCoupledRun(const CaseDef& def);

}  // namespace demsph::cases
