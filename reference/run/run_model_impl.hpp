// The definition of runModel (run_model.hpp): one run of FluidSolver<Kernel, Eos, Viscosity, Real>.
//
//   t = 0: check the time step against the stability limit (refuse above kStepMargin = 1.1 ×); sample the monitors;
//          write output 0.
//   every step: dt = time.dt, or safety_factor × min(acoustic, viscous, force limit) of the current state,
//          shortened (or lengthened by at most 1e-6) to land exactly on the next output time; step; the
//          watchdog; the Mach check; sample the monitors; at an output time write series.csv row, .vtp, .pvd.
//   end:   summary.json (also when the watchdog stops the run: status "unstable", the outputs written so far
//          are the last good ones and are kept).
#pragma once

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "kernels/registry.hpp"
#include "run/monitors.hpp"
#include "run/progress.hpp"
#include "run/run_model.hpp"
#include "run/run_output.hpp"
#include "run/watchdog.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/parallel.hpp"

namespace demsph::run {

/// The viscosity parameters of the case for one viscosity variant (an overload per registry member).
inline kernels::MorrisViscosity::Params viscosityParams(std::type_identity<kernels::MorrisViscosity>,
                                                        const cases::FluidDef& f) {
  return kernels::MorrisViscosity::Params{f.viscosity.value()};
}
inline kernels::ArtificialViscosityLiggghts::Params viscosityParams(
    std::type_identity<kernels::ArtificialViscosityLiggghts>, const cases::FluidDef& f) {
  const cases::ArtificialViscosityDef& av = f.artificialViscosity.value();
  return kernels::ArtificialViscosityLiggghts::Params{av.alpha, av.beta, av.etaArt ? *av.etaArt : -1.0};
}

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

template <class Kernel, class Eos, class Viscosity, class Real>
RunResult runModel(const FluidScene& scene, const RunOptions& options) {
  using Solver = sph::FluidSolver<Kernel, Eos, Viscosity, Real>;
  std::ostream& log = *options.log;
  Progress progress(log, options.quiet, options.progressAfter, scene.time.end);

  Solver solver(scene.params, viscosityParams(std::type_identity<Viscosity>{}, scene.fluid), scene.domain,
                castState<Real>(scene.initial), scene.fluidCount);
  const auto& state = solver.state();
  const double c = solver.soundSpeed();
  const double rho0 = scene.fluid.density;
  sph::TimeStepLimits limits = solver.limits();
  checkTimeStep(scene, limits, log, options.memoryBudget);

  MonitorSet monitors(scene.monitors, scene.domain, c);
  monitors.setWalls(scene.fluidCount, scene.walls);
  const auto wallAccel = [&] { return std::span<const sph::Vec3T<Real>>(solver.boundaryAccelerations()); };
  RunOutput output(options.outDir, monitors.columns(), scene.output.vtk);

  RunResult result;
  io::RunSummary& summary = result.summary;
  summary.caseName = scene.caseName;
  summary.kernel = kernels::nameOf<Kernel>();
  summary.eos = kernels::nameOf<Eos>();
  summary.viscosity = kernels::nameOf<Viscosity>();
  summary.scalar = kernels::nameOf<Real>();
  summary.threads = std::uint32_t(sph::maxThreads());
  summary.fluidParticles = scene.fluidCount;  // the walls' particles not counted
  summary.bodies = 0;

  const double end = scene.time.end;
  const double interval = scene.output.interval;
  auto outputTime = [&](std::size_t k) { return run::outputTime(k, interval, end); };

  double t = 0.0;
  std::uint64_t steps = 0;
  MachWatch mach(c, log);
  auto checkMach = [&] { mach.check(maxSpeed(state), t, steps); };
  checkMach();
  monitors.sample(0.0, state, wallAccel());
  refuseNonFiniteStart(monitors, scene.caseFile);
  output.write(0.0, state, monitors.last());

  std::size_t nextOutput = 1;
  double tOut = outputTime(nextOutput);
  double dtChosen = scene.time.dt ? *scene.time.dt : scene.time.safetyFactor * limits.min();
  progress.begin(t);
  while (t < end) {
    limits = solver.limits();
    const double next = scene.time.dt ? *scene.time.dt : scene.time.safetyFactor * limits.min();
    if (!(next >= std::numeric_limits<double>::min()) || !std::isfinite(next)) {  // summary.json keeps the last good one
      summary.diagnostic = "step " + std::to_string(steps + 1) + " (t = " + formatSeconds(t) +
                           " s): the automatic time step is " + formatSeconds(next) + " s";
      break;
    }
    dtChosen = next;
    double dt = dtChosen;
    const bool lands = tOut - t <= dtChosen * (1.0 + 1e-6);
    if (lands) dt = tOut - t;
    solver.step(dt);
    const double tNew = lands ? tOut : t + dt;
    if (const auto bad = checkState(state, rho0)) {
      summary.diagnostic = stepDiagnostic(steps + 1, tNew, dt, *bad);
      break;
    }
    const double tBefore = t;
    t = tNew;
    ++steps;
    checkMach();
    monitors.sample(t, state, wallAccel());
    if (const auto bad = nonFiniteSample(monitors)) {
      summary.diagnostic = stepDiagnostic(steps, t, dt, *bad);
      --steps;
      t = tBefore;
      break;
    }
    if (lands) {
      output.write(t, state, monitors.last());
      tOut = outputTime(++nextOutput);
    }
    progress.update(steps, t);
  }

  result.unstable = !summary.diagnostic.empty();
  if (!result.unstable) limits = solver.limits();  // else: the limits of the last good state
  summary.steps = steps;
  summary.simTime = t;
  summary.dt = dtChosen;
  summary.dtAcoustic = limits.acoustic;
  summary.dtViscous = limits.viscous;
  summary.dtForce = limits.force;
  summary.maxMach = mach.max();
  summary.status = result.unstable ? "unstable" : "ok";
  summary.monitors = monitors.results();
  for (const std::string& m : monitors.emptyBinMessages()) log << "demsph: warning: " << m << '\n';
  summary.wallSeconds = progress.elapsed();
  output.writeSummary(summary);
  result.outputs = output.count();
  if (!result.unstable) progress.finish(steps, t, output.dir().string());
  return result;
}

}  // namespace demsph::run
