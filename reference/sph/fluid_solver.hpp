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
// Boundary particles (the walls of LIGGGHTS and Morris et al. 1997; fluid.walls): particles [firstBoundary,
// n) enter every pair sum and integrate their density like the fluid, but keep their velocity: after each
// rate evaluation their pair accelerations (less gravity) are kept in boundaryAccelerations() and their a is
// set to zero, so the step moves them at constant velocity with v_est = v (LIGGGHTS: fix setforce 0 0 0).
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
//   bruteForce           the same loop over forEachPairBruteForce (O(N²), the oracle; serial).
//
// Threads (OpenMP; the count is OpenMP's, run/threads.hpp): every loop over particles is split among the
// threads, and the results are the same bit for bit on any number of threads. The per-particle loops
// (integrator, pressures, gather, limits) write only their own particle, and a maximum does not depend on the
// order. The pair loops keep the half list's symmetric work (each pair evaluated once, Newton's third law for
// its partner) by chunks: the list's rows come in a fixed number of chunks, a function of the particle count
// only (VerletList::chunkCountFor); one thread sums a chunk's pairs in row order into the chunk's own
// buffer (the cyclic slot interval its rows touch, VerletList::Chunk), and each particle's rate is then the
// sum of the buffers that hold it, in chunk order. The reference path does the same with chunks of cells and
// buffers over all particles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "kernels/eos/tait.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "kernels/viscosity/artificial_liggghts.hpp"
#include "kernels/viscosity/morris.hpp"
#include "sph/fluid_state.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/parallel.hpp"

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
    const std::ptrdiff_t n = std::ptrdiff_t(state_.size());
