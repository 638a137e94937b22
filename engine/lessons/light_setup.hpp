// What L11's steps and its frame share (§2.4): the eye, the light, the coefficients of the grey
// rule and of each subtractive channel, the lesson's image frame, the values drawn white, and the
// sphere's pixels in colour by any of its methods.
#pragma once

#include "algorithms/image_space.hpp"
#include "algorithms/shading.hpp"
#include "core/program.hpp"
#include "lessons/space_records.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace cg {

// The subtractive channels in their order: cyan, magenta, yellow (the parameters' suffixes).
inline constexpr std::array<const char*, 3> kChannels = {"c", "m", "y"};

struct LightSetup {
    Viewer eye;
    ViewingTransform v;
    EyeFrame f;
    Vec3 light;
    LightCoefficients c;                       // the grey steps' rule, with ka and kd
    std::array<LightCoefficients, 3> channels; // the same rule with ka_c, kd_c, …; ks is one for all
    FrameSpec frame;                           // the lesson's images: size × size pixels
    double brightest;   // the most the grey rule gives any point: the grey scale's white
    double colourWhite = 0; // the most any channel gives the exact sphere's pixels: there a print needs no ink

    explicit LightSetup(const Params& p);
};

// The most the rule with `c` gives a point of the unit sphere seen from D: Ia·ka + Ip·(kd + ks) /
// (D − 1 + k), every cosine 1 at the nearest r = D − 1; never 0, so that it can divide.
double brightestOf(const LightCoefficients& c, double D);

// A pixel's colour from its channels' intensities Ic, Im, Iy.
using ChannelColour = std::function<std::uint32_t(double Ic, double Im, double Iy)>;

// The ways the frame shades the sphere: "exact" (the true sphere, first), "flat", "gouraud",
// "per_pixel" (the facets of the parameters' rings × segments).
const std::vector<std::string>& sphereMethods();

// The sphere by `method` at width × height, row 0 at the top: each pixel it covers coloured by
// `colour` from the three channels there, black where it is not.
std::vector<std::uint32_t> channelPixels(const LightSetup& s, const Params& p, std::string_view method, int width,
                                         int height, const ChannelColour& colour);

} // namespace cg
