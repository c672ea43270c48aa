// The output folder of a run: series.csv, the VTK files and their collection, summary.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "geometry/convex_polyhedron.hpp"
#include "io/series_csv.hpp"
#include "io/summary.hpp"
#include "io/vtk.hpp"
#include "sph/fluid_state.hpp"

namespace demsph::run {

/// Remove the summary.json a previous run left in `dir`, if there is one (and nothing else): done before a
/// run's case is read, so that a run refused for its case leaves no summary saying "ok" about a run that did
/// not happen. Throws io::OutputError if it cannot be removed.
void removeStaleSummary(const std::filesystem::path& dir);

/// The surfaces of a DEM solver's bodies (dem::DemSolver, coupling::DemSide) at their current poses, with the
/// velocity of the material point at every vertex (v + ω × (p − x)): what bodies_NNNNNN.vtp shows.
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

class RunOutput {
 public:
  /// What the VTK files show: the fluid particles (fluid_NNNNNN.vtp, fluid.pvd), the DEM bodies' surfaces
  /// (bodies_NNNNNN.vtp, bodies.pvd), or both (a coupled run: the two collections with the same times, and
  /// scene.pvd, which lists both files of every time as its parts 0 and 1).
  enum class Vtk { Fluid, Bodies, Both };

  /// Create `dir` if needed and remove what a previous run left there (summary.json, series.csv, fluid.pvd,
  /// bodies.pvd, scene.pvd and files named fluid_NNNNNN.vtp or bodies_NNNNNN.vtp; nothing else), then start
  /// series.csv with `columns`.
  RunOutput(const std::filesystem::path& dir, std::vector<std::string> columns, bool vtk,
            Vtk what = Vtk::Fluid);

  /// One output time: a series.csv row and, with VTK, fluid_<count>.vtp and its entry in fluid.pvd.
  template <class Real>
  void write(double t, const sph::FluidState<Real>& s, std::span<const double> monitorValues) {
    if (pvd_) {
      const std::string name = io::fluidVtpName(count_);
      io::writeFluidVtp<Real>(dir_ / name, io::ParticleArrays<Real>{s.x, s.v, s.rho, s.p}, t);
      pvd_->add(t, name);
    }
    series_.row(t, monitorValues);
    ++count_;
  }
  /// One output time of a DEM run: a series.csv row and, with VTK, bodies_<count>.vtp (the io::SurfaceMesh
  /// that `mesh()` returns, called only then) and its entry in bodies.pvd.
  template <class MakeMesh>
  void writeBodies(double t, MakeMesh&& mesh, std::span<const double> monitorValues) {
    if (pvd_) {
      const std::string name = io::bodiesVtpName(count_);
      io::writeBodiesVtp(dir_ / name, mesh(), t);
      pvd_->add(t, name);
    }
    series_.row(t, monitorValues);
    ++count_;
  }
  /// One output time of a coupled run: a series.csv row and, with VTK, fluid_<count>.vtp and
  /// bodies_<count>.vtp with their entries in fluid.pvd, bodies.pvd and (both, as parts 0 and 1) scene.pvd.
  template <class Real, class MakeMesh>
  void writeBoth(double t, const sph::FluidState<Real>& s, MakeMesh&& mesh,
                 std::span<const double> monitorValues) {
    if (pvd_) {
      const std::string name = io::fluidVtpName(count_);
      io::writeFluidVtp<Real>(dir_ / name, io::ParticleArrays<Real>{s.x, s.v, s.rho, s.p}, t);
      pvd_->add(t, name);
      const std::string bodies = io::bodiesVtpName(count_);
      io::writeBodiesVtp(dir_ / bodies, mesh(), t);
      bodiesPvd_->add(t, bodies);
      const std::string parts[] = {name, bodies};
      scenePvd_->addParts(t, parts);
    }
    series_.row(t, monitorValues);
    ++count_;
  }
  void writeSummary(const io::RunSummary& summary) const;

  std::size_t count() const { return count_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  static std::filesystem::path prepare(const std::filesystem::path& dir);

  std::filesystem::path dir_;
  io::SeriesWriter series_;
  std::optional<io::PvdCollection> pvd_;
  std::optional<io::PvdCollection> bodiesPvd_;  ///< Vtk::Both only
  std::optional<io::PvdCollection> scenePvd_;   ///< Vtk::Both only
  std::size_t count_ = 0;
};

}  // namespace demsph::run
