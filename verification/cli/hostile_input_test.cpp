// Hostile input to the JSON reader (issue 16): every file that is not a sane JSON document of a sane size is
// refused before it is parsed or recursed into, with the file and the place in it (a line and column, or a
// JSON path), and a message of bounded length. The expected places are counted independently in the text the
// test writes (the byte of the 65th bracket, the byte after the document).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "cases/case_reader.hpp"
#include "cases/inspect_report.hpp"
#include "cases/json_reader.hpp"
#include "cases/liggghts_export.hpp"
#include "geometry/overlap.hpp"

namespace demsph::cases {
namespace {

namespace fs = std::filesystem;

/// A fresh folder for this test's files.
fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() / ("demsph_hostile_" + std::to_string(getpid())) / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path writeText(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

/// The CaseError message of reading the case `file` ("" and a failure if there is none).
std::string errorOf(const fs::path& file) {
  try {
    readCase(file);
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << ": expected a CaseError";
  return {};
}

::testing::AssertionResult contains(const std::string& message, const std::string& fragment) {
  if (message.find(fragment) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "message\n  " << message.substr(0, 2000) << "\ndoes not contain\n  " << fragment;
}

const std::string kCube =
    R"({"name": "t", "bodies": [{"name": "a", "shape": {"type": "cube", "edge": 1e-6}}]})";

TEST(HostileJson, NestingDeeperThanTheLimitIsRefusedAtItsBracketBeforeParsing) {
  // 100 000 levels overflowed the stack of the recursive walks (exit 139); the reader now stops at the
  // bracket that opens level kMaxJsonDepth + 1 and names its column.
  const std::string prefix = R"({"name": "t", "x": )";
  const std::string text = prefix + std::string(100000, '[') + std::string(100000, ']') + "}";
  // Level 1 is the root object; the bracket of level 65 is the 64th '[' (1-based byte prefix + 64).
  const std::size_t column = prefix.size() + kMaxJsonDepth;
  const std::string message = errorOf(writeText(scratch() / "deep.json", text));
  EXPECT_TRUE(contains(message, "deep.json: line 1, column " + std::to_string(column) +
                                    ": invalid JSON: nested deeper than 64 levels"));
}

TEST(HostileJson, NestingUpToTheLimitAndBracketsInStringsAreRead) {
  // 64 levels parse (the error is then the case's: an unknown key at its path); brackets inside a string do
  // not count.
  const std::string text = R"({"name": "t", "description": ")" + std::string(1000, '[') + R"(", "x": )" +
                           std::string(kMaxJsonDepth - 1, '[') + std::string(kMaxJsonDepth - 1, ']') + "}";
  EXPECT_TRUE(contains(errorOf(writeText(scratch() / "deep.json", text)), "deep.json: /x: unknown key"));
}

TEST(HostileJson, NulByteAfterTheDocumentIsRefusedWithItsPlace) {
  // nlohmann's lexer takes a NUL for the end of the input: "\0garbage" after a case was silently ignored.
  const std::string text = kCube + std::string("\0garbage{", 9);
  EXPECT_TRUE(contains(
      errorOf(writeText(scratch() / "nul.json", text)),
      "nul.json: line 1, column " + std::to_string(kCube.size() + 1) + ": invalid JSON: a NUL byte"));
}

TEST(HostileJson, TextAfterTheDocumentIsRefused) {
  EXPECT_TRUE(
      contains(errorOf(writeText(scratch() / "trailing.json", kCube + " x")),
               "trailing.json: line 1, column " + std::to_string(kCube.size() + 2) + ": invalid JSON: "));
}

TEST(HostileJson, NumberBeyondADoubleNamesItsLineAndColumn) {
  // "1e999" starts at byte 53 of line 5 of the shipped bad case.
  const std::string message =
      errorOf(std::string(DEMSPH_SOURCE_DIR) + "/data/cases/bad/number_overflow.json");
  EXPECT_TRUE(contains(
      message, "number_overflow.json: line 5, column 53: invalid JSON: number overflow parsing '1e999'"));
}

TEST(HostileJson, NumberThatUnderflowsToZeroIsRefusedAtItsPath) {
  // strtod reads 1e-400 as 0: a silently changed value. 0e5 is zero and is read.
  const fs::path dir = scratch();
  EXPECT_TRUE(
      contains(errorOf(writeText(
                   dir / "tiny.json",
                   R"({"name": "t", "bodies": [{"name": "a", "shape": {"type": "cube", "edge": 1e-400}}]})")),
               "tiny.json: /bodies/0/shape/edge: the number 1e-400 underflows a double"));
  EXPECT_TRUE(
      contains(errorOf(writeText(
                   dir / "zero.json",
                   R"({"name": "t", "bodies": [{"name": "a", "shape": {"type": "cube", "edge": 0e5}}]})")),
               "zero.json: /bodies/0/shape/edge: expected a positive finite number, found 0.0"));
}

TEST(HostileJson, ShapePathNamingAFifoOrADeviceIsRefusedWithoutReading) {
  // Reading a FIFO blocked forever, /dev/zero until memory ran out.
  const fs::path dir = scratch();
  ASSERT_EQ(mkfifo((dir / "fifo.json").c_str(), 0644), 0);
  auto shapeCase = [&](const std::string& path) {
    return writeText(
        dir / "case.json",
        R"({"name": "t", "bodies": [{"name": "a", "shape": {"type": "file", "path": ")" + path + R"("}}]})");
  };
  EXPECT_TRUE(contains(errorOf(shapeCase((dir / "fifo.json").string())),
                       "fifo.json: cannot open: not a regular file (a FIFO) (in the shape file named at "));
  EXPECT_TRUE(contains(
      errorOf(shapeCase("/dev/zero")),
      "/dev/zero: cannot open: not a regular file (a character device) (in the shape file named at"));
  EXPECT_TRUE(contains(errorOf(shapeCase("/dev/zero")), "case.json: /bodies/0/shape/path)"));
}

TEST(HostileJson, FileBeyondTheSizeLimitIsRefusedBeforeReading) {
  const fs::path file = scratch() / "big.json";
  { std::ofstream touch(file); }
  fs::resize_file(file, kMaxJsonFileBytes + 1);  // sparse
  EXPECT_TRUE(contains(errorOf(file), "big.json: cannot open: the file holds " +
                                          std::to_string(kMaxJsonFileBytes + 1) +
                                          " bytes, more than the 64 MiB"));
}

TEST(HostileJson, EchoedKeysAndValuesAreCut) {
  // A 1 MB key was echoed in full. The message keeps 80 characters of it and its length.
  const std::string key(1000000, 'K');
  const std::string message =
      errorOf(writeText(scratch() / "key.json", R"({"name": "t", ")" + key + R"(": 1, "bodies": []})"));
  EXPECT_TRUE(
      contains(message, "key.json: /" + std::string(80, 'K') + "...(1000000 characters): unknown key"));
  EXPECT_LT(message.size(), 1000u);
  const std::string value =
      errorOf(writeText(scratch() / "value.json",
                        R"({"name": "t", "bodies": [{"name": "a", "shape": {"type": "cube", "edge": ")" +
                            std::string(1000000, 'V') + R"("}}]})"));
  EXPECT_TRUE(contains(value, "value.json: /bodies/0/shape/edge: expected a positive number, found \"VVV"));
  EXPECT_LT(value.size(), 1000u);
}

TEST(HostileCase, AMonitorNamedTimeIsRefusedWhateverItsColumns) {
  // docs/case-format.md: "a monitor named `time` ... is an error"; a vector monitor named so (columns
  // time_x, time_y, time_z) was accepted.
  const std::string text =
      R"({"name": "t", "bodies": [{"name": "a", "shape": {"type": "cube", "edge": 1e-6}}],
      "time": {"end": 1e-3}, "monitors": {"time": {"type": "body_velocity", "body": "a"}}})";
  EXPECT_TRUE(contains(errorOf(writeText(scratch() / "time.json", text)),
                       "time.json: /monitors/time: a monitor may not be named \"time\""));
}

