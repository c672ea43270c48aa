// The step loop of every run, written once: stepLoop<Run> drives a run type (FluidRun in run_model_impl.hpp,
// DemRun in run_dem_impl.hpp, CoupledRun in run_coupled_impl.hpp) that supplies only its state and its step.
//
//   set-up   Progress starts (wall_seconds counts the set-up); the run type is built: its solver, the
//            forces at t = 0, its checks of the step at t = 0 (checkStepMargin, checkRunLength; they throw
//            CaseError before the output folder is touched), its monitors; then the output folder.
//   t = 0    the run's watches (Mach, deep overlap, maxima), the first sample (refused if not finite:
//            refuseNonFiniteStart), output 0.
//   a step   dt = time.dt, or time.safety_factor × the run's stable step now (stableStep(), asked every step
//            so that an unstable run's summary has the limits of its last good state), refused if that is not
//            a positive normal number; shortened (or lengthened by at most 1e-6) to land exactly on the next
//            output time (outputTime); the run's step; its watchdog (check(dt): the state at the step's end);
//            the watches; the sample, dropped if not finite; at an output time a series.csv row and the VTK.
//   end      summary.json, also when the watchdog stops the run (status "unstable", summary.diagnostic
//            "step N (t = T s, dt = D s): what"); the outputs written so far are the last good ones and are
//            kept; the closing progress line of a run that finished.
//
// A run type `Run` (constructed as Run(scene, options)) provides:
//   static constexpr RunOutput::Vtk kVtk;          what its VTK files show
//   monitors()                                     its MonitorSet, DemMonitorSet or CoupledMonitorSet
//   double stableStep()                            the automatic step's limit for the state now [s]
//   void step(double dt)                           advance the state by dt [s]
//   std::optional<std::string> check(double dt)    the watchdog after a step of dt [s]: what is wrong, if any
//   void watch(double t, std::uint64_t step)       the warnings and maxima after an accepted step (and t = 0)
//   void sample(double t)                          sample the monitors at t [s]
//   void write(RunOutput& out, double t)           one output time
//   void summarize(io::RunSummary& s, bool unstable)  its own summary fields (model names, limits, maxima)
//
// Dependencies in reference/run point one way (a → b: a includes b):
//
//   run_case.cpp ──▶ run_model.hpp, run_dem.hpp, run_coupled.hpp (declarations) ──▶ run_case.hpp, scene.hpp
//   run_model_impl.hpp   ──▶ run_model.hpp, step_loop.hpp
//   run_dem_impl.hpp     ──▶ run_dem.hpp, step_loop.hpp
//   run_coupled_impl.hpp ──▶ run_coupled.hpp, run_coupled_dem.hpp, run_model.hpp, run_dem.hpp, step_loop.hpp
//   step_loop.hpp        ──▶ progress.hpp, run_output.hpp, watchdog.hpp ──▶ monitors.hpp, scene.hpp
//
// No loop's implementation header includes another's; each declaration header has its .cpp of the same name
// (run_model.cpp, run_dem.cpp, run_coupled_dem.cpp, step_loop.cpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "run/progress.hpp"
#include "run/run_case.hpp"
#include "run/run_output.hpp"
#include "run/watchdog.hpp"
#include "sph/parallel.hpp"

