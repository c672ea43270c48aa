// Cases for the LIGGGHTS export tests, built as CaseDef aggregates (not JSON), so that the tests do not
// depend on the case reader: a plane Couette flow between two boundary-particle walls, the
// geometry of data/cases/liggghts/couette_boundary_particles.json (PEG300-like fluid, l = 1 µm, h = 1.5 l),
// with the gap along y.
#pragma once

#include <string>

#include "cases/case_def.hpp"

namespace demsph::verification {

struct CouetteSize {
  int nx = 20;               ///< domain length along x in spacings (periodic) [-]
  int gap = 10;              ///< fluid layers along y [-]
  int nz = 10;               ///< domain length along z in spacings (periodic) [-]
  int wallLayers = 3;        ///< layers of each wall [-]
  double dt = 1e-9;          ///< [s]
  double end = 5e-6;         ///< [s]
  double interval = 2.5e-7;  ///< output interval [s]
};

/// Fluid y in [0, gap l], walls "bottom" (at rest) below and "top" (5 m/s along x) above, wallLayers each;
/// the domain is exactly fluid + walls along y (open), periodic along x and z. A velocity profile monitor
/// "profile" (u_x in gap + 2 wallLayers bins along y: one per layer).
inline cases::CaseDef couetteCase(const CouetteSize& s = {}) {
  using cases::Vec3;
  const double l = 1e-6;
  auto length = [](int n) { return n / 1e6; };  // n l correctly rounded (20 * 1e-6 is 1.9999999999999998e-05)
  cases::CaseDef def;
  def.name = "couette_export";
  def.file = "case.json";
  def.model.kernel = kernels::byName<kernels::SmoothingKernels>("cubic_spline");
  def.model.eos = kernels::byName<kernels::EquationsOfState>("tait");
  def.model.viscosity = kernels::byName<kernels::Viscosities>("artificial_liggghts");
  cases::FluidDef f;
  f.density = 1130.0;
  f.eos.B = 1e7;
  f.eos.chi = 1.0;
  f.spacing = l;
  f.hRatio = 1.5;
  f.artificialViscosity = cases::ArtificialViscosityDef{12.0, 0.0, std::nullopt};
  const double xHi = length(s.nx), zHi = length(s.nz), w = length(s.wallLayers), gap = length(s.gap),
               top = length(s.gap + s.wallLayers);
  f.region = {Vec3(0, 0, 0), Vec3(xHi, gap, zHi)};
  f.walls.push_back({"bottom", {Vec3(0, -w, 0), Vec3(xHi, 0, zHi)}, Vec3::Zero()});
  f.walls.push_back({"top", {Vec3(0, gap, 0), Vec3(xHi, top, zHi)}, Vec3(5.0, 0, 0)});
  def.fluid = f;
  def.domain = cases::DomainDef{Vec3(0, -w, 0), Vec3(xHi, top, zHi), {true, false, true}};
  def.time = cases::TimeDef{s.end, s.dt, 1.0, false};
  def.output.interval = s.interval;
  cases::VelocityProfileMonitor profile;
  profile.axis = 1;
  profile.component = 0;
  profile.bins = s.gap + 2 * s.wallLayers;
  cases::MonitorDef m;
  m.name = "profile";
  m.kind = profile;
  m.path = "/monitors/profile";
  def.monitors.push_back(m);
  return def;
}

}  // namespace demsph::verification
