// The coupled keys of the case format (docs/case-format.md: a body's "tile", model "wall_coupling", and the
// monitors of a case with both a "fluid" and "bodies"): every key is read with its unit and default, every
// problem is an error naming the file, the JSON path, what was expected and what was found, and the reader
// refuses nothing of a coupled case that the scene builder should decide (reference/run refuses what it
// cannot run).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "cases/case_reader.hpp"
#include "cases/inspect_report.hpp"
#include "run/scene.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using namespace demsph::cases;
using nlohmann::json;

/// A periodic 10 µm box of the PEG300-like fluid (method.md §5) above a prescribed plate of 20 × 1 × 10 cubes
/// of edge 1 µm moving at 0.1 m/s along x; monitors on both sides.
json fluidOverTiledPlate() {
  return json::parse(R"({
    "name": "fluid_over_tiled_plate",
    "bodies": [
      {"name": "plate", "shape": {"type": "cube", "edge": 1e-6}, "position": [0.5e-6, 0.5e-6, 0.5e-6],
       "density": 3210, "material": {"E": 4e11, "nu": 0.2},
       "motion": {"type": "prescribed", "velocity": [0.1, 0, 0]},
       "tile": {"counts": [20, 1, 10], "pitch": [0.5e-6, 2e-6, 1e-6]}}],
    "model": {"wall_coupling": "wall_integral"},
    "fluid": {"density": 1130, "viscosity": 0.09, "eos": {"B": 1e7}, "spacing": 1e-6,
              "region": {"box": [[0, 1e-6, 0], [10e-6, 10e-6, 10e-6]]}},
    "domain": {"box": [[0, 0, 0], [10e-6, 10e-6, 10e-6]], "periodic": ["x", "z"]},
    "time": {"end": 1e-8},
    "monitors": {
      "plate_force": {"type": "body_force", "body": "plate"},
      "profile": {"type": "velocity_profile", "axis": "y", "component": "x", "bins": 5}}})");
}

/// The message of the CaseError `doc` gives contains every one of `parts` (the JSON path, the value found).
void expectError(const json& doc, const std::vector<std::string>& parts) {
  const std::string message = caseErrorOf(doc);
  for (const std::string& part : parts)
    EXPECT_TRUE(contains(message, part)) << "message: " << message << "\nexpected to contain: " << part;
}

json withTile(const json& tile) {
  json doc = fluidOverTiledPlate();
  doc["bodies"][0]["tile"] = tile;
  return doc;
}

// ---- what is read -----------------------------------------------------------------------------------------

TEST(CoupledCaseFormat, AFluidOverATiledPrescribedPlateReadsEveryKey) {
  const CaseDef def = parseInline(fluidOverTiledPlate());
  ASSERT_TRUE(def.fluid.has_value());
  ASSERT_EQ(def.bodies.size(), 1u);
  const BodyDef& plate = def.bodies[0];
  ASSERT_TRUE(plate.tile.has_value());
  // The values written in fluidOverTiledPlate(), axis by axis (x, y, z: an axis swap would show).
  EXPECT_EQ(plate.tile->counts, (std::array<int, 3>{20, 1, 10}));
  EXPECT_EQ(plate.tile->pitch, Vec3(0.5e-6, 2e-6, 1e-6));
  ASSERT_TRUE(std::holds_alternative<PrescribedMotion>(plate.motion));
  EXPECT_EQ(std::get<PrescribedMotion>(plate.motion).velocity, Vec3(0.1, 0.0, 0.0));
  EXPECT_EQ(choiceName(def.model.wallCoupling), "wall_integral");  // as written in "model"
  // Monitors are read sorted by name: "plate_force" < "profile".
  ASSERT_EQ(def.monitors.size(), 2u);
  ASSERT_TRUE(std::holds_alternative<BodyForceMonitor>(def.monitors[0].kind));
  EXPECT_EQ(std::get<BodyForceMonitor>(def.monitors[0].kind).body, "plate");  // the assembly's name
  ASSERT_TRUE(std::holds_alternative<VelocityProfileMonitor>(def.monitors[1].kind));
  const auto& profile = std::get<VelocityProfileMonitor>(def.monitors[1].kind);
  EXPECT_EQ(profile.axis, 1);       // "y"
  EXPECT_EQ(profile.component, 0);  // "x"
  EXPECT_EQ(profile.bins, 5);
}

