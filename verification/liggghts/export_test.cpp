// The LIGGGHTS deck of `demsph export liggghts` states the case's numbers: each mapping checked by number
// against the case (docs/liggghts.md's table), the atoms LIGGGHTS' lattice + region commands create against
// the demsph scene's latticePositions (the independent oracle: same count, same positions), and each
// refusal's message (JSON path and what LIGGGHTS lacks).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cases/json_reader.hpp"
#include "cases/liggghts_export.hpp"
#include "liggghts/liggghts_cases.hpp"
#include "run/scene.hpp"

namespace demsph {
namespace {

using cases::Vec3;
using Tokens = std::vector<std::string>;

/// The deck's commands, comments stripped, split on blanks; in deck order.
std::vector<Tokens> commands(const std::string& deck) {
  std::vector<Tokens> out;
  std::istringstream in(deck);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    Tokens t;
    for (std::string w; words >> w;) t.push_back(w);
    if (!t.empty()) out.push_back(t);
  }
  return out;
}

/// Every command whose first tokens are `prefix`.
std::vector<Tokens> find(const std::string& deck, const Tokens& prefix) {
  std::vector<Tokens> out;
  for (const Tokens& t : commands(deck)) {
    if (t.size() < prefix.size()) continue;
    bool match = true;
    for (std::size_t i = 0; i < prefix.size(); ++i) match = match && t[i] == prefix[i];
    if (match) out.push_back(t);
  }
  return out;
}

/// The one command with that prefix (a test failure if there is not exactly one).
Tokens one(const std::string& deck, const Tokens& prefix) {
  const std::vector<Tokens> all = find(deck, prefix);
  EXPECT_EQ(all.size(), 1u) << "commands starting with '" << prefix[0]
                            << (prefix.size() > 1 ? " " + prefix[1] : "") << "'";
  return all.empty() ? Tokens{} : all[0];
}

double number(const std::string& s) {
  return std::stod(s);
}

cases::LiggghtsDeck exportCouette(const verification::CouetteSize& s = {}) {
  return cases::exportLiggghts(verification::couetteCase(s));
}

TEST(LiggghtsExport, PairStyleIsArtificialViscosityWithTheKernelAndSmoothingLength) {
  const cases::LiggghtsDeck deck = exportCouette();
  // h = h_ratio l = 1.5 × 1e-6 m, printed as the shortest round-trip text.
  EXPECT_EQ(one(deck.text, {"pair_style"}),
            (Tokens{"pair_style", "sph/artVisc/tensCorr", "cubicspline", "1.5e-06", "artVisc"}));
  EXPECT_EQ(one(deck.text, {"fix", "density"}),
            (Tokens{"fix", "density", "all", "sph/density/continuity", "sphkernel", "cubicspline"}));
  EXPECT_EQ(one(deck.text, {"pair_coeff"}), (Tokens{"pair_coeff", "*", "*"}));
}

TEST(LiggghtsExport, WendlandC2MapsToLiggghtsWendland) {
  cases::CaseDef def = verification::couetteCase();
  def.model.kernel = kernels::byName<kernels::SmoothingKernels>("wendland_c2");
  const std::string text = cases::exportLiggghts(def).text;
  EXPECT_EQ(one(text, {"pair_style"})[2], "wendland");
  EXPECT_EQ(one(text, {"fix", "density"}).back(), "wendland");
}

TEST(LiggghtsExport, MassIsRho0TimesSpacingCubed) {
  const Tokens mass = one(exportCouette().text, {"mass"});
  ASSERT_EQ(mass.size(), 3u);
  EXPECT_EQ(mass[1], "*");
  EXPECT_DOUBLE_EQ(number(mass[2]), 1130.0 * 1e-18);  // ρ0 l³, kg
}

TEST(LiggghtsExport, PerTypePropertiesCarrySoundSpeedSmoothingLengthAndViscosity) {
  const cases::LiggghtsDeck deck = exportCouette();
  const int types = 3;                        // fluid + two walls
  const double c0 = std::sqrt(1e7 / 1130.0);  // sqrt(χ B / ρ0), χ = 1: 94.07 m/s as in couette.in
  const std::map<std::string, double> expected{
      {"speedOfSound", c0}, {"sl", 1.5e-6}, {"artViscAlpha", 12.0}, {"artViscBeta", 0.0}};
  for (const auto& [name, value] : expected) {
    const std::vector<Tokens> all = find(deck.text, {"fix"});
    const Tokens* found = nullptr;
    for (const Tokens& t : all)
      if (t.size() > 4 && t[3] == "property/global" && t[4] == name) found = &t;
    ASSERT_NE(found, nullptr) << name;
    ASSERT_EQ(found->size(), 6u + types) << name;
    EXPECT_EQ((*found)[5], "peratomtype");
    for (int k = 0; k < types; ++k) EXPECT_EQ(number((*found)[6 + k]), value) << name << " type " << k + 1;
  }
  EXPECT_DOUBLE_EQ(deck.soundSpeed * deck.soundSpeed * 1130.0, 1e7);
  // η_art: demsph's default 0.01 h² = 2.25e-14 m², a scalar.
  const Tokens eta = one(deck.text, {"fix", "m5"});
  ASSERT_EQ(eta.size(), 7u);
  EXPECT_EQ(eta[4], "artViscEta");
  EXPECT_DOUBLE_EQ(number(eta[6]), 0.01 * 1.5e-6 * 1.5e-6);
}

TEST(LiggghtsExport, ExplicitArtificialViscosityPassesThrough) {
  cases::CaseDef def = verification::couetteCase();
  def.fluid->artificialViscosity = cases::ArtificialViscosityDef{0.7, 0.25, 3.5e-15};
  const std::string text = cases::exportLiggghts(def).text;
  EXPECT_EQ(number(one(text, {"fix", "m3"})[6]), 0.7);
  EXPECT_EQ(number(one(text, {"fix", "m4"})[6]), 0.25);
  EXPECT_EQ(number(one(text, {"fix", "m5"})[6]), 3.5e-15);
}

TEST(LiggghtsExport, TaitConstantsAreBRho0AndChi) {
  cases::CaseDef def = verification::couetteCase();
  def.fluid->eos.chi = 7.0;
  const Tokens p = one(cases::exportLiggghts(def).text, {"fix", "pressure"});
  ASSERT_EQ(p.size(), 8u);
  EXPECT_EQ(p[4], "Tait");
  EXPECT_EQ(number(p[5]), 1e7);   // B [Pa]
  EXPECT_EQ(number(p[6]), 1130);  // ρ0 [kg/m³]
  EXPECT_EQ(number(p[7]), 7);     // γ = χ
}

TEST(LiggghtsExport, LinearEosIsTaitWithGammaOneAndChiB) {
  // demsph linear: p = c² (ρ − ρ0), c² = χ B/ρ0. LIGGGHTS Tait: p = B'((ρ/ρ0)^γ − 1). Check the deck's B', γ
  // reproduce p at a few densities.
  cases::CaseDef def = verification::couetteCase();
  def.model.eos = kernels::byName<kernels::EquationsOfState>("linear");
  def.fluid->eos.chi = 7.0;
  const Tokens p = one(cases::exportLiggghts(def).text, {"fix", "pressure"});
  ASSERT_EQ(p.size(), 8u);
  const double B = number(p[5]), rho0 = number(p[6]), gamma = number(p[7]);
  EXPECT_EQ(gamma, 1.0);
  const double c2 = 7.0 * 1e7 / 1130.0;
  for (double rho : {1100.0, 1130.0, 1150.0, 1200.0}) {
    const double linear = c2 * (rho - 1130.0), tait = B * (std::pow(rho / rho0, gamma) - 1.0);
    EXPECT_NEAR(tait, linear, 1e-12 * 7e7) << "rho = " << rho;  // round-off of B/ρ0 vs c² only
  }
}

TEST(LiggghtsExport, TimestepIsTimeDtAndRunIsRoundedEndOverDt) {
  const cases::LiggghtsDeck deck = exportCouette();
  EXPECT_EQ(one(deck.text, {"timestep"}), (Tokens{"timestep", "1e-09"}));
  EXPECT_EQ(one(deck.text, {"run"}), (Tokens{"run", "5000"}));  // 5e-6 s / 1e-9 s
  EXPECT_EQ(deck.steps, 5000);
  verification::CouetteSize s;
  s.dt = 3e-9;
  s.end = 1e-8;  // 3.33 steps: 3
  s.interval = 1e-8;
  const cases::LiggghtsDeck odd = exportCouette(s);
  EXPECT_EQ(one(odd.text, {"run"}), (Tokens{"run", "3"}));
  EXPECT_NE(odd.text.find("ends at 9e-09 s"), std::string::npos);  // the deck says it stops short of end
}

TEST(LiggghtsExport, OutputsEveryIntervalOverDtSteps) {
  const cases::LiggghtsDeck deck = exportCouette();  // 2.5e-7 s / 1e-9 s = 250 steps
  EXPECT_EQ(deck.outputEvery, 250);
  EXPECT_EQ(one(deck.text, {"thermo"}), (Tokens{"thermo", "250"}));
}

TEST(LiggghtsExport, BoxIsTheDomainWithItsPeriodicAxes) {
  const std::string text = exportCouette().text;
  EXPECT_EQ(one(text, {"boundary"}), (Tokens{"boundary", "p", "f", "p"}));
  EXPECT_EQ(one(text, {"region", "box"}), (Tokens{"region", "box", "block", "0", "2e-05", "-3e-06", "1.3e-05",
                                                  "0", "1e-05", "units", "box"}));
  EXPECT_EQ(one(text, {"create_box"}), (Tokens{"create_box", "3", "box"}));
}

/// The lattice sites LIGGGHTS creates from `lattice sc l origin ox oy oz` and a `region block` (inclusive
/// bounds, as LAMMPS' region block tests them): (i + o) l along each axis inside the block.
std::vector<Vec3> liggghtsSites(const Tokens& lattice, const Tokens& region) {
  const double l = number(lattice[2]);
  const Vec3 o(number(lattice[4]), number(lattice[5]), number(lattice[6]));
  const Vec3 lo(number(region[3]), number(region[5]), number(region[7]));
  const Vec3 hi(number(region[4]), number(region[6]), number(region[8]));
  std::array<std::vector<double>, 3> axis;
  for (int k = 0; k < 3; ++k)
    for (long i = long(std::floor(lo[k] / l)) - 2; (i + o[k]) * l <= hi[k] + 2 * l; ++i) {
      const double x = (double(i) + o[k]) * l;
      if (x >= lo[k] && x <= hi[k]) axis[k].push_back(x);
    }
  std::vector<Vec3> sites;
  for (double z : axis[2])
    for (double y : axis[1])
      for (double x : axis[0]) sites.emplace_back(x, y, z);
  return sites;
}

/// For every group: the deck's lattice + region give latticePositions' count and positions (to 1e-9 l).
void expectLatticeMatchesScene(const cases::CaseDef& def) {
  const cases::LiggghtsDeck deck = cases::exportLiggghts(def);
  const std::vector<Tokens> lattices = find(deck.text, {"lattice"});
  const std::vector<Tokens> creates = find(deck.text, {"create_atoms"});
  ASSERT_EQ(lattices.size(), deck.groups.size());
  ASSERT_EQ(creates.size(), deck.groups.size());
  for (std::size_t g = 0; g < deck.groups.size(); ++g) {
    const cases::BoxRegion& r = g == 0 ? def.fluid->region : def.fluid->walls[g - 1].region;
    std::array<std::size_t, 3> layers{};
    const std::vector<Eigen::Vector3d> scene = run::latticePositions(r, def.fluid->spacing, layers);
    EXPECT_EQ(deck.groups[g].layers, layers) << deck.groups[g].name;
    EXPECT_EQ(creates[g][1], std::to_string(deck.groups[g].type));
    const Tokens region = one(deck.text, {"region", creates[g][3]});
    const std::vector<Vec3> sites = liggghtsSites(lattices[g], region);
    ASSERT_EQ(sites.size(), scene.size()) << deck.groups[g].name;
    for (std::size_t i = 0; i < sites.size(); ++i)
      EXPECT_LE((sites[i] - scene[i]).norm(), 1e-9 * def.fluid->spacing)
          << deck.groups[g].name << " atom " << i;
  }
}

TEST(LiggghtsExport, LatticeRegionsCreateTheSceneLatticeOfFluidAndWalls) {
  const cases::CaseDef def = verification::couetteCase();
  expectLatticeMatchesScene(def);
  const cases::LiggghtsDeck deck = cases::exportLiggghts(def);
  ASSERT_EQ(deck.groups.size(), 3u);
  EXPECT_EQ(deck.groups[0].atoms(), 20u * 10u * 10u);  // the fluid: 2000
  EXPECT_EQ(deck.groups[1].atoms(), 20u * 3u * 10u);   // a wall: 600
  EXPECT_EQ(deck.groups[2].atoms(), 20u * 3u * 10u);
}

TEST(LiggghtsExport, LatticeMatchesTheSceneForRegionsOffTheGridAndWithFractionalLayers) {
  // Region corners that are not multiples of l, and extents of 6.75 and 3.4 spacings (6 and 3 whole cells;
  // a LIGGGHTS region of the raw box would hold a seventh layer at lo + 6.5 l).
  cases::CaseDef def = verification::couetteCase();
  def.fluid->region = {Vec3(0.3e-6, 0.25e-6, -0.0e-6), Vec3(7.05e-6, 9.9e-6, 3.4e-6)};
  def.fluid->walls[0].region = {Vec3(1.1e-6, -2.7e-6, 0.2e-6), Vec3(19.0e-6, -0.2e-6, 9.99999e-6)};
  expectLatticeMatchesScene(def);
  EXPECT_EQ(cases::exportLiggghts(def).groups[0].layers, (std::array<std::size_t, 3>{6, 9, 3}));
}

TEST(LiggghtsExport, EachWallIsATypeAndGroupMovingAtItsVelocityWithItsForceRecorded) {
  const cases::LiggghtsDeck deck = exportCouette();
  EXPECT_EQ(one(deck.text, {"group", "fluid"}), (Tokens{"group", "fluid", "type", "1"}));
  EXPECT_EQ(one(deck.text, {"group", "wall_bottom"}), (Tokens{"group", "wall_bottom", "type", "2"}));
  EXPECT_EQ(one(deck.text, {"group", "wall_top"}), (Tokens{"group", "wall_top", "type", "3"}));
  EXPECT_EQ(one(deck.text, {"velocity", "wall_top"}),
            (Tokens{"velocity", "wall_top", "set", "5", "0", "0", "units", "box"}));
  EXPECT_EQ(one(deck.text, {"velocity", "wall_bottom"}),
            (Tokens{"velocity", "wall_bottom", "set", "0", "0", "0", "units", "box"}));
  EXPECT_EQ(one(deck.text, {"fix", "sf_top"}),
            (Tokens{"fix", "sf_top", "wall_top", "setforce", "0", "0", "0"}));
  EXPECT_EQ(one(deck.text, {"fix", "integr"}), (Tokens{"fix", "integr", "all", "nve/sph"}));
  // The setforce fix's record, averaged over every step of each 250-step output interval, into a file.
  EXPECT_EQ(one(deck.text, {"fix", "fav_top"}),
            (Tokens{"fix", "fav_top", "all", "ave/time", "1", "250", "250", "f_sf_top[1]", "f_sf_top[2]",
                    "f_sf_top[3]", "file", "wall_force_top.txt"}));
  EXPECT_EQ(deck.files, (std::vector<std::string>{"wall_force_bottom.txt", "wall_force_top.txt",
                                                  "velocity_profile_profile.txt"}));
  // nve/sph is defined before the walls' setforce fixes: the order of couette.in.
  const std::vector<Tokens> all = commands(deck.text);
  std::size_t integrator = all.size(), firstSetforce = all.size();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].size() > 3 && all[i][3] == "nve/sph") integrator = i;
    if (all[i].size() > 3 && all[i][3] == "setforce" && firstSetforce == all.size()) firstSetforce = i;
  }
  EXPECT_LT(integrator, firstSetforce);
}

