// runModel for every registry combination with Real = double (the float ones are in run_model_float.cpp,
// so that the two halves compile in parallel).
#include "run/run_model_instantiate.hpp"

DEMSPH_INSTANTIATE_RUN_MODEL(double)
