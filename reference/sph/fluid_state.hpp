// Fluid particle storage, structure of arrays. All particles have the same mass ρ0·l³ (paper §3).
#pragma once

#include <vector>

#include "sph/domain.hpp"

namespace demsph::sph {

template <class Real>
struct FluidState {
  std::vector<Vec3T<Real>> x;  ///< positions [m]
  std::vector<Vec3T<Real>> v;  ///< velocities [m/s]
  std::vector<Vec3T<Real>> a;  ///< accelerations [m/s²] (from the last rate evaluation)
  std::vector<Real> rho;       ///< densities [kg/m³]
  std::vector<Real> drho;      ///< dρ/dt [kg/(m³ s)] (from the last rate evaluation)
  std::vector<Real> p;         ///< pressures [Pa] (from the last rate evaluation)
  Real mass = 0;               ///< mass per particle [kg]

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    x.resize(n);
    v.resize(n, Vec3T<Real>::Zero());
    a.resize(n, Vec3T<Real>::Zero());
    rho.resize(n);
    drho.resize(n, Real(0));
    p.resize(n, Real(0));
  }
};

}  // namespace demsph::sph
