// The step loop of one instantiation (declared here, defined in run_model_impl.hpp, instantiated for every
// registry combination in run_model_double.cpp and run_model_float.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <ostream>
#include <sstream>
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
/// First the step at t = 0 itself (checkRunLength: a positive normal number, at most kMaxSteps to the end,
/// the monitors' samples within `memoryBudget` [B], 0: the physical memory).
void checkTimeStep(const FluidScene& scene, const sph::TimeStepLimits& limits0, std::ostream& log,
                   std::size_t memoryBudget = 0);

/// The series.csv columns of `monitors` (time excluded) [-].
std::size_t monitorColumnCount(const std::vector<cases::MonitorDef>& monitors);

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

/// Output k of a run at k · interval [s]; the last one at `end` (an interval that does not divide `end` gives
/// a shorter last one; a time within 1e-9 end of `end` is `end`).
inline double outputTime(std::size_t k, double interval, double end) {
  const double tk = double(k) * interval;
  return tk >= end * (1.0 - 1e-9) ? end : tk;
}

/// The largest Mach number max|v|/c of a fluid run, and its one warning on `log` the first time it exceeds
/// kMachWarning.
class MachWatch {
 public:
  MachWatch(double soundSpeed, std::ostream& log) : c_(soundSpeed), log_(log) {}
  void check(double maxSpeed, double t, std::uint64_t step) {
    const double mach = maxSpeed / c_;
    max_ = std::max(max_, mach);
    if (!(mach > kMachWarning) || warned_) return;
    warned_ = true;
    std::ostringstream w;
    w.precision(4);
    w << "demsph: warning: Mach number max|v|/c = " << mach << " > " << kMachWarning << " at t = " << t
      << " s (step " << step << "): the weakly compressible model assumes Ma < " << kMachWarning
      << " (its density error grows as Ma^2); raise B or the sound speed\n";
    log_ << w.str() << std::flush;
  }
  double max() const { return max_; }

 private:
  double c_;
  std::ostream& log_;
  double max_ = 0.0;
  bool warned_ = false;
};

}  // namespace demsph::run
