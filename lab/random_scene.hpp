// Seeded scenes of n small quads for the hidden-surface stage: rotated rectangles scattered over
// the screen, each in a gently tilted plane at its own depth, so that they overlap a lot (each
// point of the screen is covered about twice) but seldom pierce one another. The same seed gives
// the same scene, so a run can be repeated and two methods see the same polygons.
#pragma once

#include "core/program.hpp"
#include "core/scene.hpp"
#include "lessons/space_records.hpp"

#include <cstdint>

namespace lab {

// The eye that sees them: on the +Z axis looking down it (Xe = X, Ye = Y, Ze = D − Z), the
// quads at Ze from 10 to 15, the screen at d = 10 with half width S = 5.
cg::Viewer sceneEye();

// n quads, counter-clockwise seen from the eye, across X, Y in ±5 and Z in ±2.5.
cg::PolygonScene randomQuads(int n, std::uint32_t seed = 1988);

} // namespace lab
