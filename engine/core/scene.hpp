// A scene of the user's own, for the lessons that take one: the thing a --scene file or
// File → Open replaces, and the points the user drags on the canvas.
#pragma once

#include "core/face.hpp"
#include "core/geometry.hpp"

#include <cstddef>
#include <functional>
#include <map>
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

// L08–L10: one-sided convex faces in space, and optionally the scene's own starting view (theta,
// phi, D, d, S as L06 names them), which --set overrides.
struct PolygonScene {
    std::vector<Face> polygons;
    std::map<std::string, double, std::less<>> view;
    friend bool operator==(const PolygonScene&, const PolygonScene&) = default;
};

using Scene = std::variant<NoScene, ClipScene, ZoomScene, PolygonScene>;

// The parameters a scene starts its lesson with (a polygon scene's view); the user's own
// settings go over them.
std::map<std::string, double, std::less<>> sceneView(const Scene& scene);

// What a scene may hold. Inside these every lesson's numbers stay finite (a product of two
// coordinate differences is at most about 4e24) and its walk stays a walk a class can follow;
// a scene file past them is refused, naming the limit, and a drag stops at them.
struct SceneLimits {
    static constexpr double maxCoordinate = 1e12;     // |x|, |y| of every point
    static constexpr double minRelativeExtent = 1e-9; // a rectangle's width and height, of max(1, |its coordinates|)
    static constexpr std::size_t maxSegments = 1000;  // L02: about five steps each
    static constexpr std::size_t maxZooms = 100;      // L03: one step each
    static constexpr std::size_t maxPolygons = 5000;  // L08–L10: the Lab's largest scene
};

// |v| ≤ SceneLimits::maxCoordinate (false for NaN).
bool withinCoordinateLimit(double v);
// The point moved the least way into the coordinate limit.
Vec2 clampToCoordinateLimit(Vec2 p);
// A rectangle with a width and a height no smaller than minRelativeExtent of its size, so that a
// scale over it (S1 = viewport width / window width) stays finite and meaningful.
bool hasExtent(const Rect& r);

// A point of a scene the user can drag, by a stable id ("window.min", "segment.2.a").
struct Handle {
    std::string id;
    Vec2 at;
};

} // namespace cg
