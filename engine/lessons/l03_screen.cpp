// L03 · To the screen (§2.1.4.2–2.1.4.4, fig 2.7): window → viewport as Tw · S · Tv, the
// distortion when S1 ≠ S2, the y flip and the origin at (L, M), the Screen Coordinate Factor
// of non-square dots, and zooming by shrinking the window.
#include "lessons/lessons.hpp"
#include "core/text.hpp"

#include "core/angles.hpp"
#include "algorithms/clip.hpp"
#include "transforms/transform2d.hpp"
#include "transforms/viewport.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace cg {

namespace {

const std::string kMinus = "\u2212";

// The picture in world units: a house with its door on the left and chimney on the right, and
// a round sun, so that a stretched mapping shows at once. As edges, ready for clipping.
std::vector<Vec2> picture()
{
    std::vector<Vec2> e;
    auto polygon = [&e](std::initializer_list<Vec2> pts) {
        const std::vector<Vec2> v(pts);
        for (std::size_t i = 0; i < v.size(); ++i) {
            e.push_back(v[i]);
            e.push_back(v[(i + 1) % v.size()]);
        }
    };
    polygon({{1, 1}, {6, 1}, {6, 4}, {1, 4}});           // walls
    polygon({{0.5, 4}, {3.5, 6.5}, {6.5, 4}});           // roof
    polygon({{1.8, 1}, {3, 1}, {3, 3}, {1.8, 3}});       // door
    polygon({{4, 2}, {5.2, 2}, {5.2, 3.2}, {4, 3.2}});   // window of the house
    polygon({{5, 5.6}, {5.6, 5.6}, {5.6, 6.6}, {5, 6.6}}); // chimney (through the roof line)
    const int n = 36;
    for (int i = 0; i < n; ++i) {                        // the sun, radius 1 about (8.2, 6.4)
        const double a = 2 * pi * i / n, b = 2 * pi * (i + 1) / n;
        e.push_back({8.2 + std::cos(a), 6.4 + std::sin(a)});
        e.push_back({8.2 + std::cos(b), 6.4 + std::sin(b)});
    }
    return e;
}

// A circle of `r` dots about the screen's centre, drawn in physical units (dots × dot size),
// with x multiplied by `factor`: 1 draws what the program thinks is a circle, SCF a circle.
std::vector<Vec2> circleOnScreen(const Display& d, double factor, Vec2 offset, double unit)
{
    const double dotW = unit * d.width / d.dotsAcross, dotH = unit * d.height / d.dotsDown;
    const double r = 0.32 * d.dotsDown, cx = d.dotsAcross / 2.0, cy = d.dotsDown / 2.0;
    std::vector<Vec2> pts;
    for (int i = 0; i < 72; ++i) {
        const double a = 2 * pi * i / 72;
        pts.push_back({offset.x + (cx + factor * r * std::cos(a)) * dotW, offset.y + (cy + r * std::sin(a)) * dotH});
    }
    return pts;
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
        return {"picture", "to_origin", "scale",       "to_viewport", "distortion", "flip",
                "aspect",  "aspect_all", "zoom_select", "zoom",        "degenerate"};
    }

    Scene defaultScene() const override { return ZoomScene{{{4, 3, 10, 8}}}; }

