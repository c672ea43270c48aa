// Degenerate inputs to the half-space construction (geometry/convex_polyhedron.hpp) and to the overlap
// (geometry/overlap.hpp). For every input the library must either build a valid polyhedron with the right
// volume (exact geometry, tolerances stated per case) or throw GeometryError whose message names the shape;
// nothing may come out NaN. Touching contacts (zero volume) are "not overlapping" with all-zero results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "geometry/closest_point.hpp"
#include "geometry/convex_polyhedron.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/overlap.hpp"
#include "geometry/shapes.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace cf = closed_form;
using g::ConvexPolyhedron;
using g::Plane;
using g::Vec3;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

/// Every number a valid body exposes is finite, Euler's formula holds and the mass properties are finite.
void expectFiniteValidBody(const ConvexPolyhedron& p) {
  ASSERT_FALSE(p.empty());
  for (const Vec3& v : p.vertices()) EXPECT_TRUE(finite(v));
  for (const g::Face& f : p.faces()) EXPECT_TRUE(finite(f.plane.normal) && std::isfinite(f.plane.offset));
  EXPECT_EQ(static_cast<long>(p.vertices().size()) - static_cast<long>(p.edges().size()) +
                static_cast<long>(p.faces().size()),
            2);
  const g::MassProperties mp = g::massProperties(p, 1.0);
  EXPECT_TRUE(std::isfinite(mp.volume) && mp.volume > 0);
  EXPECT_TRUE(finite(mp.centroid) && std::isfinite(mp.inertia.norm()) && finite(mp.principalMoments));
  EXPECT_TRUE(std::isfinite(p.boundingRadius()) && std::isfinite(p.lengthScale()));
}

/// Builds the body and expects GeometryError naming `name`.
void expectNamedError(std::span<const Plane> planes, const std::string& name) {
  SCOPED_TRACE(name);
  try {
    const ConvexPolyhedron p = ConvexPolyhedron::fromPlanes(planes, name);
    ADD_FAILURE() << "built a body with " << p.faces().size() << " faces, volume " << p.volume();
  } catch (const g::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << "message: " << e.what();
  }
}

/// Either a valid body of volume `volume` (within `tol`) or GeometryError naming `name`; returns the body.
std::optional<ConvexPolyhedron> expectValidOrNamedError(std::span<const Plane> planes,
                                                        const std::string& name, double volume, double tol) {
  SCOPED_TRACE(name);
  try {
    ConvexPolyhedron p = ConvexPolyhedron::fromPlanes(planes, name);
    expectFiniteValidBody(p);
    EXPECT_LE(std::abs(p.volume() - volume), tol);
    return p;
  } catch (const g::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << "message: " << e.what();
    return std::nullopt;
  }
}

ConvexPolyhedron build(std::span<const Plane> planes, const std::string& name) {
  return ConvexPolyhedron::fromPlanes(planes, name);
}

std::vector<Plane> cubePlanes() {
  return cf::cube(1.0).planes;
}

// ------------------------------------------------------------------------------------ nearly parallel planes
// A "roof" on the unit cube: its top replaced by two planes through the ridge x = 0, z = ½, tilted by ±θ
// (θ = 1e-9 rad) about it: n = (±sin θ, 0, cos θ), offset ½ cos θ. Two faces meeting at a dihedral angle of
// π − 2e-9, V = 1 − ¼ tan θ, 7 faces, 10 vertices, 15 edges. The volume deficit (2.5e-10) must be resolved:
// tolerance 1e-13 (vertex rounding ~1e-16 on O(1) coordinates; the ridge vertices are ill-conditioned only
// along the ridge, which does not change the volume). Tilted about an edge of the top instead (the plane
// through x = −½, z = ½), the top plane touches the body only along that edge and is dropped:
// V = 1 − ½ tan θ, 6 faces.
TEST(DegenerateInputs, NearlyParallelPlanesAtOneNanoradian) {
  const double t = 1e-9;
  std::vector<Plane> roof = cubePlanes();
  roof.erase(roof.begin() + 4);  // drop z <= ½
  roof.push_back({{std::sin(t), 0, std::cos(t)}, 0.5 * std::cos(t)});
  roof.push_back({{-std::sin(t), 0, std::cos(t)}, 0.5 * std::cos(t)});
  const ConvexPolyhedron r = build(roof, "roof");
  expectFiniteValidBody(r);
  EXPECT_LE(std::abs(r.volume() - (1 - 0.25 * std::tan(t))), 1e-13);
  EXPECT_EQ(r.faces().size(), 7u);
  EXPECT_EQ(r.vertices().size(), 10u);
  EXPECT_EQ(r.edges().size(), 15u);

  std::vector<Plane> wedge = cubePlanes();
  wedge.push_back({{std::sin(t), 0, std::cos(t)}, -0.5 * std::sin(t) + 0.5 * std::cos(t)});
  const ConvexPolyhedron w = build(wedge, "wedge");
  expectFiniteValidBody(w);
  EXPECT_LE(std::abs(w.volume() - (1 - 0.5 * std::tan(t))), 1e-13);
  EXPECT_EQ(w.faces().size(), 6u);
  EXPECT_EQ(w.vertices().size(), 8u);
}

