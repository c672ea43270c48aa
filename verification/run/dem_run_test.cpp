// `demsph run` on DEM cases (reference/run/run_dem_impl.hpp): the dispatch reaches every one of the 18
// instantiations; the bodies' VTK files read back (through mini_xml.hpp) as the bodies' world surfaces with
// the rigid-body velocity field; the monitors follow free flight under gravity and prescribed motion exactly;
// two balls collide across a periodic boundary and exchange their velocities; the run is deterministic; the
// watchdog stops a run whose step misses the contact stiffness and keeps the last good output; and what
// `run` needs of a DEM case (a material, a time, an automatic step, a long enough periodic box, no fluid) is
// refused with the file and the JSON path.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include "cases/case_reader.hpp"
#include "geometry/shapes.hpp"
#include "io/vtk.hpp"
#include "kernels/registry.hpp"
#include "mini_xml.hpp"
#include "run/run_case.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using geometry::Quat;
using geometry::Vec3;
using nlohmann::json;
namespace fs = std::filesystem;

run::RunResult runQuiet(const cases::CaseDef& def, const fs::path& dir, std::ostringstream& log) {
  return run::runCase(def, run::RunOptions{dir, true, 2.0, &log});
}

std::string caseErrorOfRun(const cases::CaseDef& def) {
  std::ostringstream log;
  try {
    runQuiet(def, freshDir("_err"), log);
  } catch (const cases::CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a CaseError from run";
  return "";
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    double x = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
    if (ec != std::errc() || end != token.data() + token.size())
      throw std::runtime_error("not a number: " + token);
    out.push_back(x);
  }
  return out;
}

const XmlElement& dataArray(const XmlElement& parent, const std::string& name) {
  for (const XmlElement* a : parent.all("DataArray"))
    if (a->attr("Name") == name) return *a;
  throw std::runtime_error("no DataArray " + name);
}

json material() {
  return {{"E", 1e8}, {"nu", 0.3}};
}

/// A free cube (edge 1 mm) moving at 10 m/s along +x towards a fixed cube 1.75 mm away (centre to centre: the
/// bounding spheres, of radius 0.866 mm, do not touch yet), no gravity; they meet at 75 µs of 100 µs.
json twoCubes() {
  return {{"name", "two_cubes"},
          {"bodies",
           {{{"name", "mover"},
             {"shape", {{"type", "cube"}, {"edge", 1e-3}}},
             {"density", 2500},
             {"velocity", {10.0, 0.0, 0.0}},
             {"material", material()}},
            {{"name", "wall"},
             {"shape", {{"type", "cube"}, {"edge", 1e-3}}},
             {"position", {1.75e-3, 0.0, 0.0}},
             {"material", material()},
             {"motion", "fixed"}}}},
          {"time", {{"end", 1e-4}}},
          {"output", {{"interval", 1e-4}, {"vtk", false}}},
          {"monitors", {{"n", {{"type", "contact_count"}}}}}};
}

// ---- dispatch -------------------------------------------------------------------------------------------

TEST(DemRunDispatch, EveryModelCombinationReachesItsOwnInstantiation) {
  int combinations = 0;
  for (std::string_view detector : kernels::names<kernels::ContactDetectors>())
    for (std::string_view law : kernels::names<kernels::NormalLaws>())
      for (std::string_view friction : kernels::names<kernels::FrictionLaws>()) {
        SCOPED_TRACE(std::string(detector) + "/" + std::string(law) + "/" + std::string(friction));
        json doc = twoCubes();
        doc["model"] = {{"detector", detector}, {"normal_law", law}, {"friction", friction}};
        std::string tag = "_";
        tag += std::to_string(combinations);
        const fs::path dir = freshDir(tag);
        std::ostringstream log;
        const run::RunResult result = runQuiet(parseInline(doc), dir, log);
        EXPECT_FALSE(result.unstable) << result.summary.diagnostic;
        EXPECT_EQ(result.summary.detector, detector);
        EXPECT_EQ(result.summary.normalLaw, law);
        EXPECT_EQ(result.summary.friction, friction);
        const json summary = json::parse(readText(dir / "summary.json"));
        EXPECT_EQ(summary["model"],
                  (json{{"detector", detector}, {"normal_law", law}, {"friction", friction}}));
        EXPECT_EQ(summary["particles"], (json{{"fluid", 0}, {"bodies", 2}}));
        // Every detector sees the cubes meet within the run.
        EXPECT_EQ(summary["contacts_max"], 1) << summary.dump();
        EXPECT_FALSE(summary.contains("max_mach"));
        EXPECT_TRUE(summary["dt_limits"]["contact"].is_number());
        fs::remove_all(dir);
        ++combinations;
      }
  EXPECT_EQ(combinations, 3 * 3 * 2);
}