TEST(CoupledCaseFormat, OmittedCoupledKeysTakeTheirDocumentedDefaults) {
  json doc = fluidOverTiledPlate();
  doc.erase("model");
  doc["bodies"][0].erase("tile");
  const CaseDef def = parseInline(doc);
  EXPECT_EQ(choiceName(def.model.wallCoupling),
            "virtual_particle");                 // the paper's Eq. 38, documented default
  EXPECT_FALSE(def.bodies[0].tile.has_value());  // no "tile": one body
}

TEST(CoupledCaseFormat, EveryWallCouplingOfTheRegistryIsAName) {
  // The three names of kernels::WallCouplings, written out (not taken from the registry under test).
  for (const std::string name : {"virtual_particle", "wall_integral", "dummy_particles"}) {
    json doc = fluidOverTiledPlate();
    doc["model"]["wall_coupling"] = name;
    EXPECT_EQ(choiceName(parseInline(doc).model.wallCoupling), name);
  }
}

TEST(CoupledCaseFormat, TheCouplingTorqueIsSymmetricStressUnlessTheCaseSaysMorris) {
  EXPECT_EQ(parseInline(fluidOverTiledPlate()).model.couplingTorque,
            kernels::CouplingTorque::SymmetricStress);
  for (const auto& [name, value] : {std::pair{"symmetric_stress", kernels::CouplingTorque::SymmetricStress},
                                    std::pair{"morris", kernels::CouplingTorque::Morris}}) {
    json doc = fluidOverTiledPlate();
    doc["model"]["coupling_torque"] = name;
    EXPECT_EQ(parseInline(doc).model.couplingTorque, value) << name;
  }
}

TEST(CoupledCaseFormat, AFixedBodyMayBeTiledAndATileOfOneCopyIsAllowed) {
  json doc = fluidOverTiledPlate();
  doc["bodies"][0]["motion"] = "fixed";
  doc["bodies"][0]["tile"] = {{"counts", {1, 1, 1}}, {"pitch", {1e-6, 1e-6, 1e-6}}};
  const CaseDef def = parseInline(doc);
  EXPECT_TRUE(std::holds_alternative<FixedMotion>(def.bodies[0].motion));
  EXPECT_EQ(def.bodies[0].tile->counts, (std::array<int, 3>{1, 1, 1}));  // as written
}

TEST(CoupledCaseFormat, ACaseWithAFluidAndBodiesAcceptsEveryMonitorType) {
  json doc = fluidOverTiledPlate();
  // All 11 monitor types of docs/case-format.md, fluid and DEM, written out by hand.
  doc["monitors"] = {{"e", {{"type", "kinetic_energy"}}},
                     {"p", {{"type", "total_momentum"}}},
                     {"rho", {{"type", "density_range"}}},
                     {"mach", {{"type", "max_mach"}}},
                     {"prof", {{"type", "velocity_profile"}, {"axis", "y"}, {"component", "x"}, {"bins", 3}}},
                     {"x", {{"type", "body_position"}, {"body", "plate"}}},
                     {"v", {{"type", "body_velocity"}, {"body", "plate"}}},
                     {"w", {{"type", "body_angular_velocity"}, {"body", "plate"}}},
                     {"f", {{"type", "body_force"}, {"body", "plate"}}},
                     {"t", {{"type", "body_torque"}, {"body", "plate"}}},
                     {"n", {{"type", "contact_count"}}}};
  const CaseDef def = parseInline(doc);
  EXPECT_EQ(def.monitors.size(), 11u);  // the 11 written above, none dropped
  std::vector<std::size_t> kinds;
  for (const MonitorDef& m : def.monitors) kinds.push_back(m.kind.index());
  std::sort(kinds.begin(), kinds.end());
  EXPECT_EQ(std::unique(kinds.begin(), kinds.end()) - kinds.begin(), 11);  // one of each MonitorKind
}

TEST(CoupledCaseFormat, AnUnknownMonitorTypeInACoupledCaseListsBothSets) {
  json doc = fluidOverTiledPlate();
  doc["monitors"] = {{"q", {{"type", "pressure"}}}};
  expectError(
      doc, {"/monitors/q/type: expected a monitor type, one of \"kinetic_energy\", \"total_momentum\", "
            "\"density_range\", \"max_mach\", \"velocity_profile\", \"pressure_profile\", \"body_position\", "
            "\"body_velocity\", \"body_angular_velocity\", \"body_force\", \"body_torque\", "
            "\"contact_count\", \"relative_viscosity\", \"body_load_split\", \"contact_histogram\", "
            "\"body_statistics\", \"power_balance\", found \"pressure\""});
}

