// The built-in scenes of L08–L10, each the smallest that shows its point. The thesis's figures
// are lost; these are reconstructions, and the lessons say so.
#pragma once

#include "core/scene.hpp"

namespace cg {

// A box from `lo` to `hi`, its six faces counter-clockwise seen from outside: bottom, top,
// front (−y), back, left (−x), right.
std::vector<Face> box(Vec3 lo, Vec3 hi);

// Figs 3.2, 3.3: one object, a box 4 × 3 × 2.5 on the XY plane from the origin, its six faces
// counter-clockwise seen from outside.
PolygonScene boxScene();
// Fig 3.4: two objects, the box and a smaller one beside and behind it.
PolygonScene twoBoxesScene();
// Fig 2.16: two squares in parallel planes, the nearer one covering a corner of the other.
PolygonScene overlappingSquaresScene();
// Fig 2.19: two triangles whose boxes overlap while the triangles do not meet.
PolygonScene boxesOverlapScene();
// Not in the thesis: a square piercing another, which no drawing order can show.
PolygonScene piercingScene();

} // namespace cg
