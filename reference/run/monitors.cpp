#include "run/monitors.hpp"

#include <algorithm>
#include <stdexcept>

#include "cases/case_reader.hpp"

namespace demsph::run {

using geometry::Vec3;

namespace {

std::string unitOf(const cases::MonitorKind& kind) {
  return std::string(cases::monitorType(kind).unit);
}

bool isScalar(const cases::MonitorKind& kind) {
  return cases::monitorType(kind).columns == cases::MonitorColumns::Scalar;
}

/// The body a body monitor names, or nullptr for any other monitor.
const std::string* monitoredBody(const cases::MonitorKind& kind) {
  return std::visit(
      []<class Kind>(const Kind& k) -> const std::string* {
        if constexpr (requires { k.body; }) {
          return &k.body;
        } else {
          return nullptr;
        }
      },
      kind);
}

}  // namespace

MonitorSeries::MonitorSeries(std::vector<cases::MonitorDef> monitors) : monitors_(std::move(monitors)) {
  for (const cases::MonitorDef& m : monitors_) {
    offsets_.push_back(columns_.size());
    for (std::string& c : cases::monitorColumns(m)) columns_.push_back(std::move(c));
  }
}

double* MonitorSeries::newRow(double t) {
  const std::size_t row = values_.size();
  values_.resize(row + columns_.size());
  times_.push_back(t);
  return values_.data() + row;
}

std::optional<MonitorSeries::NonFinite> MonitorSeries::lastNonFinite() const {
  const std::span<const double> row = last();
  for (std::size_t mi = 0; mi < monitors_.size(); ++mi) {
    const std::size_t end = mi + 1 < monitors_.size() ? offsets_[mi + 1] : columns_.size();
    for (std::size_t c = offsets_[mi]; c < end && c < row.size(); ++c) {
      if (std::isfinite(row[c])) continue;
      const double x = row[c];
      return NonFinite{monitors_[mi].path, "monitor \"" + monitors_[mi].name + "\" (column " + columns_[c] +
                                               ") is " +
                                               (std::isnan(x) ? "nan"
                                                : x > 0       ? "inf"
                                                              : "-inf") +
                                               " " + unitOf(monitors_[mi].kind)};
    }
  }
  return std::nullopt;
}

void MonitorSeries::dropLast() {
  if (times_.empty()) return;
  times_.pop_back();
  values_.resize(values_.size() - columns_.size());
}

std::span<const double> MonitorSeries::last() const {
  if (times_.empty()) return {};
  return std::span<const double>(values_).subspan(values_.size() - columns_.size(), columns_.size());
}

MonitorSet::MonitorSet(std::vector<cases::MonitorDef> monitors, const sph::Domain& domain, double soundSpeed)
    : MonitorSeries(std::move(monitors)),
      domain_(domain),
      soundSpeed_(soundSpeed),
      warnedEmpty_(monitors_.size()),
      wallOf_(monitors_.size(), kNoWall) {}

void MonitorSet::setWalls(std::size_t fluidCount, std::vector<FluidWallRange> walls) {
  fluidCount_ = fluidCount;
  walls_ = std::move(walls);
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    if (const auto* w = std::get_if<cases::WallForceMonitor>(&monitors_[i].kind)) {
      const auto it = std::find_if(walls_.begin(), walls_.end(),
                                   [&](const FluidWallRange& r) { return r.name == w->wall; });
      if (it == walls_.end())
        throw std::invalid_argument("monitor \"" + monitors_[i].name + "\": no wall \"" + w->wall + "\"");
      wallOf_[i] = static_cast<std::size_t>(it - walls_.begin());
    }
  }
}

DemMonitorSet::DemMonitorSet(std::vector<cases::MonitorDef> monitors, const std::vector<BodyGroup>& groups)
    : MonitorSeries(std::move(monitors)), members_(monitors_.size()) {
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    const std::string* name = monitoredBody(monitors_[i].kind);
    if (!name) continue;
    const auto it =
        std::find_if(groups.begin(), groups.end(), [&](const BodyGroup& g) { return g.name == *name; });
    if (it == groups.end())
      throw std::invalid_argument("monitor \"" + monitors_[i].name + "\": no body \"" + *name + "\"");
    members_[i] = it->members;
  }
}

bool MonitorSeries::hasPowerBalance() const {
  return std::any_of(monitors_.begin(), monitors_.end(), [](const cases::MonitorDef& m) {
    return std::holds_alternative<cases::PowerBalanceMonitor>(m.kind);
  });
}

