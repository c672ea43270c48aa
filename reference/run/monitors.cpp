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

DemMonitorSet::DemMonitorSet(std::vector<cases::MonitorDef> monitors, const std::vector<BodyGroup>& groups,
                             double viscosity)
    : MonitorSeries(std::move(monitors)),
      members_(monitors_.size()),
      inGroup_(monitors_.size()),
      histogram_(monitors_.size()),
      histogramFile_(monitors_.size()),
      viscosity_(viscosity) {
  std::size_t bodyCount = 0;
  for (const BodyGroup& g : groups)
    for (std::size_t b : g.members) bodyCount = std::max(bodyCount, b + 1);
  auto membersOf = [&](const std::size_t i, const std::string& name) -> const std::vector<std::size_t>& {
    const auto it =
        std::find_if(groups.begin(), groups.end(), [&](const BodyGroup& g) { return g.name == name; });
    if (it == groups.end())
      throw std::invalid_argument("monitor \"" + monitors_[i].name + "\": no body \"" + name + "\"");
    return it->members;
  };
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    if (const auto* stats = std::get_if<cases::BodyStatisticsMonitor>(&monitors_[i].kind)) {
      for (const std::string& name : stats->bodies)
        for (std::size_t b : membersOf(i, name)) members_[i].push_back(b);
    } else if (const std::string* name = monitoredBody(monitors_[i].kind)) {
      members_[i] = membersOf(i, *name);
    }
    inGroup_[i].assign(bodyCount, 0);
    for (std::size_t b : members_[i]) inGroup_[i][b] = 1;
    if (const auto* h = std::get_if<cases::ContactHistogramMonitor>(&monitors_[i].kind))
      histogram_[i].assign(static_cast<std::size_t>(h->bins), 0.0);
  }
}

void DemMonitorSet::writeHistograms(const std::filesystem::path& dir, double t) const {
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    if (!std::holds_alternative<cases::ContactHistogramMonitor>(monitors_[i].kind)) continue;
    if (!histogramFile_[i]) {
      std::vector<std::string> columns;
      for (std::size_t k = 0; k < histogram_[i].size(); ++k)
        columns.push_back(monitors_[i].name + "_" + std::to_string(k));
      histogramFile_[i] = std::make_unique<io::SeriesWriter>(dir / (monitors_[i].name + "_histogram.csv"),
                                                             std::move(columns));
    }
    histogramFile_[i]->row(t, histogram_[i]);
  }
}

bool MonitorSeries::hasPowerBalance() const {
  return std::any_of(monitors_.begin(), monitors_.end(), [](const cases::MonitorDef& m) {
    return std::holds_alternative<cases::PowerBalanceMonitor>(m.kind);
  });
}

