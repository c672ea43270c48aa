#include "io/vtk.hpp"

#include <cmath>
#include <cstdio>
#include <type_traits>

#include "io/number_format.hpp"
#include "io/summary.hpp"

namespace demsph::io {

namespace {

template <class Real>
constexpr const char* vtkType() {
  return std::is_same_v<Real, float> ? "Float32" : "Float64";
}

template <class Real>
void checkFinite(Real x, const char* array, std::size_t particle, const char* entity = "particle") {
  if (!std::isfinite(x)) {
    throw OutputError(std::string("VTK output: ") + array + " of " + entity + " " + std::to_string(particle) +
                      " is not finite; refusing to write it");
  }
}

template <class Real>
void appendVectors(std::string& out, const char* name, std::span<const Eigen::Matrix<Real, 3, 1>> v,
                   const char* entity = "particle") {
  out += std::string("        <DataArray type=\"") + vtkType<Real>() + "\" Name=\"" + name +
         "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < v.size(); ++i) {
    out += "          ";
    for (int k = 0; k < 3; ++k) {
      checkFinite(v[i][k], name, i, entity);
      if (k > 0) out += ' ';
      out += formatNumber(v[i][k]);
    }
    out += '\n';
  }
  out += "        </DataArray>\n";
}

template <class Real>
void appendScalars(std::string& out, const char* name, std::span<const Real> v) {
  out += std::string("        <DataArray type=\"") + vtkType<Real>() + "\" Name=\"" + name +
         "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < v.size(); ++i) {
    checkFinite(v[i], name, i);
    out += "          " + formatNumber(v[i]) + '\n';
  }
  out += "        </DataArray>\n";
}

/// Integers 0 .. n−1 (connectivity) or 1 .. n (offsets), 16 to a line.
void appendIndices(std::string& out, const char* name, std::size_t n, std::size_t first) {
  out += std::string("        <DataArray type=\"Int64\" Name=\"") + name + "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    out += (i % 16 == 0) ? "          " : " ";
    out += std::to_string(i + first);
    if (i % 16 == 15 || i + 1 == n) out += '\n';
  }
  out += "        </DataArray>\n";
}

/// Integers as they are, 16 to a line.
void appendIntegers(std::string& out, const char* name, const std::vector<std::int64_t>& v) {
  out += std::string("        <DataArray type=\"Int64\" Name=\"") + name + "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < v.size(); ++i) {
    out += (i % 16 == 0) ? "          " : " ";
    out += std::to_string(v[i]);
    if (i % 16 == 15 || i + 1 == v.size()) out += '\n';
  }
  out += "        </DataArray>\n";
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

template <class Real>
std::string fluidVtpText(const ParticleArrays<Real>& p, double time) {
  const std::size_t n = p.position.size();
  if (p.velocity.size() != n || p.density.size() != n || p.pressure.size() != n) {
    throw OutputError("VTK output: internal: the particle arrays differ in length");
  }
  if (!std::isfinite(time)) throw OutputError("VTK output: the time is not finite; refusing to write it");
  const std::string count = std::to_string(n);
  std::string out;
  out.reserve(n * 160 + 1024);
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <PolyData>\n";
  out += "    <FieldData>\n";
  out += "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">\n";
  out += "        " + formatNumber(time) + "\n";
  out += "      </DataArray>\n";
  out += "    </FieldData>\n";
  out += "    <Piece NumberOfPoints=\"" + count + "\" NumberOfVerts=\"" + count +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out += "      <PointData Scalars=\"density\" Vectors=\"velocity\">\n";
  appendVectors<Real>(out, "velocity", p.velocity);
  appendScalars<Real>(out, "density", p.density);
  appendScalars<Real>(out, "pressure", p.pressure);
  out += "      </PointData>\n";
  out += "      <Points>\n";
  appendVectors<Real>(out, "position", p.position);
  out += "      </Points>\n";
  out += "      <Verts>\n";
  appendIndices(out, "connectivity", n, 0);
  appendIndices(out, "offsets", n, 1);
  out += "      </Verts>\n";
  out += "    </Piece>\n";
  out += "  </PolyData>\n";
  out += "</VTKFile>\n";
  return out;
}

