// The definition of runCoupled (run_coupled.hpp): FluidSolver<Kernel, Eos, MorrisViscosity, Real> and the
// DEM (coupling::DemSide) coupled by coupling::FluidBodyCoupling<Kernel, Wall, Real> (or, for the dummy
// particles, coupling::DummyParticleCoupling), the run type CoupledRun driven by stepLoop (step_loop.hpp,
// which writes the step choice, output times, watchdog, progress and summary once for every run).
//
//   one step    DEM kickDrift (bodies at t + dt) → SPH step, whose rate evaluation at t + dt adds the wall
//               accelerations (the coupling's apply) → DEM computeForces (contacts, gravity) + the fluid's
//               reactions → DEM kick. Every force of the step is evaluated at the same time, t + dt.
//   stable step the smallest of the fluid's three limits (its force limit sees the wall accelerations) and,
//               while two bodies can touch (a free body's bounding sphere overlaps another's: the DEM's broad
//               phase has a candidate pair), the DEM contact limit t_c/50 at the impact speed. A grain far
//               from everything does not force the DEM's much shorter step on the fluid; the bounding spheres
//               meet long before the bodies do (a body moves |v| dt, nanometres, per step).
//   set-up      the same evaluation at t = 0; the step refused above kStepMargin = 1.1 × the fluid's limit
//               (checkTimeStep) and, with a candidate pair, the DEM's (checkDemTimeStep); warnings for light
//               bodies and for an unfilled kernel next to the bodies.
//   watchdog    the fluid's (checkState) and the bodies' (checkBodies); the Mach and deep-overlap watches.
//   output      as runModel and runDem: fluid and bodies VTK collections with the same times.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "coupling/dummy_particle_coupling.hpp"
#include "coupling/fluid_body_coupling.hpp"
#include "kernels/registry.hpp"
#include "run/monitors.hpp"
#include "run/run_coupled.hpp"
#include "run/run_coupled_dem.hpp"
#include "run/run_dem.hpp"
#include "run/run_model.hpp"
#include "run/step_loop.hpp"
#include "sph/fluid_solver.hpp"

namespace demsph::run {

/// A coupled run: the fluid, the DEM and their coupling, for stepLoop.
template <class Kernel, class Eos, class Wall, class Real>
class CoupledRun {
  using Fluid = sph::FluidSolver<Kernel, Eos, kernels::MorrisViscosity, Real>;
  // The dummy particles have their own loop; the contact-law couplings share FluidBodyCoupling.
  static constexpr bool kDummy = std::is_same_v<Wall, kernels::DummyParticleWall>;
  using Coupling = std::conditional_t<kDummy, coupling::DummyParticleCoupling<Kernel, Eos, Real>,
                                      coupling::FluidBodyCoupling<Kernel, Wall, Real>>;

 public:
  static constexpr RunOutput::Vtk kVtk = RunOutput::Vtk::Both;

  // The members are built in declaration order: the DEM, the fluid, the coupling, the forces at t = 0 and
  // the checks of the step (setUp, which may throw CaseError), then the monitors.
  CoupledRun(const CoupledScene& scene, const RunOptions& options)
      : scene_(scene),
        dem_(makeDemSide(scene.dem)),
        fluid_(scene.fluid.params, kernels::MorrisViscosity::Params{scene.fluid.fluid.viscosity.value()},
               scene.fluid.domain, castState<Real>(scene.fluid.initial)),
        coupling_(makeCoupling(scene, *dem_)),
        gradientLoad_(gradientLoads(scene)),
        anyGradientLoad_(!scene.meanPressureGradient.isZero(0.0)),
        demLimit_(setUp(*options.log)),
        monitors_(scene.fluid.monitors, scene.fluid.domain, fluid_.soundSpeed(), scene.dem.groups,
                  scene.fluid.fluid.viscosity.value_or(0.0)),
        mach_(fluid_.soundSpeed(), *options.log),
        overlap_(*options.log) {}

