// DEM broad phase over bounding spheres (see broad_phase.hpp).
#include "dem/broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace demsph::dem {

Vec3 PeriodicBox::minimumImage(const Vec3& a, const Vec3& b) const {
  Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (!periodic[k]) continue;
    const double L = hi[k] - lo[k];
    // Wrapped positions are less than L apart: one comparison, no libm call (round() was 12 % of a bed step).
    if (std::abs(d[k]) > 0.5 * L) d[k] -= L * std::round(d[k] / L);
  }
  return d;
}

Vec3 PeriodicBox::wrap(const Vec3& x) const {
  Vec3 w = x;
  for (int k = 0; k < 3; ++k) {
    if (!periodic[k]) continue;
    const double L = hi[k] - lo[k];
    w[k] -= L * std::floor((w[k] - lo[k]) / L);
    if (w[k] >= hi[k]) w[k] = lo[k];  // round-off at the upper face
  }
  return w;
}

namespace {

/// The pair test of both searches: candidate if the spheres overlap at the minimum image.
bool testPair(std::span<const BoundingSphere> s, const PeriodicBox& box, std::uint32_t i, std::uint32_t j,
              std::vector<CandidatePair>& out) {
  if (!s[i].mobile && !s[j].mobile) return false;
  const std::uint32_t a = std::min(i, j), b = std::max(i, j);
  const Vec3 d = box.minimumImage(s[a].centre, s[b].centre);
  const double r = s[a].radius + s[b].radius;
  if (d.squaredNorm() >= r * r) return false;
  out.push_back(CandidatePair{a, b, Vec3(s[a].centre + d - s[b].centre)});
  return true;
}

}  // namespace

bool testCandidate(std::span<const BoundingSphere> s, const PeriodicBox& box, std::uint32_t i,
                   std::uint32_t j, std::vector<CandidatePair>& out) {
  return testPair(s, box, i, j, out);
}

void VerletPairs::find(std::span<const BoundingSphere> spheres, const PeriodicBox& box,
                       std::vector<CandidatePair>& out) {
  const std::size_t n = spheres.size();
  bool relist = anchor_.size() != n;
  if (!relist) {
    const double reach = 0.25 * skin_ * skin_;  // (skin/2)²
    for (std::size_t i = 0; i < n && !relist; ++i)
      relist = box.minimumImage(anchor_[i], spheres[i].centre).squaredNorm() > reach;
  }
  if (relist) {
    if (anchor_.size() != n) {  // the skin from the radii, once
      std::vector<double> radii(n);
      for (std::size_t i = 0; i < n; ++i) radii[i] = spheres[i].radius;
      if (n > 0) std::nth_element(radii.begin(), radii.begin() + n / 2, radii.end());
      skin_ = n > 0 ? kVerletSkin * radii[n / 2] : 0.0;
    }
    grown_.assign(spheres.begin(), spheres.end());
    for (BoundingSphere& g : grown_) g.radius += 0.5 * skin_;
    candidatePairs(grown_, box, near_, scratch_);
    anchor_.resize(n);
    for (std::size_t i = 0; i < n; ++i) anchor_[i] = spheres[i].centre;
    ++listings_;
  }
  out.clear();
  for (const CandidatePair& p : near_) testPair(spheres, box, p.a, p.b, out);
}

namespace {

void sortPairs(std::vector<CandidatePair>& pairs) {
  std::sort(pairs.begin(), pairs.end(), [](const CandidatePair& x, const CandidatePair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
}

}  // namespace

std::vector<CandidatePair> candidatePairsBruteForce(std::span<const BoundingSphere> spheres,
                                                    const PeriodicBox& box) {
  std::vector<CandidatePair> out;
  const auto n = static_cast<std::uint32_t>(spheres.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) testPair(spheres, box, i, j, out);
  sortPairs(out);
  return out;
}

std::vector<CandidatePair> candidatePairs(std::span<const BoundingSphere> spheres, const PeriodicBox& box) {
  std::vector<CandidatePair> out;
  BroadPhaseScratch scratch;
  candidatePairs(spheres, box, out, scratch);
  return out;
}

void candidatePairs(std::span<const BoundingSphere> spheres, const PeriodicBox& box,
                    std::vector<CandidatePair>& out, BroadPhaseScratch& scratch) {
  out.clear();
  const auto n = static_cast<std::uint32_t>(spheres.size());
  std::vector<std::uint32_t>& mobile = scratch.mobile;
  mobile.clear();
  for (std::uint32_t i = 0; i < n; ++i)
    if (spheres[i].mobile) mobile.push_back(i);
  // Only pairs with a mobile body are candidates: none without one; a few mobile bodies against every body
  // directly (cheaper than a grid over many immobile ones).
  if (n < 2 || mobile.empty()) return;
  if (mobile.size() <= kDirectMobile) {
    for (std::uint32_t i : mobile)
      for (std::uint32_t j = 0; j < n; ++j)
        if (j != i && (!spheres[j].mobile || j > i)) testPair(spheres, box, i, j, out);
    sortPairs(out);
    return;
  }
  std::vector<double>& radii = scratch.radii;
  radii.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) radii[i] = spheres[i].radius;
  std::nth_element(radii.begin(), radii.begin() + n / 2, radii.end());
  const double largeRadius = kLargeBodyFactor * radii[n / 2];
  std::vector<std::uint32_t>& regular = scratch.regular;
  std::vector<std::uint32_t>& large = scratch.large;
  regular.clear();
  large.clear();
  double rmax = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (spheres[i].radius > largeRadius) {
      large.push_back(i);
    } else {
      regular.push_back(i);
      rmax = std::max(rmax, spheres[i].radius);
    }
  }
  // Large bodies against everything (each pair once: a large–large pair from the lower index).
  for (std::uint32_t i : large)
    for (std::uint32_t j = 0; j < n; ++j)
      if (j != i && (spheres[j].radius <= largeRadius || j > i)) testPair(spheres, box, i, j, out);

