// A scene of the user's own, for the lessons that take one: the thing a --scene file or
// File → Open replaces, and the points the user drags on the canvas.
#pragma once

#include "core/geometry.hpp"

#include <string>
#include <variant>
#include <vector>

namespace cg {

struct NoScene {
    friend bool operator==(const NoScene&, const NoScene&) = default;
};

// L02: a window and segments to clip against it.
struct ClipScene {
    struct Segment {
        Vec2 a, b;
        friend bool operator==(const Segment&, const Segment&) = default;
    };
    Rect window;
    std::vector<Segment> segments;
    friend bool operator==(const ClipScene&, const ClipScene&) = default;
};

// L03: the windows the user zoomed into, one after another (§2.1.4.4).
struct ZoomScene {
    std::vector<Rect> zooms;
    friend bool operator==(const ZoomScene&, const ZoomScene&) = default;
};

using Scene = std::variant<NoScene, ClipScene, ZoomScene>;

// A point of a scene the user can drag, by a stable id ("window.min", "segment.2.a").
struct Handle {
    std::string id;
    Vec2 at;
};

} // namespace cg
