// Scenes and independent references shared by the SPH physics tests (verification/sph_physics) and the SPH
// benchmark (benchmarks/sph_bench.cpp): periodic lattices of fluid particles, the PEG300-like fluid of the
// paper's validation (Nassauer, Liedke & Kuna 2016, §5, doi 10.1007/s40571-015-0097-9), and lattice sums of
// the Morris viscous operator (Morris, Fox & Zhu 1997, doi 10.1006/jcph.1997.5776, Eq. 8) that predict what
// the discrete method must do without running the solver's loops or its integrator.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "kernels/eos/tait.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "kernels/viscosity/morris.hpp"
#include "sph/domain.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/fluid_state.hpp"

namespace demsph::verification {

/// The fluid of the paper's validation (method.md §5): PEG300, ρ0 = 1130 kg/m³, η = 0.09 Pa s, B = 1e7 Pa,
/// χ = 1 (c = 94.07 m/s), h = 1.5 l.
struct PaperFluid {
  static constexpr double rho0 = 1130.0;  ///< [kg/m³]
  static constexpr double eta = 0.09;     ///< [Pa s]
  static constexpr double B = 1e7;        ///< [Pa]
  static constexpr double chi = 1.0;      ///< [-]
  static constexpr double hRatio = 1.5;   ///< h / l [-]

  static sph::FluidParams params(double spacing) {
    sph::FluidParams p;
    p.spacing = spacing;
    p.hRatio = hRatio;
    p.eos.rho0 = rho0;
    p.eos.B = B;
    p.eos.chi = chi;
    return p;
  }
};

/// Reproducible uniform numbers: std::mt19937_64 is fully specified by the standard, the mapping to [−1, 1)
/// is ours (the standard distributions are implementation-defined).
class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  ///< [0, 1)
  double symmetric() { return 2.0 * uniform() - 1.0; }                           ///< [−1, 1)

 private:
  std::mt19937_64 engine_;
};

/// A fully periodic box [0, n_k l) holding n_x × n_y × n_z lattice sites at the cell centres.
inline sph::Domain periodicBox(int nx, int ny, int nz, double spacing) {
  sph::Domain d;
  d.lo.setZero();
  d.hi = Eigen::Vector3d(nx * spacing, ny * spacing, nz * spacing);
  d.periodic = {true, true, true};
  return d;
}

/// Simple-cubic lattice (x fastest) at the cell centres, each site displaced by jitter·l·U(−1, 1)³, at rest,
/// density rho.
template <class Real>
sph::FluidState<Real> latticeState(int nx, int ny, int nz, double spacing, double rho, double jitter = 0.0,
                                   std::uint64_t seed = 1) {
  Sampler s(seed);
  sph::FluidState<Real> st;
  st.x.reserve(std::size_t(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double dx = jitter * s.symmetric(), dy = jitter * s.symmetric(), dz = jitter * s.symmetric();
        st.x.emplace_back(Real((i + 0.5 + dx) * spacing), Real((j + 0.5 + dy) * spacing),
                          Real((k + 0.5 + dz) * spacing));
      }
  st.resize(st.x.size());
  std::fill(st.rho.begin(), st.rho.end(), Real(rho));
  return st;
}

/// Lattice sites across a periodic axis so that it holds 3 cells of the cell list (edge >= the cutoff) and
/// leaves the Verlet list a skin of at least 0.1 l: ceil(3 support h / l + 0.3).
template <class Kernel>
int minimumSites(double hRatio = PaperFluid::hRatio) {
  return static_cast<int>(std::ceil(3.0 * Kernel::support * hRatio + 0.3 - 1e-9));
}

/// Decay rate λ(k) [1/s] of a velocity Fourier mode exp(i k·r) (any polarisation) under the Morris viscous
/// term alone on an infinite simple-cubic lattice of spacing l at uniform density ρ0 (particle mass ρ0 l³):
///   dv_a/dt = Σ_b m (2η) r dW/dr / (ρ0² (r² + 0.01 h²)) (v_a − v_b)   ⇒   dv/dt = −λ(k) v,
///   λ(k) = −2 ν l³ Σ_b [r dW/dr / (r² + 0.01 h²)] (1 − cos(k·r_b)),   ν = η/ρ0,
/// a plain sum over the lattice sites within the support (no cell list, no solver, no integrator).
template <class Kernel>
double morrisLatticeDecayRate(const Eigen::Vector3d& k, double spacing, double nu,
                              double hRatio = PaperFluid::hRatio) {
  const double h = hRatio * spacing;
  const double support = Kernel::support * h;
  const int reach = static_cast<int>(std::ceil(Kernel::support * hRatio)) + 1;
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int m = -reach; m <= reach; ++m) {
        if (i == 0 && j == 0 && m == 0) continue;
        const Eigen::Vector3d r = spacing * Eigen::Vector3d(i, j, m);
        const double rn = r.norm();
        if (!(rn < support)) continue;
        const double dWdr = kernels::kernelDWdr<Kernel>(rn, h);
        sum += rn * dWdr / (rn * rn + 0.01 * h * h) * (1.0 - std::cos(k.dot(r)));
      }
  return -2.0 * nu * spacing * spacing * spacing * sum;
}

