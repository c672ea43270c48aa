// Monaghan's artificial viscosity in the form LIGGGHTS 3.8 uses (pair sph/artVisc/tensCorr; Monaghan,
// Annu. Rev. Astron. Astrophys. 30 (1992) 543), applied only to approaching pairs (v_ab·r_ab < 0):
//   Π_ab = (−α c μ_ab + β μ_ab²) · 2/(ρ_a + ρ_b),   μ_ab = h v_ab·r_ab / (r² + η_art),
//   dv_a/dt += −m_b Π_ab ∇_a W_ab.
// η_art is an absolute squared length (LIGGGHTS' artViscEta; default 0.01 h²). In shear only half of the
// pairs approach, so the continuum kinematic viscosity is ν ≈ α h c / 20 in 3D (not /10; see issue 6).
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "kernels/viscosity/morris.hpp"

namespace demsph::kernels {

struct ArtificialViscosityLiggghts {
  static constexpr std::string_view name = "artificial_liggghts";
  struct Params {
    double alpha = 1.0;  ///< α [-]
    double beta = 0.0;   ///< β [-]
    double etaArt = -1;  ///< η_art [m²]; negative: 0.01 h²
  };
  template <class Real>
  using Pair = MorrisViscosity::Pair<Real>;

  /// η_art [m²] for the smoothing length h [m]: the set value, or LIGGGHTS' default 0.01 h² (the one place it
  /// is written; the column form of the fluid's fast pair loop uses it too).
  template <class Real>
  static Real etaArtOf(const Params& p, Real h) {
    return p.etaArt >= 0.0 ? Real(p.etaArt) : Real(0.01) * h * h;
  }

  template <class Real>
  static Eigen::Matrix<Real, 3, 1> acceleration(const Params& p, const Pair<Real>& q) {
    const Real vr = q.vab.dot(q.rab);
    if (!(vr < Real(0))) return Eigen::Matrix<Real, 3, 1>::Zero();
    const Real etaArt = etaArtOf<Real>(p, q.h);
    const Real mu = q.h * vr / (q.r * q.r + etaArt);
    const Real pi = (-Real(p.alpha) * q.c * mu + Real(p.beta) * mu * mu) * Real(2) / (q.rhoA + q.rhoB);
    // ∇_a W_ab = (r_ab/r) dW/dr.
    return (-q.mb * pi * q.dWdr / q.r) * q.rab;
  }
  static double kinematicViscosity(const Params& p, double /*rho0*/, double h, double c) {
    return p.alpha * h * c / 20.0;
  }
};

}  // namespace demsph::kernels