TEST(HostileCase, TwoImmovableSpheresUnderHertzLiggghtsGetTheElasticHertzForce) {
  // Two overlapping spheres, one fixed and one prescribed to approach at 0.3 m/s, restitution 0.5: the
  // reduced mass is infinite and LIGGGHTS' damping γn ∝ sqrt(m*) has no finite value (0 × ∞ gave NaN, "normal
  // force is not finite"). The force is the elastic term, (4/3) E* sqrt(R* d) d, E* = E/(2(1 − ν²)), R* =
  // R/2, d = 2R − D (Johnson 1985, §4.2), to round-off.
  const double R = 1e-3, D = 1.9e-3, E = 1e8, nu = 0.3;
  const std::string material = R"("material": {"E": 1e8, "nu": 0.3, "restitution": 0.5})";
  const std::string text = R"({"name": "t", "model": {"normal_law": "hertz_liggghts"}, "bodies": [
      {"name": "a", "shape": {"type": "sphere", "radius": 1e-3}, "motion": "fixed", )" +
                           material + R"(},
      {"name": "b", "shape": {"type": "sphere", "radius": 1e-3}, "position": [1.9e-3, 0, 0], )" +
                           material + R"(,
       "motion": {"type": "prescribed", "velocity": [-0.3, 0, 0]}}]})";
  const nlohmann::ordered_json report = inspectReport(readCase(writeText(scratch() / "fixed.json", text)));
  ASSERT_EQ(report["contacts"].size(), 1u);
  const double Estar = E / (2.0 * (1.0 - nu * nu)), d = 2.0 * R - D;
  const double expected = 4.0 / 3.0 * Estar * std::sqrt(0.5 * R * d) * d;
  EXPECT_NEAR(report["contacts"][0]["normal_force"].get<double>(), expected, 1e-12 * expected);
  EXPECT_NEAR(report["contacts"][0]["approach_rate"].get<double>(), 0.3, 1e-15);
}

