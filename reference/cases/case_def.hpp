// The definition of a case as read from its JSON file: plain aggregates with defaults, SI units throughout.
// The format (every key, unit, default and allowed value) is documented in docs/case-format.md.
//
// Sections: name, description, bodies (rigid bodies: shape, pose, density, initial velocities, contact
// material, motion), model (the variant chosen on each axis of kernels/registry.hpp), dem (the DEM's own
// parameters), fluid, domain, gravity, time, output and monitors.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "geometry/types.hpp"
#include "kernels/coupling/coupling_torque.hpp"
#include "kernels/registry.hpp"

namespace demsph::cases {

using geometry::Quat;
using geometry::Vec3;

/// Where a definition was read: the file and the JSON pointer path of its object.
struct SourceLocation {
  std::string file;          ///< file name as given (case file, or the shape file a "file" shape loaded)
  std::string path;          ///< JSON pointer of the object in that file ("" = the file's root)
  std::string referencedBy;  ///< for a shape loaded from a shape file: "<case file>: <path of the shape>"
};

// ---- shapes: one aggregate per JSON "type"; kType is that JSON name ---------------------------------------

/// General half-spaces n·x <= d; n need not be unit (the polyhedron normalises it).
struct PlanesShape {
  static constexpr const char* kType = "planes";
  std::vector<geometry::Plane> planes;  ///< n (any length > 0) and d [|n|·m, i.e. m for a unit n]
};

/// The paper's plane vectors a_α (Eq. 1): (x − a_α)·a_α <= 0, a_α ≠ 0.
struct HalfspacesShape {
  static constexpr const char* kType = "halfspaces";
  std::vector<Vec3> vectors;  ///< [m]
};

/// Axis-aligned box centred on the frame origin.
struct BoxShape {
  static constexpr const char* kType = "box";
  Vec3 size = Vec3::Ones();  ///< edge lengths along x, y, z [m]
};

/// Cube centred on the frame origin.
struct CubeShape {
  static constexpr const char* kType = "cube";
  double edge = 1.0;  ///< [m]
};

/// Regular solids centred on the frame origin, sized by the circumradius.
struct TetrahedronShape {
  static constexpr const char* kType = "tetrahedron";
  double circumradius = 1.0;  ///< [m]
};
struct OctahedronShape {
  static constexpr const char* kType = "octahedron";
  double circumradius = 1.0;  ///< [m]
};
struct IcosahedronShape {
  static constexpr const char* kType = "icosahedron";
  double circumradius = 1.0;  ///< [m]
};
struct DodecahedronShape {
  static constexpr const char* kType = "dodecahedron";
  double circumradius = 1.0;  ///< [m]
};

/// Polyhedron circumscribed about a sphere: 20·4^level tangent planes (geometry::shapes::geodesicSphere).
struct GeodesicSphereShape {
  static constexpr const char* kType = "geodesic_sphere";
  double inradius = 1.0;  ///< [m]
  int level = 1;          ///< subdivision level, 0 … 4 [-]
};

/// A true sphere: exact mass properties and, against another sphere, the exact lens contact
/// (kernels/detectors/sphere_lens.hpp). Spheres meet only spheres (`run` refuses a sphere with a polyhedron
/// and a sphere in a fluid); its picture (VTK output, `inspect`'s vertex counts) is the level-2
/// geodesic_sphere of the same inradius.
struct SphereShape {
  static constexpr const char* kType = "sphere";
  double radius = 1.0;  ///< [m]
};

/// The paper's random abrasive grain (geometry::shapes::randomGrain).
struct RandomShape {
  static constexpr const char* kType = "random";
  int planes = 18;         ///< number of planes, 4 … 200 [-]
  std::uint64_t seed = 0;  ///< random stream seed [-]
  double radius = 1.0;     ///< largest plane distance [m]
  double minRatio = 0.7;   ///< smallest plane distance / radius, in (0, 1] [-]
};

/// Every shape type, in the order the documentation lists them. A "file" shape is not a kind of its own:
/// the reader replaces it by the shape object the file holds.
using ShapeKind =
    std::variant<PlanesShape, HalfspacesShape, BoxShape, CubeShape, TetrahedronShape, OctahedronShape,
                 IcosahedronShape, DodecahedronShape, GeodesicSphereShape, SphereShape, RandomShape>;

/// JSON name of the "file" shape type (resolved while reading).
inline constexpr const char* kFileShapeType = "file";

/// A shape, written in its own (body) frame, and where it was read (for error messages).
struct ShapeDef {
  ShapeKind kind = CubeShape{};
  SourceLocation location;
  std::string description;  ///< the optional "description" text
  std::string source;       ///< the optional "source" text: how the shape was made
};

// ---- body motion: one aggregate per JSON value ----------------------------------------------------------

/// Moved by gravity and the contact forces (the default).
struct FreeMotion {
  static constexpr const char* kType = "free";
};
/// Never moves; contacts push the other body only.
struct FixedMotion {
  static constexpr const char* kType = "fixed";
};
/// Moves with constant velocities whatever the forces (dem::Motion::Prescribed).
struct PrescribedMotion {
  static constexpr const char* kType = "prescribed";
  Vec3 velocity = Vec3::Zero();         ///< centroid velocity, world [m/s]
  Vec3 angularVelocity = Vec3::Zero();  ///< world [rad/s]
};
using MotionDef = std::variant<FreeMotion, FixedMotion, PrescribedMotion>;

/// A rectangular tiling of a body (the paper's walls of cubes, §5.1): copies of the body's shape with their
/// frame origins at position + (i·pitch_x, j·pitch_y, k·pitch_z), 0 <= i < counts[0], ... . The copies are
/// one rigid assembly named by the body's name: they share its orientation, density, material and motion
/// (fixed or prescribed: a tiled body cannot be free), body monitors of that name sum (force, torque) or
/// average (position, velocity) over them, and an SPH particle couples to the assembly once, through the
/// closest point over all its copies.
struct TileDef {
  std::array<int, 3> counts{1, 1, 1};  ///< copies along world x, y, z, each >= 1 [-]
  Vec3 pitch = Vec3::Zero();           ///< offset between neighbouring copies along x, y, z, each > 0 [m]
};

struct BodyDef {
  std::string name;  ///< unique, non-empty
  ShapeDef shape;
  Vec3 position = Vec3::Zero();         ///< origin of the shape's frame in the world [m]
  Quat orientation = Quat::Identity();  ///< body → world rotation, unit [-]
  double density = 1.0;                 ///< [kg/m³]; 1 gives the geometric moments
  bool hasDensity = false;              ///< whether the file gave "density"
  Vec3 velocity = Vec3::Zero();         ///< initial velocity of the centroid, world [m/s] (free bodies)
  Vec3 angularVelocity = Vec3::Zero();  ///< initial angular velocity, world [rad/s] (free bodies)
  /// Contact material: E [Pa] > 0, ν [-] in [0, 0.5), damping c [s/m] >= 0, restitution e [-] in (0, 1]
  /// (hertz_liggghts only), friction μ [-] >= 0. Required by
  /// `run`; `inspect` reports the contact force only when both bodies of a pair have one.
  std::optional<kernels::Material> material;
  MotionDef motion = FreeMotion{};
  std::optional<TileDef> tile;  ///< absent: one body
};

/// The JSON "motion" name of a body ("free", "fixed", "prescribed").
inline const char* motionName(const MotionDef& motion) {
  return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kType; }, motion);
}

