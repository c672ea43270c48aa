#include "run/scene_limits.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "cases/case_reader.hpp"
#include "cases/json_reader.hpp"
#include "io/number_format.hpp"

namespace demsph::run {

namespace {

using cases::CaseError;

/// Bytes per fluid particle besides its neighbour list: the state and the integrator's scratch (x, v, a and
/// two more velocities, ρ, dρ/dt, p), the list's slots and rows, the scene's initial copy and the output [B].
constexpr double kBytesPerParticle = 600.0;
/// Bytes per listed neighbour (a 32-bit slot) and per cell (its start) [B].
constexpr double kBytesPerNeighbour = 4.0, kBytesPerCell = 4.0;
/// Bytes per face of a body's polyhedron (vertices, face planes and loops, edges: 160 B per face by Euler's
/// V ≈ 2F, E ≈ 3F), held twice (the shape and its world copy), and per body besides [B].
constexpr double kBytesPerFace = 160.0, kBytesPerBody = 400.0;
/// The Verlet skin over h (sph::FluidSolver::kDefaultSkinOverH) and the reach of its cell list [-].
constexpr double kSkinOverH = 0.3, kListReach = 2.0;
/// Cells per axis of sph::CellList at most [-].
constexpr double kMaxCellsPerAxis = 1024.0;
/// A cell list of more cells than this × the particles + kSparseCellsFloor is refused [-].
constexpr double kSparseCellsPerParticle = 1024.0, kSparseCellsFloor = 16777216.0;

/// A number in a message: 3 significant digits.
std::string number(double x) {
  return io::formatNumber(x, 3);
}

/// Lattice layers of `region` along axis k at spacing l (scene.cpp's latticePositions: whole cells, 1e-6 l
/// of round-off) [-]; may be inf.
double layers(const cases::BoxRegion& region, double l, int k) {
  return std::floor((region.hi[k] - region.lo[k]) / l + 1e-6);
}

double latticeCount(const cases::BoxRegion& region, double l) {
  return layers(region, l, 0) * layers(region, l, 1) * layers(region, l, 2);
}

/// The faces of a shape's polyhedron, at most [-].
double faceCount(const cases::ShapeDef& shape) {
  return std::visit(
      []<class Kind>(const Kind& k) -> double {
        if constexpr (std::is_same_v<Kind, cases::PlanesShape>)
          return double(k.planes.size());
        else if constexpr (std::is_same_v<Kind, cases::HalfspacesShape>)
          return double(k.vectors.size());
        else if constexpr (std::is_same_v<Kind, cases::GeodesicSphereShape>)
          return 20.0 * std::pow(4.0, k.level);
        else if constexpr (std::is_same_v<Kind, cases::SphereShape>)
          return 320.0;  // its level-2 picture
        else if constexpr (std::is_same_v<Kind, cases::RandomShape>)
          return double(k.planes);
        else if constexpr (std::is_same_v<Kind, cases::TetrahedronShape>)
          return 4.0;
        else if constexpr (std::is_same_v<Kind, cases::OctahedronShape>)
          return 8.0;
        else if constexpr (std::is_same_v<Kind, cases::IcosahedronShape>)
          return 20.0;
        else if constexpr (std::is_same_v<Kind, cases::DodecahedronShape>)
          return 12.0;
        else
          return 6.0;  // box, cube
      },
      shape.kind);
}

struct FluidEstimate {
  double particles = 0.0, cells = 0.0, neighbours = 0.0, bytes = 0.0;
  double listCutoff = 0.0;  ///< cutoff + skin [m]
};

FluidEstimate estimateFluid(const cases::CaseDef& def) {
  FluidEstimate e;
  if (!def.fluid || !def.domain) return e;
  const cases::FluidDef& f = *def.fluid;
  e.particles = latticeCount(f.region, f.spacing);
  for (const cases::FluidWallDef& w : f.walls) e.particles += latticeCount(w.region, f.spacing);
  const double support = std::visit([](auto tag) { return decltype(tag)::type::support; }, def.model.kernel);
  e.listCutoff = (support + kSkinOverH) * f.h();
  const double reachInSpacings = e.listCutoff / f.spacing;
  e.neighbours = std::min(e.particles,
                          2.0 / 3.0 * std::numbers::pi * reachInSpacings * reachInSpacings * reachInSpacings);
  e.cells = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double length = def.domain->hi[k] - def.domain->lo[k];
    e.cells *= std::clamp(std::floor(kListReach * length / e.listCutoff), 1.0, kMaxCellsPerAxis);
  }
  e.bytes = e.particles * (kBytesPerParticle + kBytesPerNeighbour * e.neighbours) + kBytesPerCell * e.cells;
  return e;
}

double copiesOf(const cases::BodyDef& b) {
  return b.tile ? double(b.tile->counts[0]) * b.tile->counts[1] * b.tile->counts[2] : 1.0;
}

std::string budgetText(std::size_t given) {
  return given ? "the --max-memory limit of " + formatBytes(double(given))
               : "this machine's memory, " + formatBytes(double(physicalMemory())) +
                     " (demsph run --max-memory GIB sets a limit)";
}

}  // namespace

