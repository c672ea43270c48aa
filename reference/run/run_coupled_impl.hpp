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
//   sub-cycled  with time.dem_subcycling: the stable step is the fluid's alone, and while a candidate pair
//               exists the DEM takes n = ceil(dt / (safety_factor × t_c/50)) equal sub-steps h = dt / n in
//               it, each a velocity Verlet step (kickDrift(h), computeForces + the held loads, kick(h)); the
//               held loads are the fluid's reactions of the previous fluid step's end (time t) and the mean
//               pressure gradient's force. The last sub-step runs the SPH step between its drift and its
//               force evaluation (the bodies at t + dt), so its closing kick has the new reactions at t + dt,
//               and n = 1 is the one step above, bit for bit. Order: the contacts are integrated at the DEM's
//               own step, as in a DEM run; the coupling force is held over a fluid step (zero-order hold: the
//               standard CFD-DEM coupling interval), which gives a body the impulse dt F(t) + (h/2)(F(t + dt)
//               − F(t)) instead of the trapezoid (dt/2)(F(t) + F(t + dt)): an error of (dt − h)/2 × ΔF per
//               step, O(dt_fluid) in the coupling force, and a velocity that lags by (dt − h)/2 × (F(T) −
//               F(0))/m over a run, since the per-step errors telescope (they do not accumulate while the
//               force is steady).
//   set-up      the same evaluation at t = 0; the step refused above kStepMargin = 1.1 × the fluid's limit
//               (checkTimeStep) and, with a candidate pair, the DEM's (checkDemTimeStep); sub-cycled, the
//               DEM's sub-step safety_factor × t_c/50 against its limit (checkDemSubStep, with or without a
//               pair), and no run length in DEM steps (the run's steps are the fluid's); warnings for light
//               bodies and for an unfilled kernel next to the bodies.
//   watchdog    the fluid's (checkState) and the bodies' (checkBodies, with the DEM's last step: h when
//               sub-cycled, so its travel and half-step velocity are the sub-step's); the Mach and
//               deep-overlap watches.
//   output      as runModel and runDem: fluid and bodies VTK collections with the same times.
#pragma once

#include <algorithm>
#include <cmath>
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
        subcycling_(scene.fluid.time.demSubcycling),
        demLimit_(setUp(*options.log)),
        demSubStep_(scene.fluid.time.safetyFactor * demLimit_),
        monitors_(scene.fluid.monitors, scene.fluid.domain, fluid_.soundSpeed(), scene.dem.groups,
                  scene.fluid.fluid.viscosity.value_or(0.0)),
        mach_(fluid_.soundSpeed(), *options.log),
        overlap_(*options.log) {}

  CoupledMonitorSet& monitors() { return monitors_; }
  double stableStep() {
    limits_ = fluid_.limits();
    if (subcycling_) return limits_.min();  // the DEM sub-cycles inside the fluid's step
    const double demStep = dem_->candidateCount() > 0 ? demLimit_ : std::numeric_limits<double>::infinity();
    return std::min(limits_.min(), demStep);
  }
  void step(double dt) {
    const std::uint64_t n = substepsFor(dt);
    const double h = n == 1 ? dt : dt / double(n);
    for (std::uint64_t k = 1; k <= n; ++k) {
      dem_->kickDrift(h);
      if (k == n) fluid_.step(dt, external());  // the bodies at t + dt; the new reactions
      dem_->computeForces();
      bodyLoads();  // the fluid's reactions at t (held), at t + dt in the last sub-step
      dem_->kick(h);
    }
    demStep_ = h;
    substepsLast_ = n;
    substepsMax_ = std::max(substepsMax_, n);
    substepsTotal_ += n;
  }
  std::optional<std::string> check(double /*dt*/) const {
    std::optional<std::string> bad = checkState(fluid_.state(), scene_.fluid.fluid.density);
    if (!bad) bad = checkBodies(dem_->bodies(), scene_.dem.impactSpeed, demStep_);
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
    s.demSubcycling = subcycling_;
    s.demSubstepsMax = substepsMax_;
    s.demSubstepsLast = substepsLast_;
    s.demSubstepsTotal = substepsTotal_;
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
  /// The DEM's sub-steps in a fluid step of dt [s]: 1 unless sub-cycled with a candidate pair (then
  /// ceil(dt / demSubStep_), at least 1).
  std::uint64_t substepsFor(double dt) const {
    if (!subcycling_ || dem_->candidateCount() == 0 ||
        !(demSubStep_ < std::numeric_limits<double>::infinity()))
      return 1;
    const double n = std::ceil(dt / demSubStep_);
    return n > 1.0 ? std::uint64_t(n) : 1;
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
    if (subcycling_)
      checkDemSubStep(ds, demLimit, dem_->lawName(), log);
    else if (dem_->candidateCount() > 0)
      checkDemTimeStep(ds, demLimit, dem_->lawName(), log);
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
  bool subcycling_;             ///< time.dem_subcycling: the DEM sub-cycles inside the fluid's step
  double demLimit_;             ///< the DEM contact limit t_c/50 at the impact speed [s]
  double demSubStep_;           ///< sub-cycled: the largest DEM sub-step, safety_factor × demLimit_ [s]
  double demStep_ = 0.0;        ///< the DEM's last (sub-)step [s]
  std::uint64_t substepsLast_ = 0, substepsMax_ = 0, substepsTotal_ = 0;  ///< DEM sub-steps per fluid step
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
