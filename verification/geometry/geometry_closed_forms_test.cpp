// Closed forms of the library's shapes: box, cube and the five regular solids by circumradius, against the
// textbook values collected (with their sources) in geometry_oracles.hpp, closed_form::. Volume, surface
// area, inertia tensor about the centroid for a density ρ, vertex / edge / face counts, edge length,
// circumradius = bounding radius (the paper's spherical dummy, Nassauer, Liedke & Kuna 2016, §2), inradius.
//
// Tolerance: 1e-12 relative throughout. The vertices come out of O(10) clipping steps, each a rounded linear
// interpolation (relative error ~1e-16), and volume, area and inertia sum O(100) rounded products, so the
// expected error is ~1e-14; 1e-12 leaves a factor 100 and still catches any formula or topology slip (which
// would show up at the percent level).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "geometry/convex_polyhedron.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace cf = closed_form;
using g::ConvexPolyhedron;
using g::MassProperties;

constexpr double kRel = 1e-12;       // see the header comment
constexpr double kDensity = 2650.0;  // [kg/m³], quartz: any positive value, chosen so that ρ ≠ 1 is exercised

double relErr(double value, double reference) {
  return std::abs(value / reference - 1.0);
}

/// Every scalar property of a regular solid with the closed form `s`.
void expectRegularSolid(const ConvexPolyhedron& poly, const cf::Solid& s) {
  const double R = s.circumradius;
  ASSERT_EQ(static_cast<int>(poly.vertices().size()), s.vertices);
  ASSERT_EQ(static_cast<int>(poly.edges().size()), s.edges);
  ASSERT_EQ(static_cast<int>(poly.faces().size()), s.faces);

  const MassProperties mp = g::massProperties(poly, kDensity);
  EXPECT_LE(relErr(mp.volume, s.volume), kRel);
  EXPECT_LE(relErr(poly.volume(), s.volume), kRel);
  EXPECT_LE(relErr(mp.area, s.area), kRel);
  EXPECT_LE(relErr(g::surfaceArea(poly), s.area), kRel);
  EXPECT_LE(relErr(mp.mass, kDensity * s.volume), kRel);
  EXPECT_LE(mp.centroid.norm(), kRel * R);
  EXPECT_LE(poly.centroid().norm(), kRel * R);
  // Platonic solids have an isotropic inertia tensor, I = I0·1 in any orientation.
  const double I0 = s.inertia(kDensity);
  EXPECT_LE((mp.inertia - I0 * g::Mat3::Identity()).norm(), kRel * I0);
  for (int i = 0; i < 3; ++i) EXPECT_LE(relErr(mp.principalMoments[i], I0), kRel);
  EXPECT_LE(relErr(mp.boundingRadius, R), kRel);
  EXPECT_LE(relErr(poly.boundingRadius(), R), kRel);
  // L = 2 × the largest vertex distance from the vertex mean (convex_polyhedron.hpp) = 2R for these solids
  EXPECT_LE(relErr(poly.lengthScale(), 2 * R), kRel);

  for (const g::Vec3& v : poly.vertices()) EXPECT_LE(relErr((v - mp.centroid).norm(), R), kRel);
  std::map<int, int> degree;
  for (const g::Edge& e : poly.edges()) {
    EXPECT_LE(relErr((poly.vertices()[e.vertices[0]] - poly.vertices()[e.vertices[1]]).norm(), s.edge), kRel);
    ++degree[e.vertices[0]];
    ++degree[e.vertices[1]];
  }
  for (const auto& [vertex, d] : degree) EXPECT_EQ(d, s.vertexDegree) << "vertex " << vertex;
  for (const g::Face& f : poly.faces()) {
    EXPECT_EQ(static_cast<int>(f.loop.size()), s.faceSides);
    EXPECT_LE(relErr(f.plane.offset, s.inradius), kRel);  // every face plane at the inradius from the centre
    EXPECT_LE(relErr(g::faceVectorArea(poly, f).norm(), s.area / s.faces), kRel);
  }
}

TEST(ClosedForms, TetrahedronVolumeAreaInertia) {
  expectRegularSolid(g::shapes::tetrahedron(1.7), cf::tetrahedron(1.7));
}

