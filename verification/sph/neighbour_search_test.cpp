// The SPH neighbour search (reference/sph/neighbour_search.hpp) against its brute-force oracle, pair for
// pair. Contract (from the header): CellList::forEachPair visits every unordered pair {i, j}, i != j, with
// |d| < cutoff exactly once, as f(i, j, d, r2) with d = minimumImage(x_i − x_j) and r2 = |d|², in any order;
// periodic axes of length >= 3 cutoffs, shorter ones make build() throw std::invalid_argument naming the
// axis; along open axes particles may lie outside the box. The tests hold for any correct implementation of
// that contract:
//   * the same set of unordered pairs as forEachPairBruteForce, none twice, none with i = j (for each stencil
//     reach 1, 2, 3 when CellList::build takes one: cells of cutoff/reach, a stencil of reach cells);
//   * the same d (sign-flipped when the cell list reports (j, i)) and r2, to round-off (8 ε of the coordinate
//     scale); only a pair whose r2 lies within that round-off of cutoff² may be found by one and not the
//     other;
//   * on: seeded random positions in boxes periodic in each of the 8 subsets of axes, three cutoffs each,
//   with the
//     pair count checked against its expectation (so the sample is representative); simple cubic lattices at
//     h = 1.5 l, cutoff 2h just below and just above the 3 l shell (92 and 122 neighbours per particle), and
//     exactly on it (integer arithmetic: the strict < is checked); particles outside open boxes (clamped into
//     edge cells, including a far cluster); unwrapped positions along periodic axes (the minimum-image
//     fallback of neighbour_search_impl.hpp); boxes of exactly 3 cells along periodic axes; open axes of 1
//     and 2 cells; coincident particles; reuse of one CellList; the exception for short periodic axes.
// Typed over kernels::Scalars (double, float). The suite CellListMatchesBruteForceSlow (label `slow`,
// verification/slow_mode.hpp) repeats the sampled tests with 8× the particles (3200 random ones: 64× the
// brute-force work), larger lattices with every offset and side of the shell.
// The default sizes keep a Debug+ASan run, where the O(N²) oracle costs ~2 µs a pair, within half a minute.
#include "sph/neighbour_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <boost/mp11.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/registry.hpp"
#include "slow_mode.hpp"
#include "sph/domain.hpp"

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
namespace mp = boost::mp11;
using sph::CellList;
using sph::Domain;

/// The number of particles relative to the default test: 8 in the slow one.
int scale() {
  return slowRun() ? 8 : 1;
}

template <class Real>
using Vec = sph::Vec3T<Real>;
template <class Real>
using Positions = std::vector<Vec<Real>>;

/// One visited pair, stored as (min, max) with d oriented as x_min − x_max.
template <class Real>
struct Visit {
  std::size_t i, j;
  Vec<Real> d;
  Real r2;
};

/// The outcome of comparing the cell list with the oracle (over every stencil reach the cell list offers: the
/// counters add up over the reaches, the pair counts are those of reach 1).
struct Comparison {
  std::size_t oraclePairs = 0, cellPairs = 0, reaches = 0;
  std::size_t selfVisits = 0, duplicates = 0, missing = 0, extra = 0, borderline = 0;
  std::size_t badSeparation = 0, badDistance = 0;
  double worstSeparation = 0, worstDistance = 0;  // [m], [m²]
  std::string failedReaches;                      // the reaches with a duplicate, missing or extra pair
};

std::array<bool, 3> periodicAxes(int mask) {
  return {bool(mask & 1), bool(mask & 2), bool(mask & 4)};
}
std::string describe(const Domain& d) {
  std::string s = "periodic ";
  for (int k = 0; k < 3; ++k) s += d.periodic[k] ? "xyz"[k] : '-';
  return s;
}

