// `demsph run`: a case from CaseDef to its outputs. runCase builds the scene and turns the names of the
// case's model section into template arguments with one std::visit (the only place a name becomes a type):
// for a fluid case the four fluid axes, running runModel<Kernel, Eos, Viscosity, Real>; for a DEM case
// (bodies, no fluid) the three DEM axes, running runDem<Detector, NormalLaw, Friction>. Each is a step loop
// with its monitors, watchdog and output (summary.json, series.csv, fluid_NNNNNN.vtp + fluid.pvd or
// bodies_NNNNNN.vtp + bodies.pvd in the output folder). A case with a fluid and bodies is a coupled run,
// runCoupled<Kernel, Eos, WallCoupling, Real> (run_coupled.hpp), writing both collections.
#pragma once

#include <filesystem>
#include <iostream>
#include <ostream>
#include <string>

#include "cases/case_def.hpp"
#include "io/summary.hpp"

namespace demsph::run {

struct RunOptions {
  std::filesystem::path outDir;    ///< created if absent; a previous run's files in it are replaced
  bool quiet = false;              ///< no progress lines and no closing line (warnings still show)
  double progressAfter = 2.0;      ///< wall time before the first progress line [s]
  std::ostream* log = &std::cerr;  ///< warnings and progress
  std::size_t memoryBudget = 0;    ///< a run estimated to hold more is refused [B]; 0: the physical memory
};

struct RunResult {
  io::RunSummary summary;   ///< as written to summary.json
  bool unstable = false;    ///< the watchdog stopped the run; summary.diagnostic says why
  std::size_t outputs = 0;  ///< output times written (rows of series.csv, .vtp files when VTK is on)
};

/// Run a case: a fluid alone (runModel), bodies alone (runDem) or both (runCoupled). Throws cases::CaseError
/// for what the case asks and run cannot do (neither a fluid nor bodies, a body without a material, a time
/// step refused as unstable, a scene too large for the memory budget or a run of too many steps
/// (scene_limits.hpp), ...) and io::OutputError if the output cannot be written. A run the watchdog
/// stops is not an exception: RunResult::unstable.
RunResult runCase(const cases::CaseDef& def, const RunOptions& options);

}  // namespace demsph::run
