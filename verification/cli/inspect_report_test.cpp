// The inspect report against independent values: closed forms of the regular solids and the box, inertia
// rotated by hand (I_world = R I_body Rᵀ), the overlap of two boxes worked out by hand, and the normal force
// of the model's law on that overlap (Fn = E* k sqrt(Vo d)(1 + c ḋ) for the generalised Hertz law, Eqs. 2–3).
#include "cases/inspect_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "cases/case_reader.hpp"

namespace demsph::cases {
namespace {

using Json = nlohmann::ordered_json;
using geometry::Mat3;

std::string dataPath(const std::string& relative) {
  return std::string(DEMSPH_SOURCE_DIR) + "/data/" + relative;
}

Json reportOf(const std::string& caseFile) {
  return inspectReport(readCase(dataPath("cases/" + caseFile)));
}

const Json& bodyNamed(const Json& report, const std::string& name) {
  for (const Json& b : report["bodies"]) {
    if (b["name"] == name) return b;
  }
  throw std::runtime_error("no body " + name + " in the report");
}

Vec3 vec3(const Json& j) {
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

Mat3 mat3(const Json& j) {
  Mat3 m;
  for (int r = 0; r < 3; ++r) m.row(r) = vec3(j[r]).transpose();
  return m;
}

// ---- the paper's icosahedron (R = 2 µm, SiC 3210 kg/m³) ---------------------------------------------------

constexpr double kR = 2e-6;                                        // circumradius [m]
constexpr double kSiC = 3210.0;                                    // density [kg/m³]
const double kEdge = kR / std::sin(2.0 * std::numbers::pi / 5.0);  // a = R / sin(2π/5)
const double kIcoVolume = 5.0 / 12.0 * (3.0 + std::sqrt(5.0)) * kEdge * kEdge * kEdge;
const double kIcoArea = 5.0 * std::sqrt(3.0) * kEdge * kEdge;
// Solid regular icosahedron: isotropic, I = (φ²/10) m a² = 0.261803 m a².
const double kIcoInertia = std::numbers::phi * std::numbers::phi / 10.0 * kSiC * kIcoVolume * kEdge * kEdge;

// The vertices come from intersecting planes in double precision: every quantity is exact to ~1e-15
// relative (a few ulp per operation over the 20 faces). 1e-9 relative is far above that round-off and far
// below any error of substance (a wrong coefficient or a missed face is off by more than 1e-3).
constexpr double kIcoRelTol = 1e-9;

TEST(InspectIcosahedron, VolumeAreaAndInertiaMatchClosedForms) {
  const Json report = reportOf("icosahedra.json");
  const Json& b = bodyNamed(report, "upright");
  EXPECT_NEAR(b["volume"].get<double>(), kIcoVolume, kIcoRelTol * kIcoVolume);
  EXPECT_NEAR(b["area"].get<double>(), kIcoArea, kIcoRelTol * kIcoArea);
  EXPECT_NEAR(b["mass"].get<double>(), kSiC * kIcoVolume, kIcoRelTol * kSiC * kIcoVolume);
  EXPECT_NEAR(b["bounding_radius"].get<double>(), kR, kIcoRelTol * kR);
  const Mat3 inertia = mat3(b["inertia"]);
  const Mat3 expected = kIcoInertia * Mat3::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(inertia(r, c), expected(r, c), kIcoRelTol * kIcoInertia) << r << c;
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b["principal_moments"][i].get<double>(), kIcoInertia, kIcoRelTol * kIcoInertia);
  }
  EXPECT_EQ(b["vertices"], 12);
  EXPECT_EQ(b["edges"], 30);
  EXPECT_EQ(b["faces"], 20);
}

TEST(InspectIcosahedron, RotatedPoseKeepsCentroidAtPositionAndInertiaIsotropic) {
  const Json report = reportOf("icosahedra.json");
  const Json& b = bodyNamed(report, "rotated");
  // The shape is centred on its frame origin, so its world centroid is the body position.
  const Vec3 position(3e-6, -4e-6, 3.5e-6);
  EXPECT_LE((vec3(b["centroid"]) - position).norm(), kIcoRelTol * kR);
  // Isotropic tensor: R (I·1) Rᵀ = I·1 for every rotation R.
  const Mat3 inertia = mat3(b["inertia"]);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(inertia(r, c), r == c ? kIcoInertia : 0.0, kIcoRelTol * kIcoInertia) << r << c;
    }
  }
  EXPECT_NEAR(b["volume"].get<double>(), kIcoVolume, kIcoRelTol * kIcoVolume);
  // Centres |(3, −4, 3.5)| µm = 6.1 µm apart, each of circumradius 2 µm: no contact.
  EXPECT_TRUE(report["contacts"].empty());
}

