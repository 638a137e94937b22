// L07 · Perspective depth (§2.2.4): with eye-space depth in [K1, K2], Z' = α − β/Ze maps K1 to
// 0 and K2 to 1. It is a function of 1/Ze, linear across the screen, and it crowds its
// precision near K1: two far surfaces can get one level. K1 ≥ K2 is a case the lesson reports.
#include "lessons/lessons.hpp"

#include "core/text.hpp"
#include "transforms/viewing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace cg {

namespace {

// A depth range this wide (K2/K1) is charted on a log Ze axis: on a linear one all of Z′'s rise
// would be squeezed against K1.
constexpr double kLogRatio = 20;

bool logDepth(const DepthMap& m) { return m.K2 / m.K1 >= kLogRatio; }

void chartStep(Recorder& rec, const char* id, const char* x, const char* y)
{
    rec.beginStep(id);
    rec.options().view = ViewKind::Chart;
    rec.options().xAxis = x;
    rec.options().yAxis = y;
}

// A chart of Z′ against Ze, on a log Ze axis when the range is wide.
void depthChartStep(Recorder& rec, const char* id, const DepthMap& m)
{
    const bool log = logDepth(m);
    chartStep(rec, id, log ? "axis.ze_log" : "axis.ze", "axis.zprime");
    rec.options().xLog = log;
}

void constants(Recorder& rec, const DepthMap& m)
{
    const std::string width = "(" + formulaNumber(m.K2) + " \u2212 " + formulaNumber(m.K1) + ")";
    rec.scalar("alpha", m.alpha(), "\u03b1 = K2 / (K2 \u2212 K1) = " + formulaNumber(m.K2) + " / " + width);
    rec.scalar("beta", m.beta(),
               "\u03b2 = K1\u00b7K2 / (K2 \u2212 K1) = " + formulaNumber(m.K1) + "\u00b7" + formulaNumber(m.K2) + " / " + width);
}

// 201 depths from `from` to `to`: equally spaced, or in equal ratios for a log axis.
std::vector<double> depths(double from, double to, bool log)
{
    std::vector<double> out;
    for (int i = 0; i <= 200; ++i)
        out.push_back(log ? from * std::pow(to / from, i / 200.0) : from + (to - from) * i / 200.0);
    return out;
}

// Z' at 201 depths from K1 to K2.
std::vector<Vec2> zPrimeCurve(const DepthMap& m)
{
    std::vector<Vec2> curve;
    for (double ze : depths(m.K1, m.K2, logDepth(m))) curve.push_back({ze, m.normalised(ze)});
    return curve;
}

// The straight map through the same ends, (Ze − K1)/(K2 − K1): what Z′ is not.
std::vector<Vec2> linearMap(const DepthMap& m)
{
    std::vector<Vec2> line;
    for (double ze : depths(m.K1, m.K2, logDepth(m))) line.push_back({ze, (ze - m.K1) / (m.K2 - m.K1)});
    return line;
}

// A segment from a point of the chart straight down to the Ze axis.
void dropTo(std::vector<Vec2>& segments, Vec2 p)
{
    segments.push_back(p);
    segments.push_back({p.x, 0});
}

PointsRecord labels(std::string name, std::vector<Vec2> at, std::vector<std::string> texts, Role role)
{
    PointsRecord r{std::move(name), 2, {}, Shape::Labels, role};
    for (Vec2 p : at) r.points.emplace_back(Vec3{p.x, p.y, 0});
    r.texts = std::move(texts);
    return r;
}

// Depth changes a picture's size in perspective, not in parallel projection.
void sizeWithDepthStep(Recorder& rec)
{
    chartStep(rec, "size_with_depth", "axis.ze", "axis.size");
    std::vector<Vec2> persp, par;
    for (int i = 0; i <= 100; ++i) {
        const double ze = 1 + 19.0 * i / 100;
        persp.push_back({ze, 1 / ze});
        par.push_back({ze, 1.0 / 10});
    }
    rec.points("perspective_size", persp, Shape::Polyline, Role::Result);
    rec.points("parallel_size", par, Shape::Polyline, Role::Ghost);
}

// K1 ≥ K2 (or K1 ≤ 0): the method fails, and the step says how.
void degenerateStep(Recorder& rec, const DepthMap& m)
{
    chartStep(rec, "degenerate", "axis.ze", "axis.zprime");
    const DepthMap::Fault f = m.fault();
    const char* outcome = f == DepthMap::Fault::Reversed      ? "reversed"
                          : f == DepthMap::Fault::NoThickness ? "no_thickness"
                                                              : "behind_eye";
    rec.scalar("range_width", m.K2 - m.K1,
               "K2 \u2212 K1 = " + formulaNumber(m.K2) + " \u2212 " + formulaNumber(m.K1));
    rec.decision("depth_range", {{"K1", m.K1}, {"K2", m.K2}, {"range_width", m.K2 - m.K1}}, outcome);
    rec.answer("depth_range", {m.K1, m.K2, m.K2 - m.K1});
    // The Ze axis from the eye past both values, so that where they stand can be seen.
    const double far = std::max({m.K1, m.K2, 1.0}) * 1.25;
    rec.points("ze_axis", std::array<Vec2, 2>{{{std::min({0.0, m.K1, m.K2}), 0}, {far, 0}}}, Shape::Segments,
               Role::Reference);
    if (f == DepthMap::Fault::Reversed) {
        // The formulas still give 0 at K1 and 1 at K2, but K2 is the nearer end now.
        constants(rec, m);
        std::vector<Vec2> back;
        for (double ze : depths(m.K2, m.K1, false)) back.push_back({ze, m.normalised(ze)});
        rec.points("reversed_map", back, Shape::Polyline, Role::Discarded);
        const std::vector<Vec2> ends = {{m.K2, m.normalised(m.K2)}, {m.K1, m.normalised(m.K1)}};
        rec.points("reversed_ends", ends, Shape::Markers, Role::Subject);
        rec.points(labels("reversed_ends_names", ends, {"{end.near}", "{end.far}"}, Role::Subject));
        return;
    }
    // The whole of Z′, 0 to 1, that the range should be stretched over.
    if (f == DepthMap::Fault::NoThickness)
        rec.points("zprime_range", std::array<Vec2, 2>{{{m.K1, 0}, {m.K1, 1}}}, Shape::Segments, Role::Ghost);
    const std::vector<Vec2> ends = {{m.K1, 0}, {m.K2, 0}};
    rec.points("range_ends", ends, Shape::Markers, Role::Subject);
    rec.points(labels("range_ends_names", {{m.K1, 0}}, {f == DepthMap::Fault::NoThickness ? "{end.both}" : "{end.K1}"},
                      Role::Subject));
}

void normaliseStep(Recorder& rec, const DepthMap& m)
{
    depthChartStep(rec, "normalise", m);
    constants(rec, m);
    rec.points("linear_map", linearMap(m), Shape::Polyline, Role::Ghost);
    rec.points("zprime", zPrimeCurve(m), Shape::Polyline, Role::Result);
    // A tenth of the way into the range and halfway: the straight map gives 0.1 and 0.5 there.
    std::vector<Vec2> probes, gaps;
    for (double share : {0.1, 0.5}) {
        const double ze = m.K1 + share * (m.K2 - m.K1);
        probes.push_back({ze, m.normalised(ze)});
        gaps.push_back({ze, share});
        gaps.push_back(probes.back());
    }
    rec.points("probe_gaps", gaps, Shape::Segments, Role::Reference);
    rec.points("probes", probes, Shape::Markers, Role::Result);
    const std::array<Vec2, 2> ends = {{{m.K1, m.normalised(m.K1)}, {m.K2, m.normalised(m.K2)}}};
    rec.points("ends", ends, Shape::Markers, Role::Subject);
    rec.decision("ends", {{"at_K1", ends[0].y}, {"at_K2", ends[1].y}},
                 std::abs(ends[0].y) < 1e-12 && std::abs(ends[1].y - 1) < 1e-12 ? "zero_and_one" : "off");
}

// Where the precision goes: equal steps of Z', mapped back to Ze = β / (α − Z').
void precisionStep(Recorder& rec, const DepthMap& m, int levels)
{
    depthChartStep(rec, "precision", m);
    constants(rec, m);
    rec.points("zprime", zPrimeCurve(m), Shape::Polyline, Role::Reference);
    std::vector<Vec2> steps, ticks, drops; // ticks: each level's depth on the Ze axis
    for (int k = 0; k <= levels; ++k) {
        const double zp = double(k) / levels, ze = m.levelStart(k, levels);
        steps.push_back({ze, zp});
        ticks.push_back({ze, 0});
        dropTo(drops, steps.back());
    }
    rec.points("level_drops", drops, Shape::Segments, Role::Reference);
    // The depth the first and the last level cover, just under the Ze axis (clear of the levels' markers).
    const double under = -0.04;
    rec.points("first_level", std::array<Vec2, 2>{{{ticks[0].x, under}, {ticks[1].x, under}}}, Shape::Polyline, Role::Result);
    rec.points("last_level", std::array<Vec2, 2>{{{ticks[levels - 1].x, under}, {ticks[levels].x, under}}}, Shape::Polyline,
               Role::Result);
    rec.points("levels", steps, Shape::Markers, Role::Subject);
    const double half = m.depthAt(0.5); // Z' = ½ is reached at 2·K1·K2/(K1 + K2)
    rec.scalar("ze_half", half, "Ze(Z\u2032 = \u00bd) = 2\u00b7K1\u00b7K2 / (K1 + K2) = 2\u00b7" + formulaNumber(m.K1) + "\u00b7" +
                                    formulaNumber(m.K2) + " / (" + formulaNumber(m.K1) + " + " + formulaNumber(m.K2) + ")");
    rec.scalar("share_half", (half - m.K1) / (m.K2 - m.K1), "(Ze\u00bd \u2212 K1) / (K2 \u2212 K1)");
    const double first = m.levelSpan(0, levels), last = m.levelSpan(levels - 1, levels);
    rec.scalar("first_step", first, "Ze(1/n) \u2212 K1");
    rec.scalar("last_step", last, "K2 \u2212 Ze((n \u2212 1)/n)");
    rec.answer("first_step", {first});
    rec.answer("last_step", {last});
    rec.decision("crowding", {{"first_step", first}, {"last_step", last}}, first < last ? "near_K1" : "even");
}

// Two surfaces in the middle of the last level get the same stored Z′; two surfaces as far apart
// near K1 (the first a tenth of that gap beyond K1) get levels far apart.
void sameLevelStep(Recorder& rec, const DepthMap& m, int levels)
{
    depthChartStep(rec, "same_level", m);
    rec.points("zprime", zPrimeCurve(m), Shape::Polyline, Role::Reference);
    const int k = levels - 1;
    const double lo = m.levelStart(k, levels), span = m.K2 - lo;
    // The last level: Z′ from (n − 1)/n to 1, Ze from lo to K2.
    const double zlo = double(k) / levels;
    const std::vector<Vec2> band = {{m.K1, zlo}, {lo, zlo}, {lo, zlo}, {lo, 0}, {m.K1, 1}, {m.K2, 1}, {m.K2, 1}, {m.K2, 0}};
    rec.points("last_level_edges", band, Shape::Segments, Role::Reference);
    // The gap: no more than half the last level, nor than the depth of Z′'s first half.
    const double gap = std::min(span / 2, m.depthAt(0.5) - m.K1), centre = lo + span / 2;
    const double z1 = centre - gap / 2, z2 = centre + gap / 2;
    const double z3 = m.K1 + 0.1 * gap, z4 = z3 + gap;
    const std::vector<Vec2> far = {{z1, m.normalised(z1)}, {z2, m.normalised(z2)}};
    const std::vector<Vec2> near = {{z3, m.normalised(z3)}, {z4, m.normalised(z4)}};
    // Each surface's depth down on the Ze axis and its Z′ across on the Z′ axis (at K1).
    auto readings = [&](const std::vector<Vec2>& pts) {
        std::vector<Vec2> lines;
        for (Vec2 p : pts) {
            dropTo(lines, p);
            lines.push_back(p);
            lines.push_back({m.K1, p.y});
        }
        return lines;
    };
    rec.points("near_surfaces_lines", readings(near), Shape::Segments, Role::Ghost);
    rec.points("surface_lines", readings(far), Shape::Segments, Role::Result);
    rec.points("near_surfaces", near, Shape::Markers, Role::Result);
    rec.points(labels("near_surfaces_names", near, {"{surface.3}", "{surface.4}"}, Role::Result));
    rec.points("surfaces", far, Shape::Markers, Role::Subject);
    rec.points(labels("surfaces_names", far, {"{surface.1}", "{surface.2}"}, Role::Subject));
    const int k1 = m.level(z1, levels), k2 = m.level(z2, levels), k3 = m.level(z3, levels), k4 = m.level(z4, levels);
    rec.decision("same_level",
                 {{"ze_1", z1}, {"ze_2", z2}, {"zprime_1", far[0].y}, {"zprime_2", far[1].y},
                  {"level_1", std::int64_t{k1}}, {"level_2", std::int64_t{k2}}},
                 k1 == k2 ? "one_level" : "two_levels");
    rec.decision("near_pair",
                 {{"ze_3", z3}, {"ze_4", z4}, {"level_3", std::int64_t{k3}}, {"level_4", std::int64_t{k4}}},
                 k3 == k4 ? "one_level" : "two_levels");
    rec.scalar("surface_gap", gap, "Ze2 \u2212 Ze1 = Ze4 \u2212 Ze3");
    rec.answer("same_level", {z1, z2, far[0].y, far[1].y});
}

// Z' against 1/Ze is a straight line: it can be interpolated linearly across the screen.
void reciprocalStep(Recorder& rec, const DepthMap& m)
{
    chartStep(rec, "reciprocal", "axis.inverse_ze", "axis.zprime");
    constants(rec, m);
    std::vector<Vec2> line;
    for (const Vec2& q : zPrimeCurve(m)) line.push_back({1 / q.x, q.y});
    // The line carried on to 1/Ze = 0 meets the Z′ axis at α, its intercept.
    rec.points("intercept", std::array<Vec2, 2>{{{0, m.alpha()}, {1 / m.K2, 1}}}, Shape::Polyline, Role::Ghost);
    rec.points("zprime_of_inverse", line, Shape::Polyline, Role::Result);
    const std::vector<Vec2> ends = {{1 / m.K2, 1}, {1 / m.K1, 0}, {0, m.alpha()}};
    rec.points("inverse_ends", ends, Shape::Markers, Role::Subject);
    rec.points(labels("inverse_ends_names", ends, {"{end.inverse_K2}", "{end.inverse_K1}", "{end.alpha}"}, Role::Subject));
}

// Along the screen image of one edge from K1 to K2: the true depth, Ze from Z′ interpolated
// linearly (the same), and Ze interpolated linearly (not the same).
void edgeStep(Recorder& rec, const DepthMap& m)
{
    chartStep(rec, "edge", "axis.screen_fraction", logDepth(m) ? "axis.ze_log" : "axis.ze");
    rec.options().yLog = logDepth(m);
    std::vector<Vec2> truth, linear, fromZ;
    for (int i = 0; i <= 200; ++i) {
        const double s = i / 200.0;
        truth.push_back({s, depthAlongImage(m.K1, m.K2, s)});
        linear.push_back({s, m.K1 + s * (m.K2 - m.K1)});
    }
    // Z′ interpolated linearly along the image is s itself (0 at K1, 1 at K2); back to depth.
    for (int i = 0; i <= 8; ++i) fromZ.push_back({i / 8.0, m.depthAt(i / 8.0)});
    fromZ.front().y = m.K1;
    fromZ.back().y = m.K2;
    const double mid = depthAlongImage(m.K1, m.K2, 0.5), midLinear = (m.K1 + m.K2) / 2;
    rec.points("ze_linear", linear, Shape::Polyline, Role::Ghost);
    rec.points("edge_depth", truth, Shape::Polyline, Role::Result);
    const std::vector<Vec2> halfway = {{0.5, mid}, {0.5, midLinear}};
    rec.points("halfway_gap", halfway, Shape::Segments, Role::Reference);
    rec.points(labels("halfway_gap_names", halfway, {formatNumber(mid), formatNumber(midLinear)}, Role::Reference));
    rec.points("from_zprime", fromZ, Shape::Markers, Role::Subject);
    rec.scalar("ze_mid", mid,
               "Ze(s = \u00bd) = 2\u00b7K1\u00b7K2 / (K1 + K2) = 2\u00b7" + formulaNumber(m.K1) + "\u00b7" +
                   formulaNumber(m.K2) + " / (" + formulaNumber(m.K1) + " + " + formulaNumber(m.K2) + ")");
    rec.scalar("ze_mid_linear", midLinear,
               "(K1 + K2) / 2 = (" + formulaNumber(m.K1) + " + " + formulaNumber(m.K2) + ") / 2");
    const double fromMid = m.depthAt(0.5);
    rec.decision("interpolation", {{"from_zprime", fromMid}, {"along_edge", mid}, {"linear_ze", midLinear}},
                 std::abs(fromMid - mid) <= 1e-9 * m.K2 ? "zprime_matches" : "zprime_differs");
    rec.answer("interpolation", {fromMid, mid, midLinear});
}

class DepthLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L07"; }

