// DEM broad phase: which pairs of bodies may touch, from their bounding spheres (the paper's spherical
// dummies, Nassauer, Liedke & Kuna 2016, §2), in a uniform cell grid, periodic in any subset of axes (minimum
// image: a body meets one image of each other body, so a periodic length must exceed the largest sum of two
// bounding diameters; the scene checks it). candidatePairsBruteForce is the all-pairs oracle: both return the
// same sorted list (verification/dem/broad_phase_test.cpp).
//
// Cell size: twice the largest radius among the "regular" bodies; a body whose radius exceeds
// kLargeBodyFactor × the median radius (a wall, a plate) is "large" and tested against every body directly,
// so one big body does not turn the grid into a single cell. Pairs of two immobile bodies (fixed or
// prescribed) are never candidates: only the mobile bodies search (none: no search at all; up to
// kDirectMobile of them: against every body directly), so immobile walls of many tiles cost a grid entry
// each, not a search. The grid's queries run in parallel (OpenMP), each into its own list; the sorted result
// does not depend on the thread count.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "geometry/types.hpp"

namespace demsph::dem {

using geometry::Vec3;

struct BoundingSphere {
  Vec3 centre = Vec3::Zero();  ///< [m]
  double radius = 0.0;         ///< [m]
  bool mobile = true;          ///< false for fixed and prescribed bodies
};

/// The periodic box; axes that are not periodic are unbounded for the broad phase.
struct PeriodicBox {
  Vec3 lo = Vec3::Zero();  ///< [m]
  Vec3 hi = Vec3::Zero();  ///< [m]
  std::array<bool, 3> periodic{false, false, false};

  /// The minimum-image displacement from a to b [m].
  Vec3 minimumImage(const Vec3& a, const Vec3& b) const;
  /// x wrapped into [lo, hi) along the periodic axes.
  Vec3 wrap(const Vec3& x) const;
};

/// A candidate pair a < b: body b is met at its position + shift (a periodic image; zero otherwise).
struct CandidatePair {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  Vec3 shift = Vec3::Zero();  ///< [m]
  friend bool operator==(const CandidatePair&, const CandidatePair&) = default;
};

/// A body whose radius exceeds this multiple of the median radius is tested against all bodies [-].
inline constexpr double kLargeBodyFactor = 4.0;
/// Up to this many mobile bodies are tested against every body directly, without the grid [-].
inline constexpr std::size_t kDirectMobile = 8;

/// Pairs with |c_b + shift − c_a| < r_a + r_b and at least one mobile body, sorted by (a, b).
std::vector<CandidatePair> candidatePairs(std::span<const BoundingSphere> spheres, const PeriodicBox& box);

/// The broad phase's scratch lists, kept between calls (their contents mean nothing from one call to the
/// next).
struct BroadPhaseScratch {
  std::vector<std::uint32_t> mobile, regular, large, queries;
  std::vector<double> radii;
  std::vector<std::pair<long, std::uint32_t>> occupied;
  std::vector<std::vector<CandidatePair>> found;  ///< per query (at least as many as queries)
};

/// The same list into `out` (replaced), with the caller's scratch: no allocation once both have grown to the
/// scene's sizes (the DEM searches every step).
void candidatePairs(std::span<const BoundingSphere> spheres, const PeriodicBox& box,
                    std::vector<CandidatePair>& out, BroadPhaseScratch& scratch);

/// Whether the spheres i and j are a candidate pair now (at least one mobile, overlapping at the minimum
/// image); if so the pair (a < b, with its shift) is appended to `out`: the one pair test of every search.
bool testCandidate(std::span<const BoundingSphere> spheres, const PeriodicBox& box, std::uint32_t i,
                   std::uint32_t j, std::vector<CandidatePair>& out);

/// The candidate pairs of a scene whose spheres move a little per call (a DEM step), through a Verlet list:
/// the pairs within r_a + r_b + skin (candidatePairs on the spheres grown by skin/2), listed again only when
/// a sphere's centre has moved more than skin/2 (minimum image) since the last listing; every call tests the
/// listed pairs against the spheres as they are (testCandidate). So the result is candidatePairs', pair for
/// pair and bit for bit (the same test on the same numbers, in the same sorted order): a pair that overlaps
/// now was within r_a + r_b + skin at the listing, as neither sphere moved more than skin/2 since (the
/// minimum-image distance obeys the triangle inequality). The spheres' radii and mobility must not change.
class VerletPairs {
 public:
  /// The pairs of `spheres` now into `out` (replaced), sorted by (a, b).
  void find(std::span<const BoundingSphere> spheres, const PeriodicBox& box, std::vector<CandidatePair>& out);
  std::uint64_t listings() const { return listings_; }

 private:
  std::vector<BoundingSphere> grown_;
  std::vector<Vec3> anchor_;  ///< the centres at the last listing [m]
  std::vector<CandidatePair> near_;
  BroadPhaseScratch scratch_;
  double skin_ = 0.0;  ///< [m]
  std::uint64_t listings_ = 0;
};

/// The Verlet list's skin: this × the median radius [-].
inline constexpr double kVerletSkin = 0.2;

/// The same by testing every pair (the oracle).
std::vector<CandidatePair> candidatePairsBruteForce(std::span<const BoundingSphere> spheres,
                                                    const PeriodicBox& box);

}  // namespace demsph::dem
