// L06 · Viewing in three dimensions (§2.2.3, figs 2.11–2.14): central projection by similar
// triangles; T1, T2, T3, T4 one at a time with the eye's axes moving as in fig 2.13; the
// composite T; every vertex in eye coordinates and on the screen; d/S, pixels, and the
// parallel projection as the limit. Nothing at or behind the eye is divided blindly.
#include "lessons/lessons.hpp"
#include "core/text.hpp"

#include "transforms/transform3d.hpp"
#include "lessons/space_records.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace cg {

namespace {

const std::string kMinus = "\u2212";


// The axes of the frame a point has reached after `C` = T1·…·Tk, drawn at the eye: the world
// direction of axis j is column j of C's 3×3 part.
void recordFrame(Recorder& rec, const std::string& name, Vec3 at, const Mat4& C, double length)
{
    std::vector<Vec3> pts, tips;
    for (int j = 0; j < 3; ++j) {
        const Vec3 dir{C(0, j), C(1, j), C(2, j)};
        pts.push_back(at);
        pts.push_back({at.x + length * dir.x, at.y + length * dir.y, at.z + length * dir.z});
        tips.push_back({at.x + 1.15 * length * dir.x, at.y + 1.15 * length * dir.y, at.z + 1.15 * length * dir.z});
    }
    record3(rec, name, pts, Shape::Arrows, Emphasis::Result);
    record3(rec, name + "_names", tips, Shape::Labels, Emphasis::Result, {"Xe", "Ye", "Ze"});
}

// The screen: the rectangle ±S at distance d in front of the eye, in world coordinates.
std::vector<Vec3> screenPlane(const EyeFrame& f, double d, double S)
{
    std::vector<Vec3> out;
    for (auto [sx, sy] : std::array<std::pair<double, double>, 4>{{{-S, -S}, {S, -S}, {S, S}, {-S, S}}})
        out.push_back({f.at.x + d * f.zAxis.x + sx * f.xAxis.x + sy * f.yAxis.x,
                       f.at.y + d * f.zAxis.y + sx * f.xAxis.y + sy * f.yAxis.y,
                       f.at.z + d * f.zAxis.z + sx * f.xAxis.z + sy * f.yAxis.z});
    return out;
}

class ViewingLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L06"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"theta", ParamKind::Angle, -360, 360, 35, 5},
            {"phi", ParamKind::Angle, 0, 180, 65, 5},
            {"D", ParamKind::Real, 0.5, 100, 20, 0.5},
            {"d", ParamKind::Real, 0.1, 50, 6, 0.1},
            {"S", ParamKind::Real, 0.1, 50, 2, 0.1},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"central", "t1", "t2", "t3", "t4", "eye_coords", "screen_point", "lens", "pixels", "parallel"};
    }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        const double theta = p.at("theta"), phi = p.at("phi"), D = p.at("D"), d = p.at("d"), S = p.at("S");
        const Wireframe& h = house();
        const std::vector<Vec3>& V = h.vertices;
        rec.setStepDefaults(spaceStep());

        // §2.2.3.1, fig 2.11: the eye on the Z axis at (0, 0, D), facing the origin: θ = −90°,
        // φ = 0 make Xe = X, Ye = Y, Ze = D − Z. One vertex's ray shows the similar triangles.
        {
            const Viewer c{-90, 0, D, d, S, 0.1 * d};
            const ViewingTransform v = c.v();
            const EyeFrame f = eyeFrame(v, -90, 0, D);
            rec.beginStep("central");
            const Vec3 P = V[9], Pe = apply(P, v.T);
            rec.scalar("ye", Pe.y, "ye = Y = " + formulaNumber(P.y));
            rec.scalar("ze", Pe.z, "ze = D \u2212 Z = " + formulaNumber(D) + " \u2212 " + formulaNumber(P.z));
            if (const auto s = project(Pe, d)) rec.scalar("ys", s->y, "ys = d \u00b7 ye / ze = " + formulaNumber(d) + " \u00b7 " + formulaNumber(Pe.y) + " / " + formulaNumber(Pe.z));
            eyeDecision(rec, Pe, 9);
            recordWorldAxes(rec, 5);
            recordScreenEdge(rec, S);
            recordWireframe(rec, "house", h, V, Emphasis::Result, &c);
            record3(rec, "eye_position", {f.at}, Shape::Markers, Emphasis::Highlight, {"E"});
            record3(rec, "screen_plane", screenPlane(f, d, S), Shape::Polygon, Emphasis::Intermediate);
            record3(rec, "ray", {f.at, P}, Shape::Segments, Emphasis::Highlight);
            if (const auto s = project(Pe, d)) {
                const Vec3 onScreen{f.at.x + d * f.zAxis.x + s->x * f.xAxis.x + s->y * f.yAxis.x,
                                    f.at.y + d * f.zAxis.y + s->x * f.xAxis.y + s->y * f.yAxis.y,
                                    f.at.z + d * f.zAxis.z + s->x * f.xAxis.z + s->y * f.yAxis.z};
                record3(rec, "ray_point", {P, onScreen}, Shape::Markers, Emphasis::Highlight, {"P", "P\u2032"});
                const std::array<Vec2, 1> pt = {*s};
                rec.points("ray_point", pt, Shape::Markers, Emphasis::Highlight);
            }
        }

        // §2.2.3.2, figs 2.12, 2.13 (a)–(d): the axes move to the eye one matrix at a time.
        const Viewer eyeV{theta, phi, D, d, S, 0.1 * d};
        const ViewingTransform v = eyeV.v();
        const EyeFrame f = eyeFrame(v, theta, phi, D);
        auto scene = [&] {
            recordWorldAxes(rec, 5);
            recordScreenEdge(rec, S);
            recordWireframe(rec, "house", h, V, Emphasis::Result, &eyeV);
            record3(rec, "eye_position", {f.at}, Shape::Markers, Emphasis::Highlight, {"E"});
            record3(rec, "line_of_sight", {f.at, {0, 0, 0}}, Shape::Segments, Emphasis::Reference);
        };
        const double axisLength = std::max(2.0, 0.15 * D);
        rec.beginStep("t1");
        rec.matrix("T1", v.T1, viewT1Symbolic());
        scene();
        recordFrame(rec, "eye_axes", f.at, v.T1, axisLength);

        rec.beginStep("t2");
        rec.matrix("T1", v.T1, viewT1Symbolic());
        rec.matrix("T2", v.T2, viewT2Symbolic());
        rec.product("T1\u00b7T2", v.T1 * v.T2, {"T1", "T2"});
        scene();
        recordFrame(rec, "eye_axes", f.at, v.T1 * v.T2, axisLength);

        rec.beginStep("t3");
        rec.matrix("T3", v.T3, viewT3Symbolic());
        rec.product("T1\u00b7T2\u00b7T3", v.T1 * v.T2 * v.T3, {"T1", "T2", "T3"});
        scene();
        recordFrame(rec, "eye_axes", f.at, v.T1 * v.T2 * v.T3, axisLength);

        rec.beginStep("t4");
        rec.matrix("T4", v.T4, viewT4Symbolic());
        rec.product("T", v.T, {"T1", "T2", "T3", "T4"}, viewTSymbolic());
        rec.scalar("det", determinant(v.T), "det T");
        // The checks that must hold, and the thesis's printed bottom row (0, 0, 0, 1) fails one.
        const Vec3 eyeImage = apply(f.at, v.T), originImage = apply(Vec3{0, 0, 0}, v.T);
        rec.decision("eye_to_origin", {{"Xe", eyeImage.x}, {"Ye", eyeImage.y}, {"Ze", eyeImage.z}},
                     std::abs(eyeImage.x) + std::abs(eyeImage.y) + std::abs(eyeImage.z) < 1e-9 * (1 + D) ? "holds" : "fails");
        rec.decision("origin_to_D", {{"Ze", originImage.z}, {"D", D}},
                     std::abs(originImage.z - D) < 1e-9 * (1 + D) ? "holds" : "fails");
        rec.decision("printed_bottom_row", {{"Ze", 0.0}, {"D", D}}, "misses_D");
        scene();
        recordFrame(rec, "eye_axes", f.at, v.T, axisLength);
        record3(rec, "screen_plane", screenPlane(f, d, S), Shape::Polygon, Emphasis::Intermediate);

        // Xe, Ye, Ze of every vertex; a vertex at or behind the eye is reported, not divided.
        const std::vector<Vec3> E = applyAll(V, v.T);
        rec.beginStep("eye_coords");
        rec.product("T", v.T, {"T1", "T2", "T3", "T4"}, viewTSymbolic());
        PointsRecord eye{"eye", 3, {}, Shape::Markers, Emphasis::Result};
        eye.table = true;
        for (const Vec3& e : E) eye.points.emplace_back(e);
        rec.points(eye);
        for (std::size_t i = 0; i < E.size(); ++i) eyeDecision(rec, E[i], static_cast<int>(i), false);
        scene();
        recordFrame(rec, "eye_axes", f.at, v.T, axisLength);

        // The screen point (d·Xe/Ze, d·Ye/Ze) of every vertex, in the same order; none behind.
        rec.beginStep("screen_point");
        PointsRecord screen{"screen", 2, {}, Shape::Markers, Emphasis::Highlight};
        screen.table = true;
        for (std::size_t i = 0; i < E.size(); ++i) {
            const auto s = project(E[i], d);
            screen.points.push_back(s ? std::optional<Vec3>(Vec3{s->x, s->y, 0}) : std::nullopt);
            screen.texts.push_back(std::to_string(i)); // the vertex number; the table has the values
        }
        rec.points(screen);
        for (std::size_t i = 0; i < E.size(); ++i) eyeDecision(rec, E[i], static_cast<int>(i), false);
        scene();
        record3(rec, "screen_plane", screenPlane(f, d, S), Shape::Polygon, Emphasis::Intermediate);

        // §2.2.3.3, fig 2.14: size by d/S, like a lens's focal length; the screen's edge is ±1.
        rec.beginStep("lens");
        rec.options().frame = "unit";
        rec.scalar("d_over_S", d / S, "d / S = " + formulaNumber(d) + " / " + formulaNumber(S));
        recordWorldAxes(rec, 5);
        recordWireframe(rec, "house", h, V, Emphasis::Reference, nullptr);
        record3(rec, "eye_position", {f.at}, Shape::Markers, Emphasis::Highlight, {"E"});
        recordScreenEdge(rec, 1);
        for (auto [name, k] : {std::pair{"lens_wide", 0.5}, std::pair{"lens_normal", 1.0}, std::pair{"lens_tele", 2.0}})
            rec.points(name, scaled(projectEdges(h, E, d, 0.1 * d), k / S), Shape::Segments,
                       k == 1.0 ? Emphasis::Result : Emphasis::Intermediate);

        // To pixels: centre (L, M) = (320, 240) on a 640 × 480 screen, y down.
        rec.beginStep("pixels");
        rec.options().frame = "pixels";
        rec.options().yDown = true;
        rec.options().fitRecord = "screen_640";
        const double L = 320, M = 240;
        rec.scalar("L", L, "L = 640 / 2");
        rec.scalar("M", M, "M = 480 / 2");
        rec.points("screen_640", corners({0, 0, 640, 480}), Shape::Polygon, Emphasis::Reference);
        std::vector<Vec2> px;
        for (Vec2 q : scaled(projectEdges(h, E, d, 0.1 * d), 1 / S)) px.push_back({L + L * q.x, M - L * q.y});
        rec.points("house_pixels", px, Shape::Segments, Emphasis::Result);
        recordWorldAxes(rec, 5);
        recordWireframe(rec, "house", h, V, Emphasis::Reference, nullptr);

        // The parallel projection as the limit: D and d grow together, the picture stops changing size with depth.
        rec.beginStep("parallel");
        recordWorldAxes(rec, 5);
        recordScreenEdge(rec, S);
        recordWireframe(rec, "house", h, V, Emphasis::Reference, nullptr);
        for (auto [name, k] : {std::pair{"perspective", 1.0}, std::pair{"farther", 4.0}}) {
            const Viewer far{theta, phi, k * D, k * d, S, 0.1 * k * d};
            rec.points(name, projectEdges(h, applyAll(V, far.v().T), k * d, 0.1 * k * d), Shape::Segments,
                       Emphasis::Intermediate);
        }
        std::vector<Vec2> par;
        for (const Vec3& q : h.edgePoints(E)) par.push_back({d / D * q.x, d / D * q.y});
        rec.points("parallel", par, Shape::Segments, Emphasis::Result);
    }