    const std::vector<ParamSpec>& params() const override
    {
        // Log sliders: the defaults 1 and 10 sit a third of the way along, not against the left end.
        static const std::vector<ParamSpec> specs = {
            {"K1", ParamKind::Real, 0.1, 100, 1, 0.1, {}, true},
            {"K2", ParamKind::Real, 1, 1000, 10, 1, {}, true},
            {"levels", ParamKind::Integer, 2, 64, 16, 1},
        };
        return specs;
    }

    // No order between K1 and K2: K1 ≥ K2 is a case the lesson reports (the degenerate step),
    // on the command line as in the window.

    std::vector<std::string> stepKinds() const override
    {
        return {"size_with_depth", "normalise", "precision", "same_level", "reciprocal", "edge", "degenerate"};
    }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        const DepthMap m{p.at("K1"), p.at("K2")};
        const int levels = static_cast<int>(p.at("levels"));
        sizeWithDepthStep(rec);
        if (!m.valid()) {
            degenerateStep(rec, m);
            return;
        }
        normaliseStep(rec, m);
        precisionStep(rec, m, levels);
        sameLevelStep(rec, m, levels);
        reciprocalStep(rec, m);
        edgeStep(rec, m);
    }
};

} // namespace

const LessonProgram& depthLesson()
{
    static const DepthLesson lesson;
    return lesson;
}

} // namespace cg
