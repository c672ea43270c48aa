// The fluid sections of the case format (docs/case-format.md, "model" to "monitors"): every key is read
// with its unit and default, and every problem is an error naming the JSON path, what was expected and what
// was found.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cases/case_reader.hpp"
#include "cases/inspect_report.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using namespace demsph::cases;
using nlohmann::json;

json base() {
  return periodicFluidCase(10, 10, 10, 1e-7);
}

/// The error of `doc`, which must contain `part`.
void expectError(const json& doc, const std::string& part) {
  const std::string message = caseErrorOf(doc);
  EXPECT_TRUE(contains(message, part)) << "message: " << message << "\nexpected to contain: " << part;
}

// ---- what is read -----------------------------------------------------------------------------------------

TEST(FluidCaseFormat, MinimalFluidCaseGetsTheDocumentedDefaults) {
  const CaseDef def = parseInline(base());
  EXPECT_TRUE(def.bodies.empty());  // "bodies" may be absent
  EXPECT_EQ(choiceName(def.model.kernel), "cubic_spline");
  EXPECT_EQ(choiceName(def.model.eos), "tait");
  EXPECT_EQ(choiceName(def.model.viscosity), "morris");
  EXPECT_EQ(choiceName(def.model.scalar), "double");
  ASSERT_TRUE(def.fluid.has_value());
  const FluidDef& f = *def.fluid;
  EXPECT_EQ(f.density, 1130.0);
  EXPECT_EQ(f.viscosity.value(), 0.09);
  EXPECT_EQ(f.eos.B, 1e7);
  EXPECT_EQ(f.eos.chi, 1.0);  // the paper's χ = 1
  EXPECT_EQ(f.spacing, 1e-6);
  EXPECT_EQ(f.hRatio, 1.5);
  EXPECT_FALSE(f.artificialViscosity.has_value());
  ASSERT_TRUE(std::holds_alternative<UniformVelocity>(f.initialVelocity));  // at rest
  EXPECT_EQ(std::get<UniformVelocity>(f.initialVelocity).value, Vec3::Zero());
  EXPECT_EQ(def.gravity, Vec3::Zero());
  ASSERT_TRUE(def.time.has_value());
  EXPECT_EQ(def.time->end, 1e-7);
  EXPECT_FALSE(def.time->dt.has_value());
  EXPECT_EQ(def.time->safetyFactor, 1.0);
  EXPECT_FALSE(def.time->allowUnstableDt);
  EXPECT_TRUE(def.output.vtk);
  EXPECT_TRUE(def.monitors.empty());

  json noOutput = base();
  noOutput.erase("output");
  EXPECT_EQ(parseInline(noOutput).output.interval, 1e-7 / 100);  // end / 100
}

