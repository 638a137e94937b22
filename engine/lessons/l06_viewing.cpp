// L06 · Viewing in three dimensions (§2.2.3, figs 2.11–2.14): central projection by similar
// triangles; T1, T2, T3, T4 one at a time with the eye's axes moving as in fig 2.13; the
// composite T; every vertex in eye coordinates and on the screen; d/S, pixels, and the
// parallel projection as the limit. Nothing at or behind the eye is divided blindly.
#include "lessons/lessons.hpp"

#include "core/text.hpp"
#include "lessons/space_records.hpp"
#include "transforms/transform2d.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cg {

namespace {

// Ze ≤ 0: the point is at or behind the eye, and d·X/Z would be garbage.
void eyeDecision(Recorder& rec, Vec3 e, int vertex, bool always = true)
{
    if (!always && e.z > 0) return;
    rec.decision("in_front", {{"vertex", static_cast<std::int64_t>(vertex)}, {"Ze", e.z}},
                 e.z > 0    ? "in_front"
                 : e.z == 0 ? "at_eye"
                            : "behind");
}

// What every step of a run shares: the eye, its transform, the house in eye coordinates.
struct Run {
    Recorder& rec;
    double theta, phi, D, d, S;
    const Wireframe& h = house();
    Viewer eye;
    ViewingTransform v;
    EyeFrame f;
    std::vector<Vec3> E; // every vertex in eye coordinates
    double axisLength;

