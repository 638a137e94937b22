// A face cut at the near plane Ze = near before projection, on a square worked by hand.
#include "algorithms/near_cut.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace cg {

TEST(NearCut, WholeCutAndBehind)
{
    // A square standing on the plane y = 0, from Ze = 1 to Ze = 5, cut at Ze = 2.
    const std::vector<Vec3> sq = {{-1, 0, 1}, {1, 0, 1}, {1, 0, 5}, {-1, 0, 5}};
    const NearCutFace whole = cutAtNearPlane(sq, 0.5);
    EXPECT_EQ(whole.outcome, NearCut::Whole);
    EXPECT_EQ(whole.vertices, sq);
    // Edges 1 and 3 cross Ze = 2 at a quarter of their length: (1, 0, 2) and (−1, 0, 2).
    const NearCutFace cut = cutAtNearPlane(sq, 2);
    EXPECT_EQ(cut.outcome, NearCut::Cut);
    EXPECT_EQ(cut.vertices, (std::vector<Vec3>{{1, 0, 2}, {1, 0, 5}, {-1, 0, 5}, {-1, 0, 2}}));
    const NearCutFace behind = cutAtNearPlane(sq, 6);
    EXPECT_EQ(behind.outcome, NearCut::Behind);
    EXPECT_TRUE(behind.vertices.empty());
}

TEST(NearCut, AFaceTouchingThePlaneAtOneEdgeIsWholeAndOneTouchingAtAPointIsNotCut)
{
    // On the plane counts as in front: nothing is lost.
    const std::vector<Vec3> t = {{0, 0, 2}, {1, 0, 2}, {0, 1, 4}};
    EXPECT_EQ(cutAtNearPlane(t, 2).outcome, NearCut::Whole);
    // Only one vertex in front of the plane, at it: the part in front is a point, no area.
    const std::vector<Vec3> tip = {{0, 0, 2}, {1, 0, 1}, {0, 1, 1}};
    EXPECT_EQ(cutAtNearPlane(tip, 2).outcome, NearCut::Behind);
}

} // namespace cg
