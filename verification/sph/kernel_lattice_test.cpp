// The smoothing kernels on the particle arrangement the method uses: a simple cubic lattice of spacing l,
// every particle of volume m/ρ = l^D (Nassauer, Liedke & Kuna 2016, §3, h = 1.5 l).
//   * partition of unity  l^D Σ_b W(|x_a − x_b|, h) ≈ 1 in the bulk (1D, 2D, 3D; h/l = 1.2, 1.5, 2.0);
//   * gradient consistency  Σ_b l³ (x_b − x_a) ⊗ ∇_a W_ab ≈ I  (the lattice form of ∫ r ⊗ ∇W dV = −I) and
//     Σ_b l³ ∇_a W_ab = 0 (lattice symmetry, round-off);
//   * the number of neighbours inside the support at h = 1.5 l, counted against sums of r₃(n);
//   * B-splines at integer h/l are exact partitions of unity in 1D (a closed form).
// Lattice errors are aliasing errors: by Poisson summation l^D Σ_b W = Σ_k Ŵ(2πk/l) with Ŵ(0) = 1, so the
// deviation is the kernel's Fourier transform at the reciprocal lattice vectors; it shrinks with smoother
// kernels and larger h/l. The bounds below are per kernel, from the values measured here (printed by the
// tests) and the literature size of the cubic spline's error (1e-3 … 1e-2 at h = 1.5 l); a wrong σ_D (e.g.
// the 2D constant in 3D: 43 % off for the cubic, 33 % for Wendland) or a wrong scaling with h violates them
// by far.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <boost/mp11.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "kernels/registry.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "sph/kernel_reference.hpp"

