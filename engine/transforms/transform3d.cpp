#include "transforms/transform3d.hpp"

#include "core/angles.hpp"
#include "transforms/transform2d.hpp"

namespace cg {

namespace {
const std::string kMinus = "\u2212";
}

std::vector<Vec3> applyAll(std::span<const Vec3> pts, const Mat4& M)
{
    std::vector<Vec3> out;
    out.reserve(pts.size());
    for (Vec3 p : pts) out.push_back(apply(p, M));
    return out;
}

Mat4 translate3(double L, double M, double N) { return Mat4{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, L, M, N, 1}}; }
Mat4 scale3(double A, double E, double I) { return Mat4{{A, 0, 0, 0, 0, E, 0, 0, 0, 0, I, 0, 0, 0, 0, 1}}; }
Mat4 reflectXY() { return scale3(1, 1, -1); }
Mat4 reflectYZ() { return scale3(-1, 1, 1); }
Mat4 reflectXZ() { return scale3(1, -1, 1); }

Mat4 rotateZ(double deg)
{
    const double c = cosDeg(deg), s = sinDeg(deg);
    return Mat4{{c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
}

Mat4 rotateX(double deg)
{
    const double c = cosDeg(deg), s = sinDeg(deg);
    return Mat4{{1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1}};
}

Mat4 rotateY(double deg)
{
    const double c = cosDeg(deg), s = sinDeg(deg);
    return Mat4{{c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1}};
}

Symbolic translate3Symbolic(const std::string& L, const std::string& M, const std::string& N)
{
    return {"1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", L, M, N, "1"};
}

Symbolic scale3Symbolic(const std::string& A, const std::string& E, const std::string& I)
{
    return {A, "0", "0", "0", "0", E, "0", "0", "0", "0", I, "0", "0", "0", "0", "1"};
}

Symbolic reflectXYSymbolic() { return scale3Symbolic("1", "1", kMinus + "1"); }
Symbolic reflectYZSymbolic() { return scale3Symbolic(kMinus + "1", "1", "1"); }
Symbolic reflectXZSymbolic() { return scale3Symbolic("1", kMinus + "1", "1"); }

Symbolic rotateZSymbolic(const std::string& t)
{
    const std::string c = "cos " + t, s = "sin " + t;
    return {c, s, "0", "0", kMinus + s, c, "0", "0", "0", "0", "1", "0", "0", "0", "0", "1"};
}

Symbolic rotateXSymbolic(const std::string& t)
{
    const std::string c = "cos " + t, s = "sin " + t;
    return {"1", "0", "0", "0", "0", c, s, "0", "0", kMinus + s, c, "0", "0", "0", "0", "1"};
}

Symbolic rotateYSymbolic(const std::string& t)
{
    const std::string c = "cos " + t, s = "sin " + t;
    return {c, "0", kMinus + s, "0", "0", "1", "0", "0", s, "0", c, "0", "0", "0", "0", "1"};
}

double determinant(const Mat4& m)
{
    // Laplace expansion along the first row of 3×3 minors.
    auto minor3 = [&m](int skipCol) {
        int cols[3], k = 0;
        for (int c = 0; c < 4; ++c)
            if (c != skipCol) cols[k++] = c;
        auto a = [&](int r, int c) { return m(r, cols[c]); };
        return a(1, 0) * (a(2, 1) * a(3, 2) - a(2, 2) * a(3, 1)) - a(1, 1) * (a(2, 0) * a(3, 2) - a(2, 2) * a(3, 0)) +
               a(1, 2) * (a(2, 0) * a(3, 1) - a(2, 1) * a(3, 0));
    };
    return m(0, 0) * minor3(0) - m(0, 1) * minor3(1) + m(0, 2) * minor3(2) - m(0, 3) * minor3(3);
}

std::array<Vec3, 3> turnedAxes(const Mat4& t)
{
    return {{{t(0, 0), t(0, 1), t(0, 2)}, {t(1, 0), t(1, 1), t(1, 2)}, {t(2, 0), t(2, 1), t(2, 2)}}};
}

Vec3 coordinatesAlong(Vec3 p, const std::array<Vec3, 3>& a) { return {dot(p, a[0]), dot(p, a[1]), dot(p, a[2])}; }

} // namespace cg
