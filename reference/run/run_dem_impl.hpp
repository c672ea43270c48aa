// The definition of runDem (run_dem.hpp): one DEM-only run of DemSolver<Detector, Law, Friction>
// (reference/dem/dem_solver.hpp), the DEM twin of runModel (run_model_impl.hpp):
//
//   t = 0: the contact limit t_c/50 at the impact speed (DemSolver::contactTimeStep, computed once); check
//          the step against it (refuse above kStepMargin = 1.1 ×); sample the monitors; write output 0.
//   every step: dt = time.dt, or safety_factor × the limit, shortened (or lengthened by at most 1e-6) to land
//          exactly on the next output time; step; the watchdog (checkBodies: finite state, speed, travel per
//          step); sample the monitors; at an output time write the series.csv row and, with VTK,
//          bodies_NNNNNN.vtp + bodies.pvd.
//   end:   summary.json (also when the watchdog stops the run: status "unstable", the outputs written so far
//          are the last good ones and are kept).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "dem/dem_solver.hpp"
#include "kernels/registry.hpp"
#include "run/monitors.hpp"
#include "run/progress.hpp"
#include "run/run_dem.hpp"
#include "run/run_model.hpp"
#include "run/run_output.hpp"
#include "run/watchdog.hpp"
#include "sph/parallel.hpp"

namespace demsph::run {

/// The surfaces of the solver's bodies at their current poses, with the velocity of the material point at
/// every vertex (v + ω × (p − x)).
template <class Solver>
io::SurfaceMesh surfaceMesh(const Solver& solver) {
  io::SurfaceMesh mesh;
  const auto bodies = solver.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const geometry::ConvexPolyhedron& shape = solver.worldShape(i);
    const auto first = static_cast<std::int64_t>(mesh.points.size());
    for (const geometry::Vec3& p : shape.vertices()) {
      mesh.points.push_back(p);
      mesh.velocity.push_back(bodies[i].body.velocityAt(p));
    }
    for (const geometry::Face& f : shape.faces()) {
      for (int v : f.loop) mesh.connectivity.push_back(first + v);
      mesh.offsets.push_back(static_cast<std::int64_t>(mesh.connectivity.size()));
      mesh.bodyId.push_back(static_cast<std::int64_t>(i));
    }
  }
  return mesh;
}

template <class Detector, class Law, class Friction>
RunResult runDem(const DemScene& scene, const RunOptions& options) {
  using Solver = dem::DemSolver<Detector, Law, Friction>;
  std::ostream& log = *options.log;
  Progress progress(log, options.quiet, options.progressAfter, scene.time.end);

  Solver solver(scene.bodies, scene.params);  // computes the forces at t = 0
  const double limit = solver.contactTimeStep(scene.impactSpeed);
  checkDemTimeStep(scene, limit, kernels::nameOf<Law>(), log, options.memoryBudget);
  const double dtChosen = scene.time.dt ? *scene.time.dt : scene.time.safetyFactor * limit;

  DemMonitorSet monitors(scene.monitors, scene.groups);
  RunOutput output(options.outDir, monitors.columns(), scene.output.vtk, RunOutput::Vtk::Bodies);
  auto mesh = [&] { return surfaceMesh(solver); };

  RunResult result;
  io::RunSummary& summary = result.summary;
  summary.caseName = scene.caseName;
  summary.detector = kernels::nameOf<Detector>();
  summary.normalLaw = kernels::nameOf<Law>();
  summary.friction = kernels::nameOf<Friction>();
  summary.threads = std::uint32_t(sph::maxThreads());
  summary.fluidParticles = 0;
  summary.bodies = scene.bodies.size();
  summary.dtContact = limit;
  summary.impactSpeed = scene.impactSpeed;

  const double end = scene.time.end;
  const double interval = scene.output.interval;
  auto outputTime = [&](std::size_t k) { return run::outputTime(k, interval, end); };

  double t = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t contactsMax = solver.contacts().size();
  monitors.sample(0.0, solver.bodies(), solver.contacts().size());
  refuseNonFiniteStart(monitors, scene.caseFile);
  output.writeBodies(0.0, mesh, monitors.last());

  std::size_t nextOutput = 1;
  double tOut = outputTime(nextOutput);
  DeepOverlapWatch overlap(log);
  overlap.check(solver.contacts(), solver.bodies(), t, steps);  // bodies may start deep in one another
  progress.begin(t);
  while (t < end) {
    double dt = dtChosen;
    const bool lands = tOut - t <= dtChosen * (1.0 + 1e-6);
    if (lands) dt = tOut - t;
    solver.step(dt);
    const double tNew = lands ? tOut : t + dt;
    if (const auto bad = checkBodies(solver.bodies(), scene.impactSpeed, dt)) {
      summary.diagnostic = stepDiagnostic(steps + 1, tNew, dt, *bad);
      break;
    }
    const double tBefore = t;
    t = tNew;
    ++steps;
    overlap.check(solver.contacts(), solver.bodies(), t, steps);
    contactsMax = std::max<std::uint64_t>(contactsMax, solver.contacts().size());
    monitors.sample(t, solver.bodies(), solver.contacts().size());
    if (const auto bad = nonFiniteSample(monitors)) {
      summary.diagnostic = stepDiagnostic(steps, t, dt, *bad);
      --steps;
      t = tBefore;
      break;
    }
    if (lands) {
      output.writeBodies(t, mesh, monitors.last());
      tOut = outputTime(++nextOutput);
    }
    progress.update(steps, t);
  }

  result.unstable = !summary.diagnostic.empty();
  summary.steps = steps;
  summary.simTime = t;
  summary.dt = dtChosen;
  summary.contactsMax = contactsMax;
  summary.status = result.unstable ? "unstable" : "ok";
  summary.monitors = monitors.results();
  summary.wallSeconds = progress.elapsed();
  output.writeSummary(summary);
  result.outputs = output.count();
  if (!result.unstable) progress.finish(steps, t, output.dir().string());
  return result;
}

}  // namespace demsph::run
