// The one collection of a coupled run (scene.pvd, reference/run/run_output.hpp): a short Couette cell (two
// plates of one box each, a fluid between them) run through run::runCase writes scene.pvd beside fluid.pvd
// and bodies.pvd; read back through the tests' own XML reader (mini_xml.hpp), it lists every output time
// twice, part 0 the fluid's file and part 1 the bodies', at the times of fluid.pvd (and of the case: outputs
// at 0, 2 dt, 4 dt, 6 dt), every listed file exists and is what its part says (the fluid's: one vertex per
// particle, 10 × 10 × 5 of them; the bodies': the 2 × 6 faces of the two boxes over their 2 × 8 corners). A
// later run into the same folder without VTK removes it with the other files of the previous run. < 1 s.
#include <gtest/gtest.h>

#include <charconv>
#include <sstream>

#include "io/vtk.hpp"
#include "mini_xml.hpp"
#include "run/run_case.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The periodic length along x and z holds 3 cubic-spline supports 2 h = 3 l (h = 1.5 l).
constexpr double kL = 1e-6;          // lattice spacing l [m]
constexpr double kLength = 10 * kL;  // [m]
constexpr double kGap = 5 * kL;      // s [m]
constexpr double kPlate = 5 * kL;    // plate thickness [m] (more than a support)
constexpr double kDt = 3e-9;         // [s]: 0.85 × the viscous limit 0.125 h²/ν of PEG300 at h = 1.5 µm

double number(const std::string& text) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size())
    throw std::runtime_error("not a number: " + text);
  return x;
}

json plate(const std::string& name, double yCentre, const json& motion) {
  return {{"name", name},
          {"shape", {{"type", "box"}, {"size", {kLength, kPlate, kLength}}}},
          {"position", {0.5 * kLength, yCentre, 0.5 * kLength}},
          {"density", 3210.0},
          {"material", {{"E", 4e11}, {"nu", 0.2}}},
          {"motion", motion}};
}

json couetteCell(bool vtk) {
  const json box = {{0.0, 0.0, 0.0}, {kLength, kGap, kLength}};
  return {{"name", "scene_output"},
          {"model", {{"kernel", "cubic_spline"}, {"eos", "tait"}, {"wall_coupling", "wall_integral"}}},
          {"bodies",
           {plate("bottom", -0.5 * kPlate, "fixed"),
            plate("top", kGap + 0.5 * kPlate, {{"type", "prescribed"}, {"velocity", {2.5, 0.0, 0.0}}})}},
          {"fluid",
           {{"density", 1130.0},
            {"viscosity", 0.09},
            {"eos", {{"sound_speed", 94.0}, {"chi", 7.0}}},
            {"spacing", kL},
            {"h_ratio", 1.5},
            {"region", {{"box", box}}}}},
          {"domain", {{"box", box}, {"periodic", {"x", "z"}}}},
          {"time", {{"end", 6 * kDt}, {"dt", kDt}}},
          {"output", {{"interval", 2 * kDt}, {"vtk", vtk}}},
          {"monitors", {{"top", {{"type", "body_force"}, {"body", "top"}}}}}};
}

run::RunResult runQuiet(const json& doc, const fs::path& dir) {
  std::ostringstream log;
  run::RunResult r = run::runCase(parseInline(doc), run::RunOptions{dir, true, 2.0, &log});
  EXPECT_FALSE(r.unstable) << r.summary.diagnostic << "\n" << log.str();
  return r;
}

