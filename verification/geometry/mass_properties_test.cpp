// Mass properties of random grains (Nassauer, Liedke & Kuna 2016, §2: "standard procedures on the vertex–face
// structure") against computations that share nothing with the library's tetrahedral decomposition:
//   * exact: brute-force vertices of the moved planes + the divergence theorem on the faces
//     (geometry_oracles.hpp), for 200 grains in random poses;
//   * statistical: seeded Monte Carlo with a 4-standard-error bound;
//   * symmetry: volume, area and principal moments are invariant under rigid motions, the centroid moves
//     as R c + t and the inertia tensor as R I Rᵀ.
#include "geometry/mass_properties.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/convex_polyhedron.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/shapes.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
using g::ConvexPolyhedron;
using g::MassProperties;
using g::shapes::RandomGrainParams;

constexpr double kDensity = 2650.0;  // [kg/m³]

struct PosedGrain {
  RandomGrainParams params;
  g::Pose pose;
  ConvexPolyhedron body;              ///< library: randomGrain(params).transformed(pose)
  std::vector<g::Plane> worldPlanes;  ///< the same half-spaces moved by this file's own plane transform
};

/// Grains with 6 … 30 planes, distance ratios 0.5 … 0.9, sizes 1 m and 2 µm, placed by a uniform rotation and
/// a shift of up to `shiftInRadii` radii per axis.
std::vector<PosedGrain> posedGrains(int count, std::uint64_t seed, double shiftInRadii) {
  Rng rng(seed);
  std::vector<PosedGrain> out;
  for (int i = 0; i < count; ++i) {
    PosedGrain pg;
    pg.params.planes = rng.uniformInt(6, 30);
    pg.params.seed = 4242u + static_cast<std::uint64_t>(i);
    pg.params.radius = i % 2 == 0 ? 1.0 : 2e-6;
    pg.params.minRatio = rng.uniform(0.5, 0.9);
    pg.pose.orientation = rng.rotation();
    const double s = shiftInRadii * pg.params.radius;
    pg.pose.position = rng.inBox(g::Vec3::Constant(-s), g::Vec3::Constant(s));
    pg.body = g::shapes::randomGrain(pg.params).transformed(pg.pose);
    pg.worldPlanes = movedPlanes(g::shapes::randomGrainPlanes(pg.params),
                                 pg.pose.orientation.toRotationMatrix(), pg.pose.position);
    out.push_back(std::move(pg));
  }
  return out;
}

// Exact comparison. Both computations are exact up to rounding: the vertices agree to ~1e-15 L (the
// brute-force triples of a random grain are well conditioned) and volume, centroid and inertia are sums of
// O(100) products, so the expected difference is ~1e-14 (measured: <= 5e-15 over 2000 such grains).
// Relative tolerance 1e-12 (volume, area, inertia vs its trace, centroid and bounding radius vs the grain's
// length scale L) leaves a factor 100 and is far below any real slip (a wrong sign, a lost face or a
// tensor about the wrong point is an O(1) error).
TEST(MassProperties, RandomGrainsInRandomPosesMatchDivergenceTheorem) {
  constexpr double tol = 1e-12;
  for (const PosedGrain& pg : posedGrains(200, 2024, 3.0)) {
    SCOPED_TRACE("planes=" + std::to_string(pg.params.planes) + " seed=" + std::to_string(pg.params.seed));
    const OraclePolyhedron oracle = bruteForcePolyhedron(pg.worldPlanes);
    const OracleMoments ref = divergenceMoments(oracle);
    const MassProperties mp = g::massProperties(pg.body, kDensity);
    const double L = pg.body.lengthScale();
    const g::Mat3 I = ref.inertia(kDensity);
    EXPECT_LE(std::abs(mp.volume / ref.volume - 1.0), tol);
    EXPECT_LE(std::abs(mp.mass / (kDensity * ref.volume) - 1.0), tol);
    EXPECT_LE(std::abs(mp.area / ref.area - 1.0), tol);
    EXPECT_LE((mp.centroid - ref.centroid).norm(), tol * L);
    EXPECT_LE((mp.inertia - I).norm(), tol * I.trace());
    double rmax = 0;
    for (const g::Vec3& v : oracle.vertices) rmax = std::max(rmax, (v - ref.centroid).norm());
    EXPECT_LE(std::abs(mp.boundingRadius - rmax), tol * L);
    // the cached values carried by the body and the cheap volume/centroid path agree with massProperties
    const g::VolumeCentroid vc = g::volumeAndCentroid(pg.body);
    EXPECT_LE(std::abs(pg.body.volume() / ref.volume - 1.0), tol);
    EXPECT_LE(std::abs(vc.volume / ref.volume - 1.0), tol);
    EXPECT_LE((pg.body.centroid() - ref.centroid).norm(), tol * L);
    EXPECT_LE((vc.centroid - ref.centroid).norm(), tol * L);
    EXPECT_LE(std::abs(pg.body.boundingRadius() - rmax), tol * L);
    EXPECT_LE(std::abs(g::surfaceArea(pg.body) / ref.area - 1.0), tol);
    if (HasFailure()) break;
  }
}