  CoupledMonitorSet& monitors() { return monitors_; }
  double stableStep() {
    limits_ = fluid_.limits();
    const double demStep = dem_->candidateCount() > 0 ? demLimit_ : std::numeric_limits<double>::infinity();
    return std::min(limits_.min(), demStep);
  }
  void step(double dt) {
    dem_->kickDrift(dt);
    fluid_.step(dt, external());
    dem_->computeForces();
    bodyLoads();
    dem_->kick(dt);
  }
  std::optional<std::string> check(double dt) const {
    std::optional<std::string> bad = checkState(fluid_.state(), scene_.fluid.fluid.density);
    if (!bad) bad = checkBodies(dem_->bodies(), scene_.dem.impactSpeed, dt);
    return bad;
  }
  void watch(double t, std::uint64_t step) {
    mach_.check(maxSpeed(fluid_.state()), t, step);
    overlap_.check(dem_->contacts(), dem_->bodies(), t,
                   step);  // at t = 0: bodies may start deep in one another
    contactsMax_ = std::max<std::uint64_t>(contactsMax_, dem_->contactCount());
    insideMax_ = std::max<std::uint64_t>(insideMax_, coupling_.insideCount());
    couplingMax_ = std::max<std::uint64_t>(couplingMax_, coupling_.contactCount());
  }
  void sample(double t) {
    // power_balance: its terms in passes of their own, only when a case asks for it (power_balance.hpp).
    PowerTerms power;
    if (monitors_.hasPowerBalance())
      power = powerTerms<Kernel>(fluid_.state(), scene_.fluid.domain, fluid_.h(),
                                 scene_.fluid.fluid.viscosity.value(), coupling_, *dem_);
    monitors_.sample(t, fluid_.state(), dem_->bodies(), dem_->contacts(), dem_->loadForces(), power);
  }
  void write(RunOutput& out, double t) const {
    out.writeBoth(
        t, fluid_.state(), [&] { return surfaceMesh(*dem_); }, monitors_.last());
    monitors_.writeHistograms(out.dir(), t);
  }
  void summarize(io::RunSummary& s, bool unstable) {
    s.kernel = kernels::nameOf<Kernel>();
    s.eos = kernels::nameOf<Eos>();
    s.viscosity = kernels::nameOf<kernels::MorrisViscosity>();
    s.scalar = kernels::nameOf<Real>();
    s.detector = dem_->detectorName();
    s.normalLaw = dem_->lawName();
    s.friction = dem_->frictionName();
    s.wallCoupling = kernels::nameOf<Wall>();
    s.couplingTorque = kernels::couplingTorqueName(scene_.couplingTorque);
    s.fluidParticles = fluid_.state().size();
    s.bodies = scene_.dem.bodies.size();
    s.dtContact = demLimit_;
    s.impactSpeed = scene_.dem.impactSpeed;
    s.removedFluidParticles = scene_.removedParticles;
    if constexpr (kDummy) {
      s.dummyParticles = coupling_.dummyCount();
      s.packingIterations = scene_.packing.iterations;
      s.packingMoved = scene_.packing.moved;
      s.packingLastShift = scene_.packing.lastShift;
    }
    if (!unstable) limits_ = fluid_.limits();  // else: the limits of the last good state
    s.dtAcoustic = limits_.acoustic;
    s.dtViscous = limits_.viscous;
    s.dtForce = limits_.force;
    s.maxMach = mach_.max();
    s.contactsMax = contactsMax_;
    s.insideSolidsEnd = coupling_.insideCount();
    s.insideSolidsMax = insideMax_;
    s.couplingContactsMax = couplingMax_;
  }

