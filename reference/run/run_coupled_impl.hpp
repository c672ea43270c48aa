// The definition of runCoupled (run_coupled.hpp): FluidSolver<Kernel, Eos, MorrisViscosity, Real> and the
// DEM (coupling::DemSide) coupled by coupling::FluidBodyCoupling<Kernel, Wall, Real>.
//
//   one step   DEM kickDrift (bodies at t + dt) → SPH step, whose rate evaluation at t + dt adds the wall
//              accelerations (the coupling's apply) → DEM computeForces (contacts, gravity) + the fluid's
//              reactions → DEM kick. Every force of the step is evaluated at the same time, t + dt.
//   the step   the smallest of the fluid's three limits (its force limit sees the wall accelerations) and,
//              while two bodies can touch (a free body's bounding sphere overlaps another's: the DEM's broad
//              phase has a candidate pair), the DEM contact limit t_c/50 at the impact speed. A grain far from
//              everything does not force the DEM's much shorter step on the fluid; the bounding spheres meet
//              long before the bodies do (a body moves |v| dt, nanometres, per step).
//   t = 0      the same evaluation; the step refused above kStepMargin = 1.1 × the limit; outputs as
//              runModel and runDem (fluid and bodies VTK collections with the same times).
//   watchdog   the fluid's (checkState) and the bodies' (checkBodies).
#pragma once

#include <cmath>
#include <limits>
#include <sstream>

#include "coupling/dummy_particle_coupling.hpp"
#include "coupling/fluid_body_coupling.hpp"
#include "kernels/registry.hpp"
#include "run/monitors.hpp"
#include "run/progress.hpp"
#include "run/run_coupled.hpp"
#include "run/run_dem.hpp"
#include "run/run_dem_impl.hpp"
#include "run/run_model.hpp"
#include "run/run_model_impl.hpp"
#include "run/run_output.hpp"
#include "run/watchdog.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/parallel.hpp"