// ---- model: one variant per axis of kernels/registry.hpp, chosen by its JSON name ------------------------

/// The compile-time variants a case selects. Each member is a registry Choice (a std::variant of mp_identity
/// tags): `run` turns the fluid's four (kernel, eos, viscosity, scalar) or the DEM's three (detector,
/// normal_law, friction) into template arguments with one std::visit.
struct ModelDef {
  kernels::Choice<kernels::SmoothingKernels> kernel =
      kernels::byName<kernels::SmoothingKernels>("cubic_spline");
  kernels::Choice<kernels::EquationsOfState> eos = kernels::byName<kernels::EquationsOfState>("tait");
  kernels::Choice<kernels::Viscosities> viscosity = kernels::byName<kernels::Viscosities>("morris");
  kernels::Choice<kernels::Scalars> scalar = kernels::byName<kernels::Scalars>("double");
  kernels::Choice<kernels::ContactDetectors> detector =
      kernels::byName<kernels::ContactDetectors>("halfspace_overlap");
  kernels::Choice<kernels::NormalLaws> normalLaw = kernels::byName<kernels::NormalLaws>("generalized_hertz");
  kernels::Choice<kernels::FrictionLaws> friction =
      kernels::byName<kernels::FrictionLaws>("smoothed_coulomb");
  kernels::Choice<kernels::WallCouplings> wallCoupling =
      kernels::byName<kernels::WallCouplings>("virtual_particle");
  /// "coupling_torque": how the fluid's viscous torque on a body is formed (a run-time choice, no registry).
  kernels::CouplingTorque couplingTorque = kernels::CouplingTorque::SymmetricStress;
};

