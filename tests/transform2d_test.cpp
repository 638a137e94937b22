// L01's matrices (§2.1.1–2.1.3) against values worked by hand, and the composite's fixed point.
#include "transforms/transform2d.hpp"

#include "core/angles.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace cg {

namespace {
void expectNear(Vec2 got, Vec2 want, double tol = 1e-12)
{
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
}
} // namespace

TEST(Transform2d, ScalingMultipliesEachCoordinate)
{
    // (x, y)·[[A, 0], [0, D]] = (Ax, Dy): (3, 4) with A = 2, D = 0.5 → (6, 2).
    const Mat2 S = scale2(2, 0.5);
    EXPECT_EQ(S, (Mat2{{2, 0, 0, 0.5}}));
    expectNear(apply(Vec2{3, 4}, S), {6, 2});
}

TEST(Transform2d, ReflectionsFlipOneCoordinate)
{
    expectNear(apply(Vec2{3, 2}, reflectAboutYAxis2()), {-3, 2});
    expectNear(apply(Vec2{3, 2}, reflectAboutXAxis2()), {3, -2});
    EXPECT_EQ(reflectAboutYAxis2(), (Mat2{{-1, 0, 0, 1}}));
    EXPECT_EQ(reflectAboutXAxis2(), (Mat2{{1, 0, 0, -1}}));
}

TEST(Transform2d, RotationIsCounterClockwise)
{
    // 90°: the x axis turns onto the y axis; (1, 1) → (−1, 1).
    expectNear(apply(Vec2{1, 0}, rotate2(90)), {0, 1});
    expectNear(apply(Vec2{1, 1}, rotate2(90)), {-1, 1});
    // 30°: (1, 1) → (cos30 − sin30, sin30 + cos30) = (0.3660…, 1.3660…).
    const double r3 = std::sqrt(3.0) / 2;
    expectNear(apply(Vec2{1, 1}, rotate2(30)), {r3 - 0.5, 0.5 + r3}, 1e-15);
    // The printed form [[cosθ, sinθ], [−sinθ, cosθ]] with exact entries at 90°.
    EXPECT_EQ(rotate2(90), (Mat2{{0, 1, -1, 0}}));
}

TEST(Transform2d, TranslationSitsInTheBottomRow)
{
    const Mat3 T = translate(3, 2);
    EXPECT_EQ(T, (Mat3{{1, 0, 0, 0, 1, 0, 3, 2, 1}}));
    expectNear(apply(Vec2{1, 1}, T), {4, 3});
}

TEST(Transform2d, HomogeneousFormsAgreeWithTheTwoByTwoForms)
{
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int i = 0; i < 200; ++i) {
        const Vec2 p{u(rng), u(rng)};
        const double a = u(rng), d = u(rng), t = u(rng) * 36;
        expectNear(apply(p, scale(a, d)), apply(p, scale2(a, d)), 1e-12);
        expectNear(apply(p, rotate(t)), apply(p, rotate2(t)), 1e-12);
    }
}

TEST(Transform2d, HomogeneousPointIsDividedByH)
{
    // A matrix whose last column makes H = 2: (x, y, 1) → (x, y, 2) stands for (x/2, y/2).
    const Mat3 M{{1, 0, 0, 0, 1, 0, 0, 0, 2}};
    expectNear(apply(Vec2{4, 6}, M), {2, 3});
}

TEST(Transform2d, CompositeAsPrintedWorkedByHand)
{
    // §2.1.3 with L = 3, M = 2, θ = 90: (1, 1) +(3, 2) → (4, 3), turned 90° → (−3, 4),
    // −(3, 2) → (−6, 2).
    const Mat3 T = translate(3, 2) * rotate(90) * translate(-3, -2);
    expectNear(apply(Vec2{1, 1}, T), {-6, 2});
    // Bottom row (L cosθ − M sinθ − L, L sinθ + M cosθ − M) = (−5, 1).
    EXPECT_DOUBLE_EQ(T(2, 0), -5);
    EXPECT_DOUBLE_EQ(T(2, 1), 1);
}