TEST(HostileCase, InspectFindsTheContactsOfTheAllPairsOracle) {
  // inspect takes its pairs from the DEM's broad phase (500 far-apart bodies were tested all against all, 56
  // s). Oracle: every pair i < j through geometry::overlap of the world-placed shapes, as inspect did before.
  // 80 bodies of five shapes at seeded random places in a 6 µm box, a third of them fixed; the sample is
  // representative when between 20 and half of the pairs that could touch are contacts.
  std::mt19937_64 rng(2016);
  std::uniform_real_distribution<double> at(0.0, 6e-6), unit(-1.0, 1.0);
  const char* shapes[] = {R"({"type": "cube", "edge": 1e-6})",
                          R"({"type": "icosahedron", "circumradius": 0.8e-6})",
                          R"({"type": "geodesic_sphere", "inradius": 0.5e-6, "level": 1})",
                          R"({"type": "box", "size": [2e-6, 0.5e-6, 0.7e-6]})",
                          R"({"type": "tetrahedron", "circumradius": 1e-6})"};
  std::string bodies;
  for (int i = 0; i < 80; ++i) {
    Eigen::Quaterniond q(unit(rng), unit(rng), unit(rng), unit(rng));
    q.normalize();
    std::ostringstream b;
    b.precision(17);
    b << (i ? ", " : "") << R"({"name": "b)" << i << R"(", "shape": )" << shapes[i % 5]
      << R"(, "position": [)" << at(rng) << ", " << at(rng) << ", " << at(rng) << R"(], "orientation": [)"
      << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]"
      << (i % 3 == 0 ? R"(, "motion": "fixed")" : "") << "}";
    bodies += b.str();
  }
  const CaseDef def =
      readCase(writeText(scratch() / "many.json", R"({"name": "t", "bodies": [)" + bodies + "]}"));
  const nlohmann::ordered_json report = inspectReport(def);
  std::vector<geometry::ConvexPolyhedron> world;
  for (const BodyDef& b : def.bodies)
    world.push_back(buildShape(b.shape, b.name).transformed(geometry::Pose{b.position, b.orientation}));
  std::size_t k = 0;
  for (std::size_t i = 0; i < world.size(); ++i)
    for (std::size_t j = i + 1; j < world.size(); ++j) {
      const geometry::OverlapResult o = geometry::overlap(world[i], world[j]);
      if (!o.overlapping || !(o.volume > 0.0)) continue;
      ASSERT_LT(k, report["contacts"].size()) << "the oracle's contact b" << i << "-b" << j << " is missing";
      const auto& c = report["contacts"][k++];
      EXPECT_EQ(c["bodies"][0].get<std::string>(), def.bodies[i].name);
      EXPECT_EQ(c["bodies"][1].get<std::string>(), def.bodies[j].name);
      EXPECT_EQ(c["overlap_volume"].get<double>(), o.volume);  // the same computation
    }
  EXPECT_EQ(k, report["contacts"].size());
  EXPECT_GE(k, 20u);
  EXPECT_LE(k, 80u * 79u / 4u);
}

