// The shell particles a body carries for the dummy-particle coupling
// (reference/geometry/shell_particles.hpp): their pieces tile the body, so their volumes and first moments
// sum to the body's exactly; a box of whole cells is cut into whole cells with its first layer l/2 under each
// face; the depth filter keeps exactly the pieces whose centroid is shallower than the depth. The body's
// volume and centroid are the independent values (volumeAndCentroid by the divergence theorem, and closed
// forms).
#include "geometry/shell_particles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"

namespace demsph::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double insideDepth(const ConvexPolyhedron& body, const Vec3& x) {
  double d = kInf;
  for (const Face& f : body.faces()) d = std::min(d, -f.plane.signedDistance(x));
  return d;
}

/// A body turned by a fixed, generic rotation and moved off the origin, so that nothing is lattice aligned by
/// accident of the frame.
ConvexPolyhedron turned(const ConvexPolyhedron& body) {
  const Quat q = Quat(Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.81).normalized())).normalized();
  return body.transformed(Pose{Vec3(0.37e-6, -1.1e-6, 0.23e-6), q});
}

struct Sums {
  double volume = 0.0;
  Vec3 moment = Vec3::Zero();
};
Sums sums(const std::vector<ShellParticle>& ps) {
  Sums s;
  for (const ShellParticle& p : ps) {
    s.volume += p.volume;
    s.moment += p.volume * p.position;
  }
  return s;
}

// The pieces tile the body: Σ V = V and Σ V x = V c. Round-off only: a few hundred clipped pieces, each
// exact to ~1e-15 relative, summed (tolerance 1e-12 relative to V and to V × the body's size).
TEST(ShellParticles, ThePiecesTileTheBodyExactly) {
  const std::vector<ConvexPolyhedron> bodies{
      turned(shapes::icosahedron(2e-6)), turned(shapes::cube(3.3e-6)), turned(shapes::tetrahedron(2.5e-6)),
      turned(shapes::randomGrain({18, 7, 2e-6, 0.7})), turned(shapes::box(Vec3(4e-6, 1e-6, 2.5e-6)))};
  for (const ConvexPolyhedron& body : bodies)
    for (const double l : {1e-6, 0.5e-6, 0.3e-6}) {
      const std::vector<ShellParticle> ps = shellParticles(body, l, kInf);
      const VolumeCentroid vc = volumeAndCentroid(body);
      const Sums s = sums(ps);
      EXPECT_NEAR(s.volume / vc.volume, 1.0, 1e-12) << "l = " << l;
      EXPECT_NEAR((s.moment / vc.volume - vc.centroid).norm() / body.lengthScale(), 0.0, 1e-12)
          << "l = " << l;
      // Every piece is a piece of one cell: 0 < V ≤ l³, and every centroid lies inside the body.
      for (const ShellParticle& p : ps) {
        ASSERT_GT(p.volume, 0.0);
        ASSERT_LE(p.volume, l * l * l * (1.0 + 1e-12));
        ASSERT_GE(insideDepth(body, p.position), -1e-12 * l);
      }
      // The cells that meet the body: at least V / l³ of them, at most that plus the cells a band of width √3
      // l about the surface can hold (area × √3 l / l³).
      const double area = surfaceArea(body);
      EXPECT_GE(double(ps.size()), vc.volume / (l * l * l) - 1e-9);
      EXPECT_LE(double(ps.size()), vc.volume / (l * l * l) + area * std::sqrt(3.0) / (l * l));
    }
}

// A cube of edge 4 l, however turned, is cut into 4³ whole cells of volume l³ (the lattice is aligned with
// its largest face and that face's edge); the particles nearest each face lie exactly l/2 under it; a tile of
// edge l is one particle at its centroid.
TEST(ShellParticles, ABoxOfWholeCellsIsCutIntoWholeCells) {
  const double l = 0.5e-6;
  const ConvexPolyhedron cube = turned(shapes::cube(4 * l));
  const std::vector<ShellParticle> ps = shellParticles(cube, l, kInf);
  ASSERT_EQ(ps.size(), 64u);
  double shallowest = kInf;
  for (const ShellParticle& p : ps) {
    EXPECT_NEAR(p.volume / (l * l * l), 1.0, 1e-9);
    const double d = insideDepth(cube, p.position);
    shallowest = std::min(shallowest, d);
    // Depths (k + ½) l, k = 0, 1 (the centre of a 4-cell cube is 2 l deep).
    EXPECT_NEAR(std::fmod(d / l, 1.0), 0.5, 1e-9);
  }
  EXPECT_NEAR(shallowest / l, 0.5, 1e-9);
  for (const Face& f : cube.faces()) {  // each face has 16 particles l/2 under it
    int under = 0;
    for (const ShellParticle& p : ps)
      under += std::abs(-f.plane.signedDistance(p.position) - 0.5 * l) < 1e-9 * l;
    EXPECT_EQ(under, 16);
  }
  const ConvexPolyhedron tile = turned(shapes::cube(l));
  const std::vector<ShellParticle> one = shellParticles(tile, l, kInf);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR((one[0].position - tile.centroid()).norm() / l, 0.0, 1e-9);
  EXPECT_NEAR(one[0].volume / (l * l * l), 1.0, 1e-9);
}

// The depth filter keeps exactly the pieces of the full tiling whose centroid is shallower than the depth
// (the oracle: the full tiling, filtered here), and a depth beyond the inradius keeps them all.
TEST(ShellParticles, TheDepthFilterKeepsThePiecesShallowerThanTheDepth) {
  const ConvexPolyhedron grain = turned(shapes::randomGrain({18, 3, 4e-6, 0.7}));
  const double l = 0.4e-6, depth = 3 * l;
  const std::vector<ShellParticle> all = shellParticles(grain, l, kInf);
  const std::vector<ShellParticle> shell = shellParticles(grain, l, depth);
  std::vector<ShellParticle> expected;
  for (const ShellParticle& p : all)
    if (insideDepth(grain, p.position) < depth) expected.push_back(p);
  ASSERT_EQ(shell.size(), expected.size());
  ASSERT_LT(shell.size(), all.size());  // the grain's core (inradius > 2.8 µm) is left out
  for (std::size_t i = 0; i < shell.size(); ++i) {
    EXPECT_EQ(shell[i].position, expected[i].position);
    EXPECT_EQ(shell[i].volume, expected[i].volume);
  }
  EXPECT_EQ(shellParticles(grain, l, 100e-6).size(), all.size());
}

TEST(ShellParticles, RefusesAnUnusableSpacingOrTooManyParticles) {
  const ConvexPolyhedron cube = shapes::cube(1e-6);
  EXPECT_THROW(shellParticles(cube, 0.0, kInf), std::invalid_argument);
  EXPECT_THROW(shellParticles(cube, -1e-6, kInf), std::invalid_argument);
  EXPECT_THROW(shellParticles(cube, 1e-7, 0.0), std::invalid_argument);
  EXPECT_THROW(shellParticles(cube, 1e-7, kInf, 999), std::invalid_argument);  // 1000 cells
  EXPECT_EQ(shellParticles(cube, 1e-7, kInf, 1000).size(), 1000u);
}

}  // namespace
}  // namespace demsph::geometry
