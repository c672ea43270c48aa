// The report of `demsph inspect`: each body's mass properties in the world frame and every overlapping pair,
// as JSON (format in docs/case-format.md, "inspect output").
//
// Bodies are placed by their pose (x_world = position + R x_body) before the mass properties are taken, so
// the centroid and the inertia tensor (about the centroid, I_world = R I_body Rᵀ) are in world coordinates.
// Contacts are the pairs i < j in case order whose overlap has positive volume (geometry::overlap; A is the
// earlier body, the normal of Nassauer, Liedke & Kuna 2016, Eq. 4, doi 10.1007/s40571-015-0097-9, points from
// A into B); touching pairs are not contacts. For each contact whose two bodies have a material, the report
// adds the normal force Fn of the case's model.normal_law on the contact geometry of its model.detector, with
// the approach rate ḋ = (v_A(Co) − v_B(Co))·n from the bodies' initial velocities (reference/dem's formula).
#pragma once

#include <nlohmann/json.hpp>

#include "cases/case_def.hpp"

namespace demsph::cases {

/// The inspect report, keys in documented order. Throws CaseError if a shape cannot be built or if any
/// reported number is not finite (nothing non-finite is ever written).
nlohmann::ordered_json inspectReport(const CaseDef& def);

}  // namespace demsph::cases
