// `demsph generate slurry SPEC.json --out CASE.json`: a slurry in a lapping gap written as an ordinary case
// file (docs/slurry.md). The gap lies along y between a fixed workpiece plate below (y < 0) and a lapping
// plate above (y > s) that slides at V along +x; x and z are periodic. Both plates are tiled walls of cubes
// of edge l (the fluid spacing), `plate_layers` deep. The gap holds the fluid (PEG300 by default) and random
// grains (the paper's generator, SiC by default) up to a volume fraction φ, placed by random sequential
// addition: each grain at a uniformly drawn centre, kept if its bounding sphere clears every grain placed
// before and both plates by `clearance`, else drawn again. The same spec gives the same case, byte for byte:
// every draw comes from one std::mt19937_64 stream of the spec's seed with the library's own mapping to [0,
// 1).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace demsph::cases {

/// A slurry spec, read and checked (units SI; defaults in docs/slurry.md).
struct SlurrySpec {
  std::string name;
  std::string description;
  double gap = 0.0;         ///< s, between the plates' faces [m]
  double lengthX = 0.0;     ///< periodic length along x [m]
  double lengthZ = 0.0;     ///< periodic length along z [m]
  double plateSpeed = 0.0;  ///< V of the lapping plate along +x [m/s]
  int plateLayers = 0;      ///< cubes across each plate; 0: the kernel support in spacings, rounded up [-]
  // grains
  double volumeFraction = 0.0;   ///< φ, grain volume / gap volume [-]
  int planes = 18;               ///< planes per grain (the paper's generator) [-]
  double minRatio = 0.7;         ///< smallest / largest plane distance (the paper's size spread) [-]
  double radiusMin = 0.0;        ///< largest plane distance, drawn uniformly in [radiusMin, radiusMax] [m]
  double radiusMax = 0.0;        ///< [m]
  double grainDensity = 3210.0;  ///< SiC [kg/m^3]
  nlohmann::json material;       ///< the grains' and plates' contact material (case format), SiC by default
  double clearance = 0.0;        ///< least gap between bounding spheres, and to the plates [m]; default l/4
  std::uint64_t seed = 1;
  int maxAttempts = 100000;  ///< draws per grain before the placement gives up [-]
  // fluid
  nlohmann::json fluid;  ///< density, viscosity, eos (case format), PEG300 by default
  double spacing = 0.0;  ///< l [m]
  double hRatio = 1.5;   ///< h / l [-]
  // passed through to the case
  nlohmann::json model;   ///< the case's model section (default: dummy_particles coupling)
  nlohmann::json time;    ///< the case's time section (default: end 1e-5 s)
  nlohmann::json output;  ///< the case's output section
};

/// Read and check a slurry spec file; CaseError naming the file and JSON path, what was expected and what to
/// change, for anything the generator cannot honour.
SlurrySpec readSlurrySpec(const std::filesystem::path& file);
SlurrySpec parseSlurrySpec(const nlohmann::json& document, const std::string& fileName);

/// The case document for `spec` (throws CaseError, naming `fileName`, when the grains cannot be placed).
nlohmann::json generateSlurryCase(const SlurrySpec& spec, const std::string& fileName);

/// The case document as text, as `demsph generate slurry` writes it (2-space indent, a final newline).
std::string slurryCaseText(const nlohmann::json& caseDocument);

}  // namespace demsph::cases
