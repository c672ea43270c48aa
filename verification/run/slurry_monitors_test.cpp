// The slurry's monitors (reference/run/monitors.cpp, docs/case-format.md "Monitors"): body_load_split,
// contact_histogram, contact_count's "between", body_statistics and relative_viscosity evaluated by
// DemMonitorSet on scenes whose every number is known by hand (contacts with chosen forces, bodies with
// prescribed velocities), and on a real DEM contact whose force is the generalized Hertz law's closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dem/dem_scenes.hpp"
#include "geometry/shapes.hpp"
#include "run/monitors.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using geometry::Vec3;

cases::MonitorDef monitor(std::string name, cases::MonitorKind kind) {
  cases::MonitorDef m;
  m.name = std::move(name);
  m.kind = std::move(kind);
  return m;
}

dem::Contact contact(std::uint32_t a, std::uint32_t b, const Vec3& normal, double fn,
                     const Vec3& tangential = Vec3::Zero()) {
  dem::Contact c;
  c.a = a;
  c.b = b;
  c.normal = normal;
  c.normalForce = fn;
  c.tangentialForce = tangential;
  return c;
}

/// Bodies 0, 1: the workpiece (a tiled body of two fixed copies); 2, 3, 4: free grains; 5: the lapping plate
/// (prescribed). Unit masses and inertia, at rest unless a test sets their velocities.
struct Scene {
  std::vector<dem::DemBody> bodies;
  std::vector<run::BodyGroup> groups{
      {"workpiece", {0, 1}}, {"grain_0", {2}}, {"grain_1", {3}}, {"grain_2", {4}}, {"lapping_plate", {5}}};
  Scene() : bodies(6) {
    for (dem::DemBody& b : bodies) {
      b.body.mass = 1.0;
      b.body.inertia = Vec3(2.0, 3.0, 4.0);
    }
    bodies[0].body.motion = bodies[1].body.motion = dem::Motion::Fixed;
    bodies[5].body.motion = dem::Motion::Prescribed;
  }
};

/// The contacts of the scene: three with the workpiece (one against each copy, one beyond the histogram's
/// range), one within the workpiece (its two copies: not a contact "with the others"), two between grains,
/// one between a grain and the lapping plate. Forces [N].
std::vector<dem::Contact> sceneContacts() {
  const Vec3 up(0.0, 1.0, 0.0);
  return {contact(0, 2, up, 3e-6, Vec3(1e-7, 0.0, 0.0)),  // on the workpiece (a): −(Fn n − F_t)
          contact(1, 3, up, 5e-6),
          contact(0, 4, up, 9e-6),
          contact(0, 1, up, 7e-6),  // within the workpiece
          contact(2, 3, Vec3(1.0, 0.0, 0.0), 1e-6),
          contact(3, 4, Vec3(0.0, 0.0, 1.0), 2e-6),
          contact(4, 5, up, 4e-6)};
}

