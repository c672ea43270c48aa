// runCoupled for every kernel × EOS × wall coupling with Real = float (run_coupled_instantiate.hpp).
#include "run/run_coupled_instantiate.hpp"

namespace demsph::run::detail {
extern const RunCoupledTable<float> runCoupledInstancesFloat;
const RunCoupledTable<float> runCoupledInstancesFloat = runCoupledTable<float>(CoupledCombinations{});
}  // namespace demsph::run::detail
