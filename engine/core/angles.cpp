#include "core/angles.hpp"

#include <cmath>

namespace cg {

namespace {

// The multiple of 30° that deg is, reduced to 0…11, or −1 when it is not one.
int multipleOf30(double deg)
{
    const double k = deg / 30.0;
    const double r = std::round(k);
    if (r != k || std::abs(r) > 1e9) return -1;
    long long i = static_cast<long long>(r) % 12;
    return static_cast<int>(i < 0 ? i + 12 : i);
}

} // namespace

double sinDeg(double deg)
{
    switch (multipleOf30(deg)) {
    case 0:
    case 6: return 0;  // 0°, 180°
    case 3: return 1;  // 90°
    case 9: return -1; // 270°
    case 1:
    case 5: return 0.5; // 30°, 150°
    case 7:
    case 11: return -0.5; // 210°, 330°
    default: return std::sin(radians(deg));
    }
}

double cosDeg(double deg) { return sinDeg(deg + 90.0); }

} // namespace cg
