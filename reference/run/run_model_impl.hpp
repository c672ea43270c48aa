// The definition of runModel (run_model.hpp): one run of FluidSolver<Kernel, Eos, Viscosity, Real>, the run
// type FluidRun driven by stepLoop (step_loop.hpp, which writes the step choice, output times, watchdog,
// progress and summary once for every run):
//
//   set-up      the solver (its rates at t = 0); the step checked against the stability limit at t = 0
//               (checkTimeStep: refused above kStepMargin = 1.1 ×); the monitors, with the walls' particles.
//   stable step the smallest of the acoustic, viscous and force limits of the current state.
//   watchdog    checkState: finite positions, velocities and densities within [0.7, 1.3] ρ0; the Mach watch.
//   output      series.csv rows, fluid_NNNNNN.vtp + fluid.pvd; summary.json with the limits of the last good
//               state.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <type_traits>

#include "kernels/registry.hpp"
#include "run/monitors.hpp"
#include "run/run_model.hpp"
#include "run/step_loop.hpp"
#include "sph/fluid_solver.hpp"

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

/// A fluid-only run: its state and its step, for stepLoop.
template <class Kernel, class Eos, class Viscosity, class Real>
class FluidRun {
 public:
  static constexpr RunOutput::Vtk kVtk = RunOutput::Vtk::Fluid;

  FluidRun(const FluidScene& scene, const RunOptions& options)
      : scene_(scene),
        solver_(scene.params, viscosityParams(std::type_identity<Viscosity>{}, scene.fluid), scene.domain,
                castState<Real>(scene.initial), scene.fluidCount),
        limits_(checkedLimits(solver_, scene, options)),
        monitors_(scene.monitors, scene.domain, solver_.soundSpeed()),
        mach_(solver_.soundSpeed(), *options.log) {
    monitors_.setWalls(scene.fluidCount, scene.walls);
  }

  MonitorSet& monitors() { return monitors_; }
  double stableStep() {
    limits_ = solver_.limits();
    return limits_.min();
  }
  void step(double dt) { solver_.step(dt); }
  std::optional<std::string> check(double /*dt*/) const {
    return checkState(solver_.state(), scene_.fluid.density);
  }
  void watch(double t, std::uint64_t step) { mach_.check(maxSpeed(solver_.state()), t, step); }
  void sample(double t) {
    monitors_.sample(t, solver_.state(), std::span<const sph::Vec3T<Real>>(solver_.boundaryAccelerations()));
  }
  void write(RunOutput& out, double t) const { out.write(t, solver_.state(), monitors_.last()); }
  void summarize(io::RunSummary& s, bool unstable) {
    s.kernel = kernels::nameOf<Kernel>();
    s.eos = kernels::nameOf<Eos>();
    s.viscosity = kernels::nameOf<Viscosity>();
    s.scalar = kernels::nameOf<Real>();
    s.fluidParticles = scene_.fluidCount;  // the walls' particles not counted
    s.bodies = 0;
    if (!unstable) limits_ = solver_.limits();  // else: the limits of the last good state
    s.dtAcoustic = limits_.acoustic;
    s.dtViscous = limits_.viscous;
    s.dtForce = limits_.force;
    s.maxMach = mach_.max();
  }

 private:
  using Solver = sph::FluidSolver<Kernel, Eos, Viscosity, Real>;
  static sph::TimeStepLimits checkedLimits(const Solver& solver, const FluidScene& scene,
                                           const RunOptions& options) {
    const sph::TimeStepLimits limits = solver.limits();
    checkTimeStep(scene, limits, *options.log, options.memoryBudget);
    return limits;
  }

  const FluidScene& scene_;
  Solver solver_;
  sph::TimeStepLimits limits_;  ///< of the state before the last step (after summarize: of the last good one)
  MonitorSet monitors_;
  MachWatch mach_;
};

template <class Kernel, class Eos, class Viscosity, class Real>
RunResult runModel(const FluidScene& scene, const RunOptions& options) {
  return stepLoop<FluidRun<Kernel, Eos, Viscosity, Real>>(scene, scene, options);
}

}  // namespace demsph::run
