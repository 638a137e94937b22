#include "algorithms/find_angle.hpp"

#include "core/angles.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

namespace {

// A direction through a turn's 3×3 part: R is a vector, not a point.
Vec3 turn(Vec3 d, const Mat4& M)
{
    return {d.x * M(0, 0) + d.y * M(1, 0) + d.z * M(2, 0), d.x * M(0, 1) + d.y * M(1, 1) + d.z * M(2, 1),
            d.x * M(0, 2) + d.y * M(1, 2) + d.z * M(2, 2)};
}

// The printed θ1 branches, in radians as the Pascal has them.
double thesisTheta1(Vec3 R)
{
    const double h = std::hypot(R.x, R.y);
    if (R.y > 0) return std::atan(R.z / h);
    if (R.y < 0) return pi - std::atan(R.z / h);
    return pi / 2; // "on Z": the print gives no other case for y = 0
}

// The printed θ2 branches.
double thesisTheta2(Vec3 R)
{
    if (R.x == 0) return 0; // in the YZ plane
    if (R.y > 0) return std::atan(R.x / R.y);
    if (R.y < 0) return -std::atan(R.x / R.y);
    return R.x > 0 ? pi / 2 : -pi / 2; // on ±X
}

FindAngle makeAngles(double theta1, double theta2, bool zFirst)
{
    FindAngle a;
    a.theta1Deg = degrees(theta1);
    a.theta2Deg = degrees(theta2);
    a.T4 = thesisT4(a.theta1Deg);
    a.T5 = thesisT5(a.theta2Deg);
    a.chain = zFirst ? a.T5 * a.T4 : a.T4 * a.T5;
    return a;
}

FindAngleChain runChain(const FindAngle& a, Vec3 R, Vec3 view)
{
    FindAngleChain c;
    c.angles = a;
    c.R = turn(R, a.chain);
    c.view = viewpointRotateXAndZNew(view, a);
    c.projection = projectionAndAdjust(c.view);
    return c;
}

} // namespace

Vec3 reflectZAxis(const SphereFacet& f, Vec3 light)
{
    const Vec3 p = apply(light, newSystem(f).composite());
    return {-p.x, -p.y, p.z};
}

Vec3 vectorReflect(Vec3 reflectedLightPoint)
{
    return reflectedLightPoint - Vec3{}; // from the new origin, endpoint 1
}

Vec3 viewpointInFacet(const SphereFacet& f, Vec3 view)
{
    return apply(view, newSystem(f).composite());
}

Mat4 thesisT4(double theta1Deg)
{
    const double c = cosDeg(theta1Deg), s = sinDeg(theta1Deg);
    return Mat4{{1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1}};
}

Mat4 thesisT5(double theta2Deg)
{
    const double c = cosDeg(theta2Deg), s = sinDeg(theta2Deg);
    return Mat4{{c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
}

Symbolic thesisT4Symbolic()
{
    return byRows({{"1", "0", "0", "0"},
                   {"0", "cos\u03b8\u2081", "\u2212sin\u03b8\u2081", "0"},
                   {"0", "sin\u03b8\u2081", "cos\u03b8\u2081", "0"},
                   {"0", "0", "0", "1"}});
}

Symbolic thesisT5Symbolic()
{
    return byRows({{"cos\u03b8\u2082", "sin\u03b8\u2082", "0", "0"},
                   {"\u2212sin\u03b8\u2082", "cos\u03b8\u2082", "0", "0"},
                   {"0", "0", "1", "0"},
                   {"0", "0", "0", "1"}});
}

FindAngle findAngleThesis(Vec3 R)
{
    return makeAngles(thesisTheta1(R), thesisTheta2(R), false);
}

FindAngle findAngleCorrected(Vec3 R)
{
    // θ2 first clears x and leaves y' = h; θ1 then clears z.
    return makeAngles(std::atan2(R.z, std::hypot(R.x, R.y)), std::atan2(R.x, R.y), true);
}

Vec3 viewpointRotateXAndZNew(Vec3 viewInFacet, const FindAngle& a)
{
    return apply(viewInFacet, a.chain);
}

Projection projectionAndAdjust(Vec3 viewFinal)
{
    const double n = length(viewFinal);
    Projection p;
    p.cosine = n == 0 ? 0 : viewFinal.y / n; // a view at the facet sees no direction
    p.level = static_cast<int>(std::lround(255 * std::max(0.0, p.cosine)));
    return p;
}

bool landsOnY(Vec3 v, double tol)
{
    const double n = length(v);
    if (n == 0) return false; // a zero R has no direction to land
    return v.y > 0 && std::abs(v.x / n) <= tol && std::abs(v.z / n) <= tol;
}

FindAngleResult findAngleSteps(const SphereFacet& f, Vec3 light, Vec3 view)
{
    FindAngleResult r;
    r.reflectedLight = reflectZAxis(f, light);
    r.R = vectorReflect(r.reflectedLight);
    r.view = viewpointInFacet(f, view);
    r.thesis = runChain(findAngleThesis(r.R), r.R, r.view);
    r.corrected = runChain(findAngleCorrected(r.R), r.R, r.view);
    r.direct = directLevel(f, light, view);
    return r;
}

} // namespace cg
