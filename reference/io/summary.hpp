// summary.json: what a run did and what its monitors measured (format in docs/case-format.md, "Running a
// case"). Keys in this order: case, model, steps, sim_time, wall_seconds, threads, particles, dt, dt_limits,
// [dem_substeps: a sub-cycled coupled run], [max_mach: fluid runs], [impact_speed, contacts_max: DEM runs],
// status, [diagnostic], monitors. The model holds the axes of the run: kernel, eos, viscosity, scalar for a
// fluid; detector, normal_law, friction for the DEM.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace demsph::io {

/// One monitor's result: a scalar (one value) or the components of a vector or profile.
struct MonitorResult {
  std::string name;
  std::string unit;               ///< e.g. "J", "kg m/s", "kg/m^3", "-", "m/s"
  bool scalar = true;             ///< one value: written as a number, otherwise as an array
  std::vector<double> mean;       ///< time average over the monitor's window at the end of the run
  std::vector<double> final;      ///< at the last good time
  std::vector<double> reference;  ///< the case's reference value (empty: none)
  std::string referenceSource;    ///< where it comes from
};

struct RunSummary {
  std::string caseName;
  std::string kernel, eos, viscosity,
      scalar;  ///< the JSON names of the instantiated fluid variants ("": no fluid)
  std::string detector, normalLaw,
      friction;               ///< the JSON names of the instantiated DEM variants ("": no DEM)
  std::uint64_t steps = 0;    ///< completed steps [-]
  double simTime = 0.0;       ///< simulated time reached [s]
  double wallSeconds = 0.0;   ///< wall-clock time of the step loop and its output [s]
  std::uint32_t threads = 1;  ///< threads of the run's parallel loops (OpenMP) [-]
  std::uint64_t fluidParticles = 0, bodies = 0;
  double dt = 0.0;                                          ///< the last step size the scheme chose [s]
  double dtAcoustic = 0.0, dtViscous = 0.0, dtForce = 0.0;  ///< the limits at the end [s]; +inf: written null
  double maxMach = 0.0;                                     ///< max over the run of max|v| / c [-] (fluid)
  double dtContact = 0.0;         ///< the DEM contact limit t_c / 50 at the impact speed, t = 0 [s]
  double impactSpeed = 0.0;       ///< the impact speed the DEM step resolves [m/s]
  std::uint64_t contactsMax = 0;  ///< most DEM contacts in one force evaluation [-]
  /// A coupled run: the wall coupling's JSON name ("": not coupled) and the coupling's counts.
  std::string wallCoupling;
  std::string couplingTorque;  ///< model.coupling_torque of a coupled run ("symmetric_stress", "morris")
  std::uint64_t removedFluidParticles =
      0;  ///< lattice sites left out at t = 0 (inside or within the stand-off of a body)
  /// The dummy-particle coupling: its particles [-], and the packing of the fluid against them at t = 0
  /// (steps made [-], particles it could move [-], the largest shift of its last step [m]); dummyParticles =
  /// 0: none.
  std::uint64_t dummyParticles = 0;
  std::uint64_t packingIterations = 0, packingMoved = 0;
  double packingLastShift = 0.0;
  std::uint64_t insideSolidsEnd = 0;      ///< fluid particles on or inside a solid at the end [-]
  std::uint64_t insideSolidsMax = 0;      ///< most of them at any step [-]
  std::uint64_t couplingContactsMax = 0;  ///< most particle–body contacts in one step [-]
  /// time.dem_subcycling of a coupled run: the DEM's sub-steps per fluid step, most, in the last step, and in
  /// all steps [-] (written only when sub-cycled).
  bool demSubcycling = false;
  std::uint64_t demSubstepsMax = 0, demSubstepsLast = 0, demSubstepsTotal = 0;
  std::string status = "ok";  ///< "ok" or "unstable"
  std::string diagnostic;     ///< why the run stopped (status "unstable" only)
  std::vector<MonitorResult> monitors;
};

/// The summary as JSON. Throws OutputError if a value is NaN or infinite (the dt limits may be +inf, meaning
/// "no limit": they are written null).
nlohmann::ordered_json summaryJson(const RunSummary& summary);

/// Write summaryJson(summary), indented by 2, to `file` (through a temporary file, renamed into place).
void writeSummary(const std::filesystem::path& file, const RunSummary& summary);

/// Write `text` to `file` through `file`.tmp renamed into place, so a reader never sees half a file.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

}  // namespace demsph::io
