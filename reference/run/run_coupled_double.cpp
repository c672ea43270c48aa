// runCoupled for every kernel × EOS × wall coupling with Real = double (run_coupled_instantiate.hpp).
#include "run/run_coupled_instantiate.hpp"

namespace demsph::run::detail {
extern const RunCoupledTable<double> runCoupledInstancesDouble;
const RunCoupledTable<double> runCoupledInstancesDouble = runCoupledTable<double>(CoupledCombinations{});
}  // namespace demsph::run::detail