// ---- dem --------------------------------------------------------------------------------------------------

/// The DEM's parameters (the "dem" section).
struct DemDef {
  double frictionRegularization = 1e-3;  ///< v_r of the smoothed Coulomb law [m/s], > 0
  /// The speed the automatic DEM step resolves an impact at [m/s], > 0; absent: from the initial state (the
  /// largest body speed |v| + |ω| r, prescribed speed, and sqrt(2 |g| H), H the extent of the bodies'
  /// bounding spheres along g).
  std::optional<double> impactSpeed;
};

/// The JSON name of the variant held by a registry Choice ("cubic_spline", "float", ...).
template <class... Tags>
std::string_view choiceName(const std::variant<Tags...>& choice) {
  return std::visit([](auto tag) { return kernels::nameOf<typename decltype(tag)::type>(); }, choice);
}

// ---- fluid ------------------------------------------------------------------------------------------------

/// Axis index 0, 1, 2 for "x", "y", "z".
using Axis = int;

/// The equation-of-state constants (TaitEos::Params without ρ0, which is the fluid's density).
struct EosDef {
  double B = 0.0;    ///< pressure constant [Pa]; from "B", or ρ0 c²/χ when "sound_speed" c is given
  double chi = 1.0;  ///< exponent χ [-] (the paper's χ = 1)
  bool fromSoundSpeed = false;  ///< whether the file gave "sound_speed" rather than "B"
};

/// Monaghan's artificial viscosity as LIGGGHTS uses it (model viscosity "artificial_liggghts").
struct ArtificialViscosityDef {
  double alpha = 0.0;            ///< α [-]
  double beta = 0.0;             ///< β [-]
  std::optional<double> etaArt;  ///< η_art [m²]; absent: 0.01 h²
};

/// The box the fluid lattice fills: particles at lo + (i + ½) l, for every i with lo + (i + 1) l <= hi.
struct BoxRegion {
  Vec3 lo = Vec3::Zero();  ///< [m]
  Vec3 hi = Vec3::Ones();  ///< [m]
};