    Run(Recorder& r, const Params& p)
        : rec(r), theta(p.at("theta")), phi(p.at("phi")), D(p.at("D")), d(p.at("d")),
          S(p.at("S")), eye{theta, phi, D, d, S}, v(eye.v()), f(eyeFrame(v)),
          E(applyAll(h.vertices, v.T)), axisLength(std::max(2.0, 0.3 * D)) // long enough to see turn in the world view
    {}
    // The world, the house on both views, the eye and its line of sight.
    void scene() const
    {
        recordWorldAxes(rec, 5);
        recordScreenEdge(rec, S);
        recordWireframe(rec, "house", h, h.vertices, Role::Result, &eye);
        record3(rec, "eye_position", {f.at}, Shape::Markers, Role::Reference, {"E"});
        record3(rec, "line_of_sight", {f.at, {0, 0, 0}}, Shape::Segments, Role::Reference);
    }
    // The axes a point has reached after C = T1·…·Tk, drawn at the eye: X′, Y′, Z′ on the
    // way (fig 2.13 a–c), the eye's own Xe, Ye, Ze once T4 has made them (d).
    void eyeAxes(const Mat4& C, bool final = true) const
    {
        const std::string p = "\u2032";
        recordAxes(rec, "eye_axes", f.at, frameAxes(C), axisLength, 1.15 * axisLength, Role::Subject,
                   final ? std::vector<std::string>{"Xe", "Ye", "Ze"} : std::vector<std::string>{"X" + p, "Y" + p, "Z" + p});
    }
    // The house's edges as the eye sees them, cut at the near plane, at screen distance d.
    std::vector<Vec2> screenEdges() const { return projectSegments(h.edgePoints(E), d, eye.near()); }
};

// §2.2.3.1, fig 2.11: the eye on the Z axis at (0, 0, D), facing the origin: θ = −90°,
// φ = 0 make Xe = X, Ye = Y, Ze = D − Z. One vertex's ray shows the similar triangles.
void centralStep(Run& r)
{
    const Viewer c{-90, 0, r.D, r.d, r.S};
    const ViewingTransform v = c.v();
    const EyeFrame f = eyeFrame(v);
    const Vec3 P = r.h.vertices[9], Pe = apply(P, v.T);
    const auto s = project(Pe, r.d);
    r.rec.beginStep("central");
    r.rec.scalar("ye", Pe.y, "ye = Y = " + formulaNumber(P.y));
    r.rec.scalar("ze", Pe.z, "ze = D \u2212 Z = " + formulaNumber(r.D) + " \u2212 " + formulaNumber(P.z));
    if (s)
        r.rec.scalar("ys", s->y,
                     "ys = d \u00b7 ye / ze = " + formulaNumber(r.d) + " \u00b7 " + formulaNumber(Pe.y) + " / " +
                         formulaNumber(Pe.z));
    eyeDecision(r.rec, Pe, 9);
    recordWorldAxes(r.rec, 5);
    recordScreenEdge(r.rec, r.S);
    recordWireframe(r.rec, "house", r.h, r.h.vertices, Role::Result, &c);
    record3(r.rec, "eye_position", {f.at}, Shape::Markers, Role::Reference, {"E"});
    record3(r.rec, "screen_plane", screenCorners(f, r.d, r.S), Shape::Polygon, Role::Reference);
    record3(r.rec, "ray", {f.at, P}, Shape::Segments, Role::Subject);
    if (s) {
        record3(r.rec, "ray_point", {P, worldOfScreenPoint(f, r.d, *s)}, Shape::Markers, Role::Subject,
                {"P", "P\u2032"});
        const std::array<Vec2, 1> pt = {*s};
        r.rec.points("ray_point", pt, Shape::Markers, Role::Subject);
    }
}

// §2.2.3.2, figs 2.12, 2.13 (a)–(d): the axes move to the eye one matrix at a time.
void t1Step(Run& r)
{
    r.rec.beginStep("t1");
    r.rec.matrix("T1", r.v.T1, viewT1Symbolic());
    r.scene();
    r.eyeAxes(r.v.T1, false);
}

void t2Step(Run& r)
{
    r.rec.beginStep("t2");
    r.rec.matrix("T1", r.v.T1, viewT1Symbolic());
    r.rec.matrix("T2", r.v.T2, viewT2Symbolic());
    r.rec.product("T1\u00b7T2", r.v.T1 * r.v.T2, {"T1", "T2"});
    r.scene();
    r.eyeAxes(r.v.T1 * r.v.T2, false);
}

void t3Step(Run& r)
{
    r.rec.beginStep("t3");
    r.rec.matrix("T3", r.v.T3, viewT3Symbolic());
    r.rec.product("T1\u00b7T2\u00b7T3", r.v.T1 * r.v.T2 * r.v.T3, {"T1", "T2", "T3"});
    r.scene();
    r.eyeAxes(r.v.T1 * r.v.T2 * r.v.T3, false);
}

// T and the checks that must hold; the thesis's printed bottom row (0, 0, 0, 1) fails one.
void t4Step(Run& r)
{
    const double D = r.D;
    r.rec.beginStep("t4");
    r.rec.matrix("T4", r.v.T4, viewT4Symbolic());
    r.rec.product("T", r.v.T, {"T1", "T2", "T3", "T4"}, viewTSymbolic());
    r.rec.answer("T", r.v.T);
    r.rec.scalar("det", determinant(r.v.T), "det T");
    const Vec3 eyeImage = apply(r.f.at, r.v.T), originImage = apply(Vec3{0, 0, 0}, r.v.T);
    r.rec.decision("eye_to_origin", {{"Xe", eyeImage.x}, {"Ye", eyeImage.y}, {"Ze", eyeImage.z}},
                   manhattan(eyeImage, {0, 0, 0}) < 1e-9 * (1 + D) ? "holds" : "fails");
    r.rec.decision("origin_to_D", {{"Ze", originImage.z}, {"D", D}},
                   std::abs(originImage.z - D) < 1e-9 * (1 + D) ? "holds" : "fails");
    r.rec.decision("printed_bottom_row", {{"Ze", 0.0}, {"D", D}}, "misses_D");
    r.scene();
    r.eyeAxes(r.v.T);
    record3(r.rec, "screen_plane", screenCorners(r.f, r.d, r.S), Shape::Polygon, Role::Reference);
}

// Xe, Ye, Ze of every vertex; a vertex at or behind the eye is reported, not divided.
void eyeCoordsStep(Run& r)
{
    r.rec.beginStep("eye_coords");
    r.rec.product("T", r.v.T, {"T1", "T2", "T3", "T4"}, viewTSymbolic());
    PointsRecord eye{"eye", 3, {}, Shape::Markers, Role::Result};
    eye.table = true;
    for (const Vec3& e : r.E) eye.points.emplace_back(e);
    r.rec.points(eye);
    for (std::size_t i = 0; i < r.E.size(); ++i) eyeDecision(r.rec, r.E[i], static_cast<int>(i), false);
    r.scene();
    r.eyeAxes(r.v.T);
}

// The screen point (d·Xe/Ze, d·Ye/Ze) of every vertex, in the same order; none behind.
void screenPointStep(Run& r)
{
    r.rec.beginStep("screen_point");
    PointsRecord screen{"screen", 2, {}, Shape::Markers, Role::Subject};
    screen.table = true;
    std::vector<double> answer;
    for (std::size_t i = 0; i < r.E.size(); ++i) {
        const auto s = project(r.E[i], r.d);
        screen.points.push_back(s ? std::optional<Vec3>(Vec3{s->x, s->y, 0}) : std::nullopt);
        screen.texts.push_back(std::to_string(i)); // the vertex number; the table has the values
        if (s) answer.insert(answer.end(), {s->x, s->y});
    }
    r.rec.points(screen);
    r.rec.answer("screen", answer);
    for (std::size_t i = 0; i < r.E.size(); ++i) eyeDecision(r.rec, r.E[i], static_cast<int>(i), false);
    r.scene();
    record3(r.rec, "screen_plane", screenCorners(r.f, r.d, r.S), Shape::Polygon, Role::Reference);
}

// §2.2.3.3, fig 2.14: size by d/S, like a lens's focal length; the screen's edge is ±1.
void lensStep(Run& r)
{
    r.rec.beginStep("lens");
    r.rec.options().frame = "unit";
    r.rec.options().fit = {}; // all three pictures: the telephoto one reaches past the screen's edge
    r.rec.scalar("d_over_S", r.d / r.S, "d / S = " + formulaNumber(r.d) + " / " + formulaNumber(r.S));
    recordWorldAxes(r.rec, 5);
    recordWireframe(r.rec, "house", r.h, r.h.vertices, Role::Reference, nullptr);
    record3(r.rec, "eye_position", {r.f.at}, Shape::Markers, Role::Reference, {"E"});
    recordScreenEdge(r.rec, 1);
    const auto edges = r.screenEdges();
    for (auto [name, k] : {std::pair{"lens_wide", 0.5}, std::pair{"lens_normal", 1.0}, std::pair{"lens_tele", 2.0}})
        r.rec.points(name, applyAll(std::span<const Vec2>(edges), scale(k / r.S, k / r.S)), Shape::Segments,
                     k == 1.0 ? Role::Result : Role::Ghost);
}

// To pixels: centre (L, M) = (320, 240) on a 640 × 480 screen, y down.
void pixelsStep(Run& r)
{
    const double L = 320, M = 240;
    r.rec.beginStep("pixels");
    r.rec.options().frame = "pixels";
    r.rec.options().yDown = true;
    r.rec.options().fit = {"screen_640"};
    r.rec.scalar("L", L, "L = 640 / 2");
    r.rec.scalar("M", M, "M = 480 / 2");
    r.rec.points("screen_640", corners({0, 0, 640, 480}), Shape::Polygon, Role::Reference);
    const auto edges = r.screenEdges();
    std::vector<Vec2> px;
    for (Vec2 q : applyAll(std::span<const Vec2>(edges), scale(1 / r.S, 1 / r.S)))
        px.push_back(pixelFromUnitScreen(q, L, M));
    r.rec.points("house_pixels", px, Shape::Segments, Role::Result);
    recordWorldAxes(r.rec, 5);
    recordWireframe(r.rec, "house", r.h, r.h.vertices, Role::Reference, nullptr);
}

// The parallel projection as the limit: D and d grow together, the picture stops changing size with depth.
void parallelStep(Run& r)
{
    r.rec.beginStep("parallel");
    recordWorldAxes(r.rec, 5);
    recordScreenEdge(r.rec, r.S);
    recordWireframe(r.rec, "house", r.h, r.h.vertices, Role::Reference, nullptr);
    for (auto [name, k] : {std::pair{"perspective", 1.0}, std::pair{"farther", 4.0}}) {
        const Viewer far{r.theta, r.phi, k * r.D, k * r.d, r.S};
        r.rec.points(name, projectSegments(r.h.edgePoints(applyAll(r.h.vertices, far.v().T)), k * r.d, far.near()),
                     Shape::Segments, Role::Ghost);
    }
    std::vector<Vec2> par;
    for (const Vec3& q : r.h.edgePoints(r.E)) par.push_back(parallelProject(q, r.d / r.D));
    r.rec.points("parallel", par, Shape::Segments, Role::Result);
}

class ViewingLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L06"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"theta", ParamKind::Angle, -360, 360, 35, 5}, {"phi", ParamKind::Angle, 0, 180, 65, 5},
            {"D", ParamKind::Real, 0.5, 100, 20, 0.5},     {"d", ParamKind::Real, 0.1, 50, 6, 0.1},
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
        rec.setStepDefaults(spaceStep());
        Run r(rec, p);
        centralStep(r);
        t1Step(r);
        t2Step(r);
        t3Step(r);
        t4Step(r);
        eyeCoordsStep(r);
        screenPointStep(r);
        lensStep(r);
        pixelsStep(r);
        parallelStep(r);
    }
};

} // namespace

const LessonProgram& viewingLesson()
{
    static const ViewingLesson lesson;
    return lesson;
}

} // namespace cg
