// Packing the fluid's lattice against the bodies' dummy particles before a run (the dummy-particle coupling,
// kernels/coupling/dummy_particles.hpp). The case builder keeps the lattice sites that fill the outside of
// the bodies in volume (scene.cpp), but near a surface that cuts the lattice at a slant, or runs through its
// sites, the kept sites stand closer to the dummy particles than l in places and farther in others. Left so,
// the fluid rearranges itself in a slow creeping flow that takes several viscous times to die out, and a run
// starts with forces that are not the physics'. The packing moves the particles near the bodies to an even
// arrangement first, with the particle-shifting step of SPH relaxation (Lind, Xu, Stansby & Rogers, J.
// Comput. Phys. 231 (2012) 1499, doi 10.1016/j.jcp.2011.10.027, Eq. 9; used as a pre-processing relaxation by
// Zhu, Zhang & Adams, J. Comput. Phys. 433 (2021) 110170):
//   δx_a = −C h² Σ_b V_b ∇_a W_ab,   b over the fluid (V = l³) and the dummy particles (their V_w),
// which moves a particle down the gradient of the particles' concentration Σ_b V_b W_ab, toward the holes.
// On the unbroken lattice the sum is zero, so a lattice the bodies do not cut stays as it was. A move that
// would put a particle inside a body is not made. A particle whose kernel is not filled (Σ_b V_b W_ab below
// kOpenFraction: a free surface or an open boundary) is not moved, so that the packing does not spread the
// fluid out of its region. The dummy particles do not move.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "geometry/convex_polyhedron.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "sph/domain.hpp"