TEST(SceneOutput, ScenePvdListsTheFluidAndTheBodiesOfEveryOutputTime) {
  const fs::path dir = freshDir();
  const run::RunResult result = runQuiet(couetteCell(true), dir);
  ASSERT_EQ(result.outputs, 4u);  // t = 0, 2 dt, 4 dt, 6 dt

  const XmlElement fluidPvd = parseXml(readText(dir / "fluid.pvd"));
  const XmlElement bodiesPvd = parseXml(readText(dir / "bodies.pvd"));
  const auto fluidSets = fluidPvd.one("Collection").all("DataSet");
  const auto bodySets = bodiesPvd.one("Collection").all("DataSet");
  const XmlElement scene = parseXml(readText(dir / "scene.pvd"));
  EXPECT_EQ(scene.attr("type"), "Collection");
  const auto sets = scene.one("Collection").all("DataSet");
  ASSERT_EQ(fluidSets.size(), 4u);
  ASSERT_EQ(bodySets.size(), 4u);
  ASSERT_EQ(sets.size(), 2 * fluidSets.size());
  for (std::size_t i = 0; i < fluidSets.size(); ++i) {
    const XmlElement& fluid = *sets[2 * i];
    const XmlElement& bodies = *sets[2 * i + 1];
    SCOPED_TRACE("output " + std::to_string(i));
    // The times: fluid.pvd's, bit for bit, and the case's output times 2 i dt (the step lands on them; the
    // text is the shortest that reads back, so a sum of steps differs from 2 i dt by a few ulps at most).
    EXPECT_EQ(fluid.attr("timestep"), fluidSets[i]->attr("timestep"));
    EXPECT_EQ(bodies.attr("timestep"), fluidSets[i]->attr("timestep"));
    EXPECT_EQ(bodies.attr("timestep"), bodySets[i]->attr("timestep"));
    EXPECT_NEAR(number(fluid.attr("timestep")), 2.0 * kDt * double(i), 1e-15 * kDt);
    // Both parts, each its own file, the same files fluid.pvd and bodies.pvd list.
    EXPECT_EQ(fluid.attr("part"), "0");
    EXPECT_EQ(bodies.attr("part"), "1");
    EXPECT_EQ(fluid.attr("file"), fluidSets[i]->attr("file"));
    EXPECT_EQ(bodies.attr("file"), bodySets[i]->attr("file"));
    EXPECT_EQ(fluid.attr("file"), io::fluidVtpName(i));
    EXPECT_EQ(bodies.attr("file"), io::bodiesVtpName(i));
    ASSERT_TRUE(fs::is_regular_file(dir / fluid.attr("file")));
    ASSERT_TRUE(fs::is_regular_file(dir / bodies.attr("file")));
    // Each file is what its part says, at its time.
    const XmlElement fluidVtp = parseXml(readText(dir / fluid.attr("file")));
    const XmlElement& fluidPiece = fluidVtp.one("PolyData").one("Piece");
    EXPECT_EQ(fluidPiece.attr("NumberOfPoints"), "500");  // (L/l)² × s/l = 10 × 10 × 5 particles
    EXPECT_EQ(fluidPiece.attr("NumberOfVerts"), "500");
    EXPECT_EQ(fluidPiece.attr("NumberOfPolys"), "0");
    const XmlElement bodiesVtp = parseXml(readText(dir / bodies.attr("file")));
    const XmlElement& bodiesPiece = bodiesVtp.one("PolyData").one("Piece");
    EXPECT_EQ(bodiesPiece.attr("NumberOfPoints"), "16");  // two boxes: 8 + 8 corners
    EXPECT_EQ(bodiesPiece.attr("NumberOfPolys"), "12");   // two boxes: 6 + 6 faces
    EXPECT_EQ(bodiesPiece.attr("NumberOfVerts"), "0");
    for (const XmlElement* vtp : {&fluidVtp, &bodiesVtp}) {
      const auto field = vtp->one("PolyData").one("FieldData").all("DataArray");
      ASSERT_EQ(field.size(), 1u);
      EXPECT_EQ(field[0]->attr("Name"), "TimeValue");
      std::string text = field[0]->text;
      text.erase(0, text.find_first_not_of(" \n"));
      text.erase(text.find_last_not_of(" \n") + 1);
      EXPECT_EQ(text, fluid.attr("timestep"));  // the file's own time is the collection's
    }
  }

  // A run into the same folder without VTK removes the previous run's scene.pvd (with fluid.pvd, bodies.pvd
  // and the .vtp files) and writes none.
  runQuiet(couetteCell(false), dir);
  for (const char* name : {"scene.pvd", "fluid.pvd", "bodies.pvd", "fluid_000000.vtp", "bodies_000003.vtp"})
    EXPECT_FALSE(fs::exists(dir / name)) << name;
  EXPECT_TRUE(fs::exists(dir / "series.csv"));
}

}  // namespace
}  // namespace demsph::verification
