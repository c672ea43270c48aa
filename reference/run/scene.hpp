// Building what a run needs from a CaseDef. A fluid run (FluidScene): the fluid's parameters, the domain and
// the initial particles (a simple cubic lattice filling the case's region, paper §3: mass ρ0 l³, density ρ0),
// in double precision; the solver casts them to its scalar type. A DEM run (DemScene): the rigid bodies
// (shape in the principal frame, mass properties from the density, pose, velocities, material, motion), the
// periodic box, gravity, and the impact speed that sets the automatic step.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cases/case_def.hpp"
#include "coupling/fluid_packing.hpp"
#include "dem/dem_solver.hpp"
#include "run/monitors.hpp"
#include "sph/fluid_solver.hpp"

namespace demsph::run {

struct FluidScene {
  std::string caseName;
  std::string caseFile;
  cases::ModelDef model;
  cases::FluidDef fluid;
  cases::TimeDef time;
  cases::OutputDef output;
  std::vector<cases::MonitorDef> monitors;
  sph::FluidParams params;  ///< spacing, h/l, EOS (ρ0, B, χ), gravity
  sph::Domain domain;
  sph::FluidState<double> initial;      ///< positions, velocities, densities; index = (iz·ny + iy)·nx + ix
  std::array<std::size_t, 3> layers{};  ///< lattice layers along x, y, z [-]
  /// The fluid particles are initial[0, fluidCount); the walls' (fluid.walls) follow, wall by wall, each on
  /// the lattice of its region, moving at its velocity.
  std::size_t fluidCount = 0;
  std::vector<FluidWallRange> walls;
};

/// The lattice positions of the fluid region: lo + (i + ½) l along each axis, x fastest.
std::vector<Eigen::Vector3d> latticePositions(const cases::BoxRegion& region, double spacing,
                                              std::array<std::size_t, 3>& layers);

/// The scene of a fluid-only case. Throws CaseError if the case has bodies (a coupled case:
/// buildCoupledScene), has no fluid, or a velocity profile has a bin without any particle at t = 0.
FluidScene buildFluidScene(const cases::CaseDef& def);

struct DemScene {
  std::string caseName;
  std::string caseFile;
  cases::ModelDef model;
  cases::TimeDef time;
  cases::OutputDef output;
  std::vector<cases::MonitorDef> monitors;
  std::vector<dem::DemBody>
      bodies;  ///< in case order, a tiled body's copies in a row (body_id of the VTK output)
  std::vector<BodyGroup> groups;  ///< one per case body: its name and its copies (one unless tiled)
  dem::DemParams params;          ///< gravity, periodic box, friction regularisation
  double impactSpeed = 0.0;       ///< the speed the automatic step resolves an impact at [m/s]
  std::string impactSpeedSource;  ///< where it comes from, for messages ("dem.impact_speed", "body ...", ...)

  /// The group (case body) of every body [-].
  std::vector<std::uint32_t> groupOf() const;
};

/// |v| + |ω| r_bounding of a body [m/s]: a bound on the speed of its surface points.
inline double surfaceSpeed(const dem::DemBody& b) {
  return b.body.v.norm() + b.body.omega().norm() * b.radius();
}

/// The scene of a coupled case (a fluid and bodies): the two parts, with the fluid particles inside or
/// within l/2 of a solid at t = 0 left out (removedParticles of them).
struct CoupledScene {
  FluidScene fluid;
  DemScene dem;
  std::size_t removedParticles = 0;  ///< lattice sites inside or within l/2 of a body at t = 0 [-]
  kernels::CouplingTorque couplingTorque =
      kernels::CouplingTorque::SymmetricStress;  ///< model.coupling_torque
  /// domain.mean_pressure_gradient "weight": the force per unit volume G = ρ_mix g of the mean pressure
  /// gradient (zero without it) [N/m³]. fluid.params.gravity is then g − G/ρ0; each free body gets −G V on
  /// top of its weight. ρ_mix = (N m + Σ M_body) / (N m/ρ0 + Σ V_body), so that the two cancel the weights
  /// exactly.
  Eigen::Vector3d meanPressureGradient = Eigen::Vector3d::Zero();
  /// The packing of the fluid against the dummy particles (wall coupling "dummy_particles" only).
  coupling::PackingResult packing;
};

/// The scene of a coupled case. Throws CaseError as buildFluidScene and buildDemScene do (the DEM step
/// checks excepted: the fluid sets the step), and for a viscosity other than "morris" (the wall couplings
/// use η).
CoupledScene buildCoupledScene(const cases::CaseDef& def);

/// The scene of a DEM-only case (bodies, no fluid). Throws CaseError for a body without a material, a case
/// without "time", a periodic axis shorter than 2 × the largest sum of two bounding diameters, or a case
/// whose automatic step is undefined (no free body, or an impact speed of 0) and that gives no time.dt.
DemScene buildDemScene(const cases::CaseDef& def);

}  // namespace demsph::run
