// "Geometry without allocation" (issue 17): once warm, the exact overlap of two grains, the closest-point
// search and a whole DEM step allocate nothing on the heap. alloc_counter.cpp replaces this executable's
// operator new, so every allocation through it (std containers, thread_local scratch growing) is counted; the
// expected count is zero, which does not depend on the code. The workspace must not change a result either: a
// warm call gives the same bits as a call with a fresh workspace.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "dem/dem_scenes.hpp"
#include "geometry/closest_point.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/overlap.hpp"
#include "kernels/registry.hpp"
#include "run/alloc_counter.hpp"
#include "sph/parallel.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace k = demsph::kernels;
using g::Vec3;

constexpr double kR = 5e-3;  // largest plane distance of the grains [m]

g::ConvexPolyhedron grain(std::uint64_t seed) {
  return g::shapes::randomGrain({18, seed, kR, 0.7});
}

/// The same bits (memcmp of the doubles: -0.0 and NaN patterns count too).
bool sameBits(const g::OverlapResult& x, const g::OverlapResult& y) {
  auto same = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  return x.overlapping == y.overlapping && x.normalFromFaces == y.normalFromFaces &&
         same(x.volume, y.volume) && same(x.depth, y.depth) &&
         std::memcmp(x.centroid.data(), y.centroid.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(x.normal.data(), y.normal.data(), 3 * sizeof(double)) == 0;
}

/// Pairs of 18-plane grains whose shape-frame origins are 1.3 R apart: their inscribed balls (radius ≥ 0.7 R
/// about that origin) overlap, so every pair has an overlap of positive volume.
std::vector<std::pair<g::ConvexPolyhedron, g::ConvexPolyhedron>> overlappingPairs(int count) {
  Rng rng(2718);
  std::vector<std::pair<g::ConvexPolyhedron, g::ConvexPolyhedron>> pairs;
  for (int i = 0; i < count; ++i) {
    const g::ConvexPolyhedron a =
        grain(std::uint64_t(11 + i)).transformed(g::Pose{Vec3::Zero(), rng.rotation()});
    const Vec3 at = 1.3 * kR * rng.unitVector();
    pairs.emplace_back(a, grain(std::uint64_t(23 + i)).transformed(g::Pose{at, rng.rotation()}));
  }
  return pairs;
}

TEST(Allocation, AWarmOverlapOfTwoGrainsAllocatesNothing) {
  const auto pairs = overlappingPairs(32);
  for (const auto& [a, b] : pairs) (void)g::overlap(a, b);  // warm this thread's workspace
  std::vector<g::OverlapResult> warm(pairs.size());
  const HeapStats heap = measureHeap([&] {
    for (std::size_t i = 0; i < pairs.size(); ++i) warm[i] = g::overlap(pairs[i].first, pairs[i].second);
  });
  EXPECT_EQ(heap.allocations, 0u) << "allocations in " << pairs.size() << " warm overlap calls";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_TRUE(warm[i].overlapping) << "pair " << i;
    g::OverlapWorkspace fresh;  // a fresh workspace: the result must not depend on what the last call left
    EXPECT_TRUE(sameBits(warm[i], g::overlap(pairs[i].first, pairs[i].second, fresh))) << "pair " << i;
  }
}

TEST(Allocation, AWarmOverlapWithTheCallersWorkspaceAllocatesNothing) {
  const auto pairs = overlappingPairs(8);
  g::OverlapWorkspace workspace;
  for (const auto& [a, b] : pairs) (void)g::overlap(a, b, workspace);
  const HeapStats heap = measureHeap([&] {
    for (const auto& [a, b] : pairs) EXPECT_TRUE(g::overlap(a, b, workspace).overlapping);
  });
  EXPECT_EQ(heap.allocations, 0u);
}

