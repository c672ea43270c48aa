// makeDemSide: the DEM of a coupled run for every combination of the three DEM registries.
#include "run/run_coupled_dem.hpp"

#include <variant>

namespace demsph::run {

std::unique_ptr<coupling::DemSide> makeDemSide(const DemScene& scene) {
  return std::visit(
      [&](auto detector, auto law, auto friction) -> std::unique_ptr<coupling::DemSide> {
        return std::make_unique<
            coupling::DemSideOf<typename decltype(detector)::type, typename decltype(law)::type,
                                typename decltype(friction)::type>>(scene.bodies, scene.params);
      },
      scene.model.detector, scene.model.normalLaw, scene.model.friction);
}

}  // namespace demsph::run