// ---- a rotated box ----------------------------------------------------------------------------------------

TEST(InspectRotatedBox, WorldInertiaIsRotatedDiagonalTensor) {
  const Json report = reportOf("rotated_box.json");
  const Json& b = bodyNamed(report, "box");
  const double a = 1e-3, bb = 2e-3, c = 3e-3, rho = 2500.0;  // as in rotated_box.json
  const double m = rho * a * bb * c;
  const Mat3 body = (m / 12.0 * Vec3(bb * bb + c * c, a * a + c * c, a * a + bb * bb)).asDiagonal();
  // The quaternion as written in the file, normalised here independently of the reader.
  const Mat3 rot = Quat(0.18257418583505536, 0.3651483716701107, 0.5477225575051661, 0.7302967433402214)
                       .normalized()
                       .toRotationMatrix();
  const Mat3 expected = rot * body * rot.transpose();
  const Mat3 inertia = mat3(b["inertia"]);
  // Box vertices are exact; rotation and tetrahedral sums add a few ulp each: 1e-12 of the largest
  // moment leaves three orders of magnitude above that round-off.
  const double tol = 1e-12 * body.maxCoeff();
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) EXPECT_NEAR(inertia(r, col), expected(r, col), tol) << r << col;
  }
  EXPECT_NEAR(b["mass"].get<double>(), m, 1e-12 * m);
  EXPECT_LE((vec3(b["centroid"]) - Vec3(1e-3, -2e-3, 5e-4)).norm(), 1e-12 * c);
  // Principal moments are the body-frame diagonal, ascending.
  const Vec3 principal = vec3(b["principal_moments"]);
  EXPECT_NEAR(principal[0], body(2, 2), tol);
  EXPECT_NEAR(principal[1], body(1, 1), tol);
  EXPECT_NEAR(principal[2], body(0, 0), tol);
}

// ---- two boxes at a known offset --------------------------------------------------------------------------

// Dyadic inputs (2, 1, 1.25, 0.25): the clipping and the tetrahedral sums are exact or within an ulp;
// 1e-14 relative allows a few roundings and no more.
constexpr double kExactTol = 1e-14;

TEST(InspectTwoBoxes, OverlapSlabMatchesHandComputation) {
  const Json report = reportOf("two_boxes.json");
  ASSERT_EQ(report["contacts"].size(), 1u);
  const Json& c = report["contacts"][0];
  EXPECT_EQ(c["bodies"], Json::array({"A", "B"}));
  // A = [-1, 1]³, B = [0.75, 1.75] × [-0.5, 0.5]²: overlap [0.75, 1] × [-0.5, 0.5]².
  EXPECT_NEAR(c["overlap_volume"].get<double>(), 0.25, kExactTol * 0.25);
  EXPECT_LE((vec3(c["overlap_centroid"]) - Vec3(0.875, 0.0, 0.0)).norm(), kExactTol);
  // The only overlap face on A's planes is A's +x face: the normal is +x, from A into B.
  EXPECT_LE((vec3(c["normal"]) - Vec3::UnitX()).norm(), kExactTol);
  EXPECT_NEAR(c["depth"].get<double>(), 0.25, kExactTol * 0.25);
  EXPECT_TRUE(c["normal_from_faces"].get<bool>());
}

TEST(InspectTwoBoxes, SwappingTheBodiesFlipsTheNormal) {
  CaseDef def = readCase(dataPath("cases/two_boxes.json"));
  std::swap(def.bodies[0], def.bodies[1]);
  const Json report = inspectReport(def);
  ASSERT_EQ(report["contacts"].size(), 1u);
  const Json& c = report["contacts"][0];
  EXPECT_EQ(c["bodies"], Json::array({"B", "A"}));  // A of the contact is the earlier body in the case
  EXPECT_LE((vec3(c["normal"]) + Vec3::UnitX()).norm(), kExactTol);
  EXPECT_NEAR(c["overlap_volume"].get<double>(), 0.25, kExactTol * 0.25);
}

/// two_boxes.json (A = [-1, 1]³, B = [0.75, 1.75] × [-0.5, 0.5]²: a slab of Vo = 0.25 m³, d = 0.25 m) with a
/// material on both bodies (and B's velocity, if given).
CaseDef twoBoxesWithMaterial(const kernels::Material& m, const Vec3& velocityB = Vec3::Zero()) {
  CaseDef def = readCase(dataPath("cases/two_boxes.json"));
  for (BodyDef& b : def.bodies) b.material = m;
  def.bodies[1].velocity = velocityB;
  return def;
}

