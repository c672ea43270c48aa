// The monitors of a case (docs/case-format.md, "monitors"): quantities of the fluid (MonitorSet) or of the
// DEM bodies (DemMonitorSet) sampled after every step. The samples (MonitorSeries) give series.csv (the rows
// at the output times) and, in summary.json, each monitor's final value and its time average over the last
// `window` fraction of the run (trapezoidal rule over the steps).
//
// Sums run in particle (body) order in double precision whatever the solver's scalar type, so the same state
// gives the same numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "cases/case_def.hpp"
#include "dem/dem_solver.hpp"
#include "io/summary.hpp"
#include "sph/fluid_state.hpp"

namespace demsph::run {

/// max |v| over the particles [m/s].
template <class Real>
double maxSpeed(const sph::FluidState<Real>& s) {
  double vmax = 0.0;
  for (const auto& v : s.v) vmax = std::max(vmax, double(v.norm()));
  return vmax;
}

/// The samples of a case's monitors: one row per sample (its time and one value per column), and from them
/// each monitor's final value and window mean. MonitorSet and DemMonitorSet fill the rows.
class MonitorSeries {
 public:
  explicit MonitorSeries(std::vector<cases::MonitorDef> monitors);

  /// The series.csv columns after `time`, in monitor order.
  const std::vector<std::string>& columns() const { return columns_; }

  /// The values of the last sample, one per column.
  std::span<const double> last() const;

  /// Final value and window mean of each monitor (at least one sample must have been taken).
  std::vector<io::MonitorResult> results() const;

 protected:
  /// Start the sample at time t [s]: the row to fill, columns().size() values (monitor i from offsets_[i]).
  double* newRow(double t);

  std::vector<cases::MonitorDef> monitors_;
  std::vector<std::size_t> offsets_;  ///< first column of each monitor

 private:
  std::vector<std::string> columns_;
  std::vector<double> times_;
  std::vector<double> values_;  ///< samples × columns, row-major
};

/// The monitors of a fluid run.
class MonitorSet : public MonitorSeries {
 public:
  /// `soundSpeed` c [m/s] (for max_mach).
  MonitorSet(std::vector<cases::MonitorDef> monitors, const sph::Domain& domain, double soundSpeed);

  /// Evaluate every monitor on `state` at time t [s] and record the sample.
  template <class Real>
  void sample(double t, const sph::FluidState<Real>& state);

  /// Bins of velocity profiles that were empty in some sample (their mean is written 0): one message each.
  const std::vector<std::string>& emptyBinMessages() const { return emptyBins_; }

 private:
  template <class Real>
  void evaluate(const cases::MonitorDef& m, const sph::FluidState<Real>& s, double* out);

  sph::Domain domain_;
  double soundSpeed_;
  std::vector<std::string> emptyBins_;
  std::vector<bool> warnedEmpty_;
  std::vector<double> binSum_;
  std::vector<std::size_t> binCount_;
};

/// The bodies a case's body monitors can name: one group per case body, a tiled body's group holding all
/// its copies (cases::TileDef).
struct BodyGroup {
  std::string name;
  std::vector<std::size_t> members;  ///< body indices, at least one
};

/// The monitors of a DEM run: body_position, body_velocity, body_angular_velocity, body_force, body_torque
/// (of the body group a monitor names: a group of several copies reports the mean position and velocity,
/// the angular velocity of its first copy (they move together), the total force and the total torque about
/// the mean position), contact_count, and kinetic_energy (Σ over the free bodies of ½ m v² + ½ L·ω).
class DemMonitorSet : public MonitorSeries {
 public:
  /// A body monitor's "body" is looked up in `groups` (std::invalid_argument if absent: the case reader
  /// has checked the names).
  DemMonitorSet(std::vector<cases::MonitorDef> monitors, const std::vector<BodyGroup>& groups);

  /// Evaluate every monitor on the bodies and the contact count of the last force evaluation at time t [s].
  void sample(double t, std::span<const dem::DemBody> bodies, std::size_t contacts);

 private:
  std::vector<std::vector<std::size_t>> members_;  ///< per monitor: the group's bodies (body monitors only)
};

/// The monitors of a coupled run: the fluid's (MonitorSet) and the bodies' (DemMonitorSet) in one series;
/// kinetic_energy is the sum of the fluid's and the free bodies'.
class CoupledMonitorSet : public MonitorSeries {
 public:
  CoupledMonitorSet(const std::vector<cases::MonitorDef>& monitors, const sph::Domain& domain, double soundSpeed,
                    const std::vector<BodyGroup>& groups);