// ------------------------------------------------------------------------------------------------- sliver
// A 1 × 0.8 × 1e-6 sliver: V = 8e-7, A = 2·0.8 + 3.6e-6, I = m/12·diag(0.64 + 1e-12, 1 + 1e-12, 1.64), 8
// vertices. Tolerance 1e-8 relative: vertex coordinates carry rounding of a few eps × the construction box (≈
// L = 1.28), i.e. ~1e-15 absolute on a thickness of 1e-6 → ~1e-9 relative in V and I_xx, I_yy. The sliver's
// closest point from inside mid-plane (thickness/2 from both big faces) and its overlap with a unit cube (it
// pokes 0.7 through the cube's +x face: Vo = 0.7·0.8·1e-6, n_f = +x, d = 0.7) are as exact.
TEST(DegenerateInputs, SliverOfAspectRatioOneMillion) {
  const cf::Box box{Vec3(1.0, 0.8, 1e-6)};
  const double tol = 1e-8;
  for (const ConvexPolyhedron& s : {g::shapes::box(box.size), build(box.planes(), "sliver")}) {
    expectFiniteValidBody(s);
    EXPECT_EQ(s.vertices().size(), 8u);
    EXPECT_EQ(s.faces().size(), 6u);
    const g::MassProperties mp = g::massProperties(s, 1.0);
    EXPECT_LE(std::abs(mp.volume / box.volume() - 1), tol);
    EXPECT_LE(std::abs(mp.area / box.area() - 1), tol);
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(mp.inertia(i, i) / box.inertia(1.0)(i, i) - 1), tol);
    EXPECT_LE(std::abs(mp.inertia(0, 1)) + std::abs(mp.inertia(1, 2)) + std::abs(mp.inertia(0, 2)),
              tol * box.inertia(1.0).trace());
    const g::SurfacePoint in = g::closestPoint(s, Vec3(0.1, 0.2, 0.0));
    EXPECT_LE(std::abs(in.signedDistance + 0.5e-6), tol * 0.5e-6);
    EXPECT_EQ(in.feature, g::Feature::Face);
    const g::SurfacePoint out = g::closestPoint(s, Vec3(0.1, 0.2, 1.0));
    EXPECT_LE(std::abs(out.distance - (1.0 - 0.5e-6)), 1e-12);
    EXPECT_LE((out.point - Vec3(0.1, 0.2, 0.5e-6)).norm(), 1e-12);
  }
  g::Pose pose;
  pose.position = Vec3(0.3, 0, 0);
  const g::OverlapResult r = g::overlap(g::shapes::cube(1.0), g::shapes::box(box.size).transformed(pose));
  ASSERT_TRUE(r.overlapping);
  EXPECT_LE(std::abs(r.volume / (0.7 * 0.8e-6) - 1), tol);
  // the centroid is a volume-weighted mean of thin pieces: their relative volume errors (~1e-9) move it by
  // that fraction of the extent, so it gets the same 1e-8 relative tolerance (of the 0.7 extent)
  EXPECT_LE((r.centroid - Vec3(0.15, 0, 0)).norm(), tol * 0.7);
  EXPECT_LE((r.normal - Vec3::UnitX()).norm(), 1e-12);
  EXPECT_LE(std::abs(r.depth - 0.7), 1e-12);
}