TEST(InspectTwoBoxes, NormalForceIsTheGeneralisedHertzLawOfTheOverlap) {
  // E* = E / (2 (1 − ν²)) for two equal materials; k = 4 / (3 sqrt π); Vo = d = 0.25 exactly (dyadic), so the
  // only round-off is in E* k and the square root: a few ulp, 1e-14 relative.
  const kernels::Material m{1e9, 0.25, 0.0, 0.0};
  const double Estar = 1e9 / (2.0 * (1.0 - 0.25 * 0.25));
  const double k = 4.0 / (3.0 * std::sqrt(std::numbers::pi));
  const double expected = Estar * k * std::sqrt(0.25 * 0.25);
  const Json report = inspectReport(twoBoxesWithMaterial(m));
  ASSERT_EQ(report["contacts"].size(), 1u);
  const Json& c = report["contacts"][0];
  EXPECT_NEAR(c["normal_force"].get<double>(), expected, kExactTol * expected);
  EXPECT_EQ(c["approach_rate"].get<double>(), 0.0);  // both at rest
  EXPECT_FALSE(c.contains("normal_force_reason"));
}

TEST(InspectTwoBoxes, NormalForceIsDampedByTheApproachRateOfTheVelocities) {
  // B moves at −2 m/s along x, towards A: ḋ = (v_A − v_B)·n = 2 m/s with n = +x; c = 0.1 s/m on both (pair
  // mean 0.1): Fn = E* k sqrt(Vo d)(1 + 0.1 · 2). B spinning about x does not change ḋ (ω × r ⟂ n there).
  const kernels::Material m{1e9, 0.25, 0.1, 0.0};
  CaseDef def = twoBoxesWithMaterial(m, Vec3(-2.0, 0.0, 0.0));
  def.bodies[1].angularVelocity = Vec3(5.0, 0.0, 0.0);
  const double Estar = 1e9 / (2.0 * (1.0 - 0.25 * 0.25));
  const double k = 4.0 / (3.0 * std::sqrt(std::numbers::pi));
  const double expected = Estar * k * 0.25 * (1.0 + 0.1 * 2.0);
  const Json c = inspectReport(def)["contacts"][0];
  EXPECT_NEAR(c["approach_rate"].get<double>(), 2.0, kExactTol * 2.0);
  EXPECT_NEAR(c["normal_force"].get<double>(), expected, kExactTol * expected);
  // A fixed B does not move, whatever its velocity field would have been: ḋ = 0.
  def.bodies[1].velocity = Vec3::Zero();
  def.bodies[1].angularVelocity = Vec3::Zero();
  def.bodies[1].motion = FixedMotion{};
  EXPECT_EQ(inspectReport(def)["contacts"][0]["approach_rate"].get<double>(), 0.0);
}

TEST(InspectTwoBoxes, NormalForceFollowsTheModelsLaw) {
  // linear_volume: Fn = (E*/R*) Vo, R* = rA rB/(rA + rB) from the bounding radii sqrt(3) (the 2 m cube) and
  // sqrt(3)/2 (the 1 m cube): R* = 1/sqrt(3).
  CaseDef def = twoBoxesWithMaterial(kernels::Material{1e9, 0.25, 0.0, 0.0});
  def.model.normalLaw = kernels::byName<kernels::NormalLaws>("linear_volume");
  const double Estar = 1e9 / (2.0 * (1.0 - 0.25 * 0.25));
  const double expected = Estar * std::sqrt(3.0) * 0.25;
  const Json c = inspectReport(def)["contacts"][0];
  EXPECT_NEAR(c["normal_force"].get<double>(), expected,
              1e-12 * expected);  // bounding radii: ~1e-15 round-off
}