TEST(ClosedForms, CubeVolumeAreaInertia) {
  expectRegularSolid(g::shapes::cube(0.3), cf::cube(0.3));
}

TEST(ClosedForms, OctahedronVolumeAreaInertia) {
  expectRegularSolid(g::shapes::octahedron(2.5), cf::octahedron(2.5));
}

TEST(ClosedForms, IcosahedronVolumeAreaInertia) {
  expectRegularSolid(g::shapes::icosahedron(1.0), cf::icosahedron(1.0));
}

TEST(ClosedForms, DodecahedronVolumeAreaInertia) {
  expectRegularSolid(g::shapes::dodecahedron(0.8), cf::dodecahedron(0.8));
}

// Scale-freedom at the paper's scale: the solids at micrometre size (SI units, R = 2e-6 m) obey the same
// relative tolerances (a unit-dependent absolute tolerance somewhere would break this).
TEST(ClosedForms, RegularSolidsAtMicrometreScale) {
  expectRegularSolid(g::shapes::icosahedron(2e-6), cf::icosahedron(2e-6));
  expectRegularSolid(g::shapes::dodecahedron(3e-6), cf::dodecahedron(3e-6));
  expectRegularSolid(g::shapes::tetrahedron(1e-6), cf::tetrahedron(1e-6));
}

// Rectangular box a × b × c: V = abc, A = 2(ab+bc+ca), I = m/12·diag(b²+c², c²+a², a²+b²) (full tensor: the
// off-diagonal terms must vanish to 1e-12 of the trace), principal moments ascending, circumradius
// ½|(a,b,c)|.
TEST(ClosedForms, BoxVolumeAreaInertia) {
  const cf::Box box{g::Vec3(2.0, 0.5, 1.2)};
  const ConvexPolyhedron poly = g::shapes::box(box.size);
  ASSERT_EQ(poly.vertices().size(), 8u);
  ASSERT_EQ(poly.edges().size(), 12u);
  ASSERT_EQ(poly.faces().size(), 6u);
  const MassProperties mp = g::massProperties(poly, kDensity);
  EXPECT_LE(relErr(mp.volume, box.volume()), kRel);
  EXPECT_LE(relErr(mp.area, box.area()), kRel);
  EXPECT_LE(relErr(mp.mass, kDensity * box.volume()), kRel);
  EXPECT_LE(mp.centroid.norm(), kRel * box.circumradius());
  const g::Mat3 I = box.inertia(kDensity);
  EXPECT_LE((mp.inertia - I).norm(), kRel * I.trace());
  // ascending: I_xx ∝ b²+c² = 1.69 < I_zz ∝ a²+b² = 4.25 < I_yy ∝ c²+a² = 5.44
  const g::Vec3 expected(I(0, 0), I(2, 2), I(1, 1));
  for (int i = 0; i < 3; ++i) EXPECT_LE(relErr(mp.principalMoments[i], expected[i]), kRel);
  // the principal axes belong to the moments: I·e_k = λ_k e_k, and they are orthonormal
  for (int k = 0; k < 3; ++k) {
    const g::Vec3 e = mp.principalAxes.col(k);
    EXPECT_LE((mp.inertia * e - mp.principalMoments[k] * e).norm(), kRel * I.trace());
  }
  EXPECT_LE((mp.principalAxes.transpose() * mp.principalAxes - g::Mat3::Identity()).norm(), kRel);
  EXPECT_LE(relErr(mp.boundingRadius, box.circumradius()), kRel);
  EXPECT_LE(relErr(poly.boundingRadius(), box.circumradius()), kRel);
  for (const g::Vec3& v : poly.vertices())
    EXPECT_LE((v.cwiseAbs() - 0.5 * box.size).norm(), kRel * box.circumradius());  // corners at ±size/2
}

