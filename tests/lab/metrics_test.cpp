// The coverage and grey-level errors on tiny images made by hand, and the exact references of
// the screen tests on cases worked by hand.
#include "lab/exact_reference.hpp"
#include "lab/image_metrics.hpp"

#include <gtest/gtest.h>

namespace lab {

// 2 × 2: the reference covers the left column, the picture the top row. Pixel 0 both, 1 only
// the picture, 2 only the reference, 3 neither: 2 of 4 differ.
TEST(LabMetrics, CoverageCountsPixelsInOneAndNotTheOther)
{
    EXPECT_DOUBLE_EQ(coverageError({true, true, false, false}, {true, false, true, false}), 0.5);
    EXPECT_DOUBLE_EQ(coverageError({true, false}, {true, false}), 0);
}

// The same images with greys: pixel 0 is 100 against 90 (10 off), pixel 1 shows 50 over
// background (50), pixel 2 misses a reference 30 (30), pixel 3 is in neither and not counted:
// (10 + 50 + 30) / 3 = 30.
TEST(LabMetrics, LevelErrorOverTheUnionBackgroundZero)
{
    const double e =
        meanLevelError({100, 50, 7, 9}, {true, true, false, false}, {90, 1, 30, 4}, {true, false, true, false});
    EXPECT_DOUBLE_EQ(e, 30);
    EXPECT_DOUBLE_EQ(meanLevelError({1}, {false}, {2}, {false}), 0);
}

// The diagonals of the unit square cross at its centre; edges that stop short do not meet.
TEST(LabExactReference, CrossingByHand)
{
    const auto at = exactCrossing({0, 0}, {1, 1}, {0, 1}, {1, 0});
    ASSERT_TRUE(at);
    EXPECT_DOUBLE_EQ(at->x, 0.5);
    EXPECT_DOUBLE_EQ(at->y, 0.5);
    EXPECT_FALSE(exactCrossing({0, 0}, {0.4, 0.4}, {0, 1}, {1, 0}));
    EXPECT_FALSE(exactCrossing({0, 0}, {1, 0}, {0, 1}, {1, 1})); // parallel
}

// 1e-15 above the bottom edge of the unit square is inside; below it outside; on it boundary.
TEST(LabExactReference, SidesOfTheUnitSquareAtATinyDistance)
{
    const std::vector<cg::Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    EXPECT_EQ(exactSide(square, {0.5, 1e-15}), Side::Inside);
    EXPECT_EQ(exactSide(square, {0.5, -1e-15}), Side::Outside);
    EXPECT_EQ(exactSide(square, {0.5, 0}), Side::Boundary);
    EXPECT_EQ(orientation({0, 0}, {1, 0}, {0, 1}), 1);
}

} // namespace lab
