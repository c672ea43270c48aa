// Weakly compressible SPH (Nassauer, Liedke & Kuna 2016, §3, doi 10.1007/s40571-015-0097-9):
//   continuity   dρ_a/dt = Σ_b m_b v_ab·∇_a W_ab                                     (Eq. 16)
//   momentum     dv_a/dt = −Σ_b m_b (p_a/ρ_a² + p_b/ρ_b²) ∇_a W_ab + viscous term + g   (Eqs. 15, 18–19)
//   EOS          p = p(ρ) (Tait, Eq. 17, or linear)
// integrated by Velocity Verlet in the form LIGGGHTS' fix nve/sph uses (the paper's integrator):
//   v½ = v + ½dt a,  v_est = v + dt a,  x += dt v½,  ρ += ½dt dρ/dt;   rates from (x, v_est, ρ);
//   v = v½ + ½dt a,  ρ += ½dt dρ/dt.
// A step starts from the accelerations of the previous evaluation (made with v_est): for a viscous mode
// dv/dt = −λ v that is a two-step recursion, stable for λ dt < 1 (1.34, 1.18, 2.02 × the 0.125 h²/ν limit for
// the cubic spline, Wendland C2, the quintic spline at h = 1.5 l); undamped sound grows by ~0.3 (ω dt)² per
// step at any dt, and the viscosity keeps it bounded (verification/sph_physics/time_step_test.cpp).
//
// Boundary particles (the walls of LIGGGHTS and Morris et al. 1997; fluid.walls): particles [firstBoundary, n)
// enter every pair sum and integrate their density like the fluid, but keep their velocity: after each rate
// evaluation their pair accelerations (less gravity) are kept in boundaryAccelerations() and their a is set
// to zero, so the step moves them at constant velocity with v_est = v (LIGGGHTS: fix setforce 0 0 0).
//
// Variants are template parameters: Kernel (kernels/smoothing), Eos (kernels/eos), Viscosity
// (kernels/viscosity), Real (double or float). The pair terms are evaluated in one pass over the half pairs.
//
// Pair search (setPairSearch), chosen once per rate evaluation, outside the pair loop:
//   verletList (default) the fast path: a half Verlet list with a skin (neighbour_search.hpp), rebuilt
//                        only when a particle has moved more than skin/2; the pair loop runs over private
//                        copies of the particle data sorted by cell (one 64-byte record per particle in
//                        double), so the public state keeps its order; results equal the reference paths to
//                        round-off (the summation order differs), which verification/sph_physics checks.
//   cellList             the straightforward loop over CellList::forEachPair (the reference path);
//   bruteForce           the same loop over forEachPairBruteForce (O(N²), the oracle).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "kernels/eos/tait.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "kernels/viscosity/morris.hpp"
#include "sph/fluid_state.hpp"
#include "sph/neighbour_search.hpp"

namespace demsph::sph {

/// Physical parameters of one fluid (SI).
struct FluidParams {
  double spacing = 1e-6;                              ///< lattice spacing l [m]
  double hRatio = 1.5;                                ///< h / l [-]
  kernels::TaitEos::Params eos;                       ///< ρ0 [kg/m³], B [Pa], χ [-]
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< body force per unit mass [m/s²]

  double h() const { return hRatio * spacing; }
  double mass() const { return eos.rho0 * spacing * spacing * spacing; }
};

/// The three time-step limits of Morris et al. (1997) [s]; see docs/sph.md.
struct TimeStepLimits {
  double acoustic = std::numeric_limits<double>::infinity();  ///< 0.25 h / (c + max|v|)
  double viscous = std::numeric_limits<double>::infinity();   ///< 0.125 h² / ν
  double force = std::numeric_limits<double>::infinity();     ///< 0.25 sqrt(h / max|a|)
  double min() const { return std::min({acoustic, viscous, force}); }
};

/// The default external term of FluidSolver::step: none.
struct NoExternal {
  template <class State, class Velocities>
  void operator()(State&, const Velocities&) const {}
};

/// How the solver finds its pairs (see the header comment). All three give the same rates to round-off.
enum class PairSearch { verletList, cellList, bruteForce };

template <class Kernel, class Eos, class Viscosity, class Real>
class FluidSolver {
 public:
  using Vec = Vec3T<Real>;