// ---- output files -----------------------------------------------------------------------------------------

TEST(DemRunOutput, BodiesVtpIsEveryFaceOfEveryBodyWithTheRigidVelocityField) {
  // A rotated box spinning and moving freely (no contact: the floor is 1 mm below), and a fixed floor. The
  // file at t = 0 must hold exactly the vertices of the placed shapes (independently: the case's box placed
  // by its pose), each face as a polygon of body_id 0 or 1, and the velocity v + ω × (p − x) at every vertex.
  const Quat q = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  const Vec3 position(0.1e-3, -0.2e-3, 2e-3), v(0.5, -0.25, 1.0), w(100.0, -50.0, 30.0);
  json doc = {{"name", "vtk"},
              {"bodies",
               {{{"name", "box"},
                 {"shape", {{"type", "box"}, {"size", {1e-3, 2e-3, 0.5e-3}}}},
                 {"position", {position.x(), position.y(), position.z()}},
                 {"orientation", {q.w(), q.x(), q.y(), q.z()}},
                 {"density", 2500},
                 {"velocity", {v.x(), v.y(), v.z()}},
                 {"angular_velocity", {w.x(), w.y(), w.z()}},
                 {"material", material()}},
                {{"name", "floor"},
                 {"shape", {{"type", "box"}, {"size", {5e-3, 5e-3, 1e-3}}}},
                 {"position", {0.0, 0.0, -1e-3}},
                 {"material", material()},
                 {"motion", "fixed"}}}},
              {"time", {{"end", 1e-4}}},
              {"output", {{"interval", 5e-5}}},
              {"monitors", {{"x", {{"type", "body_position"}, {"body", "box"}}}}}};
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(parseInline(doc), dir, log);
  ASSERT_FALSE(result.unstable) << result.summary.diagnostic;
  EXPECT_EQ(result.outputs, 3u);  // t = 0, 5e-5, 1e-4

  const XmlElement pvd = parseXml(readText(dir / "bodies.pvd"));
  const auto sets = pvd.one("Collection").all("DataSet");
  ASSERT_EQ(sets.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(sets[i]->attr("file"), io::bodiesVtpName(i));
    EXPECT_EQ(numbers(sets[i]->attr("timestep"))[0], 5e-5 * double(i));
    EXPECT_TRUE(fs::exists(dir / sets[i]->attr("file")));
  }
  EXPECT_FALSE(fs::exists(dir / "fluid.pvd"));

  const XmlElement root = parseXml(readText(dir / "bodies_000000.vtp"));
  EXPECT_EQ(root.attr("type"), "PolyData");
  const XmlElement& piece = root.one("PolyData").one("Piece");
  EXPECT_EQ(numbers(dataArray(root.one("PolyData").one("FieldData"), "TimeValue").text)[0], 0.0);
  ASSERT_EQ(piece.attr("NumberOfPoints"), "16");  // two boxes: 8 + 8 vertices
  ASSERT_EQ(piece.attr("NumberOfPolys"), "12");   // 6 + 6 faces
  const std::vector<double> points = numbers(dataArray(piece.one("Points"), "position").text);
  const std::vector<double> velocity = numbers(dataArray(piece.one("PointData"), "velocity").text);
  const std::vector<double> bodyId = numbers(dataArray(piece.one("CellData"), "body_id").text);
  const std::vector<double> connectivity = numbers(dataArray(piece.one("Polys"), "connectivity").text);
  const std::vector<double> offsets = numbers(dataArray(piece.one("Polys"), "offsets").text);
  ASSERT_EQ(points.size(), 48u);
  ASSERT_EQ(velocity.size(), 48u);
  ASSERT_EQ(bodyId.size(), 12u);
  ASSERT_EQ(offsets.size(), 12u);
  ASSERT_EQ(connectivity.size(), 48u);  // every face of a box is a quadrilateral
  for (std::size_t f = 0; f < 12; ++f) {
    EXPECT_EQ(offsets[f], 4.0 * double(f + 1));
    EXPECT_EQ(bodyId[f], f < 6 ? 0.0 : 1.0);
    for (std::size_t c = 4 * f; c < 4 * f + 4; ++c)
      EXPECT_EQ(connectivity[c] < 8, f < 6);  // a face uses its body's points
  }
  // The eight corners of the moving box, placed by hand: position + R (±a/2, ±b/2, ±c/2); each appears once.
  const Vec3 half(0.5e-3, 1e-3, 0.25e-3);
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 local((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                     (corner & 4 ? 1 : -1) * half.z());
    const Vec3 expected = position + q * local;
    int found = 0;
    for (std::size_t p = 0; p < 8; ++p) {
      const Vec3 got(points[3 * p], points[3 * p + 1], points[3 * p + 2]);
      if ((got - expected).norm() > 1e-15) continue;  // clipped vertices: a few ulp of 2 mm
      ++found;
      // The rigid velocity field about the centroid (= position: the box is centred on its frame origin).
      const Vec3 expectedV = v + w.cross(expected - position);
      const Vec3 gotV(velocity[3 * p], velocity[3 * p + 1], velocity[3 * p + 2]);
      EXPECT_LE((gotV - expectedV).norm(), 1e-12 * expectedV.norm()) << "corner " << corner;
    }
    EXPECT_EQ(found, 1) << "corner " << corner;
  }
  for (std::size_t p = 8; p < 16;
       ++p) {  // the fixed floor does not move; its corners are at z = −1.5 or −0.5 mm
    EXPECT_EQ(velocity[3 * p] + velocity[3 * p + 1] + velocity[3 * p + 2], 0.0);
    const double z = points[3 * p + 2];
    EXPECT_TRUE(std::abs(z + 1.5e-3) < 1e-15 || std::abs(z + 0.5e-3) < 1e-15) << p << " " << z;
  }
}

