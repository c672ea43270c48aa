// The DEM keys of the case format (docs/case-format.md: body velocity, angular_velocity, material, motion;
// model detector, normal_law, friction; the dem section; the DEM monitors): every key is read with its unit
// and default, every problem is an error naming the JSON path, what was expected and what was found, and
// every shipped DEM case reads (its bad/ cases: each fails with its own message, at read time or in `run`).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cases/case_reader.hpp"
#include "cases/inspect_report.hpp"
#include "kernels/registry.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using namespace demsph::cases;
using nlohmann::json;

/// A ball falling at 1 m/s onto a fixed floor, without gravity.
json ballOnFloor() {
  return json::parse(R"({
    "name": "ball_on_floor",
    "bodies": [
      {"name": "ball", "shape": {"type": "geodesic_sphere", "inradius": 1e-3, "level": 1},
       "position": [0, 0, 1.05e-3], "density": 2500, "velocity": [0, 0, -1], "material": {"E": 1e8, "nu": 0.3}},
      {"name": "floor", "shape": {"type": "box", "size": [2e-2, 2e-2, 2e-3]}, "position": [0, 0, -1e-3],
       "material": {"E": 1e8, "nu": 0.3}, "motion": "fixed"}],
    "time": {"end": 3e-4}})");
}

void expectError(const json& doc, const std::string& part) {
  const std::string message = caseErrorOf(doc);
  EXPECT_TRUE(contains(message, part)) << "message: " << message << "\nexpected to contain: " << part;
}

// ---- what is read -----------------------------------------------------------------------------------------

TEST(DemCaseFormat, OmittedDemKeysTakeTheirDocumentedDefaults) {
  json doc = ballOnFloor();
  doc["bodies"][0].erase("velocity");
  doc["bodies"][0]["material"] = {{"E", 2e9}, {"nu", 0.0}};
  const CaseDef def = parseInline(doc);
  const BodyDef& ball = def.bodies[0];
  EXPECT_EQ(ball.velocity, Vec3::Zero());
  EXPECT_EQ(ball.angularVelocity, Vec3::Zero());
  EXPECT_TRUE(std::holds_alternative<FreeMotion>(ball.motion));
  ASSERT_TRUE(ball.material.has_value());
  EXPECT_EQ(ball.material->E, 2e9);
  EXPECT_EQ(ball.material->nu, 0.0);
  EXPECT_EQ(ball.material->damping, 0.0);
  EXPECT_EQ(ball.material->friction, 0.0);
  EXPECT_EQ(choiceName(def.model.detector), "halfspace_overlap");
  EXPECT_EQ(choiceName(def.model.normalLaw), "generalized_hertz");
  EXPECT_EQ(choiceName(def.model.friction), "smoothed_coulomb");
  EXPECT_EQ(def.dem.frictionRegularization, 1e-3);
  EXPECT_FALSE(def.dem.impactSpeed.has_value());
  EXPECT_FALSE(def.domain.has_value());  // optional for a DEM case
  // A body-only case without a material or a time is still a case `inspect` reads.
  json bare = ballOnFloor();
  bare.erase("time");
  for (json& b : bare["bodies"]) b.erase("material");
  const CaseDef inspected = parseInline(bare);
  EXPECT_FALSE(inspected.bodies[0].material.has_value());
  EXPECT_FALSE(inspected.time.has_value());
  EXPECT_EQ(inspectReport(inspected)["bodies"].size(), 2u);
}

