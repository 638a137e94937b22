// Window clipping by outcodes (§2.1.4.1, figs 2.5, 2.6): the four truth functions T, B, R, L
// of each endpoint, the OR test (wholly inside), the AND test (wholly outside), and, when
// neither decides, Cohen–Sutherland's intersections with one window edge at a time.
#pragma once

#include "algorithms/clip_loop.hpp"
#include "core/geometry.hpp"
#include "core/record.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cg {

// "1001" for T and L.
std::string outcodeBits(std::uint8_t code);

// The window, the four lines through its edges that cut the plane into nine regions (fig 2.5),
// and each region's code (with the role `codes`: the subject on the step that explains them).
void recordWindowRegions(Recorder& rec, const Rect& window, Role codes);

// The thesis's four cases (§2.1.4.1) for endpoint codes c1, c2: 1 the OR is 0, wholly inside
// (line 1); 2 the AND is not 0, wholly outside (lines 2, 3); 3 both ends outside with AND 0, it may
// or may not cross the window (lines 5, 6); 4 one end inside and one outside, partly visible
// (line 4). Cases 3 and 4 are OutcodeVerdict::Partial.
int thesisCase(std::uint8_t c1, std::uint8_t c2);

// The nine regions tinted by their bits, a corner mixing its two neighbours' tints, the window
// white: a picture over the regions that recordWindowRegions draws (the regions step, fig 2.5).
void recordRegionShading(Recorder& rec, const Rect& window);

// Clips p1–p2 to `window` (xmin < xmax, ymin < ymax) by clip_loop's loop. With a recorder, each
// decision is a step: ids "seg{n}.outcodes", "seg{n}.or", "seg{n}.and", "seg{n}.clip{k}",
// "seg{n}.result", n = segment + 1, and the outcode and clipped records of the trace; with none,
// the silent clipSegment of clip_loop.hpp.
ClipResult clipSegment(Vec2 p1, Vec2 p2, const Rect& window, Recorder* rec, int segment = 0);

// Every segment of `pairs` (from, to, from, to, …) clipped silently; the visible parts, as pairs.
std::vector<Vec2> clipSegments(const std::vector<Vec2>& pairs, const Rect& window);

} // namespace cg
