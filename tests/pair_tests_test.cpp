// The tests of a pair of projected polygons (§2.3.2): minimax (figs 2.18, 2.19) and edge
// intersections in both of the thesis's forms (fig 2.20), on cases worked by hand.
#include "algorithms/edge_intersection.hpp"
#include "algorithms/minimax.hpp"

#include <gtest/gtest.h>

#include <array>

namespace cg {

TEST(Minimax, BoxesApartAlongXOrYAreDisjoint)
{
    const std::array<Vec2, 3> a = {{{0, 0}, {2, 0}, {1, 2}}}, right = {{{3, 0}, {5, 0}, {4, 2}}};
    EXPECT_EQ(boxOf(a), (Rect{0, 0, 2, 2}));
    EXPECT_EQ(minimaxTest(boxOf(a), boxOf(right)), Minimax::Disjoint);   // maxXA = 2 < minXB = 3
    EXPECT_EQ(minimaxTest(boxOf(a), {0, 2.5, 2, 4}), Minimax::Disjoint); // maxYA = 2 < minYB = 2.5
}

TEST(Minimax, OverlappingOrTouchingBoxesAreInconclusive)
{
    // Fig 2.19's kind: two thin triangles whose boxes overlap while they do not.
    const std::array<Vec2, 3> a = {{{0, 0}, {4, 0}, {0, 4}}}, b = {{{4, 4}, {4, 1}, {1, 4}}};
    EXPECT_EQ(minimaxTest(boxOf(a), boxOf(b)), Minimax::Inconclusive);
    // Boxes that only touch (maxXA = minXB = 2) cannot be told apart by the strict tests.
    EXPECT_EQ(minimaxTest({0, 0, 2, 2}, {2, 0, 4, 2}), Minimax::Inconclusive);
}

TEST(EdgeIntersection, CrossingDiagonalsMeetAtTheCentreInBothForms)
{
    // (0, 0)–(4, 4) and (0, 4)–(4, 0): A1 = 4, B1 = −4, C1 = 0; A2 = −4, B2 = −4, C2 = 16;
    // det = 4·(−4) − (−4)·(−4) = −32; X = (−4·16 − 0)/(−32) = 2, Y = (0 − 16·4)/(−32) = 2.
    const EdgeIntersection d = intersectByDeterminant({0, 0}, {4, 4}, {0, 4}, {4, 0});
    EXPECT_EQ(d.outcome, EdgeCrossing::Cross);
    EXPECT_DOUBLE_EQ(d.det, -32);
    EXPECT_EQ(d.at, (Vec2{2, 2}));
    const EdgeIntersection s = intersectBySlope({0, 0}, {4, 4}, {0, 4}, {4, 0});
    EXPECT_EQ(s.outcome, EdgeCrossing::Cross);
    EXPECT_DOUBLE_EQ(s.det, -2); // m′ − m = −1 − 1
    EXPECT_EQ(s.at, (Vec2{2, 2}));
}

TEST(EdgeIntersection, ParallelSameLineAndMissing)
{
    EXPECT_EQ(intersectByDeterminant({0, 0}, {1, 1}, {0, 1}, {1, 2}).outcome, EdgeCrossing::Parallel);
    EXPECT_EQ(intersectBySlope({0, 0}, {1, 1}, {0, 1}, {1, 2}).outcome, EdgeCrossing::Parallel);
    EXPECT_EQ(intersectByDeterminant({0, 0}, {1, 1}, {2, 2}, {3, 3}).outcome, EdgeCrossing::SameLine);
    EXPECT_EQ(intersectBySlope({0, 0}, {1, 1}, {2, 2}, {3, 3}).outcome, EdgeCrossing::SameLine);
    // y = x and y = 3 − x meet at (1.5, 1.5), past the end of (0, 0)–(1, 1).
    const EdgeIntersection d = intersectByDeterminant({0, 0}, {1, 1}, {3, 0}, {2, 1});
    EXPECT_EQ(d.outcome, EdgeCrossing::None);
    EXPECT_EQ(d.at, (Vec2{1.5, 1.5}));
    // Meeting at an end counts as crossing.
    EXPECT_EQ(intersectByDeterminant({0, 0}, {2, 2}, {2, 2}, {4, 0}).outcome, EdgeCrossing::Cross);
}

TEST(EdgeIntersection, AVerticalEdgeFailsTheSlopeFormOnly)
{
    // x = 1 against y = x: the determinant form finds (1, 1); the slope form has no m.
    const EdgeIntersection d = intersectByDeterminant({1, 0}, {1, 4}, {0, 0}, {4, 4});
    EXPECT_EQ(d.outcome, EdgeCrossing::Cross);
    EXPECT_EQ(d.at, (Vec2{1, 1}));
    Recorder rec;
    rec.beginStep("s");
    EXPECT_EQ(intersectBySlope({1, 0}, {1, 4}, {0, 0}, {4, 4}, &rec).outcome, EdgeCrossing::FailsVertical);
    const auto& r = std::get<DecisionRecord>(rec.steps().front().records.front());
    EXPECT_EQ(r.test, "intersection_slope");
    EXPECT_EQ(r.outcome, "fails_vertical");
}

} // namespace cg
