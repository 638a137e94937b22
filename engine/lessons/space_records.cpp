#include "lessons/space_records.hpp"

#include "transforms/transform3d.hpp"

namespace cg {

void record3(Recorder& rec, const std::string& name, const std::vector<Vec3>& pts, Shape shape, Role role,
             std::vector<std::string> texts)
{
    if (!rec.tracing()) return;
    PointsRecord r{name, 3, {}, shape, role};
    r.points.reserve(pts.size());
    for (const Vec3& p : pts) r.points.emplace_back(p);
    r.texts = std::move(texts);
    rec.points(std::move(r));
}

StepOptions spaceStep()
{
    StepOptions o;
    o.view = ViewKind::Space;
    o.frame = "screen";
    o.fit = {"screen_edge"};
    return o;
}

void recordScreenEdge(Recorder& rec, double S)
{
    rec.points("screen_edge", corners({-S, -S, S, S}), Shape::Polygon, Role::Reference);
}

void recordWorldAxes(Recorder& rec, double length)
{
    record3(rec, "world_axes", {{0, 0, 0}, {length, 0, 0}, {0, 0, 0}, {0, length, 0}, {0, 0, 0}, {0, 0, length}},
            Shape::Arrows, Role::Reference);
    const double t = length * 1.08;
    record3(rec, "world_axis_names", {{t, 0, 0}, {0, t, 0}, {0, 0, t}}, Shape::Labels, Role::Reference,
            {"X", "Y", "Z"});
}

void recordEdges(Recorder& rec, const std::string& name, const std::vector<Vec3>& edgePoints, Role role,
                 const Viewer* viewer, bool inWorld)
{
    if (!rec.tracing()) return;
    if (inWorld) record3(rec, name, edgePoints, Shape::Segments, role);
    if (!viewer) return;
    rec.points(name, projectSegments(applyAll(edgePoints, viewer->v().T), viewer->d, viewer->near()), Shape::Segments,
               role);
}

void recordAxes(Recorder& rec, const std::string& name, Vec3 at, const std::array<Vec3, 3>& axes, double length,
                double tip, Role e, std::vector<std::string> names)
{
    std::vector<Vec3> pts, tips;
    for (const Vec3& dir : axes) {
        pts.push_back(at);
        pts.push_back(at + length * dir);
        tips.push_back(at + tip * dir);
    }
    record3(rec, name, pts, Shape::Arrows, e);
    record3(rec, name + "_names", tips, Shape::Labels, e, std::move(names));
}

void recordWireframe(Recorder& rec, const std::string& name, const Wireframe& w, const std::vector<Vec3>& at,
                     Role role, const Viewer* viewer)
{
    recordEdges(rec, name, w.edgePoints(at), role, viewer);
}

} // namespace cg
