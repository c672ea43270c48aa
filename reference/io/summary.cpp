#include "io/summary.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <system_error>

#include "io/number_format.hpp"

namespace demsph::io {

namespace {

using Json = nlohmann::ordered_json;

Json finite(double x, const std::string& what) {
  if (!std::isfinite(x)) throw OutputError("summary.json: " + what + " is not finite; refusing to write it");
  return x;
}

/// A time-step limit: +inf means that limit does not apply (no viscosity, no acceleration): null.
Json limit(double x, const std::string& what) {
  if (x == std::numeric_limits<double>::infinity()) return nullptr;
  return finite(x, what);
}

Json values(const std::vector<double>& v, bool scalar, const std::string& what) {
  if (scalar) {
    if (v.size() != 1) throw OutputError("summary.json: " + what + " should hold one value");
    return finite(v[0], what);
  }
  Json out = Json::array();
  for (double x : v) out.push_back(finite(x, what));
  return out;
}

}  // namespace

nlohmann::ordered_json summaryJson(const RunSummary& s) {
  Json j;
  j["case"] = s.caseName;
  // A DEM run names a detector; every other summary is a fluid run's.
  const bool dem = !s.detector.empty(), fluid = !s.kernel.empty() || !dem;
  Json model = Json::object();
  if (fluid)
    model.update(
        Json{{"kernel", s.kernel}, {"eos", s.eos}, {"viscosity", s.viscosity}, {"scalar", s.scalar}});
  if (dem)
    model.update(Json{{"detector", s.detector}, {"normal_law", s.normalLaw}, {"friction", s.friction}});
  if (!s.wallCoupling.empty()) model["wall_coupling"] = s.wallCoupling;
  if (!s.couplingTorque.empty()) model["coupling_torque"] = s.couplingTorque;
  j["model"] = std::move(model);
  j["steps"] = s.steps;
  j["sim_time"] = finite(s.simTime, "sim_time");
  j["wall_seconds"] = finite(s.wallSeconds, "wall_seconds");
  j["threads"] = s.threads;
  j["particles"] = Json{{"fluid", s.fluidParticles}, {"bodies", s.bodies}};
  j["dt"] = finite(s.dt, "dt");
  Json limits = Json::object();
  if (fluid) {
    limits.update(Json{{"acoustic", limit(s.dtAcoustic, "dt_limits.acoustic")},
                       {"viscous", limit(s.dtViscous, "dt_limits.viscous")},
                       {"force", limit(s.dtForce, "dt_limits.force")}});
  }
  if (dem) limits["contact"] = limit(s.dtContact, "dt_limits.contact");
  j["dt_limits"] = std::move(limits);
  if (s.demSubcycling)
    j["dem_substeps"] =
        Json{{"max", s.demSubstepsMax}, {"last", s.demSubstepsLast}, {"total", s.demSubstepsTotal}};
  if (fluid) j["max_mach"] = finite(s.maxMach, "max_mach");
  if (dem) {
    j["impact_speed"] = finite(s.impactSpeed, "impact_speed");
    j["contacts_max"] = s.contactsMax;
  }
  if (!s.wallCoupling.empty()) {
    j["coupling"] = Json{{"removed_fluid_particles", s.removedFluidParticles},
                         {"fluid_particles_inside_solids", s.insideSolidsEnd},
                         {"fluid_particles_inside_solids_max", s.insideSolidsMax},
                         {"contacts_max", s.couplingContactsMax}};
    if (s.dummyParticles > 0) {
      j["coupling"]["dummy_particles"] = s.dummyParticles;
      j["coupling"]["packing"] = Json{{"iterations", s.packingIterations},
                                      {"particles_moved", s.packingMoved},
                                      {"last_shift", finite(s.packingLastShift, "packing last_shift")}};
    }
  }
  j["status"] = s.status;
  if (!s.diagnostic.empty()) j["diagnostic"] = s.diagnostic;
  Json monitors = Json::object();
  for (const MonitorResult& m : s.monitors) {
    monitors[m.name] = Json{{"mean", values(m.mean, m.scalar, "monitor " + m.name + " mean")},
                            {"final", values(m.final, m.scalar, "monitor " + m.name + " final")},
                            {"unit", m.unit}};
    if (!m.reference.empty()) {
      monitors[m.name]["reference"] =
          Json{{"value", values(m.reference, m.scalar, "monitor " + m.name + " reference")},
               {"source", m.referenceSource}};
    }
  }
  j["monitors"] = std::move(monitors);
  return j;
}

void writeFileAtomically(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(tmp.string() + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) throw OutputError(tmp.string() + ": write error");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw OutputError(file.string() + ": cannot rename the temporary file into place: " + ec.message());
}

void writeSummary(const std::filesystem::path& file, const RunSummary& summary) {
  writeFileAtomically(file, summaryJson(summary).dump(2) + "\n");
}

}  // namespace demsph::io