TEST(FluidCaseFormat, EveryKeyIsRead) {
  json doc = base();
  doc["model"] = {{"kernel", "wendland_c2"},
                  {"eos", "linear"},
                  {"viscosity", "artificial_liggghts"},
                  {"scalar", "float"}};
  doc["fluid"].erase("viscosity");
  doc["fluid"]["eos"] = {{"sound_speed", 50.0}, {"chi", 7.0}};
  doc["fluid"]["h_ratio"] = 1.2;
  doc["fluid"]["artificial_viscosity"] = {{"alpha", 0.5}, {"beta", 0.25}, {"eta_art", 1e-14}};
  doc["fluid"]["region"]["box"] = {{0.0, 0.0, 0.0}, {10e-6, 5e-6, 10e-6}};
  doc["fluid"]["initial_velocity"] = {
      {"type", "shear_wave"}, {"amplitude", 2.0}, {"component", "z"}, {"axis", "x"}, {"wavelength", 5e-6}};
  doc["domain"]["periodic"] = {"z", "x"};
  doc["gravity"] = {0.0, -9.81, 1.0};
  doc["time"] = {{"end", 2e-7}, {"dt", 1e-9}, {"allow_unstable_dt", true}};
  doc["output"] = {{"interval", 5e-8}, {"vtk", false}};
  doc["monitors"] = {{"e", {{"type", "kinetic_energy"}, {"window", 0.5}}},
                     {"p", {{"type", "total_momentum"}}},
                     {"rho", {{"type", "density_range"}}},
                     {"ma", {{"type", "max_mach"}}},
                     {"u", {{"type", "velocity_profile"}, {"axis", "y"}, {"component", "x"}, {"bins", 3}}}};
  const CaseDef def = parseInline(doc);
  EXPECT_EQ(choiceName(def.model.kernel), "wendland_c2");
  EXPECT_EQ(choiceName(def.model.eos), "linear");
  EXPECT_EQ(choiceName(def.model.viscosity), "artificial_liggghts");
  EXPECT_EQ(choiceName(def.model.scalar), "float");
  const FluidDef& f = *def.fluid;
  EXPECT_FALSE(f.viscosity.has_value());
  EXPECT_TRUE(f.eos.fromSoundSpeed);
  EXPECT_EQ(f.eos.chi, 7.0);
  EXPECT_DOUBLE_EQ(f.eos.B, 1130.0 * 50.0 * 50.0 / 7.0);  // c² = χ B / ρ0 (Eq. 17)
  EXPECT_EQ(f.hRatio, 1.2);
  ASSERT_TRUE(f.artificialViscosity.has_value());
  EXPECT_EQ(f.artificialViscosity->alpha, 0.5);
  EXPECT_EQ(f.artificialViscosity->beta, 0.25);
  EXPECT_EQ(f.artificialViscosity->etaArt.value(), 1e-14);
  EXPECT_EQ(f.region.hi, Vec3(10e-6, 5e-6, 10e-6));
  const auto& wave = std::get<ShearWaveVelocity>(f.initialVelocity);
  EXPECT_EQ(wave.amplitude, 2.0);
  EXPECT_EQ(wave.component, 2);
  EXPECT_EQ(wave.axis, 0);
  EXPECT_EQ(wave.wavelength, 5e-6);
  EXPECT_EQ(def.domain->periodic, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(def.gravity, Vec3(0.0, -9.81, 1.0));
  EXPECT_EQ(def.time->end, 2e-7);
  EXPECT_EQ(def.time->dt.value(), 1e-9);
  EXPECT_TRUE(def.time->allowUnstableDt);
  EXPECT_EQ(def.output.interval, 5e-8);
  EXPECT_FALSE(def.output.vtk);
  // Monitors come in the order of their names (a JSON object is read sorted by key).
  ASSERT_EQ(def.monitors.size(), 5u);
  EXPECT_EQ(def.monitors[0].name, "e");
  EXPECT_EQ(def.monitors[0].window, 0.5);
  EXPECT_TRUE(std::holds_alternative<KineticEnergyMonitor>(def.monitors[0].kind));
  EXPECT_EQ(def.monitors[1].name, "ma");
  EXPECT_TRUE(std::holds_alternative<MaxMachMonitor>(def.monitors[1].kind));
  EXPECT_EQ(def.monitors[1].window, 0.2);  // default
  EXPECT_TRUE(std::holds_alternative<TotalMomentumMonitor>(def.monitors[2].kind));
  EXPECT_TRUE(std::holds_alternative<DensityRangeMonitor>(def.monitors[3].kind));
  const auto& profile = std::get<VelocityProfileMonitor>(def.monitors[4].kind);
  EXPECT_EQ(profile.axis, 1);
  EXPECT_EQ(profile.component, 0);
  EXPECT_EQ(profile.bins, 3);
  EXPECT_EQ(monitorColumns(def.monitors[0]), std::vector<std::string>{"e"});
  EXPECT_EQ(monitorColumns(def.monitors[2]), (std::vector<std::string>{"p_x", "p_y", "p_z"}));
  EXPECT_EQ(monitorColumns(def.monitors[3]), (std::vector<std::string>{"rho_min", "rho_max"}));
  EXPECT_EQ(monitorColumns(def.monitors[4]), (std::vector<std::string>{"u_0", "u_1", "u_2"}));
}

TEST(FluidCaseFormat, ShearWaveWavelengthDefaultsToTheDomainLengthAndLinearShearOriginToItsCentre) {
  json doc = base();
  doc["domain"]["box"] = {{0.0, -2e-6, 0.0}, {10e-6, 10e-6, 10e-6}};
  doc["domain"]["periodic"] = {"x", "z"};
  doc["fluid"]["initial_velocity"] = {
      {"type", "shear_wave"}, {"amplitude", 1.0}, {"component", "x"}, {"axis", "y"}};
  EXPECT_EQ(std::get<ShearWaveVelocity>(parseInline(doc).fluid->initialVelocity).wavelength, 12e-6);
  doc["fluid"]["initial_velocity"] = {
      {"type", "linear_shear"}, {"rate", 1e5}, {"component", "x"}, {"axis", "y"}};
  const auto shear = std::get<LinearShearVelocity>(parseInline(doc).fluid->initialVelocity);
  EXPECT_EQ(shear.rate, 1e5);
  EXPECT_DOUBLE_EQ(shear.origin, 4e-6);  // (−2 + 10)/2 µm
  doc["fluid"]["initial_velocity"]["origin"] = -2e-6;
  EXPECT_EQ(std::get<LinearShearVelocity>(parseInline(doc).fluid->initialVelocity).origin, -2e-6);
  doc["fluid"]["initial_velocity"] = {{"type", "uniform"}, {"value", {1.0, 2.0, 3.0}}};
  EXPECT_EQ(std::get<UniformVelocity>(parseInline(doc).fluid->initialVelocity).value, Vec3(1, 2, 3));
}

TEST(FluidCaseFormat, EveryRegistryNameIsAcceptedOnItsAxis) {
  auto check = [](const char* key, auto list) {
    using List = decltype(list);
    for (std::string_view name : kernels::names<List>()) {
      json doc = base();
      doc["model"][key] = std::string(name);
      if (name == "artificial_liggghts") {
        doc["fluid"].erase("viscosity");
        doc["fluid"]["artificial_viscosity"] = {{"alpha", 1.0}};
      }
      if (name == "quintic_spline") {  // support 3h: a periodic box of 3 supports is 13.5 l
        doc = periodicFluidCase(14, 14, 14, 1e-7);
        doc["model"][key] = std::string(name);
      }
      const ModelDef model = parseInline(doc).model;
      const std::string_view got = std::string_view(key) == "kernel"      ? choiceName(model.kernel)
                                   : std::string_view(key) == "eos"       ? choiceName(model.eos)
                                   : std::string_view(key) == "viscosity" ? choiceName(model.viscosity)
                                                                          : choiceName(model.scalar);
      EXPECT_EQ(got, name) << key;
    }
  };
  check("kernel", kernels::SmoothingKernels{});
  check("eos", kernels::EquationsOfState{});
  check("viscosity", kernels::Viscosities{});
  check("scalar", kernels::Scalars{});
}

TEST(FluidCaseFormat, InspectStillReportsTheBodiesOfAFluidCase) {
  const CaseDef withBody = readCase(sourcePath("data/cases/sph/fluid_with_body.json"));
  ASSERT_EQ(withBody.bodies.size(), 1u);
  const auto report = inspectReport(withBody);
  EXPECT_EQ(report["bodies"][0]["name"], "cube");
  EXPECT_DOUBLE_EQ(report["bodies"][0]["volume"].get<double>(), 8e-18);
  const auto fluidOnly = inspectReport(readCase(sourcePath("data/cases/sph/shear_wave.json")));
  EXPECT_TRUE(fluidOnly["bodies"].empty());
  EXPECT_TRUE(fluidOnly["contacts"].empty());
}

TEST(FluidCaseFormat, EveryShippedFluidCaseReadsAndEveryBadOneFails) {
  int good = 0, bad = 0;
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("data/cases/sph"))) {
    if (e.path().extension() != ".json") continue;
    const bool isBad = e.path().filename().string().starts_with("bad_");
    SCOPED_TRACE(e.path().string());
    if (isBad) {
      EXPECT_THROW(readCase(e.path()), CaseError);
      ++bad;
    } else {
      EXPECT_NO_THROW(readCase(e.path()));
      ++good;
    }
  }
  EXPECT_GE(good, 5);  // shear_wave, unstable_dt, refused_dt, fast_flow, fluid_with_body
  EXPECT_GE(bad, 1);
}

