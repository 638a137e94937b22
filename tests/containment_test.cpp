// Is a point inside a polygon (§2.3.2)? The angle sum and the half-plane test side by side, on
// a square worked by hand in both vertex orders, on its edges and corners, and on seeded random
// points of random convex polygons against a count of edge crossings written here.
#include "algorithms/containment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace cg {

namespace {

const std::vector<Vec2> kSquare = {{0, 0}, {4, 0}, {4, 4}, {0, 4}}; // counter-clockwise
const std::vector<Vec2> kClockwise = {{0, 0}, {0, 4}, {4, 4}, {4, 0}};

// Crossings of a ray to +x with the edges: odd inside (the reference, for points off the edges).
bool insideByCrossings(const std::vector<Vec2>& poly, Vec2 p)
{
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
        if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
            p.x < poly[j].x + (p.y - poly[j].y) * (poly[i].x - poly[j].x) / (poly[i].y - poly[j].y))
            in = !in;
    return in;
}

} // namespace

TEST(Containment, TheCentreOfASquareByHand)
{
    // From (2, 2) each edge subtends 90°: the sum is 360°. Z of u × v: edge 0 is u = (4, 0),
    // v = (2, 2), Z = 4·2 − 0·2 = 8 > 0, left of every edge of a counter-clockwise square.
    const ContainmentTest a = containsByAngleSum(kSquare, {2, 2});
    EXPECT_EQ(a.outcome, Containment::Inside);
    EXPECT_NEAR(a.angleSum, 360, 1e-12);
    const ContainmentTest h = containsByHalfPlanes(kSquare, {2, 2});
    EXPECT_EQ(h.outcome, Containment::Inside);
    EXPECT_EQ(h.crosses, (std::vector<double>{8, 8, 8, 8}));
    // Clockwise, as the thesis takes the edges: right of every edge, Z = −8, still inside.
    EXPECT_EQ(containsByHalfPlanes(kClockwise, {2, 2}).outcome, Containment::Inside);
    EXPECT_NEAR(containsByAngleSum(kClockwise, {2, 2}).angleSum, -360, 1e-12);
}

TEST(Containment, OutsideOnAnEdgeAndOnACorner)
{
    EXPECT_EQ(containsByAngleSum(kSquare, {5, 2}).outcome, Containment::Outside);
    EXPECT_NEAR(containsByAngleSum(kSquare, {5, 2}).angleSum, 0, 1e-12);
    EXPECT_EQ(containsByHalfPlanes(kSquare, {5, 2}).outcome, Containment::Outside);
    const ContainmentTest e = containsByHalfPlanes(kSquare, {4, 1});
    EXPECT_EQ(e.outcome, Containment::OnEdge);
    EXPECT_EQ(e.edge, 1);
    const ContainmentTest v = containsByAngleSum(kSquare, {4, 4});
    EXPECT_EQ(v.outcome, Containment::OnVertex);
    EXPECT_EQ(v.edge, 2);
}

// Regression: the boundary test compares squared lengths, and an edge of no length (a vertex
// given twice) has u · u = 0; a point 2 away from it must not be "on" it.
TEST(Containment, AnEdgeOfNoLengthHoldsNoPoint)
{
    const std::vector<Vec2> repeated = {{0, 0}, {4, 0}, {4, 0}, {4, 4}, {0, 4}};
    EXPECT_EQ(containsByAngleSum(repeated, {2, 2}).outcome, Containment::Inside);
    // (The half planes see Z = 0 on that edge, so no point is strictly inside all of them.)
    EXPECT_NE(containsByHalfPlanes(repeated, {2, 2}).outcome, Containment::OnEdge);
    // Within the tolerance (1e-12 of the size 4) of an edge, and just past it.
    EXPECT_EQ(containsByHalfPlanes(kSquare, {2, 4 + 3e-12}).outcome, Containment::OnEdge);
    EXPECT_EQ(containsByHalfPlanes(kSquare, {2, 4 + 5e-12}).outcome, Containment::Outside);
}

TEST(Containment, SeededPointsAgreeWithCrossingsAndWithEachOther)
{
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> angle(0, 2 * std::acos(-1.0)), u(-3, 3), r(0.5, 2);
    for (int k = 0; k < 300; ++k) {
        // A convex polygon: points of a circle at sorted angles, in either order.
        std::vector<double> as(3 + k % 6);
        for (double& a : as) a = angle(rng);
        std::sort(as.begin(), as.end());
        const double radius = r(rng);
        std::vector<Vec2> poly;
        for (double a : as) poly.push_back({radius * std::cos(a), radius * std::sin(a)});
        if (k % 2) std::reverse(poly.begin(), poly.end());
        for (int i = 0; i < 20; ++i) {
            const Vec2 p{u(rng), u(rng)};
            const ContainmentTest a = containsByAngleSum(poly, p), h = containsByHalfPlanes(poly, p);
            EXPECT_EQ(a.outcome, h.outcome);
            if (a.outcome == Containment::Inside || a.outcome == Containment::Outside)
                EXPECT_EQ(a.outcome == Containment::Inside, insideByCrossings(poly, p));
        }
    }
}

} // namespace cg