TEST(LiggghtsExport, VelocityProfileBinsTheDomainInReducedUnits) {
  const Tokens vp = one(exportCouette().text, {"fix", "vp_profile"});
  EXPECT_EQ(vp, (Tokens{"fix", "vp_profile", "fluid", "ave/spatial", "1", "250", "250", "y", "0", "0.0625",
                        "vx", "units", "reduced", "file", "velocity_profile_profile.txt"}));  // 1/16: 16 bins
}

TEST(LiggghtsExport, VelocityProfileWithARangeStartsAtItsLowerEdge) {
  cases::CaseDef def = verification::couetteCase();
  auto& p = std::get<cases::VelocityProfileMonitor>(def.monitors[0].kind);
  p.bins = 5;
  p.range = std::array<double, 2>{0.0, 10e-6};  // the fluid gap: 5 bins of 2 µm in a 16 µm domain from -3 µm
  const Tokens vp = one(cases::exportLiggghts(def).text, {"fix", "vp_profile"});
  ASSERT_EQ(vp.size(), 15u);
  EXPECT_NEAR(number(vp[8]), 3.0 / 16.0, 1e-15);
  EXPECT_NEAR(number(vp[9]), 2.0 / 16.0, 1e-15);
}

TEST(LiggghtsExport, GravityActsOnTheFluidGroupOnly) {
  cases::CaseDef def = verification::couetteCase();
  EXPECT_TRUE(
      find(cases::exportLiggghts(def).text, {"fix", "gravity"}).empty());  // zero gravity costs nothing
  def.gravity = Vec3(0.0, -3.0, 4.0);                                      // |g| = 5
  const Tokens g = one(cases::exportLiggghts(def).text, {"fix", "gravity"});
  ASSERT_EQ(g.size(), 9u);
  EXPECT_EQ(g[2], "fluid");
  EXPECT_EQ(g[3], "gravity");
  EXPECT_EQ(number(g[4]), 5.0);
  EXPECT_EQ(g[5], "vector");
  EXPECT_NEAR(number(g[6]) * 5.0, 0.0, 1e-15);
  EXPECT_NEAR(number(g[7]) * 5.0, -3.0, 1e-15);
  EXPECT_NEAR(number(g[8]) * 5.0, 4.0, 1e-15);
}

