// L05 · Moving the axes instead of the points (§2.2.2, figs 2.9, 2.10): holding a point still
// and moving the coordinate system is the inverse transform.
#include "lessons/lessons.hpp"

#include "transforms/transform3d.hpp"
#include "lessons/space_records.hpp"

#include <cmath>

namespace cg {

namespace {

// Three axes from `o` along the columns of a turn, `length` long, for the world view.
void recordAxes(Recorder& rec, const std::string& name, Vec3 o, const Mat4& turn, double length, Emphasis e)
{
    std::vector<Vec3> pts;
    for (int k = 0; k < 3; ++k) {
        // The world direction of the moved axis k: row k of the turn applied to points.
        const Vec3 dir{turn(k, 0), turn(k, 1), turn(k, 2)};
        pts.push_back(o);
        pts.push_back({o.x + length * dir.x, o.y + length * dir.y, o.z + length * dir.z});
    }
    record3(rec, name, pts, Shape::Arrows, e);
    std::vector<Vec3> tips;
    for (std::size_t i = 1; i < pts.size(); i += 2)
        tips.push_back({o.x + 1.1 * (pts[i].x - o.x), o.y + 1.1 * (pts[i].y - o.y), o.z + 1.1 * (pts[i].z - o.z)});
    record3(rec, name + "_names", tips, Shape::Labels, e, {"X\u2032", "Y\u2032", "Z\u2032"});
}

class AxesLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L05"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"L", ParamKind::Real, -10, 10, 3, 0.5},
            {"M", ParamKind::Real, -10, 10, 2, 0.5},
            {"N", ParamKind::Real, -10, 10, 1, 0.5},
            {"px", ParamKind::Real, -10, 10, 5, 0.5},
            {"py", ParamKind::Real, -10, 10, 4, 0.5},
            {"pz", ParamKind::Real, -10, 10, 2, 0.5},
            {"angle", ParamKind::Angle, -360, 360, 30, 5},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override { return {"move_axes", "turn_axes", "turn_points"}; }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        rec.setStepDefaults(spaceStep());
        const Viewer viewer;
        const Vec3 P{p.at("px"), p.at("py"), p.at("pz")};
        const double L = p.at("L"), M = p.at("M"), N = p.at("N"), a = p.at("angle");

        // Fig 2.9: the origin moves to (L, M, N); P stays; its new coordinates are P − (L, M, N).
        const Mat4 Ta = translate3(-L, -M, -N);
        const Vec3 Pa = apply(P, Ta);
        rec.beginStep("move_axes");
        rec.matrix("Ta", Ta, translate3Symbolic("\u2212L", "\u2212M", "\u2212N"));
        // What the thesis printed: a first row of zeros, which loses x altogether.
        Mat4 printed = Ta;
        printed(0, 0) = 0;
        rec.matrix("Ta_printed", printed, {"0", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "\u2212L", "\u2212M", "\u2212N", "1"});
        const Vec3 Pp = apply(P, printed);
        rec.decision("new_coordinates", {{"x", P.x}, {"y", P.y}, {"z", P.z}, {"x_new", Pa.x}, {"y_new", Pa.y}, {"z_new", Pa.z}},
                     "by_inverse");
        rec.decision("printed_matrix", {{"x_new", Pp.x}, {"y_new", Pp.y}, {"z_new", Pp.z}, {"x_right", Pa.x}},
                     Pp.x == Pa.x ? "agrees" : "loses_x");
        recordWorldAxes(rec, 4);
        recordScreenEdge(rec, viewer.S);
        recordAxes(rec, "new_axes", {L, M, N}, Mat4::identity(), 3, Emphasis::Result);
        record3(rec, "P", {P}, Shape::Markers, Emphasis::Highlight, {"P"});
        record3(rec, "to_new_origin", {{L, M, N}, P}, Shape::Segments, Emphasis::Intermediate);

        // Fig 2.10: axes turned by −α about Z; P, held still, is then at P · Rz(+α).
        const Mat4 Rp = rotateZ(a), Rm = rotateZ(-a);
        const Vec3 Pt = apply(P, Rp);
        rec.beginStep("turn_axes");
        rec.matrix("Rz", Rp, rotateZSymbolic("\u03b1"));
        rec.decision("new_coordinates", {{"x", P.x}, {"y", P.y}, {"z", P.z}, {"x_new", Pt.x}, {"y_new", Pt.y}, {"z_new", Pt.z}},
                     "by_inverse");
        recordWorldAxes(rec, 4);
        recordScreenEdge(rec, viewer.S);
        recordAxes(rec, "new_axes", {0, 0, 0}, Rm, 5, Emphasis::Result);
        record3(rec, "P", {P}, Shape::Markers, Emphasis::Highlight, {"P"});
        recordWireframe(rec, "house", house(), house().vertices, Emphasis::Reference, &viewer);

        // The same numbers the other way: axes still, P turned by +α. P's coordinates along the
        // turned axes, read off as dot products with them, agree with P · Rz(+α).
        rec.beginStep("turn_points");
        rec.matrix("Rz", Rp, rotateZSymbolic("\u03b1"));
        auto along = [&](int k) { return P.x * Rm(k, 0) + P.y * Rm(k, 1) + P.z * Rm(k, 2); };
        const Vec3 read{along(0), along(1), along(2)};
        const bool same = std::abs(read.x - Pt.x) + std::abs(read.y - Pt.y) + std::abs(read.z - Pt.z) <= 1e-9 * (1 + std::abs(P.x) + std::abs(P.y) + std::abs(P.z));
        rec.decision("same_numbers", {{"x_axes", read.x}, {"y_axes", read.y}, {"x_new", Pt.x}, {"y_new", Pt.y}},
                     same ? "equal" : "differ");
        recordWorldAxes(rec, 4);
        recordScreenEdge(rec, viewer.S);
        record3(rec, "P", {P}, Shape::Markers, Emphasis::Reference, {"P"});
        record3(rec, "P_turned", {Pt}, Shape::Markers, Emphasis::Highlight, {"P\u2032"});
        recordWireframe(rec, "house", house(), house().vertices, Emphasis::Reference, &viewer);
        recordWireframe(rec, "house_turned", house(), applyAll(house().vertices, Rp), Emphasis::Result, &viewer);
    }
};

} // namespace

const LessonProgram& axesLesson()
{
    static const AxesLesson lesson;
    return lesson;
}

} // namespace cg
