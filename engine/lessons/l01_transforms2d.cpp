// L01 · 2D transforms (§2.1.1–2.1.3, figs 2.1–2.4, fig 3.1): the 2×2 forms, translation as
// an addition, the 3×3 homogeneous forms, the composite T1·T2·T3 and the nested square.
#include "lessons/lessons.hpp"

#include "algorithms/nest_square.hpp"
#include "transforms/transform2d.hpp"

#include <array>
#include <cmath>

namespace cg {

namespace {

const std::string kMinus = "\u2212";

// An asymmetric "F" so that a mirror image or a wrong turn cannot look right.
constexpr std::array<Vec2, 10> kFigure = {{
    {1, 1}, {2, 1}, {2, 2}, {3, 2}, {3, 3}, {2, 3}, {2, 4}, {4, 4}, {4, 5}, {1, 5},
}};

// The first square of the nest (fig 3.1): centre (1, 1), half side 4, corners counter-clockwise.
constexpr Vec2 kNestCentre = {1, 1};
constexpr Square kNestFirst = {{{-3, -3}, {5, -3}, {5, 5}, {-3, 5}}};

class Transforms2dLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L01"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"theta", ParamKind::Angle, -360, 360, 30, 5},
            {"sx", ParamKind::Real, -4, 4, 2, 0.1},
            {"sy", ParamKind::Real, -4, 4, 0.5, 0.1},
            {"L", ParamKind::Real, -10, 10, 3, 0.5},
            {"M", ParamKind::Real, -10, 10, 2, 0.5},
            {"mu", ParamKind::Real, 0.01, 0.99, 0.1, 0.01},
            {"count", ParamKind::Integer, 1, 60, 15, 1},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"figure",       "scale",        "reflect_y",    "reflect_x",
                "rotate",       "translate_add", "homogeneous", "forms3x3",
                "composite_t1", "composite_t2", "composite_t3", "fixed_point",
                "about_lm",     "scale_about",  "nest_one",     "nest_many"};
    }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        const double theta = p.at("theta"), sx = p.at("sx"), sy = p.at("sy");
        const double L = p.at("L"), M = p.at("M"), mu = p.at("mu");
        const int count = static_cast<int>(p.at("count"));
        const std::span<const Vec2> F{kFigure};

        rec.beginStep("figure");
        rec.points("figure", F, Shape::Polygon, Emphasis::Result);

        // §2.1.1: each 2×2 form, applied to every vertex of the figure.
        auto twoByTwo = [&](const char* step, const char* name, const Mat2& m, Symbolic sym,
                            const char* result) {
            rec.beginStep(step);
            rec.matrix(name, m, std::move(sym));
            rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
            rec.points(result, applyAll(F, m), Shape::Polygon, Emphasis::Result);
        };
        twoByTwo("scale", "S", scale2(sx, sy), scale2Symbolic("sx", "sy"), "scaled");
        twoByTwo("reflect_y", "RefY", reflectAboutYAxis2(), reflectAboutYAxis2Symbolic(), "reflected");
        twoByTwo("reflect_x", "RefX", reflectAboutXAxis2(), reflectAboutXAxis2Symbolic(), "reflected");
        twoByTwo("rotate", "R", rotate2(theta), rotate2Symbolic("\u03b8"), "rotated");

        // §2.1.1.4: translation is an addition, (x + L, y + M); no 2×2 product gives it.
        std::vector<Vec2> moved;
        for (Vec2 v : F) moved.push_back(v + Vec2{L, M});
        rec.beginStep("translate_add");
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("translated", moved, Shape::Polygon, Emphasis::Result);
        const std::array<Vec2, 2> offset = {F[0], moved[0]};
        rec.points("offset", offset, Shape::Arrows, Emphasis::Highlight);

        // §2.1.2: with (x, y, 1) the same move is a product.
        const Mat3 Tt = translate(L, M);
        rec.beginStep("homogeneous");
        rec.matrix("Tt", Tt, translateSymbolic("L", "M"));
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("translated", applyAll(F, Tt), Shape::Polygon, Emphasis::Result);

        rec.beginStep("forms3x3");
        const Mat3 Ts = scale(sx, sy), Tr = rotate(theta);
        rec.matrix("Tt", Tt, translateSymbolic("L", "M"));
        rec.matrix("Ts", Ts, scaleSymbolic("sx", "sy"));
        rec.matrix("Tr", Tr, rotateSymbolic("\u03b8"));
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("translated", applyAll(F, Tt), Shape::Polygon, Emphasis::Result);
        rec.points("scaled", applyAll(F, Ts), Shape::Polygon, Emphasis::Result);
        rec.points("rotated", applyAll(F, Tr), Shape::Polygon, Emphasis::Result);

        // §2.1.3: T = T1 · T2 · T3 as printed, T1 = translate(L, M) applied first.
        const Mat3 T1 = translate(L, M), T2 = rotate(theta), T3 = translate(-L, -M);
        const Mat3 T12 = T1 * T2, T = T12 * T3;
        const auto afterT1 = applyAll(F, T1), afterT12 = applyAll(F, T12), afterT = applyAll(F, T);
        const Symbolic symT1 = translateSymbolic("L", "M");
        const Symbolic symT2 = rotateSymbolic("\u03b8");
        const Symbolic symT3 = translateSymbolic(kMinus + "L", kMinus + "M");
        // Closed forms of the products: the 2×2 part is the turn, the bottom row the move.
        const std::string c = "cos \u03b8", s = "sin \u03b8";
        const Symbolic symT12 = {c, s, "0", kMinus + s, c, "0",
                                 "L " + c + " \u2212 M " + s, "L " + s + " + M " + c, "1"};
        const Symbolic symT = {c, s, "0", kMinus + s, c, "0",
                               "L " + c + " \u2212 M " + s + " \u2212 L", "L " + s + " + M " + c + " \u2212 M", "1"};

        rec.beginStep("composite_t1");
        rec.matrix("T1", T1, symT1);
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("after_t1", afterT1, Shape::Polygon, Emphasis::Result);

        rec.beginStep("composite_t2");
        rec.matrix("T1", T1, symT1);
        rec.matrix("T2", T2, symT2);
        rec.product("T1\u00b7T2", T12, {"T1", "T2"}, symT12);
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("after_t1", afterT1, Shape::Polygon, Emphasis::Intermediate);
        rec.points("after_t2", afterT12, Shape::Polygon, Emphasis::Result);

        rec.beginStep("composite_t3");
        rec.matrix("T1", T1, symT1);
        rec.matrix("T2", T2, symT2);
        rec.matrix("T3", T3, symT3);
        rec.product("T", T, {"T1", "T2", "T3"}, symT);
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("after_t1", afterT1, Shape::Polygon, Emphasis::Intermediate);
        rec.points("after_t2", afterT12, Shape::Polygon, Emphasis::Intermediate);
        rec.points("after_t3", afterT, Shape::Polygon, Emphasis::Result);

        // Which point does T leave where it is? Under row vectors, (−L, −M), not (L, M).
        rec.beginStep("fixed_point");
        rec.product("T", T, {"T1", "T2", "T3"}, symT);
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("after_t3", afterT, Shape::Polygon, Emphasis::Result);
        fixedPointCheck(rec, "minus_lm", {-L, -M}, T);
        fixedPointCheck(rec, "plus_lm", {L, M}, T);

        // Turning about (L, M) itself needs the other order: move (L, M) to the origin first.
        const Mat3 A1 = translate(-L, -M), A3 = translate(L, M);
        const Mat3 A = A1 * T2 * A3;
        rec.beginStep("about_lm");
        rec.matrix("A1", A1, translateSymbolic(kMinus + "L", kMinus + "M"));
        rec.matrix("A2", T2, symT2);
        rec.matrix("A3", A3, translateSymbolic("L", "M"));
        rec.product("A", A, {"A1", "A2", "A3"},
                    {c, s, "0", kMinus + s, c, "0", "L \u2212 L " + c + " + M " + s,
                     "M \u2212 L " + s + " \u2212 M " + c, "1"});
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("about_result", applyAll(F, A), Shape::Polygon, Emphasis::Result);
        fixedPointCheck(rec, "plus_lm", {L, M}, A);

        // Scaling about a point is the same pattern, with the same fixed point (−L, −M).
        const Mat3 S2 = scale(sx, sy);
        const Mat3 TS = T1 * S2 * T3;
        rec.beginStep("scale_about");
        rec.matrix("T1", T1, symT1);
        rec.matrix("T2", S2, scaleSymbolic("sx", "sy"));
        rec.matrix("T3", T3, symT3);
        rec.product("T", TS, {"T1", "T2", "T3"},
                    {"sx", "0", "0", "0", "sy", "0", "L sx \u2212 L", "M sy \u2212 M", "1"});
        rec.points("figure", F, Shape::Polygon, Emphasis::Reference);
        rec.points("scaled_about", applyAll(F, TS), Shape::Polygon, Emphasis::Result);
        fixedPointCheck(rec, "minus_lm", {-L, -M}, TS);

        // Fig 3.1: the nest. Each new corner is a fraction μ along an edge of the last square.
        rec.beginStep("nest_one");
        const Mat3 N = nestMatrix(kNestCentre, mu, &rec);
        const auto squares = nestSquares(kNestFirst, N, count);
        std::vector<Vec2> atMu;
        for (std::size_t i = 0; i < 4; ++i) atMu.push_back(lerp(kNestFirst[i], kNestFirst[(i + 1) % 4], mu));
        rec.points("square0", kNestFirst, Shape::Polygon, Emphasis::Reference);
        rec.points("at_mu", atMu, Shape::Markers, Emphasis::Highlight);
        rec.points("square1", squares[1], Shape::Polygon, Emphasis::Result);

        rec.beginStep("nest_many");
        rec.product("N", N, {"T1", "T2", "T3", "T4"}, nestMatrixSymbolic());
        std::vector<Vec2> all;
        for (const Square& sq : squares) all.insert(all.end(), sq.begin(), sq.end());
        rec.points("squares", all, Shape::Polygons, Emphasis::Result, 4);
    }

private:
    // Does M leave p where it is? A decision the student can read: fixed or moved.
    static void fixedPointCheck(Recorder& rec, const char* which, Vec2 p, const Mat3& M)
    {
        const Vec2 q = apply(p, M);
        const double d = std::hypot(q.x - p.x, q.y - p.y);
        const bool fixed = d <= 1e-9 * (1 + std::hypot(p.x, p.y));
        rec.decision("fixed_point",
                     {{"point", std::string(which)}, {"x", p.x}, {"y", p.y}, {"x_after", q.x},
                      {"y_after", q.y}},
                     fixed ? "fixed" : "moved");
        const std::array<Vec2, 1> one = {p};
        rec.points(std::string("point_") + which, one, Shape::Markers,
                   fixed ? Emphasis::Highlight : Emphasis::Intermediate);
        if (!fixed) {
            const std::array<Vec2, 2> path = {p, q};
            rec.points(std::string("move_") + which, path, Shape::Arrows, Emphasis::Intermediate);
        }
    }
};

} // namespace

const LessonProgram& transforms2dLesson()
{
    static const Transforms2dLesson lesson;
    return lesson;
}

} // namespace cg