TEST(FluidCaseFormat, DocumentedFluidExampleIsTheShippedShearWave) {
  // The second ```json block of docs/case-format.md is data/cases/sph/shear_wave.json without its
  // description.
  std::ifstream doc(sourcePath("docs/case-format.md"));
  ASSERT_TRUE(doc);
  std::string line, text;
  int block = 0;
  bool inBlock = false;
  while (std::getline(doc, line)) {
    if (!inBlock && line == "```json") {
      inBlock = ++block == 2;
    } else if (inBlock && line == "```") {
      break;
    } else if (inBlock) {
      text += line + "\n";
    }
  }
  ASSERT_FALSE(text.empty());
  json shipped = json::parse(readText(sourcePath("data/cases/sph/shear_wave.json")));
  shipped.erase("description");
  EXPECT_EQ(json::parse(text), shipped);
}

// ---- errors: path, expected, found ------------------------------------------------------------------------

TEST(FluidCaseErrors, UnknownKeysNameTheirPathAndTheAllowedKeys) {
  json doc = base();
  doc["fluid"]["colour"] = "blue";
  expectError(
      doc,
      "inline.json: /fluid/colour: unknown key; allowed keys here are \"density\", \"viscosity\", "
      "\"eos\", \"spacing\", \"h_ratio\", \"artificial_viscosity\", \"region\", \"initial_velocity\"");
  doc = base();
  doc["walls"] = json::array();
  expectError(
      doc,
      "inline.json: /walls: unknown key; allowed keys here are \"name\", \"description\", \"bodies\", "
      "\"model\", \"dem\", \"fluid\", \"domain\", \"gravity\", \"time\", \"output\", \"monitors\"");
  for (const char* section : {"model", "domain", "time", "output"}) {
    doc = base();
    doc[section]["extra"] = 1;
    expectError(doc, std::string("inline.json: /") + section + "/extra: unknown key");
  }
  doc = base();
  doc["fluid"]["eos"]["gamma"] = 7;
  expectError(doc, "/fluid/eos/gamma: unknown key; allowed keys here are \"B\", \"sound_speed\", \"chi\"");
}