TEST(InspectSpheres, TwoSpheresReportTheirExactMassAndLensAndHertz) {
  // Equal spheres R = 1 m at D = 1.9 m: the lens π (4R + D)(2R − D)²/12 (the equal-sphere closed form), its
  // middle at x = D/2, depth 0.1 m; mass ρ 4/3 π R³; hertz_liggghts without damping is Hertz,
  // (4/3) E* sqrt(R* δ) δ with R* = R/2. Round-off only.
  const nlohmann::json doc =
      nlohmann::json::parse(R"({"name": "spheres", "model": {"normal_law": "hertz_liggghts"},
      "bodies": [
      {"name": "a", "shape": {"type": "sphere", "radius": 1}, "density": 2, "material": {"E": 1e9, "nu": 0.25}},
      {"name": "b", "shape": {"type": "sphere", "radius": 1}, "position": [1.9, 0, 0], "density": 2,
       "material": {"E": 1e9, "nu": 0.25}}]})");
  const Json report = inspectReport(parseCase(doc, "spheres.json", "."));
  const double pi = std::numbers::pi, D = 1.9, d = 0.1;
  EXPECT_NEAR(report["bodies"][0]["mass"].get<double>(), 2.0 * 4.0 / 3.0 * pi, 1e-14);
  EXPECT_NEAR(report["bodies"][0]["principal_moments"][2].get<double>(), 0.4 * 2.0 * 4.0 / 3.0 * pi, 1e-14);
  EXPECT_EQ(report["bodies"][1]["bounding_radius"].get<double>(), 1.0);
  ASSERT_EQ(report["contacts"].size(), 1u);
  const Json c = report["contacts"][0];
  const double lens = pi * (4.0 + D) * (2.0 - D) * (2.0 - D) / 12.0;
  EXPECT_NEAR(c["overlap_volume"].get<double>(), lens, 1e-13 * lens);
  EXPECT_NEAR(c["depth"].get<double>(), d, 1e-14);
  EXPECT_NEAR(c["overlap_centroid"][0].get<double>(), 0.5 * D, 1e-14);
  EXPECT_EQ(c["normal"], (nlohmann::json{1.0, 0.0, 0.0}));
  const double Estar = 1e9 / (2.0 * (1.0 - 0.25 * 0.25));
  const double hertz = 4.0 / 3.0 * Estar * std::sqrt(0.5 * d) * d;
  EXPECT_NEAR(c["normal_force"].get<double>(), hertz, 1e-12 * hertz);
}

TEST(InspectTwoBoxes, NormalForceIsNullWithAReasonWithoutAMaterial) {
  CaseDef def = twoBoxesWithMaterial(kernels::Material{1e9, 0.25, 0.0, 0.0});
  def.bodies[1].material.reset();
  const Json c = inspectReport(def)["contacts"][0];
  EXPECT_TRUE(c["normal_force"].is_null());
  EXPECT_EQ(c["normal_force_reason"], "body \"B\" has no \"material\"");
  EXPECT_FALSE(c.contains("approach_rate"));
  // two_boxes.json itself has no materials at all.
  EXPECT_TRUE(reportOf("two_boxes.json")["contacts"][0]["normal_force"].is_null());
}

TEST(InspectTwoBoxes, TouchingBodiesAreNotContacts) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"name": "touching", "bodies": [
      {"name": "a", "shape": {"type": "cube", "edge": 1}},
      {"name": "b", "shape": {"type": "cube", "edge": 1}, "position": [1, 0, 0]}]})");
  const Json report = inspectReport(parseCase(doc, "touching.json", "."));
  EXPECT_TRUE(report["contacts"].empty()) << report["contacts"].dump();
  EXPECT_EQ(report["bodies"].size(), 2u);
}

// ---- every shape type against its closed-form volume ------------------------------------------------------

// Bodies are placed up to 1.1e-4 m from the origin with sizes ~2e-6 m: the world-frame vertices carry a
// round-off of ~1e-16 × 1e-4 m, i.e. ~1e-14 relative to the body; 1e-10 relative is well above that.
constexpr double kShapeRelTol = 1e-10;

