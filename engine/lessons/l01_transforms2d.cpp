// L01 · 2D transforms (§2.1.1–2.1.3, figs 2.1–2.4, fig 3.1): the 2×2 forms, translation as
// an addition, the 3×3 homogeneous forms, the composite T1·T2·T3 and the nested square.
#include "lessons/lessons.hpp"

#include "algorithms/nest_square.hpp"
#include "transforms/transform2d.hpp"

#include <array>

namespace cg {

namespace {

const std::string kMinus = "\u2212";

// An asymmetric "F" so that a mirror image or a wrong turn cannot look right.
constexpr std::array<Vec2, 10> kFigure = {{
    {1, 1},
    {2, 1},
    {2, 2},
    {3, 2},
    {3, 3},
    {2, 3},
    {2, 4},
    {4, 4},
    {4, 5},
    {1, 5},
}};

// The first square of the nest (fig 3.1): centre (1, 1), half side 4, corners counter-clockwise.
constexpr Vec2 kNestCentre = {1, 1};
constexpr Square kNestFirst = {{{-3, -3}, {5, -3}, {5, 5}, {-3, 5}}};

// What every step of a run shares: the parameters, the figure and the chain T1·T2·T3.
struct Run {
    Recorder& rec;
    double theta, sx, sy, L, M, mu;
    int count;
    std::span<const Vec2> F{kFigure};
    Mat3 T1, T2, T3, T12, T;
    Symbolic symT1 = translateSymbolic("L", "M");
    Symbolic symT2 = rotateSymbolic("\u03b8");
    Symbolic symT3 = translateSymbolic(kMinus + "L", kMinus + "M");

    Run(const Params& p, Recorder& r)
        : rec(r), theta(p.at("theta")), sx(p.at("sx")), sy(p.at("sy")), L(p.at("L")), M(p.at("M")), mu(p.at("mu")),
          count(static_cast<int>(p.at("count"))), T1(translate(L, M)), T2(rotate(theta)), T3(translate(-L, -M)),
          T12(T1 * T2), T(T12 * T3)
    {}