TEST(DemCaseFormat, EveryDemKeyIsRead) {
  json doc = ballOnFloor();
  doc["bodies"][0]["angular_velocity"] = {0.0, 300.0, -2.5};
  doc["bodies"][0]["material"] = {{"E", 7e10}, {"nu", 0.22}, {"damping", 0.05}, {"friction", 0.4}};
  doc["bodies"][1]["motion"] = {
      {"type", "prescribed"}, {"velocity", {0.1, 0.0, 0.0}}, {"angular_velocity", {0.0, 0.0, 3.0}}};
  doc["model"] = {{"detector", "single_plane"}, {"normal_law", "linear_volume"}, {"friction", "none"}};
  doc["dem"] = {{"friction_regularization", 2e-4}, {"impact_speed", 3.5}};
  doc["monitors"] = {{"x", {{"type", "body_position"}, {"body", "ball"}}},
                     {"v", {{"type", "body_velocity"}, {"body", "ball"}, {"window", 0.5}}},
                     {"w", {{"type", "body_angular_velocity"}, {"body", "floor"}}},
                     {"f", {{"type", "body_force"}, {"body", "ball"}}},
                     {"t", {{"type", "body_torque"}, {"body", "ball"}}},
                     {"n", {{"type", "contact_count"}}},
                     {"e", {{"type", "kinetic_energy"}}}};
  const CaseDef def = parseInline(doc);
  const BodyDef& ball = def.bodies[0];
  EXPECT_EQ(ball.velocity, Vec3(0, 0, -1));
  EXPECT_EQ(ball.angularVelocity, Vec3(0, 300, -2.5));
  EXPECT_EQ(ball.material->E, 7e10);
  EXPECT_EQ(ball.material->nu, 0.22);
  EXPECT_EQ(ball.material->damping, 0.05);
  EXPECT_EQ(ball.material->friction, 0.4);
  const auto* prescribed = std::get_if<PrescribedMotion>(&def.bodies[1].motion);
  ASSERT_NE(prescribed, nullptr);
  EXPECT_EQ(prescribed->velocity, Vec3(0.1, 0, 0));
  EXPECT_EQ(prescribed->angularVelocity, Vec3(0, 0, 3));
  EXPECT_EQ(initialVelocities(def.bodies[1]).velocity, Vec3(0.1, 0, 0));  // a prescribed body moves as told
  EXPECT_EQ(choiceName(def.model.detector), "single_plane");
  EXPECT_EQ(choiceName(def.model.normalLaw), "linear_volume");
  EXPECT_EQ(choiceName(def.model.friction), "none");
  EXPECT_EQ(def.dem.frictionRegularization, 2e-4);
  EXPECT_EQ(def.dem.impactSpeed.value(), 3.5);
  ASSERT_EQ(def.monitors.size(), 7u);  // sorted by name: e, f, n, t, v, w, x
  EXPECT_TRUE(std::holds_alternative<KineticEnergyMonitor>(def.monitors[0].kind));
  EXPECT_EQ(std::get<BodyForceMonitor>(def.monitors[1].kind).body, "ball");
  EXPECT_TRUE(std::holds_alternative<ContactCountMonitor>(def.monitors[2].kind));
  EXPECT_EQ(std::get<BodyTorqueMonitor>(def.monitors[3].kind).body, "ball");
  EXPECT_EQ(std::get<BodyVelocityMonitor>(def.monitors[4].kind).body, "ball");
  EXPECT_EQ(def.monitors[4].window, 0.5);
  EXPECT_EQ(std::get<BodyAngularVelocityMonitor>(def.monitors[5].kind).body, "floor");
  EXPECT_EQ(std::get<BodyPositionMonitor>(def.monitors[6].kind).body, "ball");
  EXPECT_EQ(monitorColumns(def.monitors[1]), (std::vector<std::string>{"f_x", "f_y", "f_z"}));
  EXPECT_EQ(monitorColumns(def.monitors[2]), (std::vector<std::string>{"n"}));
  // A fixed body's initial velocities are zero.
  doc["bodies"][1]["motion"] = "fixed";
  EXPECT_EQ(initialVelocities(parseInline(doc).bodies[1]).angularVelocity, Vec3::Zero());
}

TEST(DemCaseFormat, EveryDemRegistryNameIsAccepted) {
  auto check = [](const char* key, auto list, auto get) {
    for (std::string_view name : kernels::names<decltype(list)>()) {
      json doc = ballOnFloor();
      doc["model"][key] = std::string(name);
      EXPECT_EQ(get(parseInline(doc).model), name) << key;
    }
  };
  check("detector", kernels::ContactDetectors{}, [](const ModelDef& m) { return choiceName(m.detector); });
  check("normal_law", kernels::NormalLaws{}, [](const ModelDef& m) { return choiceName(m.normalLaw); });
  check("friction", kernels::FrictionLaws{}, [](const ModelDef& m) { return choiceName(m.friction); });
}