// ------------------------------------------------------------------------------------------ redundant planes
// Duplicates (exact copies, copies with normal and offset scaled by 2.5, copies shifted inside the clipping
// tolerance by 1e-14) give the same body as the planes without them: same face count, the same vertex set
// within 1e-12 L, the same volume within 1e-12 relative (a different clipping order only rounds differently).
TEST(DegenerateInputs, DuplicatedPlanesChangeNothing) {
  for (const auto& [name, base] : {std::pair<std::string, std::vector<Plane>>{"cube", cubePlanes()},
                                   {"icosahedron", cf::icosahedron(1.0).planes},
                                   {"grain", g::shapes::randomGrainPlanes({.planes = 18, .seed = 11})}}) {
    SCOPED_TRACE(name);
    const ConvexPolyhedron ref = build(base, name);
    std::vector<Plane> dup;
    for (const Plane& p : base) {
      dup.push_back(p);
      dup.push_back(p);
      dup.push_back({2.5 * p.normal, 2.5 * p.offset});
    }
    for (const Plane& p : base) dup.push_back({p.normal, p.offset + 1e-14});
    const ConvexPolyhedron d = build(dup, name + " with duplicates");
    expectFiniteValidBody(d);
    EXPECT_EQ(d.faces().size(), ref.faces().size());
    EXPECT_EQ(d.vertices().size(), ref.vertices().size());
    EXPECT_LE(std::abs(d.volume() / ref.volume() - 1), 1e-12);
    for (const Vec3& v : d.vertices())
      EXPECT_LE(nearestDistance(ref.vertices(), v), 1e-12 * ref.lengthScale());
  }
}

// A plane that cuts nothing (x <= 5, and one far along (1,1,1)) is dropped: 6 faces, V = 1 (1e-12), and no
// face comes from it.
TEST(DegenerateInputs, PlaneThatCutsNothingIsDropped) {
  std::vector<Plane> planes = cubePlanes();
  planes.push_back({Vec3::UnitX(), 5.0});
  planes.push_back({Vec3(1, 1, 1).normalized(), 10.0});
  const ConvexPolyhedron p = build(planes, "cube+far");
  expectFiniteValidBody(p);
  EXPECT_EQ(p.faces().size(), 6u);
  EXPECT_LE(std::abs(p.volume() - 1), 1e-12);
  for (const g::Face& f : p.faces()) EXPECT_LT(f.source, 6);
}

// Planes that only touch the body (through a vertex: (1,1,1)·x <= √3/2·√3; along an edge: (1,1,0)·x <= 1;
// and one cutting off a corner tetrahedron of edge 3e-13, below the clipping tolerance 1e-11 L) are dropped:
// 6 faces, 8 vertices, V = 1 within 1e-12. The same for a plane through a vertex of the icosahedron.
TEST(DegenerateInputs, PlaneTouchingOnlyAVertexOrAnEdgeIsDropped) {
  const Vec3 d111 = Vec3(1, 1, 1).normalized();
  for (const auto& [name, extra] : {std::pair<std::string, Plane>{"vertex", {d111, std::sqrt(3.0) / 2}},
                                    {"edge", {Vec3(1, 1, 0).normalized(), std::sqrt(0.5)}},
                                    {"corner", {d111, std::sqrt(3.0) / 2 - 1e-13}}}) {
    std::vector<Plane> planes = cubePlanes();
    planes.push_back(extra);
    const ConvexPolyhedron p = build(planes, name);
    expectFiniteValidBody(p);
    EXPECT_EQ(p.faces().size(), 6u) << name;
    EXPECT_EQ(p.vertices().size(), 8u) << name;
    EXPECT_LE(std::abs(p.volume() - 1), 1e-12) << name;
  }
  const cf::Solid ico = cf::icosahedron(1.0);
  const ConvexPolyhedron reference = build(ico.planes, "icosahedron");
  std::vector<Plane> planes = ico.planes;
  const Vec3 v = reference.vertices()[3];
  planes.push_back({v.normalized(), v.norm()});
  const ConvexPolyhedron p = build(planes, "icosahedron+vertex plane");
  EXPECT_EQ(p.faces().size(), 20u);
  EXPECT_EQ(p.vertices().size(), 12u);
  EXPECT_LE(std::abs(p.volume() / ico.volume - 1), 1e-12);
}

