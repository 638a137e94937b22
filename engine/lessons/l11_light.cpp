// L11 · Light (§2.4, figs 2.23, 2.24): a unit sphere lit by ambient light and a point source,
// each term of I = Ia·ka + Ip·[kd·(L̂·N̂) + ks·(R̂·V̂)^n]/(r + k) as its own image, then their
// sum; the same rule in the cyan, magenta and yellow channels, each printed in its ink, then the
// three inks together; one pixel's vectors and numbers; 1/r² against 1/(r + k); and a faceted
// sphere shaded flat, by Gouraud and per pixel beside the exact one, so that the facets' edges can
// be seen to go. Its frame is the sphere in colour, exact or faceted.
#include "lessons/lessons.hpp"

#include "algorithms/sphere_shading.hpp"
#include "algorithms/subtractive.hpp"
#include "lessons/light_setup.hpp"
#include "lessons/space_records.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

namespace {

// What every step of a run shares: the light setup, and the recorder it is shown by.
struct Run : LightSetup {
    Recorder& rec;

    Run(Recorder& r, const Params& p) : LightSetup(p), rec(r) {}
    Rect screen() const { return {-eye.S, -eye.S, eye.S, eye.S}; }
    // The sphere, the light and the eye in the world, with their spherical angles' lines.
    void diagram() const
    {
        recordWorldAxes(rec, 1.6);
        std::vector<Vec3> rings;
        // The equator and one meridian, enough to see the sphere's place and size.
        for (int k = 0; k < 48; ++k) {
            const double a0 = 2 * std::acos(-1.0) * k / 48, a1 = 2 * std::acos(-1.0) * (k + 1) / 48;
            rings.insert(rings.end(), {{std::cos(a0), std::sin(a0), 0}, {std::cos(a1), std::sin(a1), 0}});
            rings.insert(rings.end(), {{std::cos(a0), 0, std::sin(a0)}, {std::cos(a1), 0, std::sin(a1)}});
        }
        record3(rec, "sphere", rings, Shape::Segments, Role::Reference);
        record3(rec, "light_and_eye", {light, f.at}, Shape::Markers, Role::Subject, {"L", "E"});
        record3(rec, "to_light_and_eye", {{0, 0, 0}, light, {0, 0, 0}, f.at}, Shape::Segments, Role::Ghost);
    }
    // Intensities as grey on the screen square: black where the sphere is not, white at `white`.
    void image(const std::string& name, const std::vector<double>& values, const std::vector<bool>& covered,
               const Rect& at, double white) const
    {
        if (!rec.tracing()) return;
        ImageRecord im{name, frame.width, frame.height, {}, at, Role::Result};
        for (std::size_t i = 0; i < values.size(); ++i) {
            const double g = covered[i] ? std::clamp(values[i] / white, 0.0, 1.0) : 0;
            const auto level = static_cast<std::uint32_t>(std::lround(covered[i] ? 40 + 215 * g : 0));
            im.rgb.push_back(level << 16 | level << 8 | level);
        }
        rec.image(std::move(im));
    }
};

// The largest of `values` on the sphere, or 0 where it has none.
double largestOn(const SphereImage& im, const std::vector<double>& values)
{
    double most = 0;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (im.covered[i]) most = std::max(most, values[i]);
    return most;
}

// One term alone, white at its own largest value on the sphere (`formula` says what that is), so
// that a term much fainter than the sum (the highlight) is still the boldest thing on its step.
void termStep(Run& r, const SphereImage& im, const char* kind, const std::vector<double>& values, const char* formula)
{
    r.rec.beginStep(kind);
    const double white = largestOn(im, values);
    r.rec.scalar("white", white, formula);
    r.diagram();
    // A term that is 0 everywhere (ks = 0) stays the sphere's darkest grey, not a division by 0.
    r.image(std::string(kind) + "_image", values, im.covered, r.screen(), std::max(white, 1e-300));
    recordScreenEdge(r.rec, r.eye.S);
}

// The sum, white at the brightest any point could be, so that the sum's own light is seen.
void totalStep(Run& r, const SphereImage& im)
{
    r.rec.beginStep("total");
    r.rec.scalar("brightest", r.brightest, "Ia\u00b7ka + Ip\u00b7(kd + ks) / (D \u2212 1 + k)");
    r.diagram();
    r.image("total_image", im.total, im.covered, r.screen(), r.brightest);
    recordScreenEdge(r.rec, r.eye.S);
}

// The screen's colour of a print with the inks `inked` only, its channels sending back Ic, Im, Iy
// of `white`: a channel left out is printed with none of its ink, as if it sent back all of white,
// so that one channel's picture is its own ink alone on white paper.
ChannelColour printed(double white, std::array<bool, 3> inked)
{
    return [white, inked](double Ic, double Im, double Iy) {
        return subtractiveColour(inked[0] ? Ic : white, inked[1] ? Im : white, inked[2] ? Iy : white, white);
    };
}

// The sphere in colour by `method`: what the colour step shows and the frame writes.
std::vector<std::uint32_t> inColour(const LightSetup& s, const Params& p, std::string_view method, int width,
                                    int height)
{
    return channelPixels(s, p, method, width, height, printed(s.colourWhite, {true, true, true}));
}

// What white means on the colour steps: the three channels share it, so that their shares of
// the light, and so the hue, stay as the surface makes them.
void recordColourWhite(Run& r)
{
    r.rec.scalar("colour_white", r.colourWhite, "max(Ic, Im, Iy)");
}

// The three channels side by side, each printed with its own ink alone: white where the channel
// sends back all of white, its full ink where it sends back nothing.
void channelsStep(Run& r, const Params& p)
{
    r.rec.beginStep("channels");
    r.rec.options().view = ViewKind::Plane;
    r.rec.options().frame = {};
    r.rec.options().fit = {"channel_frames", "channel_names"};
    recordColourWhite(r);
    const double S = r.eye.S, gap = 0.25 * S;
    std::vector<Vec2> frames, names;
    for (std::size_t k = 0; k < kChannels.size(); ++k) {
        const double x0 = -3 * S - gap + static_cast<double>(k) * (2 * S + gap);
        const Rect at{x0, -S, x0 + 2 * S, S};
        std::array<bool, 3> inked{};
        inked[k] = true;
        if (r.rec.tracing())
            r.rec.image({std::string("channel_image.") + kChannels[k], r.frame.width, r.frame.height,
                         channelPixels(r, p, "exact", r.frame.width, r.frame.height, printed(r.colourWhite, inked)),
                         at, Role::Result});
        frames.insert(frames.end(), {{at.xmin, at.ymin}, {at.xmax, at.ymin}, {at.xmax, at.ymax}, {at.xmin, at.ymax}});
        names.push_back({x0 + S, S + 0.2 * S});
    }
    r.rec.points("channel_frames", frames, Shape::Polygons, Role::Result, 4);
    PointsRecord words{"channel_names", 2, {}, Shape::Labels, Role::Result};
    for (std::size_t k = 0; k < names.size(); ++k) {
        words.points.emplace_back(Vec3{names[k].x, names[k].y, 0});
        words.texts.push_back(std::string("{channel.") + kChannels[k] + "}");
    }
    r.rec.points(std::move(words));
}

// The three inks printed one over another: the sphere in colour, as the frame writes it.
void colourStep(Run& r, const Params& p)
{
    r.rec.beginStep("colour");
    recordColourWhite(r);
    r.diagram();
    if (r.rec.tracing())
        r.rec.image({"colour_image", r.frame.width, r.frame.height,
                     inColour(r, p, "exact", r.frame.width, r.frame.height), r.screen(), Role::Result});
    recordScreenEdge(r.rec, r.eye.S);
}

// One pixel's intensity in each channel, Ic, Im and Iy.
void channelValues(Run& r, const std::array<double, 3>& I)
{
    for (std::size_t k = 0; k < I.size(); ++k) {
        const std::string x = kChannels[k], name = "I" + x;
        r.rec.scalar(name, I[k], "Ia\u00b7ka_" + x + " + Id_" + x + " + Is");
        r.rec.answer(name, {I[k]});
    }
}

// One pixel, chosen by a click or by its column and row: its point, L̂, N̂, R̂, V̂ and every term.
void pixelStep(Run& r, const SphereImage& im, const Params& p)
{
    const int col = std::min(static_cast<int>(p.at("probe_column")), r.frame.width - 1);
    const int row = std::min(static_cast<int>(p.at("probe_row")), r.frame.height - 1);
    r.rec.beginStep("pixel");
    r.rec.options().clickable = true;
    r.image("total_image", im.total, im.covered, r.screen(), r.brightest);
    recordScreenEdge(r.rec, r.eye.S);
    const Vec2 s = r.frame.pixelCentre(col, row);
    const std::array<Vec2, 1> at = {s};
    r.rec.points("probe", at, Shape::Markers, Role::Subject);
    // The ray from the eye through the pixel, met with the sphere in the world.
    const Vec3 dir = worldOfScreenPoint(r.f, r.eye.d, s) - r.f.at;
    const double a = dot(dir, dir), b = dot(dir, r.f.at), e = dot(r.f.at, r.f.at) - 1, disc = b * b - a * e;
    if (disc < 0) {
        r.rec.decision("ray", {{"column", std::int64_t{col}}, {"row", std::int64_t{row}}}, "misses");
        r.rec.scalar("pixel_total", 0, "Ia\u00b7ka + Id + Is");
        r.rec.answer("pixel_total", {0});
        channelValues(r, {0, 0, 0});
        r.diagram();
        return;
    }
    const Vec3 P = r.f.at + ((-b - std::sqrt(disc)) / a) * dir;
    const ShadingTerms t = shade(P, P, r.light, r.f.at, r.c);
    r.rec.decision("ray", {{"column", std::int64_t{col}}, {"row", std::int64_t{row}}}, "meets");
    PointsRecord vectors{"unit_vectors", 3, {t.L, t.N, t.R, t.V}, Shape::Labels, Role::Reference};
    vectors.table = true;
    r.rec.points(std::move(vectors));
    r.rec.scalar("LdotN", t.LdotN, "L\u0302 \u00b7 N\u0302");
    r.rec.scalar("RdotV", t.RdotV, "R\u0302 \u00b7 V\u0302");
    r.rec.scalar("r", t.r, "|E \u2212 P|");
    r.rec.scalar("ambient", t.ambient, "Ia\u00b7ka");
    r.rec.scalar("diffuse", t.diffuse, "Ip\u00b7kd\u00b7(L\u0302\u00b7N\u0302) / (r + k)");
    r.rec.scalar("specular", t.specular, "Ip\u00b7ks\u00b7(R\u0302\u00b7V\u0302)^n / (r + k)");
    r.rec.scalar("pixel_total", t.total, "Ia\u00b7ka + Id + Is");
    r.rec.answer("pixel_total", {t.total});
    // The same point in each channel: the one rule with that channel's ka and kd.
    std::array<double, 3> I{};
    for (std::size_t k = 0; k < I.size(); ++k) I[k] = shade(P, P, r.light, r.f.at, r.channels[k]).total;
    channelValues(r, I);
    r.diagram();
    // Twice their length, so that four arrows from one point on a unit sphere can be told apart.
    constexpr double kDrawn = 2;
    record3(r.rec, "pixel_vectors", {P, P + kDrawn * t.L, P, P + kDrawn * t.N, P, P + kDrawn * t.R, P, P + kDrawn * t.V},
            Shape::Arrows, Role::Subject);
    record3(r.rec, "pixel_vector_names",
            {P + 1.1 * kDrawn * t.L, P + 1.1 * kDrawn * t.N, P + 1.1 * kDrawn * t.R, P + 1.1 * kDrawn * t.V},
            Shape::Labels, Role::Subject, {"L", "N", "R", "V"});
}

// 1/r² against 1/(r + k), scaled to agree where the sphere's nearest point is.
void distanceStep(Run& r)
{
    r.rec.beginStep("distance");
    r.rec.options().view = ViewKind::Chart;
    r.rec.options().xAxis = "axis.r";
    r.rec.options().yAxis = "axis.falloff";
    std::vector<Vec2> square, linear;
    for (int i = 0; i <= 200; ++i) {
        const double d = 1 + 19.0 * i / 200; // from r = 1, where 1/r² is 1: the range the sphere lies in stays readable
        square.push_back({d, inverseSquare(d)});
        linear.push_back({d, inverseLinear(d, r.c.k)});
    }
    r.rec.points("inverse_square", square, Shape::Polyline, Role::Reference);
    r.rec.points("inverse_linear", linear, Shape::Polyline, Role::Result);
    const double near = r.eye.D - 1;
    // The sphere's own range of r, nearest point to its outline (√(D² − 1)), bold on both curves.
    const double far = std::sqrt(r.eye.D * r.eye.D - 1);
    std::vector<Vec2> onSquare, onLinear;
    for (int i = 0; i <= 20; ++i) {
        const double d = near + (far - near) * i / 20;
        onSquare.push_back({d, inverseSquare(d)});
        onLinear.push_back({d, inverseLinear(d, r.c.k)});
    }
    r.rec.points("sphere_range_square", onSquare, Shape::Polyline, Role::Subject);
    r.rec.points("sphere_range_linear", onLinear, Shape::Polyline, Role::Subject);
    r.rec.scalar("nearest_r", near, "D \u2212 1");
    r.rec.scalar("outline_r", far, "\u221a(D\u00b2 \u2212 1)");
    r.rec.scalar("ratio_near", inverseLinear(near, r.c.k) / inverseSquare(near), "(1/(r + k)) / (1/r\u00b2)");
}

// The mean |error| of the total over the pixels both cover, as a share of the brightest value.
double meanError(const SphereImage& got, const SphereImage& exact, double brightest)
{
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < got.total.size(); ++i)
        if (got.covered[i] && exact.covered[i]) sum += std::abs(got.total[i] - exact.total[i]), ++n;
    return n ? sum / n / brightest : 0;
}

