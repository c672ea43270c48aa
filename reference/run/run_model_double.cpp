// runModel for every fluid registry combination with Real = double (the float ones are in
// run_model_float.cpp, so that the two halves compile in parallel); run_model_instantiate.hpp says how the
// table instantiates them.
#include "run/run_model_instantiate.hpp"

namespace demsph::run::detail {
extern const RunModelTable<double> runModelInstancesDouble;
const RunModelTable<double> runModelInstancesDouble = runModelTable<double>(FluidCombinations{});
}  // namespace demsph::run::detail
