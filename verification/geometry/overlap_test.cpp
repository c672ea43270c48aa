// DEM contact geometry of two convex polyhedra (Nassauer, Liedke & Kuna 2016, §2, Eq. 4; conventions in
// geometry/overlap.hpp): overlap volume Vo, centroid Co, normal n_f (from A into B, Eq. 4 over the faces on
// A's planes), depth d (extent along n_f). Checked against
//   * exact hand geometry: boxes at known offsets, cubes rotated by 45°, a contained body;
//   * a brute-force intersection: all triples of the 2 × (8 … 24) planes, divergence-theorem moments;
//   * seeded Monte Carlo with a 4-standard-error bound;
//   * the spherical cap π δ² (R − δ/3) for geodesic spheres pressed into a box, with rigorous bounds.
#include "geometry/overlap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/convex_polyhedron.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"
#include "slow_mode.hpp"

// The suite OverlapSlow (label `slow`, verification/slow_mode.hpp) repeats the sampled statements with 10×
// the random pairs and the geodesic sphere refined once more (level 4, 5120 faces).
namespace demsph::verification {
namespace {

/// The number of samples relative to the default test: 10 in the slow one.
int scale() {
  return slowRun() ? 10 : 1;
}

namespace g = demsph::geometry;
namespace cf = closed_form;
using g::ConvexPolyhedron;
using g::OverlapResult;
using g::Vec3;

g::Pose at(const Vec3& position, const g::Quat& q = g::Quat::Identity()) {
  g::Pose p;
  p.position = position;
  p.orientation = q;
  return p;
}

g::Quat aboutZ(double angle) {
  return g::Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ()));
}

/// Faces of a library polyhedron as oracle faces (its planes and loops), for the oracle's own plane cut.
OraclePolyhedron asOracle(const ConvexPolyhedron& poly) {
  OraclePolyhedron out;
  out.scale = 0;
  for (const g::Face& f : poly.faces()) {
    OracleFace of;
    of.plane = static_cast<int>(out.planes.size());
    of.support = f.plane;
    for (int v : f.loop) of.loop.push_back(poly.vertices()[v]);
    Vec3 va = Vec3::Zero();
    for (std::size_t i = 0; i < of.loop.size(); ++i)
      va += of.loop[i].cross(of.loop[(i + 1) % of.loop.size()]);
    of.area = 0.5 * va.dot(f.plane.normal);
    out.planes.push_back(f.plane);
    out.tags.push_back(0);
    out.scale = std::max(out.scale, std::abs(f.plane.offset));
    out.faces.push_back(std::move(of));
  }
  out.vertices = poly.vertices();
  return out;
}

std::vector<g::Plane> worldPlanes(const ConvexPolyhedron& body) {
  std::vector<g::Plane> out;
  for (const g::Face& f : body.faces()) out.push_back(f.plane);
  return out;
}

// -------------------------------------------------------------------------------------- exact hand geometry
// Exact geometry, tolerance 1e-12 relative: the overlap's vertices are O(10) clipping interpolations of O(1)
// coordinates (rounding ~1e-16 each); volume, centroid and face sums add O(100) products.
constexpr double kRel = 1e-12;

void expectOverlap(const OverlapResult& r, double volume, const Vec3& centroid, const Vec3& normal,
                   double depth, double scale) {
  ASSERT_TRUE(r.overlapping);
  EXPECT_LE(std::abs(r.volume / volume - 1.0), kRel);
  EXPECT_LE((r.centroid - centroid).norm(), kRel * scale);
  EXPECT_LE((r.normal - normal.normalized()).norm(), kRel);
  EXPECT_LE(std::abs(r.depth - depth), kRel * scale);
}

