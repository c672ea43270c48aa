// The definition of runDem (run_dem.hpp): one DEM-only run of DemSolver<Detector, Law, Friction>
// (reference/dem/dem_solver.hpp), the run type DemRun driven by stepLoop (step_loop.hpp, which writes the
// step choice, output times, watchdog, progress and summary once for every run):
//
//   set-up      the solver (its forces at t = 0); the contact limit t_c/50 at the impact speed
//               (DemSolver::contactTimeStep, computed once); the step checked against it (checkDemTimeStep:
//               refused above kStepMargin = 1.1 ×); the monitors.
//   stable step the contact limit (constant).
//   watchdog    checkBodies: finite state, speed, travel per step; the deep-overlap watch.
//   output      series.csv rows and, with VTK, bodies_NNNNNN.vtp + bodies.pvd; summary.json.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "dem/dem_solver.hpp"
#include "kernels/registry.hpp"
#include "run/monitors.hpp"
#include "run/run_dem.hpp"
#include "run/step_loop.hpp"

namespace demsph::run {

/// A DEM-only run: its state and its step, for stepLoop.
template <class Detector, class Law, class Friction>
class DemRun {
 public:
  static constexpr RunOutput::Vtk kVtk = RunOutput::Vtk::Bodies;

  DemRun(const DemScene& scene, const RunOptions& options)
      : scene_(scene),
        solver_(scene.bodies, scene.params),  // computes the forces at t = 0
        limit_(checkedLimit(solver_, scene, options)),
        monitors_(scene.monitors, scene.groups),
        overlap_(*options.log) {}

  DemMonitorSet& monitors() { return monitors_; }
  double stableStep() const { return limit_; }
  void step(double dt) { solver_.step(dt); }
  std::optional<std::string> check(double dt) const {
    return checkBodies(solver_.bodies(), scene_.impactSpeed, dt);
  }
  void watch(double t, std::uint64_t step) {
    overlap_.check(solver_.contacts(), solver_.bodies(), t,
                   step);  // at t = 0: bodies may start deep in one another
    contactsMax_ = std::max<std::uint64_t>(contactsMax_, solver_.contacts().size());
  }
  void sample(double t) {
    PowerTerms power;  // power_balance: the contacts' powers (no fluid)
    if (monitors_.hasPowerBalance()) power.contact = solver_.contactPower();
    monitors_.sample(t, solver_.bodies(), solver_.contacts(), {}, power);
  }
  void write(RunOutput& out, double t) const {
    out.writeBodies(
        t, [&] { return surfaceMesh(solver_); }, monitors_.last());
    monitors_.writeHistograms(out.dir(), t);
  }
  void summarize(io::RunSummary& s, bool /*unstable*/) const {
    s.detector = kernels::nameOf<Detector>();
    s.normalLaw = kernels::nameOf<Law>();
    s.friction = kernels::nameOf<Friction>();
    s.fluidParticles = 0;
    s.bodies = scene_.bodies.size();
    s.dtContact = limit_;
    s.impactSpeed = scene_.impactSpeed;
    s.contactsMax = contactsMax_;
  }

 private:
  using Solver = dem::DemSolver<Detector, Law, Friction>;
  static double checkedLimit(const Solver& solver, const DemScene& scene, const RunOptions& options) {
    const double limit = solver.contactTimeStep(scene.impactSpeed);
    checkDemTimeStep(scene, limit, kernels::nameOf<Law>(), *options.log, options.memoryBudget);
    return limit;
  }

  const DemScene& scene_;
  Solver solver_;
  double limit_;  ///< the contact limit t_c/50 at the impact speed [s]
  DemMonitorSet monitors_;
  DeepOverlapWatch overlap_;
  std::uint64_t contactsMax_ = 0;
};

template <class Detector, class Law, class Friction>
RunResult runDem(const DemScene& scene, const RunOptions& options) {
  return stepLoop<DemRun<Detector, Law, Friction>>(scene, scene, options);
}

}  // namespace demsph::run