    void figure(Role e) { rec.points("figure", F, Shape::Polygon, e); }
};

void figureStep(Run& r)
{
    r.rec.beginStep("figure");
    r.figure(Role::Subject);
}

// §2.1.1: one 2×2 form applied to every vertex of the figure.
void twoByTwoStep(Run& r, const char* step, const char* name, const Mat2& m, Symbolic sym, const char* result)
{
    r.rec.beginStep(step);
    r.rec.matrix(name, m, std::move(sym));
    r.figure(Role::Reference);
    r.rec.points(result, applyAll(r.F, m), Shape::Polygon, Role::Result);
}

// §2.1.1.4: translation is an addition, (x + L, y + M); no 2×2 product gives it.
void translateAddStep(Run& r)
{
    const auto moved = translateByAddition(r.F, {r.L, r.M});
    r.rec.beginStep("translate_add");
    r.figure(Role::Reference);
    r.rec.points("translated", moved, Shape::Polygon, Role::Result);
    const std::array<Vec2, 2> offset = {r.F[0], moved[0]};
    r.rec.points("offset", offset, Shape::Arrows, Role::Subject);
}

// §2.1.2: with (x, y, 1) the same move is a product.
void homogeneousStep(Run& r)
{
    const Mat3 Tt = translate(r.L, r.M);
    r.rec.beginStep("homogeneous");
    r.rec.matrix("Tt", Tt, translateSymbolic("L", "M"));
    r.figure(Role::Reference);
    r.rec.points("translated", applyAll(r.F, Tt), Shape::Polygon, Role::Result);
}

void forms3x3Step(Run& r)
{
    const Mat3 Tt = translate(r.L, r.M), Ts = scale(r.sx, r.sy), Tr = rotate(r.theta);
    r.rec.beginStep("forms3x3");
    r.rec.matrix("Tt", Tt, translateSymbolic("L", "M"));
    r.rec.matrix("Ts", Ts, scaleSymbolic("sx", "sy"));
    r.rec.matrix("Tr", Tr, rotateSymbolic("\u03b8"));
    r.figure(Role::Reference);
    r.rec.points("translated", applyAll(r.F, Tt), Shape::Polygon, Role::Result);
    r.rec.points("scaled", applyAll(r.F, Ts), Shape::Polygon, Role::Result);
    r.rec.points("rotated", applyAll(r.F, Tr), Shape::Polygon, Role::Result);
}

// §2.1.3: T = T1 · T2 · T3 as printed, T1 = translate(L, M) applied first; one factor a step.
void compositeStep(Run& r, int factors)
{
    const std::string c = "cos \u03b8", s = "sin \u03b8";
    r.rec.beginStep("composite_t" + std::to_string(factors));
    r.rec.options().frame = "composite"; // the stages stay where they were from step to step
    if (factors >= 1) r.rec.matrix("T1", r.T1, r.symT1);
    if (factors >= 2) r.rec.matrix("T2", r.T2, r.symT2);
    if (factors == 2)
        r.rec.product("T1\u00b7T2", r.T12, {"T1", "T2"}, rotateAfterTranslateSymbolic("L", "M", "\u03b8"));
    if (factors == 3) {
        r.rec.matrix("T3", r.T3, r.symT3);
        r.rec.product("T", r.T, {"T1", "T2", "T3"}, rotateAboutMinusSymbolic("L", "M", "\u03b8"));
        r.rec.answer("T", r.T);
    }
    r.figure(Role::Reference);
    const Role t1 = factors == 1 ? Role::Result : Role::Ghost;
    r.rec.points("after_t1", applyAll(r.F, r.T1), Shape::Polygon, t1);
    if (factors >= 2)
        r.rec.points("after_t2", applyAll(r.F, r.T12), Shape::Polygon,
                     factors == 2 ? Role::Result : Role::Ghost);
    if (factors >= 3) r.rec.points("after_t3", applyAll(r.F, r.T), Shape::Polygon, Role::Result);
}

// Does M leave p where it is? A decision the student can read: fixed or moved.
void fixedPointCheck(Recorder& rec, const char* which, Vec2 p, const Mat3& M)
{
    const FixedPoint f = checkFixedPoint(p, M);
    rec.decision(
        "fixed_point",
        {{"point", std::string(which)}, {"x", p.x}, {"y", p.y}, {"x_after", f.image.x}, {"y_after", f.image.y}},
        f.fixed ? "fixed" : "moved");
    const std::array<Vec2, 1> one = {p};
    rec.points(std::string("point_") + which, one, Shape::Markers,
               f.fixed ? Role::Subject : Role::Result);
    if (!f.fixed) {
        const std::array<Vec2, 2> path = {p, f.image};
        rec.points(std::string("move_") + which, path, Shape::Arrows, Role::Result);
    }
}

// Which point does T leave where it is? Under row vectors, (−L, −M), not (L, M).
void fixedPointStep(Run& r)
{
    r.rec.beginStep("fixed_point");
    r.rec.options().frame = "composite";
    r.rec.product("T", r.T, {"T1", "T2", "T3"}, rotateAboutMinusSymbolic("L", "M", "\u03b8"));
    r.figure(Role::Reference);
    r.rec.points("after_t3", applyAll(r.F, r.T), Shape::Polygon, Role::Result);
    fixedPointCheck(r.rec, "minus_lm", {-r.L, -r.M}, r.T);
    fixedPointCheck(r.rec, "plus_lm", {r.L, r.M}, r.T);
}

// Turning about (L, M) itself needs the other order: move (L, M) to the origin first.
void aboutLmStep(Run& r)
{
    const Mat3 A1 = translate(-r.L, -r.M), A3 = translate(r.L, r.M);
    const Mat3 A = A1 * r.T2 * A3;
    r.rec.beginStep("about_lm");
    r.rec.matrix("A1", A1, translateSymbolic(kMinus + "L", kMinus + "M"));
    r.rec.matrix("A2", r.T2, r.symT2);
    r.rec.matrix("A3", A3, translateSymbolic("L", "M"));
    r.rec.product("A", A, {"A1", "A2", "A3"}, rotateAboutSymbolic("L", "M", "\u03b8"));
    r.rec.answer("A", A);
    r.figure(Role::Reference);
    r.rec.points("about_result", applyAll(r.F, A), Shape::Polygon, Role::Result);
    fixedPointCheck(r.rec, "plus_lm", {r.L, r.M}, A);
}

// Scaling about a point is the same pattern, with the same fixed point (−L, −M).
void scaleAboutStep(Run& r)
{
    const Mat3 S = scale(r.sx, r.sy);
    const Mat3 TS = r.T1 * S * r.T3;
    r.rec.beginStep("scale_about");
    r.rec.matrix("T1", r.T1, r.symT1);
    r.rec.matrix("T2", S, scaleSymbolic("sx", "sy"));
    r.rec.matrix("T3", r.T3, r.symT3);
    r.rec.product("T", TS, {"T1", "T2", "T3"}, scaleAboutMinusSymbolic("L", "M", "sx", "sy"));
    r.figure(Role::Reference);
    r.rec.points("scaled_about", applyAll(r.F, TS), Shape::Polygon, Role::Result);
    fixedPointCheck(r.rec, "minus_lm", {-r.L, -r.M}, TS);
}

// Fig 3.1: the nest. Each new corner is a fraction μ along an edge of the last square.
void nestSteps(Run& r)
{
    r.rec.beginStep("nest_one");
    const Mat3 N = nestMatrix(kNestCentre, r.mu, r.rec.tracer());
    r.rec.answer("N", N);
    const auto squares = nestSquares(kNestFirst, N, r.count);
    r.rec.points("square0", kNestFirst, Shape::Polygon, Role::Reference);
    r.rec.points("at_mu", pointsAlongEdges(kNestFirst, r.mu), Shape::Markers, Role::Subject);
    r.rec.points("square1", squares[1], Shape::Polygon, Role::Result);

    r.rec.beginStep("nest_many");
    r.rec.product("N", N, {"T1", "T2", "T3", "T4"}, nestMatrixSymbolic());
    std::vector<Vec2> all;
    for (const Square& sq : squares) all.insert(all.end(), sq.begin(), sq.end());
    r.rec.points("squares", all, Shape::Polygons, Role::Result, 4);
}

class Transforms2dLesson final : public LessonProgram {
public:
    std::string_view id() const override { return "L01"; }