// ---------------------------------------------------------------------------------- sets that are no body
TEST(DegenerateInputs, EmptySetThrowsNamedError) {
  std::vector<Plane> contradiction = cubePlanes();
  contradiction.push_back({-Vec3::UnitZ(), -1.0});  // z >= 1 against z <= ½
  expectNamedError(contradiction, "contradicting-grain-7");
  std::vector<Plane> flat = cubePlanes();
  flat.push_back({-Vec3::UnitZ(), -0.5});  // z >= ½ and z <= ½: zero thickness, zero volume
  expectNamedError(flat, "flat-grain");
  expectNamedError(std::vector<Plane>{{Vec3::UnitX(), -1},
                                      {-Vec3::UnitX(), -1},
                                      {Vec3::UnitY(), 1},
                                      {-Vec3::UnitY(), 1},
                                      {Vec3::UnitZ(), 1},
                                      {-Vec3::UnitZ(), 1}},
                   "inside-out-box");
}

TEST(DegenerateInputs, UnboundedSetThrowsNamedError) {
  expectNamedError(std::vector<Plane>{{Vec3::UnitZ(), 1.0}}, "half-space");
  expectNamedError(std::vector<Plane>{{Vec3::UnitZ(), 1.0}, {-Vec3::UnitZ(), 1.0}}, "slab");
  expectNamedError(
      std::vector<Plane>{{Vec3::UnitX(), 1}, {-Vec3::UnitX(), 1}, {Vec3::UnitY(), 1}, {-Vec3::UnitY(), 1}},
      "square-prism");
  // an open pyramid z >= |x|, z >= |y| cut by x <= 0.3: five planes, still unbounded along +z
  const double s = std::sqrt(0.5);
  expectNamedError(
      std::vector<Plane>{
          {{s, 0, -s}, 0}, {{-s, 0, -s}, 0}, {{0, s, -s}, 0}, {{0, -s, -s}, 0}, {Vec3::UnitX(), 0.3}},
      "open-pyramid");
  // three tetrahedron normals and a copy of one of them: four planes bounding a cone
  std::vector<Plane> cone = cf::tetrahedron(1.0).planes;
  cone[3] = cone[0];
  cone[3].offset *= 2;
  expectNamedError(cone, "tetra-cone");
}

TEST(DegenerateInputs, FewerThanFourPlanesThrowNamedError) {
  const std::vector<Plane> tetra = cf::tetrahedron(1.0).planes;
  for (std::size_t n = 0; n < 4; ++n)
    expectNamedError(std::span<const Plane>(tetra.data(), n), "only-" + std::to_string(n) + "-planes");
  std::vector<Vec3> vectors;
  for (const Plane& p : tetra) vectors.push_back(p.offset * p.normal);
  try {
    ConvexPolyhedron::fromPlaneVectors(std::span<const Vec3>(vectors.data(), 3), "three-vectors");
    ADD_FAILURE() << "built a body from three plane vectors";
  } catch (const g::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("three-vectors"), std::string::npos) << e.what();
  }
}

