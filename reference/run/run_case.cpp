#include "run/run_case.hpp"

#include <limits>
#include <sstream>
#include <variant>

#include "cases/case_reader.hpp"
#include "cases/json_reader.hpp"
#include "run/run_coupled.hpp"
#include "run/run_dem.hpp"
#include "run/run_model.hpp"
#include "run/scene_limits.hpp"

namespace demsph::run {

namespace {

std::string formatLimit(double x, const char* whyNone) {
  if (x == std::numeric_limits<double>::infinity()) return std::string("none (") + whyNone + ")";
  std::ostringstream out;
  out.precision(4);
  out << x << " s";
  return out.str();
}

}  // namespace

void checkStepMargin(const cases::TimeDef& time, const std::string& caseFile, double limit,
                     std::string_view limitName, const std::string& limitDetail, std::ostream& log) {
  const bool fixed = time.dt.has_value();
  const double dt = fixed ? *time.dt : time.safetyFactor * limit;
  const double ratio = dt / limit;
  if (!(ratio > kStepMargin)) return;
  std::ostringstream what;
  what.precision(4);
  if (fixed) {
    what << "dt = " << dt << " s is ";
  } else {
    what << "the automatic step safety_factor × limit = " << dt << " s is ";
  }
  what << ratio << " × the " << limitName << " " << limit << " s at t = 0 (" << limitDetail
       << "), above the allowed margin of " << kStepMargin << " ×";
  const std::string where = caseFile + (fixed ? ": /time/dt: " : ": /time/safety_factor: ");
  if (!time.allowUnstableDt) {
    throw cases::CaseError(where + what.str() + "; lower it" + (fixed ? ", remove it for the automatic step," : "") +
                           " or set \"allow_unstable_dt\": true to run anyway");
  }
  log << "demsph: warning: " << where << what.str() << "; running anyway (allow_unstable_dt)\n" << std::flush;
}

std::size_t monitorColumnCount(const std::vector<cases::MonitorDef>& monitors) {
  std::size_t columns = 0;
  for (const cases::MonitorDef& m : monitors) columns += cases::monitorColumns(m).size();
  return columns;
}

void checkTimeStep(const FluidScene& scene, const sph::TimeStepLimits& limits0, std::ostream& log,
                   std::size_t memoryBudget) {
  std::ostringstream detail;
  detail.precision(4);
  detail << "the smallest of: acoustic 0.25 h/(c + max|v|) = " << formatLimit(limits0.acoustic, "no sound speed")
         << ", viscous 0.125 h²/ν = " << formatLimit(limits0.viscous, "no viscosity")
         << ", force 0.25 sqrt(h/max|a|) = " << formatLimit(limits0.force, "no acceleration");
  const double dt0 = scene.time.dt ? *scene.time.dt : scene.time.safetyFactor * limits0.min();
  checkRunLength(scene.time, scene.output, scene.caseFile, dt0, detail.str(), monitorColumnCount(scene.monitors),
                 memoryBudget);
  checkStepMargin(scene.time, scene.caseFile, limits0.min(), "stability limit", detail.str(), log);
}

RunResult runCase(const cases::CaseDef& def, const RunOptions& options) {
  checkSceneSize(def, options.memoryBudget);  // before anything is built
  // The one place the model's names become types: each Choice holds an mp_identity tag. A case with bodies
  // and no fluid is a DEM run; with both, a coupled run (its DEM axes become types in makeDemSide).
  if (!def.bodies.empty() && def.fluid) {
    const CoupledScene scene = buildCoupledScene(def);
    return std::visit(
        [&](auto kernel, auto eos, auto wall, auto scalar) {
          return runCoupled<typename decltype(kernel)::type, typename decltype(eos)::type,
                            typename decltype(wall)::type, typename decltype(scalar)::type>(scene, options);
        },
        def.model.kernel, def.model.eos, def.model.wallCoupling, def.model.scalar);
  }
  if (!def.bodies.empty() && !def.fluid) {
    const DemScene scene = buildDemScene(def);
    return std::visit(
        [&](auto detector, auto law, auto friction) {
          return runDem<typename decltype(detector)::type, typename decltype(law)::type,
                        typename decltype(friction)::type>(scene, options);
        },
        scene.model.detector, scene.model.normalLaw, scene.model.friction);
  }
  const FluidScene scene = buildFluidScene(def);
  return std::visit(
      [&](auto kernel, auto eos, auto viscosity, auto scalar) {
        return runModel<typename decltype(kernel)::type, typename decltype(eos)::type,
                        typename decltype(viscosity)::type, typename decltype(scalar)::type>(scene, options);
      },
      scene.model.kernel, scene.model.eos, scene.model.viscosity, scene.model.scalar);
}

}  // namespace demsph::run