TEST(LiggghtsExport, InitialVelocitiesBecomeVelocitySetCommands) {
  cases::CaseDef def = verification::couetteCase();
  def.fluid->initialVelocity = cases::UniformVelocity{Vec3(0.25, -1.5, 0)};
  EXPECT_EQ(one(cases::exportLiggghts(def).text, {"velocity", "fluid"}),
            (Tokens{"velocity", "fluid", "set", "0.25", "-1.5", "0", "units", "box"}));
  def.fluid->initialVelocity = cases::ShearWaveVelocity{0.5, 0, 1, 8e-6};
  std::string text = cases::exportLiggghts(def).text;
  EXPECT_EQ(one(text, {"variable", "v_init"}),
            (Tokens{"variable", "v_init", "atom", "0.5*sin(2*PI*(y-(-3e-06))/8e-06)"}));
  EXPECT_EQ(one(text, {"velocity", "fluid"}),
            (Tokens{"velocity", "fluid", "set", "v_v_init", "0", "0", "units", "box"}));
  def.fluid->initialVelocity = cases::LinearShearVelocity{2e5, 2, 0, 1e-5};
  text = cases::exportLiggghts(def).text;
  EXPECT_EQ(one(text, {"variable", "v_init"}), (Tokens{"variable", "v_init", "atom", "2e+05*(x-(1e-05))"}));
  EXPECT_EQ(one(text, {"velocity", "fluid"}),
            (Tokens{"velocity", "fluid", "set", "0", "0", "v_v_init", "units", "box"}));
}

