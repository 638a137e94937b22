// L06 · Viewing in three dimensions (§2.2.3, figs 2.11–2.14): central projection by similar
// triangles; T1, T2, T3, T4 one at a time with the eye's axes moving as in fig 2.13; the
// composite T; every vertex in eye coordinates and on the screen; d/S, pixels, and the
// parallel projection as the limit. Nothing at or behind the eye is divided blindly.
#include "lessons/lessons.hpp"

#include "core/text.hpp"
#include "lessons/space_records.hpp"
#include "transforms/transform2d.hpp"
#include "transforms/transform3d.hpp"
#include "transforms/viewing.hpp"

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

// The vertex numbers 0…17 as texts, the same in both views and in the tables.
std::vector<std::string> vertexNumbers(std::size_t n)
{
    std::vector<std::string> t;
    for (std::size_t i = 0; i < n; ++i) t.push_back(std::to_string(i));
    return t;
}

// What every step of a run shares: the eye, its transform, the house in eye coordinates.
struct Run {
    Recorder& rec;
    double theta, phi, D, d, S, pcf;
    const Wireframe& h = house();
    Viewer eye;
    ViewingTransform v;
    EyeFrame f;
    std::vector<Vec3> E; // every vertex in eye coordinates
    double axisLength;

    Run(Recorder& r, const Params& p)
        : rec(r), theta(p.at("theta")), phi(p.at("phi")), D(p.at("D")), d(p.at("d")), S(p.at("S")),
          pcf(p.at("PCF")), eye{theta, phi, D, d, S}, v(eye.v()), f(eyeFrame(v)), E(applyAll(h.vertices, v.T)),
          axisLength(std::max(2.5, 0.4 * D)) // long enough to see turn in the world view
    {}
    // The world, the house in it, the eye and its line of sight (the world view only). Without
    // the world's axes where the vertex numbers stand by the house: their names would crowd them.
    void world(bool axes = true) const
    {
        if (axes) recordWorldAxes(rec, 5);
        recordWireframe(rec, "house", h, h.vertices, Role::Result, nullptr);
        record3(rec, "eye_position", {f.at}, Shape::Markers, Role::Reference, {"E"});
        record3(rec, "line_of_sight", {f.at, {0, 0, 0}}, Shape::Segments, Role::Reference);
    }
    // The world and, on the screen view, the finished picture inside the screen's edge.
    void scene(bool axes = true) const
    {
        world(axes);
        recordScreenEdge(rec, S);
        rec.points("house", screenEdges(), Shape::Segments, Role::Result);
    }
    // The axes a point's coordinates are measured along after C = T1·…·Tk, drawn at the eye:
    // X′, Y′, Z′ on the way (fig 2.13 a–c), the eye's own Xe, Ye, Ze once T4 has made them (d).
    void eyeAxes(const Mat4& C, bool final, Role role = Role::Subject, const std::string& name = "eye_axes") const
    {
        const std::string p = "\u2032";
        recordAxes(rec, name, f.at, frameAxes(C), axisLength, 1.12 * axisLength, role,
                   final ? std::vector<std::string>{"Xe", "Ye", "Ze"} : std::vector<std::string>{"X" + p, "Y" + p, "Z" + p});
    }
    // The axes before this step's turn, light, so that the turn can be seen.
    void axesBefore(const Mat4& C) const
    {
        std::vector<Vec3> pts;
        for (const Vec3& dir : frameAxes(C)) pts.insert(pts.end(), {f.at, f.at + axisLength * dir});
        record3(rec, "axes_before", pts, Shape::Arrows, Role::Ghost);
    }
    // The line a turn is about, through the eye, and the arc of the axes' turn at the eye.
    void turn(Vec3 axis, Vec3 from, double axesDegrees, const std::string& angle) const
    {
        record3(rec, "rotation_axis", {f.at - 1.3 * axisLength * axis, f.at + 1.3 * axisLength * axis}, Shape::Segments,
                Role::Subject);
        const auto arc = arcAbout(f.at, axis, from, axesDegrees, 0.55 * axisLength);
        record3(rec, "turn_arc", arc, Shape::Polyline, Role::Subject);
        const Vec3 mid = arcAbout(f.at, axis, from, axesDegrees / 2, 0.72 * axisLength, 1).back();
        record3(rec, "turn_arc_name", {mid}, Shape::Labels, Role::Subject, {angle});
    }
    // θ in the XY plane from +X to the eye's foot F, φ from +Z down to the line to E.
    void angles(bool theta_, bool phi_) const
    {
        const Vec3 foot{f.at.x, f.at.y, 0};
        const double rho = length(foot);
        record3(rec, "eye_foot", {f.at, foot, {0, 0, 0}, foot}, Shape::Segments, Role::Reference);
        if (theta_ && rho > 1e-9) {
            const double r = std::min(0.45 * rho, 6.0);
            record3(rec, "theta_arc", arcAbout({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, theta, r), Shape::Polyline, Role::Result);
            record3(rec, "theta_arc_name", {arcAbout({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, theta / 2, 1.2 * r, 1).back()},
                    Shape::Labels, Role::Result, {"\u03b8"});
        }
        if (phi_ && rho > 1e-9) {
            // About the horizontal line across the eye's direction, from +Z toward E.
            const Vec3 across = unitOrZero(cross({0, 0, 1}, foot));
            const double r = std::min(0.45 * D, 6.0);
            record3(rec, "phi_arc", arcAbout({0, 0, 0}, across, {0, 0, 1}, phi, r), Shape::Polyline, Role::Result);
            record3(rec, "phi_arc_name", {arcAbout({0, 0, 0}, across, {0, 0, 1}, phi / 2, 1.2 * r, 1).back()},
                    Shape::Labels, Role::Result, {"\u03c6"});
        }
    }
    // The house's edges as the eye sees them, cut at the near plane, at screen distance d.
    std::vector<Vec2> screenEdges() const { return projectSegments(h.edgePoints(E), d, eye.near()); }
    // The vertex numbers at the vertices in the world, and at their screen points (not behind the eye).
    void vertexNames(bool onScreen) const
    {
        record3(rec, "house_names", h.vertices, Shape::Labels, Role::Result, vertexNumbers(h.vertices.size()));
        if (!onScreen) return;
        PointsRecord names{"house_names", 2, {}, Shape::Labels, Role::Result};
        for (std::size_t i = 0; i < E.size(); ++i) {
            const auto s = project(E[i], d);
            names.points.push_back(s ? std::optional<Vec3>(Vec3{s->x, s->y, 0}) : std::nullopt);
        }
        names.texts = vertexNumbers(E.size());
        rec.points(std::move(names));
    }
};

// The house's X′, Y′ after C = T1·…·Tk, Z′ set aside: what the coordinates say before the eye faces
// the house (after T1 and T2 every vertex has Z′ < 0, behind it).
void planAfter(Run& r, const Mat4& C)
{
    std::vector<Vec2> plan;
    for (const Vec3& q : r.h.edgePoints(applyAll(r.h.vertices, C))) plan.push_back({q.x, q.y});
    r.rec.points("house_after", plan, Shape::Segments, Role::Result);
    PointsRecord eye{"eye_plan", 2, {Vec3{0, 0, 0}}, Shape::Markers, Role::Reference};
    eye.texts = {"E"};
    r.rec.points(std::move(eye));
    r.rec.options().frame = "plan";
    r.rec.options().fit = {};
}

// The picture with the coordinates after C, (d·X′/Z′, d·Y′/Z′), cut at the near plane.
std::vector<Vec2> pictureAfter(const Run& r, const Mat4& C)
{
    return projectSegments(r.h.edgePoints(applyAll(r.h.vertices, C)), r.d, r.eye.near());
}

// §2.2.3.1, fig 2.11: the eye on the Z axis at (0, 0, D), facing the origin: θ = −90°,
// φ = 0 make Xe = X, Ye = Y, Ze = D − Z. One vertex's ray shows the similar triangles, drawn
// on the canvas as fig 2.11 (c), (d) draw them: from the side, Ze across and Ye up.
void centralStep(Run& r)
{
    const Viewer c{-90, 0, r.D, r.d, r.S};
    const ViewingTransform v = c.v();
    const EyeFrame f = eyeFrame(v);
    const Vec3 P = r.h.vertices[9], Pe = apply(P, v.T);
    const auto s = project(Pe, r.d);
    r.rec.beginStep("central");
    r.rec.options().frame = "side";
    r.rec.options().fit = {};
    r.rec.scalar("ye", Pe.y, "ye = Y = " + formulaNumber(P.y));
    r.rec.scalar("ze", Pe.z, "ze = D \u2212 Z = " + formulaNumber(r.D) + " \u2212 " + formulaNumber(P.z));
    if (s) {
        r.rec.scalar("ys", s->y,
                     "ys = d \u00b7 ye / ze = " + formulaNumber(r.d) + " \u00b7 " + formulaNumber(Pe.y) + " / " +
                         formulaNumber(Pe.z));
        r.rec.scalar("ratio", s->y / r.d, "ys / d = ye / ze = " + formulaNumber(Pe.y) + " / " + formulaNumber(Pe.z));
    }
    eyeDecision(r.rec, Pe, 9);
    recordWorldAxes(r.rec, 5);
    recordWireframe(r.rec, "house", r.h, r.h.vertices, Role::Result, nullptr);
    record3(r.rec, "eye_position", {f.at}, Shape::Markers, Role::Reference, {"E"});
    record3(r.rec, "screen_plane", screenCorners(f, r.d, r.S), Shape::Polygon, Role::Reference);
    record3(r.rec, "ray", {f.at, P}, Shape::Segments, Role::Subject);
    // The side view: every edge at (Ze, Ye), the screen a line at Ze = d, and the two triangles.
    std::vector<Vec2> side;
    for (const Vec3& q : r.h.edgePoints(applyAll(r.h.vertices, v.T))) side.push_back({q.z, q.y});
    r.rec.points("side_house", side, Shape::Segments, Role::Reference);
    const std::array<Vec2, 2> screen = {Vec2{r.d, -r.S}, Vec2{r.d, r.S}};
    r.rec.points("side_screen", screen, Shape::Segments, Role::Reference);
    PointsRecord eyeAt{"side_eye", 2, {Vec3{0, 0, 0}}, Shape::Markers, Role::Reference};
    eyeAt.texts = {"E"};
    r.rec.points(std::move(eyeAt));
    if (s) {
        record3(r.rec, "ray_point", {P, worldOfScreenPoint(f, r.d, *s)}, Shape::Markers, Role::Subject,
                {"P", "P\u2032"});
        const std::array<Vec2, 3> large = {Vec2{0, 0}, Vec2{Pe.z, 0}, Vec2{Pe.z, Pe.y}};
        const std::array<Vec2, 3> small = {Vec2{0, 0}, Vec2{r.d, 0}, Vec2{r.d, s->y}};
        r.rec.points("triangle_large", large, Shape::Polygon, Role::Result);
        r.rec.points("triangle_small", small, Shape::Polygon, Role::Subject);
        PointsRecord pts{"side_points", 2, {Vec3{Pe.z, Pe.y, 0}, Vec3{r.d, s->y, 0}}, Shape::Markers, Role::Subject};
        pts.texts = {"P", "P\u2032"};
        r.rec.points(std::move(pts));
        PointsRecord legs{"side_legs", 2, {}, Shape::Labels, Role::Subject};
        const double below = -0.06 * std::max(Pe.z, 1.0);
        legs.points = {Vec3{r.d / 2, below, 0}, Vec3{r.d, s->y / 2, 0}, Vec3{(r.d + Pe.z) / 2, below, 0},
                       Vec3{Pe.z, Pe.y / 2, 0}};
        legs.texts = {"d", "ys", "ze", "ye"};
        r.rec.points(std::move(legs));
    }
}

// §2.2.3.2, figs 2.12, 2.13 (a)–(d): the axes move to the eye one matrix at a time.
void t1Step(Run& r)
{
    r.rec.beginStep("t1");
    r.rec.matrix("T1", r.v.T1, viewT1Symbolic());
    r.world();
    r.angles(true, true);
    record3(r.rec, "origin_move", {{0, 0, 0}, r.f.at}, Shape::Arrows, Role::Result);
    record3(r.rec, "origin_move_name", {{0.0, 0.0, 0.0}, r.f.at}, Shape::Labels, Role::Result, {"O", "O\u2032"});
    r.eyeAxes(r.v.T1, false);
    planAfter(r, r.v.T1);
}

void t2Step(Run& r)
{
    const Mat4 C = r.v.T1 * r.v.T2;
    r.rec.beginStep("t2");
    r.rec.matrix("T1", r.v.T1, viewT1Symbolic());
    r.rec.matrix("T2", r.v.T2, viewT2Symbolic());
    r.rec.product("T1\u00b7T2", C, {"T1", "T2"}, viewT12Symbolic());
    r.world();
    r.angles(true, false);
    r.axesBefore(r.v.T1);
    r.turn({0, 0, 1}, {1, 0, 0}, r.theta - 90, "\u03b8 \u2212 90\u00b0");
    r.eyeAxes(C, false, Role::Result);
    planAfter(r, C);
}

void t3Step(Run& r)
{
    const Mat4 B = r.v.T1 * r.v.T2, C = B * r.v.T3;
    r.rec.beginStep("t3");
    r.rec.matrix("T3", r.v.T3, viewT3Symbolic());
    r.rec.product("T1\u00b7T2\u00b7T3", C, {"T1", "T2", "T3"}, viewT123Symbolic());
    r.world();
    r.angles(false, true);
    r.axesBefore(B);
    const auto before = frameAxes(B);
    r.turn(before[0], before[1], 180 - r.phi, "180\u00b0 \u2212 \u03c6");
    r.eyeAxes(C, false, Role::Result);
    // Now the eye faces the house: the picture with X′ still to the left, a mirror image.
    recordScreenEdge(r.rec, r.S);
    r.rec.points("house_mirrored", pictureAfter(r, C), Shape::Segments, Role::Result);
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
    r.world();
    // The mirror of T4: the plane of Y′ and Z′ through the eye, in which X′ turns over.
    const auto before = frameAxes(r.v.T1 * r.v.T2 * r.v.T3);
    const double m = 0.6 * r.axisLength;
    record3(r.rec, "mirror_plane",
            {r.f.at + m * (before[1] + before[2]), r.f.at + m * (before[1] - before[2]),
             r.f.at - m * (before[1] + before[2]), r.f.at - m * (before[1] - before[2])},
            Shape::Polygon, Role::Subject); // T4 is this mirror: the step's boldest mark, as L04's mirrors are
    r.axesBefore(r.v.T1 * r.v.T2 * r.v.T3);
    r.eyeAxes(r.v.T, true);
    record3(r.rec, "screen_plane", screenCorners(r.f, r.d, r.S), Shape::Polygon, Role::Reference);
    recordScreenEdge(r.rec, r.S);
    r.rec.points("house_mirrored", pictureAfter(r, r.v.T1 * r.v.T2 * r.v.T3), Shape::Segments, Role::Ghost);
    r.rec.points("house", r.screenEdges(), Shape::Segments, Role::Result);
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
    r.scene(false);
    r.eyeAxes(r.v.T, true);
    r.vertexNames(true);
}

// The screen point (d·Xe/Ze, d·Ye/Ze) of every vertex, in the same order; none behind. In the
// world view each vertex's ray to the eye, and where the rays cross the screen: the picture on it.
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
    r.world(false);
    std::vector<Vec3> rays;
    for (std::size_t i = 0; i < r.E.size(); ++i)
        if (r.E[i].z > 0) rays.insert(rays.end(), {r.h.vertices[i], r.f.at});
    record3(r.rec, "rays", rays, Shape::Segments, Role::Ghost);
    record3(r.rec, "screen_plane", screenCorners(r.f, r.d, r.S), Shape::Polygon, Role::Reference);
    std::vector<Vec3> image;
    for (Vec2 q : r.screenEdges()) image.push_back(worldOfScreenPoint(r.f, r.d, q));
    record3(r.rec, "screen_image", image, Shape::Segments, Role::Subject);
    record3(r.rec, "house_names", r.h.vertices, Shape::Labels, Role::Result, vertexNumbers(r.h.vertices.size()));
    recordScreenEdge(r.rec, r.S);
    r.rec.points("house", r.screenEdges(), Shape::Segments, Role::Result);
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

// Fig 2.14 to pixels: the screen counted in dots, L = 320 of them from its centre to either side,
// so one unit of the screen is L/S dots and d is d·L/S dots (the thesis's d = 600); then
// [xs ys 1]·[[PCF, 0, 0], [0, −1, 0], [L, M, 1]] on a 640 × 480 screen, y down. The thesis's
// printed mapping is shown where it sends the centre.
void pixelsStep(Run& r)
{
    const double L = 320, M = 240, dots = r.d * L / r.S;
    r.rec.beginStep("pixels");
    r.rec.options().view = ViewKind::Plane;
    r.rec.options().frame = "pixels";
    r.rec.options().yDown = true;
    r.rec.options().fit = {"screen_640"};
    r.rec.scalar("L", L, "L = 640 / 2");
    r.rec.scalar("M", M, "M = 480 / 2");
    r.rec.scalar("d_dots", dots,
                 "d \u00b7 L / S = " + formulaNumber(r.d) + " \u00b7 320 / " + formulaNumber(r.S));
    const Mat3 P = pixelsFromScreen(L, M, r.pcf);
    r.rec.matrix("Ts", P, pixelsFromScreenSymbolic());
    const Vec2 printed = printedPixels({0, 0}, L, M, r.pcf), right = apply(Vec2{0, 0}, P);
    r.rec.decision("printed_pixels", {{"X", printed.x}, {"Y", printed.y}}, printed.y < 0 ? "off_screen" : "on_screen");
    r.rec.decision("right_pixels", {{"X", right.x}, {"Y", right.y}}, "centre");
    r.rec.points("screen_640", corners({0, 0, 640, 480}), Shape::Polygon, Role::Reference);
    PointsRecord centre{"screen_centre", 2, {Vec3{L, M, 0}}, Shape::Markers, Role::Reference};
    centre.texts = {"(L, M)"};
    r.rec.points(std::move(centre));
    // Screen points in dots: (d·L/S)·Xe/Ze, then the mapping.
    std::vector<Vec2> px;
    for (Vec2 q : r.screenEdges()) px.push_back(apply(Vec2{q.x * L / r.S, q.y * L / r.S}, P));
    r.rec.points("house_pixels", px, Shape::Segments, Role::Result);
    PointsRecord table{"vertex_pixels", 2, {}, Shape::Markers, Role::Subject};
    table.table = true;
    std::vector<double> answer;
    for (std::size_t i = 0; i < r.E.size(); ++i) {
        const auto s = project(r.E[i], dots);
        if (s) {
            const Vec2 q = apply(*s, P);
            table.points.emplace_back(Vec3{q.x, q.y, 0});
            answer.insert(answer.end(), {q.x, q.y});
        } else {
            table.points.emplace_back(std::nullopt);
        }
    }
    table.texts = vertexNumbers(r.E.size());
    r.rec.points(std::move(table));
    r.rec.answer("vertex_pixels", answer);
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
            {"theta", ParamKind::Angle, -360, 360, 20, 5}, {"phi", ParamKind::Angle, 0, 180, 70, 5},
            {"D", ParamKind::Real, 0.5, 100, 20, 0.5},     {"d", ParamKind::Real, 0.1, 50, 6, 0.1},
            {"S", ParamKind::Real, 0.1, 50, 2, 0.1},       {"PCF", ParamKind::Real, 0.25, 4, 1, 0.05},
        };
        return specs;
    }

    // Fig 2.14's example: d = 600 dots (d = 6 with one unit of the screen 100 dots, S = 3.2 for
    // L = 320), square dots on a 640 × 480 screen.
    std::vector<Preset> presets() const override { return {{"fig2_14", {{"d", 6}, {"S", 3.2}, {"PCF", 1}}}}; }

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
