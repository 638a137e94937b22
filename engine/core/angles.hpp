// Angles are degrees at the edges (UI, lesson files, command line) and radians inside.
#pragma once

namespace cg {

inline constexpr double pi = 3.14159265358979323846;

constexpr double radians(double degrees) { return degrees * (pi / 180.0); }
constexpr double degrees(double radians) { return radians * (180.0 / pi); }

// sin and cos of an angle in degrees, exact at multiples of 30° where the value is 0, ±½ or ±1,
// so that the matrices a student checks by hand show 0 and 0.5 rather than 6e-17 and 0.49999…
double sinDeg(double degrees);
double cosDeg(double degrees);

} // namespace cg