// A = 2×2×2 box at the origin, B = unit cube at (1.3, 0.1, −0.2): B crosses only A's +x face, so the overlap
// is the box [0.8, 1] × [−0.4, 0.6] × [−0.7, 0.3]: Vo = 0.2, Co = (0.9, 0.1, −0.2); the only overlap face on
// A's planes is x = 1, so n_f = +x (from A into B) and d = 0.2. Mirrored to A's −y face: n_f = −y.
TEST(Overlap, BoxesThroughOneFaceByHand) {
  const ConvexPolyhedron A = g::shapes::box({2, 2, 2});
  const ConvexPolyhedron B = g::shapes::cube(1.0).transformed(at({1.3, 0.1, -0.2}));
  const OverlapResult r = g::overlap(A, B);
  expectOverlap(r, 0.2, {0.9, 0.1, -0.2}, {1, 0, 0}, 0.2, 1.0);
  EXPECT_TRUE(r.normalFromFaces);
  const OverlapResult s = g::overlap(A, g::shapes::cube(1.0).transformed(at({0.1, -1.25, 0.2})));
  expectOverlap(s, 0.25, {0.1, -0.875, 0.2}, {0, -1, 0}, 0.25, 1.0);
}

// B through A's +x/+y edge: overlap [0.7, 1] × [0.8, 1] × [−0.4, 0.6] (Lx = 0.3, Ly = 0.2, Lz = 1): Vo =
// 0.06, Co = (0.85, 0.9, 0.1). Faces on A: x = 1 (area Ly·Lz = 0.2), y = 1 (area Lx·Lz = 0.3): n_f ∝ (0.2,
// 0.3, 0), d = (Lx·0.2 + Ly·0.3)/|(0.2, 0.3)| = 0.12/√0.13. The intersection polyhedron carries owners: A's
// faces sum to area 0.5, B's to 0.2 + 0.3 + 2·0.06, and the vector areas of all faces cancel (closed
// surface).
TEST(Overlap, BoxesThroughAnEdgeByHand) {
  const ConvexPolyhedron A = g::shapes::box({2, 2, 2});
  const ConvexPolyhedron B = g::shapes::cube(1.0).transformed(at({1.2, 1.3, 0.1}));
  expectOverlap(g::overlap(A, B), 0.06, {0.85, 0.9, 0.1}, {0.2, 0.3, 0}, 0.12 / std::sqrt(0.13), 1.0);
  const auto I = g::intersection(A, B);
  ASSERT_TRUE(I.has_value());
  double areaA = 0, areaB = 0;
  Vec3 closure = Vec3::Zero();
  for (const g::Face& f : I->faces()) {
    const Vec3 va = g::faceVectorArea(*I, f);
    (f.owner == 0 ? areaA : areaB) += va.norm();
    closure += va;
    const ConvexPolyhedron& owner = f.owner == 0 ? A : B;  // the face lies on one of its owner's planes
    double best = 1e300;
    for (const g::Face& of : owner.faces())
      best = std::min(best,
                      (of.plane.normal - f.plane.normal).norm() + std::abs(of.plane.offset - f.plane.offset));
    EXPECT_LE(best, 1e-14);
  }
  EXPECT_LE(std::abs(areaA - 0.5), kRel);
  EXPECT_LE(std::abs(areaB - 0.62), kRel);
  EXPECT_LE(closure.norm(), kRel);
}

// A unit cube turned 45° about z (corner at x = √2/2) reaches into the box B = [½, 3/2] × [−3/2, 3/2]²: the
// overlap is a prism over the right isosceles triangle of height h = √2/2 − ½ and base 2h on x = ½, length 1
// in z: Vo = h², Co = (½ + h/3, 0, 0). A's faces in it: the two slanted faces (area √2·h each, normals
// (1, ±1, 0)/√2) and its top and bottom (which cancel): Σ A_i n_i = 2h·x̂, so n_f = +x and d = h.
// The other way round, the turned cube B reaches with its edge into the face x = 1 of the 2×2×2 box A, to
// depth h = 0.2: the triangle now has its apex on B's edge: Vo = h², Co = (1 − h/3, 0, 0), n_f = +x, d = h.
TEST(Overlap, CubeTurned45DegreesByHand) {
  const double h = std::sqrt(0.5) - 0.5;
  const ConvexPolyhedron A = g::shapes::cube(1.0).transformed(at(Vec3::Zero(), aboutZ(std::numbers::pi / 4)));
  const ConvexPolyhedron B = g::shapes::box({1, 3, 3}).transformed(at({1.0, 0, 0}));
  expectOverlap(g::overlap(A, B), h * h, {0.5 + h / 3, 0, 0}, {1, 0, 0}, h, 1.0);

  const double h2 = 0.2;
  const ConvexPolyhedron A2 = g::shapes::box({2, 2, 2});
  const ConvexPolyhedron B2 =
      g::shapes::cube(1.0).transformed(at({1.0 - h2 + std::sqrt(0.5), 0, 0}, aboutZ(std::numbers::pi / 4)));
  expectOverlap(g::overlap(A2, B2), h2 * h2, {1.0 - h2 / 3, 0, 0}, {1, 0, 0}, h2, 1.0);
}