    const std::vector<ParamSpec>& params() const override
    {
        static const std::vector<ParamSpec> specs = {
            {"theta", ParamKind::Angle, -360, 360, 30, 5}, {"sx", ParamKind::Real, -4, 4, 2, 0.1},
            {"sy", ParamKind::Real, -4, 4, 0.5, 0.1},      {"L", ParamKind::Real, -10, 10, 3, 0.5},
            {"M", ParamKind::Real, -10, 10, 2, 0.5},       {"mu", ParamKind::Real, 0.01, 0.99, 0.1, 0.01},
            {"count", ParamKind::Integer, 1, 60, 15, 1},
        };
        return specs;
    }

    std::vector<std::string> stepKinds() const override
    {
        return {"figure",      "scale",       "reflect_y",    "reflect_x",    "rotate",       "translate_add",
                "homogeneous", "forms3x3",    "composite_t1", "composite_t2", "composite_t3", "fixed_point",
                "about_lm",    "scale_about", "nest_one",     "nest_many"};
    }

    void run(const Params& p, const Scene&, Recorder& rec) const override
    {
        Run r(p, rec);
        figureStep(r);
        twoByTwoStep(r, "scale", "S", scale2(r.sx, r.sy), scale2Symbolic("sx", "sy"), "scaled");
        twoByTwoStep(r, "reflect_y", "RefY", reflectAboutYAxis2(), reflectAboutYAxis2Symbolic(), "reflected");
        twoByTwoStep(r, "reflect_x", "RefX", reflectAboutXAxis2(), reflectAboutXAxis2Symbolic(), "reflected");
        twoByTwoStep(r, "rotate", "R", rotate2(r.theta), rotate2Symbolic("\u03b8"), "rotated");
        translateAddStep(r);
        homogeneousStep(r);
        forms3x3Step(r);
        compositeStep(r, 1);
        compositeStep(r, 2);
        compositeStep(r, 3);
        fixedPointStep(r);
        aboutLmStep(r);
        scaleAboutStep(r);
        nestSteps(r);
    }
};

} // namespace

const LessonProgram& transforms2dLesson()
{
    static const Transforms2dLesson lesson;
    return lesson;
}

} // namespace cg
