#include "cases/inspect_report.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cases/case_reader.hpp"
#include "dem/broad_phase.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/overlap.hpp"
#include "kernels/detectors/sphere_lens.hpp"

namespace demsph::cases {

namespace {

using Json = nlohmann::ordered_json;

/// Writes numbers into the report, refusing non-finite ones with a message naming the case and the quantity.
class FiniteWriter {
 public:
  explicit FiniteWriter(const std::string& caseFile) : caseFile_(caseFile) {}

  Json number(double x, const std::string& what) const {
    if (!std::isfinite(x))
      throw CaseError(caseFile_ + ": " + what + " is not finite (" + std::to_string(x) + ")");
    return x;
  }
  Json vector(const geometry::Vec3& v, const std::string& what) const {
    Json out = Json::array();
    for (int i = 0; i < 3; ++i) out.push_back(number(v[i], what));
    return out;
  }
  Json matrix(const geometry::Mat3& m, const std::string& what) const {
    Json out = Json::array();
    for (int r = 0; r < 3; ++r) out.push_back(vector(m.row(r).transpose(), what));
    return out;
  }

 private:
  const std::string& caseFile_;
};

/// What a body contributes to a contact's normal force: its material and its velocity field at t = 0.
struct BodyState {
  const BodyDef* def = nullptr;
  Vec3 centroid = Vec3::Zero();  ///< world [m]
  BodyVelocities velocities;
  double radius = 0.0;       ///< bounding radius, or a sphere's radius [m]
  double contactMass = 0.0;  ///< mass, infinite unless free (dem::DemBody::contactMass) [kg]
  bool sphere = false;       ///< a true sphere