// n_f points from A into B, so the force on B, +Fn·n_f, pushes B away from A: for unit cubes 0.9 apart along
// ±x, ±y, ±z the normal is the unit offset (Vo = 0.1, d = 0.1), and swapping the arguments flips it.
TEST(Overlap, NormalPointsFromAIntoB) {
  const ConvexPolyhedron A = g::shapes::cube(1.0);
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      const Vec3 offset = 0.9 * sign * Vec3::Unit(axis);
      const ConvexPolyhedron B = g::shapes::cube(1.0).transformed(at(offset));
      expectOverlap(g::overlap(A, B), 0.1, 0.5 * offset, offset, 0.1, 1.0);
      expectOverlap(g::overlap(B, A), 0.1, 0.5 * offset, -offset, 0.1, 1.0);
    }
}

// Coplanar faces (two equal cubes side by side, their top, bottom and side faces on common planes): the
// overlap faces on the shared planes lie on A's planes as much as on B's and cancel in pairs, so they must
// not tilt n_f: it stays ±x exactly, with Vo = 0.2, Co = (0.4, 0, 0), d = 0.2 (a resting stack in DEM).
TEST(Overlap, CoplanarFacesDoNotTiltTheNormal) {
  const ConvexPolyhedron A = g::shapes::cube(1.0);
  const ConvexPolyhedron B = g::shapes::cube(1.0).transformed(at({0.8, 0, 0}));
  expectOverlap(g::overlap(A, B), 0.2, {0.4, 0, 0}, {1, 0, 0}, 0.2, 1.0);
  expectOverlap(g::overlap(B, A), 0.2, {0.4, 0, 0}, {-1, 0, 0}, 0.2, 1.0);
}

// B wholly inside A: no overlap face lies on A, so (overlap.hpp) n_f is the unit vector from A's centroid to
// B's centroid and normalFromFaces = false; Vo = V_B, Co = c_B, and d = the extent of B along n_f, for a cube
// of edge e with axes R e_k: e·Σ_k |n_f·R e_k|. B is turned by a generic rotation so that its faces' vector
// areas cancel only up to rounding. With the arguments swapped (A inside B) every overlap face lies on A and
// they sum to rounding noise, not to a direction: the normal must still be the centroid direction, flipped.
TEST(Overlap, ContainedBodyUsesCentroidDirection) {
  const Vec3 c(0.3, 0.2, 0.1);
  const Vec3 n = c.normalized();
  const g::Quat q = g::Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const ConvexPolyhedron big = g::shapes::cube(2.0);
  const ConvexPolyhedron small = g::shapes::cube(0.5).transformed(at(c, q));
  const g::Mat3 R = q.toRotationMatrix();
  const double d = 0.5 * (std::abs(n.dot(R.col(0))) + std::abs(n.dot(R.col(1))) + std::abs(n.dot(R.col(2))));
  const OverlapResult r = g::overlap(big, small);
  expectOverlap(r, 0.125, c, n, d, 1.0);
  EXPECT_FALSE(r.normalFromFaces);
  const OverlapResult s = g::overlap(small, big);
  expectOverlap(s, 0.125, c, -n, d, 1.0);
  EXPECT_FALSE(s.normalFromFaces);
}

struct OracleOverlap {
  bool overlapping = false;
  OracleMoments moments;
  Vec3 normal = Vec3::Zero();
  double depth = 0, sumAn = 0, perimeterA = 0, reach = 0;
};