struct UniformVelocity {
  static constexpr const char* kType = "uniform";
  Vec3 value = Vec3::Zero();  ///< [m/s]
};
/// u_component = U sin(2π (x_axis − lo_axis) / λ), lo the domain's lower corner.
struct ShearWaveVelocity {
  static constexpr const char* kType = "shear_wave";
  double amplitude = 0.0;   ///< U [m/s]
  Axis component = 0;       ///< velocity component set [-]
  Axis axis = 1;            ///< axis the velocity varies along (≠ component) [-]
  double wavelength = 0.0;  ///< λ [m] (the reader fills in the domain length along axis when absent)
};
/// u_component = rate · (x_axis − origin).
struct LinearShearVelocity {
  static constexpr const char* kType = "linear_shear";
  double rate = 0.0;    ///< shear rate γ̇ [1/s]
  Axis component = 0;   ///< velocity component set [-]
  Axis axis = 1;        ///< axis the velocity varies along (≠ component) [-]
  double origin = 0.0;  ///< coordinate along axis where the velocity is zero [m] (default: domain centre)
};
using InitialVelocity = std::variant<UniformVelocity, ShearWaveVelocity, LinearShearVelocity>;

/// The initial density field (`fluid.initial_density`): uniform ρ0 (default) or hydrostatic, the pressure
/// p = ∫ ρ |g| dd of the EOS in balance with gravity, d the depth below the fluid region's upper face (along
/// −g; gravity along one axis only); mass stays ρ0 l³ per particle.
enum class InitialDensity { Uniform, Hydrostatic };

/// A wall of boundary particles (`fluid.walls[]`, the `boundary_particles` walls of LIGGGHTS and Morris et
/// al. 1997): SPH particles of the fluid on the lattice of `region` (lo + (i + ½) l, as the fluid's), moving
/// at the constant `velocity`. They carry a density (continuity) and a pressure like the fluid and enter its
/// pair sums; they are not accelerated. The pair forces on them are the wall's force (monitor `wall_force`).
struct FluidWallDef {
  std::string name;
  BoxRegion region;
  Vec3 velocity = Vec3::Zero();  ///< [m/s]
};

struct FluidDef {
  double density = 0.0;             ///< reference density ρ0 [kg/m³]; also the initial density
  std::optional<double> viscosity;  ///< dynamic viscosity η [Pa s] (model viscosity "morris")
  EosDef eos;
  double spacing = 0.0;  ///< lattice spacing l [m]; mass per particle ρ0 l³
  double hRatio = 1.5;   ///< smoothing length h / l [-]
  std::optional<ArtificialViscosityDef> artificialViscosity;  ///< model viscosity "artificial_liggghts"
  BoxRegion region;
  InitialVelocity initialVelocity = UniformVelocity{};  ///< default: at rest
  InitialDensity initialDensity = InitialDensity::Uniform;
  std::vector<FluidWallDef> walls;  ///< boundary-particle walls (fluid cases only)

  double h() const { return hRatio * spacing; }  ///< smoothing length [m]
};

// ---- domain, time, output ---------------------------------------------------------------------------------

struct DomainDef {
  Vec3 lo = Vec3::Zero();                             ///< [m]
  Vec3 hi = Vec3::Ones();                             ///< [m]
  std::array<bool, 3> periodic{false, false, false};  ///< per axis x, y, z
  /// "mean_pressure_gradient": "weight": a uniform mean pressure gradient −ρ_mix g over the whole periodic
  /// box carries the weight of the fluid and the free bodies (periodic sedimentation: the mixture does not
  /// fall; ρ_mix = total mass / box volume). The fluid gets −ρ_mix g / ρ0 per unit mass, each free body
  /// −ρ_mix g V.
  bool meanPressureGradientCarriesWeight = false;
};

struct TimeDef {
  double end = 0.0;              ///< simulated time [s]
  std::optional<double> dt;      ///< fixed time step [s]; absent: automatic
  double safetyFactor = 1.0;     ///< automatic step = safetyFactor × the stability limit [-]
  bool allowUnstableDt = false;  ///< a step above kStepMargin (1.1) × the limit at t = 0 only warns
  /// A coupled case: the step is the fluid's, and the DEM takes ceil(dt / (safetyFactor × t_c/50)) equal
  /// sub-steps inside it with the fluid's reactions held (run_coupled_impl.hpp); false: one step for both.
  bool demSubcycling = false;
};

