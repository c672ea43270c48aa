// The case reader: defaults, the one permitted normalisation, shape files, and an error message for every
// way a case can be wrong. Each error test asserts the exact fragments a user needs: the file name, the JSON
// path, and what was expected.
#include "cases/case_reader.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "cases/inspect_report.hpp"

namespace demsph::cases {
namespace {

std::string dataPath(const std::string& relative) {
  return std::string(DEMSPH_SOURCE_DIR) + "/data/" + relative;
}

/// The CaseError message of reading `file` and building its report ("" and a failure if there is none).
std::string errorOf(const std::string& file) {
  try {
    inspectReport(readCase(file));
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << ": expected a CaseError";
  return {};
}

std::string badCase(const std::string& name) {
  return errorOf(dataPath("cases/bad/" + name));
}

/// The CaseError message of parsing `text` as a case called "inline.json".
std::string inlineError(const std::string& text) {
  try {
    inspectReport(parseCase(nlohmann::json::parse(text), "inline.json", "."));
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << text << ": expected a CaseError";
  return {};
}

::testing::AssertionResult contains(const std::string& message, const std::string& fragment) {
  if (message.find(fragment) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "message\n  " << message << "\ndoes not contain\n  " << fragment;
}

std::string oneBody(const std::string& body) {
  return R"({"name": "t", "bodies": [)" + body + "]}";
}

// ---- what is read -----------------------------------------------------------------------------------------

TEST(CaseReader, OmittedPoseAndDensityTakeTheirDocumentedDefaults) {
  const CaseDef def = readCase(dataPath("cases/two_boxes.json"));
  EXPECT_EQ(def.name, "two_boxes");
  ASSERT_EQ(def.bodies.size(), 2u);
  const BodyDef& a = def.bodies[0];
  EXPECT_EQ(a.name, "A");
  EXPECT_EQ(a.position, Vec3::Zero());
  EXPECT_EQ(a.orientation.coeffs(), Quat::Identity().coeffs());
  EXPECT_EQ(a.density, 1.0);
  EXPECT_FALSE(a.hasDensity);
  EXPECT_STREQ(shapeTypeName(a.shape), "box");
  EXPECT_EQ(std::get<BoxShape>(a.shape.kind).size, Vec3(2, 2, 2));
  EXPECT_EQ(a.shape.location.path, "/bodies/0/shape");
  EXPECT_EQ(def.bodies[1].position, Vec3(1.25, 0, 0));
  EXPECT_EQ(std::get<CubeShape>(def.bodies[1].shape.kind).edge, 1.0);
}

TEST(CaseReader, ShapeFileIsReadRelativeToTheCaseFolder) {
  const CaseDef def = readCase(dataPath("cases/inspect_grains.json"));
  ASSERT_EQ(def.bodies.size(), 3u);
  const ShapeDef& ico = def.bodies[0].shape;
  EXPECT_EQ(std::get<IcosahedronShape>(ico.kind).circumradius, 2e-6);
  EXPECT_TRUE(contains(ico.location.file, "data/shapes/icosahedron_R2um.json"));
  EXPECT_FALSE(contains(ico.location.file, ".."));  // the path is shown normalised
  EXPECT_TRUE(contains(ico.location.referencedBy, "inspect_grains.json: /bodies/0/shape"));
  EXPECT_FALSE(ico.source.empty());
  EXPECT_EQ(std::get<PlanesShape>(def.bodies[2].shape.kind).planes.size(), 18u);
  EXPECT_EQ(def.bodies[2].density, 3210.0);
  EXPECT_TRUE(def.bodies[2].hasDensity);
}

TEST(CaseReader, NearlyUnitQuaternionIsAcceptedAndNormalised) {
  // |q| = 1 + 5e-7: inside the 1e-6 tolerance, so accepted and scaled to |q| = 1 (to round-off, 1e-15).
  const double s = 1.0 + 5e-7;
  const nlohmann::json doc = {{"name", "t"},
                              {"bodies",
                               {{{"name", "a"},
                                 {"shape", {{"type", "cube"}, {"edge", 1.0}}},
                                 {"orientation", {s * 0.6, 0.0, s * 0.8, 0.0}}}}}};
  const CaseDef def = parseCase(doc, "inline.json", ".");
  EXPECT_NEAR(def.bodies[0].orientation.norm(), 1.0, 1e-15);
  EXPECT_NEAR(def.bodies[0].orientation.w(), 0.6, 1e-15);
  EXPECT_NEAR(def.bodies[0].orientation.y(), 0.8, 1e-15);
}

TEST(CaseReader, DocumentedExampleIsAValidCaseWithTwoContacts) {
  // The first ```json block of docs/case-format.md, read as a case in data/cases/ (its shape path is
  // relative).
  std::ifstream doc(std::string(DEMSPH_SOURCE_DIR) + "/docs/case-format.md");
  ASSERT_TRUE(doc) << "docs/case-format.md";
  std::string line, json;
  bool inBlock = false;
  while (std::getline(doc, line)) {
    if (!inBlock && line == "```json") {
      inBlock = true;
    } else if (inBlock && line == "```") {
      break;
    } else if (inBlock) {
      json += line + "\n";
    }
  }
  ASSERT_FALSE(json.empty());
  const CaseDef def = parseCase(nlohmann::json::parse(json), "case-format.md", dataPath("cases"));
  ASSERT_EQ(def.bodies.size(), 3u);
  EXPECT_EQ(inspectReport(def)["contacts"].size(), 2u);  // the icosahedron touches the cube and the grain
}

TEST(MonitorTable, TheDocsListEveryMonitorTypeWithItsKeysColumnsAndSide) {
  // docs/case-format.md, "Monitors": a table of the fluid's types, then one of the DEM's; each row
  // | `type` | keys | unit | value | columns |. Every row names a type of monitor_table.cpp, every type has a
  // row in each table of its side, with each of its keys and its columns as the table gives them.
  std::ifstream doc(std::string(DEMSPH_SOURCE_DIR) + "/docs/case-format.md");
  ASSERT_TRUE(doc) << "docs/case-format.md";
  std::string line;
  bool inSection = false;
  int table = -1;  // 0: the fluid's, 1: the DEM's
  bool inTable = false;
  std::map<std::string, std::array<std::vector<std::string>, 2>> rows;  // type → its rows' cells, per table
  while (std::getline(doc, line)) {
    if (line.rfind("## ", 0) == 0) inSection = line == "## Monitors";
    if (!inSection) continue;
    if (line.rfind("| `type` |", 0) == 0) {
      ++table;
      inTable = true;
      continue;
    }
    if (line.rfind("|", 0) != 0) {
      inTable = false;
      continue;
    }
    if (!inTable || line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::size_t at = 1;
    while (at < line.size()) {
      const std::size_t end = line.find(" | ", at);
      cells.push_back(line.substr(at, end == std::string::npos ? std::string::npos : end - at));
      if (end == std::string::npos) break;
      at = end + 3;
    }
    ASSERT_EQ(cells.size(), 5u) << line;
    ASSERT_TRUE(cells[0].size() > 3 && cells[0].front() == ' ' && cells[0][1] == '`') << line;
    const std::string type = cells[0].substr(2, cells[0].rfind('`') - 2);
    ASSERT_NE(findMonitorType(type), nullptr)
        << "docs/case-format.md lists \"" << type << "\", not a monitor type";
    ASSERT_LT(table, 2);
    rows[type][static_cast<std::size_t>(table)] = cells;
  }
  ASSERT_EQ(table, 1) << "expected two monitor tables (the fluid's, the DEM's)";
  const auto columnsText = [](MonitorColumns c) -> std::string {
    switch (c) {
      case MonitorColumns::Scalar:
        return "`NAME`";
      case MonitorColumns::Vector:
        return "`NAME_x`, `NAME_y`, `NAME_z`";
      case MonitorColumns::Range:
        return "`NAME_min`, `NAME_max`";
      case MonitorColumns::Bins:
        return "`NAME_0` … `NAME_<bins−1>`";
      case MonitorColumns::Power:
        return "`NAME_input`, `NAME_viscous`, `NAME_contact`, `NAME_compression`, `NAME_contact_elastic`, "
               "`NAME_kinetic_fluid`, `NAME_kinetic_bodies`";
      case MonitorColumns::Split:
        return "`NAME_contact`, `NAME_fluid`";
      case MonitorColumns::Statistics:
        return "`NAME_v_mean_x`, `NAME_v_mean_y`, `NAME_v_mean_z`, `NAME_v_std_x`, `NAME_v_std_y`, "
               "`NAME_v_std_z`, `NAME_w_mean_x`, `NAME_w_mean_y`, `NAME_w_mean_z`, `NAME_w_std_x`, "
               "`NAME_w_std_y`, `NAME_w_std_z`";
    }
    return "?";
  };
  for (const MonitorType& t : monitorTypes()) {
    const std::string type(t.type);
    const bool fluidTable = t.side != MonitorSide::Bodies && t.side != MonitorSide::Coupled,
               demTable = t.side == MonitorSide::Bodies || t.side == MonitorSide::Any ||
                          t.side == MonitorSide::Coupled;
    for (std::size_t k = 0; k < 2; ++k) {
      const bool expected = k == 0 ? fluidTable : demTable;
      const std::vector<std::string>& cells = rows[type][k];
      EXPECT_EQ(!cells.empty(), expected)
          << type << (k == 0 ? " in the fluid's table" : " in the DEM's table");
      if (cells.empty()) continue;
      for (const MonitorKey& key : t.keys) {
        std::string quoted = "`";
        quoted.append(key.name).append("`");
        EXPECT_TRUE(contains(cells[1], quoted)) << type;
      }
      if (t.keys.empty()) {
        EXPECT_EQ(cells[1], "–") << type;  // no key of its own
      }
      EXPECT_EQ(cells[4].substr(0, cells[4].find_last_not_of(" |") + 1), columnsText(t.columns)) << type;
    }
  }
}

// ---- errors: each names the file, the JSON path and what was expected -------------------------------------

TEST(CaseErrors, UnknownKeyNamesItsPathAndTheAllowedKeys) {
  EXPECT_TRUE(contains(
      badCase("unknown_key.json"),
      "unknown_key.json: /bodies/1/colour: unknown key; allowed keys here are \"name\", \"shape\", "
      "\"position\", \"orientation\", \"density\", \"velocity\", \"angular_velocity\", \"material\", "
      "\"motion\""));
}

TEST(CaseErrors, UnknownTopLevelSectionListsTheSectionsOfThisVersion) {
  EXPECT_TRUE(contains(
      badCase("unknown_section.json"),
      "unknown_section.json: /thermal: unknown key; allowed keys here are \"name\", \"description\", "
      "\"bodies\", \"model\", \"dem\", \"fluid\", \"domain\", \"gravity\", \"time\", \"output\", "
      "\"monitors\""));
}

TEST(CaseErrors, WrongTypeSaysWhatWasExpected) {
  EXPECT_TRUE(contains(badCase("wrong_type.json"),
                       "wrong_type.json: /bodies/0/density: expected a positive number, found \"heavy\""));
}

TEST(CaseErrors, NonUnitQuaternionIsRejectedNotNormalised) {
  EXPECT_TRUE(
      contains(badCase("non_unit_quaternion.json"),
               "non_unit_quaternion.json: /bodies/0/orientation: expected a unit quaternion [w,x,y,z] "
               "(|q| = 1 within 1e-6), found [1,0,0,1] (|q| = 1.41421)"));
}

TEST(CaseErrors, UnboundedShapeNamesTheShapePathAndTheBody) {
  const std::string message = badCase("unbounded_shape.json");
  EXPECT_TRUE(contains(message, "unbounded_shape.json: /bodies/1/shape: body \"column\": "));
  EXPECT_TRUE(contains(message, "unbounded"));
}

TEST(CaseErrors, EmptyShapeNamesTheShapePathAndTheBody) {
  const std::string message = badCase("empty_shape.json");
  EXPECT_TRUE(contains(message, "empty_shape.json: /bodies/0/shape: body \"nothing\": "));
  EXPECT_TRUE(contains(message, "empty"));
}

TEST(CaseErrors, MissingCaseFileIsNamed) {
  EXPECT_TRUE(contains(badCase("no_such_case.json"), "no_such_case.json: cannot open: no such file"));
}

TEST(CaseErrors, MissingShapeFileNamesItAndWhereItWasNamed) {
  const std::string message = badCase("missing_shape_file.json");
  EXPECT_TRUE(contains(message, "data/cases/bad/shapes/does_not_exist.json: cannot open: no such file"));
  EXPECT_TRUE(contains(message, "(in the shape file named at "));
  EXPECT_TRUE(contains(message, "missing_shape_file.json: /bodies/0/shape/path)"));
}

TEST(CaseErrors, ErrorInsideAShapeFileNamesTheShapeFileAndItsPath) {
  const std::string message = badCase("bad_shape_file.json");
  EXPECT_TRUE(contains(message,
                       "shapes/short_plane.json: /planes/2: expected an array of 4 finite numbers "
                       "[nx,ny,nz,d], found [0,1,0]"));
  EXPECT_TRUE(contains(message, "bad_shape_file.json: /bodies/1/shape/path)"));
}

TEST(CaseErrors, ShapeFileCannotNameAnotherShapeFile) {
  EXPECT_TRUE(contains(badCase("nested_shape_file.json"),
                       "shapes/nested_file.json: /type: a shape file cannot itself be a \"file\" shape"));
}

TEST(CaseErrors, DuplicateBodyNameNamesBothBodies) {
  EXPECT_TRUE(
      contains(badCase("duplicate_name.json"),
               "duplicate_name.json: /bodies/2/name: duplicate body name \"grain\" (already the name of "
               "/bodies/0)"));
}

TEST(CaseErrors, BadJsonSyntaxGivesLineAndColumn) {
  EXPECT_TRUE(contains(badCase("bad_syntax.json"), "bad_syntax.json: line 7, column 14: invalid JSON: "));
}

TEST(CaseErrors, RepeatedJsonKeyIsAnError) {
  EXPECT_TRUE(
      contains(badCase("duplicate_key.json"), "duplicate_key.json: /bodies/0/density: duplicate key"));
}

TEST(CaseErrors, NumberOverflowIsAnError) {
  EXPECT_TRUE(contains(badCase("number_overflow.json"),
                       "number_overflow.json: line 5, column 53: invalid JSON: number overflow"));
}

TEST(CaseErrors, NegativeSizeIsRejected) {
  EXPECT_TRUE(
      contains(badCase("negative_size.json"),
               "negative_size.json: /bodies/0/shape/size: expected an array of 3 positive finite numbers, "
               "found [1e-06,-1e-06,1e-06]"));
}

TEST(CaseErrors, UnknownShapeTypeListsTheTypes) {
  EXPECT_TRUE(contains(
      badCase("unknown_shape_type.json"),
      "unknown_shape_type.json: /bodies/0/shape/type: expected a shape type, one of \"planes\", "
      "\"halfspaces\", \"box\", \"cube\", \"tetrahedron\", \"octahedron\", \"icosahedron\", "
      "\"dodecahedron\", \"geodesic_sphere\", \"sphere\", \"random\", \"file\", found \"ellipsoid\""));
}

TEST(CaseErrors, MissingRequiredKeyIsNamed) {
  EXPECT_TRUE(
      contains(badCase("missing_shape.json"), "missing_shape.json: /bodies/0/shape: missing (required key)"));
}

TEST(CaseErrors, LevelOutOfRangeGivesTheRange) {
  EXPECT_TRUE(
      contains(badCase("level_out_of_range.json"),
               "level_out_of_range.json: /bodies/0/shape/level: expected an integer in 0 .. 4, found 7"));
}

TEST(CaseErrors, ValuesOutOfRangeAreRejectedNeverChanged) {
  const std::string cube = R"("shape": {"type": "cube", "edge": 1})";
  EXPECT_TRUE(contains(inlineError(oneBody(R"({"name": "a", "density": 0, )" + cube + "}")),
                       "inline.json: /bodies/0/density: expected a positive finite number, found 0"));
  EXPECT_TRUE(contains(inlineError(oneBody(R"({"name": "", )" + cube + "}")),
                       "inline.json: /bodies/0/name: expected a non-empty string, found \"\""));
  EXPECT_TRUE(contains(
      inlineError(oneBody(R"({"name": "a", "position": [0, 0], )" + cube + "}")),
      "inline.json: /bodies/0/position: expected an array of 3 finite numbers [x,y,z], found [0,0]"));
  EXPECT_TRUE(contains(
      inlineError(
          oneBody(R"({"name": "a", "shape": {"type": "geodesic_sphere", "inradius": 1, "level": 2.0}})")),
      "inline.json: /bodies/0/shape/level: expected an integer in 0 .. 4, found 2.0"));
  EXPECT_TRUE(contains(
      inlineError(
          oneBody(R"({"name": "a", "shape": {"type": "random", "planes": 18, "seed": -1, "radius": 1}})")),
      "inline.json: /bodies/0/shape/seed: expected a non-negative integer, found -1"));
  EXPECT_TRUE(contains(inlineError(oneBody(
                           R"({"name": "a", "shape": {"type": "random", "planes": 18, "seed": 1, "radius": 1,
                                "min_ratio": 0}})")),
                       "inline.json: /bodies/0/shape/min_ratio: expected a number in (0, 1], found 0"));
  EXPECT_TRUE(contains(
      inlineError(
          oneBody(R"({"name": "a", "shape": {"type": "random", "planes": 3, "seed": 1, "radius": 1}})")),
      "inline.json: /bodies/0/shape/planes: expected an integer in 4 .. 200, found 3"));
  EXPECT_TRUE(contains(
      inlineError(oneBody(R"({"name": "a", "shape": {"type": "halfspaces", "vectors": [[0, 0, 0]]}})")),
      "inline.json: /bodies/0/shape/vectors/0: expected a non-zero plane vector [ax,ay,az], found [0,0,0]"));
  EXPECT_TRUE(
      contains(inlineError(oneBody(R"({"name": "a", "shape": {"type": "cube", "edge": 1, "size": 2}})")),
               "inline.json: /bodies/0/shape/size: unknown key; allowed keys here are \"type\", "
               "\"description\", \"source\", \"edge\""));
  EXPECT_TRUE(contains(inlineError(R"({"bodies": []})"), "inline.json: /name: missing (required key)"));
  EXPECT_TRUE(contains(inlineError(R"([1, 2])"), "inline.json: (root): expected an object, found [1,2]"));
}

TEST(CaseErrors, NonFiniteNumberIsRejected) {
  // JSON text cannot hold nan, but a document built in code can: the reader checks every number.
  const nlohmann::json doc = {{"name", "t"},
                              {"bodies",
                               {{{"name", "a"},
                                 {"shape", {{"type", "cube"}, {"edge", 1.0}}},
                                 {"position", {0.0, std::numeric_limits<double>::quiet_NaN(), 0.0}}}}}};
  try {
    parseCase(doc, "inline.json", ".");
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_TRUE(contains(e.what(),
                         "inline.json: /bodies/0/position: expected an array of 3 finite numbers "
                         "[x,y,z], found [0.0,nan,0.0]"));
  }
}

}  // namespace
}  // namespace demsph::cases