TEST(DemRunOutput, AnotherRunReplacesTheBodyFilesAndTurningVtkOffWritesNone) {
  json doc = twoCubes();
  doc["output"] = {{"interval", 1e-5}};
  const fs::path dir = freshDir();
  std::ostringstream log;
  runQuiet(parseInline(doc), dir, log);
  EXPECT_TRUE(fs::exists(dir / "bodies_000010.vtp"));
  doc["output"] = {{"interval", 1e-4}, {"vtk", false}};
  runQuiet(parseInline(doc), dir, log);
  EXPECT_FALSE(fs::exists(dir / "bodies_000000.vtp"));
  EXPECT_FALSE(fs::exists(dir / "bodies.pvd"));
  EXPECT_TRUE(fs::exists(dir / "series.csv"));
}

TEST(DemRunOutput, AContactHistogramRowPerOutputTimeAndAnotherRunReplacesIt) {
  // The mover meets the wall face on face at t0 = 0.75 mm / 10 m/s = 75 µs. A face contact under the
  // generalized Hertz law is a linear spring, Fn = E* k a d (the overlap a² d, depth d), so the undamped
  // impact is half an oscillation of K = E* k a with the mover's mass m: Fn(t) = v sqrt(K m) sin(ω (t − t0)),
  // ω = sqrt(K / m), for t − t0 < π / ω (24.4 µs). Its force is in the wall's histogram rows, in the bin of
  // Fn, and body_load_split gives it as the wall's contact force along +x (the normal from mover to wall).
  json doc = twoCubes();
  doc["output"] = {{"interval", 5e-6}, {"vtk", false}};
  // Bins of 1.1 N: the closed-form forces at the outputs (1.93, 3.08, 3.01, 1.73 N) are 0.1 N or more from
  // every bin edge.
  doc["monitors"]["hits"] = {
      {"type", "contact_histogram"}, {"body", "wall"}, {"bins", 4}, {"range", {0.0, 4.4}}};
  doc["monitors"]["load"] = {{"type", "body_load_split"}, {"body", "wall"}, {"axis", "x"}};
  const fs::path dir = freshDir();
  std::ostringstream log;
  runQuiet(parseInline(doc), dir, log);
  const auto series = readSeries(dir / "series.csv");
  const auto hist = readSeries(dir / "hits_histogram.csv");
  ASSERT_EQ(hist.at("time"), series.at("time"));  // one row per output time
  const std::vector<double>& time = series.at("time");
  ASSERT_EQ(time.size(), 21u);
  const double a = 1e-3, E = 1e8, nu = 0.3, m = 2500.0 * a * a * a, v = 10.0, t0 = 75e-6;
  const double K = E / (2.0 * (1.0 - nu * nu)) * 4.0 / (3.0 * std::sqrt(std::numbers::pi)) * a;
  const double omega = std::sqrt(K / m), fMax = v * std::sqrt(K * m);
  int touching = 0;
  for (std::size_t r = 0; r < time.size(); ++r) {
    SCOPED_TRACE("t = " + std::to_string(time[r]));
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) sum += hist.at("hits_" + std::to_string(k))[r];
    EXPECT_EQ(sum, series.at("hits")[r]);         // every contact in one bin
    EXPECT_EQ(series.at("load_fluid")[r], 0.0);   // no fluid
    if (std::abs(time[r] - t0) < 1e-9) continue;  // the touching instant: a contact of zero depth or none
    const double phase = omega * (time[r] - t0);
    if (phase <= 0.0 || phase >= std::numbers::pi) {
      EXPECT_EQ(series.at("hits")[r], 0.0);
      EXPECT_EQ(series.at("load_contact")[r], 0.0);
      continue;
    }
    ++touching;
    const double fn = fMax * std::sin(phase);
    EXPECT_EQ(series.at("hits")[r], 1.0);
    // Velocity Verlet at 50 steps per contact (its phase error (ω dt)²/24 ≈ 2e-4 per radian), the impact
    // starting on a step (75 µs is an output time): 1 % of the peak force, 0.03 N.
    EXPECT_NEAR(series.at("load_contact")[r], fn, 0.01 * fMax);
    EXPECT_EQ(hist.at("hits_" + std::to_string(int(fn / 1.1)))[r], 1.0) << "Fn " << fn << " N";
  }
  EXPECT_EQ(touching, 4);  // 80, 85, 90 and 95 µs; the contact ends at 99.4 µs
  // Another run's own files replace these: the histogram of a monitor it no longer has is removed.
  doc["monitors"].erase("hits");
  runQuiet(parseInline(doc), dir, log);
  EXPECT_FALSE(fs::exists(dir / "hits_histogram.csv"));
  EXPECT_TRUE(fs::exists(dir / "series.csv"));
}