// Non-finite input is rejected by name (documented); a zero normal either is rejected by name or, with a
// non-negative offset (0 <= d: every point), ignored — then the body is the cube (V = 1 within 1e-12); with a
// negative offset the set is empty and must be rejected. A zero plane vector is rejected (documented).
TEST(DegenerateInputs, NonFiniteOrZeroNormalsAreRejectedByName) {
  const std::pair<std::string, Plane> bad[] = {{"nan-normal", {{kNaN, 0, 1}, 1}},
                                               {"inf-normal", {{kInf, 0, 0}, 1}},
                                               {"nan-offset", {Vec3::UnitX(), kNaN}},
                                               {"inf-offset", {Vec3::UnitX(), kInf}},
                                               {"minus-inf-offset", {Vec3::UnitX(), -kInf}}};
  for (const auto& [name, plane] : bad) {
    std::vector<Plane> planes = cubePlanes();
    planes.insert(planes.begin() + 2, plane);
    expectNamedError(planes, name);
  }
  std::vector<Plane> zero = cubePlanes();
  zero.push_back({Vec3::Zero(), 1.0});
  expectValidOrNamedError(zero, "zero-normal", 1.0, 1e-12);
  std::vector<Plane> zeroEmpty = cubePlanes();
  zeroEmpty.push_back({Vec3::Zero(), -1.0});
  expectNamedError(zeroEmpty, "zero-normal-negative-offset");

  for (const auto& [name, vector] : {std::pair<std::string, Vec3>{"zero-vector", Vec3::Zero()},
                                     {"nan-vector", Vec3(kNaN, 1, 0)},
                                     {"inf-vector", Vec3(0, kInf, 0)}}) {
    std::vector<Vec3> vectors;
    for (const Plane& p : cubePlanes()) vectors.push_back(p.offset * p.normal);
    vectors.push_back(vector);
    try {
      ConvexPolyhedron::fromPlaneVectors(vectors, name);
      ADD_FAILURE() << name << " accepted";
    } catch (const g::GeometryError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

// ------------------------------------------------------------------------ the low-level constructor
/// The unit cube as vertices and CCW face loops (written out here).
std::pair<std::vector<Vec3>, std::vector<g::Face>> handCube() {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
  const std::pair<Vec3, std::vector<int>> spec[] = {{{-1, 0, 0}, {0, 4, 6, 2}}, {{1, 0, 0}, {1, 3, 7, 5}},
                                                    {{0, -1, 0}, {0, 1, 5, 4}}, {{0, 1, 0}, {2, 6, 7, 3}},
                                                    {{0, 0, -1}, {0, 2, 3, 1}}, {{0, 0, 1}, {4, 5, 7, 6}}};
  std::vector<g::Face> faces;
  for (const auto& [n, loop] : spec) faces.push_back(g::Face{Plane{n, 0.5}, loop, 0, -1});
  return {v, faces};
}

// Consistent data (a closed, counter-clockwise surface) builds the cube (V = 1 exactly up to rounding,
// 1e-14); an open surface (a face missing), one face turned clockwise, or every face clockwise (negative
// volume) is rejected with GeometryError naming the shape.
TEST(DegenerateInputs, LowLevelConstructorChecksClosureAndOrientation) {
  {
    auto [v, f] = handCube();
    const ConvexPolyhedron cube(v, f, "hand-cube");
    expectFiniteValidBody(cube);
    EXPECT_LE(std::abs(cube.volume() - 1.0), 1e-14);
    EXPECT_EQ(cube.edges().size(), 12u);
  }
  auto expectRejected = [](std::vector<Vec3> v, std::vector<g::Face> f, const std::string& name) {
    try {
      const ConvexPolyhedron p(std::move(v), std::move(f), name);
      ADD_FAILURE() << name << " accepted with volume " << p.volume();
    } catch (const g::GeometryError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  {
    auto [v, f] = handCube();
    f.pop_back();
    expectRejected(v, f, "open-cube");
  }
  {
    auto [v, f] = handCube();
    std::reverse(f[2].loop.begin(), f[2].loop.end());
    expectRejected(v, f, "one-face-clockwise");
  }
  {
    auto [v, f] = handCube();
    for (g::Face& face : f) std::reverse(face.loop.begin(), face.loop.end());
    expectRejected(v, f, "inside-out-cube");
  }
}

// ------------------------------------------------------------------------------------- touching contacts
/// No overlap: the flag is false, every number is zero (overlap.hpp: "touching ... gives the empty result"),
/// in both argument orders, and intersection() has nothing.
void expectNoOverlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const std::string& what) {
  SCOPED_TRACE(what);
  for (const g::OverlapResult& r : {g::overlap(a, b), g::overlap(b, a)}) {
    EXPECT_FALSE(r.overlapping);
    EXPECT_EQ(r.volume, 0.0);
    EXPECT_EQ(r.depth, 0.0);
    EXPECT_EQ(r.normal, Vec3::Zero());
    EXPECT_TRUE(finite(r.centroid));
  }
  EXPECT_FALSE(g::intersection(a, b).has_value());
}

g::Pose at(const Vec3& position, const g::Quat& q = g::Quat::Identity()) {
  g::Pose p;
  p.position = position;
  p.orientation = q;
  return p;
}

// Unit cubes touching face to face (B at x = 1), edge to face (B turned 45° about z, its edge on A's face
// x = ½; and turned further by 45° about x, the edge tilted in that face), edge to edge (that tilted edge
// moved to cross A's edge x = y = ½) and vertex to face (B turned so that its corner (−½,−½,−½) points along
// −x, onto A's face). B pushed 1e-6 into A instead (a 0.6 cube through A's +x face only) is a genuine
// contact: Vo = 1e-6·0.36, n_f = +x, d = 1e-6 (1e-8 relative: rounding ~1e-16 on a 1e-6 thickness), so the
// transition from touching to overlapping is continuous.
TEST(DegenerateInputs, TouchingCubesDoNotOverlap) {
  const ConvexPolyhedron A = g::shapes::cube(1.0);
  const ConvexPolyhedron cube = g::shapes::cube(1.0);
  const g::Quat edgeFirst(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitZ()));
  const g::Quat cornerFirst = g::Quat::FromTwoVectors(Vec3(-1, -1, -1).normalized(), -Vec3::UnitX());
  const g::Quat crossedEdge = g::Quat(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX())) *
                              g::Quat(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitZ()));
  expectNoOverlap(A, cube.transformed(at({1.0, 0.2, -0.3})), "face to face");
  expectNoOverlap(A, cube.transformed(at({0.5 + std::sqrt(0.5), 0.1, 0.0}, edgeFirst)), "edge to face");
  expectNoOverlap(A, cube.transformed(at({0.5 + std::sqrt(3.0) / 2, 0.1, -0.2}, cornerFirst)),
                  "vertex to face");
  {
    const ConvexPolyhedron B0 = cube.transformed(at(Vec3::Zero(), crossedEdge));
    double xmin = 1e300;  // B0's lowest-x feature is an edge along (0, −1, 1)/√2 through x = xmin, y = z = 0
    for (const Vec3& v : B0.vertices()) xmin = std::min(xmin, v.x());
    expectNoOverlap(A, cube.transformed(at({0.5 - xmin, 0.0, 0.0}, crossedEdge)), "tilted edge to face");
    expectNoOverlap(A, cube.transformed(at({0.5 - xmin, 0.5, 0.0}, crossedEdge)), "edge to edge");
  }
  const g::OverlapResult r = g::overlap(A, g::shapes::cube(0.6).transformed(at({0.8 - 1e-6, 0.1, -0.05})));
  ASSERT_TRUE(r.overlapping);
  EXPECT_LE(std::abs(r.volume / (1e-6 * 0.36) - 1), 1e-8);
  EXPECT_LE((r.normal - Vec3::UnitX()).norm(), 1e-8);
  EXPECT_LE(std::abs(r.depth / 1e-6 - 1), 1e-8);
  // and bodies far apart are not overlapping either
  expectNoOverlap(A, cube.transformed(at({3.0, 0, 0})), "apart");
}

// Identical bodies (every face coplanar with one of the other's): the overlap is the body itself, V and C
// within 1e-12 (relative, of L), all numbers finite and the normal either unit or, by the documented fallback
// (coinciding centroids), zero.
TEST(DegenerateInputs, IdenticalBodiesOverlapCompletely) {
  for (const ConvexPolyhedron& body :
       {g::shapes::cube(1.0),
        g::shapes::randomGrain({.planes = 20, .seed = 3}).transformed(at({0.3, -2, 1}))}) {
    const g::OverlapResult r = g::overlap(body, body);
    ASSERT_TRUE(r.overlapping);
    EXPECT_LE(std::abs(r.volume / body.volume() - 1), 1e-12);
    EXPECT_LE((r.centroid - body.centroid()).norm(), 1e-12 * body.lengthScale());
    EXPECT_TRUE(finite(r.normal) && std::isfinite(r.depth));
    const double n = r.normal.norm();
    EXPECT_TRUE(n == 0.0 || std::abs(n - 1.0) <= 1e-12) << "|n_f| = " << n;
  }
}

}  // namespace
}  // namespace demsph::verification