// ---- errors -----------------------------------------------------------------------------------------------

TEST(DemCaseErrors, MaterialValuesOutOfRangeAreRejected) {
  json doc = ballOnFloor();
  doc["bodies"][0]["material"] = {{"E", 1e8}, {"nu", 0.5}};
  expectError(doc, "inline.json: /bodies/0/material/nu: expected a Poisson's ratio in [0, 0.5), found 0.5");
  doc["bodies"][0]["material"] = {{"E", 1e8}, {"nu", -0.1}};
  expectError(doc, "/bodies/0/material/nu: expected a Poisson's ratio in [0, 0.5), found -0.1");
  doc["bodies"][0]["material"] = {{"E", 0}, {"nu", 0.3}};
  expectError(doc, "/bodies/0/material/E: expected a positive finite number, found 0");
  doc["bodies"][0]["material"] = {{"nu", 0.3}};
  expectError(doc, "/bodies/0/material/E: missing (required key)");
  doc["bodies"][0]["material"] = {{"E", 1e8}};
  expectError(doc, "/bodies/0/material/nu: missing (required key)");
  doc["bodies"][0]["material"] = {{"E", 1e8}, {"nu", 0.3}, {"damping", -1}};
  expectError(doc, "/bodies/0/material/damping: expected a damping coefficient c >= 0 [s/m], found -1");
  doc["bodies"][0]["material"] = {{"E", 1e8}, {"nu", 0.3}, {"friction", "high"}};
  expectError(doc, "/bodies/0/material/friction: expected a number, found \"high\"");
  doc["bodies"][0]["material"] = {{"E", 1e8}, {"nu", 0.3}, {"G", 1e7}};
  expectError(
      doc,
      "/bodies/0/material/G: unknown key; allowed keys here are \"E\", \"nu\", \"damping\", \"restitution\", "
      "\"friction\"");
  doc["bodies"][0]["material"] = {{"E", 1e8}, {"nu", 0.3}, {"restitution", 0}};
  expectError(doc,
              "/bodies/0/material/restitution: expected a coefficient of restitution in (0, 1], found 0");
  doc["bodies"][0]["material"] = {{"E", 1e8}, {"nu", 0.3}, {"restitution", 1.5}};
  expectError(doc,
              "/bodies/0/material/restitution: expected a coefficient of restitution in (0, 1], found 1.5");
  doc["bodies"][0]["material"] = "glass";
  expectError(doc, "/bodies/0/material: expected a material object");
}

TEST(DemCaseErrors, MotionAndVelocitiesAreChecked) {
  json doc = ballOnFloor();
  doc["bodies"][1]["motion"] = "frozen";
  expectError(doc,
              "inline.json: /bodies/1/motion: expected \"free\", \"fixed\" or {\"type\": \"prescribed\", "
              "\"velocity\": [vx,vy,vz], \"angular_velocity\": [wx,wy,wz]}, found \"frozen\"");
  doc["bodies"][1]["motion"] = {{"type", "fixed"}};
  expectError(doc,
              "/bodies/1/motion/type: expected \"prescribed\" (a free or fixed body is written \"motion\": "
              "\"free\" or \"fixed\"), found \"fixed\"");
  doc["bodies"][1]["motion"] = {{"type", "prescribed"}, {"spin", 1}};
  expectError(doc,
              "/bodies/1/motion/spin: unknown key; allowed keys here are \"type\", \"velocity\", "
              "\"angular_velocity\"");
  doc["bodies"][1]["motion"] = {{"type", "prescribed"}, {"velocity", {1, 0}}};
  expectError(doc, "/bodies/1/motion/velocity: expected");
  doc["bodies"][1]["motion"] = "fixed";
  doc["bodies"][1]["velocity"] = {1, 0, 0};
  expectError(
      doc, "/bodies/1/velocity: a fixed body takes no initial \"velocity\" (it never moves), found [1,0,0]");
  doc["bodies"][1].erase("velocity");
  doc["bodies"][1]["motion"] = {{"type", "prescribed"}};
  doc["bodies"][1]["angular_velocity"] = {0, 0, 1};
  expectError(
      doc,
      "/bodies/1/angular_velocity: a prescribed body takes no initial \"angular_velocity\" (give it in "
      "\"motion\": {\"type\": \"prescribed\", \"angular_velocity\": ...}), found [0,0,1]");
  doc = ballOnFloor();
  doc["bodies"][0]["velocity"] = {0, 0, "fast"};
  expectError(doc, "/bodies/0/velocity: expected");
}

