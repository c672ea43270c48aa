// Benchmarks of the geometry layer (reference/geometry): the DEM contact geometry of two random grains
// (Nassauer, Liedke & Kuna, Comp. Part. Mech. 2016, doi 10.1007/s40571-015-0097-9, §2, Eq. 4), the
// SPH-polyhedron closest-point search (§4.2, Eqs. 20–33), mass properties and construction from planes
// (Eq. 1).
//
// Every scene is built once, outside the timed loop, from fixed seeds: the samples are the same on every run
// and every machine. Each benchmark reports calls/s and counters that show the sample is what its name claims
// (the fraction of pairs that overlap, the mix of closest-point features, the faces kept). What each scene
// means, and how to read the numbers, is in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bench_sampling.hpp"
#include "geometry/closest_point.hpp"
#include "geometry/convex_polyhedron.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/overlap.hpp"
#include "geometry/shapes.hpp"

namespace demsph::benchmarks {
namespace {

namespace geo = demsph::geometry;
using geo::ConvexPolyhedron;
using geo::Quat;
using geo::Vec3;

// ---------------------------------------------------------------------------------------------------------
// Scene parameters. Geometry is scale-free: the grain radius (largest plane distance) is the unit of length.
constexpr double kRadius = 1.0;            // largest plane distance of every grain [m]
constexpr double kMinRatio = 0.7;          // smallest / largest plane distance (the library default)
constexpr int kGrainPlanes = 18;           // planes of the contact grains (the paper needed at most 21)
constexpr std::uint64_t kSeedA = 11;       // grain A of every pair scene
constexpr std::uint64_t kSeedB = 23;       // grain B
constexpr std::size_t kPairCount = 256;    // poses per pair scene, cycled by the timed loop
constexpr std::size_t kPointCount = 1024;  // query points per closest-point scene
constexpr std::size_t kShapeCount = 16;    // grains (seeds 1..16) per mass-property / construction scene

geo::shapes::RandomGrainParams grainParams(int planes, std::uint64_t seed) {
  geo::shapes::RandomGrainParams p;
  p.planes = planes;
  p.seed = seed;
  p.radius = kRadius;
  p.minRatio = kMinRatio;
  return p;
}

// Brute-force helpers used only to build the scenes (never timed).

/// Support function h(u) = max_v u·v over the vertices.
double support(const ConvexPolyhedron& poly, const Vec3& u) {
  double h = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : poly.vertices()) h = std::max(h, u.dot(v));
  return h;
}

/// True when some face plane of `a` has every vertex of `b` strictly outside it (by `gap`).
bool facePlaneSeparates(const ConvexPolyhedron& a, const ConvexPolyhedron& b, double gap) {
  for (const geo::Face& f : a.faces()) {
    bool allOutside = true;
    for (const Vec3& v : b.vertices()) {
      if (f.plane.signedDistance(v) <= gap) {
        allOutside = false;
        break;
      }
    }
    if (allOutside) return true;
  }
  return false;
}

bool boundingSpheresOverlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  return (a.centroid() - b.centroid()).norm() < a.boundingRadius() + b.boundingRadius();
}

// ---------------------------------------------------------------------------------------------------------
// Pair scenes: two 18-plane grains A (seed 11) and B (seed 23), each randomly rotated, A at the origin.
enum class PairKind {
  SpheresApart,          // bounding spheres apart: the cheapest reject
  SeparatedByFacePlane,  // spheres overlap, a face plane of A or B has the other body wholly outside
  SeparatedEdgeEdge,  // spheres overlap, separated, but by no face plane of either body (the costly reject)
  Overlapping,        // a vertex of B pushed 0.01–0.1 R into A: a shallow contact of positive volume
};

struct PairScene {
  std::vector<ConvexPolyhedron> a, b;  // world-frame bodies, already transformed (one pair per index)
  std::size_t attempts = 0;            // candidates drawn to fill the scene (rejection sampling)
};

