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
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "cases/case_def.hpp"
#include "dem/dem_solver.hpp"
#include "io/series_csv.hpp"
#include "io/summary.hpp"
#include "run/power_balance.hpp"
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

  /// A value of the last sample that is not finite: the monitor's JSON path and what it is, e.g.
  /// {"/monitors/energy", "monitor \"energy\" (column energy) is inf J"}.
  struct NonFinite {
    std::string path;
    std::string what;
  };
  /// Nothing if every value of the last sample is finite (the state overflowing a double makes one inf: the
  /// loops then stop the run as unstable, and drop the sample, and refuse the case if it is the first).
  std::optional<NonFinite> lastNonFinite() const;
  /// Forget the last sample.
  void dropLast();

  /// Whether a power_balance monitor is among them (its terms are then computed for each sample).
  bool hasPowerBalance() const;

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

/// The particles of one boundary-particle wall (fluid.walls) in the solver's state: [first, first + count).
struct FluidWallRange {
  std::string name;
  std::size_t first = 0, count = 0;
};

/// The monitors of a fluid run. The fluid monitors (kinetic_energy, total_momentum, density_range, max_mach,
/// velocity_profile) see the fluid particles only, [0, fluidCount); wall_force sums m a over a wall's
/// particles, a the pair accelerations the solver reports for its boundary particles.
class MonitorSet : public MonitorSeries {
 public:
  /// `soundSpeed` c [m/s] (for max_mach).
  MonitorSet(std::vector<cases::MonitorDef> monitors, const sph::Domain& domain, double soundSpeed);

  /// The state holds `fluidCount` fluid particles followed by the walls' (default: all particles are fluid).
  /// std::invalid_argument if a wall_force monitor names a wall not in `walls`.
  void setWalls(std::size_t fluidCount, std::vector<FluidWallRange> walls);

  /// Evaluate every monitor on `state` at time t [s] and record the sample. `boundaryAccel`: the pair
  /// accelerations of the boundary particles, index i − (first boundary particle) (FluidSolver).
  template <class Real>
  void sample(double t, const sph::FluidState<Real>& state,
              std::span<const sph::Vec3T<Real>> boundaryAccel = {});

  /// Bins of velocity profiles that were empty in some sample (their mean is written 0): one message each.
  const std::vector<std::string>& emptyBinMessages() const { return emptyBins_; }

 private:
  template <class Real>
  void evaluate(const cases::MonitorDef& m, const sph::FluidState<Real>& s,
                std::span<const sph::Vec3T<Real>> ba, double* out);

  static constexpr std::size_t kNoWall = std::size_t(-1);
  sph::Domain domain_;
  double soundSpeed_;
  std::size_t fluidCount_ = std::size_t(-1);  ///< all particles unless setWalls
  std::vector<FluidWallRange> walls_;
  std::vector<std::string> emptyBins_;
  std::vector<bool> warnedEmpty_;
  std::vector<std::size_t> wallOf_;  ///< per monitor: index into walls_ (wall_force) or kNoWall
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
/// the mean position), contact_count, and kinetic_energy (Σ over the free bodies of ½ m v² + ½ L·ω); the
/// slurry's relative_viscosity, body_load_split, contact_histogram (its histogram rows written by
/// writeHistograms) and body_statistics; power_balance (its input power and the bodies' kinetic energy from
/// the bodies, the rest from PowerTerms).
///
/// A contact belongs to a group's contacts when exactly one of its two bodies is in the group (the copies of
/// a tiled body do not count against one another); its force on the group is Fn n − F_t on body b, the
/// opposite on body a (dem::Contact).
class DemMonitorSet : public MonitorSeries {
 public:
  /// A body monitor's "body" (body_statistics' "bodies") is looked up in `groups` (std::invalid_argument if
  /// absent: the case reader has checked the names). `viscosity` η [Pa s]: relative_viscosity's (a coupled
  /// case's fluid; unused otherwise).
  DemMonitorSet(std::vector<cases::MonitorDef> monitors, const std::vector<BodyGroup>& groups,
                double viscosity = 0.0);

  /// Evaluate every monitor at time t [s] on the bodies and the contacts of the last force evaluation;
  /// `loads`: per body, the forces added to it after the contacts (a coupled run's fluid reactions,
  /// coupling::DemSide::loadForces) [N]; empty: none (a DEM run); `power`: the fluid's and the contacts'
  /// terms of a power_balance monitor (power_balance.hpp).
  void sample(double t, std::span<const dem::DemBody> bodies, std::span<const dem::Contact> contacts,
              std::span<const geometry::Vec3> loads = {}, const PowerTerms& power = {});

  /// Append the last sample's histograms, one row at time t [s], to DIR/NAME_histogram.csv for each
  /// contact_histogram monitor NAME (the file created, with its header "time,NAME_0,…", at the first call).
  /// Throws io::OutputError if a file cannot be written.
  void writeHistograms(const std::filesystem::path& dir, double t) const;