// ---- monitors and motion ----------------------------------------------------------------------------------

TEST(DemRunMonitors, FreeFlightUnderGravityIsExactAndAPrescribedBodyMovesAsTold) {
  // No contact: velocity Verlet integrates a constant force exactly, x(t) = x0 + v0 t + ½ g t², v = v0 + g t
  // (to round-off: 1e-12 relative); F = m g on the free body, none on the prescribed one; the kinetic energy
  // is the free body's ½ m |v|² + its constant rotational energy (torque-free, so ½ L·ω is conserved by the
  // integrator to round-off). The window mean of the linear v(t) over the last half is v(T) − g T/4
  // (trapezoidal rule: exact for a linear function). The automatic step varies where it lands on the outputs:
  // Verlet is exact for a constant force with any step sequence.
  const Vec3 g(1.0, -2.0, -9.81), v0(0.3, 0.1, 2.0), w0(0.0, 40.0, 10.0);
  const Vec3 x0(0.0, 0.0, 0.0), vp(-0.5, 0.0, 0.25), wp(0.0, 0.0, 300.0);
  json doc = {{"name", "free_flight"},
              {"bodies",
               {{{"name", "cube"},
                 {"shape", {{"type", "cube"}, {"edge", 1e-3}}},
                 {"density", 2500},
                 {"velocity", {v0.x(), v0.y(), v0.z()}},
                 {"angular_velocity", {w0.x(), w0.y(), w0.z()}},
                 {"material", material()}},
                {{"name", "plate"},
                 {"shape", {{"type", "box"}, {"size", {1e-3, 1e-3, 1e-4}}}},
                 {"position", {0.0, 5e-3, 0.0}},
                 {"material", material()},
                 {"motion",
                  {{"type", "prescribed"},
                   {"velocity", {vp.x(), vp.y(), vp.z()}},
                   {"angular_velocity", {wp.x(), wp.y(), wp.z()}}}}}}},
              {"gravity", {g.x(), g.y(), g.z()}},
              {"time", {{"end", 1e-3}}},
              {"output", {{"interval", 5e-4}, {"vtk", false}}},
              {"monitors",
               {{"x", {{"type", "body_position"}, {"body", "cube"}}},
                {"v", {{"type", "body_velocity"}, {"body", "cube"}, {"window", 0.5}}},
                {"w", {{"type", "body_angular_velocity"}, {"body", "cube"}}},
                {"f", {{"type", "body_force"}, {"body", "cube"}}},
                {"t", {{"type", "body_torque"}, {"body", "cube"}}},
                {"fp", {{"type", "body_force"}, {"body", "plate"}}},
                {"xp", {{"type", "body_position"}, {"body", "plate"}}},
                {"wp", {{"type", "body_angular_velocity"}, {"body", "plate"}}},
                {"n", {{"type", "contact_count"}}},
                {"e", {{"type", "kinetic_energy"}}}}}};
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(parseInline(doc), dir, log);
  ASSERT_FALSE(result.unstable) << result.summary.diagnostic;
  EXPECT_EQ(log.str(), "");
  std::map<std::string, io::MonitorResult> m;
  for (const io::MonitorResult& r : result.summary.monitors) m[r.name] = r;
  const double T = 1e-3, mass = 2500 * 1e-9;
  const Vec3 x = x0 + v0 * T + 0.5 * g * T * T, v = v0 + g * T;
  const double inertia = mass * 1e-6 / 6.0;  // a cube: m a² / 6 about every axis
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(m["x"].final[k], x[k], 1e-12 * x.norm()) << k;
    EXPECT_NEAR(m["v"].final[k], v[k], 1e-12 * v.norm()) << k;
    EXPECT_NEAR(m["v"].mean[k], v[k] - g[k] * T / 4.0, 1e-12 * v.norm()) << k;
    EXPECT_NEAR(m["w"].final[k], w0[k], 1e-9 * w0.norm()) << k;  // an isotropic rotor keeps ω
    EXPECT_NEAR(m["f"].final[k], mass * g[k], 1e-12 * mass * g.norm()) << k;
    EXPECT_EQ(m["t"].final[k], 0.0) << k;
    EXPECT_EQ(m["fp"].final[k], 0.0) << k;  // gravity does not act on a prescribed body
    EXPECT_NEAR(m["xp"].final[k], Vec3(0, 5e-3, 0)[k] + vp[k] * T, 1e-15) << k;
    EXPECT_NEAR(m["wp"].final[k], wp[k], 1e-12 * wp.norm()) << k;
  }
  EXPECT_EQ(m["n"].final[0], 0.0);
  const double energy = 0.5 * mass * v.squaredNorm() + 0.5 * inertia * w0.squaredNorm();
  EXPECT_NEAR(m["e"].final[0], energy, 1e-12 * energy);
  EXPECT_EQ(m["x"].unit, "m");
  EXPECT_EQ(m["v"].unit, "m/s");
  EXPECT_EQ(m["w"].unit, "rad/s");
  EXPECT_EQ(m["f"].unit, "N");
  EXPECT_EQ(m["t"].unit, "N m");
  EXPECT_EQ(m["n"].unit, "-");
  EXPECT_EQ(m["e"].unit, "J");
  EXPECT_EQ(result.summary.contactsMax, 0u);
  const auto rows = readText(dir / "series.csv");
  EXPECT_EQ(rows.substr(0, rows.find('\n')),
            "time,e,f_x,f_y,f_z,fp_x,fp_y,fp_z,n,t_x,t_y,t_z,v_x,v_y,v_z,w_x,w_y,w_z,wp_x,wp_y,wp_z,x_x,x_y,"
            "x_z,xp_x,xp_y,xp_z");
}

