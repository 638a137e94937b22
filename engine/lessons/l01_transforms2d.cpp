// L01 · 2D transforms (§2.1.1–2.1.3, figs 2.1–2.4, fig 3.1): the 2×2 forms, translation as
// an addition, the 3×3 homogeneous forms, the composite T1·T2·T3 and the nested square.
#include "lessons/lessons.hpp"

#include "algorithms/nest_square.hpp"
#include "core/text.hpp"
#include "transforms/transform2d.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cg {

namespace {

const std::string kMinus = "\u2212";
const std::string kPrime = "p\u2032"; // p′: where the followed vertex goes
const std::string kTheta = "\u03b8";
constexpr double kGap = 0.22; // world units between a vertex and its number or name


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

    // The followed vertex p (the F's first) as a row of the values panel: [x y] for the 2×2 forms
    // of §2.1.1, [x y 1] for the 3×3 ones; its image p′ = p · factors…, the product's numbers.
    void followed(Vec2 p, int dim)
    {
        std::vector<double> v = {p.x, p.y};
        Symbolic sym = {"x", "y"};
        if (dim == 3) v.push_back(1), sym.push_back("1");
        rec.matrix(MatrixRecord{"p", 1, dim, v, sym, {}});
    }
    void image(const std::string& name, Vec2 q, int dim, std::vector<std::string> factors)
    {
        std::vector<double> v = {q.x, q.y};
        Symbolic sym = {"x\u2032", "y\u2032"};
        if (dim == 3) v.push_back(1), sym.push_back("1");
        rec.matrix(MatrixRecord{name, 1, dim, v, sym, std::move(factors)});
    }
    // p and p′ written beside the vertex they are, in the colour of the outline they are on.
    void nameVertex(const std::string& outline, std::span<const Vec2> pts, std::size_t i, std::string text,
                    Role role = Role::Result)
    {
        PointsRecord r{outline + "_name", 2, {}, Shape::Labels, role};
        const Vec2 at = outsideVertices(pts, kGap)[i];
        r.points.push_back(Vec3{at.x, at.y, 0});
        r.texts.push_back(std::move(text));
        rec.points(std::move(r));
    }
    // The vertices numbered 1 … n, and a small arrow along each edge: which way the outline runs.
    // Vertex 1 is the followed one: "1 (p)" on the original, "1 (p′)" on an image.
    void numberAndDirection(const std::string& outline, std::span<const Vec2> pts, Role role, const std::string& first)
    {
        PointsRecord r{outline + "_names", 2, {}, Shape::Labels, role};
        const auto at = outsideVertices(pts, kGap);
        for (std::size_t i = 0; i < at.size(); ++i) {
            r.points.push_back(Vec3{at[i].x, at[i].y, 0});
            r.texts.push_back(i == 0 ? "1 (" + first + ")" : std::to_string(i + 1));
        }
        rec.points(std::move(r));
        rec.points(outline, outlineDirection(pts), Shape::Arrows, role);
        // And the way it runs in words, beyond its edge away from the x axis: ↺ or ↻.
        double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
        for (Vec2 q : pts) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
        const bool ccw = signedArea(pts) > 0;
        PointsRecord w{outline + "_name", 2, {}, Shape::Labels, role};
        w.points.push_back(Vec3{(x0 + x1) / 2, y0 >= 0 || y1 > -y0 ? y1 + 0.6 : y0 - 0.6, 0});
        w.texts.push_back(ccw ? "\u21ba {winding.ccw}" : "\u21bb {winding.cw}");
        rec.points(std::move(w));
    }
    // A turn by θ about c drawn: the radii from c to p and to its image, the arc between them.
    void turn(Vec2 c, Vec2 p, double thetaDeg)
    {
        const auto arc = rotationArc(c, p, thetaDeg);
        const std::array<Vec2, 4> radii = {c, p, c, arc.back()};
        rec.points("radii", radii, Shape::Segments, Role::Reference);
        rec.points("turn", arc, Shape::Polyline, Role::Subject);
        const Vec2 mid = arc[arc.size() / 2] - c;
        const double r = length(mid);
        PointsRecord name{"turn_name", 2, {}, Shape::Labels, Role::Subject};
        const Vec2 at = r > 0 ? c + ((r + 0.45) / r) * mid : c + Vec2{0.45, 0.45};
        name.points.push_back(Vec3{at.x, at.y, 0});
        name.texts.push_back(kTheta + " = " + formatNumber(thetaDeg) + "\u00b0");
        rec.points(std::move(name));
    }
};

void figureStep(Run& r)
{
    r.rec.beginStep("figure");
    r.followed(r.F[0], 2);
    r.figure(Role::Subject);
    r.numberAndDirection("figure", r.F, Role::Subject, "p");
}

// §2.1.1: one 2×2 form applied to every vertex of the figure.
// The reflections number the vertices and show the outline's direction (counter-clockwise
// against clockwise is their claim); the rotation draws θ's arc from p to p′ about the origin.
enum class Extra { None, Numbers, Turn };