TEST(CoupledCaseFormat, OneSidedCasesKeepTheirMonitorErrors) {
  // Without bodies a body monitor is refused, and without a fluid a fluid monitor (the messages of
  // dem_case_reader_test.cpp, unchanged).
  json fluidOnly = fluidOverTiledPlate();
  fluidOnly.erase("bodies");
  fluidOnly["monitors"] = {{"n", {{"type", "contact_count"}}}};
  expectError(fluidOnly, {"/monitors/n/type: expected a fluid monitor type (this case has no bodies)",
                          "found \"contact_count\""});
  json demOnly = fluidOverTiledPlate();
  for (const char* key : {"fluid", "domain"}) demOnly.erase(key);
  demOnly["monitors"] = {{"rho", {{"type", "density_range"}}}};
  expectError(demOnly, {"/monitors/rho/type: expected a DEM monitor type (this case has bodies and no "
                        "\"fluid\")",
                        "found \"density_range\""});
}

// ---- the slurry's monitors (relative_viscosity, body_load_split, contact_histogram, body_statistics,
// contact_count's "between")
// ---------------------------------------------------------------------------------

TEST(CoupledCaseFormat, TheSlurryMonitorsAreReadWithTheirKeys) {
  json doc = fluidOverTiledPlate();
  doc["monitors"] = {
      {"eta",
       {{"type", "relative_viscosity"},
        {"body", "plate"},
        {"gap", 9e-6},
        {"speed", -0.1},
        {"area", 1e-10},
        {"axis", "x"}}},
      {"load", {{"type", "body_load_split"}, {"body", "plate"}, {"axis", "y"}}},
      {"hits", {{"type", "contact_histogram"}, {"body", "plate"}, {"bins", 4}, {"range", {0.0, 2e-6}}}},
      {"grains", {{"type", "body_statistics"}, {"bodies", {"plate"}}}},
      {"nfree", {{"type", "contact_count"}, {"between", "free"}}},
      {"nall", {{"type", "contact_count"}, {"between", "all"}}}};
  const CaseDef def = parseInline(doc);
  ASSERT_EQ(def.monitors.size(), 6u);  // sorted by name: eta, grains, hits, load, nall, nfree
  const auto& eta = std::get<RelativeViscosityMonitor>(def.monitors[0].kind);
  EXPECT_EQ(eta.body, "plate");
  EXPECT_EQ(eta.gap, 9e-6);
  EXPECT_EQ(eta.speed, -0.1);
  EXPECT_EQ(eta.area, 1e-10);
  EXPECT_EQ(eta.axis, 0);
  EXPECT_EQ(std::get<BodyStatisticsMonitor>(def.monitors[1].kind).bodies, std::vector<std::string>{"plate"});
  const auto& hits = std::get<ContactHistogramMonitor>(def.monitors[2].kind);
  EXPECT_EQ(hits.bins, 4);
  EXPECT_EQ(hits.range[1], 2e-6);
  EXPECT_EQ(std::get<BodyLoadSplitMonitor>(def.monitors[3].kind).axis, 1);
  EXPECT_EQ(std::get<ContactCountMonitor>(def.monitors[4].kind).between, ContactsBetween::All);
  EXPECT_EQ(std::get<ContactCountMonitor>(def.monitors[5].kind).between, ContactsBetween::Free);
  EXPECT_EQ(monitorColumns(def.monitors[3]), (std::vector<std::string>{"load_contact", "load_fluid"}));
  const std::vector<std::string> stats = monitorColumns(def.monitors[1]);
  ASSERT_EQ(stats.size(), 12u);
  EXPECT_EQ(stats[0], "grains_v_mean_x");
  EXPECT_EQ(stats[5], "grains_v_std_z");
  EXPECT_EQ(stats[11], "grains_w_std_z");
  EXPECT_EQ(monitorColumns(def.monitors[2]), std::vector<std::string>{"hits"});  // the count
}

