// Morris viscosity (Morris, Fox & Zhu, J. Comput. Phys. 136 (1997) 214, doi 10.1006/jcph.1997.5776, Eq. 8;
// Nassauer, Liedke & Kuna 2016, Eqs. 18–19). The viscous acceleration of particle a from particle b:
//   dv_a/dt += m_b (η_a + η_b) (r_ab · ∇_a W_ab) / (ρ_a ρ_b (r_ab² + 0.01 h²)) · v_ab
// with r_ab·∇_a W_ab = r · dW/dr. The +0.01 h² regularisation is Morris's (the paper does not say).
// Antisymmetric in a ↔ b with the masses swapped: momentum is conserved pair by pair.
#pragma once

#include <Eigen/Core>
#include <string_view>

namespace demsph::kernels {

struct MorrisViscosity {
  static constexpr std::string_view name = "morris";
  struct Params {
    double eta = 1e-3;  ///< dynamic viscosity η [Pa s]
  };
  /// The pair data a viscosity term may use (all SI).
  template <class Real>
  struct Pair {
    Real mb, rhoA, rhoB;              ///< mass of b [kg], densities [kg/m³]
    Eigen::Matrix<Real, 3, 1> rab;    ///< r_a − r_b [m]
    Eigen::Matrix<Real, 3, 1> vab;    ///< v_a − v_b [m/s]
    Real r, dWdr, h;                  ///< |r_ab| [m], dW/dr [1/m⁴], smoothing length [m]
    Real c;                           ///< speed of sound [m/s]
  };
  /// Acceleration of a [m/s²]; the acceleration of b is −(m_a/m_b) times it.
  template <class Real>
  static Eigen::Matrix<Real, 3, 1> acceleration(const Params& p, const Pair<Real>& q) {
    const Real eta = Real(p.eta);
    const Real s = q.mb * (eta + eta) * q.r * q.dWdr / (q.rhoA * q.rhoB * (q.r * q.r + Real(0.01) * q.h * q.h));
    return s * q.vab;
  }
  /// Kinematic viscosity the term models [m²/s] (for the viscous time-step limit).
  static double kinematicViscosity(const Params& p, double rho0, double /*h*/, double /*c*/) { return p.eta / rho0; }
};

}  // namespace demsph::kernels