TEST(InspectAllShapes, EveryShapeTypeHasItsClosedFormVolume) {
  const Json report = reportOf("all_shapes.json");
  EXPECT_TRUE(report["contacts"].empty());
  auto volume = [&](const std::string& name) { return bodyNamed(report, name)["volume"].get<double>(); };
  const double r = 2e-6;
  const double box = 1e-6 * 2e-6 * 3e-6;
  EXPECT_NEAR(volume("planes"), box, kShapeRelTol * box);  // 2x <= 1 µm: the normal is normalised
  EXPECT_NEAR(volume("halfspaces"), box, kShapeRelTol * box);
  EXPECT_NEAR(volume("box"), box, kShapeRelTol * box);
  EXPECT_NEAR(volume("cube"), 8e-18, kShapeRelTol * 8e-18);
  const double tetra = 8.0 * std::sqrt(3.0) / 27.0 * r * r * r;  // a = R √(8/3), V = a³ / (6√2)
  EXPECT_NEAR(volume("tetrahedron"), tetra, kShapeRelTol * tetra);
  const double octa = 4.0 / 3.0 * r * r * r;
  EXPECT_NEAR(volume("octahedron"), octa, kShapeRelTol * octa);
  EXPECT_NEAR(volume("icosahedron"), kIcoVolume, kShapeRelTol * kIcoVolume);
  const double dodecaEdge = 4.0 * r / (std::sqrt(3.0) * (1.0 + std::sqrt(5.0)));
  const double dodeca = (15.0 + 7.0 * std::sqrt(5.0)) / 4.0 * std::pow(dodecaEdge, 3);
  EXPECT_NEAR(volume("dodecahedron"), dodeca, kShapeRelTol * dodeca);
  // Geodesic sphere: it contains its inscribed sphere and lies inside its bounding sphere.
  const Json& geo = bodyNamed(report, "geodesic_sphere");
  const double rb = geo["bounding_radius"].get<double>();
  EXPECT_GT(volume("geodesic_sphere"), 4.0 / 3.0 * std::numbers::pi * r * r * r);
  EXPECT_LT(volume("geodesic_sphere"), 4.0 / 3.0 * std::numbers::pi * rb * rb * rb);
  EXPECT_EQ(geo["faces"], 320);  // 20 · 4²
  // A true sphere: its own volume, not its picture's (the level-2 geodesic sphere above).
  EXPECT_NEAR(volume("sphere"), 4.0 / 3.0 * std::numbers::pi * r * r * r, kShapeRelTol * 3.4e-17);
  EXPECT_EQ(bodyNamed(report, "sphere")["bounding_radius"].get<double>(), r);
  EXPECT_EQ(bodyNamed(report, "sphere")["faces"], 320);
  // Random grain: every plane is at least min_ratio · radius = 0.7 µm from the centre.
  const Json& grain = bodyNamed(report, "random");
  const double gr = grain["bounding_radius"].get<double>();
  EXPECT_GT(volume("random"), 4.0 / 3.0 * std::numbers::pi * std::pow(0.7e-6, 3));
  EXPECT_LT(volume("random"), 4.0 / 3.0 * std::numbers::pi * gr * gr * gr);
  EXPECT_LE(grain["faces"].get<int>(), 18);
  // The committed tetrahedron: vertices (±1, ±1, ±1) µm of even parity, V = 8/3 µm³.
  EXPECT_NEAR(volume("tetrahedron_file"), 8.0 / 3.0 * 1e-18, kShapeRelTol * 8.0 / 3.0 * 1e-18);
  // The committed sliver: V = 7.1875e-12 m³ by hand (data/shapes/sliver.json).
  EXPECT_NEAR(volume("sliver_file"), 7.1875e-12, kShapeRelTol * 7.1875e-12);
}

TEST(InspectAllShapes, Grain18AssetIsTheSeededRandomGrain) {
  // grain18.json holds the planes of {"type": "random", "planes": 18, "seed": 2016, "radius": 1e-6} written
  // with round-trip precision: the two bodies are the same up to the placement round-off (kShapeRelTol).
  const Json report = reportOf("all_shapes.json");
  const Json& generated = bodyNamed(report, "random");
  const Json& asset = bodyNamed(report, "grain18_file");
  const double v = generated["volume"].get<double>();
  EXPECT_NEAR(asset["volume"].get<double>(), v, kShapeRelTol * v);
  EXPECT_EQ(asset["faces"], generated["faces"]);
  EXPECT_EQ(asset["vertices"], generated["vertices"]);
  const Vec3 offset(1e-4 - 9e-5, 0.0, 0.0);  // positions of the two bodies in all_shapes.json
  EXPECT_LE((vec3(asset["centroid"]) - vec3(generated["centroid"]) - offset).norm(), kShapeRelTol * 1e-6);
}

// ---- the headline case ------------------------------------------------------------------------------------

TEST(InspectGrains, IcosahedronTouchesCubeAndGrain) {
  const Json report = reportOf("inspect_grains.json");
  ASSERT_EQ(report["bodies"].size(), 3u);
  ASSERT_EQ(report["contacts"].size(), 2u);
  EXPECT_EQ(report["contacts"][0]["bodies"], Json::array({"icosahedron", "cube"}));
  EXPECT_EQ(report["contacts"][1]["bodies"], Json::array({"icosahedron", "grain18"}));
  // The cube sits on +x of the icosahedron and the grain on −x: each normal points from A into B.
  EXPECT_GT(report["contacts"][0]["normal"][0].get<double>(), 0.9);
  EXPECT_LT(report["contacts"][1]["normal"][0].get<double>(), -0.9);
  for (const Json& c : report["contacts"]) {
    EXPECT_GT(c["overlap_volume"].get<double>(), 0.0);
    EXPECT_NEAR(vec3(c["normal"]).norm(), 1.0, 1e-12);  // unit normal, to round-off
  }
}

}  // namespace
}  // namespace demsph::cases
