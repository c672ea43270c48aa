// The simulation box: an axis-aligned box [lo, hi) with any subset of axes periodic (minimum image).
// Non-periodic axes are open: particles may leave the box (the cell list clamps them into its edge cells,
// which keeps the neighbour search exact; walls come from the coupling).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace demsph::sph {

template <class Real>
using Vec3T = Eigen::Matrix<Real, 3, 1>;

struct Domain {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d hi = Eigen::Vector3d::Ones();  ///< [m]
  std::array<bool, 3> periodic{false, false, false};

  Eigen::Vector3d length() const { return hi - lo; }

  /// The periodic image of the separation d closest to zero, per periodic axis.
  template <class Real>
  Vec3T<Real> minimumImage(Vec3T<Real> d) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const Real len = Real(hi[k] - lo[k]);
      d[k] -= len * std::nearbyint(d[k] / len);
    }
    return d;
  }
  /// Map a position into [lo, hi) along the periodic axes.
  template <class Real>
  void wrap(Vec3T<Real>& x) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const Real len = Real(hi[k] - lo[k]);
      Real y = x[k] - Real(lo[k]);
      y -= len * std::floor(y / len);
      if (y >= len) y -= len;  // rounding of floor for y just below a multiple of len
      x[k] = Real(lo[k]) + y;
    }
  }
};

}  // namespace demsph::sph
