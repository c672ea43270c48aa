// One scene through its own path and through the full coupled path with the absent physics empty ("model
// only what a scene requires", issue 7; benchmarks/scene_bench.cpp and
// verification/run/scene_memory_test.cpp).
//   fluidSceneDoc, demSceneDoc, coupledSceneDoc: the three scenes (shipped cases, shortened, no VTK);
//   fluidAsCoupled: a fluid-only case as a coupled scene without bodies;
//   demAsCoupled:   a DEM-only case as a coupled scene whose fluid has no particles, its parameters chosen so
//                   that its step limits never bind (spacing 0.1 m, B = 0.01 Pa: 0.25 h/c = 12 s, 0.125 h²/ν
//                   = 3e8 s), so that both paths take the same steps;
//   runOwnPath, runCoupledPath: a built scene through runModel, runDem or runCoupled, the template arguments
//                   from the scene's model as run::runCase chooses them (the scene is built outside, so that
//                   a measurement sees the run only).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cases/case_reader.hpp"
#include "cases/json_reader.hpp"
#include "run/run_coupled.hpp"
#include "run/run_dem.hpp"
#include "run/run_model.hpp"
#include "run/scene.hpp"

namespace demsph::verification {

inline std::filesystem::path sourceFile(const std::string& relative) {
  return std::filesystem::path(DEMSPH_SOURCE_DIR) / relative;
}

/// The shipped shear wave (3600 particles), 28 steps, no VTK.
inline nlohmann::json fluidSceneDoc() {
  nlohmann::json doc = demsph::cases::loadJsonFile(sourceFile("data/cases/sph/shear_wave.json"));
  doc["time"] = {{"end", 1e-7}};
  doc["output"] = {{"interval", 1e-7}, {"vtk", false}};
  return doc;
}

/// The shipped Hertz impact (a 1280-face ball on a box), the whole impact (160 steps), no VTK.
inline nlohmann::json demSceneDoc() {
  nlohmann::json doc = demsph::cases::loadJsonFile(sourceFile("data/cases/dem/hertz_impact.json"));
  doc["output"] = {{"interval", 3e-4}, {"vtk", false}};
  return doc;
}

/// couette_s10_l1 cut to a 9 × 9 µm periodic cross-section (810 particles, 162 cubes), 20 ns, no VTK.
inline nlohmann::json coupledSceneDoc() {
  nlohmann::json doc = demsph::cases::loadJsonFile(sourceFile("data/cases/paper/couette_s10_l1.json"));
  for (nlohmann::json* box : {&doc["domain"]["box"], &doc["fluid"]["region"]["box"]}) {
    (*box)[1][0] = 9e-6;
    (*box)[1][2] = 9e-6;
  }
  for (nlohmann::json& b : doc["bodies"]) b["tile"]["counts"] = {9, 1, 9};
  doc["time"] = {{"end", 2e-8}};
  doc["output"] = {{"interval", 2e-8}, {"vtk", false}};
  doc["monitors"] = {{"plate_force", {{"type", "body_force"}, {"body", "bottom"}}}};
  return doc;
}

inline run::CoupledScene fluidAsCoupled(const cases::CaseDef& def) {
  run::CoupledScene s;
  s.fluid = run::buildFluidScene(def);
  s.dem.caseName = def.name;
  s.dem.caseFile = def.file;
  s.dem.model = def.model;
  s.dem.time = *def.time;
  s.dem.output = def.output;
  return s;
}

inline run::CoupledScene demAsCoupled(nlohmann::json doc, const std::string& file) {
  const nlohmann::json box = {{-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}};
  doc["fluid"] = {{"density", 1130.0},
                  {"viscosity", 1e-6},
                  {"eos", {{"B", 1e-2}}},
                  {"spacing", 0.1},
                  {"region", {{"box", {{0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}}}}}};
  doc["domain"] = {{"box", box}};
  run::CoupledScene s = run::buildCoupledScene(cases::parseCase(doc, file, "."));
  s.fluid.initial.resize(0);
  s.fluid.initial.x.shrink_to_fit();
  s.fluid.fluidCount = 0;
  return s;
}

/// The coupled path, its template arguments from the scene's model (as run::runCase chooses them).
inline run::RunResult runCoupledPath(const run::CoupledScene& s, const run::RunOptions& options) {
  return std::visit(
      [&](auto kernel, auto eos, auto wall, auto scalar) {
        return run::runCoupled<typename decltype(kernel)::type, typename decltype(eos)::type,
                               typename decltype(wall)::type, typename decltype(scalar)::type>(s, options);
      },
      s.fluid.model.kernel, s.fluid.model.eos, s.fluid.model.wallCoupling, s.fluid.model.scalar);
}

/// A fluid scene's own path, runModel (as run::runCase chooses it).
inline run::RunResult runOwnPath(const run::FluidScene& s, const run::RunOptions& options) {
  return std::visit(
      [&](auto kernel, auto eos, auto viscosity, auto scalar) {
        return run::runModel<typename decltype(kernel)::type, typename decltype(eos)::type,
                             typename decltype(viscosity)::type, typename decltype(scalar)::type>(s, options);
      },
      s.model.kernel, s.model.eos, s.model.viscosity, s.model.scalar);
}

/// A DEM scene's own path, runDem (as run::runCase chooses it).
inline run::RunResult runOwnPath(const run::DemScene& s, const run::RunOptions& options) {
  return std::visit(
      [&](auto detector, auto law, auto friction) {
        return run::runDem<typename decltype(detector)::type, typename decltype(law)::type,
                           typename decltype(friction)::type>(s, options);
      },
      s.model.detector, s.model.normalLaw, s.model.friction);
}

}  // namespace demsph::verification