  /// Particles from `firstBoundary` on are boundary particles (default: none).
  FluidSolver(const FluidParams& params, const typename Viscosity::Params& viscosity, const Domain& domain,
              FluidState<Real> initial, std::size_t firstBoundary = std::size_t(-1))
      : params_(params), visc_(viscosity), domain_(domain), state_(std::move(initial)) {
    firstBoundary_ = std::min(firstBoundary, state_.x.size());
    state_.mass = Real(params_.mass());
    state_.resize(state_.x.size());
    for (auto& x : state_.x)
      if (outsideBox(x)) domain_.wrap<Real>(x);
    skin_ = kDefaultSkinOverH * params_.h();
    computeRates();
  }

  const FluidState<Real>& state() const { return state_; }
  FluidState<Real>& state() { return state_; }
  const FluidParams& params() const { return params_; }
  const Domain& domain() const { return domain_; }
  double h() const { return params_.h(); }
  double cutoff() const { return Kernel::support * params_.h(); }
  double soundSpeed() const { return Eos::soundSpeed(params_.eos); }
  double kinematicViscosity() const {
    return Viscosity::kinematicViscosity(visc_, params_.eos.rho0, params_.h(), soundSpeed());
  }

  TimeStepLimits limits() const {
    TimeStepLimits t;
    double vmax = 0.0, amax = 0.0;
    for (std::size_t i = 0; i < state_.size(); ++i) {
      vmax = std::max(vmax, double(state_.v[i].norm()));
      amax = std::max(amax, double(state_.a[i].norm()));
    }
    const double h = params_.h();
    t.acoustic = 0.25 * h / (soundSpeed() + vmax);
    const double nu = kinematicViscosity();
    if (nu > 0.0) t.viscous = 0.125 * h * h / nu;
    if (amax > 0.0) t.force = 0.25 * std::sqrt(h / amax);
    return t;
  }

  /// Accelerations, density rates and pressures from the current positions, velocities and densities;
  /// then `external(state, velocities)`, which may add accelerations to state.a (the wall coupling).
  template <class External = NoExternal>
  void computeRates(External&& external = {}) {
    computeRates(state_.v, external);
  }

  /// One Velocity Verlet step; `external` as in computeRates, called once, with the positions at t + dt and
  /// the estimated velocities v + dt a.
  template <class External = NoExternal>
  void step(double dt, External&& external = {}) {
    const Real dtr = Real(dt), half = Real(0.5) * Real(dt);
    const std::size_t n = state_.size();
    vHalf_.resize(n);
    vEst_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      vHalf_[i] = state_.v[i] + half * state_.a[i];
      vEst_[i] = state_.v[i] + dtr * state_.a[i];
      state_.x[i] += dtr * vHalf_[i];
      if (outsideBox(state_.x[i])) domain_.wrap<Real>(state_.x[i]);
      addDensity(i, half * state_.drho[i]);
    }
    computeRates(vEst_, external);
    for (std::size_t i = 0; i < n; ++i) {
      state_.v[i] = vHalf_[i] + half * state_.a[i];
      addDensity(i, half * state_.drho[i]);
    }
  }

  /// ρ_i += increment. In float, the half-step increments of a slow flow fall below half an ulp of ρ ≈ ρ0
  /// (6e-5 kg/m³ at 1130) and would be lost: the sum is compensated (Kahan), the lost low part carried in
  /// rhoCarry_ and added back when it has grown. Double adds plainly (its ulp is 2e-13 kg/m³ at 1130).
  void addDensity(std::size_t i, Real increment) {
    if constexpr (std::is_same_v<Real, float>) {
      if (rhoCarry_.size() != state_.size()) rhoCarry_.assign(state_.size(), Real(0));
      const Real y = increment - rhoCarry_[i];
      const Real t = state_.rho[i] + y;
      rhoCarry_[i] = (t - state_.rho[i]) - y;
      state_.rho[i] = t;
    } else {
      state_.rho[i] += increment;
    }
  }

