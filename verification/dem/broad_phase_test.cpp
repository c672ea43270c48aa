// The DEM broad phase (reference/dem/broad_phase.hpp) against its brute-force oracle: the cell-grid search
// returns exactly the all-pairs list (same pairs, same periodic shifts, same order) for random spheres of
// mixed sizes with a few large bodies, in open space and in boxes periodic along any subset of axes, and for
// a lattice of spheres that just touch. The samples must be representative: many candidate pairs, some across
// periodic boundaries, some involving large bodies.
#include "dem/broad_phase.hpp"

#include <gtest/gtest.h>

#include "geometry/geometry_oracles.hpp"

namespace demsph::verification {
namespace {

using dem::BoundingSphere;
using dem::CandidatePair;
using dem::PeriodicBox;
using geometry::Vec3;

void expectSameLists(const std::vector<CandidatePair>& fast, const std::vector<CandidatePair>& oracle) {
  ASSERT_EQ(fast.size(), oracle.size());
  for (std::size_t i = 0; i < fast.size(); ++i) {
    EXPECT_EQ(fast[i].a, oracle[i].a) << "pair " << i;
    EXPECT_EQ(fast[i].b, oracle[i].b) << "pair " << i;
    EXPECT_EQ(fast[i].shift, oracle[i].shift) << "pair " << i;
  }
}

TEST(DemBroadPhase, CellGridMatchesAllPairsForRandomSpheresInEveryPeriodicity) {
  Rng rng(777);
  const PeriodicBox base{Vec3(-1, -2, 0), Vec3(3, 2, 2), {false, false, false}};
  std::size_t totalPairs = 0, shifted = 0, withLarge = 0;
  for (int mask = 0; mask < 8; ++mask) {
    PeriodicBox box = base;
    for (int k = 0; k < 3; ++k) box.periodic[k] = (mask >> k) & 1;
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<BoundingSphere> s;
      for (int i = 0; i < 400; ++i)
        s.push_back({rng.inBox(box.lo, box.hi), rng.uniform(0.02, 0.12), rng.uniform() < 0.8});
      // Large bodies (walls): radius above 4 × the median, some immobile.
      for (int i = 0; i < 3; ++i) s.push_back({rng.inBox(box.lo, box.hi), rng.uniform(0.5, 0.9), i == 0});
      const auto fast = dem::candidatePairs(s, box);
      const auto oracle = dem::candidatePairsBruteForce(s, box);
      expectSameLists(fast, oracle);
      totalPairs += oracle.size();
      for (const CandidatePair& p : oracle) {
        shifted += p.shift.squaredNorm() > 0.0;
        withLarge += s[p.a].radius > 0.4 || s[p.b].radius > 0.4;
        EXPECT_TRUE(s[p.a].mobile || s[p.b].mobile);  // two immobile bodies never pair
      }
    }
  }
  EXPECT_GT(totalPairs, 3000u);
  EXPECT_GT(shifted, 100u);
  EXPECT_GT(withLarge, 300u);
}

TEST(DemBroadPhase, AFewMobileBodiesAmongManyImmobileOnesMatchAllPairs) {
  // A wall of 20 × 20 immobile tiles (touching spheres of a 1-pitch lattice) and up to kDirectMobile + 4
  // mobile grains over and in it, periodic along x and z: the direct search (<= kDirectMobile mobile) and the
  // grid (more) both give the oracle's list; without a mobile body, no candidates at all.
  Rng rng(4242);
  const PeriodicBox box{Vec3(0, -2, 0), Vec3(20, 4, 20), {true, false, true}};
  std::vector<BoundingSphere> wall;
  for (int x = 0; x < 20; ++x)
    for (int z = 0; z < 20; ++z) wall.push_back({Vec3(x + 0.5, -0.5, z + 0.5), 0.87, false});
  EXPECT_TRUE(dem::candidatePairs(wall, box).empty());
  EXPECT_TRUE(dem::candidatePairsBruteForce(wall, box).empty());
  std::size_t total = 0, shifted = 0;
  for (std::size_t mobile : {std::size_t(1), dem::kDirectMobile, dem::kDirectMobile + 4}) {
    std::vector<BoundingSphere> s = wall;
    for (std::size_t i = 0; i < mobile; ++i) {
      // The first grain across the periodic x face, the others anywhere over the wall; at random places in
      // the list, so that the pairs' index order mixes mobile and immobile bodies.
      const Vec3 c =
          i == 0 ? Vec3(0.3, 0.4, rng.uniform(0.0, 20.0)) : rng.inBox(Vec3(0, -0.5, 0), Vec3(20, 1.5, 20));
      s.insert(s.begin() + std::ptrdiff_t(rng.uniform(0.0, double(s.size()))),
               {c, rng.uniform(0.8, 1.6), true});
    }
    const auto oracle = dem::candidatePairsBruteForce(s, box);
    expectSameLists(dem::candidatePairs(s, box), oracle);
    total += oracle.size();
    for (const CandidatePair& p : oracle) shifted += p.shift.squaredNorm() > 0.0;
  }
  EXPECT_GT(total, 50u);   // each grain meets several tiles
  EXPECT_GT(shifted, 2u);  // the one at the face meets tiles across it
}

TEST(DemBroadPhase, LatticeOfTouchingSpheresGivesOnlyTheOverlappingNeighbours) {
  // Spheres of radius 0.5·1.001 on a unit cubic lattice, fully periodic 6³: each overlaps exactly its 6 face
  // neighbours (distance 1 < 1.001; the next shell at √2 does not), so 6³·6/2 = 648 pairs, and the grid
  // agrees.
  std::vector<BoundingSphere> s;
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x) s.push_back({Vec3(x + 0.5, y + 0.5, z + 0.5), 0.5005, true});
  const PeriodicBox box{Vec3::Zero(), Vec3::Constant(6.0), {true, true, true}};
  const auto fast = dem::candidatePairs(s, box);
  EXPECT_EQ(fast.size(), 648u);
  expectSameLists(fast, dem::candidatePairsBruteForce(s, box));
}

