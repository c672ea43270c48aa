// `demsph export liggghts`: a demsph fluid case as a LIGGGHTS 3.8 input deck (atom_style sph, pair style
// sph/artVisc/tensCorr, fix sph/density/continuity, fix sph/pressure Tait, fix nve/sph), for the cross-check
// of issue 6. The mapping, key by key, and what is refused and why, are in docs/liggghts.md; the deck's own
// comments say where each number comes from and the format of each file it writes.
//
// Also a DEM case of free true spheres (shape "sphere") under normal_law hertz_liggghts without friction:
// atom_style granular, pair gran model hertz, fix nve/sphere, and a `fix print` file per body_force,
// body_velocity and body_position monitor (exportSpheres in the .cpp; docs/liggghts.md, "Spheres").
//
// Representable: a fluid-only case (no bodies) with kernel cubic_spline or wendland_c2 (LIGGGHTS cubicspline,
// wendland: the same functions, support 2h), eos tait or linear (both are LIGGGHTS' Tait law, the linear one
// with γ = 1 and B = χ B), viscosity artificial_liggghts, any scalar (LIGGGHTS computes in double), a box
// domain with periodic axes, gravity, a uniform, shear-wave or linear-shear initial velocity, uniform initial
// density, and fluid.walls (one atom type and group each, moving at constant velocity). Anything else is a
// CaseError "<file>: <JSON path>: ... LIGGGHTS ..." naming what LIGGGHTS lacks.
//
// Time step: the case's time.dt. Without it the export is refused: demsph's automatic step is recomputed
// before every step from max|v| and max|a|, LIGGGHTS runs one fixed step; the message gives the t = 0
// acoustic and viscous limits as a starting point.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "cases/case_def.hpp"

namespace demsph::cases {

/// One group of atoms the deck creates: on a lattice, the fluid (type 1) or a wall (types 2, 3, ...); or one
/// sphere (layers 1 x 1 x 1, its material's type).
struct LiggghtsGroup {
  std::string name;  ///< LIGGGHTS group ID: "fluid", "wall_<wall name>", or "b<atom id>" (a sphere)
  int type = 1;      ///< LIGGGHTS atom type [-]
  std::array<std::size_t, 3> layers{};  ///< lattice layers along x, y, z [-]
  std::size_t atoms() const { return layers[0] * layers[1] * layers[2]; }
};

/// The deck and the numbers it was built from (for messages and tests).
struct LiggghtsDeck {
  std::string text;                   ///< the contents of in.liggghts
  std::vector<LiggghtsGroup> groups;  ///< fluid first, then the walls in case order
  double dt = 0.0;                    ///< timestep [s]
  long long steps = 0;                ///< run N: round(time.end / dt) [-]
  long long outputEvery = 0;          ///< steps per output interval: thermo and averaging windows [-]
  double soundSpeed = 0.0;            ///< c0 = sqrt(χ B / ρ0) [m/s]
  std::vector<std::string> files;     ///< the files the deck writes, besides LIGGGHTS' log
};

/// The LIGGGHTS deck of a case. Throws CaseError for a case LIGGGHTS cannot represent.
LiggghtsDeck exportLiggghts(const CaseDef& def);

/// Writes dir/in.liggghts (creating dir) and returns its path. Throws io::OutputError if it cannot.
std::filesystem::path writeLiggghtsDeck(const LiggghtsDeck& deck, const std::filesystem::path& dir);

}  // namespace demsph::cases
