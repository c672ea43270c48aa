// The fluid run (declared here, defined in run_model_impl.hpp as a run type of stepLoop, step_loop.hpp,
// instantiated for every registry combination in run_model_double.cpp and run_model_float.cpp) and what the
// coupled run shares with it: the check of the step at t = 0 (run_model.cpp), the Mach watch, the initial
// state in the solver's scalar type.
#pragma once

#include <algorithm>
#include <cstdint>
#include <ostream>
#include <sstream>
#include <string>

#include "run/run_case.hpp"
#include "run/scene.hpp"

namespace demsph::run {

template <class Kernel, class Eos, class Viscosity, class Real>
RunResult runModel(const FluidScene& scene, const RunOptions& options);

/// Refuse (CaseError at /time/dt or /time/safety_factor) a step above kStepMargin × the stability limit at t
/// = 0, or, with allow_unstable_dt, warn on `log`. The message gives the step, the limit, its three parts and
/// the margin.
/// First the step at t = 0 itself (checkRunLength: a positive normal number, at most kMaxSteps to the end,
/// the monitors' samples within `memoryBudget` [B], 0: the physical memory).
void checkTimeStep(const FluidScene& scene, const sph::TimeStepLimits& limits0, std::ostream& log,
                   std::size_t memoryBudget = 0);

/// max |v| / c above which the weakly compressible model is warned about [-].
inline constexpr double kMachWarning = 0.1;

/// The scene's initial state (double) in the solver's scalar type.
template <class Real>
sph::FluidState<Real> castState(const sph::FluidState<double>& in) {
  sph::FluidState<Real> out;
  out.x.reserve(in.size());
  for (const auto& x : in.x) out.x.push_back(x.cast<Real>());
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    out.v[i] = in.v[i].cast<Real>();
    out.rho[i] = Real(in.rho[i]);
  }
  out.mass = Real(in.mass);
  return out;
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