// The corner tetrahedron x, y, z >= 0, x + y + z <= 1: an asymmetric body off the origin with a full inertia
// tensor. V = 1/6, centroid (¼, ¼, ¼), A = 3/2 + √3/2; about the origin ∫x² dV = 1/60 and ∫xy dV = 1/120, so
// about the centroid C_xx = 1/60 − V/16 = 1/160 and C_xy = 1/120 − V/16 = −1/480, hence I_xx = C_yy + C_zz
// = 1/80 and I_xy = −C_xy = 1/480 (× ρ); principal moments 1/80 − 1/480 (twice) and 1/80 + 2/480. The
// vertex mean is the centroid; the farthest vertices are (1,0,0) etc. at √11/4: bounding radius √11/4,
// L = √11/2.
TEST(ClosedForms, CornerTetrahedronFullInertiaTensor) {
  const std::vector<g::Plane> planes = {
      {-g::Vec3::UnitX(), 0}, {-g::Vec3::UnitY(), 0}, {-g::Vec3::UnitZ(), 0}, {g::Vec3(1, 1, 1), 1}};
  const ConvexPolyhedron t = ConvexPolyhedron::fromPlanes(planes, "corner tetrahedron");
  ASSERT_EQ(t.vertices().size(), 4u);
  const MassProperties mp = g::massProperties(t, kDensity);
  EXPECT_LE(relErr(mp.volume, 1.0 / 6.0), kRel);
  EXPECT_LE(relErr(mp.area, 1.5 + std::sqrt(3.0) / 2), kRel);
  EXPECT_LE((mp.centroid - g::Vec3::Constant(0.25)).norm(), kRel);
  g::Mat3 I = g::Mat3::Constant(1.0 / 480);
  I.diagonal().setConstant(1.0 / 80);
  I *= kDensity;
  EXPECT_LE((mp.inertia - I).norm(), kRel * I.trace());
  const g::Vec3 moments =
      kDensity * g::Vec3(1.0 / 80 - 1.0 / 480, 1.0 / 80 - 1.0 / 480, 1.0 / 80 + 2.0 / 480);
  EXPECT_LE((mp.principalMoments - moments).norm(), kRel * I.trace());
  // the non-degenerate axis is (1,1,1)/√3 (eigenvector error ~ rounding × trace/gap = 6 × 1e-16)
  EXPECT_LE(std::abs(std::abs(mp.principalAxes.col(2).dot(g::Vec3(1, 1, 1).normalized())) - 1), kRel);
  EXPECT_LE(relErr(t.boundingRadius(), std::sqrt(11.0) / 4), kRel);
  EXPECT_LE(relErr(t.lengthScale(), std::sqrt(11.0) / 2), kRel);
}

// The cube generator is the box with three equal edges (and not, e.g., a box of half-size `edge`).
TEST(ClosedForms, CubeIsBoxWithEqualEdges) {
  const ConvexPolyhedron cube = g::shapes::cube(0.9);
  const cf::Box box{g::Vec3::Constant(0.9)};
  const MassProperties mp = g::massProperties(cube, 1.0);
  EXPECT_LE(relErr(mp.volume, box.volume()), kRel);
  EXPECT_LE((mp.inertia - box.inertia(1.0)).norm(), kRel * box.inertia(1.0).trace());
}

// Mass and inertia are linear in the density; density 1 gives the geometric moments.
TEST(ClosedForms, MassAndInertiaScaleWithDensity) {
  const ConvexPolyhedron poly = g::shapes::dodecahedron(1.0);
  const MassProperties one = g::massProperties(poly, 1.0);
  const MassProperties rho = g::massProperties(poly, kDensity);
  EXPECT_LE(relErr(one.mass, one.volume), kRel);
  EXPECT_LE(relErr(rho.mass, kDensity * one.volume), kRel);
  EXPECT_LE((rho.inertia - kDensity * one.inertia).norm(), kRel * rho.inertia.norm());
  EXPECT_LE(relErr(one.inertia.trace() / 3.0, cf::dodecahedron(1.0).inertia(1.0)), kRel);
}