TEST(Transform2d, CompositeAsPrintedFixesMinusLM)
{
    // Under row vectors T1 acts first, so the point T leaves put is (−L, −M), not (L, M).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int i = 0; i < 500; ++i) {
        const double L = u(rng), M = u(rng), theta = u(rng) * 18;
        if (std::abs(std::remainder(theta, 360.0)) < 1) continue;
        const Mat3 T = translate(L, M) * rotate(theta) * translate(-L, -M);
        expectNear(apply(Vec2{-L, -M}, T), {-L, -M}, 1e-11);
        // Written another way: a turn about c = (−L, −M) is p ↦ c + R(p − c).
        const Vec2 p{u(rng), u(rng)}, c{-L, -M};
        const double t = radians(theta);
        const Vec2 d = p - c;
        expectNear(apply(p, T),
                   {c.x + d.x * std::cos(t) - d.y * std::sin(t), c.y + d.x * std::sin(t) + d.y * std::cos(t)}, 1e-10);
        // And (L, M) itself moves unless it is the origin.
        if (std::hypot(L, M) > 0.1) {
            const Vec2 q = apply(Vec2{L, M}, T);
            EXPECT_GT(std::hypot(q.x - L, q.y - M), 1e-6);
        }
    }
}

TEST(Transform2d, ChainAppliesLeftFactorFirst)
{
    // p·(T1·T2) = (p·T1)·T2: translate then rotate is not rotate then translate.
    const Vec2 p{1, 0};
    expectNear(apply(p, translate(1, 0) * rotate(90)), {0, 2});
    expectNear(apply(p, rotate(90) * translate(1, 0)), {1, 1});
}

TEST(Transform2d, RotationArcRunsFromThePointToItsImageAtOneRadius)
{
    // (1, 1) turned 90° about (−3, −2): (4, 3) from the centre becomes (−3, 4), so (−6, 2);
    // halfway, 45°: (4, 3) turned 45° is ((4 − 3)/√2, (4 + 3)/√2).
    const auto arc = rotationArc({-3, -2}, {1, 1}, 90, 48);
    ASSERT_EQ(arc.size(), 49u);
    expectNear(arc.front(), {1, 1});
    expectNear(arc.back(), {-6, 2}, 1e-12);
    expectNear(arc[24], {-3 + 1 / std::sqrt(2.0), -2 + 7 / std::sqrt(2.0)}, 1e-12);
    for (Vec2 q : arc) EXPECT_NEAR(length(q - Vec2{-3, -2}), 5, 1e-12);
}

TEST(Transform2d, SignedAreaTellsTheDirectionOfAnOutline)
{
    const std::vector<Vec2> ccw = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
    const std::vector<Vec2> cw(ccw.rbegin(), ccw.rend());
    EXPECT_DOUBLE_EQ(signedArea(ccw), 2);
    EXPECT_DOUBLE_EQ(signedArea(cw), -2);
    // A mirror reverses it: (x, y) → (−x, y).
    EXPECT_DOUBLE_EQ(signedArea(applyAll(std::span<const Vec2>(ccw), reflectAboutYAxis2())), -2);
}

TEST(Transform2d, DirectionArrowsAndVertexNumbersSitOnAndOutsideTheOutline)
{
    const std::vector<Vec2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const auto arrows = outlineDirection(sq, 0.3, 0.62);
    ASSERT_EQ(arrows.size(), 8u);
    expectNear(arrows[0], {0.3, 0});
    expectNear(arrows[1], {0.62, 0});
    expectNear(arrows[6], {0, 0.7}); // the last edge, (0, 1) back to (0, 0)
    expectNear(arrows[7], {0, 0.38});
    // Outside each corner by d along both edges' normals, whichever way the outline runs.
    const auto out = outsideVertices(sq, 0.1);
    expectNear(out[0], {-0.1, -0.1});
    expectNear(out[2], {1.1, 1.1});
    const std::vector<Vec2> back(sq.rbegin(), sq.rend());
    expectNear(outsideVertices(back, 0.1)[0], {-0.1, 1.1}); // (0, 1) first
    // A reflex corner: the L (0,0) (2,0) (2,1) (1,1) (1,2) (0,2); (1, 1) goes into the notch.
    const std::vector<Vec2> ell = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    expectNear(outsideVertices(ell, 0.1)[3], {1.1, 1.1});
}

TEST(Transform2d, SymbolicFormsAreThePrintedOnes)
{
    EXPECT_EQ(translateSymbolic("L", "M"), (Symbolic{"1", "0", "0", "0", "1", "0", "L", "M", "1"}));
    EXPECT_EQ(rotate2Symbolic("\u03b8"), (Symbolic{"cos \u03b8", "sin \u03b8", "\u2212sin \u03b8", "cos \u03b8"}));
    EXPECT_EQ(negated("L"), "\u2212L");
    EXPECT_EQ(negated("\u2212L"), "L");
    EXPECT_EQ(negated("0"), "0");
}

} // namespace cg
