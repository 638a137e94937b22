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

void recordSeen(Recorder& rec, const std::string& name, const std::vector<Vec3>& pts, Shape shape, Role role,
                const Viewer& viewer, std::vector<std::string> texts)
{
    if (!rec.tracing()) return;
    record3(rec, name, pts, shape, role, texts);
    // A point the eye cannot see is left out of the screen's record, with its text.
    PointsRecord seen{name, 2, {}, shape, role};
    const Mat4 T = viewer.v().T;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vec3 e = apply(pts[i], T);
        const auto s = e.z > viewer.near() ? project(e, viewer.d) : std::nullopt;
        if (!s) continue;
        seen.points.emplace_back(Vec3{s->x, s->y, 0});
        if (i < texts.size()) seen.texts.push_back(texts[i]);
    }
    rec.points(std::move(seen));
}

void recordVertexNumbers(Recorder& rec, const std::string& name, const std::vector<Vec3>& at, Role role,
                         const Viewer& viewer)
{
    if (!rec.tracing()) return;
    std::vector<std::string> numbers;
    for (std::size_t i = 0; i < at.size(); ++i) numbers.push_back(std::to_string(i));
    recordSeen(rec, name, at, Shape::Labels, role, viewer, std::move(numbers));
}

std::vector<Vec3> arcOfTurn(Vec3 p, Mat4 (*turn)(double), double deg, int pieces)
{
    std::vector<Vec3> out;
    for (int i = 0; i <= pieces; ++i) out.push_back(apply(p, turn(deg * i / pieces)));
    return out;
}

} // namespace cg