// Monte Carlo: N = 100 000 uniform samples of the grain's bounding box per grain, 16 grains. Every estimate
// (volume, 3 centroid components, 6 components of the geometric inertia about the frame origin, from the
// library's centroidal tensor by the parallel-axis theorem) must lie within 4 standard errors of the
// library's value: two-sided 6.3e-5 per check, about 1 % for the 160 checks together, with the fixed seed
// a reproducible pass. The sample must be informative: σ_V/V <= 1 % for every grain (a box at least ~10 %
// full), so that a wrong volume by a few percent could not hide in the noise.
TEST(MassProperties, RandomGrainsMatchMonteCarlo) {
  constexpr long kSamples = 100000;
  std::uint64_t mcSeed = 99;
  for (const PosedGrain& pg : posedGrains(16, 77, 2.0)) {
    SCOPED_TRACE("planes=" + std::to_string(pg.params.planes) + " seed=" + std::to_string(pg.params.seed));
    const MassProperties mp = g::massProperties(pg.body, 1.0);
    const auto [lo, hi] = boundingBox(bruteForcePolyhedron(pg.worldPlanes).vertices);
    const McMoments mc = monteCarloMoments(pg.worldPlanes, lo, hi, kSamples, mcSeed++);
    EXPECT_LE(mc.volume.sigma / mp.volume, 0.01);
    EXPECT_LE(zScore(mp.volume, mc.volume), 4.0);
    for (int i = 0; i < 3; ++i) EXPECT_LE(zScore(mp.centroid[i], mc.centroid[i]), 4.0) << "centroid " << i;
    const g::Vec3 r = mp.centroid;  // about the origin: I_O = I_c + V(|r|² 1 − r rᵀ)
    const g::Mat3 Io = mp.inertia + mp.volume * (r.squaredNorm() * g::Mat3::Identity() - r * r.transpose());
    const std::array<double, 6> lib = {Io(0, 0), Io(1, 1), Io(2, 2), Io(0, 1), Io(1, 2), Io(2, 0)};
    for (int k = 0; k < 6; ++k) EXPECT_LE(zScore(lib[k], mc.inertia[k]), 4.0) << "inertia component " << k;
  }
}

