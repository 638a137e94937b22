// Back faces (§2.3.1, fig 2.15) on a unit cube seen from a point worked by hand.
#include "algorithms/backface.hpp"
#include "records.hpp"

#include <gtest/gtest.h>

namespace cg {

namespace {

// The cube [0, 1]³, each face counter-clockwise seen from outside.
const Face kBottom{{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}};
const Face kTop{{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
const Face kFront{{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}}; // y = 0, facing −y

} // namespace

TEST(Backface, CubeSeenFromAboveAndInFront)
{
    // Eye at (0.5, −3, 4): the top (n = (0, 0, 1), l = (−0.5, 3, −3)) gives n · l = −3: front.
    const Vec3 eye{0.5, -3, 4};
    const BackfaceTest top = backfaceTest(kTop, eye);
    EXPECT_EQ(top.n, (Vec3{0, 0, 1}));
    EXPECT_EQ(top.l, (Vec3{-0.5, 3, -3}));
    EXPECT_DOUBLE_EQ(top.nDotL, -3);
    EXPECT_EQ(top.side, FaceSide::Front);
    // The bottom: n = (0, 0, −1), l = (−0.5, 3, −4), n · l = 4: back.
    const BackfaceTest bottom = backfaceTest(kBottom, eye);
    EXPECT_EQ(bottom.n, (Vec3{0, 0, -1}));
    EXPECT_DOUBLE_EQ(bottom.nDotL, 4);
    EXPECT_EQ(bottom.side, FaceSide::Back);
    // The face y = 0: n = (0, −1, 0), l = (−0.5, 3, −4), n · l = −3: front.
    EXPECT_EQ(backfaceTest(kFront, eye).side, FaceSide::Front);
}

TEST(Backface, AFaceSeenEdgeOnIsItsOwnOutcome)
{
    // The eye in the plane z = 1 of the top face: n · l = 0.
    Recorder rec;
    rec.beginStep("s");
    EXPECT_EQ(backfaceTest(kTop, {5, 5, 1}, &rec, 7).side, FaceSide::EdgeOn);
    const DecisionRecord* d = test::decisionOf(rec.steps().front(), "backface");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->outcome, "edge_on");
    EXPECT_EQ(test::inputOf<std::int64_t>(*d, "polygon"), 7);
}

TEST(Backface, AVertexOnAStraightEdgeDoesNotLoseTheNormal)
{
    // v0, v1, v2 in a line along x: v runs to v3 instead, n = (1, 0, 0) × (2, 2, 0) = (0, 0, 2).
    const Face f{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}};
    const BackfaceTest t = backfaceTest(f, {1, 1, 5});
    EXPECT_EQ(t.n, (Vec3{0, 0, 2}));
    EXPECT_EQ(t.side, FaceSide::Front);
}

} // namespace cg