    void run(const Params& p, const Scene& scene, Recorder& rec) const override
    {
        const Rect window{p.at("xwmin"), p.at("ywmin"), p.at("xwmax"), p.at("ywmax")};
        const Rect viewport{p.at("xvmin"), p.at("yvmin"), p.at("xvmax"), p.at("yvmax")};
        const auto pic = picture();
        const auto* zs = std::get_if<ZoomScene>(&scene);

        rec.beginStep("picture");
        rec.options().frame = "world";
        rec.options().rubberBand = true;
        rec.points("picture", pic, Shape::Segments, Emphasis::Result);
        rec.points("window", corners(window), Shape::Polygon, Emphasis::Highlight);

        const auto m = windowToViewport(window, viewport);
        if (!m || !(viewport.width() > 0) || !(viewport.height() > 0)) {
            // A window or viewport with no width or height: S1 or S2 is 0 or a division by 0.
            rec.beginStep("degenerate");
            rec.options().frame = "world";
            rec.points("window", corners(window), Shape::Polygon, Emphasis::Highlight);
            rec.decision("window_extent",
                         {{"width", window.width()}, {"height", window.height()},
                          {"viewport_width", viewport.width()}, {"viewport_height", viewport.height()}},
                         "degenerate");
            return;
        }

        // §2.1.4.2, one matrix at a time: window corner to the origin, scale, viewport corner.
        rec.beginStep("to_origin");
        rec.options().frame = "world";
        rec.matrix("Tw", m->Tw, translateSymbolic(kMinus + "Xwmin", kMinus + "Ywmin"));
        rec.points("picture", pic, Shape::Segments, Emphasis::Reference);
        rec.points("moved", applyAll(std::span<const Vec2>(pic), m->Tw), Shape::Segments, Emphasis::Result);
        rec.points("window_moved", applyAll(std::span<const Vec2>(corners(window)), m->Tw), Shape::Polygon, Emphasis::Highlight);

        const Mat3 TwS = m->Tw * m->S;
        rec.beginStep("scale");
        rec.options().frame = "device";
        scalars(rec, *m);
        rec.matrix("Tw", m->Tw, translateSymbolic(kMinus + "Xwmin", kMinus + "Ywmin"));
        rec.matrix("S", m->S, scaleSymbolic("S1", "S2"));
        rec.points("scaled", applyAll(std::span<const Vec2>(pic), TwS), Shape::Segments, Emphasis::Result);
        rec.points("window_scaled", applyAll(std::span<const Vec2>(corners(window)), TwS), Shape::Polygon, Emphasis::Highlight);

        rec.beginStep("to_viewport");
        rec.options().frame = "device";
        scalars(rec, *m);
        chain(rec, *m);
        rec.points("viewport", corners(viewport), Shape::Polygon, Emphasis::Highlight);
        rec.points("mapped", applyAll(std::span<const Vec2>(pic), m->W), Shape::Segments, Emphasis::Result);
        const bool same = std::abs(m->S1 - m->S2) <= 1e-12 * std::max(std::abs(m->S1), std::abs(m->S2));
        rec.decision("aspect", {{"S1", m->S1}, {"S2", m->S2}}, same ? "undistorted" : "distorted");

        // The same picture with one scale for both axes, s = min(S1, S2), centred, beside it.
        const double s = std::min(m->S1, m->S2);
        const double gap = 0.08 * viewport.width();
        const Rect beside{viewport.xmax + gap, viewport.ymin, viewport.xmax + gap + viewport.width(), viewport.ymax};
        const double padX = (beside.width() - s * window.width()) / 2, padY = (beside.height() - s * window.height()) / 2;
        const Mat3 Wu = translate(-window.xmin, -window.ymin) * scale(s, s) * translate(beside.xmin + padX, beside.ymin + padY);
        rec.beginStep("distortion");
        rec.options().frame = "device";
        scalars(rec, *m);
        rec.scalar("s", s, "s = min(S1, S2)");
        rec.product("W", m->W, {"Tw", "S", "Tv"});
        rec.product("Wu", Wu, {"Tw", "Su", "Tvu"});
        rec.points("viewport", corners(viewport), Shape::Polygon, Emphasis::Reference);
        rec.points("mapped", applyAll(std::span<const Vec2>(pic), m->W), Shape::Segments, Emphasis::Result);
        rec.points("viewport_beside", corners(beside), Shape::Polygon, Emphasis::Reference);
        rec.points("mapped_uniform", applyAll(std::span<const Vec2>(pic), Wu), Shape::Segments, Emphasis::Result);
        rec.decision("aspect", {{"S1", m->S1}, {"S2", m->S2}}, same ? "undistorted" : "distorted");

        // §2.1.4.3: the IBM PC counts y downwards from the top left: flip, then move the origin.
        const double L = p.at("L"), M = p.at("M");
        const Mat3 F = flipY(), O = translate(L, M), WFO = m->W * F * O;
        rec.beginStep("flip");
        rec.options().frame = "screen";
        rec.options().yDown = true;
        rec.matrix("F", F, scaleSymbolic("1", kMinus + "1"));
        rec.matrix("O", O, translateSymbolic("L", "M"));
        rec.product("Ws", WFO, {"W", "F", "O"});
        rec.points("screen", corners({0, 0, 640, 480}), Shape::Polygon, Emphasis::Reference);
        rec.points("viewport_on_screen", applyAll(std::span<const Vec2>(corners(viewport)), F * O), Shape::Polygon, Emphasis::Highlight);
        rec.points("on_screen", applyAll(std::span<const Vec2>(pic), WFO), Shape::Segments, Emphasis::Result);
        const std::array<Vec2, 1> origin = {{{L, M}}};
        rec.points("viewport_origin", origin, Shape::Markers, Emphasis::Highlight);

        // Dots that are not square: the factor SCF on x makes a circle come out round.
        const int di = static_cast<int>(p.at("display"));
        const Display& d = displays().at(static_cast<std::size_t>(di));
        rec.beginStep("aspect");
        rec.options().frame = "physical";
        aspect(rec, d, {0, 0});

        rec.beginStep("aspect_all");
        rec.options().frame = "physical_all";
        std::vector<Vec2> plain, fixed, screens;
        PointsRecord names{"display_names", 2, {}, Shape::Labels, Emphasis::Reference};
        for (std::size_t i = 0; i < displays().size(); ++i) {
            const Display& e = displays()[i];
            const Vec2 at{i % 2 == 0 ? 0.0 : 1900.0, i < 2 ? 1150.0 : 0.0};
            const double unit = 1000.0 / e.height; // every screen 1000 units tall
            for (Vec2 c : corners({at.x, at.y, at.x + e.width * unit, at.y + e.height * unit})) screens.push_back(c);
            appendClosed(plain, circleOnScreen(e, 1, at, unit));
            appendClosed(fixed, circleOnScreen(e, screenCoordinateFactor(e), at, unit));
            names.points.emplace_back(Vec3{at.x + e.width * unit / 2, at.y + 1070, 0}); // centred above
            names.texts.push_back(e.id + "  " + std::to_string(e.dotsAcross) + "\u00d7" + std::to_string(e.dotsDown) +
                                  "   SCF = " + formulaNumber(screenCoordinateFactor(e)));
        }
        rec.points("screens", screens, Shape::Polygons, Emphasis::Reference, 4);
        rec.points("circle_plain", plain, Shape::Segments, Emphasis::Intermediate);
        rec.points("circle_scf", fixed, Shape::Segments, Emphasis::Result);
        rec.points(std::move(names));

        // §2.1.4.4, fig 2.7: zoom by shrinking the window and mapping it to the whole viewport.
        const std::vector<Rect> zooms = zs ? zs->zooms : std::vector<Rect>{};
        rec.beginStep("zoom_select");
        rec.options().frame = "world";
        rec.options().rubberBand = true;
        rec.points("picture", pic, Shape::Segments, Emphasis::Result);
        rec.points("window", corners(window), Shape::Polygon, Emphasis::Highlight);
        std::vector<Vec2> zoomCorners;
        for (const Rect& z : zooms)
            for (Vec2 c : corners(z)) zoomCorners.push_back(c);
        rec.points("zoom_windows", zoomCorners, Shape::Polygons, Emphasis::Intermediate, 4);

        for (std::size_t k = 0; k < zooms.size(); ++k) {
            const auto z = windowToViewport(zooms[k], viewport);
            if (!z) continue;
            rec.beginStep("zoom" + std::to_string(k + 1), "zoom", {{"level", std::to_string(k + 1)}});
            rec.options().frame = "device";
            rec.options().rubberBand = true;
            scalars(rec, *z, true);
            chain(rec, *z, zooms[k]);
            rec.points("viewport", corners(viewport), Shape::Polygon, Emphasis::Highlight);
            // What falls outside the viewport is clipped away, segment by segment (L02).
            const auto mapped = applyAll(std::span<const Vec2>(pic), z->W);
            std::vector<Vec2> kept;
            for (std::size_t i = 0; i + 1 < mapped.size(); i += 2) {
                const ClipResult c = clipSegment(mapped[i], mapped[i + 1], viewport);
                if (c.visible) {
                    kept.push_back(c.a);
                    kept.push_back(c.b);
                }
            }
            rec.points("zoomed", kept, Shape::Segments, Emphasis::Result);
        }
    }