  template <class Real>
  void sample(double t, const sph::FluidState<Real>& state, std::span<const dem::DemBody> bodies,
              std::size_t contacts) {
    fluid_.sample(t, state);
    dem_.sample(t, bodies, contacts);
    double* row = newRow(t);
    const auto f = fluid_.last(), d = dem_.last();
    for (std::size_t i = 0; i < monitors_.size(); ++i) {
      const std::size_t end = i + 1 < monitors_.size() ? offsets_[i + 1] : columns().size();
      for (std::size_t c = 0; c < end - offsets_[i]; ++c) {
        double v = 0.0;
        if (fluidColumn_[i] != kNone) v += f[fluidColumn_[i] + c];
        if (demColumn_[i] != kNone) v += d[demColumn_[i] + c];
        row[offsets_[i] + c] = v;
      }
    }
  }
  const std::vector<std::string>& emptyBinMessages() const { return fluid_.emptyBinMessages(); }

 private:
  static constexpr std::size_t kNone = std::size_t(-1);
  MonitorSet fluid_;
  DemMonitorSet dem_;
  std::vector<std::size_t> fluidColumn_, demColumn_;  ///< per monitor: first column in each part, or kNone
};

template <class Real>
void MonitorSet::sample(double t, const sph::FluidState<Real>& state) {
  double* row = newRow(t);
  for (std::size_t i = 0; i < monitors_.size(); ++i) evaluate(monitors_[i], state, row + offsets_[i]);
}

template <class Real>
void MonitorSet::evaluate(const cases::MonitorDef& m, const sph::FluidState<Real>& s, double* out) {
  const double mass = double(s.mass);
  std::visit(
      [&]<class Kind>(const Kind& kind) {
        if constexpr (std::is_same_v<Kind, cases::KineticEnergyMonitor>) {
          double e = 0.0;
          for (const auto& v : s.v) e += 0.5 * mass * double(v.squaredNorm());
          out[0] = e;
        } else if constexpr (std::is_same_v<Kind, cases::TotalMomentumMonitor>) {
          double p[3] = {0.0, 0.0, 0.0};
          for (const auto& v : s.v)
            for (int k = 0; k < 3; ++k) p[k] += mass * double(v[k]);
          for (int k = 0; k < 3; ++k) out[k] = p[k];
        } else if constexpr (std::is_same_v<Kind, cases::DensityRangeMonitor>) {
          double lo = s.rho.empty() ? 0.0 : double(s.rho[0]), hi = lo;
          for (Real r : s.rho) {
            lo = std::min(lo, double(r));
            hi = std::max(hi, double(r));
          }
          out[0] = lo;
          out[1] = hi;
        } else if constexpr (std::is_same_v<Kind, cases::MaxMachMonitor>) {
          out[0] = maxSpeed(s) / soundSpeed_;
        } else if constexpr (std::is_same_v<Kind, cases::VelocityProfileMonitor>) {
          const auto bins = static_cast<std::size_t>(kind.bins);
          const double lo = domain_.lo[kind.axis];
          const double width = (domain_.hi[kind.axis] - lo) / kind.bins;
          binSum_.assign(bins, 0.0);
          binCount_.assign(bins, 0);
          for (std::size_t i = 0; i < s.size(); ++i) {
            // Particles beyond an open boundary count in the edge bin.
            const long b = std::clamp(static_cast<long>(std::floor((double(s.x[i][kind.axis]) - lo) / width)), 0L,
                                      static_cast<long>(bins) - 1);
            binSum_[static_cast<std::size_t>(b)] += double(s.v[i][kind.component]);
            ++binCount_[static_cast<std::size_t>(b)];
          }
          for (std::size_t b = 0; b < bins; ++b) {
            out[b] = binCount_[b] > 0 ? binSum_[b] / double(binCount_[b]) : 0.0;
            if (binCount_[b] == 0) {
              const std::size_t monitorIndex = static_cast<std::size_t>(&m - monitors_.data());
              if (!warnedEmpty_[monitorIndex]) {
                warnedEmpty_[monitorIndex] = true;
                emptyBins_.push_back("monitor \"" + m.name + "\": bin " + std::to_string(b) +
                                     " is empty (written as 0 while it is)");
              }
            }
          }
        } else {
          // A DEM monitor: the case reader refuses it in a case without bodies, and `run` runs a case with
          // bodies by runDem.
          throw std::logic_error("monitor \"" + m.name + "\" measures DEM bodies and cannot sample a fluid");
        }
      },
      m.kind);
}

}  // namespace demsph::run