std::size_t physicalMemory() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? std::size_t(pages) * std::size_t(size) : 0;
}

std::size_t memoryBudget(std::size_t budget) {
  if (budget) return budget;
  const std::size_t physical = physicalMemory();
  return physical ? physical : std::numeric_limits<std::size_t>::max();
}

std::string formatBytes(double bytes) {
  static const char* kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB", "ZB", "YB"};
  if (!(bytes < 1e27)) return "more than 1e27 B";
  int u = 0;
  while (u < 8 && bytes >= 1000.0) bytes /= 1000.0, ++u;
  return number(bytes) + " " + kUnits[u];
}

SceneSize estimateScene(const cases::CaseDef& def) {
  SceneSize s;
  const FluidEstimate f = estimateFluid(def);
  s.particles = f.particles;
  s.cells = f.cells;
  s.bytes = f.bytes;
  for (const cases::BodyDef& b : def.bodies) {
    s.bodies += copiesOf(b);
    s.bytes += copiesOf(b) * (2.0 * kBytesPerFace * faceCount(b.shape) + kBytesPerBody);
  }
  return s;
}

void checkSceneSize(const cases::CaseDef& def, std::size_t given) {
  const double budget = double(memoryBudget(given));
  const std::string& file = def.file;
  if (def.fluid && def.domain) {
    const cases::FluidDef& fl = *def.fluid;
    const FluidEstimate f = estimateFluid(def);
    const std::string lattice = number(layers(fl.region, fl.spacing, 0)) + " × " +
                                number(layers(fl.region, fl.spacing, 1)) + " × " +
                                number(layers(fl.region, fl.spacing, 2)) + " layers of the region";
    if (!(f.particles <= double(std::numeric_limits<std::uint32_t>::max()))) {
      throw CaseError(file + ": /fluid/spacing: at spacing " + number(fl.spacing) +
                      " m the fluid would have " + number(f.particles) + " particles (" + lattice +
                      (fl.walls.empty() ? "" : ", with the walls'") +
                      "), more than the 2^32 − 1 the neighbour search can index");
    }
    if (!(fl.h() >= std::numeric_limits<double>::min())) {  // the cell list needs a positive cutoff
      throw CaseError(file + ": /fluid/h_ratio: h = h_ratio × spacing = " + number(fl.hRatio) + " × " +
                      number(fl.spacing) + " m = " + number(fl.h()) +
                      " m is not a positive normal number (at least 2.2e-308 m)");
    }
    for (int k = 0; k < 3; ++k) {
      const double length = def.domain->hi[k] - def.domain->lo[k];
      if (!(kListReach * length / f.listCutoff < 2147483647.0)) {
        throw CaseError(file + ": /domain/box: along " + cases::axisName(k) + " the domain is " +
                        number(length) + " m long, " + number(length / f.listCutoff) +
                        " neighbour-search cutoffs (" + number(f.listCutoff) +
                        " m): more cells than the neighbour search can count (2^31); make "
                        "the domain shorter or h larger (/fluid/h_ratio)");
      }
    }
    if (f.cells > kSparseCellsPerParticle * f.particles + kSparseCellsFloor) {
      // Cells finer than the lattice: h is what is small; else the domain is what is large.
      const bool fine = 0.5 * f.listCutoff < fl.spacing;
      throw CaseError(
          file + (fine ? ": /fluid/h_ratio: " : ": /domain/box: ") + "the neighbour search would lay " +
          number(f.cells) + " cells (" + formatBytes(kBytesPerCell * f.cells) +
          "; of edge (cutoff + skin)/2 = " + number(0.5 * f.listCutoff) +
          " m, at most 1024 per axis) over the domain for " + number(f.particles) +
          " particles: more than 1024 cells per particle" +
          (fine ? ", with h = " + number(fl.h()) + " m against a spacing of " + number(fl.spacing) +
                      " m; raise h_ratio"
                : ", a domain empty at the kernel's scale; make the domain smaller along its open axes, "
                  "or h larger (/fluid/h_ratio)"));
    }
  }
  const SceneSize s = estimateScene(def);
  if (!(s.bytes <= budget)) {
    const bool fluid = estimateFluid(def).bytes >= 0.5 * s.bytes;
    std::string counts = fluid
                             ? number(s.particles) + " particles (" + number(estimateFluid(def).neighbours) +
                                   " neighbours each in the Verlet list), " + number(s.cells) + " cells"
                             : "";
    if (!def.bodies.empty()) counts += (counts.empty() ? "" : ", ") + number(s.bodies) + " bodies";
    throw CaseError(file + (fluid ? ": /fluid/spacing" : ": /bodies") + ": the run would hold about " +
                    formatBytes(s.bytes) + " (" + counts + "), more than " + budgetText(given));
  }
}