#pragma omp parallel for schedule(static) reduction(max : vmax, amax)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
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
  /// the estimated velocities v + dt a. While the rates are evaluated, state().v holds the half-step
  /// velocities v + ½dt a (no array of its own: 24 bytes a particle in double).
  template <class External = NoExternal>
  void step(double dt, External&& external = {}) {
    const Real dtr = Real(dt), half = Real(0.5) * Real(dt);
    const std::size_t n = state_.size();
    vEst_.resize(n);
    prepareCarry();
    const std::ptrdiff_t count = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      vEst_[i] = state_.v[i] + dtr * state_.a[i];
      state_.v[i] += half * state_.a[i];  // v½
      state_.x[i] += dtr * state_.v[i];
      if (outsideBox(state_.x[i])) domain_.wrap<Real>(state_.x[i]);
      addDensity(std::size_t(i), half * state_.drho[i]);
      state_.p[i] = Eos::pressure(params_.eos, state_.rho[i]);  // the rates' pressures, in the same pass
    }
    computeRates(vEst_, external, false);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      state_.v[i] += half * state_.a[i];
      addDensity(std::size_t(i), half * state_.drho[i]);
    }
  }

  /// ρ_i += increment. In float, the half-step increments of a slow flow fall below half an ulp of ρ ≈ ρ0
  /// (6e-5 kg/m³ at 1130) and would be lost: the sum is compensated (Kahan), the lost low part carried in
  /// rhoCarry_ and added back when it has grown. Double adds plainly (its ulp is 2e-13 kg/m³ at 1130).
  /// Particle i only: the threads of step() call it for different particles.
  void addDensity(std::size_t i, Real increment) {
    if constexpr (std::is_same_v<Real, float>) {
      if (rhoCarry_.size() != state_.size()) rhoCarry_.assign(state_.size(), Real(0));  // serial callers
      const Real y = increment - rhoCarry_[i];
      const Real t = state_.rho[i] + y;
      rhoCarry_[i] = (t - state_.rho[i]) - y;
      state_.rho[i] = t;
    } else {
      state_.rho[i] += increment;
    }
  }

  /// The first boundary particle (= size(): none) [-].
  std::size_t firstBoundary() const {
    return firstBoundary_;
  }
  /// The pair accelerations of the boundary particles in the last rate evaluation (gravity excluded), index
  /// i − firstBoundary() [m/s²]; m times their sum is the fluid's force on a wall.
  const std::vector<Vec>& boundaryAccelerations() const {
    return boundaryAccel_;
  }

  /// Pair interactions evaluated in the last rate computation [-].
  std::size_t pairCount() const {
    return pairs_;
  }

  // --- The pair search (not physics: every choice gives the same rates to round-off). ---
  void setPairSearch(PairSearch search) {
    search_ = search;
    listBuilt_ = false;
  }
  /// Verlet skin [m] (default 0.3 h), used from the next list build on. Zero: rebuild whenever one moved.
  void setSkin(double skin) {
    if (!(skin >= 0.0)) throw std::invalid_argument("FluidSolver::setSkin: skin must be >= 0");
    skin_ = skin;
    listBuilt_ = false;
  }
  /// The skin requested [m]; the list may use a thinner one in a short periodic box (verletList().skin()).
  double skin() const {
    return skin_;
  }
  /// Verlet list builds since construction [-] (the fast path rebuilds when a particle moved > skin/2).
  std::size_t listBuilds() const {
    return builds_;
  }
  const VerletList<Real>& verletList() const {
    return list_;
  }
  /// Bytes held by the solver's arrays (state, integrator scratch, pair search, pair-loop scratch) [B].
  std::size_t memoryBytes() const {
    const auto& s = state_;
    std::size_t scratch = 0;
    for (const RowScratch& r : scratch_)
      scratch += sizeof(Real) * r.columns.capacity() + sizeof(std::uint32_t) * r.slots.capacity();
    for (const std::vector<Rate>& r : reduceScratch_) scratch += sizeof(Rate) * r.capacity();
    return sizeof(Vec) * (s.x.capacity() + s.v.capacity() + s.a.capacity() + vEst_.capacity()) +
           sizeof(Vec) * (boundaryAccel_.capacity() + refAccel_.capacity()) +
           sizeof(Real) * (s.rho.capacity() + s.drho.capacity() + s.p.capacity() + rhoCarry_.capacity() +
                           refDrho_.capacity()) +
           sizeof(Slot) * slots_.capacity() + sizeof(Rate) * rates_.capacity() + scratch +
           cells_.memoryBytes() + list_.memoryBytes();
  }

  static constexpr double kDefaultSkinOverH = 0.3;

 private:
  /// Outside [lo, hi) along a periodic axis (then wrap() maps it back; inside, wrap() would only round it).
  bool outsideBox(const Vec& x) const {
    for (int k = 0; k < 3; ++k)
      if (domain_.periodic[k] && !(x[k] >= Real(domain_.lo[k]) && x[k] < Real(domain_.hi[k]))) return true;
    return false;
  }

  /// Float: the compensation array sized before the threads use it (addDensity).
  void prepareCarry() {
    if constexpr (std::is_same_v<Real, float>)
      if (rhoCarry_.size() != state_.size()) rhoCarry_.assign(state_.size(), Real(0));
  }

  /// The rates from the positions, `vel` and the densities; the pressures from the densities first unless
  /// the caller has just set them (`pressures` false: step()).
  template <class External>
  void computeRates(const std::vector<Vec>& vel, External& external, bool pressures = true) {
    const std::size_t n = state_.size();
    const std::ptrdiff_t count = std::ptrdiff_t(n);
    if (pressures) {
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t i = 0; i < count; ++i) state_.p[i] = Eos::pressure(params_.eos, state_.rho[i]);
    }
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

  // The reference paths: the straightforward loop, one pair at a time through the visitor. The cell-list path
  // in chunks of cells (each its own buffers over all particles, summed in chunk order); the brute-force
  // oracle serially.
  void ratesReference(const std::vector<Vec>& vel) {
    const std::size_t n = state_.size();
    const Real h = Real(params_.h());
    const Real m = state_.mass;
    const Real c = Real(soundSpeed());
    const Vec g = params_.gravity.cast<Real>();
    // The pair terms of (i, j) into the accelerations a and density rates dr of one chunk.
    auto pairInto = [&](Vec* a, Real* dr, std::size_t i, std::size_t j, const Vec& d, Real r2) {
      if (!(r2 > Real(0))) return false;  // coincident particles: no direction, no gradient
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
      a[i] += aP + aV;
      a[j] -= aP + aV;
      // Continuity (Eq. 16): the same for both (∇_j W_ji = −∇_i W_ij, v_ji = −v_ij).
      const Real drate = m * vij.dot(gradW);
      dr[i] += drate;
      dr[j] += drate;
      return true;
    };
    std::size_t chunks = 1;
    std::vector<std::uint32_t> cut;
    if (search_ != PairSearch::bruteForce) {
      cells_.build(state_.x, domain_, Real(cutoff()));
      chunks = std::min(kReferenceChunks, VerletList<Real>::chunkCountFor(n));
      cut = cells_.cellCuts(chunks);
    }
    refAccel_.assign(chunks * n, Vec::Zero());
    refDrho_.assign(chunks * n, Real(0));
    std::size_t pairs = 0;
    if (search_ == PairSearch::bruteForce) {
      forEachPairBruteForce(state_.x, domain_, Real(cutoff()),
                            [&](std::size_t i, std::size_t j, const Vec& d, Real r2) {
                              pairs += pairInto(refAccel_.data(), refDrho_.data(), i, j, d, r2);
                            });
    } else {
      const std::ptrdiff_t chunkCount = std::ptrdiff_t(chunks);
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : pairs)
      for (std::ptrdiff_t k = 0; k < chunkCount; ++k) {
        Vec* a = refAccel_.data() + k * std::ptrdiff_t(n);
        Real* dr = refDrho_.data() + k * std::ptrdiff_t(n);
        cells_.forEachPairInCells(state_.x, cut[k], cut[k + 1],
                                  [&](std::size_t i, std::size_t j, const Vec& d, Real r2) {
                                    pairs += pairInto(a, dr, i, j, d, r2);
                                  });
      }
    }
    const std::ptrdiff_t count = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      Vec a = refAccel_[i];
      Real dr = refDrho_[i];
      for (std::size_t k = 1; k < chunks; ++k) {
        a += refAccel_[k * n + i];
        dr += refDrho_[k * n + i];
      }
      state_.a[i] = g + a;
      state_.drho[i] = dr;
    }
    pairs_ = pairs;
  }

  /// What the pair loop reads of a particle, in one record (64 bytes in double): position (the image near its
  /// position at the list build), velocity, `aux` (1/ρ, or ρ for the artificial viscosity's column form: what
  /// the viscosity's pair term reads) and p/ρ².
  struct Slot {
    Real x, y, z, vx, vy, vz, aux, pOverRho2;
  };
  /// What it accumulates: acceleration and dρ/dt.
  struct Rate {
    Real ax, ay, az, drho;
  };

  static constexpr bool kArtificialColumns = std::is_same_v<Viscosity, kernels::ArtificialViscosityLiggghts>;
  static constexpr bool kMorrisColumns = std::is_same_v<Viscosity, kernels::MorrisViscosity>;

  void buildList() {
    list_.build(state_.x, domain_, Real(cutoff()), Real(skin_));
    ++builds_;
    listBuilt_ = true;
    // Each chunk's buffer: its cover of the slots.
    const auto& chunks = list_.chunks();
    rateOffset_.assign(chunks.size() + 1, 0);
    for (std::size_t k = 0; k < chunks.size(); ++k) rateOffset_[k + 1] = rateOffset_[k] + chunks[k].span;
    rates_.resize(rateOffset_.back());
  }

  /// Gather the particles into the slots (positions as images near their build positions, v_est, aux, p/ρ²);
  /// false if a particle moved more than skin/2 since the build.
  bool gather(const std::vector<Vec>& vel) {
    const auto& order = list_.order();
    const std::ptrdiff_t n = std::ptrdiff_t(order.size());
    bool fresh = true;
#pragma omp parallel for schedule(static) reduction(&& : fresh)
    for (std::ptrdiff_t s = 0; s < n; ++s) {
      const std::uint32_t i = order[s];
      const Vec xs = list_.image(std::size_t(s), state_.x[i]);
      if (!list_.fresh(std::size_t(s), xs)) fresh = false;
      const Real rho = state_.rho[i];
      const Real aux = kArtificialColumns ? rho : Real(1) / rho;
      slots_[s] = Slot{xs[0], xs[1], xs[2], vel[i][0], vel[i][1], vel[i][2], aux, state_.p[i] / (rho * rho)};
    }
    return fresh;
  }

  void ratesVerlet(const std::vector<Vec>& vel) {
    const std::size_t n = state_.size();
    if (!listBuilt_ || list_.size() != n) buildList();
    slots_.resize(n);
    if (!gather(vel)) {
      buildList();
      gather(vel);
    }
    pairs_ = pairLoop();
    // Each particle's rate: the chunk buffers that hold it, in chunk order; block by block of slots (any
    // split gives the same sums: each slot's are taken in chunk order).
    const auto& order = list_.order();
    const auto& chunks = list_.chunks();
    const Vec g = params_.gravity.cast<Real>();
    const std::ptrdiff_t blocks = std::ptrdiff_t((n + kReduceBlock - 1) / kReduceBlock);
    reduceScratch_.resize(std::size_t(maxThreads()));
#pragma omp parallel
    {
      std::vector<Rate>& sum = reduceScratch_[std::size_t(threadIndex())];
      sum.resize(kReduceBlock);
#pragma omp for schedule(static)
      for (std::ptrdiff_t blk = 0; blk < blocks; ++blk) {
        const std::size_t b0 = std::size_t(blk) * kReduceBlock, b1 = std::min(n, b0 + kReduceBlock);
        std::fill(sum.begin(), sum.begin() + std::ptrdiff_t(b1 - b0), Rate{0, 0, 0, 0});
        for (std::size_t k = 0; k < chunks.size(); ++k) {
          // The chunk's cover [base, base + span) as at most two runs of slots, each met with [b0, b1).
          const std::size_t base = chunks[k].base, span = chunks[k].span;
          const Rate* buffer = rates_.data() + rateOffset_[k];
          const std::size_t runs[2][2] = {{base, std::min(n, base + span)},
                                          {0, base + span > n ? base + span - n : 0}};
          for (const auto& run : runs) {
            const std::size_t lo = std::max(run[0], b0), hi = std::min(run[1], b1);
            const Rate* from = buffer + (run[0] == base ? lo - base : lo + (n - base));
            for (std::size_t s = lo; s < hi; ++s, ++from) {
              Rate& r = sum[s - b0];
              r.ax += from->ax;
              r.ay += from->ay;
              r.az += from->az;
              r.drho += from->drho;
            }
          }
        }
        for (std::size_t s = b0; s < b1; ++s) {
          const std::uint32_t i = order[s];
          const Rate& r = sum[s - b0];
          state_.a[i] = g + Vec(r.ax, r.ay, r.az);
          state_.drho[i] = r.drho;
        }
      }
    }
  }

  /// The pair terms over the Verlet list, chunk by chunk (one thread each, into its own buffer); returns the
  /// pairs closer than the cutoff. The Morris and the artificial viscosity have a column form
  /// (pairLoopColumns); any other viscosity goes through Viscosity::acceleration per pair (pairLoopGeneric).
  std::size_t pairLoop() {
    const auto& chunks = list_.chunks();
    const std::ptrdiff_t chunkCount = std::ptrdiff_t(chunks.size());
    scratch_.resize(std::size_t(maxThreads()));
    std::size_t pairs = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : pairs)
    for (std::ptrdiff_t k = 0; k < chunkCount; ++k) {
      const typename VerletList<Real>::Chunk& chunk = chunks[std::size_t(k)];
      Rate* buffer = rates_.data() + rateOffset_[std::size_t(k)];
      std::fill(buffer, buffer + chunk.span, Rate{0, 0, 0, 0});
      if constexpr (kMorrisColumns) {
        pairs += pairLoopColumns(chunk, buffer, scratch_[std::size_t(threadIndex())], MorrisColumns(*this));
      } else if constexpr (kArtificialColumns) {
        pairs +=
            pairLoopColumns(chunk, buffer, scratch_[std::size_t(threadIndex())], ArtificialColumns(*this));
      } else {
        pairs += pairLoopGeneric(chunk, buffer);
      }
    }
    return pairs;
  }

  std::size_t pairLoopGeneric(const typename VerletList<Real>::Chunk& chunk, Rate* rate) const {
    const Real h = Real(params_.h());
    const Real m = state_.mass;
    const Real c = Real(soundSpeed());
    const Real c2 = Real(cutoff()) * Real(cutoff());
    const auto& shifts = list_.shifts();
    const auto& order = list_.order();
    const std::uint32_t n = std::uint32_t(slots_.size());
    const Slot* slot = slots_.data();
    std::size_t pairs = 0;
    for (std::uint32_t a = chunk.first; a < chunk.last; ++a) {
      const Slot si = slot[a];
      Real ax = 0, ay = 0, az = 0, dra = 0;
      const std::uint32_t k1 = chunk.start[a - chunk.first + 1];
      for (std::uint32_t k = chunk.start[a - chunk.first]; k < k1; ++k) {
        const std::uint32_t e = chunk.entries[k];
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
        const Real rhoI = state_.rho[order[a]], rhoJ = state_.rho[order[b]];
        const typename Viscosity::template Pair<Real> pv{m, rhoI, rhoJ, d, vij, r, dWdr, h, c};
        const Vec acc = aP + Viscosity::acceleration(visc_, pv);
        const Real dr = m * vij.dot(gradW);
        ax += acc[0];
        ay += acc[1];
        az += acc[2];
        dra += dr;
        Rate& rb = rate[chunk.local(b, n)];
        rb.ax -= acc[0];
        rb.ay -= acc[1];
        rb.az -= acc[2];
        rb.drho += dr;
      }
      Rate& ra = rate[chunk.local(a, n)];
      ra.ax += ax;
      ra.ay += ay;
      ra.az += az;
      ra.drho += dra;
    }
    return pairs;
  }

  /// One thread's columns of one row (pairLoopColumns), aligned to a cache line (64 bytes).
  struct RowScratch {
    std::vector<Real> columns;
    std::vector<std::uint32_t> slots;
    Real* prepare(std::size_t stride) {
      const std::size_t pad = 64 / sizeof(Real);
      if (columns.size() < kColumns * stride + pad) columns.assign(kColumns * stride + pad, Real(0));
      if (slots.size() < stride) slots.assign(stride, 0);
      const std::uintptr_t p = reinterpret_cast<std::uintptr_t>(columns.data());
      return columns.data() + ((64 - p % 64) % 64) / sizeof(Real);
    }
  };

  /// The Morris viscosity's pair terms in column form: the terms of MorrisViscosity::acceleration and the
  /// pressure and continuity terms of ratesReference, regrouped. With F = (dW/dr)/r, so that ∇_a W_ab = F
  /// r_ab,
  ///   dv_a/dt += [−m (p_a/ρ_a² + p_b/ρ_b²) F] r_ab + [2 m η F r² / (ρ_a ρ_b (r² + 0.01 h²))] v_ab,
  ///   dρ_a/dt += m F (v_ab · r_ab),
  /// with one division per pair, 1/(r (r² + 0.01 h²)), from which 1/r and 1/(r² + 0.01 h²) follow: F and the
  /// viscous factor come from MorrisViscosity::factors, the pair function the reference loop's
  /// MorrisViscosity::acceleration uses (inlined: the loop still vectorises). `aux` is 1/ρ.
  struct MorrisColumns {
    Real eps, m, twoEtaM;
    explicit MorrisColumns(const FluidSolver& s)
        : eps(kernels::MorrisViscosity::regularisation(Real(s.params_.h()))),
          m(s.state_.mass),
          twoEtaM((Real(s.visc_.eta) + Real(s.visc_.eta)) * s.state_.mass) {}
    void operator()(std::uint32_t cnt, const Real* __restrict r2s, const Real* __restrict rs,
                    const Real* __restrict dWs, const Real* __restrict pps, const Real* __restrict auxs,
                    const Real* __restrict dxs, const Real* __restrict dys, const Real* __restrict dzs,
                    const Real* __restrict vxs, const Real* __restrict vys, const Real* __restrict vzs,
                    Real* __restrict axs, Real* __restrict ays, Real* __restrict azs, Real* __restrict drs,
                    Real invRhoA) const {
      // The constants in locals: the outputs cannot alias them, so the loop vectorises.
      const Real eps = this->eps, m = this->m, twoEtaM = this->twoEtaM;
      for (std::uint32_t t = 0; t < cnt; ++t) {
        // F = (dW/dr)/r and G = r (dW/dr)/(r² + ε h²), the pair function's own (one division).
        const auto [F, G] = kernels::MorrisViscosity::factors(r2s[t], rs[t], dWs[t], eps);
        const Real sP = -m * pps[t] * F;
        const Real sV = twoEtaM * G * (invRhoA * auxs[t]);
        const Real dx = dxs[t], dy = dys[t], dz = dzs[t], vx = vxs[t], vy = vys[t], vz = vzs[t];
        axs[t] = sP * dx + sV * vx;
        ays[t] = sP * dy + sV * vy;
        azs[t] = sP * dz + sV * vz;
        drs[t] = m * F * (vx * dx + vy * dy + vz * dz);
      }
    }
  };

  /// The artificial viscosity's (LIGGGHTS') pair terms in column form: with F = (dW/dr)/r and
  /// vr = v_ab · r_ab, for an approaching pair (vr < 0)
  ///   Π_ab = (−α c μ + β μ²) 2/(ρ_a + ρ_b),  μ = h vr / (r² + η_art),
  /// else Π_ab = 0, and
  ///   dv_a/dt += [−m (p_a/ρ_a² + p_b/ρ_b² + Π_ab) F] r_ab,   dρ_a/dt += m F vr,
  /// the terms of ArtificialViscosityLiggghts::acceleration and of ratesReference, regrouped. μ is formed
  /// from min(vr, 0) (no branch, so that the loop vectorises). `aux` is ρ.
  struct ArtificialColumns {
    Real m, h, alphaC, beta, etaArt;
    explicit ArtificialColumns(const FluidSolver& s)
        : m(s.state_.mass),
          h(Real(s.params_.h())),
          alphaC(Real(s.visc_.alpha) * Real(s.soundSpeed())),
          beta(Real(s.visc_.beta)),
          etaArt(kernels::ArtificialViscosityLiggghts::etaArtOf(s.visc_, Real(s.params_.h()))) {}
    void operator()(std::uint32_t cnt, const Real* __restrict r2s, const Real* __restrict rs,
                    const Real* __restrict dWs, const Real* __restrict pps, const Real* __restrict auxs,
                    const Real* __restrict dxs, const Real* __restrict dys, const Real* __restrict dzs,
                    const Real* __restrict vxs, const Real* __restrict vys, const Real* __restrict vzs,
                    Real* __restrict axs, Real* __restrict ays, Real* __restrict azs, Real* __restrict drs,
                    Real rhoA) const {
      // The constants in locals: the outputs cannot alias them, so the loop vectorises.
      const Real m = this->m, h = this->h, alphaC = this->alphaC, beta = this->beta, etaArt = this->etaArt;
      for (std::uint32_t t = 0; t < cnt; ++t) {
        const Real F = dWs[t] / rs[t];
        const Real dx = dxs[t], dy = dys[t], dz = dzs[t];
        const Real vr = vxs[t] * dx + vys[t] * dy + vzs[t] * dz;
        const Real mu =
            h * std::min(vr, Real(0)) / (r2s[t] + etaArt);  // 0, and so Π_ab = 0, unless approaching
        const Real pi = (-alphaC * mu + beta * mu * mu) * Real(2) / (rhoA + auxs[t]);
        const Real s = -m * (pps[t] + pi) * F;
        axs[t] = s * dx;
        ays[t] = s * dy;
        azs[t] = s * dz;
        drs[t] = m * F * vr;
      }
    }
  };

  /// The pair loop of one chunk in column form, row by row (the pairs (a, b) of slot a) in three passes:
  /// (1) the candidates' separations, the pairs closer than the cutoff compacted into contiguous columns
  /// without a branch; (2) the arithmetic on the columns (sqrt through Eigen's packet math, the kernel's
  /// f'(q) per pair, then `terms`, a loop the compiler vectorises); (3) the scatter to b and the sums for a.
  template <class Terms>
  std::size_t pairLoopColumns(const typename VerletList<Real>::Chunk& chunk, Rate* rate, RowScratch& scratch,
                              const Terms& terms) const {
    const Real h = Real(params_.h());
    const Real invH = Real(1) / h;
    const Real norm = Kernel::template sigma<Real>(3) / kernels::ipow(h, 4);  // dW/dr = norm · f'(q)
    const Real c2 = Real(cutoff()) * Real(cutoff());
    const auto& shifts = list_.shifts();
    const std::uint32_t n = std::uint32_t(slots_.size());
    const Slot* slot = slots_.data();

    const std::size_t stride = (list_.maxRow() + 8) & ~std::size_t(7);
    Real* col = scratch.prepare(stride);
    Real *dxs = col, *dys = col + stride, *dzs = col + 2 * stride, *r2s = col + 3 * stride;
    Real *vxs = col + 4 * stride, *vys = col + 5 * stride, *vzs = col + 6 * stride;
    Real *pps = col + 7 * stride, *auxs = col + 8 * stride, *rs = col + 9 * stride, *dWs = col + 10 * stride;
    Real *axs = col + 11 * stride, *ays = col + 12 * stride, *azs = col + 13 * stride,
         *drs = col + 14 * stride;
    std::uint32_t* bs = scratch.slots.data();
    using Column = Eigen::Array<Real, Eigen::Dynamic, 1>;

    std::size_t pairs = 0;
    for (std::uint32_t a = chunk.first; a < chunk.last; ++a) {
      const Slot si = slot[a];
      // (1) Separations; a pair is kept (cnt advances) if 0 < r² < cutoff².
      std::uint32_t cnt = 0;
      const std::uint32_t row = a - chunk.first;
      const std::uint32_t k0 = chunk.start[row], km = chunk.split[row], k1 = chunk.start[row + 1];
      for (std::uint32_t k = k0; k < km; ++k) {
        const std::uint32_t b = chunk.entries[k];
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
        const std::uint32_t e = chunk.entries[k];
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
        auxs[t] = sj.aux;
      }
      // (2) The pair terms.
      Eigen::Map<Column>(rs, cnt) = Eigen::Map<const Column>(r2s, cnt).sqrt();
      for (std::uint32_t t = 0; t < cnt; ++t) dWs[t] = norm * Kernel::template dfdq<Real>(rs[t] * invH);
      terms(cnt, r2s, rs, dWs, pps, auxs, dxs, dys, dzs, vxs, vys, vzs, axs, ays, azs, drs, si.aux);
      // (3) Newton's third law for b; the sums for a.
      for (std::uint32_t t = 0; t < cnt; ++t) {
        Rate& rb = rate[chunk.local(bs[t], n)];
        rb.ax -= axs[t];
        rb.ay -= ays[t];
        rb.az -= azs[t];
        rb.drho += drs[t];
      }
      if (cnt > 0) {
        const Rate sum = rowSums(cnt, axs, ays, azs, drs);
        Rate& ra = rate[chunk.local(a, n)];
        ra.ax += sum.ax;
        ra.ay += sum.ay;
        ra.az += sum.az;
        ra.drho += sum.drho;
      }
    }
    return pairs;
  }

  /// The four column sums of one row, each over two interleaved partial sums (terms t even and odd), joined
  /// at the end: a fixed order for a given count, in two independent chains.
  static Rate rowSums(std::uint32_t cnt, const Real* __restrict ax, const Real* __restrict ay,
                      const Real* __restrict az, const Real* __restrict dr) {
    Real x0 = 0, x1 = 0, y0 = 0, y1 = 0, z0 = 0, z1 = 0, d0 = 0, d1 = 0;
    std::uint32_t t = 0;
    for (; t + 1 < cnt; t += 2) {
      x0 += ax[t];
      x1 += ax[t + 1];
      y0 += ay[t];
      y1 += ay[t + 1];
      z0 += az[t];
      z1 += az[t + 1];
      d0 += dr[t];
      d1 += dr[t + 1];
    }
    if (t < cnt) {
      x0 += ax[t];
      y0 += ay[t];
      z0 += az[t];
      d0 += dr[t];
    }
    return Rate{x0 + x1, y0 + y1, z0 + z1, d0 + d1};
  }

  static constexpr std::size_t kColumns = 15;
  /// Slots per block of the reduction of the chunks' buffers [-].
  static constexpr std::size_t kReduceBlock = 2048;
  /// At most this many chunks (buffers over all particles each) in the cell-list reference path [-].
  static constexpr std::size_t kReferenceChunks = 4;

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
  std::vector<Rate> rates_;  ///< the chunks' buffers, chunk k's at rateOffset_[k]
  std::vector<std::size_t> rateOffset_;
  std::vector<RowScratch> scratch_;               ///< pairLoopColumns: one per thread
  std::vector<std::vector<Rate>> reduceScratch_;  ///< ratesVerlet's reduction: one block per thread
  std::vector<Vec> refAccel_;   ///< the reference path: per chunk, accelerations of all particles
  std::vector<Real> refDrho_;   ///< and their dρ/dt
  std::vector<Vec> vEst_;       ///< step(): v + dt a, the velocities the rates see [m/s]
  std::vector<Real> rhoCarry_;  ///< float only: the compensation of the density sums (addDensity) [kg/m³]
  std::size_t pairs_ = 0;
  std::size_t firstBoundary_ = 0;  ///< set in the constructor
  std::vector<Vec> boundaryAccel_;
};

}  // namespace demsph::sph