TEST(DemRunPhysics, EqualBallsCollidingAcrossAPeriodicBoundaryExchangeTheirVelocities) {
  // Two equal balls (80 faces, R = 1 mm) approach at ±1 m/s across the periodic boundary x = 0 ≡ 10 mm, head
  // on, without damping or friction: an elastic collision of equal masses exchanges the velocities. Hertz's
  // rebound (HertzContact tests in verification/dem) is exact to the energy error of Verlet at 50 steps per
  // contact, ~1e-4. The line of centres is the x axis, a two-fold axis of both (equally oriented) faceted
  // balls: the pair is symmetric under a half turn about it, so the impulse has no y or z component; 1e-3 of
  // the impact speed bounds all three.
  json ball = {{"shape", {{"type", "geodesic_sphere"}, {"inradius", 1e-3}, {"level", 1}}},
               {"density", 2500},
               {"material", material()}};
  json a = ball, b = ball;
  a["name"] = "a";
  a["position"] = {1.2e-3, 0.0, 0.0};
  a["velocity"] = {-1.0, 0.0, 0.0};
  b["name"] = "b";
  b["position"] = {8.8e-3, 0.0, 0.0};
  b["velocity"] = {1.0, 0.0, 0.0};
  json doc = {{"name", "periodic_collision"},
              {"bodies", {a, b}},
              {"domain", {{"box", {{0.0, -5e-3, -5e-3}, {10e-3, 5e-3, 5e-3}}}, {"periodic", {"x"}}}},
              {"model", {{"friction", "none"}}},
              {"time", {{"end", 6e-4}}},
              {"output", {{"interval", 6e-4}, {"vtk", false}}},
              {"monitors",
               {{"va", {{"type", "body_velocity"}, {"body", "a"}}},
                {"xa", {{"type", "body_position"}, {"body", "a"}}},
                {"n", {{"type", "contact_count"}}}}}};
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(parseInline(doc), dir, log);
  ASSERT_FALSE(result.unstable) << result.summary.diagnostic;
  EXPECT_EQ(result.summary.contactsMax, 1u);  // they met across the boundary
  std::map<std::string, io::MonitorResult> m;
  for (const io::MonitorResult& r : result.summary.monitors) m[r.name] = r;
  EXPECT_NEAR(m["va"].final[0], 1.0, 1e-3);  // a now moves at b's velocity
  EXPECT_NEAR(m["va"].final[1], 0.0, 1e-3);
  EXPECT_NEAR(m["va"].final[2], 0.0, 1e-3);
  EXPECT_EQ(m["n"].final[0], 0.0);   // and they have separated
  EXPECT_GE(m["xa"].final[0], 0.0);  // positions stay wrapped in the box
  EXPECT_LT(m["xa"].final[0], 10e-3);
}