TEST(CoupledCaseErrors, TheSlurryMonitorKeysAreChecked) {
  const json eta = {{"type", "relative_viscosity"},
                    {"body", "plate"},
                    {"gap", 9e-6},
                    {"speed", 0.1},
                    {"area", 1e-10},
                    {"axis", "x"}};
  auto with = [&](const json& monitor) {
    json doc = fluidOverTiledPlate();
    doc["monitors"] = {{"m", monitor}};
    return doc;
  };
  auto set = [](json m, const char* key, const json& value) {
    m[key] = value;
    return m;
  };
  expectError(with(set(eta, "gap", 0)),
              {"inline.json: /monitors/m/gap: expected a positive finite number, found 0"});
  expectError(with(set(eta, "speed", 0)),
              {"/monitors/m/speed: expected a non-zero speed [m/s] below the speed of light", "found 0"});
  expectError(with(set(eta, "speed", 3e8)),
              {"/monitors/m/speed: expected a non-zero speed", "found 300000000"});
  expectError(with(set(eta, "area", -1)), {"/monitors/m/area: expected a positive finite number, found -1"});
  expectError(with(set(eta, "axis", "w")), {"/monitors/m/axis: expected", "found \"w\""});
  expectError(with(set(eta, "body", "plat")),
              {"/monitors/m/body: expected the name of a body, one of \"plate\", found \"plat\""});
  json noArea = eta;
  noArea.erase("area");
  expectError(with(noArea), {"/monitors/m/area: missing (required key)"});
  // A DEM case has no η: relative_viscosity is refused there, and not listed among its types.
  json demOnly = with(eta);
  for (const char* key : {"fluid", "domain"}) demOnly.erase(key);
  expectError(demOnly, {"/monitors/m/type: expected a DEM monitor type (\"relative_viscosity\" needs a "
                        "fluid: a coupled case), one of \"kinetic_energy\"",
                        "\"body_statistics\", \"power_balance\", found \"relative_viscosity\""});

  const json load = {{"type", "body_load_split"}, {"body", "plate"}, {"axis", "y"}};
  expectError(with(set(load, "axis", 1)), {"/monitors/m/axis: expected", "found 1"});
  json noAxis = load;
  noAxis.erase("axis");
  expectError(with(noAxis), {"/monitors/m/axis: missing (required key)"});

  const json hist = {{"type", "contact_histogram"}, {"body", "plate"}, {"bins", 4}, {"range", {0.0, 1e-6}}};
  expectError(with(set(hist, "bins", 0)), {"/monitors/m/bins: expected an integer", "found 0"});
  expectError(with(set(hist, "range", {1e-6, 1e-6})),
              {"/monitors/m/range: expected [lo, hi] with hi > lo [N], found [1e-06,1e-06]"});
  expectError(with(set(hist, "range", 5)), {"/monitors/m/range: expected [lo, hi] of the normal force [N]"});
  json noRange = hist;
  noRange.erase("range");
  expectError(with(noRange), {"/monitors/m/range: missing (required key)"});

  const json stats = {{"type", "body_statistics"}, {"bodies", {"plate"}}};
  expectError(with(set(stats, "bodies", json::array())),
              {"/monitors/m/bodies: expected a non-empty array of body names", "found []"});
  expectError(with(set(stats, "bodies", "grain_")),
              {"/monitors/m/bodies: expected a non-empty array of body names", "found \"grain_\""});
  expectError(with(set(stats, "bodies", {"plate", "grain"})),
              {"/monitors/m/bodies/1: expected the name of a body, one of \"plate\", found \"grain\""});
  expectError(with(set(stats, "bodies", {"plate", "plate"})),
              {"/monitors/m/bodies/1: expected a body not already in the list, found \"plate\""});

  expectError(with({{"type", "contact_count"}, {"between", "grains"}}),
              {"/monitors/m/between: expected \"all\" (every contact) or \"free\" (between two free "
               "bodies), found \"grains\""});
}

TEST(CoupledCaseFormat, InspectReportsTheTileOfATiledBody) {
  const json report = inspectReport(parseInline(fluidOverTiledPlate()));
  ASSERT_EQ(report["bodies"].size(), 1u);
  const json& plate = report["bodies"][0];
  EXPECT_EQ(plate["tile"]["counts"], json({20, 1, 10}));        // as written
  EXPECT_EQ(plate["tile"]["copies"].get<std::int64_t>(), 200);  // 20 × 1 × 10
  EXPECT_EQ(plate["tile"]["pitch"], json({0.5e-6, 2e-6, 1e-6}));
  // The mass properties are of one copy: a cube of edge 1 µm, volume 1e-18 m³ (to round-off of the
  // divergence-theorem sum, 1e-12 relative).
  EXPECT_NEAR(plate["volume"].get<double>(), 1e-18, 1e-30);
}