  /// The first boundary particle (= size(): none) [-].
  std::size_t firstBoundary() const { return firstBoundary_; }
  /// The pair accelerations of the boundary particles in the last rate evaluation (gravity excluded), index
  /// i − firstBoundary() [m/s²]; m times their sum is the fluid's force on a wall.
  const std::vector<Vec>& boundaryAccelerations() const { return boundaryAccel_; }

  /// Pair interactions evaluated in the last rate computation [-].
  std::size_t pairCount() const { return pairs_; }

  // --- The pair search (not physics: every choice gives the same rates to round-off). ---
  void setPairSearch(PairSearch search) {
    search_ = search;
    listBuilt_ = false;
  }
  PairSearch pairSearch() const { return search_; }
  /// Verlet skin [m] (default 0.3 h), used from the next list build on. Zero: rebuild whenever one moved.
  void setSkin(double skin) {
    if (!(skin >= 0.0)) throw std::invalid_argument("FluidSolver::setSkin: skin must be >= 0");
    skin_ = skin;
    listBuilt_ = false;
  }
  /// The skin requested [m]; the list may use a thinner one in a short periodic box (verletList().skin()).
  double skin() const { return skin_; }
  /// Verlet list builds since construction [-] (the fast path rebuilds when a particle moved > skin/2).
  std::size_t listBuilds() const { return builds_; }
  const VerletList<Real>& verletList() const { return list_; }
  /// Bytes held by the solver's arrays (state, integrator scratch, pair search, pair-loop scratch) [B].
  std::size_t memoryBytes() const {
    const auto& s = state_;
    return sizeof(Vec) *
               (s.x.capacity() + s.v.capacity() + s.a.capacity() + vHalf_.capacity() + vEst_.capacity()) +
           sizeof(Vec) * boundaryAccel_.capacity() + sizeof(Real) * (s.rho.capacity() + s.drho.capacity() + s.p.capacity() + rowColumns_.capacity() +
                           rhoCarry_.capacity()) +
           sizeof(Slot) * slots_.capacity() + sizeof(Rate) * rates_.capacity() +
           sizeof(std::uint32_t) * rowSlots_.capacity() + cells_.memoryBytes() + list_.memoryBytes();
  }

  static constexpr double kDefaultSkinOverH = 0.3;

 private:
  /// Outside [lo, hi) along a periodic axis (then wrap() maps it back; inside, wrap() would only round it).
  bool outsideBox(const Vec& x) const {
    for (int k = 0; k < 3; ++k)
      if (domain_.periodic[k] && !(x[k] >= Real(domain_.lo[k]) && x[k] < Real(domain_.hi[k]))) return true;
    return false;
  }

  template <class External>
  void computeRates(const std::vector<Vec>& vel, External& external) {
    const std::size_t n = state_.size();
    for (std::size_t i = 0; i < n; ++i) state_.p[i] = Eos::pressure(params_.eos, state_.rho[i]);
    if (search_ == PairSearch::verletList)
      ratesVerlet(vel);
    else
      ratesReference(vel);
    external(state_, vel);
    if (firstBoundary_ < n) {
      const Vec g = params_.gravity.cast<Real>();
      boundaryAccel_.resize(n - firstBoundary_);
      for (std::size_t i = firstBoundary_; i < n; ++i) {
        boundaryAccel_[i - firstBoundary_] = state_.a[i] - g;
        state_.a[i] = Vec::Zero();
      }
    }
  }