// Flat, Gouraud and per pixel on `rings` × `segments` facets, beside the exact sphere.
void shadingsStep(Run& r, const SphereImage& exact, const Params& p)
{
    r.rec.beginStep("shadings");
    r.rec.options().view = ViewKind::Plane;
    r.rec.options().frame = {};
    r.rec.options().fit = {"shaded_frames", "exact_frame"}; // all four pictures
    const SphereMesh mesh = uvSphere(static_cast<int>(p.at("rings")), static_cast<int>(p.at("segments")));
    const double S = r.eye.S, gap = 0.25 * S;
    std::vector<Vec2> frames; // each picture's square, so that the four compare at a glance
    // Two by two: flat and Gouraud above, per pixel and the exact sphere below.
    auto cell = [&](std::size_t k) {
        // The y axis runs in the gap between the columns, clear of the pictures and their names.
        const double x0 = -2 * S - gap / 2 + static_cast<double>(k % 2) * (2 * S + gap),
                     y0 = -S - static_cast<double>(k / 2) * (2 * S + gap);
        return Rect{x0, y0, x0 + 2 * S, y0 + 2 * S};
    };
    const std::array<std::pair<const char*, SphereShading>, 3> ways = {
        {{"flat", SphereShading::FlatCentre}, {"gouraud", SphereShading::Gouraud}, {"per_pixel", SphereShading::PerPixel}}};
    for (std::size_t k = 0; k < ways.size(); ++k) {
        const SphereImage im = shadedSphereImage(mesh, ways[k].second, r.v, r.light, r.c, r.frame);
        const Rect at = cell(k);
        r.image(std::string(ways[k].first) + "_image", im.total, im.covered, at, r.brightest);
        frames.insert(frames.end(), {{at.xmin, at.ymin}, {at.xmax, at.ymin}, {at.xmax, at.ymax}, {at.xmin, at.ymax}});
        const double err = meanError(im, exact, r.brightest);
        r.rec.scalar(std::string(ways[k].first) + "_error", err, "\u03a3|I \u2212 I\u2080| / (N \u00b7 max I)");
        r.rec.answer(std::string(ways[k].first) + "_error", {err});
    }
    const Rect at = cell(3);
    r.image("exact_image", exact.total, exact.covered, at, r.brightest);
    r.rec.points("shaded_frames", frames, Shape::Polygons, Role::Result, 4);
    const std::array<Vec2, 4> exactFrame = {{{at.xmin, at.ymin}, {at.xmax, at.ymin}, {at.xmax, at.ymax}, {at.xmin, at.ymax}}};
    r.rec.points("exact_frame", exactFrame, Shape::Polygon, Role::Reference);
    // Each picture's name under it: the four thumbnails of the legend look alike.
    PointsRecord names{"shading_names", 2, {}, Shape::Labels, Role::Subject};
    for (std::size_t k = 0; k < 4; ++k)
        names.points.push_back(Vec3{(cell(k).xmin + cell(k).xmax) / 2, cell(k).ymin - 0.12 * S, 0});
    names.texts = {"{shading.flat}", "{shading.gouraud}", "{shading.per_pixel}", "{shading.exact}"};
    r.rec.points(std::move(names));
    r.rec.scalar("facets", static_cast<double>(mesh.facets.size()));
}

class LightLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L11"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"Ia", ParamKind::Real, 0, 2, 1, 0.1},          {"ka", ParamKind::Real, 0, 1, 0.2, 0.05},
            {"Ip", ParamKind::Real, 0, 50, 12, 0.5},        {"kd", ParamKind::Real, 0, 1, 0.6, 0.05},
            {"ks", ParamKind::Real, 0, 1, 0.4, 0.05},       {"n", ParamKind::Real, 1, 200, 12, 1},
            {"k", ParamKind::Real, 0, 10, 1, 0.1},          {"light_theta", ParamKind::Angle, -360, 360, -20, 5},
            {"light_phi", ParamKind::Angle, 0, 180, 50, 5}, {"light_D", ParamKind::Real, 1.5, 50, 6, 0.5},
            {"theta", ParamKind::Angle, -360, 360, -60, 5}, {"phi", ParamKind::Angle, 0, 180, 70, 5},
            {"D", ParamKind::Real, 1.5, 50, 5, 0.5},        {"d", ParamKind::Real, 0.1, 50, 5, 0.1},
            {"S", ParamKind::Real, 0.1, 50, 1.3, 0.1},      {"size", ParamKind::Integer, 16, 160, 96, 8},
            {"probe_column", ParamKind::Integer, 0, 159, 40, 1}, {"probe_row", ParamKind::Integer, 0, 159, 36, 1},
            // The least mesh that serves: the coarsest Gouraud needs at 96 × 96 (`cgstep mesh`, a lab test).
            {"rings", ParamKind::Integer, 2, 60, 51, 1},    {"segments", ParamKind::Integer, 3, 90, 34, 1},
            // Each channel's own surface; ks, like the light, is one for all three.
            {"ka_c", ParamKind::Real, 0, 1, 0.25, 0.05},    {"kd_c", ParamKind::Real, 0, 1, 0.85, 0.05},
            {"ka_m", ParamKind::Real, 0, 1, 0.15, 0.05},    {"kd_m", ParamKind::Real, 0, 1, 0.5, 0.05},
            {"ka_y", ParamKind::Real, 0, 1, 0.05, 0.05},    {"kd_y", ParamKind::Real, 0, 1, 0.15, 0.05},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"ambient", "diffuse", "specular", "total", "channels", "colour", "pixel", "distance", "shadings"};
    }

    // The lit sphere in colour, exact or faceted, at any size.
    FrameMethods frameMethods() const override { return {sphereMethods()}; }
    FrameImage frame(const Params& p, const Scene&, std::string_view method, int width, int height) const override
    {
        return {width, height, false, inColour(LightSetup(p), p, method, width, height)};
    }

    // A click on the pixel step's image picks the pixel under it.
    std::optional<Params> click(const Params& p, const Step& step, Vec2 at) const override
    {
        const int size = static_cast<int>(p.at("size"));
        const auto pixel = FrameSpec{size, size, p.at("S"), 1}.pixelAt(at);
        if (step.kind != "pixel" || !pixel) return std::nullopt;
        Params next = p;
        next["probe_column"] = (*pixel)[0];
        next["probe_row"] = (*pixel)[1];
        return next;
    }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        rec.setStepDefaults(spaceStep());
        Run r(rec, p);
        const SphereImage exact = exactSphereImage(r.v, r.light, r.c, r.frame);
        termStep(r, exact, "ambient", exact.ambient, "Ia\u00b7ka");
        termStep(r, exact, "diffuse", exact.diffuse, "max(Ip\u00b7kd\u00b7(L\u0302\u00b7N\u0302) / (r + k))");
        termStep(r, exact, "specular", exact.specular, "max(Ip\u00b7ks\u00b7(R\u0302\u00b7V\u0302)^n / (r + k))");
        totalStep(r, exact);
        channelsStep(r, p);
        colourStep(r, p);
        pixelStep(r, exact, p);
        distanceStep(r);
        shadingsStep(r, exact, p);
    }
};

} // namespace

const LessonProgram& lightLesson()
{
    static const LightLesson lesson;
    return lesson;
}

} // namespace cg
