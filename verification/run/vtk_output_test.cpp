// The output writers read back by independent readers: the .vtp through the tests' own XML reader
// (mini_xml.hpp) value for value, the .pvd entry for entry; every writer refuses a non-finite value.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "io/number_format.hpp"
#include "io/series_csv.hpp"
#include "io/summary.hpp"
#include "io/vtk.hpp"
#include "mini_xml.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

namespace fs = std::filesystem;

template <class Real>
std::vector<Real> numbers(const std::string& text) {
  std::vector<Real> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    Real x{};
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
    if (ec != std::errc() || end != token.data() + token.size())
      throw std::runtime_error("not a number: " + token);
    out.push_back(x);
  }
  return out;
}

template <class Real>
struct Particles {
  std::vector<Eigen::Matrix<Real, 3, 1>> x, v;
  std::vector<Real> rho, p;
  io::ParticleArrays<Real> view() const { return {x, v, rho, p}; }
};

/// Values spread over many magnitudes and signs (fixed seed), so a lossy format would show.
template <class Real>
Particles<Real> sample(std::size_t n) {
  std::mt19937_64 rng(2016);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 6);
  auto draw = [&] { return Real(unit(rng) * std::pow(10.0, exponent(rng))); };
  Particles<Real> s;
  for (std::size_t i = 0; i < n; ++i) {
    s.x.emplace_back(draw(), draw(), draw());
    s.v.emplace_back(draw(), draw(), draw());
    s.rho.push_back(Real(1130) + draw());
    s.p.push_back(draw());
  }
  s.x[0] = {Real(0), Real(-0.0), std::numeric_limits<Real>::denorm_min()};
  s.v[0] = {std::numeric_limits<Real>::max(), std::numeric_limits<Real>::lowest(),
            std::numeric_limits<Real>::min()};
  return s;
}

template <class Real>
void expectReadsBack(const Particles<Real>& s, double time, const fs::path& file) {
  const XmlElement root = parseXml(readText(file));
  ASSERT_EQ(root.name, "VTKFile");
  EXPECT_EQ(root.attr("type"), "PolyData");
  const XmlElement& polyData = root.one("PolyData");
  const auto timeValue = numbers<double>(polyData.one("FieldData").one("DataArray").text);
  ASSERT_EQ(timeValue.size(), 1u);
  EXPECT_EQ(timeValue[0], time);
  const XmlElement& piece = polyData.one("Piece");
  const std::size_t n = s.x.size();
  EXPECT_EQ(piece.attr("NumberOfPoints"), std::to_string(n));
  EXPECT_EQ(piece.attr("NumberOfVerts"), std::to_string(n));
  const std::string type = std::is_same_v<Real, float> ? "Float32" : "Float64";

  auto array = [&](const XmlElement& parent, const std::string& name) -> const XmlElement& {
    for (const XmlElement* a : parent.all("DataArray"))
      if (a->attr("Name") == name) return *a;
    throw std::runtime_error("no DataArray " + name);
  };
  auto expectVectors = [&](const XmlElement& a, const std::vector<Eigen::Matrix<Real, 3, 1>>& expected) {
    EXPECT_EQ(a.attr("type"), type);
    EXPECT_EQ(a.attr("NumberOfComponents"), "3");
    const std::vector<Real> got = numbers<Real>(a.text);
    ASSERT_EQ(got.size(), 3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(got[3 * i + k], expected[i][k]) << a.attr("Name") << " " << i << " " << k;
        EXPECT_EQ(std::signbit(got[3 * i + k]), std::signbit(expected[i][k]));
      }
  };
  auto expectScalars = [&](const XmlElement& a, const std::vector<Real>& expected) {
    EXPECT_EQ(a.attr("type"), type);
    const std::vector<Real> got = numbers<Real>(a.text);
    ASSERT_EQ(got.size(), n);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(got[i], expected[i]) << a.attr("Name") << " " << i;
  };
  expectVectors(array(piece.one("Points"), "position"), s.x);
  const XmlElement& pointData = piece.one("PointData");
  expectVectors(array(pointData, "velocity"), s.v);
  expectScalars(array(pointData, "density"), s.rho);
  expectScalars(array(pointData, "pressure"), s.p);
  // One vertex cell per particle: connectivity 0 … n−1, offsets 1 … n.
  const auto connectivity = numbers<long>(array(piece.one("Verts"), "connectivity").text);
  const auto offsets = numbers<long>(array(piece.one("Verts"), "offsets").text);
  ASSERT_EQ(connectivity.size(), n);
  ASSERT_EQ(offsets.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(connectivity[i], long(i));
    EXPECT_EQ(offsets[i], long(i + 1));
  }
}

TEST(VtkOutput, EveryValueOfADoubleStateReadsBackExactly) {
  const fs::path dir = freshDir();
  const auto s = sample<double>(37);
  io::writeFluidVtp<double>(dir / "a.vtp", s.view(), 1.25e-7);
  expectReadsBack(s, 1.25e-7, dir / "a.vtp");
  EXPECT_FALSE(fs::exists(dir / "a.vtp.tmp"));
}

TEST(VtkOutput, EveryValueOfAFloatStateReadsBackExactly) {
  const fs::path dir = freshDir();
  const auto s = sample<float>(37);
  io::writeFluidVtp<float>(dir / "a.vtp", s.view(), 0.1);
  expectReadsBack(s, 0.1, dir / "a.vtp");
}

