#include "run/run_model.hpp"

#include <limits>
#include <sstream>

#include "run/scene_limits.hpp"
#include "run/step_loop.hpp"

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

void checkTimeStep(const FluidScene& scene, const sph::TimeStepLimits& limits0, std::ostream& log,
                   std::size_t memoryBudget) {
  std::ostringstream detail;
  detail.precision(4);
  detail << "the smallest of: acoustic 0.25 h/(c + max|v|) = "
         << formatLimit(limits0.acoustic, "no sound speed")
         << ", viscous 0.125 h²/ν = " << formatLimit(limits0.viscous, "no viscosity")
         << ", force 0.25 sqrt(h/max|a|) = " << formatLimit(limits0.force, "no acceleration");
  const double dt0 = scene.time.dt ? *scene.time.dt : scene.time.safetyFactor * limits0.min();
  checkRunLength(scene.time, scene.output, scene.caseFile, dt0, detail.str(),
                 monitorColumnCount(scene.monitors), memoryBudget);
  checkStepMargin(scene.time, scene.caseFile, limits0.min(), "stability limit", detail.str(), log);
}

}  // namespace demsph::run