void twoByTwoStep(Run& r, const char* step, const char* name, const Mat2& m, Symbolic sym, const char* result,
                  Extra extra = Extra::None)
{
    const auto moved = applyAll(r.F, m);
    r.rec.beginStep(step);
    r.rec.matrix(name, m, std::move(sym));
    r.followed(r.F[0], 2);
    r.image(kPrime, moved[0], 2, {"p", name});
    r.figure(Role::Reference);
    r.rec.points(result, moved, Shape::Polygon, Role::Result);
    if (extra == Extra::Numbers) {
        r.numberAndDirection("figure", r.F, Role::Reference, "p");
        r.numberAndDirection(result, moved, Role::Result, kPrime);
    } else {
        r.nameVertex("figure", r.F, 0, "p", Role::Reference);
        r.nameVertex(result, moved, 0, kPrime);
    }
    if (extra == Extra::Turn) {
        r.rec.points("figure", outlineDirection(r.F), Shape::Arrows, Role::Reference);
        r.rec.points(result, outlineDirection(moved), Shape::Arrows, Role::Result);
        r.turn({0, 0}, r.F[0], r.theta);
    }
}

// §2.1.1.4: translation is an addition, (x + L, y + M); no 2×2 product gives it.
void translateAddStep(Run& r)
{
    const auto moved = translateByAddition(r.F, {r.L, r.M});
    r.rec.beginStep("translate_add");
    r.followed(r.F[0], 2);
    // No matrix: p′ = p + [L M], written as the sum it is.
    r.rec.matrix(MatrixRecord{kPrime, 1, 2, {moved[0].x, moved[0].y}, {"x + L", "y + M"}, {}});
    r.figure(Role::Reference);
    r.rec.points("translated", moved, Shape::Polygon, Role::Result);
    const std::array<Vec2, 2> offset = {r.F[0], moved[0]};
    r.rec.points("offset", offset, Shape::Arrows, Role::Subject);
    r.nameVertex("figure", r.F, 0, "p", Role::Reference);
    r.nameVertex("translated", moved, 0, kPrime);
}

// §2.1.2: with (x, y, 1) the same move is a product.
void homogeneousStep(Run& r)
{
    const Mat3 Tt = translate(r.L, r.M);
    const auto moved = applyAll(r.F, Tt);
    r.rec.beginStep("homogeneous");
    r.rec.matrix("Tt", Tt, translateSymbolic("L", "M"));
    r.followed(r.F[0], 3);
    r.image(kPrime, moved[0], 3, {"p", "Tt"});
    r.figure(Role::Reference);
    r.rec.points("translated", moved, Shape::Polygon, Role::Result);
    r.nameVertex("figure", r.F, 0, "p", Role::Reference);
    r.nameVertex("translated", moved, 0, kPrime);
}

void forms3x3Step(Run& r)
{
    const Mat3 Tt = translate(r.L, r.M), Ts = scale(r.sx, r.sy), Tr = rotate(r.theta);
    const auto t = applyAll(r.F, Tt), sc = applyAll(r.F, Ts), ro = applyAll(r.F, Tr);
    r.rec.beginStep("forms3x3");
    r.rec.matrix("Tt", Tt, translateSymbolic("L", "M"));
    r.rec.matrix("Ts", Ts, scaleSymbolic("sx", "sy"));
    r.rec.matrix("Tr", Tr, rotateSymbolic("\u03b8"));
    r.followed(r.F[0], 3);
    // Three images of p, one by each matrix; each is written p′ (NAME.symbol).
    r.image("p_Tt", t[0], 3, {"p", "Tt"});
    r.image("p_Ts", sc[0], 3, {"p", "Ts"});
    r.image("p_Tr", ro[0], 3, {"p", "Tr"});
    r.figure(Role::Reference);
    r.rec.points("translated", t, Shape::Polygon, Role::Result);
    r.rec.points("scaled", sc, Shape::Polygon, Role::Result);
    r.rec.points("rotated", ro, Shape::Polygon, Role::Result);
    r.nameVertex("figure", r.F, 0, "p", Role::Reference);
    r.nameVertex("translated", t, 0, "p\u00b7Tt");
    r.nameVertex("scaled", sc, 0, "p\u00b7Ts");
    r.nameVertex("rotated", ro, 0, "p\u00b7Tr");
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
    const auto a1 = applyAll(r.F, r.T1), a2 = applyAll(r.F, r.T12), a3 = applyAll(r.F, r.T);
    r.followed(r.F[0], 3);
    if (factors == 1) r.image(kPrime, a1[0], 3, {"p", "T1"});
    if (factors == 2) r.image(kPrime, a2[0], 3, {"p", "T1", "T2"});
    if (factors == 3) r.image(kPrime, a3[0], 3, {"p", "T"});
    r.figure(Role::Reference);
    r.nameVertex("figure", r.F, 0, "p", Role::Reference);
    const Role t1 = factors == 1 ? Role::Result : Role::Ghost;
    r.rec.points("after_t1", a1, Shape::Polygon, t1);
    if (factors == 1) r.nameVertex("after_t1", a1, 0, kPrime);
    if (factors == 2) r.nameVertex("after_t1", a1, 0, "p\u00b7T1", Role::Ghost);
    if (factors >= 2)
        r.rec.points("after_t2", a2, Shape::Polygon, factors == 2 ? Role::Result : Role::Ghost);
    if (factors == 2) {
        r.nameVertex("after_t2", a2, 0, kPrime);
        r.turn({0, 0}, a1[0], r.theta); // T2 turns about the origin, not about the F
    }
    if (factors >= 3) {
        r.rec.points("after_t3", a3, Shape::Polygon, Role::Result);
        r.nameVertex("after_t3", a3, 0, kPrime);
    }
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
    const auto moved = applyAll(r.F, r.T);
    r.followed(r.F[0], 3);
    r.image(kPrime, moved[0], 3, {"p", "T"});
    r.figure(Role::Reference);
    r.rec.points("after_t3", moved, Shape::Polygon, Role::Result);
    r.nameVertex("figure", r.F, 0, "p", Role::Reference);
    r.nameVertex("after_t3", moved, 0, kPrime);
    // T is the turn by θ about (−L, −M): p goes round it on an arc to p′.
    r.turn({-r.L, -r.M}, r.F[0], r.theta);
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
    const auto moved = applyAll(r.F, A);
    r.followed(r.F[0], 3);
    r.image(kPrime, moved[0], 3, {"p", "A"});
    r.figure(Role::Reference);
    r.rec.points("about_result", moved, Shape::Polygon, Role::Result);
    r.nameVertex("figure", r.F, 0, "p", Role::Reference);
    r.nameVertex("about_result", moved, 0, kPrime);
    r.turn({r.L, r.M}, r.F[0], r.theta);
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
    const auto moved = applyAll(r.F, TS);
    r.followed(r.F[0], 3);
    r.image(kPrime, moved[0], 3, {"p", "T"});
    r.figure(Role::Reference);
    r.rec.points("scaled_about", moved, Shape::Polygon, Role::Result);
    r.nameVertex("figure", r.F, 0, "p", Role::Reference);
    r.nameVertex("scaled_about", moved, 0, kPrime);
    // From the fixed point to p and to p′: across ×sx, up ×sy.
    const std::array<Vec2, 4> radii = {Vec2{-r.L, -r.M}, r.F[0], Vec2{-r.L, -r.M}, moved[0]};
    r.rec.points("radii", radii, Shape::Segments, Role::Reference);
    fixedPointCheck(r.rec, "minus_lm", {-r.L, -r.M}, TS);
}