TEST(CoupledCaseFormat, DocumentedCoupledExampleReads) {
  // The fourth ```json block of docs/case-format.md ("A coupled case").
  std::ifstream doc(sourcePath("docs/case-format.md"));
  ASSERT_TRUE(doc);
  std::string line, text;
  int block = 0;
  bool inBlock = false;
  while (std::getline(doc, line)) {
    if (!inBlock && line == "```json") {
      inBlock = ++block == 4;
    } else if (inBlock && line == "```") {
      break;
    } else if (inBlock) {
      text += line + "\n";
    }
  }
  ASSERT_FALSE(text.empty());
  const CaseDef def = parseInline(json::parse(text));
  ASSERT_EQ(def.bodies.size(), 1u);
  ASSERT_TRUE(def.bodies[0].tile.has_value());
  EXPECT_EQ(def.bodies[0].tile->counts, (std::array<int, 3>{10, 1, 10}));  // as the page writes it
  EXPECT_EQ(choiceName(def.model.wallCoupling), "wall_integral");          // as the page writes it
  EXPECT_TRUE(def.fluid.has_value());
}

// ---- what is refused --------------------------------------------------------------------------------------

TEST(CoupledCaseErrors, ATileOnAFreeBodyIsRefused) {
  json byDefault = fluidOverTiledPlate();
  byDefault["bodies"][0].erase("motion");
  expectError(byDefault,
              {"inline.json: /bodies/0/tile: a tiled body is a rigid assembly of copies and cannot "
               "be free: give \"motion\": \"fixed\" or {\"type\": \"prescribed\", ...}",
               "found \"motion\": \"free\" (the default)"});
  json explicitly = fluidOverTiledPlate();
  explicitly["bodies"][0]["motion"] = "free";
  const std::string message = caseErrorOf(explicitly);
  EXPECT_TRUE(contains(message, "/bodies/0/tile: a tiled body")) << message;
  EXPECT_TRUE(contains(message, "found \"motion\": \"free\"")) << message;
  EXPECT_FALSE(contains(message, "(the default)")) << message;  // the file said "free"
}

TEST(CoupledCaseErrors, ACountOfZeroIsRefused) {
  expectError(withTile({{"counts", {20, 0, 10}}, {"pitch", {1e-6, 1e-6, 1e-6}}}),
              {"inline.json: /bodies/0/tile/counts/1: expected an integer in 1 .. 1000000", "found 0"});
}

TEST(CoupledCaseErrors, ANonIntegerCountIsRefused) {
  expectError(withTile({{"counts", {20, 1, 2.5}}, {"pitch", {1e-6, 1e-6, 1e-6}}}),
              {"/bodies/0/tile/counts/2: expected an integer in 1 .. 1000000", "found 2.5"});
  // 2.0 is not an integer either (the reader's rule for every integer key).
  expectError(withTile({{"counts", {2.0, 1, 1}}, {"pitch", {1e-6, 1e-6, 1e-6}}}),
              {"/bodies/0/tile/counts/0: expected an integer", "found 2.0"});
}

TEST(CoupledCaseErrors, CountsMustBeThreeIntegers) {
  expectError(withTile({{"counts", {20, 10}}, {"pitch", {1e-6, 1e-6, 1e-6}}}),
              {"/bodies/0/tile/counts: expected an array of 3 copy counts [nx,ny,nz]", "found [20,10]"});
  expectError(withTile({{"pitch", {1e-6, 1e-6, 1e-6}}}), {"/bodies/0/tile/counts: missing (required key)"});
}

TEST(CoupledCaseErrors, MoreThanAMillionCopiesAreRefused) {
  // 2000 × 1 × 501 = 1 002 000 > 1 000 000, each count within the per-axis limit.
  expectError(withTile({{"counts", {2000, 1, 501}}, {"pitch", {1e-6, 1e-6, 1e-6}}}),
              {"/bodies/0/tile/counts: expected at most 1000000 copies in all, found [2000,1,501]",
               "= 1002000 copies"});
}

TEST(CoupledCaseErrors, ANegativePitchIsRefused) {
  expectError(withTile({{"counts", {20, 1, 10}}, {"pitch", {1e-6, -2e-6, 1e-6}}}),
              {"inline.json: /bodies/0/tile/pitch/1: expected a pitch > 0 [m] along y", "found -2e-06"});
  expectError(withTile({{"counts", {20, 1, 10}}, {"pitch", {0, 1e-6, 1e-6}}}),
              {"/bodies/0/tile/pitch/0: expected a pitch > 0 [m] along x", "found 0"});
}

