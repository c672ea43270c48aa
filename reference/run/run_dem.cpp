// runDem for every combination of the DEM registries (kernels/registry.hpp): 3 detectors × 3 normal laws ×
// 2 friction laws = 18. The dispatch in run_case.cpp visits every combination, so a registry member missing
// here is a link error; the static_assert says so at compile time first. Also the DEM time-step check.
#include <limits>
#include <sstream>

#include "cases/json_reader.hpp"
#include "run/run_dem_impl.hpp"
#include "run/scene_limits.hpp"
#include "run/step_loop.hpp"

namespace demsph::run {

void checkDemTimeStep(const DemScene& scene, double limit, std::string_view law, std::ostream& log,
                      std::size_t memoryBudget) {
  std::ostringstream detail;
  detail.precision(4);
  detail << "t_c/" << dem::kStepsPerContact << ", t_c the duration of an impact under the " << law
         << " law at the impact speed " << scene.impactSpeed << " m/s, from " << scene.impactSpeedSource
         << ", or of a body's largest face landing flat, if shorter";
  const double dt0 = scene.time.dt ? *scene.time.dt : scene.time.safetyFactor * limit;
  checkRunLength(scene.time, scene.output, scene.caseFile, dt0, detail.str(), monitorColumnCount(scene.monitors),
                 memoryBudget);
  if (!(limit < std::numeric_limits<double>::infinity())) return;  // no free body: nothing to resolve
  checkStepMargin(scene.time, scene.caseFile, limit, "DEM contact limit", detail.str(), log);
}

namespace detail {
namespace mp = boost::mp11;
static_assert(mp::mp_size<kernels::ContactDetectors>::value == 3 &&
                  mp::mp_size<kernels::NormalLaws>::value == 3 &&
                  mp::mp_size<kernels::FrictionLaws>::value == 2,
              "a DEM registry changed: list its new member in DEMSPH_INSTANTIATE_RUN_DEM (run_dem.cpp)");
}  // namespace detail

}  // namespace demsph::run

#define DEMSPH_RUN_DEM_ONE(D, L, F)                                                \
  template demsph::run::RunResult                                                  \
  demsph::run::runDem<demsph::kernels::D, demsph::kernels::L, demsph::kernels::F>( \
      const demsph::run::DemScene&, const demsph::run::RunOptions&);
#define DEMSPH_RUN_DEM_FRICTION(D, L)       \
  DEMSPH_RUN_DEM_ONE(D, L, SmoothedCoulomb) \
  DEMSPH_RUN_DEM_ONE(D, L, NoFriction)
#define DEMSPH_RUN_DEM_LAW(D)                  \
  DEMSPH_RUN_DEM_FRICTION(D, GeneralizedHertz) \
  DEMSPH_RUN_DEM_FRICTION(D, LinearVolume)     \
  DEMSPH_RUN_DEM_FRICTION(D, HertzLiggghts)
#define DEMSPH_INSTANTIATE_RUN_DEM()   \
  DEMSPH_RUN_DEM_LAW(HalfspaceOverlap) \
  DEMSPH_RUN_DEM_LAW(BoundingSphere)   \
  DEMSPH_RUN_DEM_LAW(SinglePlane)

DEMSPH_INSTANTIATE_RUN_DEM()