// Fig 3.1: the nest. Each new corner is a fraction μ along an edge of the last square.
void nestSteps(Run& r)
{
    r.rec.beginStep("nest_one");
    const Mat3 N = nestMatrix(kNestCentre, r.mu, r.rec.tracer());
    r.rec.answer("N", N);
    const auto squares = nestSquares(kNestFirst, N, r.count);
    // The followed point here is the first square's first corner.
    const Vec2 p = kNestFirst[0];
    r.followed(p, 3);
    r.image(kPrime, squares[1][0], 3, {"p", "N"});
    r.rec.points("square0", kNestFirst, Shape::Polygon, Role::Reference);
    r.rec.points("at_mu", pointsAlongEdges(kNestFirst, r.mu), Shape::Markers, Role::Subject);
    r.rec.points("square1", squares[1], Shape::Polygon, Role::Result);
    r.nameVertex("square0", kNestFirst, 0, "p", Role::Reference);
    r.nameVertex("square1", squares[1], 0, kPrime);

    r.rec.beginStep("nest_many");
    r.rec.product("N", N, {"T1", "T2", "T3", "T4"}, nestMatrixSymbolic());
    // p′ = p · Nᵏ, k = count: written with the count as a power.
    std::string power = "N";
    for (char d : std::to_string(r.count)) {
        static const char* sup[] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                    "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
        power += sup[d - '0'];
    }
    const Vec2 last = squares.back()[0];
    r.followed(p, 3);
    r.image(kPrime, last, 3, {"p", power});
    std::vector<Vec2> all, corner;
    for (const Square& sq : squares) all.insert(all.end(), sq.begin(), sq.end()), corner.push_back(sq[0]);
    r.rec.points("squares", all, Shape::Polygons, Role::Result, 4);
    r.rec.points("corner_path", corner, Shape::Polyline, Role::Subject); // p, p·N, p·N², …
    PointsRecord names{"squares_names", 2, {}, Shape::Labels, Role::Result};
    const Vec2 out = p + Vec2{-kGap, -kGap};
    names.points = {Vec3{out.x, out.y, 0}, Vec3{last.x, last.y, 0}};
    names.texts = {"p", kPrime};
    r.rec.points(std::move(names));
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
        twoByTwoStep(r, "reflect_y", "RefY", reflectAboutYAxis2(), reflectAboutYAxis2Symbolic(), "reflected",
                     Extra::Numbers);
        twoByTwoStep(r, "reflect_x", "RefX", reflectAboutXAxis2(), reflectAboutXAxis2Symbolic(), "reflected",
                     Extra::Numbers);
        twoByTwoStep(r, "rotate", "R", rotate2(r.theta), rotate2Symbolic("\u03b8"), "rotated", Extra::Turn);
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
