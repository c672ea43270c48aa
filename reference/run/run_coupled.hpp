// The coupled DEM–SPH run (declared here, defined in run_coupled_impl.hpp as a run type of stepLoop,
// step_loop.hpp, instantiated for every smoothing kernel × EOS × wall coupling, per scalar type, in
// run_coupled_double.cpp and run_coupled_float.cpp; the viscosity is Morris's). The DEM side is type-erased
// (coupling::DemSide, made by makeDemSide, run_coupled_dem.hpp, from the case's three DEM axes), so the 18
// DEM combinations do not multiply the instantiations.
#pragma once

#include <ostream>

#include "run/run_case.hpp"
#include "run/scene.hpp"

namespace demsph::run {

template <class Kernel, class Eos, class Wall, class Real>
RunResult runCoupled(const CoupledScene& scene, const RunOptions& options);

/// A free body lighter than this × the fluid's density gets a warning at the start of a coupled run [-]. The
/// explicit coupling has an added-mass instability: a 2 µm cube started at 5 m/s in PEG300 (l = 1 µm, the
/// automatic step) decelerates smoothly at 1.5 × ρ_fluid and above, goes wrong at 1.24 × (stalls at 0.56 m/s)
/// and 1 × (reverses to −12.6 m/s), and blows up in one step at 0.1 × (verification/extremes/
/// fluid_extremes_test.cpp). A smaller step (time.safety_factor) helps near 1 ×, not at 0.1 ×.
inline constexpr double kLightBodyRatio = 1.5;

/// One warning on `log` per free body of density below kLightBodyRatio × `fluidDensity` [kg/m³].
inline void warnLightBodies(const DemScene& scene, double fluidDensity, std::ostream& log) {
  for (const dem::DemBody& b : scene.bodies) {
    if (b.body.motion != dem::Motion::Free || b.isSphere()) continue;
    const double ratio = b.body.mass / b.local.volume() / fluidDensity;
    if (ratio >= kLightBodyRatio) continue;
    log << "demsph: warning: body \"" << b.name << "\": its density is " << ratio << " × the fluid's, below "
        << kLightBodyRatio
        << " ×: the explicit coupling can be unstable for light bodies (added mass); check the result "
           "against "
           "a smaller time.safety_factor\n";
  }
}

}  // namespace demsph::run