TEST(FluidCaseErrors, ModelNamesOutsideTheRegistryListTheRegistry) {
  json doc = base();
  doc["model"]["kernel"] = "gaussian";
  expectError(doc,
              "inline.json: /model/kernel: expected one of \"cubic_spline\", \"quintic_spline\", "
              "\"wendland_c2\", found \"gaussian\"");
  doc = base();
  doc["model"]["eos"] = "stiffened";
  expectError(doc, "/model/eos: expected one of \"tait\", \"linear\", found \"stiffened\"");
  doc = base();
  doc["model"]["viscosity"] = "sps";
  expectError(doc, "/model/viscosity: expected one of \"morris\", \"artificial_liggghts\", found \"sps\"");
  doc = base();
  doc["model"]["scalar"] = "half";
  expectError(doc, "/model/scalar: expected one of \"double\", \"float\", found \"half\"");
  doc = base();
  doc["model"]["scalar"] = 64;
  expectError(doc, "/model/scalar: expected a string, found 64");
}

TEST(FluidCaseErrors, RequiredKeysAreNamed) {
  json doc = base();
  doc["fluid"].erase("density");
  expectError(doc, "inline.json: /fluid/density: missing (required key)");
  doc = base();
  doc["fluid"].erase("spacing");
  expectError(doc, "/fluid/spacing: missing (required key)");
  doc = base();
  doc["fluid"].erase("region");
  expectError(doc, "/fluid/region: missing (required key)");
  doc = base();
  doc.erase("domain");
  expectError(doc, "inline.json: /domain: missing (required key when the case has a \"fluid\")");
  doc = base();
  doc.erase("time");
  doc.erase("output");
  expectError(doc, "inline.json: /time: missing (required key when the case has a \"fluid\")");
  doc = base();
  doc["time"].erase("end");
  expectError(doc, "/time/end: missing (required key)");
}