namespace demsph::run {

template <class Kernel, class Eos, class Wall, class Real>
RunResult runCoupled(const CoupledScene& scene, const RunOptions& options) {
  using Fluid = sph::FluidSolver<Kernel, Eos, kernels::MorrisViscosity, Real>;
  // The dummy particles have their own loop; the contact-law couplings share FluidBodyCoupling.
  constexpr bool kDummy = std::is_same_v<Wall, kernels::DummyParticleWall>;
  using Coupling = std::conditional_t<kDummy, coupling::DummyParticleCoupling<Kernel, Eos, Real>,
                                      coupling::FluidBodyCoupling<Kernel, Wall, Real>>;
  const FluidScene& fs = scene.fluid;
  const DemScene& ds = scene.dem;
  std::ostream& log = *options.log;
  Progress progress(log, options.quiet, options.progressAfter, fs.time.end);

  std::unique_ptr<coupling::DemSide> dem = makeDemSide(ds);
  Fluid fluid(fs.params, kernels::MorrisViscosity::Params{fs.fluid.viscosity.value()}, fs.domain,
              castState<Real>(fs.initial));
  const kernels::WallFluid wallFluid{fs.params.spacing, fs.params.h(), fs.params.eos.B, fs.params.eos.chi,
                                     fs.fluid.viscosity.value(), fs.params.mass()};
  Coupling coupling = [&] {
    if constexpr (kDummy)
      return Coupling(wallFluid, fs.domain, ds.groupOf(), scene.couplingTorque, fs.params.eos, fs.params.gravity,
                      *dem);
    else
      return Coupling(wallFluid, fs.domain, ds.groupOf(), scene.couplingTorque);
  }();
  auto external = [&](sph::FluidState<Real>& st, const std::vector<sph::Vec3T<Real>>& vel) {
    coupling.apply(*dem, st, vel);
  };
  // The mean pressure gradient's force on each free body, −G V (domain.mean_pressure_gradient; zero without).
  std::vector<Eigen::Vector3d> gradientLoad(ds.bodies.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < ds.bodies.size(); ++i)
    if (ds.bodies[i].body.motion == dem::Motion::Free)
      gradientLoad[i] = -scene.meanPressureGradient * ds.bodies[i].local.volume();
  const bool anyGradientLoad = !scene.meanPressureGradient.isZero(0.0);
  auto bodyLoads = [&] {
    coupling.addReactions(*dem);
    if (anyGradientLoad)
      for (std::size_t i = 0; i < gradientLoad.size(); ++i) dem->addLoad(i, gradientLoad[i], Eigen::Vector3d::Zero());
  };
  fluid.computeRates(external);
  dem->computeForces();
  bodyLoads();

  const auto& state = fluid.state();
  const double c = fluid.soundSpeed();
  const double rho0 = fs.fluid.density;
  const bool anyFree = std::any_of(ds.bodies.begin(), ds.bodies.end(),
                                   [](const dem::DemBody& b) { return b.body.motion == dem::Motion::Free; });
  const double demLimit = anyFree && ds.impactSpeed > 0.0 ? dem->contactTimeStep(ds.impactSpeed)
                                                          : std::numeric_limits<double>::infinity();
  sph::TimeStepLimits limits = fluid.limits();
  checkTimeStep(fs, limits, log);
  if (dem->candidateCount() > 0) checkDemTimeStep(ds, demLimit, dem->lawName(), log);
  warnLightBodies(ds, rho0, log);
  if (scene.packing.open > 0 || scene.packing.minFill < coupling::kFilledFraction)
    log << "demsph: warning: fluid particles next to the bodies have a kernel that the fluid and the dummy "
        << "particles do not fill (" << scene.packing.open << " below " << coupling::kOpenFraction
        << " of sum V W, the least " << scene.packing.minFill << "): a free surface, an open boundary, or a wall "
        << "thinner than the kernel support " << fluid.cutoff()
        << " m next to the fluid; the dummy-particle coupling needs walls at least that thick\n";
  auto demStep = [&] { return dem->candidateCount() > 0 ? demLimit : std::numeric_limits<double>::infinity(); };

  CoupledMonitorSet monitors(fs.monitors, fs.domain, c, ds.groups);
  RunOutput output(options.outDir, monitors.columns(), fs.output.vtk, RunOutput::Vtk::Both);
  auto mesh = [&] { return surfaceMesh(*dem); };

  RunResult result;
  io::RunSummary& summary = result.summary;
  summary.caseName = fs.caseName;
  summary.kernel = kernels::nameOf<Kernel>();
  summary.eos = kernels::nameOf<Eos>();
  summary.viscosity = kernels::nameOf<kernels::MorrisViscosity>();
  summary.scalar = kernels::nameOf<Real>();
  summary.threads = std::uint32_t(sph::maxThreads());
  summary.detector = dem->detectorName();
  summary.normalLaw = dem->lawName();
  summary.friction = dem->frictionName();
  summary.wallCoupling = kernels::nameOf<Wall>();
  summary.couplingTorque = kernels::couplingTorqueName(scene.couplingTorque);
  summary.fluidParticles = state.size();
  summary.bodies = ds.bodies.size();
  summary.dtContact = demLimit;
  summary.impactSpeed = ds.impactSpeed;
  summary.removedFluidParticles = scene.removedParticles;
  if constexpr (kDummy) {
    summary.dummyParticles = coupling.dummyCount();
    summary.packingIterations = scene.packing.iterations;
    summary.packingMoved = scene.packing.moved;
    summary.packingLastShift = scene.packing.lastShift;
  }

  const double end = fs.time.end;
  const double interval = fs.output.interval;
  auto outputTime = [&](std::size_t k) { return run::outputTime(k, interval, end); };

  double t = 0.0;
  std::uint64_t steps = 0;
  MachWatch mach(c, log);
  DeepOverlapWatch overlap(log);
  overlap.check(dem->contacts(), dem->bodies(), t, steps);  // bodies may start deep in one another
  mach.check(maxSpeed(state), t, steps);
  std::uint64_t contactsMax = dem->contactCount(), insideMax = coupling.insideCount(),
                couplingMax = coupling.contactCount();
  monitors.sample(0.0, state, dem->bodies(), dem->contactCount());
  refuseNonFiniteStart(monitors, fs.caseFile);
  output.writeBoth(0.0, state, mesh, monitors.last());

  std::size_t nextOutput = 1;
  double tOut = outputTime(nextOutput);
  double dtChosen = 0.0;
  progress.begin(t);
  while (t < end) {
    limits = fluid.limits();
    const double next = fs.time.dt ? *fs.time.dt : fs.time.safetyFactor * std::min(limits.min(), demStep());
    if (!(next >= std::numeric_limits<double>::min()) || !std::isfinite(next)) {  // summary.json keeps the last good one
      summary.diagnostic = "step " + std::to_string(steps + 1) + " (t = " + formatSeconds(t) +
                           " s): the automatic time step is " + formatSeconds(next) + " s";
      break;
    }
    dtChosen = next;
    double dt = dtChosen;
    const bool lands = tOut - t <= dtChosen * (1.0 + 1e-6);
    if (lands) dt = tOut - t;
    dem->kickDrift(dt);
    fluid.step(dt, external);
    dem->computeForces();
    bodyLoads();
    dem->kick(dt);
    const double tNew = lands ? tOut : t + dt;
    std::optional<std::string> bad = checkState(state, rho0);
    if (!bad) bad = checkBodies(dem->bodies(), ds.impactSpeed, dt);
    if (bad) {
      summary.diagnostic = stepDiagnostic(steps + 1, tNew, dt, *bad);
      break;
    }
    const double tBefore = t;
    t = tNew;
    ++steps;
    mach.check(maxSpeed(state), t, steps);
    overlap.check(dem->contacts(), dem->bodies(), t, steps);
    contactsMax = std::max<std::uint64_t>(contactsMax, dem->contactCount());
    insideMax = std::max<std::uint64_t>(insideMax, coupling.insideCount());
    couplingMax = std::max<std::uint64_t>(couplingMax, coupling.contactCount());
    monitors.sample(t, state, dem->bodies(), dem->contactCount());
    if (const auto nonFinite = nonFiniteSample(monitors)) {
      summary.diagnostic = stepDiagnostic(steps, t, dt, *nonFinite);
      --steps;
      t = tBefore;
      break;
    }
    if (lands) {
      output.writeBoth(t, state, mesh, monitors.last());
      tOut = outputTime(++nextOutput);
    }
    progress.update(steps, t);
  }

  result.unstable = !summary.diagnostic.empty();
  if (!result.unstable) limits = fluid.limits();
  summary.steps = steps;
  summary.simTime = t;
  summary.dt = dtChosen;
  summary.dtAcoustic = limits.acoustic;
  summary.dtViscous = limits.viscous;
  summary.dtForce = limits.force;
  summary.maxMach = mach.max();
  summary.contactsMax = contactsMax;
  summary.insideSolidsEnd = coupling.insideCount();
  summary.insideSolidsMax = insideMax;
  summary.couplingContactsMax = couplingMax;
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
