// Implementation of CellList and VerletList (see neighbour_search.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace demsph::sph {

namespace detail {
// Half stencil: 13 of the 26 neighbour offsets, one of each pair {s, −s}.
inline constexpr int kHalfStencil[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                                            {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                                            {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};

template <class Real>
std::array<Vec3T<Real>, 27> imageShifts(const Domain& domain) {
  std::array<Vec3T<Real>, 27> s{};
  for (int code = 0; code < 27; ++code) {
    const int n[3] = {code % 3 - 1, (code / 3) % 3 - 1, code / 9 - 1};
    for (int k = 0; k < 3; ++k)
      // The same product minimumImage forms: Real(len) · nearbyint(d/len), with n ∈ {−1, 0, 1}.
      s[code][k] = domain.periodic[k] ? Real(domain.hi[k] - domain.lo[k]) * Real(n[k]) : Real(0);
  }
  return s;
}
}  // namespace detail

template <class Real>
void CellList<Real>::build(const std::vector<Vec3T<Real>>& x, const Domain& domain, Real cutoff, int reach) {
  if (!(cutoff > Real(0))) throw std::invalid_argument("CellList: cutoff must be positive");
  if (reach < 1 || reach > 4) throw std::invalid_argument("CellList: reach must be 1 … 4");
  if (x.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("CellList: more than 2^32 - 1 particles");
  domain_ = domain;
  cutoff_ = cutoff;
  reach_ = reach;
  const Eigen::Vector3d len = domain.length();
  for (int k = 0; k < 3; ++k) {
    const int n = std::max(1, static_cast<int>(std::floor(len[k] / static_cast<double>(cutoff))));
    if (domain.periodic[k] && n < 3) {
      throw std::invalid_argument("CellList: periodic axis " + std::string(1, "xyz"[k]) + " has length " +
                                  std::to_string(len[k]) + " m < 3 × cutoff " + std::to_string(cutoff) +
                                  " m; the minimum-image search needs at least 3 cells");
    }
    // Cells of edge >= cutoff / reach (a periodic axis then has >= 3 reach >= 2 reach + 1 of them).
    const int sub = std::max(1, static_cast<int>(std::floor(reach * len[k] / static_cast<double>(cutoff))));
    n_[k] = std::min(sub, 1 << 10);
    cellSize_[k] = Real(len[k] / n_[k]);
  }
  stencil_.clear();
  if (reach == 1) {
    for (const auto& o : detail::kHalfStencil) stencil_.push_back({o[0], o[1], o[2]});
  } else {
    // One of each {s, −s}: the offsets after 0 in z-major lexicographic order.
    for (int dz = 0; dz <= reach; ++dz)
      for (int dy = (dz == 0 ? 0 : -reach); dy <= reach; ++dy)
        for (int dx = (dz == 0 && dy == 0 ? 1 : -reach); dx <= reach; ++dx) stencil_.push_back({dx, dy, dz});
  }
  shifts_ = detail::imageShifts<Real>(domain);
  const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  cellStart_.assign(cells + 1, 0);
  cellOf_.resize(x.size());
  const Vec3T<Real> lo = domain.lo.cast<Real>(), hi = domain.hi.cast<Real>();
  bool inside = true;
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(x.size());
  // The cell of each particle (in parallel: each writes its own), then the counting sort (serial).
#pragma omp parallel for schedule(static) reduction(&& : inside)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    int c[3];
    for (int k = 0; k < 3; ++k) {
      const int ci = static_cast<int>(std::floor((x[i][k] - lo[k]) / cellSize_[k]));
      if (domain.periodic[k]) {
        if (x[i][k] >= lo[k] && x[i][k] < hi[k]) {
          c[k] = std::clamp(ci, 0, n_[k] - 1);  // the rounding of the division may give n for x just below hi
        } else {
          inside = false;
          c[k] = ((ci % n_[k]) + n_[k]) % n_[k];
        }
      } else {
        c[k] = std::clamp(ci, 0, n_[k] - 1);
      }
    }
    cellOf_[i] = static_cast<std::uint32_t>((c[2] * n_[1] + c[1]) * n_[0] + c[0]);
  }
  for (std::size_t i = 0; i < x.size(); ++i) ++cellStart_[cellOf_[i] + 1];
  inside_ = inside;
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  order_.resize(x.size());
  // cellStart_[c] is used as the fill pointer of cell c, then shifted back by one cell.
  for (std::size_t i = 0; i < x.size(); ++i) order_[cellStart_[cellOf_[i]]++] = static_cast<std::uint32_t>(i);
  for (std::size_t c = cells; c > 0; --c) cellStart_[c] = cellStart_[c - 1];
  cellStart_[0] = 0;
}

template <class Real>
int CellList<Real>::halfStencil(int c, int* cells, int* codes) const {
  const int nx = n_[0], ny = n_[1];
  const int cc[3] = {c % nx, (c / nx) % ny, c / (nx * ny)};
  int m = 0;
  for (const auto& s : stencil_) {
    int q[3], code = 0, weight = 1;
    bool skip = false;
    for (int k = 0; k < 3; ++k) {
      q[k] = cc[k] + s[k];
      int image = 0;
      if (q[k] < 0 || q[k] >= n_[k]) {
        if (!domain_.periodic[k]) {
          skip = true;
          break;
        }
        image = q[k] < 0 ? -1 : 1;  // the neighbour lies across the face: d = x_a − x_b ≈ image · L
        q[k] -= image * n_[k];
      }
      code += (image + 1) * weight;
      weight *= 3;
    }
    if (skip) continue;
    const int nc = (q[2] * ny + q[1]) * nx + q[0];
    if (cellStart_[nc] == cellStart_[nc + 1]) continue;
    cells[m] = nc;
    codes[m] = code;
    ++m;
  }
  return m;
}

template <class Real>
std::vector<std::uint32_t> CellList<Real>::cellCuts(std::size_t chunks) const {
  const std::uint32_t cells = cellCount();
  std::vector<std::uint32_t> cut(chunks + 1, cells);
  cut[0] = 0;
  const std::size_t n = order_.size();
  for (std::size_t k = 1; k < chunks; ++k) {
    const std::uint32_t slot = std::uint32_t(k * n / chunks);
    cut[k] = std::uint32_t(std::lower_bound(cellStart_.begin(), cellStart_.begin() + cells, slot) -
                           cellStart_.begin());
    cut[k] = std::max(cut[k], cut[k - 1]);
  }
  return cut;
}

template <class Real>
template <class F>
void CellList<Real>::forEachCandidateInCells(std::uint32_t cellBegin, std::uint32_t cellEnd, F&& f) const {
  std::vector<int> nbCell(stencil_.size()), nbCode(stencil_.size());
  for (std::uint32_t c = cellBegin; c < cellEnd; ++c) {
    const std::uint32_t b0 = cellStart_[c], b1 = cellStart_[c + 1];
    if (b0 == b1) continue;
    const int m = halfStencil(int(c), nbCell.data(), nbCode.data());
    for (std::uint32_t a = b0; a < b1; ++a) {
      for (std::uint32_t b = a + 1; b < b1; ++b) f(a, b, kNoShift);
      for (int t = 0; t < m; ++t) {
        const std::uint32_t e0 = cellStart_[nbCell[t]], e1 = cellStart_[nbCell[t] + 1];
        for (std::uint32_t b = e0; b < e1; ++b) f(a, b, nbCode[t]);
      }
    }
  }
}

template <class Real>
template <class F>
void CellList<Real>::forEachPair(const std::vector<Vec3T<Real>>& x, F&& f) const {
  forEachPairInCells(x, 0, cellCount(), f);
}

template <class Real>
template <class F>
void CellList<Real>::forEachPairInCells(const std::vector<Vec3T<Real>>& x, std::uint32_t cellBegin,
                                        std::uint32_t cellEnd, F&& f) const {
  const Real c2 = cutoff_ * cutoff_;
  if (inside_) {
    forEachCandidateInCells(cellBegin, cellEnd, [&](std::uint32_t a, std::uint32_t b, int code) {
      const std::uint32_t i = order_[a], j = order_[b];
      const Vec3T<Real> d = (x[i] - x[j]) - shifts_[code];
      const Real r2 = d.squaredNorm();
      if (r2 < c2) f(std::size_t(i), std::size_t(j), d, r2);
    });
  } else {
    forEachCandidateInCells(cellBegin, cellEnd, [&](std::uint32_t a, std::uint32_t b, int) {
      const std::uint32_t i = order_[a], j = order_[b];
      const Vec3T<Real> d = domain_.minimumImage<Real>(x[i] - x[j]);
      const Real r2 = d.squaredNorm();
      if (r2 < c2) f(std::size_t(i), std::size_t(j), d, r2);
    });
  }
}

template <class Real>
void VerletList<Real>::build(const std::vector<Vec>& x, const Domain& domain, Real cutoff, Real skin) {
  if (!(cutoff > Real(0))) throw std::invalid_argument("VerletList: cutoff must be positive");
  if (!(skin >= Real(0))) throw std::invalid_argument("VerletList: skin must be >= 0");
  if (x.size() > kSlotMask) throw std::invalid_argument("VerletList: more than 2^27 - 1 particles");
  const Eigen::Vector3d len = domain.length();
  // A periodic axis needs 3 cells of edge cutoff + skin; thin the skin where the box is short (the factor
  // 1 − 1e-6 keeps floor(len / (cutoff + skin)) at 3 despite the rounding of cutoff + skin, also in float).
  double s = skin;
  for (int k = 0; k < 3; ++k)
    if (domain.periodic[k]) s = std::min(s, len[k] / 3.0 * (1.0 - 1e-6) - double(cutoff));
  cutoff_ = cutoff;
  skin_ = Real(std::max(0.0, s));
  const Real half = Real(0.5) * skin_ * Real(1 - 1e-3);
  freshLimit2_ = half * half;
  periodic_ = domain.periodic;
  for (int k = 0; k < 3; ++k) {
    len_[k] = Real(len[k]);
    halfLen_[k] = Real(0.5) * len_[k];
    invLen_[k] = Real(1) / len_[k];
  }
  {
    // The list's codes: (cell-list code + 14) mod 27: "no image" is 0, and its entries are plain slots.
    const auto cellShifts = detail::imageShifts<Real>(domain);
    for (int code = 0; code < 27; ++code) shifts_[(code + 14) % 27] = cellShifts[code];
  }

  // wrap() may round lo + y up to hi: such a coordinate is moved one ulp below hi (image() and the
  // skin's margin absorb an ulp).
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(x.size());
  xRef_.resize(x.size());  // first by particle, then permuted into slot order
  const Vec lo = domain.lo.cast<Real>(), hi = domain.hi.cast<Real>();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    Vec w = x[i];
    domain.wrap<Real>(w);
    for (int k = 0; k < 3; ++k) {
      if (!domain.periodic[k]) continue;
      if (!(w[k] >= lo[k])) w[k] = lo[k];
      if (!(w[k] < hi[k])) w[k] = std::nextafter(hi[k], lo[k]);
    }
    xRef_[i] = w;
  }
  cells_.build(xRef_, domain, cutoff_ + skin_, 2);  // throws for periodic axes shorter than 3 cutoff
  if (!cells_.insideBox()) throw std::logic_error("VerletList: wrapped positions outside the box");
  order_ = cells_.order();
  {
    // xRef_[s] = (by particle)[order_[s]], in place, cycle by cycle (a bit per particle, no second array).
    std::vector<bool> done(x.size(), false);
    for (std::size_t first = 0; first < x.size(); ++first) {
      if (done[first]) continue;
      const Vec saved = xRef_[first];
      std::size_t s2 = first;
      while (true) {
        done[s2] = true;
        const std::size_t from = order_[s2];
        if (from == first) {
          xRef_[s2] = saved;
          break;
        }
        xRef_[s2] = xRef_[from];
        s2 = from;
      }
    }
  }

  // Chunks of whole cells, cut where the slot count passes k · n / chunks.
  const std::size_t chunkCount = chunkCountFor(x.size());
  const std::vector<std::uint32_t> cellCut = cells_.cellCuts(chunkCount);
  chunks_.resize(chunkCount);
  // The expected pairs per particle in a uniform box (for the first reservation), plus 20 %.
  const double volume = len[0] * len[1] * len[2];
  const double rl = double(cutoff_ + skin_);
  const double pairsPerSlot = 1.2 * 0.5 * double(x.size()) / volume * 4.18879020478639 * rl * rl * rl;
  const std::ptrdiff_t chunkTotal = static_cast<std::ptrdiff_t>(chunkCount);
#pragma omp parallel
  {
    std::vector<std::uint32_t> plain, across;  // one row's entries (per thread)
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t k = 0; k < chunkTotal; ++k)
      buildChunk(chunks_[k], plain, across, cellCut[k], cellCut[k + 1], pairsPerSlot);
  }
  maxRow_ = 0;
  std::size_t total = 0;
  for (const Chunk& c : chunks_) {
    maxRow_ = std::max(maxRow_, c.maxRow);
    total += c.entries.size();
  }
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("VerletList: more than 2^32 - 1 pairs");
}

