// The shaded sphere of L11 (§2.4) as exact as it can be: a ray from the eye through each pixel's
// centre meets the unit sphere at the origin, and the light model of shading.hpp is applied
// there with the sphere's true normal. The reference that flat and smooth shading of a faceted
// sphere are measured against.
#pragma once

#include "algorithms/image_space.hpp"
#include "algorithms/shading.hpp"
#include "transforms/viewing.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace cg {

// What the image of the sphere holds per pixel, row by row from the top.
struct SphereImage {
    std::vector<double> ambient, diffuse, specular, total; // each term alone, and their sum
    std::vector<bool> covered;                             // whether the pixel's ray meets the sphere

    // `pixels` pixels, none covered.
    static SphereImage blank(std::size_t pixels);
    // Pixel i shows the terms t.
    void set(std::size_t i, const ShadingTerms& t);
};

// The shading rule at one pixel's point with any coefficients: the point, its normal and the
// light stay, the coefficients change (§2.4's one equation per colour channel).
using PixelShader = std::function<ShadingTerms(const LightCoefficients&)>;
// Called for each pixel a sphere covers, i = row · width + column, row 0 at the top.
using PixelVisit = std::function<void(std::size_t i, const PixelShader& shadeWith)>;

// The unit sphere at the origin seen through `view` (eye space: the eye at the origin, looking
// along +Ze, the screen at Ze = frame.d), lit by a point source at `light` (world coordinates):
// `visit` for each pixel whose ray meets it, with the rule at the point met and its true normal.
// The visitor keeps what it needs, so that a frame of millions of pixels need not hold every term.
void visitExactSphere(const ViewingTransform& view, Vec3 light, const FrameSpec& frame, const PixelVisit& visit);

// Every term of every pixel of that sphere with the coefficients c. A pixel whose ray misses the
// sphere has every term 0 and is not covered.
SphereImage exactSphereImage(const ViewingTransform& view, Vec3 light, const LightCoefficients& c,
                             const FrameSpec& frame);

// Where the ray through the screen point (x, y) at distance d first meets the sphere of
// `radius` about `centre` (eye coordinates), if it does.
std::optional<Vec3> rayMeetsSphere(Vec2 screen, double d, Vec3 centre, double radius);

} // namespace cg