void checkRunLength(const cases::TimeDef& time, const cases::OutputDef& output, const std::string& caseFile,
                    double dt, const std::string& limitDetail, std::size_t columns, std::size_t given) {
  const bool fixed = time.dt.has_value();
  const std::string where = caseFile + (fixed                      ? ": /time/dt: "
                                        : time.safetyFactor != 1.0 ? ": /time/safety_factor: "
                                                                   : ": /time: ");
  const std::string step = fixed ? "dt = " + io::formatNumber(dt, 4) + " s"
                                 : "the automatic step " +
                                       std::string(time.safetyFactor != 1.0 ? "safety_factor × limit " : "") +
                                       "= " + io::formatNumber(dt, 4) + " s (" + limitDetail + ")";
  if (!(std::isfinite(dt) && dt >= std::numeric_limits<double>::min())) {
    throw CaseError(where + step + " is not a positive normal number (at least 2.2e-308 s): the run cannot " +
                    "advance" +
                    (fixed ? "" : "; give \"dt\" [s] or change what sets the limit (its terms above)"));
  }
  const double outputs = std::floor(time.end / output.interval) + 2.0;  // 0, interval, ..., end
  if (output.vtk && !(outputs <= kMaxVtkOutputs)) {
    throw CaseError(caseFile + ": /output/interval: " + number(output.interval) +
                    " s to end = " + number(time.end) + " s is " + number(outputs) +
                    " output times, more than the " + number(kMaxVtkOutputs) +
                    " VTK files (NNNNNN) a run may write; raise the interval or set \"vtk\": false");
  }
  const double steps = time.end / dt + outputs;  // each output time cuts a step to land on it
  if (!(steps <= kMaxSteps)) {
    if (outputs > 0.5 * steps) {
      throw CaseError(caseFile + ": /output/interval: " + number(output.interval) +
                      " s to end = " + number(time.end) + " s is " + number(outputs) +
                      " output times, each cutting a step to land on it: more than the " + number(kMaxSteps) +
                      " steps a run may take; raise the interval");
    }
    throw CaseError(
        where + step + ": reaching end = " + number(time.end) + " s takes " + number(steps) +
        " steps, more than the " + number(kMaxSteps) + " a run may take" +
        (fixed ? "; raise dt or lower time.end" : "; check what sets the limit, or lower time.end"));
  }
  const double sampleBytes = (steps + 2.0) * 8.0 * double(columns + 1);
  if (!(sampleBytes <= double(memoryBudget(given)))) {
    throw CaseError(where + step + ": the monitors keep a sample of their " + std::to_string(columns) +
                    " columns every step for their window means, " + number(steps) + " steps: about " +
                    formatBytes(sampleBytes) + ", more than " + budgetText(given) +
                    "; raise dt, lower time.end or " + "drop monitors");
  }
}

}  // namespace demsph::run
