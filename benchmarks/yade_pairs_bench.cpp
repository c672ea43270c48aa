// demsph's side of the YADE comparison (benchmarks/yade_vs_demsph.sh, docs/benchmarks.md "YADE"): the exact
// overlap of Nassauer, Liedke & Kuna (2016, §2, Eq. 4; doi 10.1007/s40571-015-0097-9) and the linear_volume
// force on a fixed set of overlapping grain pairs, timed here and written out for YADE's Polyhedra to read.
//
//   demsph_bench_yade_pairs [Google Benchmark flags]   time detect + force over the pairs (BM_YadePairs)
//   demsph_bench_yade_pairs --export-pairs FILE        write the pairs: world vertices of A and B, demsph's
//   Vo,
//                                                      Co, n_f, d, k_V and Fn (JSON, read by yade/pairs.py)
//   demsph_bench_yade_pairs --export-case CASE FILE    write every body of a case (tile copies expanded) as
//                                                      world vertices with its mass properties and material
//                                                      (JSON, read by yade/bed.py)
//
// The pairs: pair i is two of the paper's random 18-plane grains (seeds 1000 + 2i and 1001 + 2i, largest
// plane distance 1 µm, min_ratio 0.7), each under a random rotation, a vertex of B pushed 0.01–0.1 µm into A
// along a random direction (the "overlapping" scene of geometry_bench.cpp), and the pair moved to x = i · 10
// µm so that the pairs of one scene never touch each other. The same bodies, vertex for vertex, are what YADE
// reads.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench_sampling.hpp"
#include "cases/case_reader.hpp"
#include "geometry/convex_polyhedron.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"
#include "kernels/contact/linear_volume.hpp"
#include "kernels/detectors/halfspace_overlap.hpp"

