// The regular icosahedron's Stokes radii, shared by the grain and Stokes tests: read from
// data/reference/icosahedron_stokes.json (boundary-element values, their source in that file).
#pragma once

#include <nlohmann/json.hpp>

#include "run/run_test_support.hpp"

namespace demsph::verification {

/// The radii of the spheres with the icosahedron's Stokes drag (translational) and Stokes torque
/// (rotational) [m].
struct StokesRadii {
  double translational, rotational;
};

inline StokesRadii icosahedronRadii() {
  const nlohmann::json d =
      nlohmann::json::parse(readText(sourcePath("data/reference/icosahedron_stokes.json")));
  return {d["values"]["translational_radius"]["value"].get<double>(),
          d["values"]["rotational_radius"]["value"].get<double>()};
}

}  // namespace demsph::verification
