// Neighbour search for SPH: a cell-linked list (cells of edge >= cutoff, particles bucketed by a counting
// sort, half stencil of 13 neighbour cells + the own cell), periodic in any subset of axes by minimum image;
// O(N). Beside it the brute-force all-pairs oracle (O(N²)) that the tests compare it with, pair for pair, and
// a Verlet list with a skin built on the cell list (what the solver's fast pair loop runs over).
//
// CellList::forEachPair and forEachPairBruteForce visit every unordered pair {i, j}, i != j, with
// |d| < cutoff exactly once, calling
//   f(i, j, d, r2)   with d = minimumImage(x_i − x_j) and r2 = |d|²,
// in an unspecified order (the oracle visits i < j in lexicographic order). Periodic axes need at least
// 3 cells (box length >= 3 cutoff along them); else build() throws std::invalid_argument naming the axis.
//
// The cell list does not call minimumImage per candidate: when every position lies in [lo, hi) along the
// periodic axes (the solver wraps them), the image of a pair is the image of its two cells, a shift ±L per
// wrapped axis of the stencil that is computed once per neighbour cell; d = (x_i − x_j) − n·L is then bit for
// bit the value minimumImage returns (n ∈ {−1, 0, 1}, n·L exact). Positions outside the box: minimumImage.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sph/domain.hpp"

namespace demsph::sph {

/// Periodic image codes: (n_x + 1) + 3 (n_y + 1) + 9 (n_z + 1) for the image shift (n_x L_x, n_y L_y, n_z
/// L_z), n_k ∈ {−1, 0, 1}; the separation of a pair is (x_a − x_b) − shift.
inline constexpr int kNoShift = 13;

template <class Real>
class CellList {
 public:
  /// Bucket the positions (which must stay unchanged until the next build) into cells of edge >= cutoff /
  /// reach; the stencil then spans `reach` cells each way (reach 1: the 13 + 1 cells of the classic half
  /// stencil; reach 2, cells of half the cutoff: 62 + 1 cells over a smaller volume, for fewer candidates).
  void build(const std::vector<Vec3T<Real>>& x, const Domain& domain, Real cutoff, int reach = 1);

  template <class F>
  void forEachPair(const std::vector<Vec3T<Real>>& x, F&& f) const;

  const std::array<int, 3>& cellCounts() const { return n_; }
  int reach() const { return reach_; }

  /// Slot s of the cell-sorted order holds particle order()[s]; the particles of cell c fill the slots
  /// cellStart()[c] .. cellStart()[c + 1] (cells numbered x fastest).
  const std::vector<std::uint32_t>& order() const { return order_; }
  const std::vector<std::uint32_t>& cellStart() const { return cellStart_; }
  /// The image shifts by code (see kNoShift) [m]; zero along non-periodic axes.
  const std::array<Vec3T<Real>, 27>& shifts() const { return shifts_; }
  /// True if, at build(), every position lay in [lo, hi) along the periodic axes: then the shift code of a
  /// candidate (forEachCandidate) is the minimum image of every pair closer than the cutoff.
  bool insideBox() const { return inside_; }
  /// Bytes held (capacities of the arrays) [B].
  std::size_t memoryBytes() const {
    return sizeof(std::uint32_t) * (cellStart_.capacity() + order_.capacity() + cellOf_.capacity());
  }

  /// Offsets in the half stencil (one of each pair {s, −s}, s ≠ 0, |s_k| <= reach) [-].
  std::size_t stencilSize() const { return stencil_.size(); }
  /// The non-empty neighbour cells of cell c in the half stencil, with the image code of each as seen from c
  /// (arrays of at least stencilSize()); returns how many. Along a non-periodic axis an offset that leaves
  /// the grid is skipped; along a periodic one (>= 2 reach + 1 cells) no neighbour comes twice.
  int halfStencil(int c, int* cells, int* codes) const;

  /// Visit, slot by slot in ascending order, every candidate pair of the half stencil: f(a, b, code) with
  /// slots a, b (b > a in a's own cell, then every slot of the half-stencil neighbour cells) and the shift
  /// code of b's cell as seen from a's. Each unordered pair of particles in cells within the stencil: once.
  template <class F>
  void forEachCandidate(F&& f) const {
    forEachCandidateInCells(0, cellCount(), f);
  }
  /// The same for the rows of the cells [cellBegin, cellEnd) only (their partners may lie in any cell).
  template <class F>
  void forEachCandidateInCells(std::uint32_t cellBegin, std::uint32_t cellEnd, F&& f) const;
  /// forEachPair for the rows of the cells [cellBegin, cellEnd) only.
  template <class F>
  void forEachPairInCells(const std::vector<Vec3T<Real>>& x, std::uint32_t cellBegin, std::uint32_t cellEnd,
                          F&& f) const;