TEST(DemCaseErrors, ModelAndDemSectionsAreChecked) {
  json doc = ballOnFloor();
  doc["model"] = {{"detector", "gjk"}};
  expectError(doc,
              "inline.json: /model/detector: expected one of \"halfspace_overlap\", \"bounding_sphere\", "
              "\"single_plane\", found \"gjk\"");
  doc["model"] = {{"normal_law", "hooke"}};
  expectError(
      doc,
      "/model/normal_law: expected one of \"generalized_hertz\", \"linear_volume\", \"hertz_liggghts\", "
      "found \"hooke\"");
  doc["model"] = {{"friction", "coulomb"}};
  expectError(doc, "/model/friction: expected one of \"smoothed_coulomb\", \"none\", found \"coulomb\"");
  doc = ballOnFloor();
  doc["dem"] = {{"friction_regularization", 0}};
  expectError(doc, "/dem/friction_regularization: expected a positive finite number, found 0");
  doc["dem"] = {{"impact_speed", -1}};
  expectError(doc, "/dem/impact_speed: expected a positive finite number, found -1");
  doc["dem"] = {{"restitution", 0.5}};
  expectError(
      doc,
      "/dem/restitution: unknown key; allowed keys here are \"friction_regularization\", \"impact_speed\"");
}

TEST(DemCaseErrors, EachLawTakesOnlyItsOwnDamping) {
  // The paper's laws damp through c, hertz_liggghts through e: a value the chosen law would not read is an
  // error, not dropped.
  json doc = ballOnFloor();
  doc["bodies"][1]["material"]["restitution"] = 0.9;
  expectError(doc,
              "inline.json: /bodies/1/material/restitution: only the normal law \"hertz_liggghts\" reads a "
              "restitution; \"generalized_hertz\" damps through \"damping\" c [s/m]; found restitution 0.9");
  doc["model"] = {{"normal_law", "hertz_liggghts"}};
  EXPECT_EQ(parseInline(doc).bodies[1].material->restitution, 0.9);
  EXPECT_EQ(parseInline(doc).bodies[0].material->restitution, 1.0);  // the default: undamped
  doc["bodies"][0]["material"]["damping"] = 0.2;
  expectError(
      doc,
      "inline.json: /bodies/0/material/damping: the normal law \"hertz_liggghts\" takes no damping c; it "
      "damps through \"restitution\" e (LIGGGHTS' coefficient of restitution); found damping 0.2 s/m");
}

TEST(DemCaseFormat, ASphereIsReadWithItsRadius) {
  json doc = ballOnFloor();
  doc["bodies"][0]["shape"] = {{"type", "sphere"}, {"radius", 2e-3}};
  const CaseDef def = parseInline(doc);
  EXPECT_EQ(sphereRadius(def.bodies[0].shape), std::optional<double>(2e-3));
  EXPECT_EQ(sphereRadius(def.bodies[1].shape), std::nullopt);
  EXPECT_STREQ(shapeTypeName(def.bodies[0].shape), "sphere");
  doc["bodies"][0]["shape"] = {{"type", "sphere"}, {"radius", -1}};
  expectError(doc, "inline.json: /bodies/0/shape/radius: expected a positive finite number, found -1");
  doc["bodies"][0]["shape"] = {{"type", "sphere"}, {"inradius", 1}};
  expectError(doc, "/bodies/0/shape/inradius: unknown key");
}

