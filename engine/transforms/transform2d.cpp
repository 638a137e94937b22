#include "transforms/transform2d.hpp"

#include "core/angles.hpp"

namespace cg {

namespace {
const std::string minus = "\u2212"; // the printed minus sign, not a hyphen
}

Mat2 scale2(double A, double D) { return Mat2{{A, 0, 0, D}}; }
Mat2 reflectAboutYAxis2() { return Mat2{{-1, 0, 0, 1}}; }
Mat2 reflectAboutXAxis2() { return Mat2{{1, 0, 0, -1}}; }

Mat2 rotate2(double thetaDeg)
{
    const double c = cosDeg(thetaDeg), s = sinDeg(thetaDeg);
    return Mat2{{c, s, -s, c}};
}

Mat3 translate(double L, double M) { return Mat3{{1, 0, 0, 0, 1, 0, L, M, 1}}; }
Mat3 scale(double A, double D) { return Mat3{{A, 0, 0, 0, D, 0, 0, 0, 1}}; }

Mat3 rotate(double thetaDeg)
{
    const double c = cosDeg(thetaDeg), s = sinDeg(thetaDeg);
    return Mat3{{c, s, 0, -s, c, 0, 0, 0, 1}};
}

std::vector<Vec2> translateByAddition(std::span<const Vec2> pts, Vec2 by)
{
    std::vector<Vec2> out;
    out.reserve(pts.size());
    for (Vec2 v : pts) out.push_back(v + by);
    return out;
}

FixedPoint checkFixedPoint(Vec2 p, const Mat3& M)
{
    const Vec2 q = apply(p, M);
    // Relative to the point's size: a point far out moves by rounding alone.
    return {q, length(q - p) <= 1e-9 * (1 + length(p))};
}

namespace {

// rotate(θ) with another bottom row: the products of §2.1.3 keep the rotation and differ there.
Symbolic withBottomRow(Symbolic rotation, std::string x, std::string y)
{
    rotation[6] = std::move(x);
    rotation[7] = std::move(y);
    return rotation;
}

} // namespace

Symbolic rotateAfterTranslateSymbolic(const std::string& L, const std::string& M, const std::string& t)
{
    const std::string c = "cos " + t, s = "sin " + t;
    return withBottomRow(rotateSymbolic(t), L + " " + c + " \u2212 " + M + " " + s, L + " " + s + " + " + M + " " + c);
}

Symbolic rotateAboutMinusSymbolic(const std::string& L, const std::string& M, const std::string& t)
{
    const std::string c = "cos " + t, s = "sin " + t;
    return withBottomRow(rotateSymbolic(t), L + " " + c + " \u2212 " + M + " " + s + " \u2212 " + L,
                         L + " " + s + " + " + M + " " + c + " \u2212 " + M);
}

Symbolic rotateAboutSymbolic(const std::string& L, const std::string& M, const std::string& t)
{
    const std::string c = "cos " + t, s = "sin " + t;
    return withBottomRow(rotateSymbolic(t), L + " \u2212 " + L + " " + c + " + " + M + " " + s,
                         M + " \u2212 " + L + " " + s + " \u2212 " + M + " " + c);
}

Symbolic scaleAboutMinusSymbolic(const std::string& L, const std::string& M, const std::string& sx,
                                 const std::string& sy)
{
    return byRows({
        {sx, "0", "0"},
        {"0", sy, "0"},
        {L + "\u00b7" + sx + " \u2212 " + L, M + "\u00b7" + sy + " \u2212 " + M, "1"},
    });
}

std::vector<Vec2> rotationArc(Vec2 c, Vec2 p, double thetaDeg, int n)
{
    std::vector<Vec2> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) {
        // Turning about c: c to the origin first, turn, then back (row vectors: left acts first).
        const Mat3 about = translate(-c.x, -c.y) * rotate(thetaDeg * i / n) * translate(c.x, c.y);
        out.push_back(apply(p, about));
    }
    return out;
}

double signedArea(std::span<const Vec2> outline)
{
    double twice = 0;
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const Vec2 a = outline[i], b = outline[(i + 1) % outline.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return twice / 2;
}

std::vector<Vec2> outlineDirection(std::span<const Vec2> outline, double from, double to)
{
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const Vec2 a = outline[i], b = outline[(i + 1) % outline.size()];
        out.push_back(lerp(a, b, from));
        out.push_back(lerp(a, b, to));
    }
    return out;
}

std::vector<Vec2> outsideVertices(std::span<const Vec2> outline, double d)
{
    // The outward normal of an edge a → b is its direction turned clockwise for a
    // counter-clockwise outline, anticlockwise for a clockwise one; a vertex goes out along the
    // sum of its two edges' normals (at a right angle, d along each).
    const double side = signedArea(outline) >= 0 ? 1 : -1;
    const std::size_t n = outline.size();
    auto normal = [&](Vec2 a, Vec2 b) {
        const Vec2 e = b - a;
        const double len = length(e);
        // Divided one by one: 1 / len overflows for an edge as short as the smallest double.
        return len > 0 ? Vec2{side * (e.y / len), side * (-e.x / len)} : Vec2{};
    };
    std::vector<Vec2> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 prev = outline[(i + n - 1) % n], here = outline[i], next = outline[(i + 1) % n];
        out.push_back(here + d * (normal(prev, here) + normal(here, next)));
    }
    return out;
}

std::string negated(const std::string& symbol)
{
    if (symbol.rfind(minus, 0) == 0) return symbol.substr(minus.size());
    if (symbol == "0") return symbol;
    return minus + symbol;
}

Symbolic scale2Symbolic(const std::string& A, const std::string& D) { return {A, "0", "0", D}; }
Symbolic reflectAboutYAxis2Symbolic() { return {minus + "1", "0", "0", "1"}; }
Symbolic reflectAboutXAxis2Symbolic() { return {"1", "0", "0", minus + "1"}; }

Symbolic rotate2Symbolic(const std::string& t) { return {"cos " + t, "sin " + t, minus + "sin " + t, "cos " + t}; }

Symbolic translateSymbolic(const std::string& L, const std::string& M)
{
    return {"1", "0", "0", "0", "1", "0", L, M, "1"};
}

Symbolic scaleSymbolic(const std::string& A, const std::string& D) { return {A, "0", "0", "0", D, "0", "0", "0", "1"}; }

Symbolic rotateSymbolic(const std::string& t)
{
    return {"cos " + t, "sin " + t, "0", minus + "sin " + t, "cos " + t, "0", "0", "0", "1"};
}

} // namespace cg
