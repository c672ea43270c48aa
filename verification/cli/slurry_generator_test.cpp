// `demsph generate slurry` (reference/cases/slurry_generator.cpp), against values it does not compute itself:
// the grains it writes are rebuilt by the case reader and checked with the exact overlap (geometry::overlap,
// the brute-force level: every pair at every periodic image), their volumes summed against φ V, and the
// same spec read twice must give the same bytes. Impossible requests are refused at their JSON path with
// what to change.
#include "cases/slurry_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>

#include "cases/case_reader.hpp"
#include "cases/json_reader.hpp"
#include "geometry/closest_point.hpp"
#include "geometry/overlap.hpp"

namespace {

using namespace demsph;
using nlohmann::json;

const std::string kSpecFile = std::string(DEMSPH_SOURCE_DIR) + "/data/slurry/lapping_phi10.json";

json shippedSpec() {
  return cases::loadJsonFile(kSpecFile);
}

json generate(const json& spec) {
  return cases::generateSlurryCase(cases::parseSlurrySpec(spec, "spec.json"), "spec.json");
}

std::string refusal(const json& spec) {
  try {
    generate(spec);
  } catch (const cases::CaseError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SlurryGenerator, SameSpecSameBytesAnotherSeedAnotherCase) {
  const std::string a = cases::slurryCaseText(generate(shippedSpec()));
  const std::string b =
      cases::slurryCaseText(cases::generateSlurryCase(cases::readSlurrySpec(kSpecFile), "spec.json"));
  EXPECT_EQ(a, b);
  json other = shippedSpec();
  other["grains"]["seed"] = 20;
  EXPECT_NE(a, cases::slurryCaseText(generate(other)));
}

// Every grain's seed survives a tool that reads JSON numbers as doubles (jq 1.6, which the docs' scripts use
// to edit cases; RFC 8259, section 6): below 2^53, so the double is the integer and the grain the case reader
// builds is the one the generator placed. (A seed above 2^53, as a raw mt19937_64 draw nearly always is, was
// rounded by jq and gave another shape, overlapping its neighbours by 0.6 of a radius.)
TEST(SlurryGenerator, GrainSeedsSurviveADoubleRoundTrip) {
  const json doc = generate(shippedSpec());
  int grains = 0;
  for (const json& b : doc["bodies"]) {
    if (!b["shape"].contains("seed")) continue;
    const std::uint64_t seed = b["shape"]["seed"].get<std::uint64_t>();
    EXPECT_LT(seed, std::uint64_t{1} << 53) << b["name"];
    EXPECT_EQ(static_cast<std::uint64_t>(static_cast<double>(seed)), seed) << b["name"];
    ++grains;
  }
  EXPECT_GT(grains, 0);
}

TEST(SlurryGenerator, GrainsFillTheAskedFractionApartAndClearOfThePlates) {
  const json spec = shippedSpec();
  const json doc = generate(spec);
  const cases::CaseDef def = cases::parseCase(doc, "slurry.json", ".");
  const double s = spec["gap"]["height"], lx = spec["gap"]["length"][0], lz = spec["gap"]["length"][1];
  const double l = spec["fluid"]["spacing"];
  const double clearance = 0.25 * l;  // the documented default
  std::vector<geometry::ConvexPolyhedron> grains;
  double volume = 0.0, largest = 0.0;
  for (const cases::BodyDef& b : def.bodies) {
    if (b.name.rfind("grain_", 0) != 0) continue;
    EXPECT_TRUE(std::holds_alternative<cases::FreeMotion>(b.motion)) << b.name;
    grains.push_back(cases::buildShape(b.shape, b.name).transformed(geometry::Pose{b.position}));
    volume += grains.back().volume();
    largest = std::max(largest, grains.back().volume());
    // Clear of both plates by the clearance (every vertex; the plates' faces are y = 0 and y = s).
    for (const auto& v : grains.back().vertices()) {
      EXPECT_GE(v.y(), clearance * (1 - 1e-9)) << b.name;
      EXPECT_LE(v.y(), s - clearance * (1 - 1e-9)) << b.name;
    }
  }
  // The cost case: about 20 grains.
  EXPECT_GE(grains.size(), 15u);
  EXPECT_LE(grains.size(), 25u);
  // The generator stops at the count nearest φ V: within half the largest grain of it.
  const double target = double(spec["grains"]["volume_fraction"]) * lx * s * lz;
  EXPECT_LE(std::abs(volume - target), 0.5 * largest)
      << "grain volume " << volume << " m^3, phi V " << target;
  // No two grains overlap at any periodic image (exact overlap), and no vertex of one lies within the
  // clearance of another (the distance from a vertex to the other's surface; a necessary part of the
  // clearance).
  int pairs = 0;
  for (std::size_t i = 0; i < grains.size(); ++i)
    for (std::size_t j = i + 1; j < grains.size(); ++j)
      for (int ix = -1; ix <= 1; ++ix)
        for (int iz = -1; iz <= 1; ++iz) {
          const geometry::Vec3 shift(ix * lx, 0.0, iz * lz);
          const auto other = grains[j].transformed(geometry::Pose{shift});
          EXPECT_FALSE(geometry::overlap(grains[i], other).overlapping) << i << " " << j;
          if ((grains[i].centroid() - other.centroid()).norm() >
              grains[i].boundingRadius() + other.boundingRadius() + clearance)
            continue;
          ++pairs;
          for (const auto& v : grains[i].vertices())
            EXPECT_GE(geometry::closestPoint(other, v).distance, clearance * (1 - 1e-9)) << i << " " << j;
        }
  EXPECT_GT(pairs, 0) << "no pair close enough to test the clearance: the check would be empty";
}

TEST(SlurryGenerator, WritesTheProcessMonitors) {
  // docs/slurry.md, "Monitors": each plate's relative viscosity with the signs that give +1 for the pure
  // fluid, the workpiece's load split and contact histogram, the grains' statistics and grain contacts.
  const json spec = shippedSpec();
  const cases::CaseDef def = cases::parseCase(generate(spec), "slurry.json", ".");
  const double s = spec["gap"]["height"], lx = spec["gap"]["length"][0], lz = spec["gap"]["length"][1];
  const double V = spec["gap"]["plate_speed"];
  auto find = [&](const std::string& name) -> const cases::MonitorDef& {
    for (const cases::MonitorDef& m : def.monitors)
      if (m.name == name) return m;
    throw std::runtime_error("no monitor " + name);
  };
  for (const auto& [name, body, speed] : {std::tuple{"eta_r_workpiece", "workpiece", V},
                                          std::tuple{"eta_r_lapping_plate", "lapping_plate", -V}}) {
    const auto& eta = std::get<cases::RelativeViscosityMonitor>(find(name).kind);
    EXPECT_EQ(eta.body, body);
    EXPECT_EQ(eta.speed, speed) << name;  // the other plate's velocity relative to this one
    EXPECT_EQ(eta.gap, s);
    EXPECT_DOUBLE_EQ(eta.area, lx * lz);
    EXPECT_EQ(eta.axis, 0);
    ASSERT_TRUE(find(name).reference.has_value());
    EXPECT_EQ(find(name).reference->value, std::vector<double>{1.0});
  }
  const auto& load = std::get<cases::BodyLoadSplitMonitor>(find("workpiece_load").kind);
  EXPECT_EQ(load.body, "workpiece");
  EXPECT_EQ(load.axis, 1);  // normal to the plates
  const auto& hist = std::get<cases::ContactHistogramMonitor>(find("workpiece_contacts").kind);
  EXPECT_EQ(hist.body, "workpiece");
  EXPECT_EQ(hist.range[0], 0.0);
  // 6 π η r_max V, the Stokes drag of the largest grain at the plate speed (the spec's values).
  const double rMax = spec["grains"]["radius"].is_object() ? double(spec["grains"]["radius"]["max"])
                                                           : double(spec["grains"]["radius"]);
  const double eta = def.fluid->viscosity.value();  // PEG300's, the spec's default
  EXPECT_NEAR(hist.range[1], 6.0 * std::numbers::pi * eta * rMax * V, 1e-15 * hist.range[1]);  // rounding
  std::vector<std::string> grainNames;
  for (const cases::BodyDef& b : def.bodies)
    if (b.name.rfind("grain_", 0) == 0) grainNames.push_back(b.name);
  EXPECT_EQ(std::get<cases::BodyStatisticsMonitor>(find("grains").kind).bodies, grainNames);
  EXPECT_EQ(std::get<cases::ContactCountMonitor>(find("grain_contacts").kind).between,
            cases::ContactsBetween::Free);
}

// The case sub-cycles the DEM inside the fluid's step (time.dem_subcycling, read back by the case reader),
// unless the spec's own time section says otherwise; the rest of the spec's time section is copied as given.
TEST(SlurryGenerator, TheCaseSubCyclesTheDemUnlessTheSpecSaysOtherwise) {
  json spec = shippedSpec();
  const cases::CaseDef on = cases::parseCase(generate(spec), "slurry.json", ".");
  ASSERT_TRUE(on.time.has_value());
  EXPECT_TRUE(on.time->demSubcycling);
  EXPECT_EQ(on.time->end, spec["time"]["end"].get<double>());
  spec.erase("time");  // the default time section: sub-cycled too
  EXPECT_TRUE(cases::parseCase(generate(spec), "slurry.json", ".").time->demSubcycling);
  spec["time"] = {{"end", 2e-8}, {"dem_subcycling", false}};
  const cases::CaseDef off = cases::parseCase(generate(spec), "slurry.json", ".");
  EXPECT_FALSE(off.time->demSubcycling);
  EXPECT_EQ(off.time->end, 2e-8);
}

TEST(SlurryGenerator, RefusesWhatItCannotHonourSayingWhatToChange) {
  auto with = [](const char* pointer, json value) {
    json spec = shippedSpec();
    spec[json::json_pointer(pointer)] = std::move(value);
    return spec;
  };
  std::string e = refusal(with("/grains/volume_fraction", 0.5));
  EXPECT_NE(e.find("spec.json: /grains/volume_fraction: expected a volume fraction in (0, 0.3]"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("lower volume_fraction"), std::string::npos) << e;
  e = refusal(with("/gap/height", 3e-6));
  EXPECT_NE(e.find("spec.json: /gap/height: expected a gap wider than the largest grain"), std::string::npos)
      << e;
  EXPECT_NE(e.find("widen the gap"), std::string::npos) << e;
  e = refusal(with("/gap/length", json::array({16.5e-6, 16e-6})));
  EXPECT_NE(e.find("spec.json: /gap/length: expected a length Lx of a whole number of fluid spacings"),
            std::string::npos)
      << e;
  e = refusal(with("/gap/length", json::array({2e-6, 16e-6})));
  EXPECT_NE(e.find("spec.json: /gap/length: expected periodic lengths of at least twice the kernel support"),
            std::string::npos)
      << e;
  // Random sequential addition that cannot go on: 30 % of large grains in a thin gap, few draws.
  json jam = with("/grains/volume_fraction", 0.3);
  jam["grains"]["max_attempts"] = 50;
  e = refusal(jam);
  EXPECT_NE(e.find("spec.json: /grains: could not place grain"), std::string::npos) << e;
  e = refusal(with("/model/kernel", "gaussian"));
  EXPECT_NE(e.find("spec.json: /model/kernel: expected one of"), std::string::npos) << e;
  e = refusal(with("/grains/colour", "green"));
  EXPECT_NE(e.find("spec.json: /grains/colour"), std::string::npos) << e;
}

}  // namespace