 private:
  std::vector<std::vector<std::size_t>> members_;  ///< per monitor: the group's bodies (body monitors only)
  std::vector<std::vector<char>> inGroup_;  ///< per monitor: per body, whether it is in members_ (contacts)
  std::vector<std::vector<double>> histogram_;  ///< per monitor: the last sample's bins (contact_histogram)
  mutable std::vector<std::unique_ptr<io::SeriesWriter>> histogramFile_;  ///< per monitor, once written
  double viscosity_;                                                      ///< η [Pa s]
};

/// The monitors of a coupled run: the fluid's (MonitorSet) and the bodies' (DemMonitorSet) in one series;
/// kinetic_energy is the sum of the fluid's and the free bodies'.
class CoupledMonitorSet : public MonitorSeries {
 public:
  /// `viscosity` η [Pa s] (relative_viscosity).
  CoupledMonitorSet(const std::vector<cases::MonitorDef>& monitors, const sph::Domain& domain,
                    double soundSpeed, const std::vector<BodyGroup>& groups, double viscosity);

  /// The fluid, the bodies and the contacts of the last force evaluation, and the forces the fluid added to
  /// each body (DemMonitorSet::sample).
  template <class Real>
  void sample(double t, const sph::FluidState<Real>& state, std::span<const dem::DemBody> bodies,
              std::span<const dem::Contact> contacts, std::span<const geometry::Vec3> loads,
              const PowerTerms& power = {}) {
    fluid_.sample(t, state);
    dem_.sample(t, bodies, contacts, loads, power);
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
  void writeHistograms(const std::filesystem::path& dir, double t) const { dem_.writeHistograms(dir, t); }

 private:
  static constexpr std::size_t kNone = std::size_t(-1);
  MonitorSet fluid_;
  DemMonitorSet dem_;
  std::vector<std::size_t> fluidColumn_, demColumn_;  ///< per monitor: first column in each part, or kNone
};

template <class Real>
void MonitorSet::sample(double t, const sph::FluidState<Real>& state,
                        std::span<const sph::Vec3T<Real>> boundaryAccel) {
  double* row = newRow(t);
  for (std::size_t i = 0; i < monitors_.size(); ++i)
    evaluate(monitors_[i], state, boundaryAccel, row + offsets_[i]);
}

template <class Real>
void MonitorSet::evaluate(const cases::MonitorDef& m, const sph::FluidState<Real>& s,
                          std::span<const sph::Vec3T<Real>> ba, double* out) {
  const double mass = double(s.mass);
  const std::size_t nf = std::min(fluidCount_, s.size());  // the fluid particles come first
  std::visit(
      [&]<class Kind>(const Kind& kind) {
        if constexpr (std::is_same_v<Kind, cases::KineticEnergyMonitor>) {
          double e = 0.0;
          for (std::size_t i = 0; i < nf; ++i) e += 0.5 * mass * double(s.v[i].squaredNorm());
          out[0] = e;
        } else if constexpr (std::is_same_v<Kind, cases::TotalMomentumMonitor>) {
          double p[3] = {0.0, 0.0, 0.0};
          for (std::size_t i = 0; i < nf; ++i)
            for (int k = 0; k < 3; ++k) p[k] += mass * double(s.v[i][k]);
          for (int k = 0; k < 3; ++k) out[k] = p[k];
        } else if constexpr (std::is_same_v<Kind, cases::DensityRangeMonitor>) {
          double lo = nf == 0 ? 0.0 : double(s.rho[0]), hi = lo;
          for (std::size_t i = 0; i < nf; ++i) {
            lo = std::min(lo, double(s.rho[i]));
            hi = std::max(hi, double(s.rho[i]));
          }
          out[0] = lo;
          out[1] = hi;
        } else if constexpr (std::is_same_v<Kind, cases::MaxMachMonitor>) {
          double vmax = 0.0;
          for (std::size_t i = 0; i < nf; ++i) vmax = std::max(vmax, double(s.v[i].norm()));
          out[0] = vmax / soundSpeed_;
        } else if constexpr (std::is_same_v<Kind, cases::WallForceMonitor>) {
          const FluidWallRange& w = walls_.at(wallOf_[static_cast<std::size_t>(&m - monitors_.data())]);
          double f[3] = {0.0, 0.0, 0.0};
          const std::size_t first = w.first - nf;  // boundary particles are indexed from the first one
          if (first + w.count > ba.size())
            throw std::logic_error("monitor \"" + m.name + "\": the solver reported no forces for wall \"" +
                                   w.name + "\"");
          for (std::size_t i = first; i < first + w.count; ++i)
            for (int k = 0; k < 3; ++k) f[k] += mass * double(ba[i][k]);
          for (int k = 0; k < 3; ++k) out[k] = f[k];
        } else if constexpr (std::is_base_of_v<cases::ProfileBins, Kind>) {
          // Velocity profile: the mean of one velocity component per slab; pressure profile: the mean p.
          const auto bins = static_cast<std::size_t>(kind.bins);
          const auto [lo, width] = kind.loAndWidth(domain_.lo[kind.axis], domain_.hi[kind.axis]);
          binSum_.assign(bins, 0.0);
          binCount_.assign(bins, 0);
          for (std::size_t i = 0; i < nf; ++i) {
            // Particles beyond an open boundary count in the edge bin.
            const long b = std::clamp(static_cast<long>(std::floor((double(s.x[i][kind.axis]) - lo) / width)),
                                      0L, static_cast<long>(bins) - 1);
            if constexpr (std::is_same_v<Kind, cases::VelocityProfileMonitor>)
              binSum_[static_cast<std::size_t>(b)] += double(s.v[i][kind.component]);
            else
              binSum_[static_cast<std::size_t>(b)] += double(s.p[i]);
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