/// The overlap from the union of both bodies' planes by brute force (tag 0 = A, 1 = B).
OracleOverlap bruteForceOverlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  std::vector<g::Plane> planes = worldPlanes(a);
  std::vector<int> tags(planes.size(), 0);
  for (const g::Plane& p : worldPlanes(b)) {
    planes.push_back(p);
    tags.push_back(1);
  }
  const OraclePolyhedron o = bruteForcePolyhedron(planes, tags);
  OracleOverlap r;
  if (o.empty()) return r;
  r.moments = divergenceMoments(o);
  if (!(r.moments.volume > 0)) return r;
  r.overlapping = true;
  Vec3 s = Vec3::Zero();
  for (const OracleFace& f : o.faces)
    if (f.tag == 0) {
      s += f.area * f.support.normal;
      r.perimeterA += f.perimeter;
    }
  r.sumAn = s.norm();
  r.normal = s / r.sumAn;
  double lo = 1e300, hi = -1e300;
  for (const Vec3& v : o.vertices) {
    lo = std::min(lo, r.normal.dot(v));
    hi = std::max(hi, r.normal.dot(v));
    r.reach = std::max(r.reach, (v - r.moments.centroid).norm());
  }
  r.depth = hi - lo;
  return r;
}

// Edge against edge: A's edge x = y = ½ (along z) and B's edge along (1, −1, 0)/√2, crossing at right angles
// at (½, ½, 0), both bisectors on the line (1, 1, 0): no face plane of either separates them. B is the unit
// cube turned by Rz(−45°)·Rx(45°) (an edge along x at y = −√2/2 becomes that edge) and centred at (1, 1, 0)
// − ε (1, 1, 0)/√2. With u the coordinate along n = (1, 1, 0)/√2 from the touching point and s, w along B's
// and A's edges, A is u <= −|s| and B is u >= |w| − ε, so the overlap is {|w| − ε <= u <= −|s|}:
// Vo = ∫∫_{|s|+|w|<=ε} (ε − |s| − |w|) ds dw = 2ε³/3; the map (u, s, w) → (−u − ε, w, s) preserves it, so
// Co = (½, ½, 0) − (ε/2) n; A's two faces in it have equal areas, so n_f = n; d = ε. Tolerance 1e-9 relative
// for Vo (rounding ~1e-16 on coordinates over a size ε = 1e-3: ~3e-13 in ε³), 1e-12 for the rest. At ε = 0
// the edges only touch: no overlap.
TEST(Overlap, CrossedEdgesOverlapInAPyramidOfVolumeTwoThirdsEpsilonCubed) {
  const ConvexPolyhedron A = g::shapes::cube(1.0);
  const g::Quat q = g::Quat(Eigen::AngleAxisd(-std::numbers::pi / 4, Vec3::UnitZ())) *
                    g::Quat(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX()));
  const Vec3 n = Vec3(1, 1, 0).normalized();
  const double eps = 1e-3;
  const ConvexPolyhedron B = g::shapes::cube(1.0).transformed(at(Vec3(1, 1, 0) - eps * n, q));
  const OverlapResult r = g::overlap(A, B);
  ASSERT_TRUE(r.overlapping);
  EXPECT_LE(std::abs(r.volume / (2 * eps * eps * eps / 3) - 1), 1e-9);
  EXPECT_LE((r.centroid - (Vec3(0.5, 0.5, 0) - 0.5 * eps * n)).norm(), 1e-12);
  EXPECT_LE((r.normal - n).norm(), 1e-12);
  EXPECT_LE(std::abs(r.depth - eps), 1e-12);
  EXPECT_TRUE(r.normalFromFaces);
  const OverlapResult touching = g::overlap(A, g::shapes::cube(1.0).transformed(at(Vec3(1, 1, 0), q)));
  EXPECT_FALSE(touching.overlapping);
  EXPECT_EQ(touching.volume, 0.0);
}