PairScene buildPairScene(PairKind kind) {
  const ConvexPolyhedron grainA = geo::shapes::randomGrain(grainParams(kGrainPlanes, kSeedA));
  const ConvexPolyhedron grainB = geo::shapes::randomGrain(grainParams(kGrainPlanes, kSeedB));
  Sampler rng(1000 + static_cast<std::uint64_t>(kind));
  PairScene scene;
  const std::size_t maxAttempts = 200 * kPairCount;
  while (scene.a.size() < kPairCount && scene.attempts < maxAttempts) {
    ++scene.attempts;
    const ConvexPolyhedron a = grainA.transformed(geo::Pose{Vec3::Zero(), rng.rotation()});
    const Quat qB = rng.rotation();
    const ConvexPolyhedron b0 = grainB.transformed(geo::Pose{Vec3::Zero(), qB});  // B's orientation, at 0
    Vec3 shift = Vec3::Zero();  // position of B's frame origin
    switch (kind) {
      case PairKind::SpheresApart: {
        const double distance = (a.boundingRadius() + b0.boundingRadius()) * rng.uniform(1.01, 1.5);
        shift = a.centroid() - b0.centroid() + distance * rng.unitVector();
        break;
      }
      case PairKind::SeparatedByFacePlane: {
        const double gap = rng.uniform(0.001, 0.05) * kRadius;
        if (scene.attempts % 2 == 0) {  // a face of A: B wholly on its outer side
          const geo::Plane& p = a.faces()[rng.index(a.faces().size())].plane;
          shift = (p.offset + support(b0, -p.normal) + gap) * p.normal;
        } else {  // a face of B: A wholly on its outer side
          const geo::Plane& p = b0.faces()[rng.index(b0.faces().size())].plane;
          shift = (-support(a, -p.normal) - p.offset - gap) * p.normal;
        }
        break;
      }
      case PairKind::SeparatedEdgeEdge: {
        const Vec3 u = rng.unitVector();  // a separating direction that is (generically) no face normal
        const double gap = rng.uniform(0.001, 0.05) * kRadius;
        shift = (support(a, u) + support(b0, -u) + gap) * u;
        break;
      }
      case PairKind::Overlapping: {
        const Vec3 u = rng.unitVector();
        const double delta = rng.uniform(0.01, 0.1) * kRadius;
        const Vec3 inside = (rayExit(a, Vec3::Zero(), u) - delta) * u;  // a point of A, delta inside along u
        shift = inside - supportVertex(b0, -u);                         // B's vertex facing A goes there
        break;
      }
    }
    ConvexPolyhedron b = grainB.transformed(geo::Pose{shift, qB});
    const bool spheres = boundingSpheresOverlap(a, b);
    const bool wanted = [&] {
      switch (kind) {
        case PairKind::SpheresApart:
          return !spheres;
        case PairKind::SeparatedByFacePlane:
          return spheres;
        case PairKind::SeparatedEdgeEdge:
          return spheres && !facePlaneSeparates(a, b, 0.0) && !facePlaneSeparates(b, a, 0.0);
        case PairKind::Overlapping:
          return true;
      }
      return false;
    }();
    if (!wanted) continue;
    scene.a.push_back(a);
    scene.b.push_back(std::move(b));
  }
  return scene;
}

const PairScene& pairScene(PairKind kind) {
  static std::map<PairKind, PairScene> cache;
  auto it = cache.find(kind);
  if (it == cache.end()) it = cache.emplace(kind, buildPairScene(kind)).first;
  return it->second;
}

