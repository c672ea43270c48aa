// The monitors of a case (docs/case-format.md, "monitors"): quantities of the fluid sampled after every step.
// The samples give series.csv (the rows at the output times) and, in summary.json, each monitor's final
// value and its time average over the last `window` fraction of the run (trapezoidal rule over the steps).
//
// Sums run in particle order in double precision whatever the solver's scalar type, so the same state gives
// the same numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "cases/case_def.hpp"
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

class MonitorSet {
 public:
  /// `soundSpeed` c [m/s] (for max_mach).
  MonitorSet(std::vector<cases::MonitorDef> monitors, const sph::Domain& domain, double soundSpeed);

  /// The series.csv columns after `time`, in monitor order.
  const std::vector<std::string>& columns() const { return columns_; }

  /// Evaluate every monitor on `state` at time t [s] and record the sample.
  template <class Real>
  void sample(double t, const sph::FluidState<Real>& state);

  /// The values of the last sample, one per column.
  std::span<const double> last() const;

  /// Final value and window mean of each monitor (at least one sample must have been taken).
  std::vector<io::MonitorResult> results() const;

  /// Bins of velocity profiles that were empty in some sample (their mean is written 0): one message each.
  const std::vector<std::string>& emptyBinMessages() const { return emptyBins_; }

 private:
  template <class Real>
  void evaluate(const cases::MonitorDef& m, const sph::FluidState<Real>& s, double* out);

  std::vector<cases::MonitorDef> monitors_;
  sph::Domain domain_;
  double soundSpeed_;
  std::vector<std::string> columns_;
  std::vector<std::size_t> offsets_;  ///< first column of each monitor
  std::vector<double> times_;
  std::vector<double> values_;        ///< samples × columns, row-major
  std::vector<std::string> emptyBins_;
  std::vector<bool> warnedEmpty_;
  std::vector<double> binSum_;
  std::vector<std::size_t> binCount_;
};

template <class Real>
void MonitorSet::sample(double t, const sph::FluidState<Real>& state) {
  const std::size_t row = values_.size();
  values_.resize(row + columns_.size());
  times_.push_back(t);
  for (std::size_t i = 0; i < monitors_.size(); ++i) evaluate(monitors_[i], state, values_.data() + row + offsets_[i]);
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
        } else {
          static_assert(std::is_same_v<Kind, cases::VelocityProfileMonitor>);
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
        }
      },
      m.kind);
}

}  // namespace demsph::run