TEST(FluidCaseErrors, ViscosityKeysMatchTheViscosityModel) {
  json doc = base();
  doc["fluid"].erase("viscosity");
  expectError(doc, "/fluid/viscosity: missing (required key for the model viscosity \"morris\")");
  doc = base();
  doc["fluid"]["artificial_viscosity"] = {{"alpha", 1.0}};
  expectError(doc,
              "/fluid/artificial_viscosity: \"artificial_viscosity\" is read by the model viscosity "
              "\"artificial_liggghts\" only; the model viscosity is \"morris\"");
  doc = base();
  doc["model"]["viscosity"] = "artificial_liggghts";
  doc["fluid"]["artificial_viscosity"] = {{"alpha", 1.0}};
  expectError(doc, "/fluid/viscosity: \"viscosity\" (η) is read by the model viscosity \"morris\" only");
  doc["fluid"].erase("viscosity");
  doc["fluid"].erase("artificial_viscosity");
  expectError(doc,
              "/fluid/artificial_viscosity: missing (required key for the model viscosity "
              "\"artificial_liggghts\")");
  doc["fluid"]["artificial_viscosity"] = {{"beta", 1.0}};
  expectError(doc, "/fluid/artificial_viscosity/alpha: missing (required key)");
  doc["fluid"]["artificial_viscosity"] = {{"alpha", 1.0}, {"beta", -1.0}};
  expectError(doc, "/fluid/artificial_viscosity/beta: expected a number >= 0, found -1.0");
  doc["fluid"]["artificial_viscosity"] = {{"alpha", 1.0}, {"eta_art", 0.0}};
  expectError(doc, "/fluid/artificial_viscosity/eta_art: expected a positive finite number, found 0.0");
  doc = base();
  doc["fluid"]["viscosity"] = -0.09;
  expectError(doc, "/fluid/viscosity: expected a dynamic viscosity >= 0 [Pa s], found -0.09");
}

TEST(FluidCaseErrors, EosTakesExactlyOneOfBAndSoundSpeed) {
  json doc = base();
  doc["fluid"]["eos"] = {{"B", 1e7}, {"sound_speed", 94.0}};
  expectError(
      doc,
      "inline.json: /fluid/eos: expected exactly one of \"B\" [Pa] or \"sound_speed\" [m/s], found both");
  doc["fluid"]["eos"] = {{"chi", 7.0}};
  expectError(doc, "/fluid/eos: expected exactly one of \"B\" [Pa] or \"sound_speed\" [m/s], found neither");
  doc["fluid"]["eos"] = {{"B", -1.0}};
  expectError(doc, "/fluid/eos/B: expected a positive finite number, found -1.0");
  doc["fluid"]["eos"] = {{"B", 1e7}, {"chi", 0}};
  expectError(doc, "/fluid/eos/chi: expected a positive finite number, found 0");
  doc = base();
  doc["fluid"]["spacing"] = "1 um";
  expectError(doc, "/fluid/spacing: expected a positive number, found \"1 um\"");
  doc["fluid"]["spacing"] = 1e-6;
  doc["fluid"]["h_ratio"] = 0;
  expectError(doc, "/fluid/h_ratio: expected a positive finite number, found 0");
}