template <class Real>
void VerletList<Real>::buildChunk(Chunk& chunk, std::vector<std::uint32_t>& plainRow,
                                  std::vector<std::uint32_t>& acrossRow, std::uint32_t cellBegin,
                                  std::uint32_t cellEnd, double pairsPerSlot) const {
  const auto& cellStart = cells_.cellStart();
  const auto& cellShifts = cells_.shifts();
  const std::uint32_t n = static_cast<std::uint32_t>(order_.size());
  chunk.first = cellStart[cellBegin];
  chunk.last = cellStart[cellEnd];
  const std::uint32_t rows = chunk.last - chunk.first;
  chunk.start.assign(rows + 1, 0);
  chunk.split.assign(rows, 0);
  if (chunk.entries.capacity() == 0) chunk.entries.reserve(std::size_t(pairsPerSlot * rows) + 64);
  chunk.entries.clear();
  chunk.maxRow = 0;
  const Real list2 = (cutoff_ + skin_) * (cutoff_ + skin_);
  // The cover: how far forward (fwd) and back (back) of `first`, cyclically, the named slots reach.
  std::uint32_t fwd = rows, back = 0;
  auto reach = [&](std::uint32_t b) {
    const std::uint32_t o = b >= chunk.first ? b - chunk.first : b + (n - chunk.first);
    if (o <= n / 2)
      fwd = std::max(fwd, o + 1);
    else
      back = std::max(back, n - o);
  };
  // Row by row: the candidates of the own cell and of the half-stencil cells, kept without a branch (the slot
  // is written, the count advances if the pair is close enough); the pairs across a face go after the others.
  std::vector<int> nbCell(cells_.stencilSize()), nbCode(cells_.stencilSize());
  for (std::uint32_t c = cellBegin; c < cellEnd; ++c) {
    const std::uint32_t b0 = cellStart[c], b1 = cellStart[c + 1];
    if (b0 == b1) continue;
    const int m = cells_.halfStencil(int(c), nbCell.data(), nbCode.data());
    std::size_t candidates = b1 - b0;
    for (int t = 0; t < m; ++t) candidates += cellStart[nbCell[t] + 1] - cellStart[nbCell[t]];
    if (plainRow.size() < candidates) {
      plainRow.resize(candidates);
      acrossRow.resize(candidates);
    }
    std::uint32_t* plain = plainRow.data();
    std::uint32_t* across = acrossRow.data();
    for (std::uint32_t a = b0; a < b1; ++a) {
      const Vec xa = xRef_[a];
      std::uint32_t nPlain = 0, nAcross = 0;
      for (std::uint32_t b = a + 1; b < b1; ++b) {
        plain[nPlain] = b;
        nPlain += std::uint32_t((xa - xRef_[b]).squaredNorm() < list2);
      }
      for (int t = 0; t < m; ++t) {
        const std::uint32_t e0 = cellStart[nbCell[t]], e1 = cellStart[nbCell[t] + 1];
        if (nbCode[t] == kNoShift) {
          for (std::uint32_t b = e0; b < e1; ++b) {
            plain[nPlain] = b;
            nPlain += std::uint32_t((xa - xRef_[b]).squaredNorm() < list2);
          }
        } else {
          const Vec xs = xa - cellShifts[nbCode[t]];
          const std::uint32_t tag = std::uint32_t((nbCode[t] + 14) % 27) << kCodeBits;
          for (std::uint32_t b = e0; b < e1; ++b) {
            across[nAcross] = b | tag;
            nAcross += std::uint32_t((xs - xRef_[b]).squaredNorm() < list2);
          }
        }
      }
      for (std::uint32_t t = 0; t < nPlain; ++t) reach(plain[t]);
      for (std::uint32_t t = 0; t < nAcross; ++t) reach(across[t] & kSlotMask);
      const std::uint32_t row = a - chunk.first;
      chunk.start[row] = static_cast<std::uint32_t>(chunk.entries.size());
      chunk.entries.insert(chunk.entries.end(), plain, plain + nPlain);
      chunk.split[row] = static_cast<std::uint32_t>(chunk.entries.size());
      chunk.entries.insert(chunk.entries.end(), across, across + nAcross);
      chunk.maxRow = std::max<std::size_t>(chunk.maxRow, nPlain + nAcross);
    }
  }
  chunk.start[rows] = static_cast<std::uint32_t>(chunk.entries.size());
  if (std::size_t(fwd) + back >= n) {
    chunk.base = 0;
    chunk.span = n;
  } else {
    chunk.base = chunk.first >= back ? chunk.first - back : chunk.first + (n - back);
    chunk.span = fwd + back;
  }
}

}  // namespace demsph::sph
