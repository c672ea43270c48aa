// The value readers that the case parser (case_parse.cpp), the monitor table (monitor_table.cpp) and the
// cross-field checks (case_checks.cpp) share: an axis, a box, a velocity below the speed of light, and the
// text of a number or a box in a message. Internal to reference/cases/.
#pragma once

#include <string>
#include <string_view>

#include "cases/case_def.hpp"
#include "cases/json_reader.hpp"

namespace demsph::cases {

/// "x", "y", "z" by axis index.
inline constexpr const char* kAxisNames[3] = {"x", "y", "z"};

/// The axis named by the string at `v` ("x", "y" or "z").
Axis parseAxis(const JsonView& v);

/// A box [[x0,y0,z0],[x1,y1,z1]] with x1 > x0, y1 > y0, z1 > z0 and a finite extent along each axis (the
/// value of a domain's or a region's "box").
BoxRegion parseBox(const JsonView& box);

/// Refuse the speed `speed` [m/s] of the value at `v` if it is not below the speed of light.
void checkSpeed(const JsonView& v, double speed, const std::string& what);

/// The vector at `key` of `v` (a velocity [m/s]), or `fallback`; below the speed of light.
Vec3 optionalVelocity(const JsonView& v, std::string_view key, const Vec3& fallback);

/// A number in a message: 6 significant digits (io::formatNumber).
std::string formatLength(double x);

/// "[[x0,y0,z0],[x1,y1,z1]]" of a box, for messages.
std::string describeBox(const Vec3& lo, const Vec3& hi);

}  // namespace demsph::cases