TEST(Allocation, AWarmClosestPointAllocatesNothingOnABodyOfManyFaces) {
  // 320 faces: beyond closestPoint's stack buffer of 64 plane distances.
  const g::ConvexPolyhedron sphere = g::shapes::geodesicSphere(kR, 2);
  ASSERT_GT(sphere.faces().size(), 64u);
  const Vec3 x(2 * kR, 0.3 * kR, -0.1 * kR);
  (void)g::closestPoint(sphere, x);
  double distance = 0.0;
  const HeapStats heap = measureHeap([&] { distance = g::closestPoint(sphere, x).distance; });
  EXPECT_EQ(heap.allocations, 0u);
  // The body lies between its inscribed ball (radius: the smallest face-plane distance) and its
  // circumscribed ball (the farthest vertex), both about the origin: x outside both is |x| − r_out to
  // |x| − r_in from the surface.
  double inscribed = std::numeric_limits<double>::infinity(), circumscribed = 0.0;
  for (const g::Face& f : sphere.faces()) inscribed = std::min(inscribed, f.plane.offset);
  for (const Vec3& v : sphere.vertices()) circumscribed = std::max(circumscribed, v.norm());
  ASSERT_GT(x.norm(), circumscribed);
  EXPECT_GE(distance, x.norm() - circumscribed);
  EXPECT_LE(distance, x.norm() - inscribed);
}

using Solver = dem::DemSolver<k::HalfspaceOverlap, k::GeneralizedHertz, k::SmoothedCoulomb>;

/// Allocations of `steps` warm steps (after `warmup` steps) on one thread, and the contacts of the last.
std::pair<std::size_t, std::size_t> warmStepAllocations(Solver& solver, double dt, int warmup, int steps) {
  const sph::ScopedThreads serial(1);
  for (int i = 0; i < warmup; ++i) solver.step(dt);
  const HeapStats heap = measureHeap([&] {
    for (int i = 0; i < steps; ++i) solver.step(dt);
  });
  return {heap.allocations, solver.contacts().size()};
}

const k::Material kGrainMaterial{1e6, 0.3, 2.0, 0.5};

/// Three grains pressed 0.02 R into a fixed floor (the broad phase's direct path: few mobile bodies).
TEST(Allocation, AWarmDemStepOfThreeGrainsOnAFloorAllocatesNothing) {
  Rng rng(161);
  std::vector<dem::DemBody> bodies;
  bodies.push_back(makeFloor(Vec3(20 * kR, 20 * kR, 2 * kR), 0.0, kGrainMaterial));
  for (int i = 0; i < 3; ++i) {
    const g::ConvexPolyhedron shape = grain(std::uint64_t(40 + i));
    const g::Quat q = rng.rotation();
    double lowest = 0.0;  // the lowest vertex of the turned shape, relative to its frame origin [m]
    for (const Vec3& v : shape.vertices()) lowest = std::min(lowest, (q * v).z());
    const Vec3 at(3.0 * kR * (i - 1), 0.0, -lowest - 0.02 * kR);
    bodies.push_back(makeBody("grain", shape, 2500, g::Pose{at, q}, kGrainMaterial));
  }
  dem::DemParams params;
  params.gravity = Vec3(0, 0, -9.81);
  Solver solver(std::move(bodies), params);
  const auto [allocations, contacts] = warmStepAllocations(solver, 1e-7, 3, 5);
  EXPECT_EQ(allocations, 0u) << "allocations in 5 warm DEM steps";
  EXPECT_EQ(contacts, 3u);  // each grain on the floor (3 R apart, the grains' bounding spheres do not meet)
}

/// Twelve grains in a periodic chain, shape-frame origins 1.3 R apart (inscribed balls overlap): the broad
/// phase's grid, the periodic image of the last grain meeting the first.
TEST(Allocation, AWarmDemStepOfAPeriodicChainOfTwelveGrainsAllocatesNothing) {
  constexpr int kCount = 12;
  Rng rng(162);
  std::vector<dem::DemBody> bodies;
  for (int i = 0; i < kCount; ++i)
    bodies.push_back(makeBody("grain", grain(std::uint64_t(60 + i)), 2500,
                              g::Pose{Vec3(1.3 * kR * (i + 0.5), 0, 0), rng.rotation()}, kGrainMaterial));
  dem::DemParams params;
  params.box.lo = Vec3(0, -10 * kR, -10 * kR);
  params.box.hi = Vec3(1.3 * kR * kCount, 10 * kR, 10 * kR);
  params.box.periodic = {true, false, false};
  Solver solver(std::move(bodies), params);
  const auto [allocations, contacts] = warmStepAllocations(solver, 1e-7, 3, 5);
  EXPECT_EQ(allocations, 0u) << "allocations in 5 warm DEM steps";
  EXPECT_GE(contacts, std::size_t(kCount));  // every neighbour pair, the periodic one included
}

}  // namespace
}  // namespace demsph::verification