void DemMonitorSet::sample(double t, std::span<const dem::DemBody> bodies, std::size_t contacts,
                           const PowerTerms& power) {
  double* row = newRow(t);
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    double* out = row + offsets_[i];
    const std::vector<std::size_t>& group = members_[i];
    auto put = [&](const Vec3& x) {
      for (int k = 0; k < 3; ++k) out[k] = x[k];
    };
    auto mean = [&](auto get) {
      Vec3 s = Vec3::Zero();
      for (std::size_t b : group) s += get(bodies[b].body);
      return Vec3(s / double(group.size()));
    };
    std::visit(
        [&]<class Kind>(const Kind&) {
          if constexpr (std::is_same_v<Kind, cases::KineticEnergyMonitor>) {
            double e = 0.0;
            for (const dem::DemBody& d : bodies)
              e += d.body.motion == dem::Motion::Free ? d.body.kineticEnergy() : 0.0;
            out[0] = e;
          } else if constexpr (std::is_same_v<Kind, cases::ContactCountMonitor>) {
            out[0] = double(contacts);
          } else if constexpr (std::is_same_v<Kind, cases::PowerBalanceMonitor>) {
            // The columns of cases::kPowerBalanceColumns, in order (power_balance.hpp).
            double input = 0.0, kinetic = 0.0;
            for (const dem::DemBody& d : bodies) {
              const dem::RigidBody& b = d.body;
              if (b.motion == dem::Motion::Free)
                kinetic += b.kineticEnergy();
              else
                input -= b.force.dot(b.v) + b.torque.dot(b.omega());
            }
            out[0] = input;
            out[1] = power.viscous;
            out[2] = power.contact.damping + power.contact.friction;
            out[3] = power.compression;
            out[4] = power.contact.elastic;
            out[5] = power.kineticFluid;
            out[6] = kinetic;
          } else if constexpr (std::is_same_v<Kind, cases::BodyPositionMonitor>) {
            put(mean([](const dem::RigidBody& b) { return b.x; }));
          } else if constexpr (std::is_same_v<Kind, cases::BodyVelocityMonitor>) {
            put(mean([](const dem::RigidBody& b) { return b.v; }));
          } else if constexpr (std::is_same_v<Kind, cases::BodyAngularVelocityMonitor>) {
            put(bodies[group.front()].body.omega());
          } else if constexpr (std::is_same_v<Kind, cases::BodyForceMonitor>) {
            Vec3 f = Vec3::Zero();
            for (std::size_t b : group) f += bodies[b].body.force;
            put(f);
          } else if constexpr (std::is_same_v<Kind, cases::BodyTorqueMonitor>) {
            if (group.size() == 1) {
              put(bodies[group.front()].body.torque);
            } else {
              const Vec3 centre = mean([](const dem::RigidBody& b) { return b.x; });
              Vec3 torque = Vec3::Zero();
              for (std::size_t b : group)
                torque += bodies[b].body.torque + (bodies[b].body.x - centre).cross(bodies[b].body.force);
              put(torque);
            }
          } else {
            // A fluid monitor: the case reader refuses it in a case without a fluid (a coupled run samples
            // it with a MonitorSet).
            throw std::logic_error("monitor \"" + monitors_[i].name +
                                   "\" measures the fluid and cannot sample DEM bodies");
          }
        },
        monitors_[i].kind);
  }
}

namespace {

/// Which part of a coupled run samples a monitor: the fluid, the bodies, or both (kinetic energy).
bool onFluid(const cases::MonitorKind& k) {
  return cases::monitorType(k).side != cases::MonitorSide::Bodies;
}
bool onBodies(const cases::MonitorKind& k) {
  const cases::MonitorSide side = cases::monitorType(k).side;
  return side == cases::MonitorSide::Bodies || side == cases::MonitorSide::Any;
}
std::vector<cases::MonitorDef> selectMonitors(const std::vector<cases::MonitorDef>& all,
                                              bool (*keep)(const cases::MonitorKind&)) {
  std::vector<cases::MonitorDef> out;
  for (const cases::MonitorDef& m : all)
    if (keep(m.kind)) out.push_back(m);
  return out;
}

}  // namespace

CoupledMonitorSet::CoupledMonitorSet(const std::vector<cases::MonitorDef>& monitors,
                                     const sph::Domain& domain, double soundSpeed,
                                     const std::vector<BodyGroup>& groups)
    : MonitorSeries(monitors),
      fluid_(selectMonitors(monitors, onFluid), domain, soundSpeed),
      dem_(selectMonitors(monitors, onBodies), groups) {
  std::size_t fc = 0, dc = 0;
  for (const cases::MonitorDef& m : monitors_) {
    const std::size_t width = cases::monitorColumns(m).size();
    fluidColumn_.push_back(onFluid(m.kind) ? fc : kNone);
    demColumn_.push_back(onBodies(m.kind) ? dc : kNone);
    if (onFluid(m.kind)) fc += width;
    if (onBodies(m.kind)) dc += width;
  }
}

std::vector<io::MonitorResult> MonitorSeries::results() const {
  if (times_.empty()) throw std::logic_error("MonitorSeries::results: no sample taken");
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
    if (m.reference) {
      r.reference = m.reference->value;
      r.referenceSource = m.reference->source;
    }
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