TEST(CoupledCaseErrors, AMissingPitchIsRefused) {
  expectError(withTile({{"counts", {20, 1, 10}}}),
              {"inline.json: /bodies/0/tile/pitch: missing (required key)"});
  expectError(withTile({{"counts", {20, 1, 10}}, {"pitch", 1e-6}}),
              {"/bodies/0/tile/pitch: expected an array of 3 offsets [px,py,pz]", "found 1e-06"});
}

TEST(CoupledCaseErrors, AnUnknownKeyInATileIsRefused) {
  expectError(
      withTile({{"counts", {20, 1, 10}}, {"pitch", {1e-6, 1e-6, 1e-6}}, {"spacing", 1e-6}}),
      {"inline.json: /bodies/0/tile/spacing: unknown key; allowed keys here are \"counts\", \"pitch\""});
  expectError(withTile(json::array({20, 1, 10})),
              {"/bodies/0/tile: expected a tile object", "found [20,1,10]"});
}

TEST(CoupledCaseErrors, AnUnknownWallCouplingListsTheAllowedNames) {
  json doc = fluidOverTiledPlate();
  doc["model"]["wall_coupling"] = "boundary_particles";
  expectError(doc,
              {"inline.json: /model/wall_coupling: expected one of \"virtual_particle\", \"wall_integral\", "
               "\"dummy_particles\", found \"boundary_particles\""});
}

TEST(CoupledCaseErrors, AnUnknownCouplingTorqueListsTheAllowedNames) {
  json doc = fluidOverTiledPlate();
  doc["model"]["coupling_torque"] = "symmetric";
  expectError(doc, {"inline.json: /model/coupling_torque: expected one of \"symmetric_stress\", \"morris\", "
                    "found \"symmetric\""});
  doc["model"]["coupling_torque"] = 1;
  expectError(doc, {"inline.json: /model/coupling_torque: expected a string"});
}

TEST(CoupledCaseErrors, ShippedBadCasesFailWithTheirFileAndPath) {
  // The files of data/cases/coupled/bad: each fails at read time with its own message.
  const struct {
    const char* file;
    const char* message;
  } cases[] = {
      {"tile_on_free_body.json",
       "tile_on_free_body.json: /bodies/0/tile: a tiled body is a rigid assembly of copies and cannot be "
       "free"},
      {"unknown_wall_coupling.json",
       "unknown_wall_coupling.json: /model/wall_coupling: expected one of \"virtual_particle\", "
       "\"wall_integral\", \"dummy_particles\", found \"mirror\""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    try {
      readCase(sourcePath(std::string("data/cases/coupled/bad/") + c.file));
      ADD_FAILURE() << "expected a CaseError";
    } catch (const CaseError& e) {
      EXPECT_TRUE(contains(e.what(), c.message)) << e.what();
    }
  }
}

// ---- fluid.initial_density
// ---------------------------------------------------------------------------------

// "hydrostatic": every particle starts at the density in balance with gravity below the fluid region's upper
// face, ρ = ρ0 exp(ρ0 g d / B) for the Tait χ = 1 fluid of buoyancy_cube.json (dp/dd = ρ g; the EOS-level
// derivation is checked in eos_test). The closed form here is independent of the EOS code; tolerance 1e-12
// relative (a few roundings of exp and the depth). The bottom layer (d = 19.5 µm, g = 1e6) is 0.22 % above
// ρ0.
TEST(CoupledCaseFormat, HydrostaticInitialDensityFollowsTheColumn) {
  const std::filesystem::path file = sourcePath("data/cases/paper/buoyancy_cube.json");
  const CaseDef def = readCase(file);
  ASSERT_EQ(def.fluid->initialDensity, InitialDensity::Hydrostatic);
  ASSERT_EQ(def.gravity, Vec3(0.0, -1e6, 0.0));
  const demsph::run::CoupledScene scene = demsph::run::buildCoupledScene(def);
  const auto& st = scene.fluid.initial;
  const double rho0 = 1130.0, g = 1e6, B = 1e7, top = 20e-6;
  ASSERT_EQ(st.size(), 1936u);  // 10 × 20 × 10 sites less the 64 inside the cube
  double rhoMax = 0.0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double expected = rho0 * std::exp(rho0 * g * (top - st.x[i].y()) / B);
    ASSERT_NEAR(st.rho[i] / expected, 1.0, 1e-12) << "particle " << i << " at y = " << st.x[i].y();
    rhoMax = std::max(rhoMax, double(st.rho[i]));
  }
  EXPECT_NEAR(rhoMax / rho0, std::exp(rho0 * g * 19.5e-6 / B), 1e-12);
  // "uniform" (the default): ρ0 everywhere.
  json doc = json::parse(std::ifstream(file));
  doc["fluid"]["initial_density"] = "uniform";
  const demsph::run::CoupledScene flat =
      demsph::run::buildCoupledScene(parseCase(doc, file.string(), file.parent_path()));
  for (std::size_t i = 0; i < flat.fluid.initial.size(); ++i) ASSERT_EQ(flat.fluid.initial.rho[i], rho0);
}

