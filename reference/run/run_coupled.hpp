// The step loop of a coupled DEM–SPH run (declared here, defined in run_coupled_impl.hpp, instantiated for
// every smoothing kernel × EOS × wall coupling, per scalar type, in run_coupled_double.cpp and
// run_coupled_float.cpp; the viscosity is Morris's). The DEM side is type-erased (coupling::DemSide, made by
// makeDemSide from the case's three DEM axes), so the 12 DEM combinations do not multiply the instantiations.
#pragma once

#include <memory>

#include "coupling/dem_side.hpp"
#include "run/run_case.hpp"
#include "run/scene.hpp"

namespace demsph::run {

template <class Kernel, class Eos, class Wall, class Real>
RunResult runCoupled(const CoupledScene& scene, const RunOptions& options);

/// The DEM of a scene, as DemSolver<Detector, Law, Friction> for the scene's model.
std::unique_ptr<coupling::DemSide> makeDemSide(const DemScene& scene);

}  // namespace demsph::run