// Translation invariance far from the origin (a 2 µm-scale pair placed 2000 sizes away, as in a large DEM
// domain): Vo, n_f and d are unchanged and Co moves with the bodies. The moved vertices carry rounding
// eps·|t| ≈ 2000·1.1e-16 L = 2.2e-13 L, so the perturbation bounds of the random-pair test apply with
// δ = 10·eps·(|t| + L) (the factor 10 for the O(10) interpolations that compound along a clipped edge).
TEST(Overlap, FarFromTheOriginTheOverlapOnlyMoves) {
  Rng rng(4);
  int overlapping = 0;
  for (int i = 0; i < 60; ++i) {
    const double size = 2e-6;
    const g::shapes::RandomGrainParams pa{.planes = 16, .seed = 900u + 2u * i, .radius = size};
    const g::shapes::RandomGrainParams pb{.planes = 20, .seed = 901u + 2u * i, .radius = size};
    const g::Quat qa = rng.rotation(), qb = rng.rotation();
    const Vec3 offset = rng.uniform(0.0, 2.6) * size * rng.unitVector();
    const Vec3 far = 2000 * size * Vec3(0.6, -0.48, 0.64);
    const ConvexPolyhedron a0 = g::shapes::randomGrain(pa).transformed(at(Vec3::Zero(), qa));
    const ConvexPolyhedron b0 = g::shapes::randomGrain(pb).transformed(at(offset, qb));
    const ConvexPolyhedron a1 = g::shapes::randomGrain(pa).transformed(at(far, qa));
    const ConvexPolyhedron b1 = g::shapes::randomGrain(pb).transformed(at(far + offset, qb));
    const OverlapResult r0 = g::overlap(a0, b0), r1 = g::overlap(a1, b1);
    const OracleOverlap o = bruteForceOverlap(a0, b0);
    if (!o.overlapping || o.moments.volume < 1e-6 * a0.volume()) continue;  // clear contacts only
    ++overlapping;
    ASSERT_TRUE(r0.overlapping && r1.overlapping);
    const double L = a0.lengthScale();
    const double delta = 10 * std::numeric_limits<double>::epsilon() * (far.norm() + L);
    const double tv = delta * o.moments.area;
    const double tc = 2 * delta * o.moments.area * o.reach / o.moments.volume;
    const double tn = 2 * delta * o.perimeterA / o.sumAn;
    EXPECT_LE(std::abs(r1.volume - r0.volume), tv);
    EXPECT_LE((r1.centroid - far - r0.centroid).norm(), tc);
    EXPECT_LE((r1.normal - r0.normal).norm(), tn);
    EXPECT_LE(std::abs(r1.depth - r0.depth), 2 * delta + 2 * o.reach * tn);
  }
  EXPECT_GE(overlapping, 18);  // >= 30 % of the pairs are clear contacts
  EXPECT_LE(overlapping, 48);
}

// ------------------------------------------------------------------------------------ random grain pairs
struct Pair {
  ConvexPolyhedron a, b;
  double distance;  ///< between the grains' frame origins, in radii
};

/// 2 × (8 … 24)-plane grains of radius 1 (minRatio 0.7), uniform rotations, B's centre at a uniform direction
/// and a distance uniform in [0, 3.4] radii from A's (A itself shifted by up to 2 radii from the origin).
std::vector<Pair> randomPairs(int count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Pair> out;
  for (int i = 0; i < count; ++i) {
    const g::shapes::RandomGrainParams pa{.planes = rng.uniformInt(8, 24), .seed = 100u + 2u * i};
    const g::shapes::RandomGrainParams pb{.planes = rng.uniformInt(8, 24), .seed = 101u + 2u * i};
    const Vec3 ca = rng.inBox(Vec3::Constant(-2.0), Vec3::Constant(2.0));
    const g::Quat qa = rng.rotation(), qb = rng.rotation();
    const Vec3 dir = rng.unitVector();
    const double dist = rng.uniform(0.0, 3.4);
    out.push_back({g::shapes::randomGrain(pa).transformed(at(ca, qa)),
                   g::shapes::randomGrain(pb).transformed(at(ca + dist * dir, qb)), dist});
  }
  return out;
}

/// The random pairs of the exact tests with their brute-force overlaps, computed once per process.
struct PairCase {
  Pair pair;
  OracleOverlap oracle;
};
const std::vector<PairCase>& exactPairCases() {
  auto make = [](int count) {
    std::vector<PairCase> out;
    for (Pair& p : randomPairs(count, 8)) {
      OracleOverlap o = bruteForceOverlap(p.a, p.b);
      out.push_back({std::move(p), std::move(o)});
    }
    return out;
  };
  if (slowRun()) {
    static const std::vector<PairCase> slow = make(3000);
    return slow;
  }
  static const std::vector<PairCase> cases = make(300);
  return cases;
}