namespace demsph::benchmarks {
namespace {

namespace geo = demsph::geometry;
using geo::ConvexPolyhedron;
using geo::Quat;
using geo::Vec3;
using Json = nlohmann::ordered_json;

constexpr double kRadius = 1e-6;         // largest plane distance of every grain [m] (the paper's scale)
constexpr double kPairSpacing = 10e-6;   // x offset between neighbouring pairs [m] (> 2 × 2 bounding radii)
constexpr std::size_t kPairCount = 200;  // pairs in the set
constexpr int kGrainPlanes = 18;         // the paper's grain
const kernels::Material kMaterial{1e9, 0.3, 0.0, 0.0, 1.0};  // E [Pa], ν, c [s/m] = 0 (YADE's law has none)

struct PairSet {
  std::vector<ConvexPolyhedron> a, b;  // world-placed bodies, pair i at x = i · kPairSpacing
};

const PairSet& pairSet() {
  static const PairSet set = [] {
    PairSet s;
    Sampler rng(2016);
    for (std::size_t i = 0; i < kPairCount; ++i) {
      geo::shapes::RandomGrainParams p;
      p.planes = kGrainPlanes;
      p.radius = kRadius;
      p.minRatio = 0.7;
      p.seed = 1000 + 2 * i;
      const ConvexPolyhedron grainA = geo::shapes::randomGrain(p);
      p.seed = 1001 + 2 * i;
      const ConvexPolyhedron grainB = geo::shapes::randomGrain(p);
      const Vec3 offset(static_cast<double>(i) * kPairSpacing, 0.0, 0.0);
      const Quat qA = rng.rotation(), qB = rng.rotation();
      const ConvexPolyhedron a0 = grainA.transformed(geo::Pose{Vec3::Zero(), qA});
      const ConvexPolyhedron b0 = grainB.transformed(geo::Pose{Vec3::Zero(), qB});
      const Vec3 u = rng.unitVector();
      const double delta = rng.uniform(0.01, 0.1) * kRadius;
      const Vec3 inside = (rayExit(a0, Vec3::Zero(), u) - delta) * u;  // a point of A, delta inside along u
      const Vec3 shift = inside - supportVertex(b0, -u);               // B's vertex facing A goes there
      s.a.push_back(grainA.transformed(geo::Pose{offset, qA}));
      s.b.push_back(grainB.transformed(geo::Pose{offset + shift, qB}));
    }
    return s;
  }();
  return set;
}

kernels::LinearVolume::Params pairParams(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  const kernels::PairScale scale{a.boundingRadius(), b.boundingRadius(), INFINITY, INFINITY};
  return kernels::LinearVolume::mix(kMaterial, kMaterial, scale);
}

Json vec(const Vec3& v) {
  return Json::array({v[0], v[1], v[2]});
}
Json vertices(const ConvexPolyhedron& p) {
  Json out = Json::array();
  for (const Vec3& v : p.vertices()) out.push_back(vec(v));
  return out;
}

int exportPairs(const std::string& file) {
  const PairSet& s = pairSet();
  Json pairs = Json::array();
  for (std::size_t i = 0; i < s.a.size(); ++i) {
    const kernels::ContactGeometry g = kernels::HalfspaceOverlap::detect(s.a[i], s.b[i]);
    const kernels::LinearVolume::Params k = pairParams(s.a[i], s.b[i]);
    Json p;
    p["index"] = i;
    p["a"] = vertices(s.a[i]);
    p["b"] = vertices(s.b[i]);
    p["volume_a"] = geo::massProperties(s.a[i], 1.0).volume;
    p["volume_b"] = geo::massProperties(s.b[i], 1.0).volume;
    p["bounding_radius_a"] = s.a[i].boundingRadius();
    p["bounding_radius_b"] = s.b[i].boundingRadius();
    p["overlapping"] = g.touching;
    p["overlap_volume"] = g.volume;
    p["overlap_centroid"] = vec(g.point);
    p["normal"] = vec(g.normal);
    p["depth"] = g.depth;
    p["kV"] = k.kV;
    p["normal_force"] = kernels::LinearVolume::force(k, g, 0.0);
    pairs.push_back(std::move(p));
  }
  Json out;
  out["description"] =
      "demsph_bench_yade_pairs --export-pairs: grain pairs in world coordinates [m], demsph's "
      "halfspace_overlap "
      "(Vo [m^3], Co [m], n_f from A into B, d [m]) and linear_volume (kV = E*/R* [N/m^3], Fn = kV Vo [N], "
      "approach rate 0)";
  out["material"] = {{"E", kMaterial.E}, {"nu", kMaterial.nu}, {"damping", kMaterial.damping}};
  out["pairs"] = std::move(pairs);
  std::ofstream(file) << out.dump(1) << '\n';
  return 0;
}

int exportCase(const std::string& caseFile, const std::string& file) {
  const cases::CaseDef def = cases::readCase(caseFile);
  cases::ShapeCache shapes;
  Json bodies = Json::array();
  for (const cases::BodyDef& body : def.bodies) {
    const ConvexPolyhedron& shape = shapes.build(body.shape, body.name);
    const geo::MassProperties mp = geo::massProperties(shape, body.density);
    std::array<int, 3> counts{1, 1, 1};
    Vec3 pitch = Vec3::Zero();
    if (body.tile) {
      counts = body.tile->counts;
      pitch = body.tile->pitch;
    }
    for (int k = 0; k < counts[2]; ++k)
      for (int j = 0; j < counts[1]; ++j)
        for (int i = 0; i < counts[0]; ++i) {
          const Vec3 at = body.position + Vec3(i * pitch[0], j * pitch[1], k * pitch[2]);
          const ConvexPolyhedron world = shape.transformed(geo::Pose{at, body.orientation});
          Json b;
          b["name"] = body.tile ? body.name + "[" + std::to_string(i) + "," + std::to_string(j) + "," +
                                      std::to_string(k) + "]"
                                : body.name;
          b["motion"] = cases::motionName(body.motion);
          b["vertices"] = vertices(world);
          b["volume"] = mp.volume;
          b["mass"] = mp.mass;
          b["density"] = body.density;
          b["bounding_radius"] = mp.boundingRadius;
          if (body.material)
            b["material"] = {{"E", body.material->E},
                             {"nu", body.material->nu},
                             {"damping", body.material->damping},
                             {"friction", body.material->friction}};
          bodies.push_back(std::move(b));
        }
  }
  Json out;
  out["case"] = def.name;
  out["bodies"] = std::move(bodies);
  std::ofstream(file) << out.dump(1) << '\n';
  return 0;
}

/// halfspace_overlap + linear_volume on every pair in turn (what one contact of a DEM step costs, the bodies
/// already placed).
void BM_YadePairs(benchmark::State& state) {
  const PairSet& s = pairSet();
  std::vector<kernels::LinearVolume::Params> params;
  for (std::size_t i = 0; i < s.a.size(); ++i) params.push_back(pairParams(s.a[i], s.b[i]));
  std::size_t i = 0;
  std::int64_t touching = 0;
  for (auto _ : state) {
    const kernels::ContactGeometry g = kernels::HalfspaceOverlap::detect(s.a[i], s.b[i]);
    double f = kernels::LinearVolume::force(params[i], g, 0.0);
    benchmark::DoNotOptimize(f);
    touching += g.touching ? 1 : 0;
    i = (i + 1 == s.a.size()) ? 0 : i + 1;
  }
  state.counters["pairs/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["overlap_fraction"] =
      static_cast<double>(touching) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_YadePairs);

}  // namespace
}  // namespace demsph::benchmarks

int main(int argc, char** argv) {
  try {
    if (argc == 3 && std::strcmp(argv[1], "--export-pairs") == 0)
      return demsph::benchmarks::exportPairs(argv[2]);
    if (argc == 4 && std::strcmp(argv[1], "--export-case") == 0)
      return demsph::benchmarks::exportCase(argv[2], argv[3]);
  } catch (const std::exception& e) {
    std::cerr << "demsph_bench_yade_pairs: " << e.what() << '\n';
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
