// runModel for every registry combination with Real = float (see run_model_double.cpp).
#include "run/run_model_instantiate.hpp"

DEMSPH_INSTANTIATE_RUN_MODEL(float)