    std::optional<std::string> rubberBand(Scene& scene, const Params& p, const Step& step, const Rect& r) const override
    {
        auto* zs = std::get_if<ZoomScene>(&scene);
        if (!zs || !(r.width() > 0) || !(r.height() > 0)) return std::nullopt;
        if (step.kind == "picture" || step.kind == "zoom_select") {
            zs->zooms = {r};
            return "zoom1";
        }
        if (step.kind != "zoom") return std::nullopt;
        // A rectangle on zoom k is in viewport units: back to world units through zoom k's mapping.
        const std::size_t k = static_cast<std::size_t>(std::atoi(step.id.c_str() + 4));
        if (k < 1 || k > zs->zooms.size()) return std::nullopt;
        const Rect& w = zs->zooms[k - 1];
        const Rect v{p.at("xvmin"), p.at("yvmin"), p.at("xvmax"), p.at("yvmax")};
        const double S1 = v.width() / w.width(), S2 = v.height() / w.height();
        const Rect inWorld{w.xmin + (r.xmin - v.xmin) / S1, w.ymin + (r.ymin - v.ymin) / S2,
                           w.xmin + (r.xmax - v.xmin) / S1, w.ymin + (r.ymax - v.ymin) / S2};
        zs->zooms.resize(k);
        zs->zooms.push_back(inWorld);
        return "zoom" + std::to_string(k + 1);
    }

private:

    static void appendClosed(std::vector<Vec2>& out, const std::vector<Vec2>& loop)
    {
        for (std::size_t i = 0; i < loop.size(); ++i) {
            out.push_back(loop[i]);
            out.push_back(loop[(i + 1) % loop.size()]);
        }
    }

    // On a zoom step the window is the zoom window, Xzmin…Yzmax.
    static void scalars(Recorder& rec, const WindowToViewport& m, bool zoom = false)
    {
        const std::string w = zoom ? "z" : "w";
        rec.scalar("S1", m.S1, "S1 = (Xvmax \u2212 Xvmin) / (X" + w + "max \u2212 X" + w + "min)");
        rec.scalar("S2", m.S2, "S2 = (Yvmax \u2212 Yvmin) / (Y" + w + "max \u2212 Y" + w + "min)");
    }

    static void chain(Recorder& rec, const WindowToViewport& m, std::optional<Rect> zoom = std::nullopt)
    {
        const std::string x = zoom ? "Xzmin" : "Xwmin", y = zoom ? "Yzmin" : "Ywmin";
        rec.matrix("Tw", m.Tw, translateSymbolic(kMinus + x, kMinus + y));
        rec.matrix("S", m.S, scaleSymbolic("S1", "S2"));
        rec.matrix("Tv", m.Tv, translateSymbolic("Xvmin", "Yvmin"));
        rec.product("W", m.W, {"Tw", "S", "Tv"},
                    {"S1", "0", "0", "0", "S2", "0", "Xvmin \u2212 S1\u00b7" + x, "Yvmin \u2212 S2\u00b7" + y, "1"});
    }

    static void aspect(Recorder& rec, const Display& d, Vec2 at)
    {
        const double unit = 1000.0 / d.height;
        const double scf = screenCoordinateFactor(d);
        rec.scalar("dot_width", d.width / d.dotsAcross, "H / Nh");
        rec.scalar("dot_height", d.height / d.dotsDown, "V / Nv");
        rec.scalar("SCF", scf, "SCF = (V / Nv) / (H / Nh)");
        rec.points("screen", corners({at.x, at.y, at.x + d.width * unit, at.y + d.height * unit}), Shape::Polygon, Emphasis::Reference);
        rec.points("circle_plain", circleOnScreen(d, 1, at, unit), Shape::Polygon, Emphasis::Intermediate);
        rec.points("circle_scf", circleOnScreen(d, scf, at, unit), Shape::Polygon, Emphasis::Result);
        rec.decision("square_dots", {{"display", d.id}, {"SCF", scf}},
                     std::abs(scf - 1) < 1e-12 ? "square" : scf > 1 ? "tall" : "wide");
    }
};

} // namespace

const LessonProgram& screenLesson()
{
    static const ScreenLesson lesson;
    return lesson;
}

} // namespace cg
