// L03 · To the screen (§2.1.4.2–2.1.4.4, fig 2.7): window → viewport as Tw · S · Tv, the
// distortion when S1 ≠ S2, the y flip and the origin at (L, M), the Screen Coordinate Factor
// of non-square dots, and zooming by shrinking the window.
#include "lessons/lessons.hpp"

#include "algorithms/clip.hpp"
#include "core/text.hpp"
#include "models/picture.hpp"
#include "transforms/transform2d.hpp"
#include "transforms/viewport.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace cg {

namespace {

const std::string kMinus = "\u2212";

// What every step of a run shares: the window, the viewport and the picture.
struct Run {
    Recorder& rec;
    const Params& p;
    Rect window, viewport;
    const std::vector<Vec2>& pic = housePicture();
    std::span<const Vec2> picture() const { return pic; }
};

std::vector<Vec2> outline(const Rect& r, const Mat3& m)
{
    return applyAll(std::span<const Vec2>(corners(r)), m);
}

// "(620 − 20) / (11 − (−1)) = 600 / 12": the substitution behind a scaling factor.
std::string substituted(double vmax, double vmin, double wmax, double wmin)
{
    return "(" + formulaNumber(vmax) + " \u2212 " + formulaTerm(vmin) + ") / (" + formulaNumber(wmax) + " \u2212 " +
           formulaTerm(wmin) + ") = " + formulaNumber(vmax - vmin) + " / " + formulaTerm(wmax - wmin);
}

// S1 and S2 with their numbers put in. On a zoom step the window is the zoom window, Xzmin…Yzmax.
void scalars(Recorder& rec, const ViewportFromWindow& m, const Rect& w, const Rect& v, bool zoom = false)
{
    const std::string z = zoom ? "z" : "w";
    rec.scalar("S1", m.S1,
               "S1 = (Xvmax \u2212 Xvmin) / (X" + z + "max \u2212 X" + z + "min) = " +
                   substituted(v.xmax, v.xmin, w.xmax, w.xmin));
    rec.scalar("S2", m.S2,
               "S2 = (Yvmax \u2212 Yvmin) / (Y" + z + "max \u2212 Y" + z + "min) = " +
                   substituted(v.ymax, v.ymin, w.ymax, w.ymin));
}

Symbolic windowToViewportSymbolic(const std::string& x, const std::string& y)
{
    return {"S1", "0", "0", "0", "S2", "0", "Xvmin \u2212 S1\u00b7" + x, "Yvmin \u2212 S2\u00b7" + y, "1"};
}

void chain(Recorder& rec, const ViewportFromWindow& m, bool zoom = false)
{
    const std::string x = zoom ? "Xzmin" : "Xwmin", y = zoom ? "Yzmin" : "Ywmin";
    rec.matrix("Tw", m.Tw, translateSymbolic(kMinus + x, kMinus + y));
    rec.matrix("S", m.S, scaleSymbolic("S1", "S2"));
    rec.matrix("Tv", m.Tv, translateSymbolic("Xvmin", "Yvmin"));
    rec.product("W", m.W, {"Tw", "S", "Tv"}, windowToViewportSymbolic(x, y));
}

bool undistorted(const ViewportFromWindow& m)
{
    return std::abs(m.S1 - m.S2) <= 1e-12 * std::max(std::abs(m.S1), std::abs(m.S2));
}

// The window's two corners, labelled with their coordinates.
void windowCorners(Run& r)
{
    const std::array<Vec2, 2> c = {{{r.window.xmin, r.window.ymin}, {r.window.xmax, r.window.ymax}}};
    r.rec.points("window_corners", c, Shape::Markers, Role::Reference);
}

void pictureStep(Run& r)
{
    r.rec.beginStep("picture");
    r.rec.options().frame = "world";
    r.rec.options().rubberBand = true;
    r.rec.points("picture", r.picture(), Shape::Segments, Role::Result);
    r.rec.points("window", corners(r.window), Shape::Polygon, Role::Subject);
    windowCorners(r);
}

// A window or viewport with no width or height (or less than hasExtent's): S1 or S2 is 0, a
// division by 0, or too large to carry the picture.
void degenerateStep(Run& r)
{
    r.rec.beginStep("degenerate");
    r.rec.options().frame = "world";
    r.rec.points("window", corners(r.window), Shape::Polygon, Role::Subject);
    r.rec.decision("window_extent",
                   {{"width", r.window.width()},
                    {"height", r.window.height()},
                    {"viewport_width", r.viewport.width()},
                    {"viewport_height", r.viewport.height()}},
                   "degenerate");
    r.rec.answer("window_extent", {r.window.width(), r.window.height(), r.viewport.width(), r.viewport.height()});
}

// §2.1.4.2, one matrix at a time: window corner to the origin, scale, viewport corner. Each step
// draws the stage before it as a ghost.
void toOriginStep(Run& r, const ViewportFromWindow& m)
{
    r.rec.beginStep("to_origin");
    r.rec.options().frame = "world";
    r.rec.matrix("Tw", m.Tw, translateSymbolic(kMinus + "Xwmin", kMinus + "Ywmin"));
    r.rec.points("picture", r.picture(), Shape::Segments, Role::Ghost);
    r.rec.points("window", corners(r.window), Shape::Polygon, Role::Ghost);
    r.rec.points("moved", applyAll(r.picture(), m.Tw), Shape::Segments, Role::Result);
    r.rec.points("window_moved", outline(r.window, m.Tw), Shape::Polygon, Role::Subject);
    const std::array<Vec2, 2> shift = {{{r.window.xmin, r.window.ymin}, {0, 0}}};
    r.rec.points("corner_to_origin", shift, Shape::Arrows, Role::Reference);
}

void scaleStep(Run& r, const ViewportFromWindow& m)
{
    const Mat3 TwS = m.Tw * m.S;
    const double w = r.window.width(), h = r.window.height();
    const Rect &win = r.window, &v = r.viewport;
    r.rec.beginStep("scale", "scale",
                    {{"S1_numbers", substituted(v.xmax, v.xmin, win.xmax, win.xmin)},
                     {"S2_numbers", substituted(v.ymax, v.ymin, win.ymax, win.ymin)}});
    r.rec.options().frame = "device";
    scalars(r.rec, m, r.window, r.viewport);
    r.rec.matrix("Tw", m.Tw, translateSymbolic(kMinus + "Xwmin", kMinus + "Ywmin"));
    r.rec.matrix("S", m.S, scaleSymbolic("S1", "S2"));
    r.rec.points("moved", applyAll(r.picture(), m.Tw), Shape::Segments, Role::Ghost);
    r.rec.points("window_moved", outline(r.window, m.Tw), Shape::Polygon, Role::Ghost);
    r.rec.points("scaled", applyAll(r.picture(), TwS), Shape::Segments, Role::Result);
    r.rec.points("window_scaled", outline(r.window, TwS), Shape::Polygon, Role::Subject);
    // The far corner (width, height) of the moved window goes to (S1·width, S2·height).
    const std::array<Vec2, 2> stretch = {{{w, h}, {m.S1 * w, m.S2 * h}}};
    r.rec.points("corner_scaled", stretch, Shape::Arrows, Role::Reference);
    PointsRecord sizes{"scaled_sizes", 2, {}, Shape::Labels, Role::Reference};
    sizes.points = {Vec3{m.S1 * w / 2, 0, 0}, Vec3{0, m.S2 * h / 2, 0}};
    sizes.texts = {"S1\u00b7(Xwmax \u2212 Xwmin) = " + formulaNumber(m.S1) + "\u00b7" + formulaTerm(w) + " = " +
                       formulaNumber(m.S1 * w),
                   "S2\u00b7(Ywmax \u2212 Ywmin) = " + formulaNumber(m.S2) + "\u00b7" + formulaTerm(h) + " = " +
                       formulaNumber(m.S2 * h)};
    r.rec.points(std::move(sizes));
}

void toViewportStep(Run& r, const ViewportFromWindow& m)
{
    const Mat3 TwS = m.Tw * m.S;
    r.rec.beginStep("to_viewport");
    r.rec.options().frame = "device";
    scalars(r.rec, m, r.window, r.viewport);
    chain(r.rec, m);
    r.rec.answer("W", m.W);
    r.rec.points("scaled", applyAll(r.picture(), TwS), Shape::Segments, Role::Ghost);
    r.rec.points("window_scaled", outline(r.window, TwS), Shape::Polygon, Role::Ghost);
    r.rec.points("viewport", corners(r.viewport), Shape::Polygon, Role::Subject);
    r.rec.points("mapped", applyAll(r.picture(), m.W), Shape::Segments, Role::Result);
    const std::array<Vec2, 2> shift = {{{0, 0}, {r.viewport.xmin, r.viewport.ymin}}};
    r.rec.points("origin_to_corner", shift, Shape::Arrows, Role::Reference);
    r.rec.decision("aspect", {{"S1", m.S1}, {"S2", m.S2}}, undistorted(m) ? "undistorted" : "distorted");
}

// The sun's size after a mapping: 2·S1 across and 2·S2 tall, written above it.
void sunSize(PointsRecord& labels, const Mat3& m, const std::string& sx, double x, const std::string& sy, double y)
{
    const Vec2 top = apply(sunCentre() + Vec2{0, sunRadius()}, m);
    labels.points.emplace_back(Vec3{top.x, top.y, 0});
    labels.texts.push_back("2\u00b7" + sx + " \u00d7 2\u00b7" + sy + " = " + formulaNumber(2 * sunRadius() * x) +
                           " \u00d7 " + formulaNumber(2 * sunRadius() * y));
}

// The same picture with one scale for both axes, s = min(S1, S2), centred in the same viewport,
// over the distorted picture of the step before.
void distortionStep(Run& r, const ViewportFromWindow& m)
{
    const Rect& v = r.viewport;
    const UniformViewportFromWindow u = uniformViewportFromWindow(r.window, v);
    r.rec.beginStep("distortion");
    r.rec.options().frame = "device";
    scalars(r.rec, m, r.window, v);
    r.rec.scalar("s", u.s, "s = min(S1, S2)");
    r.rec.scalar("Xc", u.corner.x,
                 "Xc = Xvmin + (Xvmax \u2212 Xvmin \u2212 s\u00b7(Xwmax \u2212 Xwmin)) / 2 = " + formulaNumber(v.xmin) +
                     " + (" + formulaNumber(v.width()) + " \u2212 " + formulaTerm(u.s) + "\u00b7" +
                     formulaTerm(r.window.width()) + ") / 2");
    r.rec.scalar("Yc", u.corner.y,
                 "Yc = Yvmin + (Yvmax \u2212 Yvmin \u2212 s\u00b7(Ywmax \u2212 Ywmin)) / 2 = " + formulaNumber(v.ymin) +
                     " + (" + formulaNumber(v.height()) + " \u2212 " + formulaTerm(u.s) + "\u00b7" +
                     formulaTerm(r.window.height()) + ") / 2");
    r.rec.product("W", m.W, {"Tw", "S", "Tv"}, windowToViewportSymbolic("Xwmin", "Ywmin"));
    r.rec.matrix("Su", u.Su, scaleSymbolic("s", "s"));
    r.rec.matrix("Tvu", u.Tvu, translateSymbolic("Xc", "Yc"));
    r.rec.product("Wu", u.Wu, {"Tw", "Su", "Tvu"},
                  {"s", "0", "0", "0", "s", "0", "Xc \u2212 s\u00b7Xwmin", "Yc \u2212 s\u00b7Ywmin", "1"});
    r.rec.answer("Wu", u.Wu);
    r.rec.points("viewport", corners(v), Shape::Polygon, Role::Reference);
    r.rec.points("mapped", applyAll(r.picture(), m.W), Shape::Segments, Role::Ghost);
    r.rec.points("mapped_uniform", applyAll(r.picture(), u.Wu), Shape::Segments, Role::Result);
    PointsRecord suns{"sun_sizes", 2, {}, Shape::Labels, Role::Reference};
    sunSize(suns, m.W, "S1", m.S1, "S2", m.S2);
    sunSize(suns, u.Wu, "s", u.s, "s", u.s);
    r.rec.points(std::move(suns));
    r.rec.decision("aspect", {{"S1", m.S1}, {"S2", m.S2}}, undistorted(m) ? "undistorted" : "distorted");
}

// §2.1.4.3: the IBM PC counts y downwards from the top left: flip, then move the origin.
void flipStep(Run& r, const ViewportFromWindow& m)
{
    const double L = r.p.at("L"), M = r.p.at("M");
    const Mat3 F = flipY(), O = translate(L, M), WFO = m.W * F * O;
    r.rec.beginStep("flip");
    r.rec.options().frame = "screen";
    r.rec.options().yDown = true;
    r.rec.matrix("F", F, scaleSymbolic("1", kMinus + "1"));
    r.rec.matrix("O", O, translateSymbolic("L", "M"));
    r.rec.product("Ws", WFO, {"W", "F", "O"},
                  {"S1", "0", "0", "0", kMinus + "S2", "0", "Xvmin \u2212 S1\u00b7Xwmin + L",
                   "M \u2212 Yvmin + S2\u00b7Ywmin", "1"});
    r.rec.answer("Ws", WFO);
    r.rec.points("screen", corners({0, 0, 640, 480}), Shape::Polygon, Role::Reference);
    // The step before, (xv, yv) taken for screen dots as they are: upside down.
    r.rec.points("mapped", applyAll(r.picture(), m.W), Shape::Segments, Role::Ghost);
    r.rec.points("viewport_on_screen", outline(r.viewport, F * O), Shape::Polygon, Role::Subject);
    r.rec.points("on_screen", applyAll(r.picture(), WFO), Shape::Segments, Role::Result);
    const std::array<Vec2, 1> origin = {{{L, M}}};
    r.rec.points("viewport_origin", origin, Shape::Markers, Role::Subject);
}

// Dots that are not square: the factor SCF on x makes a circle come out round.
void aspectStep(Run& r)
{
    const Display& d = displays().at(static_cast<std::size_t>(r.p.at("display")));
    const double unit = 1000.0 / d.height, scf = screenCoordinateFactor(d);
    r.rec.beginStep("aspect");
    r.rec.options().frame = "physical";
    r.rec.scalar("dot_width", d.width / d.dotsAcross, "H / Nh");
    r.rec.scalar("dot_height", d.height / d.dotsDown, "V / Nv");
    r.rec.scalar("SCF", scf, "SCF = (V / Nv) / (H / Nh)");
    r.rec.points("screen", corners({0, 0, d.width * unit, d.height * unit}), Shape::Polygon, Role::Reference);
    // Closed outlines without a first vertex: a circle has none to follow.
    const auto plain = circleOnDisplay(d, 1, {0, 0}, unit), fixed = circleOnDisplay(d, scf, {0, 0}, unit);
    r.rec.points("circle_plain", plain, Shape::Polygons, Role::Ghost, static_cast<int>(plain.size()));
    r.rec.points("circle_scf", fixed, Shape::Polygons, Role::Result, static_cast<int>(fixed.size()));
    r.rec.decision("square_dots", {{"display", d.id}, {"SCF", scf}},
                   std::abs(scf - 1) < 1e-12 ? "square"
                   : scf > 1                 ? "tall"
                                             : "wide");
}

// The four displays side by side, each 1000 units tall, with both circles.
void aspectAllStep(Run& r)
{
    r.rec.beginStep("aspect_all");
    r.rec.options().frame = "physical_all";
    std::vector<Vec2> plain, fixed, screens;
    PointsRecord names{"display_names", 2, {}, Shape::Labels, Role::Reference};
    for (std::size_t i = 0; i < displays().size(); ++i) {
        const Display& e = displays()[i];
        // Two rows with room between them for the lower row's names.
        const Vec2 at{i % 2 == 0 ? 0.0 : 1900.0, i < 2 ? 1400.0 : 0.0};
        const double unit = 1000.0 / e.height;
        for (Vec2 c : corners({at.x, at.y, at.x + e.width * unit, at.y + e.height * unit})) screens.push_back(c);
        const auto p = circleOnDisplay(e, 1, at, unit), f = circleOnDisplay(e, screenCoordinateFactor(e), at, unit);
        plain.insert(plain.end(), p.begin(), p.end());
        fixed.insert(fixed.end(), f.begin(), f.end());
        names.points.emplace_back(Vec3{at.x + e.width * unit / 2, at.y + 1070, 0}); // centred above
        // Short enough to stay over its own screen; the dots are in the text's table.
        names.texts.push_back("{display." + e.id + "}   SCF = " + formulaNumber(screenCoordinateFactor(e)));
    }
    r.rec.points("screens", screens, Shape::Polygons, Role::Reference, 4);
    // Each circle one closed outline (72 points), so that a dashed one reads as dashed.
    r.rec.points("circle_plain", plain, Shape::Polygons, Role::Ghost, 72);
    r.rec.points("circle_scf", fixed, Shape::Polygons, Role::Result, 72);
    r.rec.points(std::move(names));
}

// §2.1.4.4, fig 2.7: zoom by shrinking the window and mapping it to the whole viewport.
void zoomSelectStep(Run& r, const std::vector<Rect>& zooms)
{
    r.rec.beginStep("zoom_select");
    r.rec.options().frame = "world";
    r.rec.options().rubberBand = true;
    r.rec.points("picture", r.picture(), Shape::Segments, Role::Result);
    r.rec.points("window", corners(r.window), Shape::Polygon, Role::Reference);
    std::vector<Vec2> zoomCorners;
    for (const Rect& z : zooms)
        for (Vec2 c : corners(z)) zoomCorners.push_back(c);
    r.rec.points("zoom_windows", zoomCorners, Shape::Polygons, Role::Subject, 4);
    // How much the first zoom enlarges: the window's extent over the zoom window's, per axis.
    if (zooms.empty() || !hasExtent(zooms.front())) return;
    const Rect& z = zooms.front();
    r.rec.scalar("zoom_x", r.window.width() / z.width(),
                 "(Xwmax \u2212 Xwmin) / (Xzmax \u2212 Xzmin) = " + formulaNumber(r.window.width()) + " / " +
                     formulaTerm(z.width()));
    r.rec.scalar("zoom_y", r.window.height() / z.height(),
                 "(Ywmax \u2212 Ywmin) / (Yzmax \u2212 Yzmin) = " + formulaNumber(r.window.height()) + " / " +
                     formulaTerm(z.height()));
}

// Fig 2.7's "before", drawn left of the viewport in a box of its size: the view the zoom window
// was chosen on.
Rect beforeBox(const Rect& v)
{
    const double gap = 0.12 * v.width();
    return {v.xmin - gap - v.width(), v.ymin, v.xmin - gap, v.ymax};
}

// Zoom k: before, the view it was chosen on (the window, or zoom k − 1) with the zoom window on
// it; after, the zoom window to the viewport, and what falls outside clipped away (L02's code).
void zoomStep(Run& r, std::size_t k, const Rect& zoom, const Rect& previous)
{
    const auto z = viewportFromWindow(zoom, r.viewport);
    const Rect before = beforeBox(r.viewport);
    const auto b = viewportFromWindow(previous, before);
    if (!z || !b) return; // the scene reader and the rubber band let no such zoom window in
    const Rect& v = r.viewport;
    r.rec.beginStep("zoom" + std::to_string(k + 1), "zoom",
                    {{"level", std::to_string(k + 1)},
                     {"S1_numbers", substituted(v.xmax, v.xmin, zoom.xmax, zoom.xmin)},
                     {"S2_numbers", substituted(v.ymax, v.ymin, zoom.ymax, zoom.ymin)}});
    r.rec.options().frame = "zoom"; // every zoom fills the same viewport
    r.rec.options().rubberBand = true;
    scalars(r.rec, *z, zoom, r.viewport, true);
    chain(r.rec, *z, true);
    r.rec.answer("W", z->W);
    r.rec.points("viewport", corners(r.viewport), Shape::Polygon, Role::Reference);
    r.rec.points("zoomed", clipSegments(applyAll(r.picture(), z->W), r.viewport), Shape::Segments, Role::Result);
    r.rec.points("zoom_before_box", corners(before), Shape::Polygon, Role::Reference);
    r.rec.points("zoom_before", clipSegments(applyAll(r.picture(), b->W), before), Shape::Segments, Role::Ghost);
    const auto chosen = outline(zoom, b->W);
    r.rec.points("zoom_window", chosen, Shape::Polygon, Role::Subject);
    // Corner to corner: the zoom window's left edge becomes the viewport's.
    const std::array<Vec2, 4> arrows = {{chosen[0], {r.viewport.xmin, r.viewport.ymin}, chosen[3],
                                         {r.viewport.xmin, r.viewport.ymax}}};
    r.rec.points("zoom_arrows", arrows, Shape::Arrows, Role::Reference);
}

// The zoom window of level 1 as the parameters give it.
Rect typedZoom(const Params& p) { return {p.at("xzmin"), p.at("yzmin"), p.at("xzmax"), p.at("yzmax")}; }

const std::array<const char*, 4> kZoomParams = {"xzmin", "yzmin", "xzmax", "yzmax"};

class ScreenLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L03"; }