namespace demsph::run {

/// A step above this multiple of the stability limit at t = 0 is refused [-]. Below the lowest measured
/// threshold of instability (1.17 × the viscous limit, Wendland C2; docs/sph-validation.md), so no refused
/// step is stable and no accepted one blows up at the viscous limit.
inline constexpr double kStepMargin = 1.1;

/// Refuse (CaseError at /time/dt or /time/safety_factor) or, with allow_unstable_dt, warn on `log` about a
/// step above kStepMargin × `limit` [s] at t = 0; the message names the limit and its `limitDetail`. The
/// fluid's (checkTimeStep) and the DEM's (checkDemTimeStep) check of the step at t = 0.
void checkStepMargin(const cases::TimeDef& time, const std::string& caseFile, double limit,
                     std::string_view limitName, const std::string& limitDetail, std::ostream& log);

/// The series.csv columns of `monitors` (time excluded) [-].
std::size_t monitorColumnCount(const std::vector<cases::MonitorDef>& monitors);

/// Output k of a run at k · interval [s]; the last one at `end` (an interval that does not divide `end` gives
/// a shorter last one; a time within 1e-9 end of `end` is `end`).
inline double outputTime(std::size_t k, double interval, double end) {
  const double tk = double(k) * interval;
  return tk >= end * (1.0 - 1e-9) ? end : tk;
}

/// One run of `Run` on `scene` (see the top of this file). `head` holds the case's name, file, time and
/// output sections (a FluidScene or a DemScene; a coupled run's fluid scene).
template <class Run, class Scene, class Head>
RunResult stepLoop(const Scene& scene, const Head& head, const RunOptions& options) {
  std::ostream& log = *options.log;
  Progress progress(log, options.quiet, options.progressAfter, head.time.end);
  Run run(scene, options);
  auto& monitors = run.monitors();
  RunOutput output(options.outDir, monitors.columns(), head.output.vtk, Run::kVtk);

  RunResult result;
  io::RunSummary& summary = result.summary;
  summary.caseName = head.caseName;
  summary.threads = std::uint32_t(sph::maxThreads());

  const cases::TimeDef& time = head.time;
  const double end = time.end;
  const double interval = head.output.interval;

  double t = 0.0;
  std::uint64_t steps = 0;
  run.watch(t, steps);
  run.sample(0.0);
  refuseNonFiniteStart(monitors, head.caseFile);
  run.write(output, 0.0);

  std::size_t nextOutput = 1;
  double tOut = outputTime(nextOutput, interval, end);
  double dtChosen = 0.0;  // the last step chosen (before landing on an output time), for summary.json
  progress.begin(t);
  while (t < end) {
    const double limit = run.stableStep();
    const double next = time.dt ? *time.dt : time.safetyFactor * limit;
    if (!(next >= std::numeric_limits<double>::min()) ||
        !std::isfinite(next)) {  // summary.json keeps the last good one
      summary.diagnostic = "step " + std::to_string(steps + 1) + " (t = " + formatSeconds(t) +
                           " s): the automatic time step is " + formatSeconds(next) + " s";
      break;
    }
    dtChosen = next;
    double dt = dtChosen;
    const bool lands = tOut - t <= dtChosen * (1.0 + 1e-6);
    if (lands) dt = tOut - t;
    run.step(dt);
    const double tNew = lands ? tOut : t + dt;
    if (const std::optional<std::string> bad = run.check(dt)) {
      summary.diagnostic = stepDiagnostic(steps + 1, tNew, dt, *bad);
      break;
    }
    const double tBefore = t;
    t = tNew;
    ++steps;
    run.watch(t, steps);
    run.sample(t);
    if (const std::optional<std::string> bad = nonFiniteSample(monitors)) {
      summary.diagnostic = stepDiagnostic(steps, t, dt, *bad);
      --steps;
      t = tBefore;
      break;
    }
    if (lands) {
      run.write(output, t);
      tOut = outputTime(++nextOutput, interval, end);
    }
    progress.update(steps, t);
  }

  result.unstable = !summary.diagnostic.empty();
  summary.steps = steps;
  summary.simTime = t;
  summary.dt = dtChosen;
  run.summarize(summary, result.unstable);
  summary.status = result.unstable ? "unstable" : "ok";
  summary.monitors = monitors.results();
  if constexpr (requires { monitors.emptyBinMessages(); })
    for (const std::string& m : monitors.emptyBinMessages()) log << "demsph: warning: " << m << '\n';
  summary.wallSeconds = progress.elapsed();
  output.writeSummary(summary);
  result.outputs = output.count();
  if (!result.unstable) progress.finish(steps, t, output.dir().string());
  return result;
}

}  // namespace demsph::run