  // The reference paths: the straightforward loop, one pair at a time through the visitor.
  void ratesReference(const std::vector<Vec>& vel) {
    const std::size_t n = state_.size();
    const Real h = Real(params_.h());
    const Real m = state_.mass;
    const Real c = Real(soundSpeed());
    const Vec g = params_.gravity.cast<Real>();
    for (std::size_t i = 0; i < n; ++i) {
      state_.a[i] = g;
      state_.drho[i] = Real(0);
    }
    std::size_t pairs = 0;
    auto pair = [&](std::size_t i, std::size_t j, const Vec& d, Real r2) {
      if (!(r2 > Real(0))) return;  // coincident particles: no direction, no gradient
      ++pairs;
      const Real r = std::sqrt(r2);
      const Real dWdr = kernels::kernelDWdr<Kernel>(r, h);
      const Vec gradW = (dWdr / r) * d;  // ∇_i W_ij
      const Real rhoI = state_.rho[i], rhoJ = state_.rho[j];
      const Vec vij = vel[i] - vel[j];
      // Pressure (Eq. 15), symmetric: momentum conserved pair by pair.
      const Vec aP = (-m * (state_.p[i] / (rhoI * rhoI) + state_.p[j] / (rhoJ * rhoJ))) * gradW;
      // Viscosity (Eq. 18 or the artificial form).
      const typename Viscosity::template Pair<Real> pv{m, rhoI, rhoJ, d, vij, r, dWdr, h, c};
      const Vec aV = Viscosity::acceleration(visc_, pv);
      state_.a[i] += aP + aV;
      state_.a[j] -= aP + aV;
      // Continuity (Eq. 16): the same for both (∇_j W_ji = −∇_i W_ij, v_ji = −v_ij).
      const Real dr = m * vij.dot(gradW);
      state_.drho[i] += dr;
      state_.drho[j] += dr;
    };
    if (search_ == PairSearch::bruteForce) {
      forEachPairBruteForce(state_.x, domain_, Real(cutoff()), pair);
    } else {
      cells_.build(state_.x, domain_, Real(cutoff()));
      cells_.forEachPair(state_.x, pair);
    }
    pairs_ = pairs;
  }

  /// What the pair loop reads of a particle, in one record (64 bytes in double): position (the image near its
  /// position at the list build), velocity, 1/ρ and p/ρ².
  struct Slot {
    Real x, y, z, vx, vy, vz, invRho, pOverRho2;
  };
  /// What it accumulates: acceleration and dρ/dt.
  struct Rate {
    Real ax, ay, az, drho;
  };

  void buildList() {
    list_.build(state_.x, domain_, Real(cutoff()), Real(skin_));
    ++builds_;
    listBuilt_ = true;
  }

  /// Gather the particles into the slots (positions as images near their build positions, v_est, 1/ρ, p/ρ²)
  /// and clear the rates; false, and the gather incomplete, if a particle moved more than skin/2 since the
  /// build.
  bool gather(const std::vector<Vec>& vel) {
    const auto& order = list_.order();
    for (std::size_t s = 0; s < order.size(); ++s) {
      const std::uint32_t i = order[s];
      const Vec xs = list_.image(s, state_.x[i]);
      if (!list_.fresh(s, xs)) return false;
      const Real rho = state_.rho[i];
      slots_[s] = Slot{xs[0],     xs[1],     xs[2],         vel[i][0],
                       vel[i][1], vel[i][2], Real(1) / rho, state_.p[i] / (rho * rho)};
      rates_[s] = Rate{0, 0, 0, 0};
    }
    return true;
  }

  void ratesVerlet(const std::vector<Vec>& vel) {
    const std::size_t n = state_.size();
    if (!listBuilt_ || list_.size() != n) buildList();
    slots_.resize(n);
    rates_.resize(n);
    if (!gather(vel)) {
      buildList();
      gather(vel);
    }
    const auto& order = list_.order();
    pairs_ = pairLoop();
    const Vec g = params_.gravity.cast<Real>();
    for (std::size_t s = 0; s < n; ++s) {
      const std::uint32_t i = order[s];
      state_.a[i] = g + Vec(rates_[s].ax, rates_[s].ay, rates_[s].az);
      state_.drho[i] = rates_[s].drho;
    }
  }