namespace demsph::verification {
namespace {

namespace k = demsph::kernels;
namespace mp = boost::mp11;

template <class T>
std::string registryName() {
  if constexpr (mp::mp_is_list<T>::value) {
    std::string s;
    mp::mp_for_each<mp::mp_transform<mp::mp_identity, T>>([&](auto tag) {
      s += (s.empty() ? "" : "_") + std::string(k::nameOf<typename decltype(tag)::type>());
    });
    return s;
  } else {
    return std::string(k::nameOf<T>());
  }
}
struct RegistryNames {
  template <class T>
  static std::string GetName(int) {
    return registryName<T>();
  }
};

/// Visit every lattice offset (i, j, k) (zeros in the unused dimensions) within `reach` cells of the origin.
template <class F>
void forEachLatticeOffset(int dim, int reach, F&& f) {
  const int ry = dim >= 2 ? reach : 0, rz = dim >= 3 ? reach : 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -ry; j <= ry; ++j)
      for (int m = -rz; m <= rz; ++m) f(i, j, m);
}

template <class T>
class KernelOnLattice : public ::testing::Test {};
using KernelScalarTypes =
    mp::mp_rename<mp::mp_product<mp::mp_list, k::SmoothingKernels, k::Scalars>, ::testing::Types>;
TYPED_TEST_SUITE(KernelOnLattice, KernelScalarTypes, RegistryNames);

constexpr double kSpacing = 1e-6;  // l [m], the paper's 1 µm

TYPED_TEST(KernelOnLattice, IsPartitionOfUnityInTheBulk) {
  using K = mp::mp_first<TypeParam>;
  using Real = mp::mp_second<TypeParam>;
  for (double hOverL : {1.2, 1.5, 2.0}) {
    for (int dim = 1; dim <= 3; ++dim) {
      const Real l = Real(kSpacing), h = Real(hOverL * kSpacing);
      const Real volume = k::ipow(l, dim);
      Real sum = 0;
      forEachLatticeOffset(dim, int(std::ceil(K::support * hOverL)) + 1, [&](int i, int j, int m) {
        const Real r = l * std::sqrt(Real(i * i + j * j + m * m));
        sum += volume * k::kernelW<K>(r, h, dim);
      });
      const double error = double(sum) - 1.0;
      std::printf("[lattice sum] %-15s %-6s h/l = %.1f  %dD  l^D ΣW − 1 = %+.3e\n",
                  std::string(K::name).c_str(), std::string(k::nameOf<Real>()).c_str(), hOverL, dim, error);
      EXPECT_LE(std::abs(error), LatticeReference<K>::sumBound) << "h/l = " << hOverL << ", dim " << dim;
    }
  }
}

// Σ_b l³ (x_b − x_a) ⊗ ∇_a W_ab = I (3D), with ∇_a W_ab = (r_ab/r) dW/dr as the solver assembles it:
// the discrete gradient of a linear field is exact to this accuracy. Off the diagonal the lattice's mirror
// symmetry makes the sum zero up to round-off; Σ_b l³ ∇_a W_ab = 0 likewise. Round-off bound for a sum of n
// terms: n ε Σ|term| (rigorous worst case).
TYPED_TEST(KernelOnLattice, GradientIsConsistentAndBalancedInTheBulk) {
  using K = mp::mp_first<TypeParam>;
  using Real = mp::mp_second<TypeParam>;
  using Vec = Eigen::Matrix<Real, 3, 1>;
  const Real eps = std::numeric_limits<Real>::epsilon();
  for (double hOverL : {1.2, 1.5, 2.0}) {
    const Real l = Real(kSpacing), h = Real(hOverL * kSpacing), volume = l * l * l;
    Eigen::Matrix<Real, 3, 3> moment = Eigen::Matrix<Real, 3, 3>::Zero();
    Vec gradSum = Vec::Zero();
    Real gradAbs = 0, momentAbs = 0;
    int terms = 0;
    forEachLatticeOffset(3, int(std::ceil(K::support * hOverL)) + 1, [&](int i, int j, int m) {
      if (i == 0 && j == 0 && m == 0) return;
      const Vec xba = l * Vec(Real(i), Real(j), Real(m));  // x_b − x_a
      const Real r = xba.norm();
      const Vec grad = (k::kernelDWdr<K>(r, h) / r) * Vec(-xba);  // ∇_a W_ab, r_ab = x_a − x_b
      moment += volume * xba * grad.transpose();
      gradSum += volume * grad;
      gradAbs += volume * grad.norm();
      momentAbs += volume * xba.norm() * grad.norm();
      ++terms;
    });
    const double diagError =
        (moment.diagonal().template cast<double>() - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff();
    Eigen::Matrix<double, 3, 3> off = moment.template cast<double>();
    off.diagonal().setZero();
    std::printf("[gradient moment] %-15s %-6s h/l = %.1f  max|M_kk − 1| = %.3e\n",
                std::string(K::name).c_str(), std::string(k::nameOf<Real>()).c_str(), hOverL, diagError);
    EXPECT_LE(diagError, LatticeReference<K>::momentBound) << "h/l = " << hOverL;
    EXPECT_LE(off.cwiseAbs().maxCoeff(), terms * double(eps) * double(momentAbs)) << "h/l = " << hOverL;
    EXPECT_LE(double(gradSum.norm()), terms * double(eps) * double(gradAbs)) << "h/l = " << hOverL;
    // Representative: the sums are not empty (a gradient of O(1/l) per neighbour).
    EXPECT_GT(double(gradAbs) * kSpacing, 1.0) << "h/l = " << hOverL;
  }
}

// Lattice neighbours with W > 0 at h = 1.5 l (lattice units: exact integer distances), against the r₃ sums in
// LatticeReference. The paper's "about 113" is the continuum estimate (4/3)π(2h/l)³ = 36π = 113.1 for the
// cubic; the lattice has 92 points strictly inside and 30 more exactly on the sphere r = 3 l, where W = 0.
TYPED_TEST(KernelOnLattice, CountsNeighboursInsideSupportAtPaperSmoothingLength) {
  using K = mp::mp_first<TypeParam>;
  using Real = mp::mp_second<TypeParam>;
  const Real h = Real(1.5);
  int inside = 0;
  forEachLatticeOffset(3, int(std::ceil(K::support * 1.5)) + 1, [&](int i, int j, int m) {
    if (i == 0 && j == 0 && m == 0) return;
    if (k::kernelW<K>(std::sqrt(Real(i * i + j * j + m * m)), h) > Real(0)) ++inside;
  });
  EXPECT_EQ(inside, LatticeReference<K>::neighboursAt1p5);
}

TEST(CubicSplineOnLattice, PaperNeighbourEstimateLiesBetweenOpenAndClosedLatticeCounts) {
  int open = 0, closed = 0;
  forEachLatticeOffset(3, 4, [&](int i, int j, int m) {
    const int n2 = i * i + j * j + m * m;
    if (n2 == 0) return;
    open += n2 < 9;
    closed += n2 <= 9;
  });
  EXPECT_EQ(open, 92);     // Σ_{n<=8} r₃(n)
  EXPECT_EQ(closed, 122);  // + r₃(9) = 30
  const double continuum = 4.0 / 3.0 * std::numbers::pi * 27.0;
  EXPECT_NEAR(continuum, 113.1, 0.05);  // the paper's "about 113" (rounded to 0.1)
}

// The B-spline kernels at integer h/l are exact partitions of unity in 1D: their Fourier transforms
// (sinc⁴ and sinc⁶ of kh/2) vanish at every reciprocal lattice vector 2πn/l when h/l is an integer, so the
// aliasing sum is exactly Ŵ(0) = 1 (e.g. cubic, h = l: (2/3)(1 + 2·¼) = 1). Tolerance 1e-14: round-off of
// O(10) terms.
template <class K>
double oneDimensionalLatticeSum(int hOverL) {
  double sum = 0;
  const int reach = int(K::support) * hOverL + 1;
  for (int i = -reach; i <= reach; ++i) sum += k::kernelW<K>(std::abs(double(i)), double(hOverL), 1);
  return sum;
}
TEST(BSplineOnLattice, IsExactPartitionOfUnityInOneDimensionAtIntegerSmoothingRatio) {
  for (int hOverL : {1, 2, 3}) {
    EXPECT_NEAR(oneDimensionalLatticeSum<k::CubicSpline>(hOverL), 1.0, 1e-14) << "cubic, h/l = " << hOverL;
    EXPECT_NEAR(oneDimensionalLatticeSum<k::QuinticSpline>(hOverL), 1.0, 1e-14)
        << "quintic, h/l = " << hOverL;
  }
}

}  // namespace
}  // namespace demsph::verification