TEST(CoupledCaseErrors, HydrostaticInitialDensityNeedsGravityAlongOneClosedAxis) {
  json doc = json::parse(std::ifstream(sourcePath("data/cases/paper/buoyancy_cube.json")));
  json bad = doc;
  bad["gravity"] = {0.0, 0.0, 0.0};
  expectError(bad,
              {"/fluid/initial_density", "needs gravity along exactly one axis", "/gravity is [0, 0, 0]"});
  bad = doc;
  bad["gravity"] = {1.0, -1e7, 0.0};
  expectError(bad, {"/fluid/initial_density", "exactly one axis"});
  bad = doc;
  bad["gravity"] = {-1e7, 0.0, 0.0};
  expectError(bad, {"/fluid/initial_density", "the gravity axis x closed", "periodic along it"});
  bad = doc;
  bad["fluid"]["initial_density"] = "settled";
  expectError(bad, {"/fluid/initial_density", "expected one of \"uniform\", \"hydrostatic\"", "\"settled\""});
}

}  // namespace
// ---- a monitor's reference value --------------------------------------------------------------------------

TEST(CoupledCaseFormat, AMonitorReferenceIsReadWithItsSource) {
  json doc = fluidOverTiledPlate();
  doc["monitors"]["plate_force"]["reference"] = {{"value", {9e-6, 0, 0}}, {"source", "eta A V / s"}};
  doc["monitors"]["profile"]["reference"] = {{"value", {0.1, 0.2, 0.3, 0.4, 0.5}}, {"source", "linear"}};
  const CaseDef def = parseCase(doc, "case.json", ".");
  for (const MonitorDef& m : def.monitors) {
    ASSERT_TRUE(m.reference.has_value()) << m.name;
    if (m.name == "plate_force") {
      EXPECT_EQ(m.reference->value, (std::vector<double>{9e-6, 0, 0}));  // as written
      EXPECT_EQ(m.reference->source, "eta A V / s");
    } else {
      EXPECT_EQ(m.reference->value.size(), 5u);  // one per bin
    }
  }
}

TEST(CoupledCaseErrors, AReferenceNeedsOneNumberPerColumnAndASource) {
  json doc = fluidOverTiledPlate();
  doc["monitors"]["plate_force"]["reference"] = {{"value", 9e-6}, {"source", "eta A V / s"}};
  expectError(doc, {"/monitors/plate_force/reference/value", "an array of 3 numbers"});
  doc["monitors"]["plate_force"]["reference"] = {{"value", {9e-6, 0, 0}}};
  expectError(doc, {"/monitors/plate_force/reference/source", "missing"});
  doc["monitors"]["plate_force"]["reference"] = {{"value", {9e-6, 0, 0}}, {"source", "x"}, {"tolerance", 1}};
  expectError(doc, {"/monitors/plate_force/reference/tolerance", "unknown key"});
}

// ---- the shipped paper cases
// -------------------------------------------------------------------------------