private:
    // Ze ≤ 0: the point is at or behind the eye, and d·X/Z would be garbage.
    static void eyeDecision(Recorder& rec, Vec3 e, int vertex, bool always = true)
    {
        if (!always && e.z > 0) return;
        rec.decision("in_front", {{"vertex", static_cast<std::int64_t>(vertex)}, {"Ze", e.z}},
                     e.z > 0 ? "in_front" : e.z == 0 ? "at_eye" : "behind");
    }

    // Every edge, cut at Ze = near, on the screen at distance d.
    static std::vector<Vec2> projectEdges(const Wireframe& h, const std::vector<Vec3>& E, double d, double near)
    {
        std::vector<Vec2> out;
        for (auto [a, b] : h.edges) {
            const auto cut = clipNear(E[static_cast<std::size_t>(a)], E[static_cast<std::size_t>(b)], near);
            if (!cut) continue;
            out.push_back(*project(cut->first, d));
            out.push_back(*project(cut->second, d));
        }
        return out;
    }

    static std::vector<Vec2> scaled(std::vector<Vec2> pts, double k)
    {
        for (Vec2& q : pts) q = k * q;
        return pts;
    }
};

} // namespace

const LessonProgram& viewingLesson()
{
    static const ViewingLesson lesson;
    return lesson;
}

} // namespace cg
