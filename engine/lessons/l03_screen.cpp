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

// On a zoom step the window is the zoom window, Xzmin…Yzmax.
void scalars(Recorder& rec, const ViewportFromWindow& m, bool zoom = false)
{
    const std::string w = zoom ? "z" : "w";
    rec.scalar("S1", m.S1, "S1 = (Xvmax \u2212 Xvmin) / (X" + w + "max \u2212 X" + w + "min)");
    rec.scalar("S2", m.S2, "S2 = (Yvmax \u2212 Yvmin) / (Y" + w + "max \u2212 Y" + w + "min)");
}

void chain(Recorder& rec, const ViewportFromWindow& m, bool zoom = false)
{
    const std::string x = zoom ? "Xzmin" : "Xwmin", y = zoom ? "Yzmin" : "Ywmin";
    rec.matrix("Tw", m.Tw, translateSymbolic(kMinus + x, kMinus + y));
    rec.matrix("S", m.S, scaleSymbolic("S1", "S2"));
    rec.matrix("Tv", m.Tv, translateSymbolic("Xvmin", "Yvmin"));
    rec.product("W", m.W, {"Tw", "S", "Tv"},
                {"S1", "0", "0", "0", "S2", "0", "Xvmin \u2212 S1\u00b7" + x, "Yvmin \u2212 S2\u00b7" + y, "1"});
}

bool undistorted(const ViewportFromWindow& m)
{
    return std::abs(m.S1 - m.S2) <= 1e-12 * std::max(std::abs(m.S1), std::abs(m.S2));
}