TEST(LiggghtsExport, WritesTheDeckToInLiggghts) {
  const cases::LiggghtsDeck deck = exportCouette();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "demsph_liggghts_export_test";
  std::filesystem::remove_all(dir);
  const std::filesystem::path file = cases::writeLiggghtsDeck(deck, dir / "sub");
  EXPECT_EQ(file, dir / "sub" / "in.liggghts");
  std::ifstream in(file, std::ios::binary);
  const std::string back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(back, deck.text);
  std::filesystem::remove_all(dir);
}

// ---- refusals: each names the JSON path and what LIGGGHTS lacks -----------------------------------------

void expectRefused(const cases::CaseDef& def, const std::string& prefix, const std::string& reason) {
  try {
    (void)cases::exportLiggghts(def);
    ADD_FAILURE() << "exported a case that should be refused (" << prefix << ")";
  } catch (const cases::CaseError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

TEST(LiggghtsExportRefuses, BodiesBecauseLiggghtsHasNoPolyhedra) {
  cases::CaseDef def = verification::couetteCase();
  def.bodies.push_back(cases::BodyDef{});
  def.bodies.back().name = "cube";
  expectRefused(def, "case.json: /bodies: ", "LIGGGHTS has no convex polyhedra");
}

TEST(LiggghtsExportRefuses, MorrisViscosityBecauseLiggghtsHasOnlyArtificialViscosity) {
  cases::CaseDef def = verification::couetteCase();
  def.model.viscosity = kernels::byName<kernels::Viscosities>("morris");
  def.fluid->viscosity = 0.09;
  expectRefused(def, "case.json: /model/viscosity: \"morris\" is not representable in LIGGGHTS",
                "no physical (Morris) viscous term");
}

TEST(LiggghtsExportRefuses, QuinticSplineBecauseLiggghtsHasNone) {
  cases::CaseDef def = verification::couetteCase();
  def.model.kernel = kernels::byName<kernels::SmoothingKernels>("quintic_spline");
  expectRefused(def, "case.json: /model/kernel: \"quintic_spline\" is not representable in LIGGGHTS",
                "no quintic spline kernel");
}

TEST(LiggghtsExportRefuses, HydrostaticInitialDensity) {
  cases::CaseDef def = verification::couetteCase();
  def.fluid->initialDensity = cases::InitialDensity::Hydrostatic;
  expectRefused(def, "case.json: /fluid/initial_density: \"hydrostatic\" is not representable in LIGGGHTS",
                "one density for all particles");
}

TEST(LiggghtsExportRefuses, AnAutomaticTimeStepAndSaysWhereToStart) {
  cases::CaseDef def = verification::couetteCase();
  def.time->dt.reset();
  // t = 0 limits: acoustic 0.25 h/(c + 5 m/s) = 3.78e-09 s; viscous 0.125 h²/(α h c/20) = 3.322e-09 s.
  expectRefused(def, "case.json: /time: the LIGGGHTS export needs a fixed \"dt\"", "3.322e-09 s");
}

TEST(LiggghtsExportRefuses, AWallOutsideTheDomain) {
  cases::CaseDef def = verification::couetteCase();
  def.fluid->walls[1].region.hi[1] += 1e-6;
  expectRefused(def, "case.json: /fluid/walls/1/region: wall \"top\" reaches outside the domain along y",
                "only inside its simulation box");
}

TEST(LiggghtsExportRefuses, AWallNameThatIsNoLiggghtsId) {
  cases::CaseDef def = verification::couetteCase();
  def.fluid->walls[0].name = "bottom plate";
  expectRefused(def, "case.json: /fluid/walls/0/name: ", "cannot name a LIGGGHTS group");
}

// ---- a DEM case of true spheres (docs/liggghts.md, "Spheres") -------------------------------------------

/// Three free spheres of two materials: a (E 1e8, e 0.9) and b, c (E 2e8, e 0.5); c in a different density.
cases::CaseDef threeSpheres() {
  cases::CaseDef def;
  def.file = "spheres.json";
  def.name = "three_spheres";
  def.model.normalLaw = kernels::byName<kernels::NormalLaws>("hertz_liggghts");
  def.model.friction = kernels::byName<kernels::FrictionLaws>("none");
  auto sphere = [&](const char* name, double r, const Vec3& x, const Vec3& v, double E, double e,
                    double rho) {
    cases::BodyDef b;
    b.name = name;
    b.shape.kind = cases::SphereShape{r};
    b.position = x;
    b.velocity = v;
    b.density = rho;
    kernels::Material m;
    m.E = E;
    m.nu = 0.3;
    m.restitution = e;
    b.material = m;
    def.bodies.push_back(b);
  };
  sphere("a", 1e-3, Vec3(-2e-3, 0, 0), Vec3(1, 0, 0), 1e8, 0.9, 2500);
  sphere("b", 0.5e-3, Vec3(0, 0, 0), Vec3(0, 0, 0), 2e8, 0.5, 2500);
  sphere("c", 0.5e-3, Vec3(2e-3, 1e-3, 0), Vec3(0, -2, 0.5), 2e8, 0.5, 4000);
  def.time = cases::TimeDef{};
  def.time->end = 1e-4;
  def.time->dt = 1e-8;
  def.output.interval = 1e-6;
  cases::MonitorDef f;
  f.name = "fa";
  f.path = "/monitors/fa";
  f.kind = cases::BodyForceMonitor{"a"};
  cases::MonitorDef v;
  v.name = "vc";
  v.path = "/monitors/vc";
  v.kind = cases::BodyVelocityMonitor{"c"};
  cases::MonitorDef n;
  n.name = "n";
  n.path = "/monitors/n";
  n.kind = cases::ContactCountMonitor{};
  def.monitors = {f, n, v};
  return def;
}

TEST(LiggghtsExportSpheres, EachSphereIsAnAtomOfItsMaterialsTypeWithItsSizeDensityAndVelocity) {
  const cases::LiggghtsDeck deck = cases::exportLiggghts(threeSpheres());
  EXPECT_EQ(one(deck.text, {"atom_style"}), (Tokens{"atom_style", "granular"}));
  EXPECT_EQ(one(deck.text, {"create_box"}), (Tokens{"create_box", "2", "box"}));  // two distinct materials
  const auto atoms = find(deck.text, {"create_atoms"});
  ASSERT_EQ(atoms.size(), 3u);
  EXPECT_EQ(atoms[0], (Tokens{"create_atoms", "1", "single", "-0.002", "0", "0", "units", "box"}));
  EXPECT_EQ(atoms[1][1], "2");
  EXPECT_EQ(atoms[2], (Tokens{"create_atoms", "2", "single", "0.002", "0.001", "0", "units", "box"}));
  EXPECT_EQ(one(deck.text, {"set", "atom", "1"}),
            (Tokens{"set", "atom", "1", "diameter", "0.002", "density", "2500"}));
  EXPECT_EQ(one(deck.text, {"set", "atom", "3"}),
            (Tokens{"set", "atom", "3", "diameter", "0.001", "density", "4000"}));
  EXPECT_EQ(one(deck.text, {"velocity", "b3"}),
            (Tokens{"velocity", "b3", "set", "0", "-2", "0.5", "units", "box"}));
  EXPECT_EQ(one(deck.text, {"group", "b2"}), (Tokens{"group", "b2", "id", "2"}));
  ASSERT_EQ(deck.groups.size(), 3u);
  EXPECT_EQ(deck.groups[2].type, 2);
  EXPECT_EQ(deck.groups[2].atoms(), 1u);
  // Materials per type; the pair's restitution the mean of the two (kernels/contact/material.hpp).
  EXPECT_EQ(one(deck.text, {"fix", "m1"}), (Tokens{"fix", "m1", "all", "property/global", "youngsModulus",
                                                   "peratomtype", "1e+08", "2e+08"}));
  EXPECT_EQ(one(deck.text, {"fix", "m3"}),
            (Tokens{"fix", "m3", "all", "property/global", "coefficientRestitution", "peratomtypepair", "2",
                    "0.9", "0.7", "0.7", "0.5"}));
  EXPECT_EQ(one(deck.text, {"pair_style"}),
            (Tokens{"pair_style", "gran", "model", "hertz", "tangential", "history"}));
  EXPECT_EQ(one(deck.text, {"fix", "integr"}), (Tokens{"fix", "integr", "all", "nve/sphere"}));
  EXPECT_EQ(one(deck.text, {"timestep"}), (Tokens{"timestep", "1e-08"}));
  EXPECT_EQ(one(deck.text, {"run"}), (Tokens{"run", "10000"}));
  EXPECT_TRUE(find(deck.text, {"fix", "gravity"}).empty());
}

TEST(LiggghtsExportSpheres, BodyMonitorsBecomePrintFilesEveryOutputInterval) {
  const cases::LiggghtsDeck deck = cases::exportLiggghts(threeSpheres());
  EXPECT_EQ(deck.files, (std::vector<std::string>{"monitor_fa.txt", "monitor_vc.txt"}));
  EXPECT_EQ(one(deck.text, {"variable", "fa_x"}), (Tokens{"variable", "fa_x", "equal", "fx[1]"}));
  EXPECT_EQ(one(deck.text, {"variable", "vc_z"}), (Tokens{"variable", "vc_z", "equal", "vz[3]"}));
  const Tokens print = one(deck.text, {"fix", "p_vc"});
  ASSERT_GE(print.size(), 5u);
  EXPECT_EQ(print[3], "print");
  EXPECT_EQ(print[4], "100");  // output.interval / dt
  EXPECT_NE(deck.text.find("file monitor_vc.txt"), std::string::npos);
  EXPECT_NE(deck.text.find("monitor \"n\" has no LIGGGHTS counterpart"), std::string::npos);
}

TEST(LiggghtsExportSpheres, TheBoxIsTheBodiesReachOrTheDomain) {
  cases::CaseDef def = threeSpheres();
  // Without a domain: the reach r + |v| end beyond each centre, widened by 10 % of the extent. Along x: a
  // reaches down to −2e-3 − 1e-3 − 1e-4 = −3.1e-3; c up to 2e-3 + 0.5e-3 + |v_c| 1e-4 = 2.7062e-3.
  const double vc = std::sqrt(4.0 + 0.25), xlo = -3.1e-3, xhi = 2.5e-3 + vc * 1e-4;
  const Tokens region = one(cases::exportLiggghts(def).text, {"region", "box"});
  ASSERT_EQ(region.size(), 11u);
  EXPECT_NEAR(number(region[3]), xlo - 0.1 * (xhi - xlo), 1e-15);
  EXPECT_NEAR(number(region[4]), xhi + 0.1 * (xhi - xlo), 1e-15);
  EXPECT_EQ(one(cases::exportLiggghts(def).text, {"boundary"}), (Tokens{"boundary", "f", "f", "f"}));
  def.domain = cases::DomainDef{};
  def.domain->lo = Vec3(-5e-3, -5e-3, -5e-3);
  def.domain->hi = Vec3(5e-3, 5e-3, 5e-3);
  def.domain->periodic = {true, false, false};
  const std::string text = cases::exportLiggghts(def).text;
  EXPECT_EQ(one(text, {"region", "box"}), (Tokens{"region", "box", "block", "-0.005", "0.005", "-0.005",
                                                  "0.005", "-0.005", "0.005", "units", "box"}));
  EXPECT_EQ(one(text, {"boundary"}), (Tokens{"boundary", "p", "f", "f"}));
  def.gravity = Vec3(0, 0, -9.81);
  EXPECT_EQ(one(cases::exportLiggghts(def).text, {"fix", "gravity"}),
            (Tokens{"fix", "gravity", "all", "gravity", "9.81", "vector", "0", "0", "-1"}));
}

TEST(LiggghtsExportRefuses, WhatTheSphereDeckCannotSay) {
  cases::CaseDef def = threeSpheres();
  def.model.normalLaw = kernels::byName<kernels::NormalLaws>("generalized_hertz");
  expectRefused(def, "spheres.json: /model/normal_law: ",
                "LIGGGHTS' `pair gran model hertz` is demsph's \"hertz_liggghts\"");
  def = threeSpheres();
  def.bodies[1].shape.kind = cases::CubeShape{1e-3};
  expectRefused(
      def, "spheres.json: /bodies/1/shape: ", "body \"b\" is a \"cube\": LIGGGHTS has no convex polyhedra");
  def = threeSpheres();
  def.bodies[2].motion = cases::FixedMotion{};
  expectRefused(def, "spheres.json: /bodies/2/motion: ", "free spheres only");
  def = threeSpheres();
  def.bodies[0].angularVelocity = Vec3(0, 0, 1);
  expectRefused(def, "spheres.json: /bodies/0/angular_velocity: ", "an initial spin is not exported");
  def = threeSpheres();
  def.model.friction = kernels::byName<kernels::FrictionLaws>("smoothed_coulomb");
  def.bodies[0].material->friction = 0.3;
  expectRefused(def,
                "spheres.json: /bodies/0/material/friction: ", "not demsph's history-free smoothed Coulomb");
  def.bodies[0].material->friction = 0.0;  // smoothed_coulomb with mu = 0 everywhere is frictionless
  EXPECT_NO_THROW((void)cases::exportLiggghts(def));
  def = threeSpheres();
  def.time->dt.reset();
  expectRefused(def, "spheres.json: /time: ", "the LIGGGHTS export needs a fixed \"dt\"");
  def = threeSpheres();
  def.monitors[0].name = "force-a";
  expectRefused(def, "spheres.json: /monitors/fa: ", "cannot name a LIGGGHTS variable");
}

}  // namespace
}  // namespace demsph