// Rigid motions: the same grain placed by a random pose (uniform rotation, shift up to 5 radii) has the same
// volume, area, bounding radius and principal moments; centroid' = R c + t; inertia' = R I Rᵀ; the principal
// axis of a well-separated moment turns with R (up to sign); the topology is unchanged. Tolerance 1e-12
// relative × (1 + |t|/L): the moved vertices carry rounding ~eps·(|v| + |t|) and the moments sum O(100)
// such products; the library integrates about a point inside the body, so no cancellation grows with |t|.
TEST(MassProperties, RigidMotionsPreserveVolumeAndTransformInertia) {
  Rng rng(31);
  for (int i = 0; i < 100; ++i) {
    const RandomGrainParams p{
        .planes = 6 + i % 25, .seed = 700u + static_cast<unsigned>(i), .radius = 1.5, .minRatio = 0.6};
    const ConvexPolyhedron body = g::shapes::randomGrain(p);
    g::Pose pose;
    pose.orientation = rng.rotation();
    pose.position = rng.inBox(g::Vec3::Constant(-7.5), g::Vec3::Constant(7.5));
    const ConvexPolyhedron moved = body.transformed(pose);
    const g::Mat3 R = pose.orientation.toRotationMatrix();
    const MassProperties a = g::massProperties(body, kDensity), b = g::massProperties(moved, kDensity);
    const double L = body.lengthScale();
    const double tol = 1e-12 * (1.0 + pose.position.norm() / L);
    const double trace = a.inertia.trace();
    EXPECT_LE(std::abs(b.volume / a.volume - 1.0), tol);
    EXPECT_LE(std::abs(b.area / a.area - 1.0), tol);
    EXPECT_LE(std::abs(b.boundingRadius - a.boundingRadius), tol * L);
    EXPECT_LE(std::abs(moved.boundingRadius() - body.boundingRadius()), tol * L);
    EXPECT_LE(std::abs(moved.lengthScale() - L), tol * L);  // rotation invariant by definition
    EXPECT_LE((b.centroid - (R * a.centroid + pose.position)).norm(), tol * L);
    EXPECT_LE((moved.centroid() - (R * body.centroid() + pose.position)).norm(), tol * L);
    EXPECT_LE((b.inertia - R * a.inertia * R.transpose()).norm(), tol * trace);
    EXPECT_LE((b.principalMoments - a.principalMoments).norm(), tol * trace);
    for (int k = 0; k < 3; ++k) {
      const double gap = std::min(k > 0 ? a.principalMoments[k] - a.principalMoments[k - 1] : 1e300,
                                  k < 2 ? a.principalMoments[k + 1] - a.principalMoments[k] : 1e300);
      if (gap < 1e-3 * trace) continue;  // nearly degenerate moment: its axis is not well defined
      // eigenvector error ~ (tol·trace)/gap
      EXPECT_GE(std::abs(b.principalAxes.col(k).dot(R * a.principalAxes.col(k))), 1.0 - 1e-6);
    }
    ASSERT_EQ(moved.vertices().size(), body.vertices().size());
    ASSERT_EQ(moved.faces().size(), body.faces().size());
    for (std::size_t v = 0; v < body.vertices().size(); ++v)
      EXPECT_LE((moved.vertices()[v] - pose.toWorld(body.vertices()[v])).norm(), tol * L);
    for (std::size_t f = 0; f < body.faces().size(); ++f) {
      EXPECT_EQ(moved.faces()[f].loop, body.faces()[f].loop);
      EXPECT_LE((moved.faces()[f].plane.normal - R * body.faces()[f].plane.normal).norm(), tol);
    }
    if (HasFailure()) break;
  }
}

// Inertia is about the centroid, not the frame origin, and stays accurate far from the origin: a 2 µm grain
// at 1 mm (|t|/L = 300, as for a grain in a DEM domain) has the centroidal inertia of the same grain at the
// origin to 1e-12·(1 + |t|/L) of its trace (the rigid-motion bound above), and a unit box shifted by 100 has
// the closed form m(b²+c²)/12 … to 1e-12·(1 + 100/√3).
TEST(MassProperties, InertiaIsCentroidalFarFromTheOrigin) {
  const ConvexPolyhedron grain = g::shapes::randomGrain({.planes = 20, .seed = 5, .radius = 2e-6});
  g::Pose far;
  far.position = g::Vec3(1e-3, -4e-4, 2e-4);
  const MassProperties a = g::massProperties(grain, kDensity);
  const MassProperties b = g::massProperties(grain.transformed(far), kDensity);
  const double tolGrain = 1e-12 * (1 + far.position.norm() / grain.lengthScale());
  EXPECT_LE((b.inertia - a.inertia).norm(), tolGrain * a.inertia.trace());
  EXPECT_LE((b.centroid - a.centroid - far.position).norm(), tolGrain * grain.lengthScale());

  const closed_form::Box box{g::Vec3(1.0, 0.6, 0.3)};
  g::Pose shift;
  shift.position = g::Vec3(100.0, 0.0, 0.0);
  const MassProperties c = g::massProperties(g::shapes::box(box.size).transformed(shift), kDensity);
  const double tolBox = 1e-12 * (1 + 100.0 / box.size.norm());
  EXPECT_LE((c.inertia - box.inertia(kDensity)).norm(), tolBox * box.inertia(kDensity).trace());
  EXPECT_LE((c.centroid - shift.position).norm(), tolBox * box.size.norm());
}

}  // namespace
}  // namespace demsph::verification