void pictureStep(Run& r)
{
    r.rec.beginStep("picture");
    r.rec.options().frame = "world";
    r.rec.options().rubberBand = true;
    r.rec.points("picture", r.picture(), Shape::Segments, Role::Result);
    r.rec.points("window", corners(r.window), Shape::Polygon, Role::Subject);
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

// §2.1.4.2, one matrix at a time: window corner to the origin, scale, viewport corner.
void toOriginStep(Run& r, const ViewportFromWindow& m)
{
    r.rec.beginStep("to_origin");
    r.rec.options().frame = "world";
    r.rec.matrix("Tw", m.Tw, translateSymbolic(kMinus + "Xwmin", kMinus + "Ywmin"));
    r.rec.points("picture", r.picture(), Shape::Segments, Role::Ghost);
    r.rec.points("moved", applyAll(r.picture(), m.Tw), Shape::Segments, Role::Result);
    r.rec.points("window_moved", applyAll(std::span<const Vec2>(corners(r.window)), m.Tw), Shape::Polygon,
                 Role::Subject);
}

void scaleStep(Run& r, const ViewportFromWindow& m)
{
    const Mat3 TwS = m.Tw * m.S;
    r.rec.beginStep("scale");
    r.rec.options().frame = "device";
    scalars(r.rec, m);
    r.rec.matrix("Tw", m.Tw, translateSymbolic(kMinus + "Xwmin", kMinus + "Ywmin"));
    r.rec.matrix("S", m.S, scaleSymbolic("S1", "S2"));
    r.rec.points("scaled", applyAll(r.picture(), TwS), Shape::Segments, Role::Result);
    r.rec.points("window_scaled", applyAll(std::span<const Vec2>(corners(r.window)), TwS), Shape::Polygon,
                 Role::Subject);
}

void toViewportStep(Run& r, const ViewportFromWindow& m)
{
    r.rec.beginStep("to_viewport");
    r.rec.options().frame = "device";
    scalars(r.rec, m);
    chain(r.rec, m);
    r.rec.answer("W", m.W);
    r.rec.points("viewport", corners(r.viewport), Shape::Polygon, Role::Subject);
    r.rec.points("mapped", applyAll(r.picture(), m.W), Shape::Segments, Role::Result);
    r.rec.decision("aspect", {{"S1", m.S1}, {"S2", m.S2}}, undistorted(m) ? "undistorted" : "distorted");
}

// The same picture with one scale for both axes, s = min(S1, S2), centred, beside it.
void distortionStep(Run& r, const ViewportFromWindow& m)
{
    const Rect& v = r.viewport;
    const double gap = 0.08 * v.width();
    const Rect beside{v.xmax + gap, v.ymin, v.xmax + gap + v.width(), v.ymax};
    const Mat3 Wu = uniformViewportFromWindow(r.window, beside);
    r.rec.beginStep("distortion");
    r.rec.options().frame = "device_beside"; // two viewports side by side: fitted alone
    scalars(r.rec, m);
    r.rec.scalar("s", std::min(m.S1, m.S2), "s = min(S1, S2)");
    r.rec.product("W", m.W, {"Tw", "S", "Tv"});
    r.rec.product("Wu", Wu, {"Tw", "Su", "Tvu"});
    r.rec.points("viewport", corners(v), Shape::Polygon, Role::Reference);
    r.rec.points("mapped", applyAll(r.picture(), m.W), Shape::Segments, Role::Result);
    r.rec.points("viewport_beside", corners(beside), Shape::Polygon, Role::Reference);
    r.rec.points("mapped_uniform", applyAll(r.picture(), Wu), Shape::Segments, Role::Result);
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
    r.rec.product("Ws", WFO, {"W", "F", "O"});
    r.rec.answer("Ws", WFO);
    r.rec.points("screen", corners({0, 0, 640, 480}), Shape::Polygon, Role::Reference);
    r.rec.points("viewport_on_screen", applyAll(std::span<const Vec2>(corners(r.viewport)), F * O), Shape::Polygon,
                 Role::Subject);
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
}

// Zoom k: the zoom window to the viewport, and what falls outside clipped away (L02's code).
void zoomStep(Run& r, std::size_t k, const Rect& zoom)
{
    const auto z = viewportFromWindow(zoom, r.viewport);
    if (!z) return; // the scene reader and the rubber band let no such zoom window in
    r.rec.beginStep("zoom" + std::to_string(k + 1), "zoom", {{"level", std::to_string(k + 1)}});
    r.rec.options().frame = "zoom"; // every zoom fills the same viewport
    r.rec.options().rubberBand = true;
    scalars(r.rec, *z, true);
    chain(r.rec, *z, true);
    r.rec.answer("W", z->W);
    r.rec.points("viewport", corners(r.viewport), Shape::Polygon, Role::Reference);
    r.rec.points("zoomed", clipSegments(applyAll(r.picture(), z->W), r.viewport), Shape::Segments, Role::Result);
}

class ScreenLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L03"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"xwmin", ParamKind::Real, -50, 50, 0, 0.5},
            {"ywmin", ParamKind::Real, -50, 50, 0, 0.5},
            {"xwmax", ParamKind::Real, -50, 50, 10, 0.5},
            {"ywmax", ParamKind::Real, -50, 50, 8, 0.5},
            {"xvmin", ParamKind::Real, -2000, 2000, 40, 10},
            {"yvmin", ParamKind::Real, -2000, 2000, 40, 10},
            {"xvmax", ParamKind::Real, -2000, 2000, 600, 10},
            {"yvmax", ParamKind::Real, -2000, 2000, 440, 10},
            {"display", ParamKind::Choice, 0, 3, 0, 1, {"cga", "hercules", "digiimage", "square"}},
            {"L", ParamKind::Real, -2000, 2000, 0, 10},
            {"M", ParamKind::Real, -2000, 2000, 480, 10},
        };
        return specs;
    }

    std::vector<ParamOrder> orders() const override
    {
        return {{"xwmin", "xwmax"}, {"ywmin", "ywmax"}, {"xvmin", "xvmax"}, {"yvmin", "yvmax"}};
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"picture", "to_origin",  "scale",       "to_viewport", "distortion", "flip",
                "aspect",  "aspect_all", "zoom_select", "zoom",        "degenerate"};
    }

    Scene defaultScene() const override { return ZoomScene{{{4, 3, 10, 8}}}; }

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
        for (std::size_t k = 0; k < zooms.size(); ++k) zoomStep(r, k, zooms[k]);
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
        // A rectangle on zoom k is in viewport units: back to world units through zoom k's mapping.
        const std::size_t k = static_cast<std::size_t>(std::atoi(step.id.c_str() + 4));
        if (k < 1 || k > zs->zooms.size()) return std::nullopt;
        const Rect v{p.at("xvmin"), p.at("yvmin"), p.at("xvmax"), p.at("yvmax")};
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