/// The integrator of FluidSolver::step (LIGGGHTS fix nve/sph) applied to a mode dv/dt = −λ v. The stored
/// acceleration is the one of the previous rate evaluation, made with v_est: with z = λ dt and b = dt·a,
///   b_{n+1} = −z (v_n + b_n),   v_{n+1} = v_n + (b_n + b_{n+1}) / 2,
/// a two-step recursion [v, b]_{n+1} = M [v, b]_n with M = [[1 − z/2, (1 − z)/2], [−z, −z]]. It is stable for
/// z < 1 (Jury: |det M| = z/2 < 1, 1 − tr M + det M = 2 − 2z > 0), half the z < 2 of Heun's method.
struct ViscousModeIntegrator {
  double z;  ///< λ dt [-]
  /// The amplitude after n steps from v_0 = 1 with b_0 = −z (the solver's constructor evaluates the rates
  /// with the initial velocities).
  double amplitude(int steps) const {
    double v = 1.0, b = -z;
    for (int n = 0; n < steps; ++n) {
      const double bNext = -z * (v + b);
      v = v + 0.5 * (b + bNext);
      b = bNext;
    }
    return v;
  }
  /// The largest modulus of the eigenvalues of M: the asymptotic growth factor per step.
  double spectralRadius() const {
    // μ² − (1 − 3z/2) μ − z/2 = 0: real roots (the discriminant (1 − 3z/2)² + 2z is positive).
    const double t = 1.0 - 1.5 * z;
    const double disc = std::sqrt(t * t + 2.0 * z);
    return std::max(std::abs(0.5 * (t + disc)), std::abs(0.5 * (t - disc)));
  }
};

/// The periodic shear wave of the tests (shear_wave_test.cpp) and the benchmark: u_x = U sin(k z) in a box
/// thin in x and y (minimumSites across), whole wavelengths along z, PEG300 with the Morris viscosity, run
/// with dt = (the smallest limit, rounded down to a whole number of steps) until ν k² t = decay.
struct ShearWaveScene {
  static constexpr double wavelength = 20e-6;  ///< [m]
  static constexpr double U = 0.01;            ///< amplitude [m/s]: Mach 1e-4, the layers shift by 1e-3 l
  static constexpr double decay = 1.0;         ///< ν k² t at the end [-]
};

struct ShearWaveResult {
  double measured = 0;       ///< projected amplitude / U at the end
  double predicted = 0;      ///< the lattice sum λ_d(k) through the integrator's recursion
  double continuum = 0;      ///< exp(−ν k² t)
  double shapeResidual = 0;  ///< RMS of v_x − A sin(kz) and of v_y, v_z, relative to A
  std::size_t particles = 0;
  int steps = 0;
  double error() const { return measured / continuum - 1.0; }
};

template <class Kernel, class Real>
ShearWaveResult shearWave(int perWavelength) {
  using S = ShearWaveScene;
  const double l = S::wavelength / perWavelength;
  const int across = minimumSites<Kernel>();
  // Along z: whole wavelengths, at least `across` sites (at 10 per wavelength the quintic needs two).
  const int waves = (across + perWavelength - 1) / perWavelength;
  const int nz = waves * perWavelength;
  const double k = 2.0 * std::numbers::pi / S::wavelength;

  sph::FluidState<Real> s = latticeState<Real>(across, across, nz, l, PaperFluid::rho0);
  for (std::size_t i = 0; i < s.size(); ++i)
    s.v[i] = sph::Vec3T<Real>(Real(S::U * std::sin(k * double(s.x[i][2]))), Real(0), Real(0));
  sph::FluidSolver<Kernel, kernels::TaitEos, kernels::MorrisViscosity, Real> solver(
      PaperFluid::params(l), {PaperFluid::eta}, periodicBox(across, across, nz, l), s);

  const double nu = PaperFluid::eta / PaperFluid::rho0;
  const double tEnd = S::decay / (nu * k * k);
  const int steps = static_cast<int>(std::ceil(tEnd / solver.limits().min()));
  const double dt = tEnd / steps;
  for (int n = 0; n < steps; ++n) solver.step(dt);

  const auto& st = solver.state();
  double num = 0, den = 0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double sn = std::sin(k * double(st.x[i][2]));
    num += double(st.v[i][0]) * sn;
    den += sn * sn;
  }
  ShearWaveResult r;
  const double amplitude = num / den;
  double res2 = 0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double sn = std::sin(k * double(st.x[i][2]));
    const double ex = double(st.v[i][0]) - amplitude * sn;
    res2 += ex * ex + double(st.v[i][1]) * double(st.v[i][1]) + double(st.v[i][2]) * double(st.v[i][2]);
  }
  r.measured = amplitude / S::U;
  r.shapeResidual = std::sqrt(res2 / double(st.size())) / std::abs(amplitude);
  const double lambda = morrisLatticeDecayRate<Kernel>(Eigen::Vector3d(0, 0, k), l, nu);
  r.predicted = ViscousModeIntegrator{lambda * dt}.amplitude(steps);
  r.continuum = std::exp(-S::decay);
  r.particles = st.size();
  r.steps = steps;
  return r;
}

}  // namespace demsph::verification