  /// Cells in the grid [-].
  std::uint32_t cellCount() const {
    return std::uint32_t(n_[0]) * std::uint32_t(n_[1]) * std::uint32_t(n_[2]);
  }
  /// `chunks` + 1 cell boundaries 0 = c_0 <= c_1 <= … <= c_chunks = cellCount(), whole cells, c_k the first
  /// cell whose particles start at or after slot k · size / chunks: runs of cells of about equal particle
  /// counts.
  std::vector<std::uint32_t> cellCuts(std::size_t chunks) const;

 private:
  Domain domain_;
  Real cutoff_ = 0;
  int reach_ = 1;
  bool inside_ = true;
  std::array<int, 3> n_{1, 1, 1};
  Vec3T<Real> cellSize_ = Vec3T<Real>::Ones();
  std::array<Vec3T<Real>, 27> shifts_{};
  std::vector<std::array<int, 3>> stencil_;
  std::vector<std::uint32_t>
      cellStart_;  ///< size cells+1: particles of cell c are order_[cellStart_[c] .. cellStart_[c+1])
  std::vector<std::uint32_t> order_;   ///< particle indices sorted by cell
  std::vector<std::uint32_t> cellOf_;  ///< scratch of build(): the cell of each particle
};

/// A half Verlet list with a skin (Verlet 1967; Allen & Tildesley, "Computer Simulation of Liquids", §5.3):
/// every pair closer than cutoff + skin at build(), found with a CellList of reach 2 (cells of edge
/// >= (cutoff + skin)/2), stored per slot of the cell-sorted order (compressed rows). While no particle has
/// moved more than skin/2 since the build, the list holds every pair now closer than the cutoff (a superset:
/// the distance check stays). Periodic axes too short for 3 cells of cutoff + skin get a thinner skin (skin()
/// is the one in use; zero: rebuild whenever anything moved).
///
/// The rows come in chunks (Chunk): runs of consecutive slots, whole cells each, about size()/chunks() slots
/// long. Their number is a function of the particle count alone (chunkCountFor), never of the thread count:
/// a chunk is built, and its pairs are summed, by one thread in a fixed order, and the pair loops reduce the
/// chunks' sums in chunk order, so every thread count gives the same sums bit for bit. Each chunk records the
/// cyclic interval of slots its rows write to (the rows' own slots and their partners: cover()).
///
/// Row a (the pairs (a, b) of slot a, a in chunk c) is c.entries[c.start[a − c.first] .. c.start[a − c.first
/// + 1]): first the pairs without a periodic image, whose entry is the slot b itself, up to c.split[a −
/// c.first]; then those across a periodic face, entry = b | code << kCodeBits with shifts()[code] the image
/// shift (code 0 = none, never stored there).
template <class Real>
class VerletList {
 public:
  using Vec = Vec3T<Real>;
  static constexpr std::uint32_t kCodeBits = 27;
  static constexpr std::uint32_t kSlotMask = (std::uint32_t(1) << kCodeBits) - 1;
  /// At most this many chunks [-].
  static constexpr std::size_t kMaxChunks = 16;
  /// A chunk has at least this many slots (unless the list has fewer) [-].
  static constexpr std::size_t kMinChunkSlots = 256;

  struct Chunk {
    std::uint32_t first = 0, last = 0;  ///< its rows: slots [first, last)
    /// Every slot its rows name (their own and their partners) lies in the cyclic interval [base, base +
    /// span) modulo size(); local(b) is b's place in it.
    std::uint32_t base = 0, span = 0;
    std::vector<std::uint32_t> start;    ///< size rows + 1, offsets into entries
    std::vector<std::uint32_t> split;    ///< size rows: the end of each row's pairs without an image
    std::vector<std::uint32_t> entries;  ///< the rows' entries, row after row
    std::size_t maxRow = 0;              ///< its longest row [-]

    /// The place of slot b in [base, base + span) (n = size() of the list) [-].
    std::uint32_t local(std::uint32_t b, std::uint32_t n) const {
      const std::uint32_t d = b - base;  // modulo 2^32: below base it wraps past n
      return d >= n ? d + n : d;
    }
  };

  /// The chunks of a list of n slots: the largest power of two <= min(kMaxChunks, n / kMinChunkSlots), at
  /// least 1 [-].
  static std::size_t chunkCountFor(std::size_t n) {
    std::size_t k = 1;
    while (2 * k <= kMaxChunks && 2 * k * kMinChunkSlots <= n) k *= 2;
    return k;
  }