TEST(VtkOutput, CollectionListsEveryFileWithItsTime) {
  const fs::path dir = freshDir();
  io::PvdCollection pvd(dir / "fluid.pvd");
  const double times[] = {0.0, 1e-9, 2.5e-9, 1e-8 / 3.0};
  for (std::size_t i = 0; i < 4; ++i) pvd.add(times[i], io::fluidVtpName(i));
  const XmlElement root = parseXml(readText(dir / "fluid.pvd"));
  EXPECT_EQ(root.attr("type"), "Collection");
  const auto sets = root.one("Collection").all("DataSet");
  ASSERT_EQ(sets.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(sets[i]->attr("file"), io::fluidVtpName(i));
    EXPECT_EQ(numbers<double>(sets[i]->attr("timestep"))[0], times[i]);  // exact: shortest round-trip text
  }
  EXPECT_EQ(io::fluidVtpName(12), "fluid_000012.vtp");
}

// A collection of two parts per time (scene.pvd of a coupled run): after every addParts the file on disk is a
// whole collection holding every time so far, each with part 0 and part 1 in that order and its own time.
TEST(VtkOutput, CollectionOfPartsIsWholeAfterEveryAdd) {
  const fs::path dir = freshDir();
  io::PvdCollection pvd(dir / "scene.pvd");
  const double times[] = {0.0, 1e-9, 2.5e-9};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string parts[] = {io::fluidVtpName(i), io::bodiesVtpName(i)};
    pvd.addParts(times[i], parts);
    const XmlElement root = parseXml(readText(dir / "scene.pvd"));
    EXPECT_EQ(root.attr("type"), "Collection");
    const auto sets = root.one("Collection").all("DataSet");
    ASSERT_EQ(sets.size(), 2 * (i + 1));
    EXPECT_EQ(pvd.size(), sets.size());
    for (std::size_t k = 0; k <= i; ++k) {
      EXPECT_EQ(sets[2 * k]->attr("part"), "0");
      EXPECT_EQ(sets[2 * k]->attr("file"), io::fluidVtpName(k));
      EXPECT_EQ(sets[2 * k + 1]->attr("part"), "1");
      EXPECT_EQ(sets[2 * k + 1]->attr("file"), io::bodiesVtpName(k));
      for (std::size_t j : {2 * k, 2 * k + 1})
        EXPECT_EQ(numbers<double>(sets[j]->attr("timestep"))[0],
                  times[k]);  // exact: shortest round-trip text
    }
  }
  EXPECT_FALSE(fs::exists(dir / "scene.pvd.tmp"));
  const std::string bad[] = {"a.vtp", "b.vtp"};
  EXPECT_THROW(pvd.addParts(std::numeric_limits<double>::quiet_NaN(), bad), io::OutputError);
  EXPECT_EQ(parseXml(readText(dir / "scene.pvd")).one("Collection").all("DataSet").size(), 6u);
}

TEST(VtkOutput, NonFiniteValuesAreRefusedAndNothingIsWritten) {
  const fs::path dir = freshDir();
  auto s = sample<double>(5);
  s.rho[3] = std::numeric_limits<double>::quiet_NaN();
  try {
    io::writeFluidVtp<double>(dir / "bad.vtp", s.view(), 0.0);
    FAIL() << "expected an OutputError";
  } catch (const io::OutputError& e) {
    EXPECT_TRUE(contains(e.what(), "density of particle 3 is not finite")) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "bad.vtp"));
  s.rho[3] = 1130.0;
  s.v[1][2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(io::writeFluidVtp<double>(dir / "bad.vtp", s.view(), 0.0), io::OutputError);
  EXPECT_FALSE(fs::exists(dir / "bad.vtp"));
}

TEST(SeriesOutput, RowsAreExactAndNonFiniteValuesAreRefused) {
  const fs::path dir = freshDir();
  io::SeriesWriter series(dir / "series.csv", {"a", "b_x"});
  const double row1[] = {0.1, -1e-300};
  series.row(0.0, row1);
  const double bad[] = {1.0, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(series.row(1.0, bad), io::OutputError);
  const double wrongCount[] = {1.0};
  EXPECT_THROW(series.row(1.0, wrongCount), io::OutputError);
  EXPECT_EQ(readText(dir / "series.csv"), "time,a,b_x\n0,0.1,-1e-300\n");
  EXPECT_EQ(series.rows(), 1u);
}

TEST(SummaryOutput, NonFiniteValuesAreRefusedAndAnInfiniteLimitIsNull) {
  io::RunSummary s;
  s.caseName = "c";
  s.dtAcoustic = 1e-9;
  s.dtViscous = std::numeric_limits<double>::infinity();  // no viscosity: no limit
  s.dtForce = 2e-9;
  s.monitors.push_back(io::MonitorResult{"e", "J", true, {1.0}, {2.0}, {}, {}});
  const auto j = io::summaryJson(s);
  EXPECT_TRUE(j["dt_limits"]["viscous"].is_null());
  EXPECT_EQ(j["dt_limits"]["acoustic"], 1e-9);
  EXPECT_EQ(j["monitors"]["e"]["final"], 2.0);
  s.maxMach = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(io::summaryJson(s), io::OutputError);
  s.maxMach = 0.0;
  s.monitors[0].final = {std::numeric_limits<double>::infinity()};
  EXPECT_THROW(io::summaryJson(s), io::OutputError);
}

}  // namespace
}  // namespace demsph::verification