TEST(DemBroadPhase, WrapAndMinimumImageFollowThePeriodicAxesOnly) {
  const PeriodicBox box{Vec3(0, 0, 0), Vec3(2, 4, 8), {true, false, true}};
  const Vec3 w = box.wrap(Vec3(-0.5, 9.0, 17.0));
  EXPECT_NEAR(w.x(), 1.5, 1e-15);
  EXPECT_EQ(w.y(), 9.0);  // open axis: untouched
  EXPECT_NEAR(w.z(), 1.0, 1e-15);
  const Vec3 d = box.minimumImage(Vec3(0.1, 0.1, 0.1), Vec3(1.9, 3.9, 7.9));
  EXPECT_NEAR(d.x(), -0.2, 1e-15);
  EXPECT_NEAR(d.y(), 3.8, 1e-15);
  EXPECT_NEAR(d.z(), -0.2, 1e-15);
}

// The Verlet list (VerletPairs) against the oracle at every one of 400 small moves of random spheres in a box
// periodic along x and z (the mobile ones drifting at random velocities, across the periodic faces; the
// immobile ones still): the same pairs and shifts, bit for bit, while it lists again only now and then (the
// moves are ~1/20 of its skin: far fewer listings than calls, or it would save nothing).
TEST(DemBroadPhase, TheVerletListMatchesAllPairsAtEveryStepOfAMotion) {
  Rng rng(4242);
  const PeriodicBox box{Vec3(0, 0, 0), Vec3(4, 2, 4), {true, false, true}};
  std::vector<BoundingSphere> s;
  std::vector<Vec3> v;
  for (int i = 0; i < 300; ++i) {
    const bool mobile = rng.uniform() < 0.3;
    s.push_back({rng.inBox(box.lo, box.hi), rng.uniform(0.05, 0.15), mobile});
    v.push_back(mobile ? Vec3(rng.inBox(Vec3(-1, -1, -1), Vec3(1, 1, 1)) * 0.0005) : Vec3::Zero());
  }
  dem::VerletPairs verlet;
  std::vector<CandidatePair> fast;
  std::size_t pairs = 0;
  for (int step = 0; step < 400; ++step) {
    for (std::size_t i = 0; i < s.size(); ++i) s[i].centre = box.wrap(Vec3(s[i].centre + v[i]));
    verlet.find(s, box, fast);
    const auto oracle = dem::candidatePairsBruteForce(s, box);
    expectSameLists(fast, oracle);
    pairs += oracle.size();
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(pairs, 400u * 20u);  // representative: tens of pairs per step
  EXPECT_GT(verlet.listings(), 1u);
  EXPECT_LT(verlet.listings(), 100u);
}

}  // namespace
}  // namespace demsph::verification