// Tolerances of the exact comparisons, from a perturbation bound: if every overlap vertex is off by at most
// δ, the surface moves by at most δ, so |ΔVo| <= δ·S (S the overlap's surface area), |ΔCo| <= 2δ·S·ρ/Vo
// (ρ the largest vertex distance from Co), |Δ(Σ A_i n_i)| <= δ·P_A (P_A the perimeter of A's faces) and
// |Δn_f| <= 2δ·P_A/|Σ A_i n_i|, |Δd| <= 2δ + 2ρ|Δn_f|. The library clips A by B's planes without merging and
// snaps a vertex within kClipRelTol·L = 1e-11 L of a plane onto it; δ = kClipRelTol·L covers that.
struct OverlapTolerance {
  double volume, centroid, normal, depth;
};
OverlapTolerance toleranceFor(const OracleOverlap& o, double lengthScale) {
  const double delta = g::kClipRelTol * lengthScale;
  OverlapTolerance t;
  t.volume = delta * o.moments.area;
  t.centroid = 2 * delta * o.moments.area * o.reach / o.moments.volume;
  t.normal = 2 * delta * o.perimeterA / o.sumAn;
  t.depth = 2 * delta + 2 * o.reach * t.normal;
  return t;
}

// 300 random pairs against the brute-force intersection: the overlapping flag, Vo, Co, n_f and d within the
// perturbation bounds above. The sample is representative: 30–70 % of the pairs overlap, and among those
// both shallow (Vo < 5 % of the smaller grain) and deep (> 30 %) contacts occur.
DEMSPH_TEST_AND_SLOW(Overlap, RandomGrainPairsMatchBruteForceIntersection) {
  int overlapping = 0, shallow = 0, deep = 0;
  std::array<double, 4> worst{};  // largest error / tolerance seen (volume, centroid, normal, depth)
  const std::vector<PairCase>& cases = exactPairCases();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("pair " + std::to_string(i));
    const Pair& p = cases[i].pair;
    const OracleOverlap& o = cases[i].oracle;
    const OverlapResult r = g::overlap(p.a, p.b);
    const double L = std::max(p.a.lengthScale(), p.b.lengthScale());
    if (!o.overlapping || !r.overlapping) {
      // disagreement is allowed only for a sliver thinner than the clipping tolerance
      EXPECT_LE(std::max(r.volume, o.overlapping ? o.moments.volume : 0.0), g::kClipRelTol * L * L * L);
      if (!r.overlapping) {
        EXPECT_EQ(r.volume, 0.0);
        EXPECT_EQ(r.normal, Vec3::Zero());
        EXPECT_EQ(r.depth, 0.0);
      }
      continue;
    }
    ++overlapping;
    const double vmin = std::min(p.a.volume(), p.b.volume());
    shallow += o.moments.volume < 0.05 * vmin;
    deep += o.moments.volume > 0.30 * vmin;
    const OverlapTolerance t = toleranceFor(o, L);
    worst[0] = std::max(worst[0], std::abs(r.volume - o.moments.volume) / t.volume);
    worst[1] = std::max(worst[1], (r.centroid - o.moments.centroid).norm() / t.centroid);
    worst[2] = std::max(worst[2], (r.normal - o.normal).norm() / t.normal);
    worst[3] = std::max(worst[3], std::abs(r.depth - o.depth) / t.depth);
    EXPECT_LE(std::abs(r.volume - o.moments.volume), t.volume);
    EXPECT_LE((r.centroid - o.moments.centroid).norm(), t.centroid);
    EXPECT_TRUE(r.normalFromFaces);
    EXPECT_LE((r.normal - o.normal).norm(), t.normal);
    EXPECT_LE(std::abs(r.depth - o.depth), t.depth);
    if (HasFailure()) break;
  }
  RecordProperty("overlapping", overlapping);
  RecordProperty("shallow", shallow);
  RecordProperty("deep", deep);
  for (int k = 0; k < 4; ++k)
    RecordProperty("worstErrorOverTolerance" + std::to_string(k), std::to_string(worst[k]));
  EXPECT_GE(overlapping, 90 * scale());   // 30 %
  EXPECT_LE(overlapping, 210 * scale());  // 70 %
  EXPECT_GE(shallow, 10 * scale());
  EXPECT_GE(deep, 10 * scale());
}