struct OutputDef {
  double interval = 0.0;  ///< [s] (the reader fills in time.end / 100 when absent)
  bool vtk = true;        ///< write fluid_NNNNNN.vtp and fluid.pvd
};

// ---- monitors: one aggregate per JSON "type" --------------------------------------------------------------

struct KineticEnergyMonitor {
  static constexpr const char* kType = "kinetic_energy";  ///< Σ ½ m |v|² [J]
};
struct TotalMomentumMonitor {
  static constexpr const char* kType = "total_momentum";  ///< Σ m v [kg m/s]
};
struct DensityRangeMonitor {
  static constexpr const char* kType = "density_range";  ///< [min ρ, max ρ] [kg/m³]
};
struct MaxMachMonitor {
  static constexpr const char* kType = "max_mach";  ///< max |v| / c [-]
};
/// The slabs a profile monitor averages over: `bins` equal slabs of `range` (default: the domain) along
/// `axis`.
struct ProfileBins {
  Axis axis = 1;                               ///< [-]
  int bins = 10;                               ///< [-]
  std::optional<std::array<double, 2>> range;  ///< [lo, hi) along axis [m]; absent: the domain's extent

  /// The lower edge and the bin width along the axis, given the domain's extent [lo, hi) [m].
  std::array<double, 2> loAndWidth(double domainLo, double domainHi) const {
    const double lo = range ? (*range)[0] : domainLo, hi = range ? (*range)[1] : domainHi;
    return {lo, (hi - lo) / bins};
  }
};
/// Mean of one velocity component over each slab [m/s].
struct VelocityProfileMonitor : ProfileBins {
  static constexpr const char* kType = "velocity_profile";
  Axis component = 0;  ///< [-]
};
/// Mean pressure of the fluid particles in each slab [Pa] (a column at rest: ρ g (H − y) layer by layer).
struct PressureProfileMonitor : ProfileBins {
  static constexpr const char* kType = "pressure_profile";
};
// DEM monitors: one body's vector quantity (three columns), named by the body's "name".
struct BodyPositionMonitor {
  static constexpr const char* kType = "body_position";  ///< centroid, world [m]
  std::string body;
};
struct BodyVelocityMonitor {
  static constexpr const char* kType = "body_velocity";  ///< centroid velocity, world [m/s]
  std::string body;
};
struct BodyAngularVelocityMonitor {
  static constexpr const char* kType = "body_angular_velocity";  ///< world [rad/s]
  std::string body;
};
struct BodyForceMonitor {
  static constexpr const char* kType = "body_force";  ///< contact force + gravity of the last evaluation [N]
  std::string body;
};
struct BodyTorqueMonitor {
  static constexpr const char* kType = "body_torque";  ///< contact torque about the centroid, world [N m]
  std::string body;
};
/// The pair forces on the particles of a boundary-particle wall (fluid.walls, by name) [N].
struct WallForceMonitor {
  static constexpr const char* kType = "wall_force";
  std::string wall;
};
/// Which contacts contact_count counts.
enum class ContactsBetween {
  All,   ///< every contact of the last force evaluation
  Free,  ///< those between two free bodies (grain–grain), not those with a fixed or prescribed body
};
struct ContactCountMonitor {
  static constexpr const char* kType = "contact_count";  ///< contacts of the last force evaluation [-]
  ContactsBetween between = ContactsBetween::All;
};
// ---- the slurry's monitors (docs/slurry.md): what a process engineer asks of a lapping gap
// -----------------
/// F s / (η A V): the body's force component along `axis` (contacts + fluid) over the pure fluid's plane
/// Couette force η A V / s [-] (a coupled case: η is the fluid's viscosity).
struct RelativeViscosityMonitor {
  static constexpr const char* kType = "relative_viscosity";
  std::string body;
  double gap = 0.0;    ///< s, the plates' distance [m], > 0
  double speed = 0.0;  ///< V, the velocity of the other plate relative to this body along axis [m/s], ≠ 0
  double area = 0.0;   ///< A, the body's wetted area [m²], > 0
  Axis axis = 0;       ///< the plates' motion [-]
};
/// A body's force along `axis` in two parts: the contacts' (normal and friction, from every other body) and
/// the fluid's (the coupling's reactions and a mean pressure gradient's force; 0 in a DEM case) [N].
struct BodyLoadSplitMonitor {
  static constexpr const char* kType = "body_load_split";
  std::string body;
  Axis axis = 1;  ///< [-]
};
/// The number of contacts between a body and the others [-], and a histogram of their normal forces written
/// to NAME_histogram.csv at every output time.
struct ContactHistogramMonitor {
  static constexpr const char* kType = "contact_histogram";
  std::string body;
  int bins = 10;                          ///< [-]
  std::array<double, 2> range{0.0, 1.0};  ///< [lo, hi) of the normal force Fn [N]
};
/// Mean and standard deviation (over the bodies, population: divided by their number) of the centroid
/// velocity [m/s] and of the angular velocity [rad/s] of a set of bodies.
struct BodyStatisticsMonitor {
  static constexpr const char* kType = "body_statistics";
  std::vector<std::string> bodies;  ///< names of case bodies (a tiled body: each of its copies)
};
/// The power balance of a run with prescribed bodies (docs/case-format.md, docs/validation.md "Power
/// balance"): the power the prescribed bodies put in, the viscous and contact dissipation, the fluid's
/// compression power and the contacts' elastic power [W], and the kinetic energies of the fluid and of the
/// free bodies [J] (columns NAME_input … NAME_kinetic_bodies, monitor_table.cpp).
struct PowerBalanceMonitor {
  static constexpr const char* kType = "power_balance";
};
using MonitorKind =
    std::variant<KineticEnergyMonitor, TotalMomentumMonitor, DensityRangeMonitor, MaxMachMonitor,
                 VelocityProfileMonitor, PressureProfileMonitor, BodyPositionMonitor, BodyVelocityMonitor,
                 BodyAngularVelocityMonitor, BodyForceMonitor, BodyTorqueMonitor, ContactCountMonitor,
                 WallForceMonitor, RelativeViscosityMonitor, BodyLoadSplitMonitor, ContactHistogramMonitor,
                 BodyStatisticsMonitor, PowerBalanceMonitor>;