// The icosahedron reference numbers quoted in the project's method page (docs/method.md §5; R = 2 µm:
// edge 2.10292 µm, inradius 1.58931 µm, V = 20.2892 µm³, volume-equivalent radius 1.69197 µm,
// A = 38.2982 µm², I = 0.261803 m a²) are reproduced to half a unit of their last printed digit.
TEST(ClosedForms, IcosahedronMatchesMethodPageNumbers) {
  const double um = 1e-6;
  const ConvexPolyhedron ico = g::shapes::icosahedron(2 * um);
  const MassProperties mp = g::massProperties(ico, 1.0);
  double edge = 0;
  for (const g::Edge& e : ico.edges())
    edge += (ico.vertices()[e.vertices[0]] - ico.vertices()[e.vertices[1]]).norm();
  edge /= static_cast<double>(ico.edges().size());
  EXPECT_LE(std::abs(edge / um - 2.10292), 0.5e-5);
  EXPECT_LE(std::abs(ico.faces()[0].plane.offset / um - 1.58931), 0.5e-5);
  EXPECT_LE(std::abs(mp.volume / (um * um * um) - 20.2892), 0.5e-4);
  EXPECT_LE(std::abs(std::cbrt(3 * mp.volume / (4 * std::numbers::pi)) / um - 1.69197), 0.5e-5);
  EXPECT_LE(std::abs(mp.area / (um * um) - 38.2982), 0.5e-4);
  EXPECT_LE(std::abs(mp.principalMoments[0] / (mp.mass * edge * edge) - 0.261803), 0.5e-6);
}

// A geodesic sphere of level 0 is the icosahedron circumscribing the sphere of radius r: its 20 planes are
// tangent at the icosahedron's face centres, so edge a = 2√3 r/φ², circumradius a·sin(2π/5).
TEST(ClosedForms, GeodesicSphereLevelZeroIsIcosahedronOfInradius) {
  const double r = 1.5;
  const double a = 2.0 * std::sqrt(3.0) * r / (cf::kPhi * cf::kPhi);
  const cf::Solid s = cf::icosahedron(a * std::sin(2.0 * std::numbers::pi / 5.0));
  ASSERT_LE(relErr(s.inradius, r), 1e-15);  // the two closed forms agree with each other
  expectRegularSolid(g::shapes::geodesicSphere(r, 0), s);
}

// fromPlaneVectors (the paper's Eq. 1, (x − a)·a <= 0) and fromPlanes (n·x <= d with non-unit n, which the
// library normalises) build the same body as fromPlanes with unit normals, and that body has the closed-form
// volume; the planes here are written by hand from the dual solids' vertices, not taken from shapes::.
TEST(ClosedForms, PlaneVectorsAndScaledPlanesGiveTheSameBody) {
  for (const cf::Solid& s : {cf::tetrahedron(1.0), cf::cube(1.0), cf::octahedron(1.0), cf::icosahedron(1.0),
                             cf::dodecahedron(1.0)}) {
    std::vector<g::Vec3> vectors;
    std::vector<g::Plane> scaled;
    for (const g::Plane& p : s.planes) {
      vectors.push_back(p.offset * p.normal);
      scaled.push_back(g::Plane{3.7 * p.normal, 3.7 * p.offset});
    }
    const ConvexPolyhedron fromUnit = ConvexPolyhedron::fromPlanes(s.planes, "unit");
    const ConvexPolyhedron fromVectors = ConvexPolyhedron::fromPlaneVectors(vectors, "vectors");
    const ConvexPolyhedron fromScaled = ConvexPolyhedron::fromPlanes(scaled, "scaled");
    for (const ConvexPolyhedron* p : {&fromUnit, &fromVectors, &fromScaled}) {
      EXPECT_EQ(static_cast<int>(p->faces().size()), s.faces);
      EXPECT_EQ(static_cast<int>(p->vertices().size()), s.vertices);
      EXPECT_LE(relErr(p->volume(), s.volume), kRel);
      // same vertex set: each vertex within 1e-12 R of a vertex of the unit-normal body, and vice versa
      for (const g::Vec3& v : p->vertices()) EXPECT_LE(nearestDistance(fromUnit.vertices(), v), kRel);
      for (const g::Vec3& v : fromUnit.vertices()) EXPECT_LE(nearestDistance(p->vertices(), v), kRel);
    }
    expectRegularSolid(fromVectors, s);
  }
}

}  // namespace
}  // namespace demsph::verification
