// Image space (§2.3.3): a frame of pixels, each showing the face nearest along its ray. The
// screen square −S ≤ x ≤ S is mapped onto the W pixel columns, y up with the same scale, each
// pixel sampled at its centre. Two ways to fill it: the z-buffer, and the ray-cast reference.
#pragma once

#include "core/face.hpp"

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace cg {

struct FrameSpec {
    int width = 256, height = 256;
    double S = 1; // the screen's half width
    double d = 1; // the screen's distance from the eye
    // The screen point at the centre of pixel (column, row), row 0 at the top.
    Vec2 pixelCentre(int column, int row) const;
    // The pixel (column, row) that holds the screen point, or nothing off the frame.
    std::optional<std::array<int, 2>> pixelAt(Vec2 screen) const;
};

// For each pixel, row by row from the top, the index of the face it shows, or −1 for none.
using FaceFrame = std::vector<int>;

// The z-buffer: each face (eye coordinates, in front of the near plane) projected and filled in
// turn, a pixel taking it when its 1/Ze, affine across the screen, is larger (nearer) than the
// buffer's. Ties keep the earlier face. `inverseDepth`, when given, gets the buffer itself: each
// pixel's 1/Ze, 0 where no face is.
FaceFrame zbufferFrame(std::span<const Face> eyeFaces, const FrameSpec& frame,
                       std::vector<double>* inverseDepth = nullptr);

// The z-buffer's test for one face at one screen point: its 1/Ze there when the point is inside
// its outline, nothing when it is outside or the face is seen edge-on.
std::optional<double> inverseDepthAt(const Face& eyeFace, Vec2 screen, double d);

// The reference: nearestAlongRay for every pixel.
FaceFrame raycastFrame(std::span<const Face> eyeFaces, const FrameSpec& frame);

} // namespace cg
