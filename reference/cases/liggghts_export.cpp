#include "cases/liggghts_export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <variant>

#include "cases/json_reader.hpp"
#include "io/number_format.hpp"

namespace demsph::cases {

namespace {

constexpr const char* kAxisName[3] = {"x", "y", "z"};
constexpr const char* kDeckName = "in.liggghts";

/// A number as the deck writes it: the shortest text that reads back to the same double.
std::string num(double x) {
  return io::formatNumber(x);
}
/// A number in a message: 4 significant digits.
std::string message(double x) {
  return io::formatNumber(x, 4);
}

[[noreturn]] void refuse(const CaseDef& def, const std::string& path, const std::string& what) {
  throw CaseError(def.file + ": " + path + ": " + what);
}

// ---- what LIGGGHTS can represent ------------------------------------------------------------------------

/// LIGGGHTS' name of the case's kernel. Both LIGGGHTS 3.8 3D kernels in src/sph_kernel_*.h are demsph's:
/// cubicspline = (1/(4π h³)) [(2−s)³ − 4(1−s)³] for s < 1, (2−s)³/(4π h³) below 2, the M4 spline of
/// kernels/smoothing/cubic_spline.hpp (LIGGGHTS writes 1/(4π) as 0.079577, 6e-6 low); wendland =
/// (21/(16π h³)) (1 − s/2)⁴ (2s + 1), kernels/smoothing/wendland_c2.hpp in 3D. No quintic spline.
std::string kernelName(const CaseDef& def) {
  const std::string_view name = choiceName(def.model.kernel);
  if (name == "cubic_spline") return "cubicspline";
  if (name == "wendland_c2") return "wendland";
  std::ostringstream what;
  what << '"' << name
       << "\" is not representable in LIGGGHTS: LIGGGHTS 3.8 has no quintic spline kernel (its "
       << "3D SPH kernels cubicspline and wendland are demsph's \"cubic_spline\" and \"wendland_c2\")";
  refuse(def, "/model/kernel", what.str());
}

/// The constants of LIGGGHTS' `fix sph/pressure Tait B rho0 gamma`, p = B((ρ/ρ0)^γ − 1). demsph's tait is
/// that law with γ = χ; demsph's linear p = c² (ρ − ρ0), c² = χ B/ρ0, is it exactly with γ = 1, B = χ B.
struct TaitConstants {
  double B = 0.0;      ///< [Pa]
  double gamma = 1.0;  ///< [-]
};
TaitConstants taitConstants(const CaseDef& def, const FluidDef& f) {
  if (choiceName(def.model.eos) == "linear") return {f.eos.chi * f.eos.B, 1.0};
  return {f.eos.B, f.eos.chi};
}

/// α, β, η_art of the artificial viscosity; refuses "morris".
ArtificialViscosityDef artificialViscosity(const CaseDef& def, const FluidDef& f) {
  if (choiceName(def.model.viscosity) != "artificial_liggghts" || !f.artificialViscosity) {
    std::ostringstream what;
    what << '"' << choiceName(def.model.viscosity)
         << "\" is not representable in LIGGGHTS: LIGGGHTS 3.8's SPH pair style sph/artVisc/tensCorr has "
            "Monaghan's artificial viscosity only, no physical (Morris) viscous term; use "
            "\"artificial_liggghts\" with fluid.artificial_viscosity";
    refuse(def, "/model/viscosity", what.str());
  }
  ArtificialViscosityDef a = *f.artificialViscosity;
  if (!a.etaArt) a.etaArt = 0.01 * f.h() * f.h();  // demsph's default, docs/case-format.md
  return a;
}

void checkRepresentable(const CaseDef& def) {
  if (!def.bodies.empty()) {
    refuse(
        def, "/bodies",
        "a case with a fluid and bodies is not representable in LIGGGHTS: LIGGGHTS has no convex polyhedra "
        "(its particles are spheres and multispheres) and no SPH-body coupling; export a fluid-only case "
        "or a case of \"sphere\" bodies without a fluid");
  }
  if (!def.fluid || !def.domain || !def.time) {
    refuse(def, "(root)", "the LIGGGHTS export needs a fluid case (\"fluid\", \"domain\" and \"time\")");
  }
  if (def.fluid->initialDensity == InitialDensity::Hydrostatic) {
    refuse(def, "/fluid/initial_density",
           "\"hydrostatic\" is not representable in LIGGGHTS: the deck sets one density for all particles "
           "(set meso_rho); use \"uniform\"");
  }
  const DomainDef& d = *def.domain;
  for (std::size_t w = 0; w < def.fluid->walls.size(); ++w) {
    const FluidWallDef& wall = def.fluid->walls[w];
    const std::string path = "/fluid/walls/" + std::to_string(w);
    const bool idOk = !wall.name.empty() && std::all_of(wall.name.begin(), wall.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
    if (!idOk) {
      refuse(def, path + "/name",
             "wall name \"" + wall.name + "\" cannot name a LIGGGHTS group (letters, digits and '_' only)");
    }
    for (int k = 0; k < 3; ++k) {
      if (wall.region.lo[k] < d.lo[k] || wall.region.hi[k] > d.hi[k]) {
        refuse(def, path + "/region",
               "wall \"" + wall.name + "\" reaches outside the domain along " + kAxisName[k] +
                   ": LIGGGHTS creates atoms only inside its simulation box, which is the domain box");
      }
    }
  }
}

// ---- time -----------------------------------------------------------------------------------------------

/// The largest initial speed of a particle, fluid or wall [m/s] (for the t = 0 acoustic limit).
double initialMaxSpeed(const FluidDef& f) {
  double v = std::visit(
      [&](const auto& iv) -> double {
        using T = std::decay_t<decltype(iv)>;
        if constexpr (std::is_same_v<T, UniformVelocity>) {
          return iv.value.norm();
        } else if constexpr (std::is_same_v<T, ShearWaveVelocity>) {
          return std::abs(iv.amplitude);
        } else {
          const double reach = std::max(std::abs(f.region.lo[iv.axis] - iv.origin),
                                        std::abs(f.region.hi[iv.axis] - iv.origin));
          return std::abs(iv.rate) * reach;
        }
      },
      f.initialVelocity);
  for (const FluidWallDef& w : f.walls) v = std::max(v, w.velocity.norm());
  return v;
}

/// The case's time.dt; without it a CaseError with the t = 0 acoustic and viscous limits of Morris et al.
/// (1997), the two the initial state fixes (the force limit needs the accelerations of a first evaluation).
double timeStep(const CaseDef& def, double c0, double alpha) {
  const TimeDef& t = *def.time;
  if (t.dt) return *t.dt;
  const FluidDef& f = *def.fluid;
  const double h = f.h();
  const double acoustic = 0.25 * h / (c0 + initialMaxSpeed(f));
  const double nu = alpha * h * c0 / 20.0;  // kernels/viscosity/artificial_liggghts.hpp
  const double viscous = nu > 0.0 ? 0.125 * h * h / nu : acoustic;
  refuse(
      def, "/time",
      "the LIGGGHTS export needs a fixed \"dt\": LIGGGHTS runs one timestep, demsph's automatic step is "
      "recomputed before every step from max|v| and max|a|; at t = 0 the acoustic limit 0.25 h/(c + "
      "max|v|) is " +
          message(acoustic) + " s and the viscous limit 0.125 h²/ν (ν = α h c/20) is " + message(viscous) +
          " s, so safety_factor × their minimum = " + message(t.safetyFactor * std::min(acoustic, viscous)) +
          " s is a starting point (the force limit is not known before a run)");
}

/// LIGGGHTS' largest step count of `run N` and of an output period (a 32-bit int: its run.cpp refuses more,
/// "Invalid run command N value") [-].
constexpr double kMaxLiggghtsSteps = 2147483647.0;

/// round(x / dt), at least 1; refused at `key` (x the value there [s]) beyond kMaxLiggghtsSteps (1e308 / dt
/// became "run 1").
long long stepsOf(const CaseDef& def, const std::string& key, double x, double dt) {
  const double n = std::round(x / dt);
  if (!(n <= kMaxLiggghtsSteps)) {
    refuse(def, key,
           message(x) + " s / dt " + message(dt) +
               " s = " + (std::isfinite(n) ? message(n) : "more than 1.8e308") +
               " steps, more than LIGGGHTS' run and output periods can count (2^31 − 1)");
  }
  return std::max(1LL, static_cast<long long>(n));
}

/// The step counts of the deck: to time.end and between outputs.
void setSteps(const CaseDef& def, LiggghtsDeck& deck) {
  deck.steps = stepsOf(def, "/time/end", def.time->end, deck.dt);
  const bool interval = def.output.interval > 0.0;
  deck.outputEvery = stepsOf(def, interval ? "/output/interval" : "/time/end",
                             interval ? def.output.interval : def.time->end / 100.0, deck.dt);
}

// ---- lattice --------------------------------------------------------------------------------------------

/// Layers along each axis: cells [lo + i l, lo + (i + 1) l] that fit the region, to 1e-6 l (the rule of
/// docs/case-format.md, "Fluid"; the demsph scene's latticePositions is the test's independent count).
std::array<std::size_t, 3> layersOf(const BoxRegion& r, double l) {
  std::array<std::size_t, 3> n{};
  for (int k = 0; k < 3; ++k) n[k] = static_cast<std::size_t>(std::floor((r.hi[k] - r.lo[k]) / l + 1e-6));
  return n;
}

/// LIGGGHTS' lattice origin (in [0, 1), in units of l) that puts lattice points at lo + (i + ½) l:
/// lattice sc points are at (i + origin) l from 0.
double latticeOrigin(double lo, double l) {
  const double s = lo / l + 0.5;
  const double o = s - std::floor(s);
  return o >= 1.0 ? 0.0 : o;
}

/// The lattice and region commands that create one group's atoms: the region is the block of its whole
/// cells [lo, lo + n l], whose faces lie half a spacing from the outermost points, so LIGGGHTS' inside
/// test cannot take or drop a layer by round-off.
void writeLatticeGroup(std::ostream& o, const LiggghtsGroup& g, const BoxRegion& r, double l) {
  o << "lattice       sc " << num(l) << " origin " << num(latticeOrigin(r.lo[0], l)) << ' '
    << num(latticeOrigin(r.lo[1], l)) << ' ' << num(latticeOrigin(r.lo[2], l)) << '\n';
  o << "region        r_" << g.name << " block";
  for (int k = 0; k < 3; ++k) {
    // A region of whole cells keeps its own upper face (the same plane to 1e-6 l, and without the round-off
    // of lo + n l); any other is trimmed to its last whole cell.
    const double face = r.lo[k] + double(g.layers[k]) * l;
    o << ' ' << num(r.lo[k]) << ' ' << num(std::abs(r.hi[k] - face) <= 1e-6 * l ? r.hi[k] : face);
  }
  o << " units box\n";
  o << "create_atoms  " << g.type << " region r_" << g.name << "   # " << g.layers[0] << " x " << g.layers[1]
    << " x " << g.layers[2] << " = " << g.atoms() << " atoms, at lo + (i + 1/2) l\n";
}

// ---- deck sections --------------------------------------------------------------------------------------

struct DeckInputs {
  const CaseDef& def;
  const FluidDef& f;
  std::string kernel;
  TaitConstants tait;
  ArtificialViscosityDef visc;
  double c0 = 0.0;
  int types = 1;
};

/// `fix property/global NAME peratomtype v v v ...`: one value per atom type.
void writePerType(std::ostream& o, const std::string& id, const std::string& name, double v, int types,
                  const std::string& comment) {
  o << "fix           " << id << " all property/global " << name << " peratomtype";
  for (int t = 0; t < types; ++t) o << ' ' << num(v);
  o << "   # " << comment << '\n';
}

void writeHeader(std::ostream& o, const DeckInputs& in, const LiggghtsDeck& deck) {
  const CaseDef& def = in.def;
  o << "# LIGGGHTS 3.8 deck of the demsph case \"" << def.name << "\" (" << def.file
    << "), written by `demsph export liggghts`.\n"
    << "# Run: liggghts -in " << kDeckName << "   (MPI: mpirun -np 4 liggghts -in " << kDeckName << ")\n"
    << "# SI units. Mapping and refusals: docs/liggghts.md. demsph model: kernel "
    << choiceName(def.model.kernel) << ", eos " << choiceName(def.model.eos) << ", viscosity "
    << choiceName(def.model.viscosity) << ", scalar " << choiceName(def.model.scalar)
    << " (LIGGGHTS computes in double).\n"
    << "# Output files (every " << deck.outputEvery << " steps = output.interval " << num(def.output.interval)
    << " s / dt):\n"
    << "#   log.liggghts: thermo columns step, v_time [s], atoms, ke [J], c_rho_min, c_rho_max [kg/m^3] of "
       "the "
       "fluid, then per wall f_sf_<wall>[1..3] [N]\n";
  for (const FluidWallDef& w : in.f.walls) {
    o << "#   wall_force_" << w.name << ".txt: '# TimeStep f_sf_" << w.name
      << "[1] [2] [3]' then one row per "
      << "output: step, Fx, Fy, Fz [N], the pair force on wall \"" << w.name
      << "\" (setforce records it before zeroing it), averaged over every step of the interval\n";
  }
  for (const MonitorDef& m : def.monitors) {
    if (!std::holds_alternative<VelocityProfileMonitor>(m.kind)) continue;
    o << "#   velocity_profile_" << m.name << ".txt: per output a line 'step nbins', then nbins lines 'bin "
      << "coord count v' (coord of the bin centre in reduced units 0..1 of the domain, count and v [m/s] "
      << "averaged over every step of the interval; monitor \"" << m.name << "\")\n";
  }
  o << '\n';
}

void writeSetup(std::ostream& o, const DeckInputs& in, const LiggghtsDeck& deck) {
  const DomainDef& d = *in.def.domain;
  o << "atom_style    sph\n"
    << "atom_modify   map array sort 0 0\n"
    << "communicate   single vel yes   # ghost atoms carry velocities (the viscosity needs them)\n"
    << "units         si\n"
    << "newton        off\n"
    << "boundary     ";
  for (int k = 0; k < 3; ++k) o << ' ' << (d.periodic[k] ? 'p' : 'f');
  o << "   # domain.periodic; an open demsph axis is a fixed LIGGGHTS boundary (atoms leaving are lost)\n";
  o << "region        box block";
  for (int k = 0; k < 3; ++k) o << ' ' << num(d.lo[k]) << ' ' << num(d.hi[k]);
  o << " units box   # domain.box\n"
    << "create_box    " << in.types << " box   # type 1 fluid, types 2.. the walls in case order\n\n";
  for (std::size_t g = 0; g < deck.groups.size(); ++g) {
    const BoxRegion& r = g == 0 ? in.f.region : in.f.walls[g - 1].region;
    writeLatticeGroup(o, deck.groups[g], r, in.f.spacing);
  }
  const double l = in.f.spacing;
  o << "mass          * " << num(in.f.density * l * l * l) << "   # rho0 l^3 [kg], as demsph computes it\n";
  for (const LiggghtsGroup& g : deck.groups) o << "group         " << g.name << " type " << g.type << '\n';
  o << '\n';
}

void writeModel(std::ostream& o, const DeckInputs& in) {
  const double h = in.f.h();
  o << "neighbor      " << num(0.3 * h) << " bin   # skin 0.3 h, demsph's Verlet skin\n"
    << "neigh_modify  delay 0 every 1 check yes\n";
  writePerType(o, "m1", "speedOfSound", in.c0, in.types, "c0 = sqrt(chi B / rho0) [m/s]");
  writePerType(o, "m2", "sl", h, in.types, "h = h_ratio l [m]");
  writePerType(o, "m3", "artViscAlpha", in.visc.alpha, in.types, "fluid.artificial_viscosity.alpha");
  writePerType(o, "m4", "artViscBeta", in.visc.beta, in.types, "fluid.artificial_viscosity.beta");
  o << "fix           m5 all property/global artViscEta scalar " << num(*in.visc.etaArt)
    << "   # eta_art [m^2] (default 0.01 h^2)\n"
    << "pair_style    sph/artVisc/tensCorr " << in.kernel << ' ' << num(h) << " artVisc\n"
    << "pair_coeff    * *\n"
    << "fix           density all sph/density/continuity sphkernel " << in.kernel
    << "   # continuity over fluid and walls\n"
    << "set           group all meso_rho " << num(in.f.density) << "   # initial density rho0\n"
    << "fix           pressure all sph/pressure Tait " << num(in.tait.B) << ' ' << num(in.f.density) << ' '
    << num(in.tait.gamma) << "   # p = B((rho/rho0)^gamma - 1)";
  if (choiceName(in.def.model.eos) == "linear")
    o << ": demsph linear p = c^2 (rho - rho0) is gamma 1, B = chi B";
  o << "\n\n";
}

/// `velocity fluid set ...` for the initial velocity; a non-uniform field through an atom-style variable.
void writeFluidVelocity(std::ostream& o, const DeckInputs& in) {
  const DomainDef& d = *in.def.domain;
  auto setComponent = [&](int component, const std::string& expression, const std::string& comment) {
    o << "variable      v_init atom " << expression << "   # " << comment << '\n'
      << "velocity      fluid set";
    for (int k = 0; k < 3; ++k) o << (k == component ? " v_v_init" : " 0");
    o << " units box\n";
  };
  std::visit(
      [&](const auto& iv) {
        using T = std::decay_t<decltype(iv)>;
        if constexpr (std::is_same_v<T, UniformVelocity>) {
          o << "velocity      fluid set " << num(iv.value[0]) << ' ' << num(iv.value[1]) << ' '
            << num(iv.value[2]) << " units box   # fluid.initial_velocity uniform\n";
        } else if constexpr (std::is_same_v<T, ShearWaveVelocity>) {
          // λ absent (0 in a CaseDef built in code): the domain length along the axis, the reader's default.
          const double lambda = iv.wavelength > 0.0 ? iv.wavelength : d.hi[iv.axis] - d.lo[iv.axis];
          setComponent(iv.component,
                       num(iv.amplitude) + "*sin(2*PI*(" + kAxisName[iv.axis] + "-(" + num(d.lo[iv.axis]) +
                           "))/" + num(lambda) + ")",
                       "shear_wave: U sin(2 pi (x_axis - lo_axis)/lambda)");
        } else {
          setComponent(iv.component, num(iv.rate) + "*(" + kAxisName[iv.axis] + "-(" + num(iv.origin) + "))",
                       "linear_shear: rate (x_axis - origin)");
        }
      },
      in.f.initialVelocity);
  for (const FluidWallDef& w : in.f.walls) {
    o << "velocity      wall_" << w.name << " set " << num(w.velocity[0]) << ' ' << num(w.velocity[1]) << ' '
      << num(w.velocity[2]) << " units box   # fluid.walls \"" << w.name << "\" velocity [m/s]\n";
  }
}

void writeIntegration(std::ostream& o, const DeckInputs& in, const LiggghtsDeck& deck) {
  o << "timestep      " << num(deck.dt) << "   # time.dt [s]\n";
  const Vec3& g = in.def.gravity;
  if (g.norm() > 0.0) {
    // fix gravity takes the acceleration itself (force m g per atom), as demsph's gravity is defined, and
    // acts on the fluid group only: demsph's walls feel no body force, and the walls' setforce then records
    // the pair forces alone (the wall_force monitor).
    o << "fix           gravity fluid gravity " << num(g.norm()) << " vector " << num(g[0] / g.norm()) << ' '
      << num(g[1] / g.norm()) << ' ' << num(g[2] / g.norm()) << "   # gravity [m/s^2] on the fluid\n";
  }
  o << "fix           integr all nve/sph   # velocity Verlet of positions, velocities and densities\n";
  for (const FluidWallDef& w : in.f.walls) {
    o << "fix           sf_" << w.name << " wall_" << w.name << " setforce 0 0 0   # constant velocity; f_sf_"
      << w.name << " = force before zeroing [N]\n";
  }
  o << '\n';
}

void writeOutputs(std::ostream& o, const DeckInputs& in, const LiggghtsDeck& deck) {
  const long long n = deck.outputEvery;
  const DomainDef& d = *in.def.domain;
  o << "variable      time equal step*dt\n"
    << "compute       rho_min fluid reduce min rho\n"
    << "compute       rho_max fluid reduce max rho\n"
    << "thermo_style  custom step v_time atoms ke c_rho_min c_rho_max";
  for (const FluidWallDef& w : in.f.walls)
    o << " f_sf_" << w.name << "[1] f_sf_" << w.name << "[2] f_sf_" << w.name << "[3]";
  o << '\n' << "thermo        " << n << '\n' << "thermo_modify lost warn norm no flush yes\n";
  for (const FluidWallDef& w : in.f.walls) {
    o << "fix           fav_" << w.name << " all ave/time 1 " << n << ' ' << n << " f_sf_" << w.name
      << "[1] f_sf_" << w.name << "[2] f_sf_" << w.name << "[3] file wall_force_" << w.name << ".txt\n";
  }
  for (const MonitorDef& m : in.def.monitors) {
    const auto* p = std::get_if<VelocityProfileMonitor>(&m.kind);
    if (!p) continue;
    // Reduced units: the bins divide the box (= the domain) into exactly `bins` slabs; in box units
    // delta = L/bins can round so that LIGGGHTS adds a bin. Atoms beyond the edge bins count in them. With
    // a "range" the bins start at its lower edge with its width / bins; LIGGGHTS adds bins of that width
    // outside it until the box is covered, so the monitor's bins are those with centres in the range.
    const int a = p->axis;
    const double length = d.hi[a] - d.lo[a];
    const auto [lo, width] = p->loAndWidth(d.lo[a], d.hi[a]);
    const double origin = p->range ? (lo - d.lo[a]) / length : 0.0;
    const double delta = p->range ? width / length : 1.0 / double(p->bins);
    o << "fix           vp_" << m.name << " fluid ave/spatial 1 " << n << ' ' << n << ' ' << kAxisName[a]
      << ' ' << num(origin) << ' ' << num(delta) << " v" << kAxisName[p->component]
      << " units reduced file velocity_profile_" << m.name << ".txt   # monitor \"" << m.name
      << "\": " << p->bins << " bins along " << kAxisName[p->axis] << '\n';
  }
  o << '\n';
}

void writeRun(std::ostream& o, const DeckInputs& in, const LiggghtsDeck& deck) {
  const double reached = double(deck.steps) * deck.dt;
  o << "run           " << deck.steps << "   # round(time.end / dt) = round(" << num(in.def.time->end)
    << " / " << num(deck.dt) << ")";
  if (std::abs(reached - in.def.time->end) > 1e-9 * in.def.time->end)
    o << "; ends at " << num(reached) << " s";
  o << '\n';
}

// ---- a DEM case of true spheres ---------------------------------------------------------------------------

/// The LIGGGHTS atom type of each body: one per distinct contact material (E, ν, e), 1-based.
struct SphereTypes {
  std::vector<int> typeOf;                   ///< per body
  std::vector<kernels::Material> materials;  ///< per type
};

SphereTypes sphereTypes(const CaseDef& def) {
  SphereTypes t;
  for (const BodyDef& b : def.bodies) {
    const kernels::Material& m = *b.material;
    auto same = [&](const kernels::Material& o) {
      return o.E == m.E && o.nu == m.nu && o.restitution == m.restitution;
    };
    const auto it = std::find_if(t.materials.begin(), t.materials.end(), same);
    t.typeOf.push_back(int(it - t.materials.begin()) + 1);
    if (it == t.materials.end()) t.materials.push_back(m);
  }
  return t;
}

void checkSpheresRepresentable(const CaseDef& def) {
  const std::string law(choiceName(def.model.normalLaw));
  if (law != kernels::HertzLiggghts::name) {
    refuse(def, "/model/normal_law",
           "\"" + law +
               "\" is not representable in LIGGGHTS: LIGGGHTS' `pair gran model hertz` is demsph's "
               "\"hertz_liggghts\" (Hertz with its restitution damping); the paper's laws act on the overlap "
               "volume");
  }
  if (!def.time) refuse(def, "(root)", "the LIGGGHTS export of a DEM case needs a \"time\" section");
  if (!def.time->dt) {
    refuse(def, "/time",
           "the LIGGGHTS export needs a fixed \"dt\": LIGGGHTS runs one timestep, demsph's automatic DEM "
           "step is "
           "t_c/50 at the impact speed (`demsph run` reports it in summary.json)");
  }
  for (std::size_t i = 0; i < def.bodies.size(); ++i) {
    const BodyDef& b = def.bodies[i];
    const std::string at = "/bodies/" + std::to_string(i);
    if (!std::holds_alternative<SphereShape>(b.shape.kind)) {
      refuse(def, at + "/shape",
             std::string("body \"") + b.name + "\" is a \"" +
                 std::visit([](const auto& k) { return std::decay_t<decltype(k)>::kType; }, b.shape.kind) +
                 "\": LIGGGHTS has no convex polyhedra; only \"sphere\" bodies are exported");
    }
    if (!b.material) refuse(def, at + "/material", "missing (LIGGGHTS needs E, nu and the restitution)");
    if (!std::holds_alternative<FreeMotion>(b.motion)) {
      refuse(def, at + "/motion",
             std::string("body \"") + b.name + "\" is \"" + motionName(b.motion) +
                 "\": the export writes free spheres only (fixed and prescribed spheres are not mapped yet)");
    }
    if (b.tile) refuse(def, at + "/tile", "a tiled body is not exported (one atom per body)");
    if (b.angularVelocity.norm() > 0.0) {
      refuse(def, at + "/angular_velocity",
             "an initial spin is not exported (LIGGGHTS' omega is not mapped yet)");
    }
    const bool frictionless =
        std::holds_alternative<boost::mp11::mp_identity<kernels::NoFriction>>(def.model.friction) ||
        b.material->friction == 0.0;
    if (!frictionless) {
      refuse(def, at + "/material/friction",
             "friction is not representable: LIGGGHTS' tangential history model is not demsph's history-free "
             "smoothed Coulomb law; give friction 0 or model.friction \"none\"");
    }
  }
}

bool isLiggghtsId(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

/// The LIGGGHTS quantity of a body monitor, or nullptr for a monitor the deck does not write.
const char* atomQuantity(const MonitorKind& kind) {
  if (std::holds_alternative<BodyForceMonitor>(kind)) return "f";
  if (std::holds_alternative<BodyVelocityMonitor>(kind)) return "v";
  if (std::holds_alternative<BodyPositionMonitor>(kind)) return "";
  return nullptr;
}

std::string bodyOf(const MonitorKind& kind) {
  return std::visit(
      [](const auto& k) -> std::string {
        if constexpr (requires { k.body; })
          return k.body;
        else
          return {};
      },
      kind);
}

LiggghtsDeck exportSpheres(const CaseDef& def) {
  checkSpheresRepresentable(def);
  for (const MonitorDef& m : def.monitors) {
    if (atomQuantity(m.kind) && !isLiggghtsId(m.name)) {
      refuse(
          def, m.path,
          "monitor name \"" + m.name + "\" cannot name a LIGGGHTS variable (letters, digits and '_' only)");
    }
  }
  LiggghtsDeck deck;
  deck.dt = *def.time->dt;
  setSteps(def, deck);
  const SphereTypes types = sphereTypes(def);
  const int nt = int(types.materials.size());

  // The box: the domain, or the bodies' reach over the run (|v| end + |g| end²/2 beyond each sphere) plus 10
  // %.
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  double rMax = 0.0;
  const double end = def.time->end;
  for (std::size_t i = 0; i < def.bodies.size(); ++i) {
    const BodyDef& b = def.bodies[i];
    const double r = std::get<SphereShape>(b.shape.kind).radius;
    rMax = std::max(rMax, r);
    const double travel = b.velocity.norm() * end, fall = 0.5 * def.gravity.norm() * end * end;
    const double reach = r + travel + fall;
    const Vec3 bodyLo = b.position - Vec3::Constant(reach), bodyHi = b.position + Vec3::Constant(reach);
    if (!def.domain && !(bodyLo.allFinite() && bodyHi.allFinite() && (1.2 * (bodyHi - bodyLo)).allFinite())) {
      // The box LIGGGHTS needs, the bodies' reach over the run, overflows a double: say which term does.
      const std::string key = !std::isfinite(fall)     ? "/gravity"
                              : !std::isfinite(travel) ? "/bodies/" + std::to_string(i) + "/velocity"
                              : std::isfinite(r + travel + fall) && std::abs(r) < 1e300
                                  ? "/bodies/" + std::to_string(i) + "/position"
                                  : "/bodies/" + std::to_string(i) + "/shape/radius";
      refuse(def, key,
             "the box of the deck, the reach of body \"" + b.name + "\" over the run (radius " + num(r) +
                 " m, |v| end and |g| end²/2) from its position, overflows a double; give a \"domain\" or "
                 "smaller values");
    }
    lo = lo.cwiseMin(bodyLo);
    hi = hi.cwiseMax(bodyHi);
  }
  const Vec3 pad = 0.1 * (hi - lo);
  std::array<bool, 3> periodic{false, false, false};
  if (def.domain) {
    lo = def.domain->lo;
    hi = def.domain->hi;
    periodic = def.domain->periodic;
  } else {
    lo -= pad;
    hi += pad;
  }

  std::ostringstream o;
  o << "# LIGGGHTS 3.8 deck of the demsph case \"" << def.name << "\" (" << def.file
    << "), written by `demsph export liggghts`.\n"
    << "# Run: liggghts -in " << kDeckName << "   (MPI: mpirun -np 4 liggghts -in " << kDeckName << ")\n"
    << "# SI units. Mapping and refusals: docs/liggghts.md. demsph model: normal_law "
    << choiceName(def.model.normalLaw) << " (LIGGGHTS pair gran model hertz), friction "
    << choiceName(def.model.friction) << " (all friction coefficients 0 here).\n"
    << "# Atom i is body i of the case (1-based, case order); one atom type per distinct material.\n"
    << "# Output files (every " << deck.outputEvery << " steps = output.interval " << num(def.output.interval)
    << " s / dt):\n";
  for (const MonitorDef& m : def.monitors) {
    const char* q = atomQuantity(m.kind);
    if (!q) {
      o << "#   (monitor \"" << m.name << "\" has no LIGGGHTS counterpart here and is not written)\n";
      continue;
    }
    deck.files.push_back("monitor_" + m.name + ".txt");
    o << "#   monitor_" << m.name << ".txt: '# Fix print output for fix p_" << m.name
      << "', then one row per output: t [s], then x, y, z of body \"" << bodyOf(m.kind) << "\"'s "
      << (std::string(q) == "f"   ? "force [N]"
          : std::string(q) == "v" ? "velocity [m/s]"
                                  : "position [m]")
      << '\n';
  }
  o << "#   log.liggghts: thermo columns step, v_time [s], atoms, ke [J]\n\n";

  o << "atom_style    granular\n"
    << "atom_modify   map array\n"
    << "communicate   single vel yes\n"
    << "units         si\n"
    << "newton        off\n"
    << "boundary     ";
  for (int k = 0; k < 3; ++k) o << ' ' << (periodic[k] ? 'p' : 'f');
  o << "   # domain.periodic; open axes are fixed boundaries (atoms leaving are lost)\n"
    << "region        box block";
  for (int k = 0; k < 3; ++k) o << ' ' << num(lo[k]) << ' ' << num(hi[k]);
  o << " units box   # " << (def.domain ? "domain.box" : "the bodies' reach over the run, plus 10 %") << '\n'
    << "create_box    " << nt << " box   # one atom type per distinct material (E, nu, restitution)\n"
    << "neighbor      " << num(0.1 * rMax) << " bin   # skin 0.1 x the largest radius; affects speed only\n"
    << "neigh_modify  delay 0\n\n";

  auto perType = [&](const char* id, const char* name, auto value, const char* comment) {
    o << "fix           " << id << " all property/global " << name << " peratomtype";
    for (const kernels::Material& m : types.materials) o << ' ' << num(value(m));
    o << "   # " << comment << '\n';
  };
  auto perPair = [&](const char* id, const char* name, auto value, const char* comment) {
    o << "fix           " << id << " all property/global " << name << " peratomtypepair " << nt;
    for (const kernels::Material& a : types.materials)
      for (const kernels::Material& b : types.materials) o << ' ' << num(value(a, b));
    o << "   # " << comment << '\n';
  };
  perType(
      "m1", "youngsModulus", [](const kernels::Material& m) { return m.E; }, "material E [Pa]");
  perType(
      "m2", "poissonsRatio", [](const kernels::Material& m) { return m.nu; }, "material nu [-]");
  perPair(
      "m3", "coefficientRestitution",
      [](const kernels::Material& a, const kernels::Material& b) {
        return kernels::pairMean(a.restitution, b.restitution);
      },
      "the pair's mean restitution, as demsph mixes it");
  perPair(
      "m4", "coefficientFriction", [](const kernels::Material&, const kernels::Material&) { return 0.0; },
      "no friction");
  o << "pair_style    gran model hertz tangential history   # Fn = kn d + gamma_n d' (not clipped), "
       "kernels/contact/hertz_liggghts.hpp\n"
    << "pair_coeff    * *\n\n";

  for (std::size_t i = 0; i < def.bodies.size(); ++i) {
    const BodyDef& b = def.bodies[i];
    const std::size_t id = i + 1;
    const double r = std::get<SphereShape>(b.shape.kind).radius;
    o << "create_atoms  " << types.typeOf[i] << " single " << num(b.position[0]) << ' ' << num(b.position[1])
      << ' ' << num(b.position[2]) << " units box   # body \"" << b.name << "\"\n"
      << "set           atom " << id << " diameter " << num(2.0 * r) << " density " << num(b.density) << '\n'
      << "group         b" << id << " id " << id << '\n'
      << "velocity      b" << id << " set " << num(b.velocity[0]) << ' ' << num(b.velocity[1]) << ' '
      << num(b.velocity[2]) << " units box\n";
    deck.groups.push_back({std::string("b").append(std::to_string(id)), types.typeOf[i], {1, 1, 1}});
  }
  o << '\n' << "timestep      " << num(deck.dt) << "   # time.dt [s]\n";
  const Vec3& g = def.gravity;
  if (g.norm() > 0.0) {
    o << "fix           gravity all gravity " << num(g.norm()) << " vector " << num(g[0] / g.norm()) << ' '
      << num(g[1] / g.norm()) << ' ' << num(g[2] / g.norm()) << "   # gravity [m/s^2]\n";
  }
  o << "fix           integr all nve/sphere   # velocity Verlet, as demsph's kick-drift-kick\n"
    << "variable      time equal step*dt\n";
  for (const MonitorDef& m : def.monitors) {
    const char* q = atomQuantity(m.kind);
    if (!q) continue;
    const std::string body = bodyOf(m.kind);
    const auto it =
        std::find_if(def.bodies.begin(), def.bodies.end(), [&](const BodyDef& b) { return b.name == body; });
    const std::size_t id = std::size_t(it - def.bodies.begin()) + 1;
    o << "variable      " << m.name << "_x equal " << q << "x[" << id << "]\n"
      << "variable      " << m.name << "_y equal " << q << "y[" << id << "]\n"
      << "variable      " << m.name << "_z equal " << q << "z[" << id << "]\n"
      << "fix           p_" << m.name << " all print " << deck.outputEvery << " \"${time} ${" << m.name
      << "_x} ${" << m.name << "_y} ${" << m.name << "_z}\" file monitor_" << m.name << ".txt screen no\n";
  }
  o << "thermo_style  custom step v_time atoms ke\n"
    << "thermo        " << deck.outputEvery << '\n'
    << "thermo_modify lost warn norm no flush yes\n\n";
  const double reached = double(deck.steps) * deck.dt;
  o << "run           " << deck.steps << "   # round(time.end / dt) = round(" << num(end) << " / "
    << num(deck.dt) << ")";
  if (std::abs(reached - end) > 1e-9 * end) o << "; ends at " << num(reached) << " s";
  o << '\n';
  deck.text = o.str();
  return deck;
}

}  // namespace

LiggghtsDeck exportLiggghts(const CaseDef& def) {
  if (!def.fluid && !def.bodies.empty()) return exportSpheres(def);
  checkRepresentable(def);
  const FluidDef& f = *def.fluid;
  DeckInputs in{def, f, kernelName(def), taitConstants(def, f), artificialViscosity(def, f)};
  in.c0 = std::sqrt(f.eos.chi * f.eos.B / f.density);  // docs/case-format.md, eos
  in.types = 1 + int(f.walls.size());

  LiggghtsDeck deck;
  deck.soundSpeed = in.c0;
  deck.dt = timeStep(def, in.c0, in.visc.alpha);
  setSteps(def, deck);
  // LIGGGHTS numbers its atoms with 32-bit IDs (tagint, the default build): at most 2^31 − 1 of them.
  auto atomsIn = [&](const BoxRegion& r) {
    double n = 1.0;
    for (int k = 0; k < 3; ++k) n *= std::floor((r.hi[k] - r.lo[k]) / f.spacing + 1e-6);  // layersOf's count
    return n;
  };
  double atoms = atomsIn(f.region);
  for (const FluidWallDef& w : f.walls) atoms += atomsIn(w.region);
  if (!(atoms <= kMaxLiggghtsSteps)) {
    refuse(def, "/fluid/spacing",
           "at spacing " + message(f.spacing) + " m the deck would create " + message(atoms) +
               " atoms, more than LIGGGHTS' 32-bit atom IDs can number (2^31 − 1)");
  }
  deck.groups.push_back({"fluid", 1, layersOf(f.region, f.spacing)});
  for (std::size_t w = 0; w < f.walls.size(); ++w) {
    deck.groups.push_back({"wall_" + f.walls[w].name, int(w) + 2, layersOf(f.walls[w].region, f.spacing)});
    deck.files.push_back("wall_force_" + f.walls[w].name + ".txt");
  }
  for (const MonitorDef& m : def.monitors)
    if (std::holds_alternative<VelocityProfileMonitor>(m.kind))
      deck.files.push_back("velocity_profile_" + m.name + ".txt");

  std::ostringstream o;
  writeHeader(o, in, deck);
  writeSetup(o, in, deck);
  writeModel(o, in);
  writeFluidVelocity(o, in);
  writeIntegration(o, in, deck);
  writeOutputs(o, in, deck);
  writeRun(o, in, deck);
  deck.text = o.str();
  return deck;
}

std::filesystem::path writeLiggghtsDeck(const LiggghtsDeck& deck, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw io::OutputError(dir.string() + ": cannot create the folder: " + ec.message());
  const std::filesystem::path file = dir / kDeckName;
  std::ofstream out(file, std::ios::binary);
  out << deck.text;
  out.close();
  if (!out) throw io::OutputError(file.string() + ": cannot write");
  return file;
}

}  // namespace demsph::cases