template <class Real>
void sortByKey(std::vector<Visit<Real>>& v) {
  std::sort(v.begin(), v.end(),
            [](const Visit<Real>& a, const Visit<Real>& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
}

/// CellList::build(x, domain, cutoff, reach) with cells of cutoff/reach and a stencil of `reach` cells
/// (neighbour_search.hpp): when the implementation offers it, reaches 1, 2 and 3 are each compared with the
/// oracle; otherwise the plain build(x, domain, cutoff).
template <class Real>
constexpr bool kHasReach = requires(CellList<Real>& list, const Positions<Real>& x, const Domain& d, Real c) {
  list.build(x, d, c, 2);
};
template <class Real>
constexpr int kReaches = kHasReach<Real> ? 3 : 1;

/// Build `list` on x (for each reach) and compare its pairs with the oracle's. Round-off scale: the largest
/// coordinate or box length (a minimum-image shift or a cell-relative position is an operation at that
/// magnitude). If `neighbours` is given, it receives the number of cell-list pairs of each particle (reach
/// 1).
template <class Real>
Comparison compareWithOracle(CellList<Real>& list, const Positions<Real>& x, const Domain& domain,
                             Real cutoff, std::vector<int>* neighbours = nullptr) {
  Comparison c;
  // Reused between calls: fresh multi-MB vectors per comparison cost more in page faults than the search
  // itself.
  static std::vector<Visit<Real>> cells, oracle;
  oracle.clear();
  sph::forEachPairBruteForce<Real>(x, domain, cutoff,
                                   [&](std::size_t i, std::size_t j, const Vec<Real>& d, Real r2) {
                                     oracle.push_back({i, j, d, r2});
                                   });
  sortByKey(oracle);  // already in this order by contract; sorting costs little and assumes nothing
  c.oraclePairs = oracle.size();

  double scale = double(cutoff);
  for (int k = 0; k < 3; ++k)
    scale = std::max({scale, std::abs(domain.lo[k]), std::abs(domain.hi[k]), domain.length()[k]});
  for (const Vec<Real>& p : x) scale = std::max(scale, double(p.cwiseAbs().maxCoeff()));
  const double eps = std::numeric_limits<Real>::epsilon();
  const double tolD = 8 * eps * scale;
  const double c2 = double(cutoff) * double(cutoff);
  const double tolR2 = 4 * double(cutoff) * tolD + 8 * eps * c2;
  auto nearCutoff = [&](Real r2) { return std::abs(double(r2) - c2) <= tolR2; };

  for (int reach = 1; reach <= kReaches<Real>; ++reach) {
    cells.clear();
    if constexpr (kHasReach<Real>)
      list.build(x, domain, cutoff, reach);
    else
      list.build(x, domain, cutoff);
    list.forEachPair(x, [&](std::size_t i, std::size_t j, const Vec<Real>& d, Real r2) {
      if (i == j) {
        ++c.selfVisits;
        return;
      }
      if (i < j)
        cells.push_back({i, j, d, r2});
      else
        cells.push_back({j, i, Vec<Real>(-d), r2});
    });
    sortByKey(cells);
    if (reach == 1) {
      c.cellPairs = cells.size();
      if (neighbours) {
        neighbours->assign(x.size(), 0);
        for (const Visit<Real>& v : cells) ++(*neighbours)[v.i], ++(*neighbours)[v.j];
      }
    }
    ++c.reaches;
    const std::size_t errorsBefore = c.duplicates + c.missing + c.extra;
    std::size_t borderline = 0;
    std::size_t a = 0, b = 0;
    while (a < cells.size() || b < oracle.size()) {
      if (a + 1 < cells.size() && cells[a].i == cells[a + 1].i && cells[a].j == cells[a + 1].j) {
        ++c.duplicates;
        ++a;
        continue;
      }
      const bool haveCell = a < cells.size(), haveOracle = b < oracle.size();
      if (haveCell && haveOracle && cells[a].i == oracle[b].i && cells[a].j == oracle[b].j) {
        const double dErr =
            (cells[a].d.template cast<double>() - oracle[b].d.template cast<double>()).cwiseAbs().maxCoeff();
        const double r2Err = std::abs(double(cells[a].r2) - double(oracle[b].r2));
        c.worstSeparation = std::max(c.worstSeparation, dErr);
        c.worstDistance = std::max(c.worstDistance, r2Err);
        c.badSeparation += dErr > tolD;
        c.badDistance += r2Err > tolR2;
        ++a, ++b;
      } else if (haveOracle && (!haveCell || oracle[b].i < cells[a].i ||
                                (oracle[b].i == cells[a].i && oracle[b].j < cells[a].j))) {
        (nearCutoff(oracle[b].r2) ? borderline : c.missing) += 1;
        ++b;
      } else {
        (nearCutoff(cells[a].r2) ? borderline : c.extra) += 1;
        ++a;
      }
    }
    c.borderline = std::max(c.borderline, borderline);
    if (c.duplicates + c.missing + c.extra > errorsBefore) c.failedReaches += " " + std::to_string(reach);
  }
  return c;
}

/// The contract's assertions on one comparison. Borderline pairs (r2 within round-off of cutoff²) may go
/// either way, but must stay a negligible fraction (<= 1e-3 of the pairs, +2, for each reach) so that they
/// cannot hide a real miss.
void expectSamePairs(const Comparison& c) {
  EXPECT_EQ(c.selfVisits, 0u);
  EXPECT_EQ(c.duplicates, 0u) << "reaches with errors:" << c.failedReaches;
  EXPECT_EQ(c.missing, 0u) << "of " << c.oraclePairs
                           << " oracle pairs; reaches with errors:" << c.failedReaches;
  EXPECT_EQ(c.extra, 0u) << "of " << c.cellPairs
                         << " cell-list pairs; reaches with errors:" << c.failedReaches;
  EXPECT_LE(c.borderline, 2 + c.oraclePairs / 1000);
  EXPECT_EQ(c.badSeparation, 0u) << "worst |Δd| = " << c.worstSeparation;
  EXPECT_EQ(c.badDistance, 0u) << "worst |Δr2| = " << c.worstDistance;
}

/// Seeded uniform numbers, the same on every platform (53 random bits → [0, 1)).
struct Random {
  std::mt19937_64 engine;
  explicit Random(std::uint64_t seed) : engine(seed) {}
  double operator()(double a, double b) { return a + (b - a) * double(engine() >> 11) * 0x1.0p-53; }
};

Domain makeDomain(const Eigen::Vector3d& lo, const Eigen::Vector3d& length, std::array<bool, 3> periodic) {
  Domain d;
  d.lo = lo;
  d.hi = lo + length;
  d.periodic = periodic;
  return d;
}

template <class Real>
Positions<Real> uniformIn(const Domain& d, int n, Random& random) {
  Positions<Real> x;
  for (int i = 0; i < n; ++i) {
    Vec<Real> p;
    for (int k = 0; k < 3; ++k) {
      p[k] = Real(random(d.lo[k], d.hi[k]));
      if (d.periodic[k] && !(p[k] < Real(d.hi[k]))) p[k] = Real(d.lo[k]);  // rounding to hi in float: wrap
    }
    x.push_back(p);
  }
  return x;
}

/// Expected number of pairs of n independent uniform points closer than c: C(n, 2) P(|d| < c), with
/// P V = ∫_{|u|<c} Π_{open axes k} (1 − a_k |u_k|) d³u, a_k = 1/L_k (the difference of two uniforms along an
/// open axis has the triangular density (1 − |u|/L)/L; along a periodic one, with c < L/2, the minimum image
/// is uniform). Expanding the product with the ball moments ∫1 = 4πc³/3, ∫|u_x| = πc⁴/2, ∫|u_x u_y| = 8c⁵/15,
/// ∫|u_x u_y u_z| = c⁶/6 (spherical coordinates) gives it in closed form, exact for c <= L_k.
double expectedPairs(const Domain& d, double c, int n) {
  std::array<double, 3> a{};
  for (int k = 0; k < 3; ++k) a[k] = d.periodic[k] ? 0.0 : 1.0 / d.length()[k];
  const double s1 = a[0] + a[1] + a[2], s2 = a[0] * a[1] + a[0] * a[2] + a[1] * a[2], s3 = a[0] * a[1] * a[2];
  const double ball = 4.0 / 3.0 * std::numbers::pi * std::pow(c, 3) -
                      std::numbers::pi / 2 * std::pow(c, 4) * s1 + 8.0 / 15.0 * std::pow(c, 5) * s2 -
                      std::pow(c, 6) / 6.0 * s3;
  const Eigen::Vector3d len = d.length();
  return 0.5 * n * (n - 1.0) * ball / (len[0] * len[1] * len[2]);
}

/// Relative standard deviation of that pair count. The count is a U-statistic of the n points (Hoeffding):
/// Var = C(n, 2) p (1 − p) + n(n−1)(n−2) Var(p(X)), p(X) the neighbour probability of a point at X, so
/// (σ/E)² = 1/E + 4 Var(p(X))/(n p²). In a periodic box p(X) is constant; an open axis k removes from a point
/// at distance t < c from a face the cap fraction g(t) = (c − t)²(2c + t)/(4c³), whose mean over the axis is
/// 3ρ/8 and mean square 33ρ/280 (ρ = c/L_k; ∫_0^1 u⁴(3 − u)² du = 33/35): Var_k = 33ρ/280 − (3ρ/8)². The open
/// axes add (to first order) their variances.
double relativeSpreadOfPairs(const Domain& d, double c, int n, double expected) {
  double var = 0;
  for (int k = 0; k < 3; ++k) {
    if (d.periodic[k]) continue;
    const double rho = c / d.length()[k];
    var += 33.0 / 280.0 * rho - 9.0 / 64.0 * rho * rho;
  }
  return std::sqrt(1 / expected + 4 * var / n);
}

template <class T>
std::string registryName() {
  return std::string(k::nameOf<T>());
}
struct RegistryNames {
  template <class T>
  static std::string GetName(int) {
    return registryName<T>();
  }
};

template <class Real>
class CellListMatchesBruteForce : public ::testing::Test {};
template <class Real>
class CellListMatchesBruteForceSlow : public ::testing::Test {};
using ScalarTypes = mp::mp_rename<k::Scalars, ::testing::Types>;
TYPED_TEST_SUITE(CellListMatchesBruteForce, ScalarTypes, RegistryNames);
TYPED_TEST_SUITE(CellListMatchesBruteForceSlow, ScalarTypes, RegistryNames);

// Random positions (seeded), box 1.0 × 1.3 × 0.8 m at a non-zero origin, every subset of periodic axes,
// cutoffs 0.15, 0.19, 0.24 m (400 particles: mean 5 … 22 neighbours; 3200 in the slow variant: 43 … 176; 3.3
// … 8.7 cells per axis, never an integer). Representative: the pair count is within 5σ of its expectation E
// (σ from relativeSpreadOfPairs: 1/sqrt(E) in periodic boxes, plus the spread of the points' wall losses
// along open axes), and E itself is >= 3 neighbours per particle.
DEMSPH_TYPED_TEST_AND_SLOW(CellListMatchesBruteForce, RandomPositionsInEveryPeriodicity) {
  using Real = TypeParam;
  const int n = 400 * scale();
  Random random(97);
  CellList<Real> list;
  for (int mask = 0; mask < 8; ++mask) {
    const Domain domain = makeDomain({-0.35, 0.2, 1.0}, {1.0, 1.3, 0.8}, periodicAxes(mask));
    const Positions<Real> x = uniformIn<Real>(domain, n, random);
    for (double cutoff : {0.15, 0.19, 0.24}) {
      SCOPED_TRACE(describe(domain) + ", cutoff " + std::to_string(cutoff));
      const Comparison c = compareWithOracle<Real>(list, x, domain, Real(cutoff));
      expectSamePairs(c);
      const double expected = expectedPairs(domain, cutoff, n);
      EXPECT_GE(2 * expected / n, 3.0);
      EXPECT_NEAR(double(c.oraclePairs) / expected, 1.0,
                  5 * relativeSpreadOfPairs(domain, cutoff, n, expected))
          << c.oraclePairs << " pairs, expected " << expected;
    }
  }
}

// Simple cubic lattice, spacing l = 1 µm, h = 1.5 l, cutoff 2h = 3 l moved off the 3 l shell by ±1e-4
// relative (round-off of a coordinate of ~10 l is ~10 ε ≈ 1.2e-6 relative in float). 9 or 10 sites along
// periodic axes (the fewest for 3 cells of the cutoff), 7 along open ones (12 and 9 in the slow variant).
// Every particle has Σ_{n=1..8} r₃(n) = 92 neighbours below the shell and 92 + r₃(9) = 122 above it where all
// its images exist: the interior particles, >= 3 l from every open face (all of them in a fully periodic
// box); no particle has more. Two lattice offsets: particles exactly on the cell faces (x = lo + i l) and
// between them (x = lo + (i + ½) l). The default runs one offset and one side of the shell per subset (subset
// m: offset ½ (m mod 2), above the shell if bit 1 of m is set: every combination of offset and side occurs,
// the fully periodic box is above, the fully open one below); the slow variant runs all four for every
// subset.
DEMSPH_TYPED_TEST_AND_SLOW(CellListMatchesBruteForce, SimpleCubicLatticeAtPaperSmoothingLength) {
  using Real = TypeParam;
  const double l = 1e-6;
  CellList<Real> list;
  for (int mask = 0; mask < 8; ++mask) {
    const std::array<bool, 3> periodic = periodicAxes(mask);
    for (double offset : {0.0, 0.5}) {
      if (!slowRun() && offset != 0.5 * (mask % 2)) continue;
      for (auto [factor, expectedNeighbours] : {std::pair{1 - 1e-4, 92}, std::pair{1 + 1e-4, 122}}) {
        if (!slowRun() && (factor > 1) != bool(mask & 2)) continue;
        // The fewest periodic sites for 3 cells: 9 below the shell (3 × 2.9997 l), 10 above (3 × 3.0003 l).
        const int periodicSide = slowRun() ? 12 : factor < 1 ? 9 : 10, openSide = slowRun() ? 9 : 7;
        std::array<int, 3> side{};
        int expectedInterior = 1;
        for (int k = 0; k < 3; ++k) {
          side[k] = periodic[k] ? periodicSide : openSide;
          expectedInterior *= periodic[k] ? side[k] : side[k] - 6;
        }
        const Domain domain =
            makeDomain({-3.3e-6, 2.0e-6, 0.7e-6}, l * Eigen::Vector3d(side[0], side[1], side[2]), periodic);
        Positions<Real> x;
        std::vector<bool> interior;
        for (int a = 0; a < side[0]; ++a)
          for (int b = 0; b < side[1]; ++b)
            for (int e = 0; e < side[2]; ++e) {
              const std::array<int, 3> idx{a, b, e};
              x.push_back((domain.lo + l * Eigen::Vector3d(a + offset, b + offset, e + offset)).cast<Real>());
              bool inside = true;
              for (int k = 0; k < 3; ++k)
                if (!periodic[k] && (idx[k] < 3 || idx[k] > side[k] - 4)) inside = false;
              interior.push_back(inside);
            }
        SCOPED_TRACE(describe(domain) + ", offset " + std::to_string(offset) + ", cutoff/3l " +
                     std::to_string(factor));
        const Real cutoff = Real(3 * l * factor);
        std::vector<int> count;
        expectSamePairs(compareWithOracle<Real>(list, x, domain, cutoff, &count));
        int wrongInterior = 0, tooMany = 0, interiorCount = 0;
        for (std::size_t p = 0; p < x.size(); ++p) {
          if (interior[p]) ++interiorCount, wrongInterior += count[p] != expectedNeighbours;
          tooMany += count[p] > expectedNeighbours;
        }
        EXPECT_EQ(wrongInterior, 0) << "of " << interiorCount << " interior particles";
        EXPECT_EQ(tooMany, 0);
        EXPECT_EQ(interiorCount, expectedInterior);
      }
    }
  }
}

// Pairs exactly at the cutoff are not neighbours (|d| < cutoff, strictly). With integer coordinates, spacing
// 1 m, cutoff 3 m, a periodic box of 9 m (exactly 3 cells) and an open one of 7 m, every coordinate,
// difference, image shift and r2 is an exact small integer in either precision, so there is no round-off to
// forgive: the pair sets must agree exactly (no borderline pairs), and every particle with all its images
// (all of them in the periodic box, the centre (3, 3, 3) of the open one) has the 92 neighbours strictly
// inside the 3 l shell (its 30 sites at r = 3 l excluded).
TYPED_TEST(CellListMatchesBruteForce, PairsExactlyAtCutoffAreExcluded) {
  using Real = TypeParam;
  CellList<Real> list;
  for (int mask : {7, 0}) {
    const int side = mask == 7 ? 9 : 7;
    const Domain domain = makeDomain({0, 0, 0}, Eigen::Vector3d::Constant(side), periodicAxes(mask));
    Positions<Real> x;
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < side; ++b)
        for (int e = 0; e < side; ++e) x.push_back(Vec<Real>(Real(a), Real(b), Real(e)));
    SCOPED_TRACE(describe(domain));
    std::vector<int> count;
    const Comparison c = compareWithOracle<Real>(list, x, domain, Real(3), &count);
    expectSamePairs(c);
    EXPECT_EQ(c.borderline, 0u);
    EXPECT_EQ(c.worstDistance, 0.0);
    const int center = (3 * side + 3) * side + 3;  // (3, 3, 3): interior in the open box too
    EXPECT_EQ(count[center], 92);
    if (mask == 7) {
      EXPECT_EQ(*std::min_element(count.begin(), count.end()), 92);
    }
    EXPECT_EQ(*std::max_element(count.begin(), count.end()), 92);
  }
}

// Open axes: a third of the particles beyond the faces (up to 0.4 L out on either side) and a tight cluster
// of 20 particles 50 m outside, all clamped into edge cells; periodic axes keep their particles inside.
// Representative:
// >= 20 % of the particles outside the box when some axis is open, and >= 3 neighbours per particle on
// average.
DEMSPH_TYPED_TEST_AND_SLOW(CellListMatchesBruteForce, ParticlesOutsideOpenBoxes) {
  using Real = TypeParam;
  const int n = 400 * scale();
  Random random(4711);
  CellList<Real> list;
  for (int mask = 0; mask < 7; ++mask) {  // at least one open axis
    const Domain domain = makeDomain({0.5, -1.0, 0.25}, {1.0, 0.9, 1.1}, periodicAxes(mask));
    Positions<Real> x;
    int outside = 0;
    for (int i = 0; i < n; ++i) {
      Vec<Real> p;
      bool out = false;
      for (int k = 0; k < 3; ++k) {
        const double len = domain.length()[k];
        const double v = domain.periodic[k] ? random(domain.lo[k], domain.hi[k])
                                            : random(domain.lo[k] - 0.4 * len, domain.hi[k] + 0.4 * len);
        out = out || v < domain.lo[k] || v >= domain.hi[k];
        p[k] = Real(v);
      }
      outside += out;
      x.push_back(p);
    }
    Eigen::Vector3d far;
    for (int k = 0; k < 3; ++k)
      far[k] = domain.periodic[k] ? 0.5 * (domain.lo[k] + domain.hi[k]) : domain.hi[k] + 50.0;
    for (int i = 0; i < 20; ++i)
      x.push_back((far + Eigen::Vector3d(random(-0.04, 0.04), random(-0.04, 0.04), random(-0.04, 0.04)))
                      .cast<Real>());
    SCOPED_TRACE(describe(domain));
    const Comparison c = compareWithOracle<Real>(list, x, domain, Real(0.25));
    expectSamePairs(c);
    EXPECT_GE(outside, n / 5);
    EXPECT_GE(2.0 * c.oraclePairs / x.size(), 3.0);
    // The far cluster (a cube of side 0.08 m: diameter 0.139 m < cutoff 0.25 m, 50 m from the rest) is a
    // clique: exactly C(20, 2) = 190 pairs among its members.
    std::size_t clusterPairs = 0;
    list.forEachPair(x, [&](std::size_t i, std::size_t j, const Vec<Real>&, Real) {
      clusterPairs += i >= std::size_t(n) && j >= std::size_t(n);
    });
    EXPECT_EQ(clusterPairs, 190u);
  }
}

// Positions outside the box along periodic axes (not wrapped: each coordinate moved by k L, k in −2 … 2, as a
// caller that does not wrap would pass them): the pairs are still those of the minimum image. Representative:
// >= 50 % of the particles are moved, >= 3 neighbours per particle on average.
DEMSPH_TYPED_TEST_AND_SLOW(CellListMatchesBruteForce, UnwrappedPositionsAlongPeriodicAxes) {
  using Real = TypeParam;
  const int n = 400 * scale();
  Random random(271828);
  CellList<Real> list;
  for (int mask = 1; mask < 8; ++mask) {  // at least one periodic axis
    const Domain domain = makeDomain({-0.2, 0.3, -0.9}, {0.9, 1.0, 0.8}, periodicAxes(mask));
    Positions<Real> x = uniformIn<Real>(domain, n, random);
    int moved = 0;
    for (Vec<Real>& p : x) {
      bool any = false;
      for (int k = 0; k < 3; ++k) {
        if (!domain.periodic[k]) continue;
        const int images = std::min(2, int(random(-2.5, 2.5) + 2.5) - 2);  // −2 … 2
        p[k] += Real(images * domain.length()[k]);
        any = any || images != 0;
      }
      moved += any;
    }
    SCOPED_TRACE(describe(domain));
    const Comparison c = compareWithOracle<Real>(list, x, domain, Real(0.22));
    expectSamePairs(c);
    EXPECT_GE(moved, n / 2);
    EXPECT_GE(2.0 * c.oraclePairs / n, 3.0);
  }
}

// Periodic axes of exactly 3 cells (L = 3 cutoff, dyadic so the ratio is exact) and of 3.7 cutoffs, open axes
// of 1 cell (L < cutoff, L = 1.5 cutoff) and 2 cells (2.5 cutoff): every neighbour cell is distinct or
// skipped. Representative: >= 5 neighbours per particle.
DEMSPH_TYPED_TEST_AND_SLOW(CellListMatchesBruteForce, BoxesOfFewCellsPerAxis) {
  using Real = TypeParam;
  const double cutoff = 0.25;
  const int n = 300 * scale();
  Random random(31);
  CellList<Real> list;
  struct Case {
    Eigen::Vector3d length;
    std::array<bool, 3> periodic;
  };
  std::vector<Case> cases;
  for (int mask = 0; mask < 8; ++mask)
    cases.push_back({{0.75, 0.75, 1.3}, periodicAxes(mask)});  // 3 × 3 × 5.2
  for (int mask = 0; mask < 8; ++mask)
    cases.push_back({{0.925, 0.75, 0.925}, periodicAxes(mask)});  // 3.7 × 3 × 3.7
  cases.push_back({{0.2, 1.0, 1.0}, {false, true, true}});       // open x of one cell shorter than the cutoff
  cases.push_back({{0.375, 1.0, 1.0}, {false, true, false}});    // open x of 1.5 cutoffs (one cell)
  cases.push_back({{0.625, 0.625, 1.0}, {false, false, true}});  // open x, y of 2.5 cutoffs (two cells)
  for (const Case& cs : cases) {
    const Domain domain = makeDomain({-0.375, 0.5, -1.0}, cs.length, cs.periodic);
    const Positions<Real> x = uniformIn<Real>(domain, n, random);
    SCOPED_TRACE(describe(domain) + ", L/cutoff = " + std::to_string(cs.length[0] / cutoff) + " × " +
                 std::to_string(cs.length[1] / cutoff) + " × " + std::to_string(cs.length[2] / cutoff));
    const Comparison c = compareWithOracle<Real>(list, x, domain, Real(cutoff));
    expectSamePairs(c);
    EXPECT_GE(2.0 * c.oraclePairs / n, 5.0);
  }
}

// Degenerate inputs: no particle, one particle, two at a known separation (across the periodic face: the
// minimum image, d = x_0 − x_1 = +0.2 m along x, not −0.8 m), and 40 coincident particles (C(40, 2) = 780
// pairs with d = 0).
TYPED_TEST(CellListMatchesBruteForce, DegenerateParticleSets) {
  using Real = TypeParam;
  const Domain domain = makeDomain({0, 0, 0}, {1, 1, 1}, {true, false, false});
  CellList<Real> list;
  for (int n : {0, 1}) {
    Positions<Real> x(n, Vec<Real>(Real(0.5), Real(0.5), Real(0.5)));
    const Comparison c = compareWithOracle<Real>(list, x, domain, Real(0.3));
    expectSamePairs(c);
    EXPECT_EQ(c.cellPairs, 0u);
  }
  const Positions<Real> two{Vec<Real>(Real(0.1), Real(0.5), Real(0.5)),
                            Vec<Real>(Real(0.9), Real(0.5), Real(0.5))};
  const Comparison c2 = compareWithOracle<Real>(list, two, domain, Real(0.3));
  expectSamePairs(c2);
  EXPECT_EQ(c2.cellPairs, 1u);
  list.forEachPair(two, [&](std::size_t i, std::size_t, const Vec<Real>& d, Real r2) {
    const Real sign = i == 0 ? Real(1) : Real(-1);  // d = x_i − x_j
    EXPECT_NEAR(double(d.x()), double(sign * Real(0.2)), 4 * std::numeric_limits<Real>::epsilon());
    EXPECT_NEAR(double(r2), 0.04, 4 * std::numeric_limits<Real>::epsilon());
  });
  const Positions<Real> same(40, Vec<Real>(Real(0.3), Real(0.7), Real(0.2)));
  const Comparison c3 = compareWithOracle<Real>(list, same, domain, Real(0.3));
  expectSamePairs(c3);
  EXPECT_EQ(c3.cellPairs, 780u);
}

// One CellList rebuilt for different particle sets, boxes and cutoffs (a large case, a small one, the large
// one again) gives the oracle's pairs every time: no state survives a build().
DEMSPH_TYPED_TEST_AND_SLOW(CellListMatchesBruteForce, RebuildForgetsPreviousState) {
  using Real = TypeParam;
  Random random(5);
  const Domain big = makeDomain({0, 0, 0}, {2, 2, 2}, {true, true, true});
  const Domain small = makeDomain({-1, -1, -1}, {0.75, 0.75, 0.75}, {false, true, false});
  const Positions<Real> xBig = uniformIn<Real>(big, 600 * scale(), random);
  const Positions<Real> xSmall = uniformIn<Real>(small, 200 * scale(), random);
  CellList<Real> list;
  const Comparison first = compareWithOracle<Real>(list, xBig, big, Real(0.3));
  const Comparison second = compareWithOracle<Real>(list, xSmall, small, Real(0.25));
  const Comparison third = compareWithOracle<Real>(list, xBig, big, Real(0.3));
  for (const Comparison* c : {&first, &second, &third}) expectSamePairs(*c);
  EXPECT_EQ(first.cellPairs, third.cellPairs);
  EXPECT_GE(second.cellPairs, 200u);
}

// build() refuses a periodic axis shorter than 3 cutoffs with std::invalid_argument naming the axis ("axis x"
// / "axis 0" style), accepts exactly 3 cutoffs, and accepts any length along an open axis.
TYPED_TEST(CellListMatchesBruteForce, RejectsPeriodicAxisShorterThanThreeCutoffs) {
  using Real = TypeParam;
  const Real cutoff = Real(0.25);
  const Positions<Real> x{Vec<Real>(Real(0.1), Real(0.1), Real(0.1))};
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d length = Eigen::Vector3d::Ones();
    length[axis] = 0.74;  // 2.96 cutoffs
    std::array<bool, 3> periodic{true, true, true};
    CellList<Real> list;
    try {
      list.build(x, makeDomain({0, 0, 0}, length, periodic), cutoff);
      ADD_FAILURE() << "no exception for a periodic axis " << axis << " of 2.96 cutoffs";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      const bool named = message.find(std::string("axis ") + "xyz"[axis]) != std::string::npos ||
                         message.find("axis " + std::to_string(axis)) != std::string::npos;
      EXPECT_TRUE(named) << message;
    }
    length[axis] = 0.75;  // exactly 3 cutoffs
    EXPECT_NO_THROW(list.build(x, makeDomain({0, 0, 0}, length, periodic), cutoff)) << "axis " << axis;
    length[axis] = 0.1;
    periodic[axis] = false;
    EXPECT_NO_THROW(list.build(x, makeDomain({0, 0, 0}, length, periodic), cutoff)) << "open axis " << axis;
  }
}

}  // namespace
}  // namespace demsph::verification
