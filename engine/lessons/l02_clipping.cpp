// L02 · Window clipping with outcodes (§2.1.4.1, figs 2.5, 2.6): a window and six segments,
// one for each case the thesis names, each walked through its outcode decisions.
#include "lessons/lessons.hpp"

#include "algorithms/clip.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>

namespace cg {

namespace {

// Fig 2.6 is lost; this reconstruction has one segment per case the text names, with numbers
// that work out by hand: 1 inside; 2 and 3 outside; 4 one end inside; 5 crossing the window
// with both ends outside; 6 both ends outside, missing it. Segment 1 runs steeply up from near
// the bottom-left corner, apart from 4 (once (3, 3)–(8, 6), almost on 4's line, over it).
ClipScene figure26()
{
    ClipScene s;
    s.window = {2, 2, 10, 8};
    s.segments = {
        {{3, 3}, {5, 7}},   // 1: 0000 0000
        {{3, 9}, {9, 11}},  // 2: 1000 1000
        {{11, 1}, {12, 6}}, // 3: 0110 0010
        {{6, 5}, {12, 8}},  // 4: 0000 0010 → (10, 7)
        {{0, 4}, {8, 12}},  // 5: 0001 1000 → (2, 6)–(4, 8)
        {{-1, 6}, {3, 10}}, // 6: 0001 1000 → cut to (2, 9), 1000: rejected
    };
    return s;
}

// What the overview steps draw: every segment's ends, and its number at its middle.
struct Drawing {
    std::vector<Vec2> ends;
    PointsRecord numbers{"numbers", 2, {}, Shape::Labels, Role::Result};
};

Drawing drawing(const ClipScene& sc)
{
    Drawing d;
    for (std::size_t i = 0; i < sc.segments.size(); ++i) {
        const auto& g = sc.segments[i];
        d.ends.insert(d.ends.end(), {g.a, g.b});
        const Vec2 m = lerp(g.a, g.b, 0.5);
        d.numbers.points.emplace_back(Vec3{m.x, m.y, 0});
        d.numbers.texts.push_back(std::to_string(i + 1));
    }
    return d;
}

void windowStep(Recorder& rec, const ClipScene& sc, const Drawing& d)
{
    rec.beginStep("window");
    rec.points("window", corners(sc.window), Shape::Polygon, Role::Reference);
    rec.points("segments", d.ends, Shape::Segments, Role::Result);
    rec.points(d.numbers);
}

// Fig 2.5: the window's edges, extended, cut the plane into nine regions with their codes.
void regionsStep(Recorder& rec, const ClipScene& sc, const Drawing& d)
{
    rec.beginStep("regions");
    recordRegionShading(rec, sc.window);
    rec.points("segments", d.ends, Shape::Segments, Role::Ghost);
    recordWindowRegions(rec, sc.window, Role::Subject);
}

// What the summary needs of one segment's walk: its result and the parts thrown away.
struct Clipped {
    ClipResult result;
    std::string edges = "\u2014", part = "\u2014"; // the edges cut at, the visible part (its result step's)
};

// Each segment through the outcode tests and its cuts (the steps are clipSegment's own).
std::vector<Clipped> segmentSteps(Recorder& rec, const ClipScene& sc)
{
    std::vector<Clipped> out;
    rec.expectAnswers(sc.segments.size());
    for (std::size_t i = 0; i < sc.segments.size(); ++i) {
        const ClipResult r =
            clipSegment(sc.segments[i].a, sc.segments[i].b, sc.window, rec.tracer(), static_cast<int>(i));
        rec.answer("clipped", {r.visible ? 1.0 : 0.0, r.a.x, r.a.y, r.b.x, r.b.y});
        if (!rec.tracing()) continue;
        Clipped c{r};
        // The walk's own words for it, from its last step.
        const Step& last = rec.steps().back();
        for (const auto& [k, v] : last.vars) {
            if (k == "edges") c.edges = v;
            if (k == "part") c.part = v;
        }
        out.push_back(std::move(c));
    }
    return out;
}

// The whole scene clipped: the visible parts, what was thrown away, and a row per segment with
// its codes, their OR and AND, the edges cut at, the result and the thesis's case.
void summaryStep(Recorder& rec, const ClipScene& sc, const Drawing& d, const std::vector<Clipped>& clipped)
{
    rec.beginStep("summary");
    rec.points("window", corners(sc.window), Shape::Polygon, Role::Reference);
    std::vector<Vec2> visible, away;
    for (std::size_t i = 0; i < clipped.size(); ++i) {
        const ClipResult& r = clipped[i].result;
        const Vec2 a = sc.segments[i].a, b = sc.segments[i].b;
        if (!r.visible) {
            away.insert(away.end(), {a, b});
            continue;
        }
        visible.insert(visible.end(), {r.a, r.b});
        if (a != r.a) away.insert(away.end(), {a, r.a});
        if (b != r.b) away.insert(away.end(), {r.b, b});
    }
    rec.points("discarded", away, Shape::Segments, Role::Discarded);
    rec.points("clipped", visible, Shape::Segments, Role::Result);
    rec.points(d.numbers);
    for (std::size_t i = 0; i < clipped.size(); ++i) {
        const std::uint8_t c1 = outcode(sc.segments[i].a, sc.window), c2 = outcode(sc.segments[i].b, sc.window);
        const int thesis = thesisCase(c1, c2);
        const std::string n = std::to_string(i + 1);
        DecisionRecord row{"summary_row",
                           {{"n", n},
                            {"code1", outcodeBits(c1)},
                            {"code2", outcodeBits(c2)},
                            {"or", outcodeBits(c1 | c2)},
                            {"and", outcodeBits(c1 & c2)},
                            {"cuts", clipped[i].edges},
                            {"part", clipped[i].part}},
                           "case" + std::to_string(thesis),
                           "seg" + n + ".result"};
        rec.decision(std::move(row));
    }
}

class ClippingLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L02"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> none;
        return none;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"window",           "regions",         "clip_outcodes",    "clip_or_zero",      "clip_or_nonzero",
                "clip_and_outside", "clip_and_partly", "clip_and_maybe",   "clip_edge_inside",  "clip_edge_outside",
                "clip_edge_again",  "clip_result_whole", "clip_result_part", "clip_result_cross", "clip_result_none",
                "clip_result_none_after_cut",
                "summary"};
    }

    Scene defaultScene() const override { return figure26(); }

    void run(const Params&, const Scene& scene, Recorder& rec) const override
    {
        const auto* given = std::get_if<ClipScene>(&scene);
        if (!given) return run({}, figure26(), rec);
        const ClipScene& sc = *given;
        StepOptions editable;
        editable.dragHandles = true;
        editable.frame = "scene"; // one view of the window and the segments: nothing moves but what is dragged
        rec.setStepDefaults(editable);
        const Drawing d = rec.tracing() ? drawing(sc) : Drawing{}; // a silent run draws nothing
        windowStep(rec, sc, d);
        regionsStep(rec, sc, d);
        const std::vector<Clipped> clipped = segmentSteps(rec, sc);
        summaryStep(rec, sc, d, clipped);
    }

    std::vector<Handle> handles(const Scene& scene, const Step* step) const override
    {
        std::vector<Handle> out;
        const auto* s = std::get_if<ClipScene>(&scene);
        if (!s) return out;
        const auto c = corners(s->window);
        const char* names[4] = {"window.x0y0", "window.x1y0", "window.x1y1", "window.x0y1"};
        for (int i = 0; i < 4; ++i) out.push_back({names[i], c[static_cast<std::size_t>(i)]});
        // On a segment's own steps only that segment's ends can be dragged.
        std::size_t only = s->segments.size();
        if (step)
            for (const auto& [k, v] : step->vars)
                if (k == "segment") only = static_cast<std::size_t>(std::atoi(v.c_str()) - 1);
        for (std::size_t i = 0; i < s->segments.size(); ++i) {
            if (only < s->segments.size() && i != only) continue;
            out.push_back({"segment." + std::to_string(i) + ".a", s->segments[i].a});
            out.push_back({"segment." + std::to_string(i) + ".b", s->segments[i].b});
        }
        return out;
    }

    bool moveHandle(Scene& scene, std::string_view id, Vec2 to) const override
    {
        auto* s = std::get_if<ClipScene>(&scene);
        if (!s || !std::isfinite(to.x) || !std::isfinite(to.y)) return false;
        to = clampToCoordinateLimit(to);
        const std::string h(id);
        if (h.rfind("window.", 0) == 0 && h.size() == 11) {
            // A corner keeps the window a window: its sides stay at least a little apart.
            Rect& w = s->window;
            const double gap = 1e-3 * std::max(1.0, std::max(w.width(), w.height()));
            if (h[8] == '0')
                w.xmin = std::min(to.x, w.xmax - gap);
            else
                w.xmax = std::max(to.x, w.xmin + gap);
            if (h[10] == '0')
                w.ymin = std::min(to.y, w.ymax - gap);
            else
                w.ymax = std::max(to.y, w.ymin + gap);
            return true;
        }
        if (h.rfind("segment.", 0) == 0) {
            const std::size_t dot = h.find('.', 8);
            if (dot == std::string::npos) return false;
            const std::size_t i = static_cast<std::size_t>(std::atoi(h.substr(8, dot - 8).c_str()));
            if (i >= s->segments.size()) return false;
            (h.substr(dot + 1) == "a" ? s->segments[i].a : s->segments[i].b) = to;
            return true;
        }
        return false;
    }
};

} // namespace

const LessonProgram& clippingLesson()
{
    static const ClippingLesson lesson;
    return lesson;
}

} // namespace cg