// Swapping A and B gives the same Vo, Co and d and the opposite n_f (overlap.hpp), within the perturbation
// bounds above (the two orders clip in a different order and round differently).
DEMSPH_TEST_AND_SLOW(Overlap, SwappingBodiesFlipsOnlyTheNormal) {
  int overlapping = 0;
  for (const auto& [p, oracle] : exactPairCases()) {
    const OverlapResult ab = g::overlap(p.a, p.b), ba = g::overlap(p.b, p.a);
    ASSERT_EQ(ab.overlapping, ba.overlapping);
    if (!ab.overlapping || !oracle.overlapping)
      continue;  // (slivers below the clip tolerance: previous test)
    ++overlapping;
    const OverlapTolerance t = toleranceFor(oracle, std::max(p.a.lengthScale(), p.b.lengthScale()));
    EXPECT_LE(std::abs(ab.volume - ba.volume), t.volume);
    EXPECT_LE((ab.centroid - ba.centroid).norm(), t.centroid);
    EXPECT_LE((ab.normal + ba.normal).norm(), 2 * t.normal);
    EXPECT_LE(std::abs(ab.depth - ba.depth), 2 * t.depth);
    if (HasFailure()) break;
  }
  EXPECT_GE(overlapping, 90 * scale());
  EXPECT_LE(overlapping, 210 * scale());
}

// Monte Carlo over the intersection of the two bounding boxes, N = 30 000 samples per pair, 80 pairs: the
// library's Vo within 4 standard errors of the estimate (binomial, floored at one sample's worth, so a
// library volume of 0 with no hit passes and with many hits fails); Co within 4 standard errors where the
// estimate has at least 300 inside samples. Two-sided 6.3e-5 per check, < 2 % over all (at most 320) checks;
// with the fixed seeds a reproducible pass.
DEMSPH_TEST_AND_SLOW(Overlap, RandomGrainPairsMatchMonteCarlo) {
  constexpr long kSamples = 30000;
  int withCentroid = 0, overlapping = 0;
  std::uint64_t seed = 500;
  const std::vector<Pair> pairs = randomPairs(80 * scale(), 21);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    SCOPED_TRACE("pair " + std::to_string(i));
    const Pair& p = pairs[i];
    const OverlapResult r = g::overlap(p.a, p.b);
    overlapping += r.overlapping;
    const auto [loA, hiA] = boundingBox(p.a.vertices());
    const auto [loB, hiB] = boundingBox(p.b.vertices());
    const Vec3 lo = loA.cwiseMax(loB), hi = hiA.cwiseMin(hiB);
    if ((hi - lo).minCoeff() <= 0) {  // boxes apart: certainly no overlap
      EXPECT_FALSE(r.overlapping);
      continue;
    }
    std::vector<g::Plane> planes = worldPlanes(p.a);
    for (const g::Plane& q : worldPlanes(p.b)) planes.push_back(q);
    const McMoments mc = monteCarloMoments(planes, lo, hi, kSamples, seed++);
    EXPECT_LE(zScore(r.volume, mc.volume), 4.0);
    if (mc.inside >= 300) {
      ++withCentroid;
      for (int k = 0; k < 3; ++k) EXPECT_LE(zScore(r.centroid[k], mc.centroid[k]), 4.0) << "component " << k;
    }
  }
  EXPECT_GE(overlapping, 24 * scale());  // 30–70 % of 80
  EXPECT_LE(overlapping, 56 * scale());
  EXPECT_GE(withCentroid, 20 * scale());
}