namespace demsph::coupling {

struct PackingResult {
  std::size_t iterations = 0;  ///< shift steps made [-]
  std::size_t moved = 0;       ///< particles that may move (near a body, kernel filled) [-]
  double lastShift = 0.0;      ///< the largest shift of the last step [m]
  /// Particles near a body whose kernel was not filled at the first step (Σ V W < kOpenFraction: a free
  /// surface, an open boundary, or a wall thinner than the kernel support) [-].
  std::size_t open = 0;
  /// The smallest Σ_b V_b W_ab of the particles near a body that the packing moves, at its last step [-]: 1
  /// where the fluid and the dummy particles fill every kernel; less next to a wall thinner than the support.
  double minFill = 1.0;
  /// Particles moved off a surface at the end (kMinStandOffOverL) [-].
  std::size_t nudged = 0;
};

/// Shift coefficient C [-], the largest shift of one step [l], the stop criterion [l], the most steps [-],
/// the open fraction [-]. The largest shift falls from 0.07 l to 0.003 l in the first 50 steps of a grain at
/// R/l = 2 and then drifts (0.004 l after 200): the arrangement is settled, the steps after it shuffle it.
inline constexpr double kPackingCoefficient = 0.2;
inline constexpr double kPackingMaxShiftOverL = 0.1;
inline constexpr double kPackingToleranceOverL = 1e-3;
inline constexpr std::size_t kPackingSteps = 50;
/// The least distance of a packed particle from a body's surface [l].
inline constexpr double kMinStandOffOverL = 0.1;
inline constexpr double kOpenFraction = 0.9;
/// A run warns when the least Σ V W near a body is below this [-]: the lattice with its dummy particles gives
/// 1, a plate one lattice layer thick 0.92 (its fluid misses the second layer of the wall).
inline constexpr double kFilledFraction = 0.97;

/// Pack the fluid particles `x` [m] (moved in place) against the fixed particles `fixedX` of volumes
/// `fixedVolume` [m³], for the kernel `Kernel` at smoothing length h [m] and lattice spacing l [m], in
/// `domain` (periodic images by minimum image), keeping them out of `bodies` (world frame; a body across a
/// periodic boundary is tested against the particle's image nearest its centroid). At most `maxIterations`
/// steps.
template <kernels::SmoothingKernel Kernel>
PackingResult packFluid(std::vector<Eigen::Vector3d>& x, std::span<const Eigen::Vector3d> fixedX,
                        std::span<const double> fixedVolume,
                        std::span<const geometry::ConvexPolyhedron> bodies, const sph::Domain& domain,
                        double h, double l, std::size_t maxIterations = kPackingSteps) {
  using Vec = Eigen::Vector3d;
  PackingResult result;
  const double cutoff = Kernel::support * h;
  const double volume = l * l * l;
  const std::size_t n = x.size(), nf = fixedX.size();
  // The particles that may move: within the support (plus a cell) of a body's bounding sphere.
  std::vector<std::uint32_t> movers;
  for (std::size_t a = 0; a < n; ++a)
    for (const geometry::ConvexPolyhedron& b : bodies) {
      const Vec d = domain.minimumImage<double>(Vec(x[a] - b.centroid()));
      if (d.norm() < b.boundingRadius() + cutoff + l) {
        movers.push_back(std::uint32_t(a));
        break;
      }
    }
  if (movers.empty() || nf == 0) return result;
  auto inside = [&](const Vec& p) {
    for (const geometry::ConvexPolyhedron& b : bodies) {
      const Vec q = b.centroid() + domain.minimumImage<double>(Vec(p - b.centroid()));
      bool in = true;
      for (const geometry::Face& f : b.faces())
        if (f.plane.signedDistance(q) >= 0.0) {
          in = false;
          break;
        }
      if (in) return true;
    }
    return false;
  };
  // A cell grid over all particles (fluid first, then the fixed ones), rebuilt every step.
  std::array<int, 3> dims;
  std::array<double, 3> width;
  for (int k = 0; k < 3; ++k) {
    const double len = domain.hi[k] - domain.lo[k];
    dims[k] = std::max(1, static_cast<int>(std::floor(len / cutoff)));
    width[k] = len / dims[k];
  }
  auto cellOf = [&](const Vec& p) {
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((p[k] - domain.lo[k]) / width[k])), 0, dims[k] - 1);
    return c;
  };
  auto index = [&](const std::array<int, 3>& c) {
    return (std::size_t(c[2]) * std::size_t(dims[1]) + std::size_t(c[1])) * std::size_t(dims[0]) +
           std::size_t(c[0]);
  };
  const std::size_t cells = std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]);
  std::vector<std::uint32_t> start(cells + 1), items(n + nf), fill;

  std::array<int, 3> span;
  for (int k = 0; k < 3; ++k) span[k] = dims[k] >= 3 ? 3 : dims[k];
  std::vector<Vec> shift(movers.size());
  const Vec period = domain.hi - domain.lo, half = 0.5 * period;
  for (Vec& p : x) domain.wrap<double>(p);  // the single-period image below needs every position in the box
  std::vector<Vec> fixedInBox(fixedX.begin(), fixedX.end());
  for (Vec& p : fixedInBox) domain.wrap<double>(p);
  auto position = [&](std::size_t i) -> const Vec& { return i < n ? x[i] : fixedInBox[i - n]; };
  for (std::size_t it = 0; it < maxIterations; ++it) {
    std::fill(start.begin(), start.end(), 0u);
    for (std::size_t i = 0; i < n + nf; ++i) ++start[index(cellOf(position(i))) + 1];
    for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    fill.assign(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n + nf; ++i) items[fill[index(cellOf(position(i)))]++] = std::uint32_t(i);
    double largest = 0.0, minFill = 1.0;
    std::size_t active = 0, open = 0;
    const std::ptrdiff_t nm = std::ptrdiff_t(movers.size());
#pragma omp parallel for schedule(static) reduction(+ : active, open) reduction(min : minFill)
    for (std::ptrdiff_t m = 0; m < nm; ++m) {
      const Vec& xa = x[movers[m]];
      const std::array<int, 3> c = cellOf(xa);
      Vec grad = Vec::Zero();
      double fillSum = kernels::kernelW<Kernel>(0.0, h) * volume;  // the particle's own share
      for (int oz = 0; oz < span[2]; ++oz)
        for (int oy = 0; oy < span[1]; ++oy)
          for (int ox = 0; ox < span[0]; ++ox) {
            std::array<int, 3> cc{span[0] == 3 ? c[0] - 1 + ox : ox, span[1] == 3 ? c[1] - 1 + oy : oy,
                                  span[2] == 3 ? c[2] - 1 + oz : oz};
            bool skip = false;
            for (int k = 0; k < 3; ++k) {
              if (cc[k] >= 0 && cc[k] < dims[k]) continue;
              if (!domain.periodic[k]) skip = true;
              cc[k] = (cc[k] % dims[k] + dims[k]) % dims[k];
            }
            if (skip) continue;
            const std::size_t cell = index(cc);
            for (std::uint32_t s = start[cell]; s < start[cell + 1]; ++s) {
              const std::uint32_t b = items[s];
              if (b == movers[m]) continue;
              Vec d = xa - position(b);  // both in the box: one period at most
              for (int k = 0; k < 3; ++k)
                if (domain.periodic[k]) {
                  if (d[k] > half[k])
                    d[k] -= period[k];
                  else if (d[k] < -half[k])
                    d[k] += period[k];
                }
              const double r = d.norm();
              if (!(r < cutoff) || r == 0.0) continue;
              const double vb = b < n ? volume : fixedVolume[b - n];
              grad += (vb * kernels::kernelDWdr<Kernel>(r, h) / r) * d;
              fillSum += vb * kernels::kernelW<Kernel>(r, h);
            }
          }
      if (fillSum < kOpenFraction) {
        shift[m] = Vec::Zero();
        ++open;
        continue;
      }
      ++active;
      minFill = std::min(minFill, fillSum);
      Vec dx = -kPackingCoefficient * h * h * grad;
      const double len = dx.norm();
      if (len > kPackingMaxShiftOverL * l) dx *= kPackingMaxShiftOverL * l / len;
      shift[m] = dx;
    }
    for (std::size_t m = 0; m < movers.size(); ++m) {  // all shifts from the same positions (Jacobi)
      Vec p = x[movers[m]] + shift[m];
      domain.wrap<double>(p);
      if (inside(p)) continue;
      largest = std::max(largest, shift[m].norm());
      x[movers[m]] = p;
    }
    if (it == 0) result.open = open;
    result.iterations = it + 1;
    result.moved = active;
    result.lastShift = largest;
    result.minFill = minFill;
    if (largest < kPackingToleranceOverL * l) break;
  }
  // No particle starts on or in a surface: one closer than kMinStandOffOverL l to a body, or inside it (the
  // count rule can keep a site just inside a vertex whose cell is mostly outside; the packing leaves a few on
  // the edges of a body whose faces run through the lattice's sites, where the pushes balance) is moved out
  // along the normal of its nearest face to that distance.
  const double standOff = kMinStandOffOverL * l;
  for (const std::uint32_t a : movers) {
    for (const geometry::ConvexPolyhedron& b : bodies) {
      const Vec q = b.centroid() + domain.minimumImage<double>(Vec(x[a] - b.centroid()));
      double outside = -std::numeric_limits<double>::infinity();
      const geometry::Face* nearest = nullptr;
      for (const geometry::Face& f : b.faces()) {
        const double d = f.plane.signedDistance(q);
        if (d > outside) {
          outside = d;
          nearest = &f;
        }
      }
      if (nearest && outside < standOff) {
        Vec p = x[a] + (standOff - outside) * nearest->plane.normal;
        domain.wrap<double>(p);
        x[a] = p;
        ++result.nudged;
      }
    }
  }
  return result;
}

}  // namespace demsph::coupling
