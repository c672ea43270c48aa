// Building what a run needs from a CaseDef: the fluid's parameters, the domain and the initial particles
// (a simple cubic lattice filling the case's region, paper §3: mass ρ0 l³, density ρ0), in double precision;
// the solver casts them to its scalar type.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cases/case_def.hpp"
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
  sph::FluidParams params;            ///< spacing, h/l, EOS (ρ0, B, χ), gravity
  sph::Domain domain;
  sph::FluidState<double> initial;    ///< positions, velocities, densities; index = (iz·ny + iy)·nx + ix
  std::array<std::size_t, 3> layers{};  ///< lattice layers along x, y, z [-]
};

/// The lattice positions of the fluid region: lo + (i + ½) l along each axis, x fastest.
std::vector<Eigen::Vector3d> latticePositions(const cases::BoxRegion& region, double spacing,
                                              std::array<std::size_t, 3>& layers);

/// The scene of a fluid-only case. Throws CaseError if the case has bodies (DEM is not supported by run
/// yet), has no fluid, or a velocity profile has a bin without any particle at t = 0.
FluidScene buildFluidScene(const cases::CaseDef& def);

}  // namespace demsph::run