TEST(FluidCaseErrors, RegionAndDomainBoxesAreChecked) {
  json doc = base();
  doc["fluid"]["region"]["box"] = {0.0, 0.0, 0.0};
  expectError(doc, "/fluid/region/box: expected a box [[x0,y0,z0],[x1,y1,z1]], found [0.0,0.0,0.0]");
  doc["fluid"]["region"]["box"] = {{0.0, 0.0, 0.0}, {1e-5, 0.0, 1e-5}};
  expectError(doc,
              "/fluid/region/box: expected a box [[x0,y0,z0],[x1,y1,z1]] with x1 > x0, y1 > y0, z1 > z0, "
              "found [[0.0,0.0,0.0],[1e-05,0.0,1e-05]] (empty along y)");
  doc["fluid"]["region"]["box"] = {{0.0, 0.0, 0.0}, {1e-5, 1e-5, 1.1e-5}};
  expectError(doc,
              "/fluid/region/box: the fluid region [[0,0,0],[1e-05,1e-05,1.1e-05]] does not fit the domain "
              "[[0,0,0],[1e-05,1e-05,1e-05]] along z");
  doc["fluid"]["region"]["box"] = {{0.0, 0.0, 0.0}, {1e-5, 1e-5, 0.5e-6}};
  expectError(doc, "/fluid/region/box: the fluid region is thinner than one spacing along z");
  doc = base();
  doc["domain"]["box"] = {{0.0, 0.0, 0.0}, {1e-5, 1e-5}};
  expectError(doc, "/domain/box/1: expected an array of 3 finite numbers [x,y,z], found [1e-05,1e-05]");
  doc = base();
  doc["domain"]["periodic"] = {"x", "w"};
  expectError(doc, "/domain/periodic/1: expected an axis, one of \"x\", \"y\", \"z\", found \"w\"");
  doc["domain"]["periodic"] = {"x", "x"};
  expectError(doc, "/domain/periodic/1: axis \"x\" is listed twice");
  doc = base();
  doc["gravity"] = {0.0, -9.81};
  expectError(doc, "inline.json: /gravity: expected an array of 3 finite numbers [x,y,z], found [0.0,-9.81]");
}

TEST(FluidCaseErrors, APeriodicLatticeIsAWholeNumberOfSpacingsAndAtLeastThreeSupportsLong) {
  json doc = base();
  doc["fluid"]["spacing"] = 0.95e-6;  // 10 µm / 0.95 µm = 10.53 layers
  expectError(doc,
              "inline.json: /fluid/spacing: along the periodic axis x the fluid fills the domain, whose "
              "length 1e-05 m is 10.5263 spacings: a periodic lattice needs a whole number");
  // The same region that does not span the periodic axis is a slab with free surfaces: accepted.
  doc["fluid"]["region"]["box"] = {{0.0, 0.0, 0.0}, {9.5e-6, 9.5e-6, 9.5e-6}};
  EXPECT_NO_THROW(parseInline(doc));
  // Cubic spline, h = 1.5 l: 3 supports are 9 l; a box of 8 spacings is too short to be periodic.
  doc = periodicFluidCase(8, 10, 10, 1e-7);
  expectError(doc,
              "inline.json: /domain/box: along the periodic axis x the domain is 8e-06 m long, shorter "
              "than 3 kernel supports (3 × 2 h = 9e-06 m");
  doc["domain"]["periodic"] = {"y", "z"};  // open along x: fine
  EXPECT_NO_THROW(parseInline(doc));
  doc = base();
  doc["model"]["kernel"] = "quintic_spline";  // support 3h: 13.5 l
  expectError(doc,
              "/domain/box: along the periodic axis x the domain is 1e-05 m long, shorter than 3 kernel "
              "supports (3 × 3 h = 1.35e-05 m");
}

TEST(FluidCaseErrors, InitialVelocityIsChecked) {
  json doc = base();
  doc["fluid"]["initial_velocity"] = {{"type", "vortex"}};
  expectError(doc,
              "/fluid/initial_velocity/type: expected an initial velocity type, one of \"uniform\", "
              "\"shear_wave\", \"linear_shear\", found \"vortex\"");
  doc["fluid"]["initial_velocity"] = {
      {"type", "shear_wave"}, {"amplitude", 1.0}, {"component", "x"}, {"axis", "x"}};
  expectError(doc,
              "/fluid/initial_velocity/axis: expected an axis other than the component \"x\" (the velocity "
              "varies across the flow), found \"x\"");
  doc["fluid"]["initial_velocity"] = {{"type", "shear_wave"}, {"component", "x"}, {"axis", "y"}};
  expectError(doc, "/fluid/initial_velocity/amplitude: missing (required key)");
  doc["fluid"]["initial_velocity"] = {
      {"type", "shear_wave"}, {"amplitude", 1.0}, {"component", "x"}, {"axis", "y"}, {"wavelength", -1.0}};
  expectError(doc, "/fluid/initial_velocity/wavelength: expected a positive finite number, found -1.0");
  doc["fluid"]["initial_velocity"] = {
      {"type", "linear_shear"}, {"rate", 1.0}, {"component", "q"}, {"axis", "y"}};
  expectError(doc,
              "/fluid/initial_velocity/component: expected an axis, one of \"x\", \"y\", \"z\", found \"q\"");
  doc["fluid"]["initial_velocity"] = {{"type", "uniform"}, {"value", {1.0, 2.0, 3.0}}, {"rate", 1.0}};
  expectError(doc, "/fluid/initial_velocity/rate: unknown key; allowed keys here are \"type\", \"value\"");
}

