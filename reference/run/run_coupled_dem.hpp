// makeDemSide: the DEM of a coupled run, made by one std::visit over the case's three DEM axes (defined in
// run_coupled_dem.cpp, which instantiates coupling::DemSideOf for every DEM combination), so that the 18 DEM
// combinations do not multiply runCoupled's instantiations.
#pragma once

#include <memory>

#include "coupling/dem_side.hpp"
#include "run/scene.hpp"

namespace demsph::run {

/// The DEM of a scene, as DemSolver<Detector, Law, Friction> for the scene's model.
std::unique_ptr<coupling::DemSide> makeDemSide(const DemScene& scene);

}  // namespace demsph::run