TEST(DemRunDeterminism, SameCaseGivesBitIdenticalOutput) {
  json doc = twoCubes();
  doc["output"] = {{"interval", 1e-5}};
  doc["bodies"][0]["angular_velocity"] = {10.0, 20.0, 30.0};
  doc["monitors"]["f"] = {{"type", "body_force"}, {"body", "mover"}};
  const fs::path a = freshDir("_a"), b = freshDir("_b");
  std::ostringstream log;
  const run::RunResult ra = runQuiet(parseInline(doc), a, log);
  runQuiet(parseInline(doc), b, log);
  ASSERT_EQ(ra.outputs, 11u);
  for (const std::string name : {"series.csv", "bodies.pvd", "bodies_000000.vtp", "bodies_000010.vtp"}) {
    EXPECT_EQ(readText(a / name), readText(b / name)) << name;
  }
  json sa = json::parse(readText(a / "summary.json")), sb = json::parse(readText(b / "summary.json"));
  sa.erase("wall_seconds");
  sb.erase("wall_seconds");
  EXPECT_EQ(sa, sb);
}

// ---- the watchdog and the time step -----------------------------------------------------------------------

TEST(DemRunWatchdog, StopsARunWhoseStepMissesTheContactAndKeepsTheLastGoodOutput) {
  const cases::CaseDef def = cases::readCase(sourcePath("data/cases/dem/unstable_dt.json"));
  const fs::path dir = freshDir();
  std::ostringstream log;
  const run::RunResult result = runQuiet(def, dir, log);
  ASSERT_TRUE(result.unstable);
  const std::regex diagnostic(
      R"(^step ([0-9]+) \(t = [0-9.e+-]+ s, dt = 0\.0004 s\): body "ball": speed \|v\| \+ \|ω\| r = )"
      R"([0-9.]+ m/s exceeds 100 × the impact speed 1 m/s)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(result.summary.diagnostic, match, diagnostic)) << result.summary.diagnostic;
  EXPECT_EQ(std::stoul(match[1].str()), result.summary.steps + 1);
  EXPECT_TRUE(contains(log.str(), "warning: ")) << log.str();  // allow_unstable_dt
  const json summary = json::parse(readText(dir / "summary.json"));
  EXPECT_EQ(summary["status"], "unstable");
  EXPECT_EQ(summary["diagnostic"], result.summary.diagnostic);
  EXPECT_EQ(result.outputs,
            result.summary.steps + 1);  // an output every step: all the good ones, nothing else
  EXPECT_TRUE(fs::exists(dir / io::bodiesVtpName(result.outputs - 1)));
  EXPECT_FALSE(fs::exists(dir / io::bodiesVtpName(result.outputs)));
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string text = readText(e.path());
    EXPECT_FALSE(std::regex_search(text, std::regex(R"((^|[^a-z])(nan|inf)([^a-z]|$))", std::regex::icase)))
        << e.path();
  }
}