  /// The pair terms over the Verlet list; returns the pairs closer than the cutoff. Generic in the viscosity
  /// (Viscosity::acceleration per pair); the Morris viscosity gets the fused form of pairLoopMorris().
  std::size_t pairLoop() {
    if constexpr (std::is_same_v<Viscosity, kernels::MorrisViscosity>) {
      return pairLoopMorris();
    } else {
      return pairLoopGeneric();
    }
  }

  std::size_t pairLoopGeneric() {
    const Real h = Real(params_.h());
    const Real m = state_.mass;
    const Real c = Real(soundSpeed());
    const Real c2 = Real(cutoff()) * Real(cutoff());
    const auto& start = list_.start();
    const auto& entries = list_.entries();
    const auto& shifts = list_.shifts();
    const std::size_t n = slots_.size();
    const Slot* slot = slots_.data();
    Rate* rate = rates_.data();
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < n; ++a) {
      const Slot si = slot[a];
      Real ax = 0, ay = 0, az = 0, dra = 0;
      const std::uint32_t k1 = start[a + 1];
      for (std::uint32_t k = start[a]; k < k1; ++k) {
        const std::uint32_t e = entries[k];
        const std::uint32_t b = e & VerletList<Real>::kSlotMask;
        const Vec& sh = shifts[e >> VerletList<Real>::kCodeBits];
        const Slot& sj = slot[b];
        const Vec d((si.x - sj.x) - sh[0], (si.y - sj.y) - sh[1], (si.z - sj.z) - sh[2]);
        const Real r2 = d.squaredNorm();
        if (!(r2 < c2) || !(r2 > Real(0))) continue;
        ++pairs;
        const Real r = std::sqrt(r2);
        const Real dWdr = kernels::kernelDWdr<Kernel>(r, h);
        const Vec gradW = (dWdr / r) * d;
        const Vec vij(si.vx - sj.vx, si.vy - sj.vy, si.vz - sj.vz);
        const Vec aP = (-m * (si.pOverRho2 + sj.pOverRho2)) * gradW;
        const Real rhoI = state_.rho[list_.order()[a]], rhoJ = state_.rho[list_.order()[b]];
        const typename Viscosity::template Pair<Real> pv{m, rhoI, rhoJ, d, vij, r, dWdr, h, c};
        const Vec acc = aP + Viscosity::acceleration(visc_, pv);
        const Real dr = m * vij.dot(gradW);
        ax += acc[0];
        ay += acc[1];
        az += acc[2];
        dra += dr;
        rate[b].ax -= acc[0];
        rate[b].ay -= acc[1];
        rate[b].az -= acc[2];
        rate[b].drho += dr;
      }
      rate[a].ax += ax;
      rate[a].ay += ay;
      rate[a].az += az;
      rate[a].drho += dra;
    }
    return pairs;
  }

  /// The Morris-viscosity loop in fused form: the terms of MorrisViscosity::acceleration and the pressure
  /// and continuity terms of ratesReference, regrouped. With F = (dW/dr)/r, so that ∇_a W_ab = F r_ab,
  ///   dv_a/dt += [−m (p_a/ρ_a² + p_b/ρ_b²) F] r_ab + [2 m η F r² / (ρ_a ρ_b (r² + 0.01 h²))] v_ab,
  ///   dρ_a/dt += m F (v_ab · r_ab),
  /// with one division per pair, 1/(r (r² + 0.01 h²)), from which 1/r and 1/(r² + 0.01 h²) follow.
  /// Row by row (the pairs (a, b) of slot a) in three passes: (1) the candidates' separations, the pairs
  /// closer than the cutoff compacted into contiguous columns without a branch; (2) the arithmetic on the
  /// columns (sqrt through Eigen's packet math, the kernel's f'(q) per pair, the rest in a loop the compiler
  /// vectorises); (3) the scatter to b and the sums for a.
  std::size_t pairLoopMorris() {
    const Real h = Real(params_.h());
    const Real invH = Real(1) / h;
    const Real norm = Kernel::template sigma<Real>(3) / kernels::ipow(h, 4);  // dW/dr = norm · f'(q)
    const Real m = state_.mass;
    const Real eps = Real(0.01) * h * h;
    const Real twoEtaM = (Real(visc_.eta) + Real(visc_.eta)) * m;
    const Real c2 = Real(cutoff()) * Real(cutoff());
    const auto& start = list_.start();
    const auto& split = list_.split();
    const auto& entries = list_.entries();
    const auto& shifts = list_.shifts();
    const std::size_t n = slots_.size();
    const Slot* slot = slots_.data();
    Rate* rate = rates_.data();

    const std::size_t stride = (list_.maxRow() + 8) & ~std::size_t(7);
    rowColumns_.resize(kColumns * stride);
    rowSlots_.resize(stride);
    Real* col = rowColumns_.data();
    Real *dxs = col, *dys = col + stride, *dzs = col + 2 * stride, *r2s = col + 3 * stride;
    Real *vxs = col + 4 * stride, *vys = col + 5 * stride, *vzs = col + 6 * stride;
    Real *pps = col + 7 * stride, *irs = col + 8 * stride, *rs = col + 9 * stride, *dWs = col + 10 * stride;
    Real *axs = col + 11 * stride, *ays = col + 12 * stride, *azs = col + 13 * stride,
         *drs = col + 14 * stride;
    std::uint32_t* bs = rowSlots_.data();
    using Column = Eigen::Array<Real, Eigen::Dynamic, 1>;

    std::size_t pairs = 0;
    for (std::size_t a = 0; a < n; ++a) {
      const Slot si = slot[a];
      // (1) Separations; a pair is kept (cnt advances) if 0 < r² < cutoff².
      std::uint32_t cnt = 0;
      const std::uint32_t k0 = start[a], km = split[a], k1 = start[a + 1];
      for (std::uint32_t k = k0; k < km; ++k) {
        const std::uint32_t b = entries[k];
        const Slot& sj = slot[b];
        const Real dx = si.x - sj.x, dy = si.y - sj.y, dz = si.z - sj.z;
        const Real r2 = dx * dx + dy * dy + dz * dz;
        dxs[cnt] = dx;
        dys[cnt] = dy;
        dzs[cnt] = dz;
        r2s[cnt] = r2;
        bs[cnt] = b;
        cnt += std::uint32_t((r2 < c2) & (r2 > Real(0)));
      }
      for (std::uint32_t k = km; k < k1; ++k) {
        const std::uint32_t e = entries[k];
        const std::uint32_t b = e & VerletList<Real>::kSlotMask;
        const Vec& sh = shifts[e >> VerletList<Real>::kCodeBits];
        const Slot& sj = slot[b];
        const Real dx = (si.x - sj.x) - sh[0], dy = (si.y - sj.y) - sh[1], dz = (si.z - sj.z) - sh[2];
        const Real r2 = dx * dx + dy * dy + dz * dz;
        dxs[cnt] = dx;
        dys[cnt] = dy;
        dzs[cnt] = dz;
        r2s[cnt] = r2;
        bs[cnt] = b;
        cnt += std::uint32_t((r2 < c2) & (r2 > Real(0)));
      }
      pairs += cnt;
      for (std::uint32_t t = 0; t < cnt; ++t) {
        const Slot& sj = slot[bs[t]];
        vxs[t] = si.vx - sj.vx;
        vys[t] = si.vy - sj.vy;
        vzs[t] = si.vz - sj.vz;
        pps[t] = si.pOverRho2 + sj.pOverRho2;
        irs[t] = sj.invRho;
      }
      // (2) The pair terms.
      Eigen::Map<Column>(rs, cnt) = Eigen::Map<const Column>(r2s, cnt).sqrt();
      for (std::uint32_t t = 0; t < cnt; ++t) dWs[t] = norm * Kernel::template dfdq<Real>(rs[t] * invH);
      morrisTerms(cnt, r2s, rs, dWs, pps, irs, dxs, dys, dzs, vxs, vys, vzs, axs, ays, azs, drs, eps, m,
                  twoEtaM, si.invRho);
      // (3) Newton's third law for b; the sums for a (Eigen's packet reduction).
      for (std::uint32_t t = 0; t < cnt; ++t) {
        Rate& rb = rate[bs[t]];
        rb.ax -= axs[t];
        rb.ay -= ays[t];
        rb.az -= azs[t];
        rb.drho += drs[t];
      }
      if (cnt > 0) {
        rate[a].ax += Eigen::Map<const Column>(axs, cnt).sum();
        rate[a].ay += Eigen::Map<const Column>(ays, cnt).sum();
        rate[a].az += Eigen::Map<const Column>(azs, cnt).sum();
        rate[a].drho += Eigen::Map<const Column>(drs, cnt).sum();
      }
    }
    return pairs;
  }

  /// Pass (2) of pairLoopMorris on contiguous columns (restrict: the columns do not overlap), so that the
  /// compiler vectorises it.
  static void morrisTerms(std::uint32_t cnt, const Real* __restrict r2s, const Real* __restrict rs,
                          const Real* __restrict dWs, const Real* __restrict pps, const Real* __restrict irs,
                          const Real* __restrict dxs, const Real* __restrict dys, const Real* __restrict dzs,
                          const Real* __restrict vxs, const Real* __restrict vys, const Real* __restrict vzs,
                          Real* __restrict axs, Real* __restrict ays, Real* __restrict azs,
                          Real* __restrict drs, Real eps, Real m, Real twoEtaM, Real invRhoA) {
    for (std::uint32_t t = 0; t < cnt; ++t) {
      const Real r2 = r2s[t];
      const Real denom = Real(1) / (rs[t] * (r2 + eps));  // 1 / (r (r² + 0.01 h²))
      const Real dWdr = dWs[t];
      const Real F = dWdr * ((r2 + eps) * denom);  // (dW/dr) / r
      const Real sP = -m * pps[t] * F;
      const Real sV = twoEtaM * (dWdr * r2 * denom) * (invRhoA * irs[t]);
      const Real dx = dxs[t], dy = dys[t], dz = dzs[t], vx = vxs[t], vy = vys[t], vz = vzs[t];
      axs[t] = sP * dx + sV * vx;
      ays[t] = sP * dy + sV * vy;
      azs[t] = sP * dz + sV * vz;
      drs[t] = m * F * (vx * dx + vy * dy + vz * dz);
    }
  }

  static constexpr std::size_t kColumns = 15;

  FluidParams params_;
  typename Viscosity::Params visc_;
  Domain domain_;
  FluidState<Real> state_;
  PairSearch search_ = PairSearch::verletList;
  double skin_ = 0;
  CellList<Real> cells_;  // the cellList path
  VerletList<Real> list_;
  bool listBuilt_ = false;
  std::size_t builds_ = 0;
  std::vector<Slot> slots_;
  std::vector<Rate> rates_;
  std::vector<Real> rowColumns_;  // pairLoopMorris: kColumns columns of one row
  std::vector<std::uint32_t> rowSlots_;
  std::vector<Vec> vHalf_, vEst_;
  std::vector<Real> rhoCarry_;  ///< float only: the compensation of the density sums (addDensity) [kg/m³]
  std::size_t pairs_ = 0;
  std::size_t firstBoundary_ = 0;  ///< set in the constructor
  std::vector<Vec> boundaryAccel_;
};

}  // namespace demsph::sph
