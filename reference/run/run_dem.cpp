// runDem for every combination of the DEM registries (kernels/registry.hpp), from the table of
// run_dem_instantiate.hpp. Also the DEM time-step check.
#include <limits>
#include <sstream>

#include "cases/json_reader.hpp"
#include "run/run_dem_instantiate.hpp"
#include "run/scene_limits.hpp"
#include "run/step_loop.hpp"

namespace demsph::run {

namespace {

std::string contactLimitDetail(const DemScene& scene, std::string_view law) {
  std::ostringstream detail;
  detail.precision(4);
  detail << "t_c/" << dem::kStepsPerContact << ", t_c the duration of an impact under the " << law
         << " law at the impact speed " << scene.impactSpeed << " m/s, from " << scene.impactSpeedSource
         << ", or of a body's largest face landing flat, if shorter";
  return detail.str();
}

}  // namespace

void checkDemSubStep(const DemScene& scene, double limit, std::string_view law, std::ostream& log) {
  if (!(limit < std::numeric_limits<double>::infinity())) return;  // no free body: one sub-step
  cases::TimeDef automatic = scene.time;  // the sub-step is safety_factor × limit at most, whatever the dt
  automatic.dt.reset();
  checkStepMargin(automatic, scene.caseFile, limit, "DEM contact limit",
                  contactLimitDetail(scene, law) + "; the DEM sub-step of time.dem_subcycling", log);
}

void checkDemTimeStep(const DemScene& scene, double limit, std::string_view law, std::ostream& log,
                      std::size_t memoryBudget) {
  std::ostringstream detail;
  detail << contactLimitDetail(scene, law);
  const double dt0 = scene.time.dt ? *scene.time.dt : scene.time.safetyFactor * limit;
  checkRunLength(scene.time, scene.output, scene.caseFile, dt0, detail.str(),
                 monitorColumnCount(scene.monitors), memoryBudget);
  if (!(limit < std::numeric_limits<double>::infinity())) return;  // no free body: nothing to resolve
  checkStepMargin(scene.time, scene.caseFile, limit, "DEM contact limit", detail.str(), log);
}

namespace detail {
extern const RunDemTable runDemInstances;
const RunDemTable runDemInstances = runDemTable(DemCombinations{});
}  // namespace detail

}  // namespace demsph::run
