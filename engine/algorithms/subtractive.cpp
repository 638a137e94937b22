#include "algorithms/subtractive.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

namespace {

// The light an ink leaves of its third, as an 8-bit level.
std::uint32_t levelLeft(double ink) { return static_cast<std::uint32_t>(std::lround(255 * (1 - ink))); }

} // namespace

double inkOf(double I, double white) { return std::clamp(1 - I / white, 0.0, 1.0); }

std::uint32_t subtractiveColour(double Ic, double Im, double Iy, double white)
{
    return levelLeft(inkOf(Ic, white)) << 16 | levelLeft(inkOf(Im, white)) << 8 | levelLeft(inkOf(Iy, white));
}

} // namespace cg
