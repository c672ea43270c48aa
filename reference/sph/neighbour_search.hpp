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
  void forEachCandidate(F&& f) const;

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
/// >= (cutoff + skin)/2), stored per
/// slot of the cell-sorted order (compressed rows). While no particle has moved more than skin/2 since the
/// build, the list holds every pair now closer than the cutoff (a superset: the distance check stays).
/// Periodic axes too short for 3 cells of cutoff + skin get a thinner skin (skin() is the one in use;
/// zero: rebuild whenever anything moved).
///
/// Row a (the pairs (a, b) of slot a) is entries()[start()[a] .. start()[a + 1]): first the pairs without a
/// periodic image, whose entry is the slot b itself, up to split()[a]; then those across a periodic face,
/// entry = b | code << kCodeBits with shifts()[code] the image shift (code 0 = none, never stored there).
template <class Real>
class VerletList {
 public:
  using Vec = Vec3T<Real>;
  static constexpr std::uint32_t kCodeBits = 27;
  static constexpr std::uint32_t kSlotMask = (std::uint32_t(1) << kCodeBits) - 1;

  void build(const std::vector<Vec>& x, const Domain& domain, Real cutoff, Real skin);

  std::size_t size() const { return order_.size(); }
  Real cutoff() const { return cutoff_; }
  Real skin() const { return skin_; }
  /// Slot s holds particle order()[s].
  const std::vector<std::uint32_t>& order() const { return order_; }
  const std::vector<std::uint32_t>& start() const { return start_; }
  const std::vector<std::uint32_t>& split() const { return split_; }
  const std::vector<std::uint32_t>& entries() const { return entries_; }
  /// Image shifts by the list's code (code 0: none) [m]: d = (x_a − x_b) − shifts()[code].
  const std::array<Vec, 27>& shifts() const { return shifts_; }
  /// The longest row [-].
  std::size_t maxRow() const { return maxRow_; }
  /// Bytes held (capacities of the arrays, with the cell list's) [B].
  std::size_t memoryBytes() const {
    return cells_.memoryBytes() + sizeof(Vec) * xRef_.capacity() +
           sizeof(std::uint32_t) * (order_.capacity() + start_.capacity() + split_.capacity() +
                                    entries_.capacity() + rowPlain_.capacity() + rowAcross_.capacity());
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
  /// f(a, b, d, r2) with slots a, b, d = (xs[a] − xs[b]) − shift, r2 = |d|².
  template <class F>
  void forEachPair(const std::vector<Vec>& xs, F&& f) const {
    const Real c2 = cutoff_ * cutoff_;
    for (std::size_t a = 0; a + 1 < start_.size(); ++a)
      for (std::uint32_t k = start_[a]; k < start_[a + 1]; ++k) {
        const std::uint32_t b = entries_[k] & kSlotMask;
        const Vec d = (xs[a] - xs[b]) - shifts_[entries_[k] >> kCodeBits];
        const Real r2 = d.squaredNorm();
        if (r2 < c2) f(a, std::size_t(b), d, r2);
      }
  }

 private:
  CellList<Real> cells_;
  Real cutoff_ = 0, skin_ = 0, freshLimit2_ = 0;
  std::array<bool, 3> periodic_{false, false, false};
  Vec len_ = Vec::Ones(), halfLen_ = Vec::Ones(), invLen_ = Vec::Ones();
  std::array<Vec, 27> shifts_{};
  std::vector<std::uint32_t> order_;
  std::vector<Vec> xRef_;  ///< positions at the build, by slot (wrapped into the box)
  std::vector<std::uint32_t> start_, split_, entries_;
  std::vector<std::uint32_t> rowPlain_, rowAcross_;  ///< scratch of build(): one row's entries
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
