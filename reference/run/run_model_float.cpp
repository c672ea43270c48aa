// runModel for every fluid registry combination with Real = float (the double ones are in
// run_model_double.cpp, so that the two halves compile in parallel); run_model_instantiate.hpp says how the
// table instantiates them.
#include "run/run_model_instantiate.hpp"

namespace demsph::run::detail {
extern const RunModelTable<float> runModelInstancesFloat;
const RunModelTable<float> runModelInstancesFloat = runModelTable<float>(FluidCombinations{});
}  // namespace demsph::run::detail
