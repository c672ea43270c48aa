#include "run/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "cases/case_reader.hpp"

namespace demsph::run {

using cases::CaseError;

std::vector<Eigen::Vector3d> latticePositions(const cases::BoxRegion& region, double l,
                                              std::array<std::size_t, 3>& layers) {
  for (int k = 0; k < 3; ++k) {
    // Layers whose cell [lo + i l, lo + (i+1) l] fits the region; 1e-6 l absorbs decimal round-off.
    layers[k] = static_cast<std::size_t>(std::floor((region.hi[k] - region.lo[k]) / l + 1e-6));
  }
  std::vector<Eigen::Vector3d> x;
  x.reserve(layers[0] * layers[1] * layers[2]);
  for (std::size_t iz = 0; iz < layers[2]; ++iz)
    for (std::size_t iy = 0; iy < layers[1]; ++iy)
      for (std::size_t ix = 0; ix < layers[0]; ++ix) {
        x.emplace_back(region.lo[0] + (double(ix) + 0.5) * l, region.lo[1] + (double(iy) + 0.5) * l,
                       region.lo[2] + (double(iz) + 0.5) * l);
      }
  return x;
}

namespace {

Eigen::Vector3d initialVelocity(const cases::InitialVelocity& iv, const Eigen::Vector3d& x,
                                const sph::Domain& domain) {
  return std::visit(
      [&]<class Kind>(const Kind& k) -> Eigen::Vector3d {
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        if constexpr (std::is_same_v<Kind, cases::UniformVelocity>) {
          v = k.value;
        } else if constexpr (std::is_same_v<Kind, cases::ShearWaveVelocity>) {
          v[k.component] =
              k.amplitude * std::sin(2.0 * std::numbers::pi * (x[k.axis] - domain.lo[k.axis]) / k.wavelength);
        } else {
          static_assert(std::is_same_v<Kind, cases::LinearShearVelocity>);
          v[k.component] = k.rate * (x[k.axis] - k.origin);
        }
        return v;
      },
      iv);
}

}  // namespace

FluidScene buildFluidScene(const cases::CaseDef& def) {
  if (!def.bodies.empty()) {
    throw CaseError(def.file + ": /bodies: DEM bodies are not supported by `run` yet (issue: polyhedral DEM); " +
                    "this case has " + std::to_string(def.bodies.size()) + " (`demsph inspect` reads them)");
  }
  if (!def.fluid) throw CaseError(def.file + ": /fluid: missing (`run` needs a fluid: there is nothing to run)");
  const cases::FluidDef& f = *def.fluid;

  FluidScene scene;
  scene.caseName = def.name;
  scene.caseFile = def.file;
  scene.model = def.model;
  scene.fluid = f;
  scene.time = *def.time;
  scene.output = def.output;
  scene.monitors = def.monitors;

  scene.params.spacing = f.spacing;
  scene.params.hRatio = f.hRatio;
  scene.params.eos = kernels::TaitEos::Params{f.density, f.eos.B, f.eos.chi};
  scene.params.gravity = def.gravity;
  scene.domain.lo = def.domain->lo;
  scene.domain.hi = def.domain->hi;
  scene.domain.periodic = def.domain->periodic;

  const std::vector<Eigen::Vector3d> x = latticePositions(f.region, f.spacing, scene.layers);
  scene.initial.x = x;
  scene.initial.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    scene.initial.v[i] = initialVelocity(f.initialVelocity, x[i], scene.domain);
    scene.initial.rho[i] = f.density;
  }
  scene.initial.mass = scene.params.mass();

  // A velocity profile reports bin means: every bin must hold a particle at the start.
  for (const cases::MonitorDef& m : def.monitors) {
    const auto* profile = std::get_if<cases::VelocityProfileMonitor>(&m.kind);
    if (!profile) continue;
    const int axis = profile->axis;
    const double lo = scene.domain.lo[axis], width = (scene.domain.hi[axis] - lo) / profile->bins;
    std::vector<std::size_t> count(static_cast<std::size_t>(profile->bins), 0);
    for (const auto& p : x) {
      const long b = std::clamp(static_cast<long>(std::floor((p[axis] - lo) / width)), 0L,
                                static_cast<long>(profile->bins) - 1);
      ++count[static_cast<std::size_t>(b)];
    }
    for (std::size_t b = 0; b < count.size(); ++b) {
      if (count[b] == 0) {
        throw CaseError(def.file + ": " + m.path + "/bins: bin " + std::to_string(b) + " of " +
                        std::to_string(profile->bins) + " along " + cases::axisName(axis) +
                        " holds no particle at t = 0 (the fluid has " + std::to_string(scene.layers[axis]) +
                        " layers along " + cases::axisName(axis) + "); use fewer bins");
      }
    }
  }
  return scene;
}

}  // namespace demsph::run