TEST(DemRunTimeStep, AStepAboveTheContactLimitIsRefusedAndTheAutomaticStepIsWithinIt) {
  const std::string message =
      caseErrorOfRun(cases::readCase(sourcePath("data/cases/dem/bad/refused_dt.json")));
  EXPECT_TRUE(
      contains(message,
               "refused_dt.json: /time/dt: dt = 1.624e-05 s is 10 × the DEM contact limit 1.624e-06 s "
               "at t = 0 (t_c/50, t_c the duration of an impact under the generalized_hertz law at the "
               "impact speed 1 m/s, from body \"ball\": |v| + |ω| r_bounding, or of a body's largest face "
               "landing flat, if shorter), above the allowed margin of 1.1 ×"))
      << message;
  // The automatic step is the limit; the same limit as a fixed step runs, and 1.3 × it only with a warning.
  json doc = twoCubes();
  std::ostringstream log;
  const fs::path dir = freshDir();
  const run::RunResult automatic = runQuiet(parseInline(doc), dir, log);
  EXPECT_EQ(automatic.summary.dt, automatic.summary.dtContact);
  // The limit by hand, over 50, with half the mass: the shorter of t_c of the law at 10 m/s for half the
  // bounding radius (Hertz, Johnson 1985 §11.4) and of a face of the cube landing flat, a linear spring
  // Fn = E* k a d (Vo = a² d), t_c = π sqrt(m/(E* k a)). The face's is shorter.
  const double mass = 0.5 * 2500 * 1e-9, r = 0.5 * 0.5e-3 * std::sqrt(3.0), a = 1e-3;
  const double Estar = 1e8 / (2 * (1 - 0.09));
  const double sphere = 2.8683 * std::pow(mass * mass / (r * Estar * Estar * 10.0), 0.2);
  const double face =
      std::numbers::pi * std::sqrt(mass / (Estar * 4.0 / (3.0 * std::sqrt(std::numbers::pi)) * a));
  EXPECT_LT(face, sphere);
  EXPECT_NEAR(automatic.summary.dtContact, std::min(sphere, face) / 50, 1e-12 * automatic.summary.dtContact);
  doc["time"]["dt"] = 1.3 * automatic.summary.dtContact;
  EXPECT_TRUE(contains(caseErrorOfRun(parseInline(doc)), "inline.json: /time/dt: dt = "));
  doc["time"]["allow_unstable_dt"] = true;
  std::ostringstream warned;
  runQuiet(parseInline(doc), dir, warned);
  EXPECT_TRUE(contains(warned.str(), "demsph: warning: inline.json: /time/dt: dt = ")) << warned.str();
  doc["time"] = {{"end", 1e-4}, {"safety_factor", 2.0}};
  EXPECT_TRUE(contains(caseErrorOfRun(parseInline(doc)),
                       "inline.json: /time/safety_factor: the automatic step safety_factor × limit"));
}

TEST(DemRunTimeStep, TheImpactSpeedComesFromTheFastestBodyGravityOrTheCase) {
  std::ostringstream log;
  const fs::path dir = freshDir();
  json doc = twoCubes();
  doc["bodies"][0]["velocity"] = {3.0, 0.0, 0.0};
  doc["bodies"][0]["angular_velocity"] = {0.0, 0.0, 1000.0};
  const double r = 0.5e-3 * std::sqrt(3.0);  // the cube's bounding radius
  EXPECT_NEAR(runQuiet(parseInline(doc), dir, log).summary.impactSpeed, 3.0 + 1000.0 * r, 1e-12);
  // Gravity: the fall over the bounding spheres' extent along g; both cubes side by side along x, g along −z:
  // H = 2 r.
  doc["bodies"][0]["velocity"] = {0.0, 0.0, 0.0};
  doc["bodies"][0].erase("angular_velocity");
  doc["gravity"] = {0.0, 0.0, -9.81};
  EXPECT_NEAR(runQuiet(parseInline(doc), dir, log).summary.impactSpeed, std::sqrt(2 * 9.81 * 2 * r), 1e-12);
  doc["dem"] = {{"impact_speed", 0.7}};
  EXPECT_EQ(runQuiet(parseInline(doc), dir, log).summary.impactSpeed, 0.7);
}

