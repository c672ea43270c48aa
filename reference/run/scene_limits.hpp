// What a run would take, estimated from its case before anything is built (issue 16), and refused up front
// when it cannot fit or cannot finish, naming the file, the JSON path to change, the counts and the memory:
//
//   the fluid   particles of the lattice (region / spacing, walls included), at most 2^32 − 1 (the neighbour
//               search indexes them in 32 bits); the cells of the Verlet list's cell list (cells of edge
//               (cutoff + skin)/2 over the domain, at most 1024 per axis), which must be countable (2^31 per
//               axis) and not vastly more than the particles (more than 1024 per particle + 2^24: a domain
//               empty at the kernel's scale); the memory, particles × (600 B + 4 B per listed neighbour) + 4
//               B per cell;
//   the bodies  the copies of every tile and their polyhedra, 2 × 160 B per face + 400 B per copy;
//   the run     the time step at t = 0 (fixed, or the automatic one): a positive normal number that advances
//               the time at `end` (end + dt > end), with at most kMaxSteps steps to `end`; and the monitors'
//               samples, one row per step (MonitorSeries keeps them for the window means), 8 B per column.
// The memory budget is the machine's physical memory unless the run is given another (`demsph run
// --max-memory GIB`). The estimates are "about": their aim is the order of magnitude, never a crash at 1e12
// particles or a bad_alloc after minutes.
#pragma once

#include <cstddef>
#include <string>

#include "cases/case_def.hpp"

namespace demsph::run {

/// A run that would take more steps than this to reach its end (end / dt at t = 0) is refused [-]: at a few
/// µs per step for the smallest scene, longer than a day.
inline constexpr double kMaxSteps = 1e9;

/// The physical memory of this machine [B] (0 if the system does not say).
std::size_t physicalMemory();

/// `budget` if it is not 0, else physicalMemory() [B].
std::size_t memoryBudget(std::size_t budget);

/// What the run of a case would hold (counts as doubles: a count beyond 2^64 is still a number to report).
struct SceneSize {
  double particles = 0.0;  ///< fluid and wall particles [-]
  double cells = 0.0;      ///< cells of the fluid's neighbour search [-]
  double bodies = 0.0;     ///< DEM bodies, tile copies counted [-]
  double bytes = 0.0;      ///< memory [B]
};

SceneSize estimateScene(const cases::CaseDef& def);

/// Refuse (cases::CaseError, "<file>: <JSON path>: ...") a case whose scene would not fit `budget` bytes
/// (0: the physical memory), or whose fluid has more particles or cells than the solver can index or its
/// cells are vastly more than its particles.
void checkSceneSize(const cases::CaseDef& def, std::size_t budget);

/// Refuse (cases::CaseError) a run whose step at t = 0, `dt` [s] (the fixed time.dt, or the automatic
/// safety_factor × limit), is not a positive normal number, or that reaches `end` in more than kMaxSteps
/// steps (end / dt, and one more per output time: a step is cut to land on each), writes more than
/// kMaxVtkOutputs VTK files, or whose monitors' samples (`columns` per step) would not fit `budget` bytes (0:
/// the physical memory). `limitDetail` says where an automatic step comes from.
void checkRunLength(const cases::TimeDef& time, const cases::OutputDef& output, const std::string& caseFile,
                    double dt, const std::string& limitDetail, std::size_t columns, std::size_t budget);

/// The VTK files of a run are numbered NNNNNN: at most this many output times with VTK on [-].
inline constexpr double kMaxVtkOutputs = 1e6;

/// "1.2 GB", "3.4 TB", ... of a number of bytes (decimal units; "more than 1e30 B" beyond a yottabyte).
std::string formatBytes(double bytes);

}  // namespace demsph::run
