// L05 · Moving the axes instead of the points (§2.2.2, figs 2.9, 2.10): holding a point still
// and moving the coordinate system is the inverse transform.
#include "lessons/lessons.hpp"

#include "lessons/space_records.hpp"
#include "transforms/transform3d.hpp"

#include <cmath>

namespace cg {

namespace {

// The eye of the screen view, as in L04: off the house's diagonal from vertex 0 to vertex 6.
constexpr Viewer kViewer{60, 60, 18, 6, 2};

// The walls and roof: vertices 0–9 are numbered on the drawings and listed in the table.
constexpr std::size_t kNumbered = 10;

// What every step of a run shares: the point P, the move (L, M, N), the angle α.
struct Run {
    Recorder& rec;
    const Viewer viewer = kViewer;
    Vec3 P, origin;
    double a;
    void frame() const
    {
        recordWorldAxes(rec, 4);
        recordScreenEdge(rec, viewer.S);
    }
    // The moved axes as long as the world's, named X′ Y′ Z′ at their tips.
    void movedAxes(Vec3 at, const Mat4& turn) const
    {
        recordAxes(rec, "new_axes", at, turnedAxes(turn), 4, 4.4, Role::Subject, {"X\u2032", "Y\u2032", "Z\u2032"});
    }
    // The house drawn at `at` as `name` with its vertex numbers in both views, and the table
    // `vertices`: the coordinates `numbers` of those vertices (on the new axes, or turned).
    void house(const char* name, const std::vector<Vec3>& at, Role role, const std::vector<Vec3>& numbers) const
    {
        recordWireframe(rec, name, cg::house(), at, role, &viewer);
        recordVertexNumbers(rec, std::string(name) + "_names", {at.begin(), at.begin() + kNumbered}, role, viewer);
        PointsRecord table{"vertices", 3, {}, Shape::Markers, Role::Result};
        table.table = true;
        for (std::size_t i = 0; i < kNumbered; ++i) table.points.emplace_back(numbers[i]);
        rec.points(std::move(table));
    }
    // An arc of the angle turned about Z, named at its middle: in the world view only, where the
    // axes and P are drawn.
    void angleArc(Vec3 from, double deg, const char* name) const
    {
        const std::vector<Vec3> arc = arcOfTurn(from, rotateZ, deg);
        record3(rec, "angle_arc", arc, Shape::Polyline, Role::Result);
        const Vec3 mid = arc[arc.size() / 2], foot{0, 0, mid.z};
        record3(rec, "angle_arc_name", {foot + 1.15 * (mid - foot)}, Shape::Labels, Role::Result, {name});
    }
};

// Fig 2.9: the origin moves to (L, M, N); P stays; its new coordinates are P − (L, M, N).
void moveAxesStep(Run& r)
{
    const Mat4 Ta = translate3(-r.origin.x, -r.origin.y, -r.origin.z);
    const Vec3 Pa = apply(r.P, Ta);
    r.rec.beginStep("move_axes");
    r.rec.matrix("Ta", Ta, translate3Symbolic("\u2212L", "\u2212M", "\u2212N"));
    r.rec.answer("Ta", Ta);
    // What the thesis printed: a first row of zeros, which loses x altogether.
    Mat4 printed = Ta;
    printed(0, 0) = 0;
    r.rec.matrix("Ta_printed", printed,
                 {"0", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "\u2212L", "\u2212M", "\u2212N", "1"});
    const Vec3 Pp = apply(r.P, printed);
    r.rec.decision("new_coordinates",
                   {{"x", r.P.x}, {"y", r.P.y}, {"z", r.P.z}, {"x_new", Pa.x}, {"y_new", Pa.y}, {"z_new", Pa.z}},
                   "by_inverse");
    r.rec.decision("printed_matrix", {{"x_new", Pp.x}, {"y_new", Pp.y}, {"z_new", Pp.z}, {"x_right", Pa.x}},
                   Pp.x == Pa.x ? "agrees" : "loses_x");
    r.frame();
    r.movedAxes(r.origin, Mat4::identity());
    record3(r.rec, "origin_move", {{0, 0, 0}, r.origin}, Shape::Arrows, Role::Result);
    record3(r.rec, "origin_move_names", {{0, 0, 0}, r.origin}, Shape::Labels, Role::Result, {"O", "O\u2032"});
    record3(r.rec, "P", {r.P}, Shape::Markers, Role::Result, {"P"});
    record3(r.rec, "to_new_origin", {r.origin, r.P}, Shape::Segments, Role::Reference);
    // The house stays where it is, as P does: the screen view shows it as on the other steps;
    // the table gives its vertices on the new axes.
    r.house("house", house().vertices, Role::Reference, applyAll(house().vertices, Ta));
}

// Fig 2.10: axes turned by −α about Z; P, held still, is then at P · Rz(+α).
void turnAxesStep(Run& r)
{
    const Mat4 Rp = rotateZ(r.a);
    const Vec3 Pt = apply(r.P, Rp);
    r.rec.beginStep("turn_axes");
    r.rec.matrix("Rz", Rp, rotateZSymbolic("\u03b1"));
    r.rec.decision("new_coordinates",
                   {{"x", r.P.x}, {"y", r.P.y}, {"z", r.P.z}, {"x_new", Pt.x}, {"y_new", Pt.y}, {"z_new", Pt.z}},
                   "by_inverse");
    r.frame();
    r.movedAxes({0, 0, 0}, rotateZ(-r.a));
    r.angleArc({3, 0, 0}, -r.a, "\u2212\u03b1"); // from X to X′
    record3(r.rec, "P", {r.P}, Shape::Markers, Role::Result, {"P"});
    r.house("house", house().vertices, Role::Reference, applyAll(house().vertices, Rp));
}

// The same numbers the other way: axes still, P turned by +α. P's coordinates along the
// turned axes, read off as dot products with them, agree with P · Rz(+α).
void turnPointsStep(Run& r)
{
    const Mat4 Rp = rotateZ(r.a);
    const Vec3 Pt = apply(r.P, Rp);
    const Vec3 read = coordinatesAlong(r.P, turnedAxes(rotateZ(-r.a)));
    const bool same = manhattan(read, Pt) <= 1e-9 * (1 + std::abs(r.P.x) + std::abs(r.P.y) + std::abs(r.P.z));
    r.rec.beginStep("turn_points");
    r.rec.matrix("Rz", Rp, rotateZSymbolic("\u03b1"));
    r.rec.decision("same_numbers", {{"x_axes", read.x}, {"y_axes", read.y}, {"x_new", Pt.x}, {"y_new", Pt.y}},
                   same ? "equal" : "differ");
    r.frame();
    record3(r.rec, "P", {r.P}, Shape::Markers, Role::Ghost, {"P"});
    record3(r.rec, "P_turned", {Pt}, Shape::Markers, Role::Subject, {"P\u2032"});
    r.rec.answer("P_turned", {Pt.x, Pt.y, Pt.z});
    r.angleArc(r.P, r.a, "+\u03b1"); // from P to P′
    recordWireframe(r.rec, "house", house(), house().vertices, Role::Ghost, &r.viewer);
    const std::vector<Vec3> turned = applyAll(house().vertices, Rp);
    r.house("house_turned", turned, Role::Result, turned);
}

class AxesLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L05"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"L", ParamKind::Real, -10, 10, 3, 0.5},       {"M", ParamKind::Real, -10, 10, 2, 0.5},
            {"N", ParamKind::Real, -10, 10, 1, 0.5},       {"px", ParamKind::Real, -10, 10, 5, 0.5},
            {"py", ParamKind::Real, -10, 10, 4, 0.5},      {"pz", ParamKind::Real, -10, 10, 2, 0.5},
            {"angle", ParamKind::Angle, -360, 360, 30, 5},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override { return {"move_axes", "turn_axes", "turn_points"}; }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        rec.setStepDefaults(spaceStep());
        Run r{rec, kViewer, {p.at("px"), p.at("py"), p.at("pz")}, {p.at("L"), p.at("M"), p.at("N")}, p.at("angle")};
        moveAxesStep(r);
        turnAxesStep(r);
        turnPointsStep(r);
    }
};

} // namespace

const LessonProgram& axesLesson()
{
    static const AxesLesson lesson;
    return lesson;
}

} // namespace cg
