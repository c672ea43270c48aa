// VTK XML output for ParaView: one PolyData file per output (fluid_000000.vtp, ... or bodies_000000.vtp, ...)
// and a collection (fluid.pvd, bodies.pvd) listing them with their times; a coupled run adds scene.pvd, whose
// every time lists both files as its parts 0 (fluid) and 1 (bodies), so that one file opens the whole scene.
// ASCII, numbers written as the shortest text that reads back exactly, in the solver's scalar type (Float64
// for double, Float32 for float).
//
// A fluid .vtp holds the particles as Points (their positions), one vertex cell per particle (Verts, so every
// representation of ParaView shows them), the point data velocity [m/s] (3 components), density [kg/m³] and
// pressure [Pa], and the field data TimeValue [s].
//
// A bodies .vtp holds the surfaces of the DEM bodies as polygons (Polys: every face of every body, one body
// after another), the point data velocity [m/s] (of the material point at each vertex), the cell data body_id
// (the body's index in the case) and the field data TimeValue [s]. Float64.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace demsph::io {

/// The particle arrays to write, all of one length (a view: nothing is copied).
template <class Real>
struct ParticleArrays {
  std::span<const Eigen::Matrix<Real, 3, 1>> position;  ///< [m]
  std::span<const Eigen::Matrix<Real, 3, 1>> velocity;  ///< [m/s]
  std::span<const Real> density;                        ///< [kg/m³]
  std::span<const Real> pressure;                       ///< [Pa]
};

/// The text of one .vtp file. Throws OutputError, naming the array and the particle, if any value is not
/// finite or the arrays differ in length.
template <class Real>
std::string fluidVtpText(const ParticleArrays<Real>& particles, double time);

/// Write fluidVtpText(...) to `file` (through a temporary file renamed into place).
template <class Real>
void writeFluidVtp(const std::filesystem::path& file, const ParticleArrays<Real>& particles, double time);

/// "fluid_000012.vtp" for output number 12.
std::string fluidVtpName(std::size_t index);

/// The surfaces of the bodies as polygons over shared points (each body's vertices once).
struct SurfaceMesh {
  std::vector<Eigen::Vector3d> points;     ///< [m]
  std::vector<Eigen::Vector3d> velocity;   ///< of the material point at each point [m/s]
  std::vector<std::int64_t> connectivity;  ///< the polygons' point indices, one polygon after another
  std::vector<std::int64_t> offsets;       ///< one past the last index of each polygon in connectivity
  std::vector<std::int64_t> bodyId;        ///< per polygon: the index of its body in the case [-]
};

/// The text of one bodies .vtp file. Throws OutputError, naming the array and the entry, if a value is not
/// finite or the arrays do not fit together.
std::string bodiesVtpText(const SurfaceMesh& mesh, double time);

/// Write bodiesVtpText(...) to `file` (through a temporary file renamed into place).
void writeBodiesVtp(const std::filesystem::path& file, const SurfaceMesh& mesh, double time);

/// "bodies_000012.vtp" for output number 12.
std::string bodiesVtpName(std::size_t index);

/// The .pvd collection: the data files and their times, rewritten whole on every add() so that it is valid
/// while a run is going on and after it stops. A time may have several parts (one DataSet each, part="0",
/// "1", ...: ParaView's PVD reader shows them together, as the blocks of one multiblock data set).
class PvdCollection {
 public:
  explicit PvdCollection(std::filesystem::path file) : file_(std::move(file)) {}
  /// Add `dataFile` (relative to the .pvd's folder) at `time` [s] as part 0 and rewrite the collection.
  void add(double time, const std::string& dataFile);
  /// Add `parts` (names relative to the .pvd's folder) at `time` [s], parts[i] as part i, and rewrite the
  /// collection once.
  void addParts(double time, std::span<const std::string> parts);
  std::string text() const;
  /// The number of DataSet entries (times × parts).
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    std::size_t part;
    std::string file;
  };
  std::filesystem::path file_;
  std::vector<Entry> entries_;
};

}  // namespace demsph::io
