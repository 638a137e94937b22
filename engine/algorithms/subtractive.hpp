// Colour by the subtractive rule of §2.4 (กฎการหักล้าง). The thesis applies its shading rule once
// for each subtractive primary, cyan, magenta and yellow (its text says blue, green and yellow;
// its subscripts c, m, y and its own gloss "cyan" say which), each with the surface's own
// coefficients. A primary is an ink that takes one third of white light away: cyan takes red,
// magenta green, yellow blue. A channel's I is how much of its third the surface sends back; the
// ink a print of the pixel needs is the share it does not send back, C = 1 − Ic/white, and inks
// over white paper leave R = 1 − C, G = 1 − M, B = 1 − Y of the light.
#pragma once

#include <cstdint>

namespace cg {

// The ink of a channel that sends back I of `white` (> 0): 1 − I/white, kept within 0 … 1.
double inkOf(double I, double white);

// The colour on screen, 0xRRGGBB, of a pixel whose cyan, magenta and yellow channels send back
// Ic, Im and Iy of `white` (> 0): the light its three inks leave. One channel's image alone is
// this with the other two sending back all of `white` (no ink of theirs).
std::uint32_t subtractiveColour(double Ic, double Im, double Iy, double white);

} // namespace cg
