// Routines 2–7 of §3.2 (Reflect_Z_Axis … Projection_and_Adjust): Find_Angle as printed and
// corrected, on cases worked by hand, on all 600 facets under seeded random lights and views,
// and against the direct level R̂ · v̂; and how often the printed reading misses +Y in the four
// configurations of fig 3.13.
#include "algorithms/find_angle.hpp"
#include "core/angles.hpp"
#include "models/sphere_facets.hpp"
#include "transforms/spherical.hpp"
#include "transforms/transform3d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

namespace cg {

namespace {

constexpr double kTol = 1e-9;
// Fig 3.13 prints only the angles; the thesis gives no distance, so 10 radii for both.
constexpr double kDistance = 10;

void expectNear(Vec3 a, Vec3 b, double tol)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// R through a chain's 3×3 part, as findAngleSteps does it.
Vec3 turned(Vec3 R, const FindAngle& a)
{
    return apply(R, a.chain) - apply(Vec3{}, a.chain);
}

struct Config {
    double viewTheta, viewPhi, lightTheta, lightPhi;
    Vec3 view() const { return toRectangular({kDistance, viewTheta, viewPhi}); }
    Vec3 light() const { return toRectangular({kDistance, lightTheta, lightPhi}); }
};

// Fig 3.13's four: (view θ, φ; light θ, φ), degrees.
constexpr Config kFig313[] = {{0, 90, -45, 135}, {56, 56, 60, 50}, {0, 90, -45, 45}, {-45, 120, -45, 135}};

int thesisMisses(const Config& c)
{
    int misses = 0;
    for (const SphereFacet& f : sphereFacets())
        if (!findAngleSteps(f, c.light(), c.view()).thesis.landsOnY(kTol)) ++misses;
    return misses;
}

// A seeded random position 2 to 20 radii from the centre, in any direction.
Vec3 randomPosition(std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(-1, 1), d(2, 20);
    Vec3 v;
    do v = {u(rng), u(rng), u(rng)};
    while (length(v) < 0.1 || length(v) > 1);
    return (d(rng) / length(v)) * v;
}

} // namespace

// R already on +Y: nothing to turn, both readings give θ1 = θ2 = 0.
TEST(FindAngle, AlongPlusYNeedsNoTurn)
{
    for (const FindAngle& a : {findAngleThesis({0, 2, 0}), findAngleCorrected({0, 2, 0})}) {
        EXPECT_DOUBLE_EQ(a.theta1Deg, 0);
        EXPECT_DOUBLE_EQ(a.theta2Deg, 0);
        expectNear(turned({0, 2, 0}, a), {0, 2, 0}, 1e-15);
    }
}

// R on +Z: the print's "π/2 on Z" for θ1, θ2 = 0 in the YZ plane; T4 by 90° takes Z to Y.
TEST(FindAngle, AlongPlusZTurnsNinetyAboutX)
{
    for (const FindAngle& a : {findAngleThesis({0, 0, 3}), findAngleCorrected({0, 0, 3})}) {
        EXPECT_DOUBLE_EQ(a.theta1Deg, 90);
        EXPECT_DOUBLE_EQ(a.theta2Deg, 0);
        expectNear(turned({0, 0, 3}, a), {0, 3, 0}, 1e-15);
    }
}

// R on −Y: printed θ1 = π, a half turn about X; corrected θ2 = 180, a half turn about Z.
TEST(FindAngle, AlongMinusYIsAHalfTurn)
{
    const FindAngle t = findAngleThesis({0, -1, 0}), c = findAngleCorrected({0, -1, 0});
    EXPECT_DOUBLE_EQ(t.theta1Deg, 180);
    EXPECT_DOUBLE_EQ(t.theta2Deg, 0);
    EXPECT_DOUBLE_EQ(c.theta1Deg, 0);
    EXPECT_DOUBLE_EQ(c.theta2Deg, 180);
    expectNear(turned({0, -1, 0}, t), {0, 1, 0}, 1e-15);
    expectNear(turned({0, -1, 0}, c), {0, 1, 0}, 1e-15);
}

// R on +X: printed θ1 = π/2 (y = 0) leaves X alone, θ2 = π/2 then takes X to Y.
TEST(FindAngle, AlongPlusXTurnsNinetyAboutZ)
{
    const FindAngle t = findAngleThesis({1, 0, 0}), c = findAngleCorrected({1, 0, 0});
    EXPECT_DOUBLE_EQ(t.theta1Deg, 90);
    EXPECT_DOUBLE_EQ(t.theta2Deg, 90);
    EXPECT_DOUBLE_EQ(c.theta1Deg, 0);
    EXPECT_DOUBLE_EQ(c.theta2Deg, 90);
    expectNear(turned({1, 0, 0}, t), {0, 1, 0}, 1e-15);
    expectNear(turned({1, 0, 0}, c), {0, 1, 0}, 1e-15);
}

// R = (1, 1, 1), off every plane: θ1 = arctan(1/√2), θ2 = 45° in both; T4 first leaves
// z' = (√2 − 1)/√3 ≠ 0, where T5 first gives (0, √2, 1) and then T4 gives (0, √3, 0).
TEST(FindAngle, OffThePlanesOnlyTheZTurnFirstLands)
{
    const FindAngle t = findAngleThesis({1, 1, 1}), c = findAngleCorrected({1, 1, 1});
    const double theta1 = degrees(std::atan(1 / std::sqrt(2.0)));
    EXPECT_NEAR(t.theta1Deg, theta1, 1e-12);
    EXPECT_NEAR(c.theta1Deg, theta1, 1e-12);
    EXPECT_NEAR(t.theta2Deg, 45, 1e-12);
    EXPECT_NEAR(c.theta2Deg, 45, 1e-12);
    EXPECT_FALSE(landsOnY(turned({1, 1, 1}, t), kTol));
    EXPECT_NEAR(turned({1, 1, 1}, t).z, (std::sqrt(2.0) - 1) / std::sqrt(3.0), 1e-12);
    expectNear(apply({1, 1, 1}, c.T5), {0, std::sqrt(2.0), 1}, 1e-12);
    expectNear(turned({1, 1, 1}, c), {0, std::sqrt(3.0), 0}, 1e-12);
}

// The printed θ2 for y < 0 is wrong even with the Z turn first: −arctan(x/y) leaves x' = −2xy/h.
TEST(FindAngle, PrintedMinusYBranchOfTheta2MissesWithZFirst)
{
    const Vec3 R{1, -1, 0};
    const Mat4 T5 = findAngleThesis(R).T5;
    EXPECT_NEAR(apply(R, T5).x, 2 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(apply(R, findAngleCorrected(R).T5).x, 0, 1e-12);
}

// Reflect_Z_Axis and Viewpoint at facet 1: the light and view through T1 · T2 · T3, the light
// then reflected about the facet's Z, its normal.
TEST(FindAngle, ReflectionIsAboutTheFacetsNormal)
{
    const SphereFacet f = sphereFacet(1);
    const Vec3 light{3, -2, 5}, view{-4, 1, 7};
    const Vec3 p = apply(light, newSystem(f).composite());
    const FindAngleResult r = findAngleSteps(f, light, view);
    expectNear(r.reflectedLight, {-p.x, -p.y, p.z}, 1e-15);
    expectNear(r.R, r.reflectedLight, 0);
    expectNear(r.view, apply(view, newSystem(f).composite()), 1e-15);
    // R is the light vector reflected about the normal: same length, same angle with Z.
    EXPECT_NEAR(length(r.R), length(light - f.endpoint1), 1e-12);
}

// Projection_and_Adjust: the cosine with the new Y axis, clamped at 0, rounded to 0…255.
TEST(FindAngle, ProjectionAndAdjustScalesTheCosine)
{
    EXPECT_EQ(projectionAndAdjust({0, 4, 0}).level, 255);
    EXPECT_EQ(projectionAndAdjust({3, 0, 0}).level, 0);
    EXPECT_EQ(projectionAndAdjust({0, -4, 0}).level, 0);
    EXPECT_EQ(projectionAndAdjust({}).level, 0);
    EXPECT_DOUBLE_EQ(projectionAndAdjust({0, 1, 1}).cosine, 1 / std::sqrt(2.0));
    EXPECT_EQ(projectionAndAdjust({0, 1, 1}).level, 180); // 180.31…
    EXPECT_EQ(projectionAndAdjust({0, 1, std::sqrt(3.0)}).level, 128); // 127.5 rounds up
}

// The corrected chain takes R̂ onto +Y on every facet, whatever the light and view.
TEST(FindAngle, CorrectedLandsOnYForAllFacets)
{
    std::mt19937 rng(3131);
    for (int trial = 0; trial < 8; ++trial) {
        const Vec3 light = randomPosition(rng), view = randomPosition(rng);
        for (const SphereFacet& f : sphereFacets()) {
            const FindAngleResult r = findAngleSteps(f, light, view);
            ASSERT_TRUE(r.corrected.landsOnY(kTol)) << "facet " << f.index << " trial " << trial;
            EXPECT_NEAR(length(r.corrected.R), length(r.R), 1e-12);
        }
    }
}

// The corrected level is the direct R̂ · v̂ up to rounding, on every facet, for fig 3.13's
// configurations and seeded random ones.
TEST(FindAngle, CorrectedAgreesWithDirectLevel)
{
    std::mt19937 rng(1988);
    std::vector<std::pair<Vec3, Vec3>> cases;
    for (const Config& c : kFig313) cases.push_back({c.light(), c.view()});
    for (int i = 0; i < 6; ++i) cases.push_back({randomPosition(rng), randomPosition(rng)});
    for (const auto& [light, view] : cases)
        for (const SphereFacet& f : sphereFacets()) {
            const FindAngleResult r = findAngleSteps(f, light, view);
            EXPECT_LE(std::abs(r.corrected.projection.level - r.direct.level), 1) << "facet " << f.index;
            EXPECT_NEAR(r.corrected.projection.cosine, r.direct.cosine, 1e-9) << "facet " << f.index;
        }
}

// How many of the 600 facets the printed reading fails to take R onto +Y, per fig 3.13 config.
TEST(FindAngle, ThesisMissesInFig313)
{
    // Every facet: T4 first leaves x alone, so R lands only in special cases (x = 0 in the
    // facet's system, or R on the X axis), and no facet meets one under fig 3.13's lights.
    for (const Config& c : kFig313) EXPECT_EQ(thesisMisses(c), 600);
}

// How many facets' printed level is more than 1 off the corrected (= direct) one, per config.
TEST(FindAngle, ThesisLevelsOffInFig313)
{
    const int expected[] = {159, 152, 159, 154};
    for (int k = 0; k < 4; ++k) {
        int off = 0;
        for (const SphereFacet& f : sphereFacets()) {
            const FindAngleResult r = findAngleSteps(f, kFig313[k].light(), kFig313[k].view());
            if (std::abs(r.thesis.projection.level - r.corrected.projection.level) > 1) ++off;
        }
        EXPECT_EQ(off, expected[k]) << "fig 3.13 configuration " << k + 1;
    }
}

// Facet 389 under fig 3.13's (view 56, 56; light 60, 50), lit from the front (L̂ · N̂ > 0):
// the printed chain leaves R far from +Y and the level at 18, where the corrected chain and
// the direct formula both give 221. Frozen as found.
TEST(FindAngle, RegressionFacet389Fig313Second)
{
    const Config c = kFig313[1];
    const FindAngleResult r = findAngleSteps(sphereFacet(389), c.light(), c.view());
    EXPECT_GT(r.direct.lightDotN, 0);
    expectNear(r.R, {2.7734421459321013, -0.8007344843395221, 8.5742802835908822}, 1e-12);
    EXPECT_NEAR(r.thesis.angles.theta1Deg, 108.60694272793879, 1e-10); // π − arctan: y < 0
    EXPECT_NEAR(r.thesis.angles.theta2Deg, 73.895775274733325, 1e-10);  // −arctan(x/y)
    expectNear(r.thesis.R, {-7.2833769692064028, 4.9895413494869807, -1.9769513092162105}, 1e-12);
    EXPECT_FALSE(r.thesis.landsOnY(kTol));
    EXPECT_TRUE(r.corrected.landsOnY(kTol));
    EXPECT_NEAR(r.thesis.projection.cosine, 0.069743798147402475, 1e-12);
    EXPECT_NEAR(r.corrected.projection.cosine, 0.86750871569103827, 1e-12);
    EXPECT_EQ(r.thesis.projection.level, 18);
    EXPECT_EQ(r.corrected.projection.level, 221);
    EXPECT_EQ(r.direct.level, 221);
}

} // namespace cg
