// The sphere of §3.1 and the shading pieces of §3.2: 600 usable facets tiling the unit sphere,
// endpoints where the thesis's numbering puts them, New_System taking every endpoint 1 to the
// origin and its radius to +Z, and the direct level R̂ · v̂ on cases worked by hand.
#include "algorithms/sphere_level.hpp"
#include "core/angles.hpp"
#include "models/sphere_facets.hpp"
#include "transforms/transform3d.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cg {

namespace {

constexpr double kSin6 = 0.10452846326765347, kCos6 = 0.9945218953682733;

void expectNear(Vec3 a, Vec3 b, double tol)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// A direction through M's 3×3 part: turned, not moved.
Vec3 turn(Vec3 d, const Mat4& M)
{
    return {d.x * M(0, 0) + d.y * M(1, 0) + d.z * M(2, 0), d.x * M(0, 1) + d.y * M(1, 1) + d.z * M(2, 1),
            d.x * M(0, 2) + d.y * M(1, 2) + d.z * M(2, 2)};
}

void expectMatNear(const Mat4& a, const Mat4& b, double tol)
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a(r, c), b(r, c), tol) << r << "," << c;
}

// A trapezoid ring's area in closed form: (sum of parallel chords)/2 × the distance between them.
double closedFormArea()
{
    const double half = sphereSegmentDeg / 2;
    double total = 0;
    for (int r = 0; r < sphereRings; ++r) {
        const double a = 180 - sphereRingDeg * r, b = a - sphereRingDeg;
        const double chordA = 2 * sinDeg(a) * sinDeg(half), chordB = 2 * sinDeg(b) * sinDeg(half);
        const double h = std::hypot((sinDeg(a) - sinDeg(b)) * cosDeg(half), cosDeg(a) - cosDeg(b));
        total += sphereSegments * (chordA + chordB) / 2 * h;
    }
    return total;
}

} // namespace

TEST(SphereFacets, SixHundredNumberedInOrder)
{
    const auto all = sphereFacets();
    ASSERT_EQ(all.size(), 600u);
    for (int i = 1; i <= 600; ++i) {
        const SphereFacet& f = all[static_cast<std::size_t>(i - 1)];
        EXPECT_EQ(f.index, i);
        EXPECT_EQ(f.ring, (i - 1) / 20);
        EXPECT_EQ(f.segment, (i - 1) % 20);
    }
    EXPECT_THROW(sphereFacet(0), std::out_of_range);
    EXPECT_THROW(sphereFacet(601), std::out_of_range);
}

TEST(SphereFacets, EndpointsByHand)
{
    // Facet 1: polar 180°, the south pole.
    const SphereFacet f1 = sphereFacet(1);
    EXPECT_EQ(f1.polarDeg, 180);
    EXPECT_EQ(f1.azimuthDeg, -90);
    expectNear(f1.endpoint1, {0, 0, -1}, 1e-15);
    // Facet 21: the second ring, polar 174°, azimuth −90°: (0, −sin 6°, cos 174°).
    const SphereFacet f21 = sphereFacet(21);
    EXPECT_EQ(f21.polarDeg, 174);
    EXPECT_EQ(f21.azimuthDeg, -90);
    expectNear(f21.endpoint1, {0, -kSin6, -kCos6}, 1e-15);
    // Facet 35: ring 1, segment 14, azimuth −90 + 252 = 162°: sin 6°·(cos 162°, sin 162°), cos 174°.
    const SphereFacet f35 = sphereFacet(35);
    EXPECT_EQ(f35.azimuthDeg, 162);
    expectNear(f35.endpoint1, {-0.09941247612902043, 0.032301071545602376, -kCos6}, 1e-15);
    // Facet 581: the top ring, polar 6°, azimuth −90°: (0, −sin 6°, cos 6°).
    const SphereFacet f581 = sphereFacet(581);
    EXPECT_EQ(f581.polarDeg, 6);
    expectNear(f581.endpoint1, {0, -kSin6, kCos6}, 1e-15);
}

TEST(SphereFacets, PolarRingsAreTrianglesTheRestQuads)
{
    for (const SphereFacet& f : sphereFacets()) {
        const std::size_t n = (f.ring == 0 || f.ring == 29) ? 3 : 4;
        EXPECT_EQ(f.face.vertices.size(), n) << f.index;
        EXPECT_EQ(f.face.vertices.front(), f.endpoint1) << f.index; // endpoint 1 is the first corner
    }
    expectNear(sphereFacet(600).face.vertices.back(), {0, 0, 1}, 1e-15); // the north pole
}

TEST(SphereFacets, EveryFacetUsableAndFacingOut)
{
    for (const SphereFacet& f : sphereFacets()) {
        EXPECT_EQ(checkFace(f.face.vertices), FaceProblem::None) << f.index;
        EXPECT_GT(dot(f.normal, f.centre), 0) << f.index;
        EXPECT_GT(dot(firstEdges(f.face.vertices).n, f.centre), 0) << f.index;
        EXPECT_NEAR(length(f.normal), 1, 1e-14) << f.index;
        for (const Vec3& v : f.face.vertices) EXPECT_NEAR(length(v), 1, 1e-15) << f.index;
    }
}