 private:
  static Coupling makeCoupling(const CoupledScene& scene, coupling::DemSide& dem) {
    const FluidScene& fs = scene.fluid;
    const kernels::WallFluid wallFluid{
        fs.params.spacing,          fs.params.h(),   fs.params.eos.B, fs.params.eos.chi,
        fs.fluid.viscosity.value(), fs.params.mass()};
    if constexpr (kDummy)
      return Coupling(wallFluid, fs.domain, scene.dem.groupOf(), scene.couplingTorque, fs.params.eos,
                      fs.params.gravity, dem);
    else
      return Coupling(wallFluid, fs.domain, scene.dem.groupOf(), scene.couplingTorque);
  }
  /// The mean pressure gradient's force on each free body, −G V (domain.mean_pressure_gradient; zero
  /// without).
  static std::vector<Eigen::Vector3d> gradientLoads(const CoupledScene& scene) {
    const DemScene& ds = scene.dem;
    std::vector<Eigen::Vector3d> load(ds.bodies.size(), Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < ds.bodies.size(); ++i)
      if (ds.bodies[i].body.motion == dem::Motion::Free)
        load[i] = -scene.meanPressureGradient * ds.bodies[i].local.volume();
    return load;
  }
  /// The wall accelerations the coupling adds to the fluid's rates.
  auto external() {
    return [this](sph::FluidState<Real>& st, const std::vector<sph::Vec3T<Real>>& vel) {
      coupling_.apply(*dem_, st, vel);
    };
  }
  /// The fluid's reactions and the mean pressure gradient's force on the bodies.
  void bodyLoads() {
    coupling_.addReactions(*dem_);
    if (anyGradientLoad_)
      for (std::size_t i = 0; i < gradientLoad_.size(); ++i)
        dem_->addLoad(i, gradientLoad_[i], Eigen::Vector3d::Zero());
  }
  /// The forces at t = 0, the checks of the step and the warnings of the set-up; the DEM contact limit [s]
  /// (+inf without a free body or without an impact speed).
  double setUp(std::ostream& log) {
    const FluidScene& fs = scene_.fluid;
    const DemScene& ds = scene_.dem;
    fluid_.computeRates(external());
    dem_->computeForces();
    bodyLoads();
    const bool anyFree = std::any_of(ds.bodies.begin(), ds.bodies.end(), [](const dem::DemBody& b) {
      return b.body.motion == dem::Motion::Free;
    });
    const double demLimit = anyFree && ds.impactSpeed > 0.0 ? dem_->contactTimeStep(ds.impactSpeed)
                                                            : std::numeric_limits<double>::infinity();
    limits_ = fluid_.limits();
    checkTimeStep(fs, limits_, log);
    if (dem_->candidateCount() > 0) checkDemTimeStep(ds, demLimit, dem_->lawName(), log);
    warnLightBodies(ds, fs.fluid.density, log);
    if (scene_.packing.open > 0 || scene_.packing.minFill < coupling::kFilledFraction)
      log << "demsph: warning: fluid particles next to the bodies have a kernel that the fluid and the dummy "
          << "particles do not fill (" << scene_.packing.open << " below " << coupling::kOpenFraction
          << " of sum V W, the least " << scene_.packing.minFill
          << "): a free surface, an open boundary, or a "
          << "wall thinner than the kernel support " << fluid_.cutoff()
          << " m next to the fluid; the dummy-particle coupling needs walls at least that thick\n";
    return demLimit;
  }

  const CoupledScene& scene_;
  std::unique_ptr<coupling::DemSide> dem_;
  Fluid fluid_;
  Coupling coupling_;
  std::vector<Eigen::Vector3d> gradientLoad_;  ///< −G V per free body [N]
  bool anyGradientLoad_;
  sph::TimeStepLimits limits_;  ///< of the state before the last step (after summarize: of the last good one)
  double demLimit_;             ///< the DEM contact limit t_c/50 at the impact speed [s]
  CoupledMonitorSet monitors_;
  MachWatch mach_;
  DeepOverlapWatch overlap_;
  std::uint64_t contactsMax_ = 0, insideMax_ = 0, couplingMax_ = 0;
};

template <class Kernel, class Eos, class Wall, class Real>
RunResult runCoupled(const CoupledScene& scene, const RunOptions& options) {
  return stepLoop<CoupledRun<Kernel, Eos, Wall, Real>>(scene, scene.fluid, options);
}

}  // namespace demsph::run
