// runCoupled for every kernel × EOS × wall coupling with Real = double.
#include "run/run_coupled_instantiate.hpp"

DEMSPH_INSTANTIATE_RUN_COUPLED(double)