/// An independent value a monitor's window mean is compared with (printed at the end of `run`, written to
/// summary.json): one number per column, in the monitor's unit, and where it comes from.
struct MonitorReference {
  std::vector<double> value;
  std::string source;  ///< e.g. "eta A V / s (paper Eq. 39)"
};

struct MonitorDef {
  std::string name;  ///< the key in "monitors": letters, digits, '_'
  MonitorKind kind;
  double window = 0.2;  ///< fraction of the run, at its end, that "mean" averages over, in (0, 1] [-]
  std::optional<MonitorReference> reference;  ///< absent: none
  std::string path;                           ///< JSON pointer of the monitor (for messages)
};

struct CaseDef {
  std::string name;             ///< the case's "name" [-]
  std::string description;      ///< the optional "description" text
  std::string file;             ///< the case file's name as given (prefix of error messages)
  std::vector<BodyDef> bodies;  ///< in file order (contacts name the earlier body A); empty when absent
  ModelDef model;
  DemDef dem;
  std::optional<FluidDef> fluid;  ///< present: `domain` and `time` are too
  std::optional<DomainDef> domain;
  Vec3 gravity = Vec3::Zero();  ///< body force per unit mass, on the fluid and the free bodies [m/s²]
  std::optional<TimeDef> time;
  OutputDef output;
  std::vector<MonitorDef> monitors;  ///< in the order of their names (JSON objects are read sorted)
};

}  // namespace demsph::cases