TEST(HostileCase, EqualShapesAreBuiltOnceAndDifferentOnesApart) {
  // inspect and run build each distinct shape once (500 bodies of one level-3 geodesic sphere took 56 s, the
  // 1280-plane clip repeated 500 times). Equal definitions give the same polyhedron; a shape 1 % larger gives
  // its own, of 1.01³ × the volume (to round-off).
  ShapeCache cache;
  ShapeDef a;
  a.kind = GeodesicSphereShape{1e-3, 3};
  ShapeDef same = a, other = a;
  other.kind = GeodesicSphereShape{1.01e-3, 3};
  const geometry::ConvexPolyhedron& pa = cache.build(a, "a");
  EXPECT_EQ(&pa, &cache.build(same, "b"));
  const geometry::ConvexPolyhedron& po = cache.build(other, "c");
  EXPECT_NE(&pa, &po);
  EXPECT_EQ(pa.faces().size(), 1280u);
  EXPECT_NEAR(po.volume() / pa.volume(), 1.01 * 1.01 * 1.01, 1e-12);
}

/// The CaseError of exporting the shipped LIGGGHTS case `name` changed by `change` ("" and a failure if
/// none).
template <class Change>
std::string exportRefusal(const std::string& name, Change change) {
  nlohmann::json doc = loadJsonFile(std::string(DEMSPH_SOURCE_DIR) + "/data/cases/liggghts/" + name);
  change(doc);
  try {
    exportLiggghts(parseCase(doc, "hostile.json", "."));
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a CaseError";
  return {};
}

TEST(HostileExport, ARunLiggghtsCannotCountIsRefused) {
  // LIGGGHTS 3.8's `run N` takes N < 2^31 (run.cpp: "Invalid run command N value", checked with the
  // installed liggghts at N = 3e9); end = 1e308 wrote "run 1" and exit 0. sphere_collision.json: dt = 5e-8 s.
  EXPECT_TRUE(contains(
      exportRefusal("sphere_collision.json", [](auto& d) { d["time"]["end"] = 1e308; }),
      "hostile.json: /time/end: 1e+308 s / dt 5e-08 s = more than 1.8e308 steps, more than LIGGGHTS' run"));
  EXPECT_TRUE(contains(exportRefusal("sphere_collision.json", [](auto& d) { d["time"]["end"] = 108.0; }),
                       "/time/end: 108 s / dt 5e-08 s = 2.16e+09 steps"));  // just above 2^31 − 1 = 2.147e9
  nlohmann::json doc =
      loadJsonFile(std::string(DEMSPH_SOURCE_DIR) + "/data/cases/liggghts/sphere_collision.json");
  doc["time"]["end"] = 107.0;  // 2.14e9 steps: written
  EXPECT_EQ(exportLiggghts(parseCase(doc, "ok.json", ".")).steps, 2140000000);
  EXPECT_TRUE(contains(
      exportRefusal("couette_boundary_particles.json", [](auto& d) { d["output"]["interval"] = 1e308; }),
      "hostile.json: /output/interval: 1e+308 s / dt "));
}

TEST(HostileExport, ADeckWhoseBoxOrAtomsOverflowIsRefusedAtTheKey) {
  // Gravity or a radius of 1e308 made the deck's box (the bodies' reach over the run) infinite: "internal:
  // formatNumber of a non-finite value", no place named.
  EXPECT_TRUE(contains(exportRefusal("sphere_collision.json",
                                     [](auto& d) {
                                       d["gravity"] = {0, 0, -1e308};
                                     }),
                       "hostile.json: /gravity: the box of the deck, the reach of body \"a1\" over the run"));
  EXPECT_TRUE(contains(
      exportRefusal("sphere_collision.json", [](auto& d) { d["bodies"][0]["shape"]["radius"] = 1e308; }),
      "hostile.json: /bodies/0/shape/radius: the box of the deck"));
  // LIGGGHTS numbers atoms with 32-bit IDs: at l = 1 nm the Couette case's fluid and walls are ~1e13 atoms.
  EXPECT_TRUE(contains(
      exportRefusal("couette_boundary_particles.json", [](auto& d) { d["fluid"]["spacing"] = 1e-9; }),
      "hostile.json: /fluid/spacing: at spacing 1e-09 m the deck would create "));
}

}  // namespace
}  // namespace demsph::cases
