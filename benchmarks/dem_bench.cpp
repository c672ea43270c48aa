// Benchmarks of the DEM (reference/dem, kernels/detectors, kernels/contact): the narrow-phase cost per pair
// of each contact detector on 18-plane random grains (Nassauer, Liedke & Kuna 2016, §2), for overlapping
// pairs and for separated pairs whose bounding spheres overlap (what the broad phase hands over); and a bed
// of 1000 grains stepped by DemSolver: body-steps/s and contacts/s. Scenes are built once from fixed seeds
// outside the timed loops. Results and how to read them: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dem/dem_scenes.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/overlap.hpp"
#include "kernels/registry.hpp"

namespace demsph::benchmarks {
namespace {

namespace g = demsph::geometry;
namespace k = demsph::kernels;
using g::Vec3;
using verification::Rng;

struct PairScene {
  std::vector<g::ConvexPolyhedron> a, b;
};

/// 256 placements of two 18-plane grains (radius 1) whose bounding spheres overlap; `overlapping` selects
/// those whose exact overlap has volume, or those that the exact overlap finds separated.
const PairScene& pairScene(bool overlapping) {
  static PairScene scenes[2];
  PairScene& s = scenes[overlapping];
  if (!s.a.empty()) return s;
  const g::ConvexPolyhedron A = g::shapes::randomGrain({18, 11, 1.0, 0.7});
  const g::ConvexPolyhedron B = g::shapes::randomGrain({18, 23, 1.0, 0.7});
  Rng rng(overlapping ? 5 : 6);
  while (s.a.size() < 256) {
    const g::ConvexPolyhedron a = A.transformed(g::Pose{Vec3::Zero(), rng.rotation()});
    const g::ConvexPolyhedron b =
        B.transformed(g::Pose{rng.uniform(1.3, 2.4) * rng.unitVector(), rng.rotation()});
    if ((a.centroid() - b.centroid()).norm() >= a.boundingRadius() + b.boundingRadius()) continue;
    if (g::overlap(a, b).overlapping != overlapping) continue;
    s.a.push_back(a);
    s.b.push_back(b);
  }
  return s;
}

template <class Detector>
void BM_Detect(benchmark::State& state) {
  const PairScene& s = pairScene(state.range(0) == 1);
  std::size_t i = 0, touching = 0, calls = 0;
  for (auto _ : state) {
    const k::ContactGeometry cg = Detector::detect(s.a[i], s.b[i]);
    benchmark::DoNotOptimize(cg);
    touching += cg.touching;
    ++calls;
    i = (i + 1) % s.a.size();
  }
  state.counters["pairs/s"] = benchmark::Counter(double(calls), benchmark::Counter::kIsRate);
  state.counters["touching"] = double(touching) / double(calls);
  // Accuracy beside the cost: the generalised Hertz force (E* = 1, no damping) from this detector against the
  // exact overlap's: the median of |F/F_exact − 1| over the overlapping scene's pairs (0 for the exact
  // detector; the median, because shallow exact overlaps make the mean meaningless).
  if (state.range(0) == 1) {
    const k::GeneralizedHertz::Params p{1.0, 0.0};
    std::vector<double> err;
    for (std::size_t j = 0; j < s.a.size(); ++j) {
      const double exact = k::GeneralizedHertz::force(p, k::HalfspaceOverlap::detect(s.a[j], s.b[j]), 0.0);
      err.push_back(
          std::abs(k::GeneralizedHertz::force(p, Detector::detect(s.a[j], s.b[j]), 0.0) / exact - 1.0));
    }
    std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
    state.counters["force_err_median"] = err[err.size() / 2];
  }
}

/// n³ grains (radius 1 mm) on a lattice of pitch 1.8 mm in a periodic box, random orientations and speeds of
/// 0.1 m/s: a dense bed with ~3 exact contacts per grain.
template <class Detector>
dem::DemSolver<Detector, k::GeneralizedHertz, k::SmoothedCoulomb> makeBed(int n) {
  Rng rng(2027);
  const double R = 1e-3, pitch = 1.8e-3;
  const k::Material m{1e8, 0.3, 0.1, 0.5};
  std::vector<dem::DemBody> bodies;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const g::ConvexPolyhedron shape =
            g::shapes::randomGrain({18, std::uint64_t(1000 + bodies.size()), R, 0.7});
        bodies.push_back(verification::makeBody(
            "grain", shape, 2500, g::Pose{pitch * Vec3(x + 0.5, y + 0.5, z + 0.5), rng.rotation()}, m));
        bodies.back().body.v = 0.1 * rng.unitVector();
      }
  dem::DemParams p;
  p.box = dem::PeriodicBox{Vec3::Zero(), Vec3::Constant(n * pitch), {true, true, true}};
  return dem::DemSolver<Detector, k::GeneralizedHertz, k::SmoothedCoulomb>(std::move(bodies), p);
}

template <class Detector>
void BM_DemBed(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto solver = makeBed<Detector>(n);
  // A full step (kick, drift, re-placing every body, broad phase, contacts, kick) with dt = 0: the bed stays
  // as built, so every detector and every repetition times the same configuration (with dt > 0 the
  // approximate detectors' stiffer contacts make the bed evolve differently, and the bounding-sphere one
  // blows it apart).
  std::size_t steps = 0, contacts = 0;
  for (auto _ : state) {
    solver.step(0.0);
    ++steps;
    contacts += solver.contacts().size();
  }
  const double bodies = double(n) * n * n;
  state.counters["body-steps/s"] = benchmark::Counter(bodies * double(steps), benchmark::Counter::kIsRate);
  state.counters["contacts/s"] = benchmark::Counter(double(contacts), benchmark::Counter::kIsRate);
  state.counters["contacts/body"] = double(contacts) / (double(steps) * bodies);
}

// One row per detector of the registry (kernels::ContactDetectors), named by its JSON name, registered before
// main runs: BM_Detect<name>/overlapping:1|0 and BM_DemBed<name>/n:4|10.
const bool kRegistered = [] {
  boost::mp11::mp_for_each<boost::mp11::mp_transform<boost::mp11::mp_identity, k::ContactDetectors>>(
      [](auto tag) {
        using Detector = typename decltype(tag)::type;
        const std::string args = "<" + std::string(k::nameOf<Detector>()) + ">";
        benchmark::RegisterBenchmark(("BM_Detect" + args).c_str(), &BM_Detect<Detector>)
            ->ArgName("overlapping")
            ->Arg(1)
            ->Arg(0);
        benchmark::RegisterBenchmark(("BM_DemBed" + args).c_str(), &BM_DemBed<Detector>)
            ->ArgName("n")
            ->Arg(4)
            ->Arg(10)
            ->Unit(benchmark::kMillisecond);
      });
  return true;
}();

}  // namespace
}  // namespace demsph::benchmarks

BENCHMARK_MAIN();