  // Regular bodies in a grid of cells of edge ≥ 2 rmax over their centres' bounding box (the periodic box
  // along periodic axes). An axis with fewer than 3 cells is one cell wide with all neighbours in it.
  const double cell = 2.0 * rmax;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::uint32_t i : regular) {
    const Vec3 c = box.wrap(spheres[i].centre);
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  std::array<long, 3> dims{};
  std::array<double, 3> width{};
  for (int k = 0; k < 3; ++k) {
    const double extent = box.periodic[k] ? box.hi[k] - box.lo[k] : hi[k] - lo[k];
    if (box.periodic[k]) lo[k] = box.lo[k];
    long m = cell > 0.0 ? static_cast<long>(std::floor(extent / cell)) : 1;
    // Non-periodic: one more cell so the top centre falls inside; periodic: cells of at least `cell`.
    if (!box.periodic[k]) m = std::max(1L, m + 1);
    m = std::clamp(m, 1L, 1024L);
    if (box.periodic[k] && m < 3) m = 1;
    dims[k] = m;
    width[k] = box.periodic[k] ? extent / double(m) : std::max(cell, 1e-300);
  }
  auto cellOf = [&](const Vec3& c) {
    std::array<long, 3> ix{};
    for (int k = 0; k < 3; ++k)
      ix[k] = dims[k] == 1
                  ? 0
                  : std::clamp(static_cast<long>(std::floor((c[k] - lo[k]) / width[k])), 0L, dims[k] - 1);
    return ix;
  };
  auto key = [&](const std::array<long, 3>& ix) { return (ix[2] * dims[1] + ix[1]) * dims[0] + ix[0]; };
  // The occupied cells as a sorted list of (cell, body): a cell's bodies are a run found by binary search.
  std::vector<std::pair<long, std::uint32_t>>& occupied = scratch.occupied;
  occupied.clear();
  for (std::uint32_t i : regular) occupied.emplace_back(key(cellOf(box.wrap(spheres[i].centre))), i);
  std::sort(occupied.begin(), occupied.end());
  // Each mobile regular body against the bodies of its cell and the neighbouring cells (an immobile one
  // always, a mobile one of a higher index: each pair once); in parallel, each query into its own list.
  std::vector<std::uint32_t>& queries = scratch.queries;
  queries.clear();
  for (std::uint32_t i : regular)
    if (spheres[i].mobile) queries.push_back(i);
  std::vector<std::vector<CandidatePair>>& found = scratch.found;
  if (found.size() < queries.size()) found.resize(queries.size());
  for (std::size_t q = 0; q < queries.size(); ++q) found[q].clear();
  const std::ptrdiff_t count = std::ptrdiff_t(queries.size());
#pragma omp parallel for schedule(dynamic, 16) if (count > 64)
  for (std::ptrdiff_t q = 0; q < count; ++q) {
    const std::uint32_t i = queries[std::size_t(q)];
    const std::array<long, 3> ci = cellOf(box.wrap(spheres[i].centre));
    std::array<long, 3> from{}, to{};
    for (int k = 0; k < 3; ++k) {
      from[k] = dims[k] == 1 ? 0 : -1;
      to[k] = dims[k] == 1 ? 0 : 1;
    }
    for (long dz = from[2]; dz <= to[2]; ++dz)
      for (long dy = from[1]; dy <= to[1]; ++dy)
        for (long dx = from[0]; dx <= to[0]; ++dx) {
          std::array<long, 3> cj{ci[0] + dx, ci[1] + dy, ci[2] + dz};
          bool inside = true;
          for (int k = 0; k < 3; ++k) {
            if (box.periodic[k] && dims[k] > 1)
              cj[k] = (cj[k] + dims[k]) % dims[k];
            else if (cj[k] < 0 || cj[k] >= dims[k])
              inside = false;
          }
          if (!inside) continue;
          const long c = key(cj);
          auto it = std::lower_bound(occupied.begin(), occupied.end(), std::make_pair(c, std::uint32_t(0)));
          for (; it != occupied.end() && it->first == c; ++it) {
            const std::uint32_t j = it->second;
            if (j != i && (!spheres[j].mobile || j > i)) testPair(spheres, box, i, j, found[std::size_t(q)]);
          }
        }
  }
  for (std::size_t q = 0; q < queries.size(); ++q) out.insert(out.end(), found[q].begin(), found[q].end());
  sortPairs(out);
}

}  // namespace demsph::dem