TEST(SphereFacets, TileTheSphere)
{
    double sum = 0;
    for (const SphereFacet& f : sphereFacets()) sum += length(newellNormal(f.face.vertices)) / 2;
    EXPECT_NEAR(sum, closedFormArea(), 1e-12);
    // Inscribed, so a little short of the sphere's 4π: 12.4464 of 12.5664, 0.95% short.
    EXPECT_LT(sum, 4 * pi);
    EXPECT_GT(sum, 0.99 * 4 * pi);
}

TEST(SphereFacets, NormalAtEndpointOneIsNotTheFacetsOwn)
{
    // The thesis's normal, the radius through a corner, leans off the facet's own: 3.04° in the
    // polar rings, growing to 9.47° at the equator, where the 18° of azimuth are widest.
    for (const SphereFacet& f : sphereFacets()) {
        const double c = dot(f.endpoint1, f.normal);
        EXPECT_LT(c, cosDeg(3)) << f.index;
        EXPECT_GT(c, cosDeg(9.5)) << f.index;
    }
    EXPECT_NEAR(degrees(std::acos(dot(sphereFacet(1).endpoint1, sphereFacet(1).normal))), 3.0373, 1e-4);
    EXPECT_NEAR(degrees(std::acos(dot(sphereFacet(301).endpoint1, sphereFacet(301).normal))), 9.4714, 1e-4);
}

TEST(NewSystem, MatricesAsPrintedAreTurnsBackByTheAngles)
{
    // Under row vectors the printed T2 at θ is rotateZ(−θ) and T3 at φ is rotateY(−φ).
    for (int i : {1, 21, 35, 300, 581, 600}) {
        const SphereFacet f = sphereFacet(i);
        const NewSystem ns = newSystem(f);
        expectMatNear(ns.T2, rotateZ(-f.azimuthDeg), 1e-15);
        expectMatNear(ns.T3, rotateY(-f.polarDeg), 1e-15);
        expectMatNear(ns.T1, translate3(-f.endpoint1.x, -f.endpoint1.y, -f.endpoint1.z), 0);
    }
}

TEST(NewSystem, T2BringsTheRadiusToAzimuthZero)
{
    // Facet 35, azimuth 162°: after T2 the radius lies in the XZ plane with x = sin 174° > 0.
    const SphereFacet f = sphereFacet(35);
    expectNear(turn(f.endpoint1, newSystem(f).T2), {kSin6, 0, -kCos6}, 1e-15);
}

TEST(NewSystem, EndpointToOriginRadiusToZForAllFacets)
{
    for (const SphereFacet& f : sphereFacets()) {
        const Mat4 M = newSystem(f).composite();
        expectNear(apply(f.endpoint1, M), {0, 0, 0}, 1e-12);
        expectNear(turn(f.endpoint1, M), {0, 0, 1}, 1e-12);
    }
}

TEST(DirectLevel, NorthPoleLitAndSeenFromAbove)
{
    const Vec3 pole{0, 0, 1}, far{0, 0, 1e6};
    const DirectLevel d = directLevelAt(pole, pole, far, far);
    expectNear(d.R, {0, 0, 1}, 1e-15);
    expectNear(d.V, {0, 0, 1}, 1e-15);
    EXPECT_DOUBLE_EQ(d.cosine, 1);
    EXPECT_DOUBLE_EQ(d.lightDotN, 1);
    EXPECT_EQ(d.level, 255);
    // Seen from below: v̂ = −R̂, cosine −1, clamped to 0.
    const DirectLevel below = directLevelAt(pole, pole, far, {0, 0, -1e6});
    EXPECT_DOUBLE_EQ(below.cosine, -1);
    EXPECT_EQ(below.level, 0);
}

TEST(DirectLevel, TopFacetFromAboveLeansTwelveDegrees)
{
    // Facet 581's normal is 6° off Z: the light from far up Z reflects 12° off Z, so
    // level = round(255 cos 12°) = round(249.43) = 249.
    const Vec3 far{0, 0, 1e9};
    const DirectLevel d = directLevel(sphereFacet(581), far, far);
    EXPECT_NEAR(d.cosine, cosDeg(12), 1e-8);
    EXPECT_NEAR(d.lightDotN, kCos6, 1e-8);
    EXPECT_EQ(d.level, 249);
}

TEST(DirectLevel, LightAndViewAlongTheRadius)
{
    for (int i : {1, 21, 310, 581}) {
        const SphereFacet f = sphereFacet(i);
        const DirectLevel d = directLevel(f, 5 * f.endpoint1, 7 * f.endpoint1);
        EXPECT_NEAR(d.cosine, 1, 1e-14) << i;
        EXPECT_EQ(d.level, 255) << i;
    }
}

TEST(DirectLevel, LitFromBehindYetBright)
{
    // P = N = +X, light and view both behind at −X: l = −11 X, l·N̂ = −11, R = 2(−11)X + 11X = l.
    const Vec3 P{1, 0, 0};
    const DirectLevel d = directLevelAt(P, P, {-10, 0, 0}, {-10, 0, 0});
    EXPECT_DOUBLE_EQ(d.lightDotN, -1);
    expectNear(d.R, {-1, 0, 0}, 1e-15);
    EXPECT_EQ(d.level, 255);
}

TEST(DirectLevel, LightOrViewAtThePointGivesZero)
{
    const Vec3 P{0, 0, 1};
    EXPECT_EQ(directLevelAt(P, P, P, {0, 0, 5}).level, 0);
    EXPECT_EQ(directLevelAt(P, P, {0, 0, 5}, P).level, 0);
}

} // namespace cg
