// L07 · Perspective depth (§2.2.4): with eye-space depth in [K1, K2], Z' = α − β/Ze maps K1 to
// 0 and K2 to 1. It is a function of 1/Ze, linear across the screen, and it crowds its
// precision near K1.
#include "lessons/lessons.hpp"

#include "core/text.hpp"
#include "transforms/viewing.hpp"

#include <array>
#include <cmath>

namespace cg {

namespace {

void chartStep(Recorder& rec, const char* id, const char* x, const char* y)
{
    rec.beginStep(id);
    rec.options().view = ViewKind::Chart;
    rec.options().xAxis = x;
    rec.options().yAxis = y;
}

void constants(Recorder& rec, const DepthMap& m)
{
    rec.scalar("alpha", m.alpha(),
               "\u03b1 = K2 / (K2 \u2212 K1) = " + formulaNumber(m.K2) + " / " + formulaNumber(m.K2 - m.K1));
    rec.scalar("beta", m.beta(),
               "\u03b2 = K1\u00b7K2 / (K2 \u2212 K1) = " + formulaNumber(m.K1 * m.K2) + " / " +
                   formulaNumber(m.K2 - m.K1));
}

// Z' at 201 depths from K1 to K2.
std::vector<Vec2> zPrimeCurve(const DepthMap& m)
{
    std::vector<Vec2> curve;
    for (int i = 0; i <= 200; ++i) {
        const double ze = m.K1 + (m.K2 - m.K1) * i / 200.0;
        curve.push_back({ze, m.normalised(ze)});
    }
    return curve;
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

void degenerateStep(Recorder& rec, const DepthMap& m)
{
    rec.beginStep("degenerate");
    rec.options().view = ViewKind::Chart;
    rec.decision("depth_range", {{"K1", m.K1}, {"K2", m.K2}}, "degenerate");
    rec.answer("depth_range", {m.K1, m.K2});
}

void normaliseStep(Recorder& rec, const DepthMap& m)
{
    chartStep(rec, "normalise", "axis.ze", "axis.zprime");
    constants(rec, m);
    rec.points("zprime", zPrimeCurve(m), Shape::Polyline, Role::Result);
    const std::array<Vec2, 2> ends = {{{m.K1, m.normalised(m.K1)}, {m.K2, m.normalised(m.K2)}}};
    rec.points("ends", ends, Shape::Markers, Role::Subject);
    rec.decision("ends", {{"at_K1", ends[0].y}, {"at_K2", ends[1].y}},
                 std::abs(ends[0].y) < 1e-12 && std::abs(ends[1].y - 1) < 1e-12 ? "zero_and_one" : "off");
}

// Where the precision goes: equal steps of Z', mapped back to Ze = β / (α − Z').
void precisionStep(Recorder& rec, const DepthMap& m, int levels)
{
    chartStep(rec, "precision", "axis.ze", "axis.zprime");
    constants(rec, m);
    rec.points("zprime", zPrimeCurve(m), Shape::Polyline, Role::Reference);
    std::vector<Vec2> steps, ticks;
    for (int k = 0; k <= levels; ++k) {
        const double zp = double(k) / levels, ze = m.depthAt(zp);
        steps.push_back({ze, zp});
        ticks.push_back({ze, 0});
    }
    rec.points("levels", steps, Shape::Markers, Role::Subject);
    rec.points("level_depths", ticks, Shape::Markers, Role::Result);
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

// Z' against 1/Ze is a straight line: it can be interpolated linearly across the screen.
void reciprocalStep(Recorder& rec, const DepthMap& m)
{
    chartStep(rec, "reciprocal", "axis.inverse_ze", "axis.zprime");
    constants(rec, m);
    std::vector<Vec2> line;
    for (const Vec2& q : zPrimeCurve(m)) line.push_back({1 / q.x, q.y});
    rec.points("zprime_of_inverse", line, Shape::Polyline, Role::Result);
}

class DepthLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L07"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"K1", ParamKind::Real, 0.1, 100, 1, 0.1},
            {"K2", ParamKind::Real, 0.2, 1000, 10, 0.5},
            {"levels", ParamKind::Integer, 2, 64, 16, 1},
        };
        return specs;
    }

    std::vector<ParamOrder> orders() const override { return {{"K1", "K2"}}; }

    std::vector<std::string> stepKinds() const override
    {
        return {"size_with_depth", "normalise", "precision", "reciprocal", "degenerate"};
    }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        const DepthMap m{p.at("K1"), p.at("K2")};
        sizeWithDepthStep(rec);
        if (!m.valid()) {
            degenerateStep(rec, m);
            return;
        }
        normaliseStep(rec, m);
        precisionStep(rec, m, static_cast<int>(p.at("levels")));
        reciprocalStep(rec, m);
    }
};

} // namespace

const LessonProgram& depthLesson()
{
    static const DepthLesson lesson;
    return lesson;
}

} // namespace cg
