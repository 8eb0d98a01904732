// π and the degree/radian conversions, defined once for lag/ and the bench. Files and reports
// speak degrees; everything computed is in radians.
#pragma once

namespace lag {

inline constexpr double kPi = 3.14159265358979323846;

// multiplied by one factor each, so that a conversion gives the same bits wherever it is made
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;
constexpr double degToRad(double deg) { return deg * kRadPerDeg; }
constexpr double radToDeg(double rad) { return rad * kDegPerRad; }

}  // namespace lag