// ---- what `run` refuses -----------------------------------------------------------------------------------

TEST(DemRunRefuses, CasesTheDemCannotRun) {
  auto bad = [](const std::string& file) {
    return cases::readCase(sourcePath("data/cases/dem/bad/" + file));
  };
  EXPECT_TRUE(
      contains(caseErrorOfRun(bad("missing_material.json")),
               "missing_material.json: /bodies/1/material: missing (required by `run`: the contact law needs "
               "the body's \"E\" [Pa] and \"nu\" [-])"));
  EXPECT_TRUE(contains(caseErrorOfRun(bad("missing_time.json")),
                       "missing_time.json: /time: missing (required by `run`"));
  EXPECT_TRUE(contains(
      caseErrorOfRun(bad("no_free_body.json")),
      "no_free_body.json: /time/dt: missing (the automatic DEM step resolves the impacts of the free "
      "bodies, and this case has none"));
  EXPECT_TRUE(
      contains(caseErrorOfRun(bad("at_rest_without_dt.json")),
               "at_rest_without_dt.json: /time/dt: missing (the automatic DEM step resolves an impact at the "
               "impact speed, and it is 0 here"));
  const std::string periodic = caseErrorOfRun(bad("short_periodic_axis.json"));
  EXPECT_TRUE(
      contains(periodic,
               "short_periodic_axis.json: /domain/box: along the periodic axis x the domain is 0.004 m "
               "long, shorter than the largest sum of two bounding diameters (bodies \"a\" and \"b\": "))
      << periodic;
  // Both a fluid and bodies: a coupled run, whose DEM needs the materials; neither: nothing to run.
  EXPECT_TRUE(contains(caseErrorOfRun(cases::readCase(sourcePath("data/cases/sph/fluid_with_body.json"))),
                       "fluid_with_body.json: /bodies/0/material: missing"));
  EXPECT_TRUE(
      contains(caseErrorOfRun(parseInline({{"name", "empty"}, {"time", {{"end", 1.0}}}})),
               "inline.json: /fluid: missing (`run` needs a fluid or bodies: there is nothing to run)"));
  // A true sphere meets only spheres, and is DEM-only (the fluid couples to polyhedra).
  json mixed = twoCubes();
  mixed["bodies"][1]["shape"] = {{"type", "sphere"}, {"radius", 1e-3}};
  EXPECT_TRUE(contains(
      caseErrorOfRun(parseInline(mixed)),
      "inline.json: /bodies/0/shape: body \"" + mixed["bodies"][0]["name"].get<std::string>() +
          "\" is a polyhedron (\"cube\") and body \"" + mixed["bodies"][1]["name"].get<std::string>() +
          "\" a \"sphere\": demsph's sphere contact is exact between two spheres only"))
      << caseErrorOfRun(parseInline(mixed));
  json wet = json::parse(readText(sourcePath("data/cases/sph/fluid_with_body.json")));
  wet["bodies"][0]["shape"] = {{"type", "sphere"}, {"radius", 1e-6}};
  wet["bodies"][0]["material"] = material();
  EXPECT_TRUE(contains(caseErrorOfRun(parseInline(wet)), "inline.json: /bodies/0/shape: body \"" +
                                                             wet["bodies"][0]["name"].get<std::string>() +
                                                             "\" is a \"sphere\", which is DEM-only"))
      << caseErrorOfRun(parseInline(wet));
  // With a dt, a case without free bodies runs (the prescribed body moves) and the limit is "none": null.
  json doc = twoCubes();
  doc["bodies"][0]["motion"] = {{"type", "prescribed"}, {"velocity", {1.0, 0.0, 0.0}}};
  doc["bodies"][0].erase("velocity");
  doc["time"]["dt"] = 1e-6;
  std::ostringstream log;
  const fs::path dir = freshDir();
  EXPECT_FALSE(runQuiet(parseInline(doc), dir, log).unstable);
  EXPECT_TRUE(json::parse(readText(dir / "summary.json"))["dt_limits"]["contact"].is_null());
}

}  // namespace
}  // namespace demsph::verification
