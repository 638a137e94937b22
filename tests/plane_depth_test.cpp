// The depth test by plane equations (§2.3.2), on planes worked by hand.
#include "algorithms/plane_depth.hpp"

#include <gtest/gtest.h>

namespace cg {

namespace {

// Squares over [0, 2]² at z = 1 and z = 3, counter-clockwise from +z; and one tilted.
const Face kNear{{{0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}}};
const Face kFar{{{0, 0, 3}, {2, 0, 3}, {2, 2, 3}, {0, 2, 3}}};

} // namespace

TEST(PlaneDepth, PlanesAndDepthsByHand)
{
    // u = (2, 0, 0), v = (2, 2, 0): (A, B, C) = (0, 0, 4), D = −4·1 = −4; Z = 4/4 = 1.
    const Plane p = planeOf(kNear);
    EXPECT_EQ(p.A, 0);
    EXPECT_EQ(p.B, 0);
    EXPECT_EQ(p.C, 4);
    EXPECT_EQ(p.D, -4);
    EXPECT_EQ(depthAt(p, 1, 1), 1.0);
    // The plane x + z = 2 through (0, 0, 2), (0, 2, 2), (2, 0, 0): Z = 2 − X.
    const Face tilted{{{0, 0, 2}, {2, 0, 0}, {0, 2, 2}}};
    EXPECT_DOUBLE_EQ(*depthAt(planeOf(tilted), 0.5, 7), 1.5);
}

TEST(PlaneDepth, TheSmallerZIsNearerAndAnEdgeOnPlaneIsItsOwnOutcome)
{
    EXPECT_EQ(depthTest(kNear, kFar, 1, 1), DepthOrder::ANearer);
    EXPECT_EQ(depthTest(kFar, kNear, 1, 1), DepthOrder::BNearer);
    EXPECT_EQ(depthTest(kNear, kNear, 1, 1), DepthOrder::Same);
    // The wall x = 1 is seen edge-on from along z: C = 0.
    const Face wall{{{1, 0, 0}, {1, 2, 0}, {1, 2, 2}, {1, 0, 2}}};
    EXPECT_FALSE(depthAt(planeOf(wall), 1, 1));
    Recorder rec;
    rec.beginStep("s");
    EXPECT_EQ(depthTest(kNear, wall, 1, 1, &rec), DepthOrder::EdgeOn);
    EXPECT_EQ(std::get<DecisionRecord>(rec.steps().front().records.front()).outcome, "edge_on");
}

} // namespace cg