TEST(SlurryMonitors, LoadSplitCountsAndHistogramOfAConstructedScene) {
  Scene scene;
  std::vector<cases::MonitorDef> defs;
  defs.push_back(monitor("load", cases::BodyLoadSplitMonitor{"workpiece", 1}));
  defs.push_back(monitor("shear", cases::BodyLoadSplitMonitor{"workpiece", 0}));
  defs.push_back(monitor("grain", cases::BodyLoadSplitMonitor{"grain_0", 1}));
  cases::ContactHistogramMonitor hist;
  hist.body = "workpiece";
  hist.bins = 4;
  hist.range = {0.0, 8e-6};  // bins of 2e-6 N: 3e-6 in bin 1, 5e-6 in bin 2, 9e-6 beyond: the edge bin 3
  defs.push_back(monitor("hits", hist));
  defs.push_back(monitor("all", cases::ContactCountMonitor{cases::ContactsBetween::All}));
  defs.push_back(monitor("free", cases::ContactCountMonitor{cases::ContactsBetween::Free}));
  run::DemMonitorSet set(defs, scene.groups);
  // The fluid's forces on each body, as the coupling adds them [N].
  std::vector<Vec3> loads(6, Vec3::Zero());
  loads[0] = Vec3(2e-7, 1.5e-6, 0.0);
  loads[1] = Vec3(3e-7, 2.5e-6, 0.0);
  loads[2] = Vec3(0.0, -4e-7, 0.0);
  const std::vector<dem::Contact> contacts = sceneContacts();
  set.sample(0.0, scene.bodies, contacts, loads);
  const std::span<const double> v = set.last();
  ASSERT_EQ(set.columns(),
            (std::vector<std::string>{"load_contact", "load_fluid", "shear_contact", "shear_fluid",
                                      "grain_contact", "grain_fluid", "hits", "all", "free"}));
  // By hand: on the workpiece along y, −3e-6 − 5e-6 − 9e-6 (the copies' own contact left out); its fluid
  // part 1.5e-6 + 2.5e-6. Along x, the friction of the first contact on a, +1e-7, and 2e-7 + 3e-7. On
  // grain_0 along y: +3e-6 from the workpiece (b of its contact), none along y from grain_1 (normal x).
  // Sums of three or fewer decimal numbers: equal within their rounding, 1e-15 relative.
  const double tol = 1e-15 * 2e-5;
  EXPECT_NEAR(v[0], -17e-6, tol);
  EXPECT_NEAR(v[1], 4e-6, tol);
  EXPECT_NEAR(v[2], 1e-7, tol);
  EXPECT_NEAR(v[3], 5e-7, tol);
  EXPECT_NEAR(v[4], 3e-6, tol);
  EXPECT_NEAR(v[5], -4e-7, tol);
  EXPECT_EQ(v[6], 3.0);  // the workpiece's contacts with the others
  EXPECT_EQ(v[7], 7.0);
  EXPECT_EQ(v[8], 2.0);  // grain–grain: (2, 3) and (3, 4)

  // The histogram file: one row per call, the time then the bins.
  const std::filesystem::path dir = freshDir("_slurry_hist");
  set.writeHistograms(dir, 0.0);
  set.sample(1e-6, scene.bodies, std::span<const dem::Contact>(contacts).subspan(1, 1), loads);
  set.writeHistograms(dir, 1e-6);
  const auto columns = readSeries(dir / "hits_histogram.csv");
  ASSERT_EQ(columns.size(), 5u);
  EXPECT_EQ(columns.at("time"), (std::vector<double>{0.0, 1e-6}));
  EXPECT_EQ(columns.at("hits_0"), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(columns.at("hits_1"), (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(columns.at("hits_2"), (std::vector<double>{1.0, 1.0}));  // 5e-6 N, alone in the second sample
  EXPECT_EQ(columns.at("hits_3"), (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(set.last()[6], 1.0);
  std::filesystem::remove_all(dir);
}

TEST(SlurryMonitors, StatisticsOfPrescribedVelocitiesAndSpins) {
  Scene scene;
  // v_x = 1, 2, 6 m/s: mean 3, population variance (4 + 1 + 9)/3; v_y = −1, −1, −1: mean −1, spread 0.
  // ω_z = 10, 20, 30 rad/s: mean 20, variance 200/3; ω_x = 0, 0, 3: mean 1, variance (1 + 1 + 4)/3.
  const double vx[3] = {1.0, 2.0, 6.0}, wz[3] = {10.0, 20.0, 30.0}, wx[3] = {0.0, 0.0, 3.0};
  for (int i = 0; i < 3; ++i) {
    scene.bodies[2 + i].body.v = Vec3(vx[i], -1.0, 0.0);
    scene.bodies[2 + i].body.setOmega(Vec3(wx[i], 0.0, wz[i]));
  }
  scene.bodies[0].body.v = Vec3(100.0, 0.0, 0.0);  // not in the set
  std::vector<cases::MonitorDef> defs{
      monitor("grains", cases::BodyStatisticsMonitor{{"grain_0", "grain_1", "grain_2"}})};
  run::DemMonitorSet set(defs, scene.groups);
  set.sample(0.0, scene.bodies, {});
  const std::span<const double> s = set.last();
  ASSERT_EQ(s.size(), 12u);
  const double expected[12] = {3.0, -1.0, 0.0,  std::sqrt(14.0 / 3.0), 0.0, 0.0,
                               1.0, 0.0,  20.0, std::sqrt(2.0),        0.0, std::sqrt(200.0 / 3.0)};
  // A few roundings of numbers of order 30 (ω through L = I ω and back): 1e-13 absolute.
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(s[k], expected[k], 1e-13) << set.columns()[k];
}

TEST(SlurryMonitors, RelativeViscosityIsTheForceOverEtaAVOverS) {
  Scene scene;
  scene.bodies[0].body.force = Vec3(2e-6, 5.0, 0.0);  // only the x component counts
  scene.bodies[1].body.force = Vec3(1e-6, -3.0, 7.0);
  cases::RelativeViscosityMonitor eta;
  eta.body = "workpiece";
  eta.gap = 1e-5;
  eta.speed = 0.1;
  eta.area = 2e-10;
  eta.axis = 0;
  std::vector<cases::MonitorDef> defs{monitor("eta", eta)};
  run::DemMonitorSet set(defs, scene.groups, 0.09);
  set.sample(0.0, scene.bodies, {});
  // F s / (η A V) = 3e-6 · 1e-5 / (0.09 · 2e-10 · 0.1) = 50/3, within a few roundings (1e-14 relative).
  EXPECT_NEAR(set.last()[0], 50.0 / 3.0, 1e-14 * 50.0 / 3.0);
}

TEST(SlurryMonitors, LoadSplitOfAHertzContactOnTheWorkpiece) {
  // A free cube (edge a = 1 mm) resting face on face on a fixed one, overlapping by d = 10 µm: the exact
  // overlap is the slab a² d of depth d, so the generalized Hertz force is E* k sqrt(a² d · d) = E* k a d
  // with k = 4/(3 sqrt π), E* = E/(2(1 − ν²)) of two equal materials (kernels/contact/generalized_hertz.hpp).
  const double a = 1e-3, d = 1e-5, E = 1e8, nu = 0.3;
  const kernels::Material m{E, nu, 0.0, 0.0, 1.0};
  std::vector<dem::DemBody> bodies;
  bodies.push_back(makeBody("workpiece", geometry::shapes::cube(a), 2500,
                            geometry::Pose{Vec3::Zero(), geometry::Quat::Identity()}, m, dem::Motion::Fixed));
  bodies.push_back(makeBody("grain", geometry::shapes::cube(a), 2500,
                            geometry::Pose{Vec3(0.0, a - d, 0.0), geometry::Quat::Identity()}, m));
  dem::DemSolver<kernels::HalfspaceOverlap, kernels::GeneralizedHertz, kernels::NoFriction> solver(bodies,
                                                                                                   {});
  ASSERT_EQ(solver.contacts().size(), 1u);
  const double fn = E / (2.0 * (1.0 - nu * nu)) * (4.0 / (3.0 * std::sqrt(std::numbers::pi))) * a * d;

  const std::vector<run::BodyGroup> groups{{"workpiece", {0}}, {"grain", {1}}};
  cases::ContactHistogramMonitor hist;
  hist.body = "workpiece";
  hist.bins = 3;
  hist.range = {0.0, 1.5 * fn};  // bins of fn/2: fn in the middle one
  std::vector<cases::MonitorDef> defs{monitor("work", cases::BodyLoadSplitMonitor{"workpiece", 1}),
                                      monitor("grain", cases::BodyLoadSplitMonitor{"grain", 1}),
                                      monitor("hits", hist)};
  run::DemMonitorSet set(defs, groups);
  set.sample(0.0, solver.bodies(), solver.contacts());
  const std::span<const double> v = set.last();
  // The overlap volume is clipped out of the two cubes, rounding ~1e-16 a³, 1e-14 of a² d; its square root
  // half that: 1e-9 relative leaves room for the detector's depth and still tells a wrong force by far.
  EXPECT_NEAR(v[0], -fn, 1e-9 * fn);  // pressed down: the grain pushes the workpiece along −y
  EXPECT_EQ(v[1], 0.0);               // no fluid in a DEM scene
  EXPECT_NEAR(v[2], fn, 1e-9 * fn);
  EXPECT_EQ(v[4], 1.0);
  // The body's total force is the contact part: the split adds up (the solver's own sum, the same terms).
  EXPECT_NEAR(solver.bodies()[0].body.force.y(), v[0], 1e-12 * fn);
}

}  // namespace
}  // namespace demsph::verification
