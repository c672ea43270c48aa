#include "run/monitors.hpp"

#include <stdexcept>

#include "cases/case_reader.hpp"

namespace demsph::run {

namespace {

const char* unitOf(const cases::MonitorKind& kind) {
  return std::visit(
      []<class Kind>(const Kind&) -> const char* {
        if constexpr (std::is_same_v<Kind, cases::KineticEnergyMonitor>) return "J";
        if constexpr (std::is_same_v<Kind, cases::TotalMomentumMonitor>) return "kg m/s";
        if constexpr (std::is_same_v<Kind, cases::DensityRangeMonitor>) return "kg/m^3";
        if constexpr (std::is_same_v<Kind, cases::MaxMachMonitor>) return "-";
        if constexpr (std::is_same_v<Kind, cases::VelocityProfileMonitor>) return "m/s";
      },
      kind);
}

bool isScalar(const cases::MonitorKind& kind) {
  return std::holds_alternative<cases::KineticEnergyMonitor>(kind) ||
         std::holds_alternative<cases::MaxMachMonitor>(kind);
}

}  // namespace

MonitorSet::MonitorSet(std::vector<cases::MonitorDef> monitors, const sph::Domain& domain, double soundSpeed)
    : monitors_(std::move(monitors)), domain_(domain), soundSpeed_(soundSpeed), warnedEmpty_(monitors_.size()) {
  for (const cases::MonitorDef& m : monitors_) {
    offsets_.push_back(columns_.size());
    for (std::string& c : cases::monitorColumns(m)) columns_.push_back(std::move(c));
  }
}

std::span<const double> MonitorSet::last() const {
  if (times_.empty()) return {};
  return std::span<const double>(values_).subspan(values_.size() - columns_.size(), columns_.size());
}

std::vector<io::MonitorResult> MonitorSet::results() const {
  if (times_.empty()) throw std::logic_error("MonitorSet::results: no sample taken");
  const std::size_t nc = columns_.size();
  const std::size_t last = times_.size() - 1;
  const double tEnd = times_[last];
  auto value = [&](std::size_t sample, std::size_t column) { return values_[sample * nc + column]; };

  std::vector<io::MonitorResult> out;
  for (std::size_t mi = 0; mi < monitors_.size(); ++mi) {
    const cases::MonitorDef& m = monitors_[mi];
    const std::size_t first = offsets_[mi];
    const std::size_t count = (mi + 1 < monitors_.size() ? offsets_[mi + 1] : nc) - first;
    io::MonitorResult r;
    r.name = m.name;
    r.unit = unitOf(m.kind);
    r.scalar = isScalar(m.kind);
    const double tStart = tEnd - m.window * tEnd;
    for (std::size_t c = first; c < first + count; ++c) {
      r.final.push_back(value(last, c));
      // Time average over [tStart, tEnd] by the trapezoidal rule over the samples, the first interval cut
      // at tStart by linear interpolation. A run of zero length: the final value.
      double integral = 0.0;
      for (std::size_t s = last; s > 0 && times_[s] > tStart; --s) {
        const double t0 = times_[s - 1], t1 = times_[s];
        double y0 = value(s - 1, c);
        const double y1 = value(s, c);
        double a = t0;
        if (t0 < tStart) {
          y0 = y0 + (y1 - y0) * (tStart - t0) / (t1 - t0);
          a = tStart;
        }
        integral += 0.5 * (y0 + y1) * (t1 - a);
      }
      r.mean.push_back(tEnd > tStart ? integral / (tEnd - tStart) : value(last, c));
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace demsph::run