void DemMonitorSet::sample(double t, std::span<const dem::DemBody> bodies,
                           std::span<const dem::Contact> contacts, std::span<const Vec3> loads,
                           const PowerTerms& power) {
  double* row = newRow(t);
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    double* out = row + offsets_[i];
    const std::vector<std::size_t>& group = members_[i];
    const std::vector<char>& in = inGroup_[i];
    auto put = [&](const Vec3& x) {
      for (int k = 0; k < 3; ++k) out[k] = x[k];
    };
    auto mean = [&](auto get) {
      Vec3 s = Vec3::Zero();
      for (std::size_t b : group) s += get(bodies[b].body);
      return Vec3(s / double(group.size()));
    };
    // The contacts of the group with the other bodies: f(contact, force of the contact on the group [N]).
    auto groupContacts = [&](auto f) {
      for (const dem::Contact& c : contacts) {
        const bool a = in[c.a], b = in[c.b];
        if (a == b) continue;  // none of the group, or within it
        const Vec3 onB = c.normalForce * c.normal - c.tangentialForce;
        f(c, b ? onB : Vec3(-onB));
      }
    };
    std::visit(
        [&]<class Kind>(const Kind& kind) {
          if constexpr (std::is_same_v<Kind, cases::KineticEnergyMonitor>) {
            double e = 0.0;
            for (const dem::DemBody& d : bodies)
              e += d.body.motion == dem::Motion::Free ? d.body.kineticEnergy() : 0.0;
            out[0] = e;
          } else if constexpr (std::is_same_v<Kind, cases::ContactCountMonitor>) {
            std::size_t n = contacts.size();
            if (kind.between == cases::ContactsBetween::Free)
              n = std::size_t(std::count_if(contacts.begin(), contacts.end(), [&](const dem::Contact& c) {
                return bodies[c.a].body.motion == dem::Motion::Free &&
                       bodies[c.b].body.motion == dem::Motion::Free;
              }));
            out[0] = double(n);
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
          } else if constexpr (std::is_same_v<Kind, cases::RelativeViscosityMonitor>) {
            // F s / (η A V), F the total force along the axis: the contacts' and the fluid's (a plate is
            // not free, so no gravity is in it).
            double f = 0.0;
            for (std::size_t b : group) f += bodies[b].body.force[kind.axis];
            out[0] = f * kind.gap / (viscosity_ * kind.area * kind.speed);
          } else if constexpr (std::is_same_v<Kind, cases::BodyLoadSplitMonitor>) {
            double contact = 0.0, fluid = 0.0;
            groupContacts([&](const dem::Contact&, const Vec3& f) { contact += f[kind.axis]; });
            if (!loads.empty())
              for (std::size_t b : group) fluid += loads[b][kind.axis];
            out[0] = contact;
            out[1] = fluid;
          } else if constexpr (std::is_same_v<Kind, cases::ContactHistogramMonitor>) {
            // Bin k holds the contacts with Fn in [lo + k w, lo + (k + 1) w); those outside the range count
            // in the edge bins.
            std::vector<double>& bins = histogram_[i];
            std::fill(bins.begin(), bins.end(), 0.0);
            const double lo = kind.range[0], width = (kind.range[1] - kind.range[0]) / kind.bins;
            std::size_t n = 0;
            groupContacts([&](const dem::Contact& c, const Vec3&) {
              const double x = std::floor((c.normalForce - lo) / width);
              const double k = std::clamp(std::isfinite(x) ? x : 0.0, 0.0, double(kind.bins - 1));
              bins[static_cast<std::size_t>(k)] += 1.0;
              ++n;
            });
            out[0] = double(n);
          } else if constexpr (std::is_same_v<Kind, cases::BodyStatisticsMonitor>) {
            // Mean and population standard deviation over the bodies, two passes (no cancellation).
            const double n = double(group.size());
            const Vec3 vMean = mean([](const dem::RigidBody& b) { return b.v; });
            const Vec3 wMean = mean([](const dem::RigidBody& b) { return b.omega(); });
            Vec3 vVar = Vec3::Zero(), wVar = Vec3::Zero();
            for (std::size_t b : group) {
              vVar += (bodies[b].body.v - vMean).cwiseAbs2();
              wVar += (bodies[b].body.omega() - wMean).cwiseAbs2();
            }
            const Vec3 parts[4] = {vMean, Vec3((vVar / n).cwiseSqrt()), wMean, Vec3((wVar / n).cwiseSqrt())};
            for (int p = 0; p < 4; ++p)
              for (int k = 0; k < 3; ++k) out[3 * p + k] = parts[p][k];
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
  const cases::MonitorSide side = cases::monitorType(k).side;
  return side != cases::MonitorSide::Bodies && side != cases::MonitorSide::Coupled;
}
bool onBodies(const cases::MonitorKind& k) {
  const cases::MonitorSide side = cases::monitorType(k).side;
  return side == cases::MonitorSide::Bodies || side == cases::MonitorSide::Any ||
         side == cases::MonitorSide::Coupled;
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
                                     const std::vector<BodyGroup>& groups, double viscosity)
    : MonitorSeries(monitors),
      fluid_(selectMonitors(monitors, onFluid), domain, soundSpeed),
      dem_(selectMonitors(monitors, onBodies), groups, viscosity) {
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
