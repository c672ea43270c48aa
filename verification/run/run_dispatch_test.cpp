// The dispatch from the model's names to a template instantiation: every combination of the registries'
// names runs, and the instantiation reached reports its own types' names (kernels::nameOf<Kernel>() ...,
// not the strings of the case) in summary.json; the scalar type shows in the VTK arrays (Float32/Float64).
#include <gtest/gtest.h>

#include <sstream>

#include "kernels/registry.hpp"
#include "run/run_case.hpp"
#include "run_test_support.hpp"

namespace demsph::verification {
namespace {

using nlohmann::json;

/// An open box of 5³ particles in linear shear (no periodic axis, so every kernel support fits), two steps.
json tinyCase(std::string_view kernel, std::string_view eos, std::string_view viscosity,
              std::string_view scalar) {
  const double l = 1e-6;
  const json box = {{0.0, 0.0, 0.0}, {5 * l, 5 * l, 5 * l}};
  json fluid = {
      {"density", 1130.0},
      {"eos", {{"B", 1e7}}},
      {"spacing", l},
      {"region", {{"box", box}}},
      {"initial_velocity", {{"type", "linear_shear"}, {"rate", 1e5}, {"component", "x"}, {"axis", "y"}}}};
  if (viscosity == "morris") {
    fluid["viscosity"] = 0.09;
  } else {
    fluid["artificial_viscosity"] = {{"alpha", 1.0}};
  }
  return {{"name", "tiny"},
          {"model",
           {{"kernel", std::string(kernel)},
            {"eos", std::string(eos)},
            {"viscosity", std::string(viscosity)},
            {"scalar", std::string(scalar)}}},
          {"fluid", fluid},
          {"domain", {{"box", box}}},
          {"time", {{"end", 6e-9}}},
          {"output", {{"interval", 6e-9}}},
          {"monitors", {{"e", {{"type", "kinetic_energy"}}}}}};
}

TEST(RunDispatch, EveryModelCombinationReachesItsOwnInstantiation) {
  int combinations = 0;
  for (std::string_view kernel : kernels::names<kernels::SmoothingKernels>())
    for (std::string_view eos : kernels::names<kernels::EquationsOfState>())
      for (std::string_view viscosity : kernels::names<kernels::Viscosities>())
        for (std::string_view scalar : kernels::names<kernels::Scalars>()) {
          std::ostringstream label;
          label << kernel << '/' << eos << '/' << viscosity << '/' << scalar;
          SCOPED_TRACE(label.str());
          std::string tag =
              "_";  // (not "_" + to_string(): GCC 12 warns falsely there, -Wrestrict, PR 105329)
          tag += std::to_string(combinations);
          const auto dir = freshDir(tag);
          std::ostringstream log;
          run::RunOptions options{dir, true, 2.0, &log};
          const run::RunResult result =
              run::runCase(parseInline(tinyCase(kernel, eos, viscosity, scalar)), options);
          EXPECT_FALSE(result.unstable) << result.summary.diagnostic;
          EXPECT_EQ(result.summary.kernel, kernel);
          EXPECT_EQ(result.summary.eos, eos);
          EXPECT_EQ(result.summary.viscosity, viscosity);
          EXPECT_EQ(result.summary.scalar, scalar);
          EXPECT_GE(result.summary.steps, 2u);
          const json summary = json::parse(readText(dir / "summary.json"));
          EXPECT_EQ(summary["model"],
                    (json{{"kernel", kernel}, {"eos", eos}, {"viscosity", viscosity}, {"scalar", scalar}}));
          EXPECT_EQ(summary["particles"]["fluid"], 125);
          const std::string vtp = readText(dir / "fluid_000001.vtp");
          EXPECT_TRUE(contains(vtp, scalar == "float" ? "type=\"Float32\" Name=\"velocity\""
                                                      : "type=\"Float64\" Name=\"velocity\""));
          std::filesystem::remove_all(dir);
          ++combinations;
        }
  EXPECT_EQ(combinations, 3 * 2 * 2 * 2);
}

}  // namespace
}  // namespace demsph::verification