  void build(const std::vector<Vec>& x, const Domain& domain, Real cutoff, Real skin);

  std::size_t size() const { return order_.size(); }
  Real cutoff() const { return cutoff_; }
  Real skin() const { return skin_; }
  /// Slot s holds particle order()[s].
  const std::vector<std::uint32_t>& order() const { return order_; }
  const std::vector<Chunk>& chunks() const { return chunks_; }
  /// Image shifts by the list's code (code 0: none) [m]: d = (x_a − x_b) − shifts()[code].
  const std::array<Vec, 27>& shifts() const { return shifts_; }
  /// The longest row [-].
  std::size_t maxRow() const { return maxRow_; }
  /// Listed pairs (cutoff + skin at the build) [-].
  std::size_t entryCount() const {
    std::size_t e = 0;
    for (const Chunk& c : chunks_) e += c.entries.size();
    return e;
  }
  /// Bytes held (capacities of the arrays, with the cell list's) [B].
  std::size_t memoryBytes() const {
    std::size_t bytes = cells_.memoryBytes() + sizeof(Vec) * xRef_.capacity() +
                        sizeof(std::uint32_t) * order_.capacity() + sizeof(Chunk) * chunks_.capacity();
    for (const Chunk& c : chunks_)
      bytes += sizeof(std::uint32_t) * (c.start.capacity() + c.split.capacity() + c.entries.capacity());
    return bytes;
  }

  /// The periodic image of x (the current position of the particle in slot s) nearest to its position at the
  /// build: bit for bit x unless the particle crossed a periodic face since.
  Vec image(std::size_t s, const Vec& x) const {
    Vec y = x;
    for (int k = 0; k < 3; ++k) {
      const Real d = x[k] - xRef_[s][k];
      if (!periodic_[k] || std::abs(d) < halfLen_[k]) continue;  // the common case: no face crossed
      y[k] -= len_[k] * std::nearbyint(d * invLen_[k]);
    }
    return y;
  }
  /// True while the particle in slot s, at image position xs (image()), is within skin/2 of where it was at
  /// the build (less a margin of 1e-3 of skin/2 for the rounding of the distances).
  bool fresh(std::size_t s, const Vec& xs) const { return (xs - xRef_[s]).squaredNorm() <= freshLimit2_; }

  /// Every listed pair closer than the cutoff, given the image positions xs by slot:
  /// f(a, b, d, r2) with slots a, b, d = (xs[a] − xs[b]) − shift, r2 = |d|²; chunk by chunk, row by row.
  template <class F>
  void forEachPair(const std::vector<Vec>& xs, F&& f) const {
    const Real c2 = cutoff_ * cutoff_;
    for (const Chunk& c : chunks_)
      for (std::uint32_t a = c.first; a < c.last; ++a)
        for (std::uint32_t k = c.start[a - c.first]; k < c.start[a - c.first + 1]; ++k) {
          const std::uint32_t e = c.entries[k];
          const std::uint32_t b = e & kSlotMask;
          const Vec d = (xs[a] - xs[b]) - shifts_[e >> kCodeBits];
          const Real r2 = d.squaredNorm();
          if (r2 < c2) f(std::size_t(a), std::size_t(b), d, r2);
        }
  }

 private:
  void buildChunk(Chunk& c, std::vector<std::uint32_t>& plain, std::vector<std::uint32_t>& across,
                  std::uint32_t cellBegin, std::uint32_t cellEnd, double pairsPerSlot) const;

  CellList<Real> cells_;
  Real cutoff_ = 0, skin_ = 0, freshLimit2_ = 0;
  std::array<bool, 3> periodic_{false, false, false};
  Vec len_ = Vec::Ones(), halfLen_ = Vec::Ones(), invLen_ = Vec::Ones();
  std::array<Vec, 27> shifts_{};
  std::vector<std::uint32_t> order_;
  std::vector<Vec> xRef_;  ///< positions at the build, by slot (wrapped into the box)
  std::vector<Chunk> chunks_;
  std::size_t maxRow_ = 0;
};

template <class Real, class F>
void forEachPairBruteForce(const std::vector<Vec3T<Real>>& x, const Domain& domain, Real cutoff, F&& f) {
  const Real c2 = cutoff * cutoff;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const Vec3T<Real> d = domain.minimumImage<Real>(x[i] - x[j]);
      const Real r2 = d.squaredNorm();
      if (r2 < c2) f(i, j, d, r2);
    }
}

}  // namespace demsph::sph

#include "sph/neighbour_search_impl.hpp"
