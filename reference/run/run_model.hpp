// The step loop of one instantiation (declared here, defined in run_model_impl.hpp, instantiated for every
// registry combination in run_model_double.cpp and run_model_float.cpp).
#pragma once

#include <string>
#include <string_view>

#include "run/run_case.hpp"
#include "run/scene.hpp"

namespace demsph::run {

template <class Kernel, class Eos, class Viscosity, class Real>
RunResult runModel(const FluidScene& scene, const RunOptions& options);

/// Refuse (CaseError at /time/dt or /time/safety_factor) a step above kStepMargin × the stability limit at t = 0,
/// or, with allow_unstable_dt, warn on `log`. The message gives the step, the limit, its three parts and
/// the margin.
void checkTimeStep(const FluidScene& scene, const sph::TimeStepLimits& limits0, std::ostream& log);

/// The shared check of both: refuse (CaseError at /time/dt or /time/safety_factor) or, with allow_unstable_dt,
/// warn on `log` about a step above kStepMargin × `limit` [s]; the message names the limit and its `limitDetail`.
void checkStepMargin(const cases::TimeDef& time, const std::string& caseFile, double limit,
                     std::string_view limitName, const std::string& limitDetail, std::ostream& log);

/// A step above this multiple of the stability limit at t = 0 is refused [-]. Below the lowest measured
/// threshold of instability (1.17 × the viscous limit, Wendland C2; docs/sph-validation.md), so no refused step
/// is stable and no accepted one blows up at the viscous limit.
inline constexpr double kStepMargin = 1.1;
/// max |v| / c above which the weakly compressible model is warned about [-].
inline constexpr double kMachWarning = 0.1;

}  // namespace demsph::run