    // The default window is away from the origin (Tw is no identity) and distorts (S1 = 50,
    // S2 = 40); the zoom window shares none of its edges and has the viewport's 3 : 2, so the
    // zoom is round where the whole picture is not.
    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"xwmin", ParamKind::Real, -50, 50, -1, 0.5},
            {"ywmin", ParamKind::Real, -50, 50, -1, 0.5},
            {"xwmax", ParamKind::Real, -50, 50, 11, 0.5},
            {"ywmax", ParamKind::Real, -50, 50, 9, 0.5},
            {"xvmin", ParamKind::Real, -2000, 2000, 20, 10},
            {"yvmin", ParamKind::Real, -2000, 2000, 40, 10},
            {"xvmax", ParamKind::Real, -2000, 2000, 620, 10},
            {"yvmax", ParamKind::Real, -2000, 2000, 440, 10},
            {"display", ParamKind::Choice, 0, 3, 0, 1, {"cga", "hercules", "digiimage", "square"}},
            {"L", ParamKind::Real, -2000, 2000, 0, 10},
            {"M", ParamKind::Real, -2000, 2000, 480, 10},
            // The first zoom window, typed in (the rubber band sets it too).
            {"xzmin", ParamKind::Real, -50, 50, 4, 0.5},
            {"yzmin", ParamKind::Real, -50, 50, 3.5, 0.5},
            {"xzmax", ParamKind::Real, -50, 50, 10, 0.5},
            {"yzmax", ParamKind::Real, -50, 50, 7.5, 0.5},
        };
        return specs;
    }

    std::vector<ParamOrder> orders() const override
    {
        return {{"xwmin", "xwmax"}, {"ywmin", "ywmax"}, {"xvmin", "xvmax"},
                {"yvmin", "yvmax"}, {"xzmin", "xzmax"}, {"yzmin", "yzmax"}};
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"picture", "to_origin",  "scale",       "to_viewport", "distortion", "flip",
                "aspect",  "aspect_all", "zoom_select", "zoom",        "degenerate"};
    }

    Scene defaultScene() const override { return ZoomScene{{typedZoom(defaults())}}; }

    // The parameters mirror the first zoom window, when it is one they can hold.
    Params sceneParams(const Scene& scene) const override
    {
        Params out = sceneView(scene);
        const auto* zs = std::get_if<ZoomScene>(&scene);
        if (!zs || zs->zooms.empty()) return out;
        const Rect& z = zs->zooms.front();
        const std::array<double, 4> v = {z.xmin, z.ymin, z.xmax, z.ymax};
        for (std::size_t i = 0; i < v.size(); ++i)
            if (check(kZoomParams[i], v[i]) != ParamProblem::None) return out;
        for (std::size_t i = 0; i < v.size(); ++i) out[kZoomParams[i]] = v[i];
        return out;
    }

    // A zoom window typed in is the first and only one: the deeper zooms were chosen on another.
    void followParams(Scene& scene, const Params& before, const Params& after) const override
    {
        auto* zs = std::get_if<ZoomScene>(&scene);
        if (!zs || typedZoom(withDefaults(before)) == typedZoom(withDefaults(after))) return;
        zs->zooms = {typedZoom(withDefaults(after))};
    }

    void run(const Params& p, const Scene& scene, Recorder& rec) const override
    {
        Run r{rec,
              p,
              {p.at("xwmin"), p.at("ywmin"), p.at("xwmax"), p.at("ywmax")},
              {p.at("xvmin"), p.at("yvmin"), p.at("xvmax"), p.at("yvmax")}};
        pictureStep(r);
        const auto m = viewportFromWindow(r.window, r.viewport);
        if (!m) {
            degenerateStep(r);
            return;
        }
        toOriginStep(r, *m);
        scaleStep(r, *m);
        toViewportStep(r, *m);
        distortionStep(r, *m);
        flipStep(r, *m);
        aspectStep(r);
        aspectAllStep(r);
        const auto* zs = std::get_if<ZoomScene>(&scene);
        const std::vector<Rect> zooms = zs ? zs->zooms : std::vector<Rect>{};
        zoomSelectStep(r, zooms);
        for (std::size_t k = 0; k < zooms.size(); ++k) zoomStep(r, k, zooms[k], k == 0 ? r.window : zooms[k - 1]);
    }

    std::optional<std::string> rubberBand(Scene& scene, const Params& p, const Step& step, const Rect& r) const override
    {
        auto* zs = std::get_if<ZoomScene>(&scene);
        // What a scene file may not hold, a drag may not make (SceneLimits).
        const auto allowed = [](const Rect& z) {
            return hasExtent(z) && withinCoordinateLimit(z.xmin) && withinCoordinateLimit(z.ymin) &&
                   withinCoordinateLimit(z.xmax) && withinCoordinateLimit(z.ymax);
        };
        if (!zs || !allowed(r)) return std::nullopt;
        if (step.kind == "picture" || step.kind == "zoom_select") {
            zs->zooms = {r};
            return "zoom1";
        }
        if (step.kind != "zoom") return std::nullopt;
        const std::size_t k = static_cast<std::size_t>(std::atoi(step.id.c_str() + 4));
        if (k < 1 || k > zs->zooms.size()) return std::nullopt;
        const Rect v{p.at("xvmin"), p.at("yvmin"), p.at("xvmax"), p.at("yvmax")};
        const Rect before = beforeBox(v);
        if (r.xmax <= before.xmax) {
            // Drawn on the "before" box: zoom k chosen again, on the view it was chosen on.
            const Rect previous = k == 1 ? Rect{p.at("xwmin"), p.at("ywmin"), p.at("xwmax"), p.at("ywmax")}
                                         : zs->zooms[k - 2];
            const auto inWorld = windowFromViewportRect(previous, before, r);
            if (!inWorld || !allowed(*inWorld)) return std::nullopt;
            zs->zooms.resize(k - 1);
            zs->zooms.push_back(*inWorld);
            return "zoom" + std::to_string(k);
        }
        // A rectangle on zoom k's viewport is in viewport units: back to world units through
        // zoom k's mapping.
        const auto inWorld = windowFromViewportRect(zs->zooms[k - 1], v, r);
        if (!inWorld || !allowed(*inWorld) || k >= SceneLimits::maxZooms) return std::nullopt;
        zs->zooms.resize(k);
        zs->zooms.push_back(*inWorld);
        return "zoom" + std::to_string(k + 1);
    }
};

} // namespace

const LessonProgram& screenLesson()
{
    static const ScreenLesson lesson;
    return lesson;
}

} // namespace cg
