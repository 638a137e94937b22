#include "lessons/space_records.hpp"

#include "transforms/transform3d.hpp"

#include <array>

namespace cg {

void record3(Recorder& rec, const std::string& name, const std::vector<Vec3>& pts, Shape shape, Emphasis emphasis,
             std::vector<std::string> texts)
{
    PointsRecord r{name, 3, {}, shape, emphasis};
    r.points.reserve(pts.size());
    for (const Vec3& p : pts) r.points.emplace_back(p);
    r.texts = std::move(texts);
    rec.points(std::move(r));
}

StepOptions spaceStep()
{
    StepOptions o;
    o.view = "space";
    o.frame = "screen";
    o.fitRecord = "screen_edge";
    return o;
}

void recordScreenEdge(Recorder& rec, double S)
{
    rec.points("screen_edge", corners({-S, -S, S, S}), Shape::Polygon, Emphasis::Reference);
}

void recordWorldAxes(Recorder& rec, double length)
{
    record3(rec, "world_axes", {{0, 0, 0}, {length, 0, 0}, {0, 0, 0}, {0, length, 0}, {0, 0, 0}, {0, 0, length}},
            Shape::Arrows, Emphasis::Reference);
    const double t = length * 1.08;
    record3(rec, "world_axis_names", {{t, 0, 0}, {0, t, 0}, {0, 0, t}}, Shape::Labels, Emphasis::Reference,
            {"X", "Y", "Z"});
}

void recordEdges(Recorder& rec, const std::string& name, const std::vector<Vec3>& edgePoints, Emphasis emphasis,
                 const Viewer* viewer)
{
    record3(rec, name, edgePoints, Shape::Segments, emphasis);
    if (!viewer) return;
    const ViewingTransform v = viewer->v();
    std::vector<Vec2> screen;
    for (std::size_t i = 0; i + 1 < edgePoints.size(); i += 2) {
        const auto cut = clipNear(apply(edgePoints[i], v.T), apply(edgePoints[i + 1], v.T), viewer->near);
        if (!cut) continue;
        screen.push_back(*project(cut->first, viewer->d));
        screen.push_back(*project(cut->second, viewer->d));
    }
    rec.points(name, screen, Shape::Segments, emphasis);
}

void recordWireframe(Recorder& rec, const std::string& name, const Wireframe& w, const std::vector<Vec3>& at,
                     Emphasis emphasis, const Viewer* viewer)
{
    recordEdges(rec, name, w.edgePoints(at), emphasis, viewer);
}

} // namespace cg