TEST(FluidCaseErrors, TimeAndOutputAreChecked) {
  json doc = base();
  doc["time"]["end"] = 0;
  expectError(doc, "/time/end: expected a positive finite number, found 0");
  doc = base();
  doc["time"]["dt"] = -1e-9;
  expectError(doc, "/time/dt: expected a positive finite number, found -1e-09");
  doc = base();
  doc["time"]["dt"] = 1e-9;
  doc["time"]["safety_factor"] = 0.5;
  expectError(
      doc,
      "/time/safety_factor: \"safety_factor\" scales the automatic step only; give it or \"dt\", not both");
  doc = base();
  doc["time"]["allow_unstable_dt"] = "yes";
  expectError(doc, "/time/allow_unstable_dt: expected true or false, found \"yes\"");
  doc = base();
  doc["output"]["interval"] = -1;
  expectError(doc, "/output/interval: expected a positive finite number, found -1");
  doc = base();
  doc["output"]["vtk"] = 1;
  expectError(doc, "/output/vtk: expected true or false, found 1");
  // Without a fluid (a body-only case), output still needs a time.
  const json bodiesOnly = {{"name", "b"}, {"bodies", json::array()}, {"output", {{"interval", 1.0}}}};
  expectError(bodiesOnly, "/output: \"output\" needs a \"time\" section");
}

TEST(FluidCaseErrors, MonitorsAreChecked) {
  json doc = base();
  doc["monitors"] = {{"e", {{"type", "enstrophy"}}}};
  expectError(doc,
              "/monitors/e/type: expected a monitor type, one of \"kinetic_energy\", \"total_momentum\", "
              "\"density_range\", \"max_mach\", \"velocity_profile\", \"pressure_profile\", \"wall_force\", "
              "found \"enstrophy\"");
  doc["monitors"] = {{"e-1", {{"type", "kinetic_energy"}}}};
  expectError(
      doc,
      "/monitors/e-1: a monitor name (a series.csv column) must be letters, digits and '_', found \"e-1\"");
  doc["monitors"] = {{"p", {{"type", "total_momentum"}}}, {"p_x", {{"type", "kinetic_energy"}}}};
  expectError(doc, "/monitors/p_x: its series.csv column \"p_x\" is already /monitors/p");
  doc["monitors"] = {{"time", {{"type", "kinetic_energy"}}}};
  expectError(doc,
              "/monitors/time: a monitor may not be named \"time\": series.csv's first column is the time");
  doc["monitors"] = {{"e", {{"type", "kinetic_energy"}, {"window", 0}}}};
  expectError(doc, "/monitors/e/window: expected a fraction of the run in (0, 1], found 0");
  doc["monitors"] = {{"e", {{"type", "kinetic_energy"}, {"axis", "x"}}}};
  expectError(doc, "/monitors/e/axis: unknown key; allowed keys here are \"type\", \"window\"");
  doc["monitors"] = {{"u", {{"type", "velocity_profile"}, {"axis", "y"}, {"component", "x"}}}};
  expectError(doc, "/monitors/u/bins: missing (required key)");
  doc["monitors"] = {{"u", {{"type", "velocity_profile"}, {"axis", "y"}, {"component", "x"}, {"bins", 0}}}};
  expectError(doc, "/monitors/u/bins: expected an integer in 1 .. 100000, found 0");
  doc["monitors"] = json::array();
  expectError(doc, "/monitors: expected an object of monitors {NAME: {\"type\": ...}, ...}, found []");
  const json noFluid = {{"name", "b"}, {"monitors", {{"e", {{"type", "kinetic_energy"}}}}}};
  expectError(noFluid, "/monitors: the monitors measure the fluid or the bodies, and this case has neither");
}

}  // namespace
}  // namespace demsph::verification