// ----------------------------------------------------------------------------- faceted sphere on a plane
// A geodesic sphere (planes tangent to the sphere of radius R, levels 1–3 = 80, 320, 1280 faces) pressed into
// a large box whose top face is at z = −R + δ, δ = 0.2 R. The body lies between the inscribed sphere R and
// its circumsphere R_c, so the overlap contains the cap of height δ of the sphere R and lies in the cap of
// height δ + (R_c − R) of the sphere R_c:  π δ² (R − δ/3) <= Vo <= π h² (R_c − h/3), h = δ + R_c − R. The box
// contributes one face (normal +z), so by closure Σ A_i n_i = −A_cut·ẑ: n_f = −ẑ exactly, and d = δ + s with
// s = −min z − R the body's own sagitta below the sphere, 0 <= s <= R_c − R. Checked: Vo equals this file's
// own face-by-face cut of the body (1e-12 relative, rounding); the sandwich (with 1e-12 relative slack); n_f;
// d = δ + s (1e-12 R); the cap error |Vo/cap − 1| decreasing with the level and below 2 % at level 3 (the
// sandwich alone allows 4.7 % there; in the slow variant below 0.5 % at level 4, where the sagitta is 4×
// smaller); |d − δ| <= R_c − R, decreasing.
DEMSPH_TEST_AND_SLOW(Overlap, GeodesicSpherePressedIntoBoxApproachesSphericalCap) {
  const double R = 1.0, delta = 0.2 * R;
  const double cap = cf::capVolume(R, delta);
  const ConvexPolyhedron box = g::shapes::box({10, 10, 10}).transformed(at({0, 0, -R + delta - 5.0}));
  double previousError = 1e300, previousSagitta = 1e300;
  const int finest = slowRun() ? 4 : 3;
  for (int level = 1; level <= finest; ++level) {
    SCOPED_TRACE("level " + std::to_string(level));
    const ConvexPolyhedron sphere = g::shapes::geodesicSphere(R, level);
    const OverlapResult r = g::overlap(sphere, box);
    ASSERT_TRUE(r.overlapping);
    const double Rc = sphere.boundingRadius();
    double zmin = 1e300;
    for (const Vec3& v : sphere.vertices()) zmin = std::min(zmin, v.z());
    const double s = -zmin - R;
    const OracleMoments cut =
        divergenceMoments(cutByPlane(asOracle(sphere), g::Plane{Vec3::UnitZ(), -R + delta}));
    EXPECT_LE(std::abs(r.volume / cut.volume - 1.0), 1e-12);
    EXPECT_LE((r.centroid - cut.centroid).norm(), 1e-12 * R);
    const double h = delta + Rc - R;
    EXPECT_GE(r.volume, cap * (1 - 1e-12));
    EXPECT_LE(r.volume, cf::capVolume(Rc, h) * (1 + 1e-12));
    EXPECT_TRUE(r.normalFromFaces);
    EXPECT_LE((r.normal + Vec3::UnitZ()).norm(), 1e-12);
    EXPECT_LE(std::abs(r.depth - (delta + s)), 1e-12 * R);
    EXPECT_GE(s, -1e-12 * R);
    EXPECT_LE(r.depth - delta, Rc - R + 1e-12 * R);
    const double error = std::abs(r.volume / cap - 1.0);
    EXPECT_LT(error, previousError);
    EXPECT_LT(Rc - R, previousSagitta);
    previousError = error;
    previousSagitta = Rc - R;
    RecordProperty("capError_level" + std::to_string(level), std::to_string(error));
  }
  EXPECT_LE(previousError, slowRun() ? 0.005 : 0.02);
}

// Pressed flat on one of its faces (the box's top face parallel to that face, at distance R − δ from the
// centre) the contact is a cut parallel to a tangent plane: n_f is that face's normal and d = δ exactly.
TEST(Overlap, GeodesicSpherePressedOnAFaceHasDepthDelta) {
  const double R = 1.0, delta = 0.05;
  const ConvexPolyhedron sphere = g::shapes::geodesicSphere(R, 2);
  const Vec3 n = sphere.faces()[7].plane.normal;
  // box B of size 10 with its face −ẑ turned onto n: B occupies n·x >= R − δ
  const g::Quat q = g::Quat::FromTwoVectors(-Vec3::UnitZ(), -n);
  const ConvexPolyhedron box = g::shapes::box({10, 10, 10}).transformed(at((R - delta + 5.0) * n, q));
  const OverlapResult r = g::overlap(sphere, box);
  ASSERT_TRUE(r.overlapping);
  EXPECT_LE((r.normal - n).norm(), 1e-12);
  EXPECT_LE(std::abs(r.depth - delta), 1e-12 * R);
  const OracleMoments cut = divergenceMoments(cutByPlane(asOracle(sphere), g::Plane{-n, -(R - delta)}));
  EXPECT_LE(std::abs(r.volume / cut.volume - 1.0), 1e-12);
}

}  // namespace
}  // namespace demsph::verification
