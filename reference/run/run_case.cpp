#include "run/run_case.hpp"

#include <variant>

#include "run/run_coupled.hpp"
#include "run/run_dem.hpp"
#include "run/run_model.hpp"
#include "run/scene_limits.hpp"

namespace demsph::run {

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