template <class Real>
void writeFluidVtp(const std::filesystem::path& file, const ParticleArrays<Real>& particles, double time) {
  writeFileAtomically(file, fluidVtpText(particles, time));
}

template std::string fluidVtpText<double>(const ParticleArrays<double>&, double);
template std::string fluidVtpText<float>(const ParticleArrays<float>&, double);
template void writeFluidVtp<double>(const std::filesystem::path&, const ParticleArrays<double>&, double);
template void writeFluidVtp<float>(const std::filesystem::path&, const ParticleArrays<float>&, double);

std::string fluidVtpName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "fluid_%06zu.vtp", index);
  return name;
}

std::string bodiesVtpText(const SurfaceMesh& m, double time) {
  const std::size_t n = m.points.size(), polys = m.offsets.size();
  if (m.velocity.size() != n || m.bodyId.size() != polys ||
      (polys > 0 && m.offsets.back() != std::int64_t(m.connectivity.size()))) {
    throw OutputError("VTK output: internal: the body surface arrays do not fit together");
  }
  for (std::int64_t index : m.connectivity) {
    if (index < 0 || index >= std::int64_t(n))
      throw OutputError("VTK output: internal: a polygon names a missing point");
  }
  if (!std::isfinite(time)) throw OutputError("VTK output: the time is not finite; refusing to write it");
  std::string out;
  out.reserve(n * 120 + m.connectivity.size() * 8 + 1024);
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <PolyData>\n";
  out += "    <FieldData>\n";
  out += "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">\n";
  out += "        " + formatNumber(time) + "\n";
  out += "      </DataArray>\n";
  out += "    </FieldData>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" " +
         "NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(polys) + "\">\n";
  out += "      <PointData Vectors=\"velocity\">\n";
  appendVectors<double>(out, "velocity", m.velocity, "point");
  out += "      </PointData>\n";
  out += "      <CellData Scalars=\"body_id\">\n";
  appendIntegers(out, "body_id", m.bodyId);
  out += "      </CellData>\n";
  out += "      <Points>\n";
  appendVectors<double>(out, "position", m.points, "point");
  out += "      </Points>\n";
  out += "      <Polys>\n";
  appendIntegers(out, "connectivity", m.connectivity);
  appendIntegers(out, "offsets", m.offsets);
  out += "      </Polys>\n";
  out += "    </Piece>\n";
  out += "  </PolyData>\n";
  out += "</VTKFile>\n";
  return out;
}

void writeBodiesVtp(const std::filesystem::path& file, const SurfaceMesh& mesh, double time) {
  writeFileAtomically(file, bodiesVtpText(mesh, time));
}

std::string bodiesVtpName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "bodies_%06zu.vtp", index);
  return name;
}

void PvdCollection::add(double time, const std::string& dataFile) {
  addParts(time, {&dataFile, 1});
}

void PvdCollection::addParts(double time, std::span<const std::string> parts) {
  if (!std::isfinite(time))
    throw OutputError(file_.string() + ": the time is not finite; refusing to write it");
  for (std::size_t i = 0; i < parts.size(); ++i) entries_.push_back(Entry{time, i, parts[i]});
  writeFileAtomically(file_, text());
}

std::string PvdCollection::text() const {
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "  <Collection>\n";
  for (const Entry& e : entries_) {
    out += "    <DataSet timestep=\"" + formatNumber(e.time) + "\" group=\"\" part=\"" +
           std::to_string(e.part) + "\" file=\"" + xmlEscape(e.file) + "\"/>\n";
  }
  out += "  </Collection>\n";
  out += "</VTKFile>\n";
  return out;
}

}  // namespace demsph::io