void setCallRate(benchmark::State& state) {
  state.counters["calls/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// Fraction of drawn candidates that were of the wanted kind: how special the scene is (rejection sampling).
void setAcceptance(benchmark::State& state, const PairScene& scene) {
  state.counters["scene_acceptance"] =
      static_cast<double>(scene.a.size()) / static_cast<double>(scene.attempts);
}

/// geometry::overlap (Vo, Co, n_f, d) over one pair scene.
void BM_Overlap(benchmark::State& state, PairKind kind) {
  const PairScene& scene = pairScene(kind);
  if (scene.a.size() < kPairCount) {
    state.SkipWithError("could not draw enough pairs of this kind");
    return;
  }
  std::size_t i = 0;
  std::int64_t overlapping = 0;
  double depthSum = 0.0;
  for (auto _ : state) {
    geo::OverlapResult r = geo::overlap(scene.a[i], scene.b[i]);
    benchmark::DoNotOptimize(r);
    overlapping += r.overlapping ? 1 : 0;
    depthSum += r.depth;
    i = (i + 1 == kPairCount) ? 0 : i + 1;
  }
  setCallRate(state);
  const double n = static_cast<double>(state.iterations());
  state.counters["overlap_fraction"] = static_cast<double>(overlapping) / n;
  state.counters["mean_depth/R"] =
      overlapping > 0 ? depthSum / static_cast<double>(overlapping) / kRadius : 0.0;
  setAcceptance(state, scene);
}

/// geometry::intersection (the polyhedron A ∩ B itself) over one pair scene.
void BM_Intersection(benchmark::State& state, PairKind kind) {
  const PairScene& scene = pairScene(kind);
  if (scene.a.size() < kPairCount) {
    state.SkipWithError("could not draw enough pairs of this kind");
    return;
  }
  std::size_t i = 0;
  std::int64_t nonEmpty = 0, faces = 0;
  for (auto _ : state) {
    std::optional<ConvexPolyhedron> r = geo::intersection(scene.a[i], scene.b[i]);
    benchmark::DoNotOptimize(r);
    if (r) {
      ++nonEmpty;
      faces += static_cast<std::int64_t>(r->faces().size());
    }
    i = (i + 1 == kPairCount) ? 0 : i + 1;
  }
  setCallRate(state);
  state.counters["overlap_fraction"] =
      static_cast<double>(nonEmpty) / static_cast<double>(state.iterations());
  state.counters["mean_faces"] =
      nonEmpty > 0 ? static_cast<double>(faces) / static_cast<double>(nonEmpty) : 0.0;
  setAcceptance(state, scene);
}

BENCHMARK_CAPTURE(BM_Overlap, spheres_apart, PairKind::SpheresApart);
BENCHMARK_CAPTURE(BM_Overlap, separated_face_plane, PairKind::SeparatedByFacePlane);
BENCHMARK_CAPTURE(BM_Overlap, separated_edge_edge, PairKind::SeparatedEdgeEdge);
BENCHMARK_CAPTURE(BM_Overlap, overlapping, PairKind::Overlapping);
// Exactly one pass over the overlapping pairs: the instructions per call under valgrind --tool=callgrind
// (docs/benchmarks.md), repeatable where the timings are not.
BENCHMARK_CAPTURE(BM_Overlap, overlapping_one_pass, PairKind::Overlapping)->Iterations(kPairCount);
BENCHMARK_CAPTURE(BM_Intersection, spheres_apart, PairKind::SpheresApart);
BENCHMARK_CAPTURE(BM_Intersection, separated_face_plane, PairKind::SeparatedByFacePlane);
BENCHMARK_CAPTURE(BM_Intersection, separated_edge_edge, PairKind::SeparatedEdgeEdge);
BENCHMARK_CAPTURE(BM_Intersection, overlapping, PairKind::Overlapping);

/// Placing a body (what a DEM step does once per body before its contacts).
void BM_Transformed(benchmark::State& state) {
  const ConvexPolyhedron grain = geo::shapes::randomGrain(grainParams(kGrainPlanes, kSeedA));
  Sampler rng(7);
  std::vector<geo::Pose> poses(kPairCount);
  for (geo::Pose& p : poses) p = geo::Pose{rng.unitVector(), rng.rotation()};
  std::size_t i = 0;
  for (auto _ : state) {
    ConvexPolyhedron placed = grain.transformed(poses[i]);
    benchmark::DoNotOptimize(placed);
    i = (i + 1 == kPairCount) ? 0 : i + 1;
  }
  setCallRate(state);
}
BENCHMARK(BM_Transformed);

// ---------------------------------------------------------------------------------------------------------
// Closest-point scenes: the 18-plane grain A in its own frame; points along uniformly random rays from its
// centre, placed relative to where the ray leaves the body (t_exit): inside at f·t_exit, f in [0, 0.99]; on
// the surface at t_exit; near it at t_exit ± 1e-3 R; outside at t_exit + gap. The true distance of an outside
// point is at most `gap` (less where the ray leaves obliquely). A ray almost never hits an edge, so one more
// scene puts the points on the edges and vertices themselves (the on-feature branch of closestPoint).
enum class PointKind { Inside, OnSurface, OnEdgesAndVertices, NearSurface, Outside };

std::vector<Vec3> buildPoints(const ConvexPolyhedron& body, PointKind kind, double gap) {
  Sampler rng(2000 + static_cast<std::uint64_t>(kind) * 10 + static_cast<std::uint64_t>(gap * 1000.0));
  std::vector<Vec3> points;
  points.reserve(kPointCount);
  for (std::size_t k = 0; k < kPointCount; ++k) {
    const Vec3 u = rng.unitVector();
    const double t = rayExit(body, Vec3::Zero(), u);
    double s = t;
    switch (kind) {
      case PointKind::Inside:
        s = rng.uniform(0.0, 0.99) * t;
        break;
      case PointKind::OnSurface:
        s = t;
        break;
      case PointKind::OnEdgesAndVertices: {  // every other point a vertex, else a random point of an edge
        if (k % 2 == 0) {
          points.push_back(body.vertices()[rng.index(body.vertices().size())]);
        } else {
          const geo::Edge& e = body.edges()[rng.index(body.edges().size())];
          const Vec3& p0 = body.vertices()[e.vertices[0]];
          points.push_back(p0 + rng.uniform(0.05, 0.95) * (body.vertices()[e.vertices[1]] - p0));
        }
        continue;
      }
      case PointKind::NearSurface:
        s = t + rng.uniform(-1e-3, 1e-3) * kRadius;
        break;
      case PointKind::Outside:
        s = t + gap * kRadius;
        break;
    }
    points.push_back(s * u);
  }
  return points;
}

void BM_ClosestPoint(benchmark::State& state, PointKind kind, double gap) {
  const ConvexPolyhedron body = geo::shapes::randomGrain(grainParams(kGrainPlanes, kSeedA));
  const std::vector<Vec3> points = buildPoints(body, kind, gap);
  std::size_t i = 0;
  std::int64_t inside = 0;
  std::int64_t feature[3] = {0, 0, 0};
  double distanceSum = 0.0;
  for (auto _ : state) {
    geo::SurfacePoint sp = geo::closestPoint(body, points[i]);
    benchmark::DoNotOptimize(sp);
    inside += sp.signedDistance < 0.0 ? 1 : 0;
    ++feature[static_cast<int>(sp.feature)];
    distanceSum += sp.distance;
    i = (i + 1 == kPointCount) ? 0 : i + 1;
  }
  setCallRate(state);
  const double n = static_cast<double>(state.iterations());
  state.counters["inside_fraction"] = static_cast<double>(inside) / n;
  state.counters["face_fraction"] = static_cast<double>(feature[static_cast<int>(geo::Feature::Face)]) / n;
  state.counters["edge_fraction"] = static_cast<double>(feature[static_cast<int>(geo::Feature::Edge)]) / n;
  state.counters["vertex_fraction"] =
      static_cast<double>(feature[static_cast<int>(geo::Feature::Vertex)]) / n;
  state.counters["mean_distance/R"] = distanceSum / n / kRadius;
}

BENCHMARK_CAPTURE(BM_ClosestPoint, inside, PointKind::Inside, 0.0);
BENCHMARK_CAPTURE(BM_ClosestPoint, on_surface, PointKind::OnSurface, 0.0);
BENCHMARK_CAPTURE(BM_ClosestPoint, on_edges_and_vertices, PointKind::OnEdgesAndVertices, 0.0);
BENCHMARK_CAPTURE(BM_ClosestPoint, near_surface, PointKind::NearSurface, 0.0);
BENCHMARK_CAPTURE(BM_ClosestPoint, outside_gap_1pct, PointKind::Outside, 0.01);
BENCHMARK_CAPTURE(BM_ClosestPoint, outside_gap_10pct, PointKind::Outside, 0.1);
BENCHMARK_CAPTURE(BM_ClosestPoint, outside_gap_100pct, PointKind::Outside, 1.0);

// ---------------------------------------------------------------------------------------------------------
// Mass properties and construction: grains of N planes with seeds 1..16, N from the benchmark argument.
std::vector<ConvexPolyhedron> grains(int planes) {
  std::vector<ConvexPolyhedron> out;
  for (std::uint64_t seed = 1; seed <= kShapeCount; ++seed) {
    out.push_back(geo::shapes::randomGrain(grainParams(planes, seed)));
  }
  return out;
}

void setShapeCounters(benchmark::State& state, std::span<const ConvexPolyhedron> shapes) {
  double faces = 0.0, vertices = 0.0;
  for (const ConvexPolyhedron& s : shapes) {
    faces += static_cast<double>(s.faces().size());
    vertices += static_cast<double>(s.vertices().size());
  }
  state.counters["mean_faces"] = faces / static_cast<double>(shapes.size());
  state.counters["mean_vertices"] = vertices / static_cast<double>(shapes.size());
}

void BM_MassProperties(benchmark::State& state) {
  const std::vector<ConvexPolyhedron> shapes = grains(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    geo::MassProperties mp = geo::massProperties(shapes[i], 2500.0);
    benchmark::DoNotOptimize(mp);
    i = (i + 1 == shapes.size()) ? 0 : i + 1;
  }
  setCallRate(state);
  setShapeCounters(state, shapes);
}
BENCHMARK(BM_MassProperties)->ArgName("planes")->Arg(18)->Arg(30);

void BM_VolumeAndCentroid(benchmark::State& state) {
  const std::vector<ConvexPolyhedron> shapes = grains(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    geo::VolumeCentroid vc = geo::volumeAndCentroid(shapes[i]);
    benchmark::DoNotOptimize(vc);
    i = (i + 1 == shapes.size()) ? 0 : i + 1;
  }
  setCallRate(state);
  setShapeCounters(state, shapes);
}
BENCHMARK(BM_VolumeAndCentroid)->ArgName("planes")->Arg(18)->Arg(30);

/// ConvexPolyhedron::fromPlanes on the random grains' plane sets (some planes turn out redundant).
void BM_FromPlanes(benchmark::State& state) {
  const int planes = static_cast<int>(state.range(0));
  std::vector<std::vector<geo::Plane>> sets;
  for (std::uint64_t seed = 1; seed <= kShapeCount; ++seed) {
    sets.push_back(geo::shapes::randomGrainPlanes(grainParams(planes, seed)));
  }
  std::size_t i = 0;
  double faces = 0.0;
  for (auto _ : state) {
    ConvexPolyhedron p = ConvexPolyhedron::fromPlanes(sets[i], "benchmark grain");
    benchmark::DoNotOptimize(p);
    faces += static_cast<double>(p.faces().size());
    i = (i + 1 == sets.size()) ? 0 : i + 1;
  }
  setCallRate(state);
  const double n = static_cast<double>(state.iterations());
  state.counters["planes/s"] = benchmark::Counter(n * planes, benchmark::Counter::kIsRate);
  state.counters["kept_fraction"] = faces / n / planes;
}
BENCHMARK(BM_FromPlanes)->ArgName("planes")->Arg(8)->Arg(18)->Arg(30)->Arg(80);

/// fromPlanes on a geodesic sphere's planes, where no plane is redundant (80 = level 1, 320 = level 2).
void BM_FromPlanesGeodesic(benchmark::State& state) {
  const int level = static_cast<int>(state.range(0));
  std::vector<geo::Plane> planes;
  const ConvexPolyhedron sphere = geo::shapes::geodesicSphere(kRadius, level);
  for (const geo::Face& f : sphere.faces()) planes.push_back(f.plane);
  for (auto _ : state) {
    ConvexPolyhedron p = ConvexPolyhedron::fromPlanes(planes, "benchmark geodesic sphere");
    benchmark::DoNotOptimize(p);
  }
  setCallRate(state);
  state.counters["planes"] = static_cast<double>(planes.size());
}
BENCHMARK(BM_FromPlanesGeodesic)->ArgName("level")->Arg(1)->Arg(2);

}  // namespace
}  // namespace demsph::benchmarks

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext(
      "demsph_scene", "random grains radius 1, minRatio 0.7; pairs: 18 planes, seeds 11 and 23, 256 poses");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
