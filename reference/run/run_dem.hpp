// The DEM-only run (declared here, defined in run_dem_impl.hpp as a run type of stepLoop, step_loop.hpp,
// instantiated for every combination of the three DEM registries, detector × normal law × friction, in
// run_dem.cpp) and the check of a DEM step at t = 0 (run_dem.cpp), which the coupled run shares.
#pragma once

#include <ostream>
#include <string_view>

#include "run/run_case.hpp"
#include "run/scene.hpp"

namespace demsph::run {

template <class Detector, class Law, class Friction>
RunResult runDem(const DemScene& scene, const RunOptions& options);

/// Refuse (CaseError at /time/dt or /time/safety_factor) a DEM step above kStepMargin (1.1) × the contact
/// limit `limit` [s] (dem::DemSolver::contactTimeStep at the impact speed, t = 0), or, with
/// allow_unstable_dt, warn on `log`. `law` names the normal law in the message. An infinite limit (no free
/// body) accepts any step.
/// First the step itself (checkRunLength: a positive normal number, at most kMaxSteps to the end, the
/// monitors' samples within `memoryBudget` [B], 0: the physical memory), also when there is no limit.
void checkDemTimeStep(const DemScene& scene, double limit, std::string_view law, std::ostream& log,
                      std::size_t memoryBudget = 0);

/// The coupled run's check of the DEM's sub-step (time.dem_subcycling) at t = 0: its largest sub-step,
/// time.safety_factor × `limit` [s] (a fixed time.dt is the fluid's step, split into sub-steps no longer than
/// that), refused above kStepMargin × `limit` at /time/safety_factor, or with allow_unstable_dt a warning. No
/// run length: the run's steps are the fluid's. An infinite limit accepts any step.
void checkDemSubStep(const DemScene& scene, double limit, std::string_view law, std::ostream& log);

}  // namespace demsph::run