TEST(CoupledCaseFormat, EveryPaperCaseReadsAndBuildsItsScene) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("data/cases/paper"))) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const CaseDef def = readCase(e.path());
    const demsph::run::CoupledScene scene = demsph::run::buildCoupledScene(def);
    const std::string name = e.path().stem().string();
    const double l = def.fluid->spacing;
    if (name.starts_with("couette_")) {
      // The plates lie outside the fluid region, their faces l/2 from the first layer: nothing is removed.
      EXPECT_EQ(scene.removedParticles, 0u);
    } else {
      // A grain inside the fluid: the lattice sites inside it or within l/2 of it are removed; their number
      // lies between the sites inside the grain's insphere and those inside its circumsphere grown by l/2
      // (volume / l³ of each, within the lattice's ±20 % at these sizes).
      double rIn = 0.0, rOut = 0.0;
      for (const BodyDef& b : def.bodies) {
        if (b.tile) continue;
        const auto shape = buildShape(b.shape, b.name);
        rOut = shape.boundingRadius();
        rIn = rOut;
        for (const auto& f : shape.faces()) rIn = std::min(rIn, -f.plane.signedDistance(shape.centroid()));
      }
      const double vIn = 4.0 / 3.0 * 3.14159265358979 * std::pow(rIn, 3) / (l * l * l);
      const double vOut = 4.0 / 3.0 * 3.14159265358979 * std::pow(rOut + 0.5 * l, 3) / (l * l * l);
      EXPECT_GE(double(scene.removedParticles), 0.8 * vIn);
      EXPECT_LE(double(scene.removedParticles), 1.2 * vOut);
    }
    ++count;
  }
  EXPECT_GE(count, 9);  // five Couette cases, two icosahedra, buoyancy, settling
}

// ---- the Stokes suite's keys: a pressure profile, and a mean pressure gradient that carries the weight
// ------

/// A free grain in a fully periodic box under gravity, with the mean pressure gradient (settling_grain.json's
/// set-up, smaller).
json settlingGrain() {
  return json::parse(R"({
    "name": "settling",
    "bodies": [{"name": "grain", "shape": {"type": "cube", "edge": 2e-6}, "position": [5e-6, 5e-6, 5e-6],
                "density": 3210, "material": {"E": 4e11, "nu": 0.2}}],
    "model": {"wall_coupling": "dummy_particles"},
    "fluid": {"density": 1130, "viscosity": 0.09, "eos": {"B": 1e7}, "spacing": 1e-6,
              "region": {"box": [[0, 0, 0], [10e-6, 10e-6, 10e-6]]}},
    "domain": {"box": [[0, 0, 0], [10e-6, 10e-6, 10e-6]], "periodic": ["x", "y", "z"],
               "mean_pressure_gradient": "weight"},
    "gravity": [0, -1e6, 0],
    "time": {"end": 1e-8},
    "monitors": {"p": {"type": "pressure_profile", "axis": "y", "bins": 5, "range": [0, 10e-6]}}})");
}

TEST(CoupledCaseFormat, APressureProfileAndAMeanPressureGradientAreRead) {
  const CaseDef def = parseInline(settlingGrain());
  ASSERT_TRUE(def.domain.has_value());
  EXPECT_TRUE(def.domain->meanPressureGradientCarriesWeight);
  ASSERT_EQ(def.monitors.size(), 1u);
  const auto* p = std::get_if<PressureProfileMonitor>(&def.monitors[0].kind);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->axis, 1);
  EXPECT_EQ(p->bins, 5);
  EXPECT_EQ(monitorColumns(def.monitors[0]), (std::vector<std::string>{"p_0", "p_1", "p_2", "p_3", "p_4"}));
  json doc = fluidOverTiledPlate();  // absent: no gradient
  EXPECT_FALSE(parseInline(doc).domain->meanPressureGradientCarriesWeight);
}

TEST(CoupledCaseErrors, AMeanPressureGradientNeedsWhatItBalances) {
  json doc = settlingGrain();
  doc["domain"]["mean_pressure_gradient"] = "yes";
  expectError(doc, {"inline.json: /domain/mean_pressure_gradient: expected \"weight\"", "found \"yes\""});
  doc = settlingGrain();
  doc.erase("gravity");
  expectError(doc, {"/domain/mean_pressure_gradient:", "this case has none"});
  doc = settlingGrain();
  doc["domain"]["periodic"] = {"x", "z"};
  expectError(doc, {"/domain/mean_pressure_gradient:", "gravity acts along y, which is not periodic"});
  doc = settlingGrain();
  doc["bodies"][0]["motion"] = "fixed";
  expectError(doc, {"/domain/mean_pressure_gradient:", "body \"grain\" is fixed"});
  doc = settlingGrain();
  doc["monitors"]["p"].erase("axis");
  expectError(doc, {"/monitors/p"});
  doc = settlingGrain();
  doc["monitors"]["p"]["component"] = "x";  // a pressure has no component
  expectError(doc, {"/monitors/p", "component"});
}

}  // namespace demsph::verification