TEST(DemCaseErrors, MonitorsMustFitTheCase) {
  json doc = ballOnFloor();
  doc["monitors"] = {{"v", {{"type", "body_velocity"}, {"body", "bal"}}}};
  expectError(doc,
              "inline.json: /monitors/v/body: expected the name of a body, one of \"ball\", \"floor\", found "
              "\"bal\"");
  doc["monitors"] = {{"v", {{"type", "body_velocity"}}}};
  expectError(doc, "/monitors/v/body: missing (required key)");
  doc["monitors"] = {{"v", {{"type", "body_velocity"}, {"body", "ball"}, {"axis", "x"}}}};
  expectError(doc, "/monitors/v/axis: unknown key; allowed keys here are \"type\", \"window\", \"body\"");
  for (const char* fluidOnly : {"total_momentum", "density_range", "max_mach"}) {
    doc["monitors"] = {{"m", {{"type", fluidOnly}}}};
    expectError(
        doc,
        std::string("/monitors/m/type: expected a DEM monitor type (this case has bodies and no "
                    "\"fluid\"), one of \"kinetic_energy\", \"body_position\", \"body_velocity\", "
                    "\"body_angular_velocity\", \"body_force\", \"body_torque\", \"contact_count\", "
                    "\"body_load_split\", \"contact_histogram\", \"body_statistics\", \"power_balance\", "
                    "found \"") +
            fluidOnly + "\"");
  }
  doc["monitors"] = {{"u", {{"type", "velocity_profile"}, {"axis", "y"}, {"component", "x"}, {"bins", 2}}}};
  expectError(doc, "/monitors/u/type: expected a DEM monitor type");
  doc["monitors"] = {{"m", {{"type", "spin"}}}};
  expectError(doc, "/monitors/m/type: expected a DEM monitor type, one of \"kinetic_energy\"");
  doc["monitors"] = {{"f", {{"type", "body_force"}, {"body", "ball"}}}, {"f_x", {{"type", "contact_count"}}}};
  expectError(doc, "/monitors/f_x: its series.csv column \"f_x\" is already /monitors/f");
  // The DEM monitors in a fluid case.
  json fluid = periodicFluidCase(10, 10, 10, 1e-7);
  fluid["monitors"] = {{"n", {{"type", "contact_count"}}}};
  expectError(
      fluid,
      "/monitors/n/type: expected a fluid monitor type (this case has no bodies), one of "
      "\"kinetic_energy\", \"total_momentum\", \"density_range\", \"max_mach\", \"velocity_profile\", "
      "\"pressure_profile\", \"wall_force\", found \"contact_count\"");
}

// ---- the shipped cases ------------------------------------------------------------------------------------

TEST(DemCaseFormat, EveryShippedDemCaseReads) {
  int good = 0, bad = 0;
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("data/cases/dem"))) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const CaseDef def = readCase(e.path());
    EXPECT_FALSE(def.bodies.empty());
    EXPECT_FALSE(def.fluid.has_value());
    ++good;
  }
  // The bad cases each fail, at read time or when run (tested in dem_run_test.cpp and by the CLI tests).
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("data/cases/dem/bad")))
    bad += e.path().extension() == ".json";
  EXPECT_GE(good, 3);  // hertz_impact, cube_on_incline, unstable_dt
  EXPECT_GE(bad, 10);
}

TEST(DemCaseFormat, DocumentedDemExampleIsTheShippedHertzImpact) {
  // The third ```json block of docs/case-format.md is data/cases/dem/hertz_impact.json without its
  // description.
  std::ifstream doc(sourcePath("docs/case-format.md"));
  ASSERT_TRUE(doc);
  std::string line, text;
  int block = 0;
  bool inBlock = false;
  while (std::getline(doc, line)) {
    if (!inBlock && line == "```json") {
      inBlock = ++block == 3;
    } else if (inBlock && line == "```") {
      break;
    } else if (inBlock) {
      text += line + "\n";
    }
  }
  ASSERT_FALSE(text.empty());
  json shipped = json::parse(readText(sourcePath("data/cases/dem/hertz_impact.json")));
  shipped.erase("description");
  EXPECT_EQ(json::parse(text), shipped);
}

}  // namespace
}  // namespace demsph::verification