  Vec3 velocityAt(const Vec3& point) const {
    return velocities.velocity + velocities.angularVelocity.cross(point - centroid);
  }
};

struct NormalForce {
  double force = 0.0;         ///< Fn [N]
  double approachRate = 0.0;  ///< ḋ [m/s]
};

/// Fn of the model's normal law on the model's detector's contact geometry of two world-placed bodies (two
/// spheres: their lens), with ḋ = (v_A(Co) − v_B(Co))·n (the contact loop's formula,
/// reference/dem/dem_solver.hpp).
NormalForce normalForce(const ModelDef& model, const geometry::ConvexPolyhedron& a,
                        const geometry::ConvexPolyhedron& b, const BodyState& sa, const BodyState& sb) {
  return std::visit(
      [&](auto detectorTag, auto lawTag) {
        using Detector = typename decltype(detectorTag)::type;
        using Law = typename decltype(lawTag)::type;
        const kernels::ContactGeometry g =
            sa.sphere && sb.sphere ? kernels::sphereLens(sa.centroid, sa.radius, sb.centroid, sb.radius)
                                   : Detector::detect(a, b);
        if (!g.touching) return NormalForce{};
        const double rate = (sa.velocityAt(g.point) - sb.velocityAt(g.point)).dot(g.normal);
        const kernels::PairScale scale{sa.radius, sb.radius, sa.contactMass, sb.contactMass};
        const auto params = Law::mix(*sa.def->material, *sb.def->material, scale);
        return NormalForce{Law::force(params, g, rate), rate};
      },
      model.detector, model.normalLaw);
}

}  // namespace

nlohmann::ordered_json inspectReport(const CaseDef& def) {
  const FiniteWriter w(def.file);
  std::vector<geometry::ConvexPolyhedron> world;
  world.reserve(def.bodies.size());

  std::vector<BodyState> states;
  states.reserve(def.bodies.size());
  ShapeCache shapes;
  Json bodies = Json::array();
  for (const BodyDef& body : def.bodies) {
    const geometry::Pose pose{body.position, body.orientation};
    const geometry::ConvexPolyhedron& shape = shapes.build(body.shape, body.name);
    world.push_back(shape.transformed(pose));
    // Mass properties in the shape's own frame, then placed: keeps full relative precision for bodies far
    // from the world origin (a world-frame integration loses eps·|position|/size).
    const std::optional<double> sphere = sphereRadius(body.shape);
    geometry::MassProperties mp = sphere ? geometry::sphereMassProperties(*sphere, body.density)
                                         : geometry::massProperties(shape, body.density);
    const geometry::Mat3 r = body.orientation.normalized().toRotationMatrix();
    mp.centroid = pose.toWorld(mp.centroid);
    mp.inertia = (r * mp.inertia * r.transpose()).eval();
    const bool free = std::holds_alternative<FreeMotion>(body.motion);
    states.push_back(BodyState{&body, mp.centroid, initialVelocities(body), mp.boundingRadius,
                               free ? mp.mass : INFINITY, sphere.has_value()});
    const std::string of = "body \"" + body.name + "\": ";
    Json b;
    b["name"] = body.name;
    b["volume"] = w.number(mp.volume, of + "volume");
    b["area"] = w.number(mp.area, of + "area");
    b["mass"] = w.number(mp.mass, of + "mass");
    b["centroid"] = w.vector(mp.centroid, of + "centroid");
    b["inertia"] = w.matrix(mp.inertia, of + "inertia");
    b["principal_moments"] = w.vector(mp.principalMoments, of + "principal moments");
    b["bounding_radius"] = w.number(mp.boundingRadius, of + "bounding radius");
    b["vertices"] = world.back().vertices().size();
    b["edges"] = world.back().edges().size();
    b["faces"] = world.back().faces().size();
    if (body.tile) {
      // The entries above (and the contacts below) are of the copy at `position` only; the tile is reported
      // as read, without placing its other copies.
      const TileDef& t = *body.tile;
      Json tile;
      tile["counts"] = Json::array({t.counts[0], t.counts[1], t.counts[2]});
      tile["pitch"] = w.vector(t.pitch, of + "tile pitch");
      tile["copies"] = static_cast<std::int64_t>(t.counts[0]) * t.counts[1] * t.counts[2];
      b["tile"] = std::move(tile);
    }
    bodies.push_back(std::move(b));
  }

  // The pairs whose bounding spheres overlap (a polyhedron lies in the sphere of its farthest vertex about
  // its centroid), from the DEM's broad phase, in case order: every pair of far-apart bodies is not tested
  // (500 far-apart geodesic spheres took 56 s). Every body counts as mobile: a fixed pair is reported too.
  std::vector<dem::BoundingSphere> spheres;
  spheres.reserve(states.size());
  for (const BodyState& s : states) spheres.push_back(dem::BoundingSphere{s.centroid, s.radius, true});
  Json contacts = Json::array();
  for (const dem::CandidatePair& pair : dem::candidatePairs(spheres, dem::PeriodicBox{})) {
    {
      const std::size_t i = pair.a, j = pair.b;
      geometry::OverlapResult o;
      if (states[i].sphere && states[j].sphere) {  // two true spheres: their lens
        const kernels::ContactGeometry g =
            kernels::sphereLens(states[i].centroid, states[i].radius, states[j].centroid, states[j].radius);
        o = geometry::OverlapResult{g.touching, g.volume, g.point, g.normal, g.depth, false};
      } else {
        o = geometry::overlap(world[i], world[j]);
      }
      if (!o.overlapping || !(o.volume > 0.0)) continue;
      const std::string of = "contact \"" + def.bodies[i].name + "\" and \"" + def.bodies[j].name + "\": ";
      Json c;
      c["bodies"] = Json::array({def.bodies[i].name, def.bodies[j].name});
      c["overlap_volume"] = w.number(o.volume, of + "overlap volume");
      c["overlap_centroid"] = w.vector(o.centroid, of + "overlap centroid");
      c["normal"] = w.vector(o.normal, of + "normal");
      c["depth"] = w.number(o.depth, of + "depth");
      c["normal_from_faces"] = o.normalFromFaces;
      const BodyDef* without = !def.bodies[i].material   ? &def.bodies[i]
                               : !def.bodies[j].material ? &def.bodies[j]
                                                         : nullptr;
      if (without) {
        c["normal_force"] = nullptr;
        c["normal_force_reason"] = "body \"" + without->name + "\" has no \"material\"";
      } else {
        const NormalForce f = normalForce(def.model, world[i], world[j], states[i], states[j]);
        c["normal_force"] = w.number(f.force, of + "normal force");
        c["approach_rate"] = w.number(f.approachRate, of + "approach rate");
      }
      contacts.push_back(std::move(c));
    }
  }

  Json report;
  report["case"] = def.name;
  report["bodies"] = std::move(bodies);
  report["contacts"] = std::move(contacts);
  return report;
}

}  // namespace demsph::cases
