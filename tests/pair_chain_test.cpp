// The chain of tests for one pair of projected faces (§2.3.2, fig 2.17), on cases worked by
// hand, its steps and records, and random convex pairs against a separating-axis test.
#include "algorithms/pair_chain.hpp"

#include "random_faces.hpp"
#include "records.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace cg {

namespace {

// A square [x0, x0 + s] × [y0, y0 + s] at one Z′, counter-clockwise on the screen.
Face square(double x0, double y0, double s, double z)
{
    return {{{x0, y0, z}, {x0 + s, y0, z}, {x0 + s, y0 + s, z}, {x0, y0 + s, z}}};
}

std::vector<std::string> kinds(const std::vector<Step>& steps)
{
    std::vector<std::string> k;
    for (const Step& s : steps) k.push_back(s.kind);
    return k;
}

std::vector<const DecisionRecord*> decisions(const Step& s, const std::string& test)
{
    std::vector<const DecisionRecord*> out;
    for (const Record& r : s.records)
        if (const auto* d = std::get_if<DecisionRecord>(&r); d && d->test == test) out.push_back(d);
    return out;
}

} // namespace

TEST(PairChain, SquaresApartStopAtMinimax)
{
    // maxXA = 1 < minXB = 2.
    Recorder rec;
    const PairChain r = pairChain(square(0, 0, 1, 0.5), square(2, 0, 1, 0.5), &rec, 3, 7);
    EXPECT_EQ(r.overlap, Overlap::DisjointByMinimax);
    EXPECT_FALSE(r.depth);
    ASSERT_EQ(rec.steps().size(), 1u);
    const Step& s = rec.steps()[0];
    EXPECT_EQ(s.id, "pair_3_7_minimax");
    EXPECT_EQ(s.kind, "pair_minimax");
    EXPECT_EQ(s.group, "pair_3_7");
    EXPECT_EQ(s.vars, (std::vector<std::pair<std::string, std::string>>{{"a", "3"}, {"b", "7"}}));
    EXPECT_EQ(test::outcomeOf(s, "minimax"), "disjoint");
    EXPECT_EQ(test::inputOf<std::int64_t>(*test::decisionOf(s, "minimax"), "b"), 7);
    EXPECT_EQ(test::outcomeOf(s, "pair_overlap"), "disjoint_by_minimax");
    for (const char* name : {"face_a", "face_b", "box_a", "box_b"}) EXPECT_TRUE(test::pointsOf(s, name)) << name;
    EXPECT_EQ(test::pointsOf(s, "face_a")->role, Role::Subject);
}

TEST(PairChain, OverlappingSquaresCrossAndTheNearerIsFound)
{
    // a = [0, 2]² at Z′ 0.2, b = [1, 3]² at 0.6. a's right edge (1) meets b's bottom (0) at
    // (2, 1); a's top (2) meets b's left (3) at (1, 2). The overlap [1, 2]² has corners those two,
    // a's (2, 2) and b's (1, 1): their average is (1.5, 1.5), where a is nearer.
    const Face a = square(0, 0, 2, 0.2), b = square(1, 1, 2, 0.6);
    const PairChain r = pairChain(a, b);
    EXPECT_EQ(r.overlap, Overlap::EdgesCross);
    EXPECT_EQ(r.crossings, (std::vector<Vec2>{{2, 1}, {1, 2}}));
    EXPECT_EQ(r.depthPoint, (Vec2{1.5, 1.5}));
    EXPECT_EQ(r.depth, DepthOrder::ANearer);
    // Of the 16 edge pairs only those two have boxes that meet.
    EXPECT_EQ(r.edgePairsTested, 2);
    EXPECT_EQ(r.edgePairsSkipped, 14);
    EXPECT_EQ(pairChain(b, a).depth, DepthOrder::BNearer);
}

TEST(PairChain, TheStepsOfAnOverlappingPairAndTheSlopeFormOnVerticalEdges)
{
    Recorder rec;
    const PairChain r = pairChain(square(0, 0, 2, 0.2), square(1, 1, 2, 0.6), &rec, 0, 1);
    EXPECT_EQ(kinds(rec.steps()), (std::vector<std::string>{"pair_minimax", "pair_intersections", "pair_depth"}));
    const Step& x = rec.steps()[1];
    EXPECT_EQ(x.id, "pair_0_1_intersections");
    // a's edge 1 is x = 2, vertical: the determinant form finds (2, 1), the slope form cannot.
    const auto det = decisions(x, "intersection"), slope = decisions(x, "intersection_slope");
    ASSERT_EQ(det.size(), 2u);
    ASSERT_EQ(slope.size(), 2u);
    EXPECT_EQ(test::inputOf<std::int64_t>(*det[0], "edge_a"), 1);
    EXPECT_EQ(test::inputOf<std::int64_t>(*det[0], "edge_b"), 0);
    EXPECT_EQ(det[0]->outcome, "cross");
    EXPECT_EQ(test::inputOf(*det[0], "x"), 2.0);
    EXPECT_EQ(test::inputOf(*det[0], "y"), 1.0);
    EXPECT_EQ(slope[0]->outcome, "fails_vertical");
    EXPECT_EQ(test::inputOf<std::int64_t>(*slope[0], "edge_a"), 1);
    EXPECT_EQ(test::findRecord<ScalarRecord>(x, "edge_pairs_skipped")->value, 14);
    EXPECT_EQ(test::pointsOf(x, "crossings")->points.size(), 2u);
    const Step& d = rec.steps()[2];
    EXPECT_EQ(test::outcomeOf(d, "depth"), "a_nearer");
    EXPECT_EQ(test::pointsOf(d, "depth_point")->points[0], (Vec3{1.5, 1.5, 0}));
    EXPECT_EQ(test::outcomeOf(d, "pair_overlap"), "edges_cross");
    for (const Step& s : rec.steps()) EXPECT_EQ(s.group, "pair_0_1");
    // The silent run arrives at the same answer.
    const PairChain q = pairChain(square(0, 0, 2, 0.2), square(1, 1, 2, 0.6));
    EXPECT_EQ(q.crossings, r.crossings);
    EXPECT_EQ(q.depth, r.depth);
}

TEST(PairChain, ASquareInsideAnother)
{
    // a = [1, 2]² near, b = [0, 3]² far: no edge crosses; a's (1, 1) is inside b; the depth at
    // the average of a's corners, (1.5, 1.5).
    const Face a = square(1, 1, 1, 0.3), b = square(0, 0, 3, 0.7);
    Recorder rec;
    const PairChain r = pairChain(a, b, &rec);
    EXPECT_EQ(r.overlap, Overlap::AInsideB);
    EXPECT_TRUE(r.crossings.empty());
    EXPECT_EQ(r.depthPoint, (Vec2{1.5, 1.5}));
    EXPECT_EQ(r.depth, DepthOrder::ANearer);
    EXPECT_EQ(kinds(rec.steps()),
              (std::vector<std::string>{"pair_minimax", "pair_intersections", "pair_containment", "pair_depth"}));
    const Step& c = rec.steps()[2];
    EXPECT_EQ(test::outcomeOf(c, "containment_halfplane"), "inside");
    EXPECT_EQ(test::outcomeOf(c, "containment_angle"), "inside");
    EXPECT_NEAR(*test::inputOf(*test::decisionOf(c, "containment_angle"), "angle_sum"), 360.0, 1e-9);
    EXPECT_EQ(test::pointsOf(c, "test_point")->points, (std::vector<std::optional<Vec3>>{Vec3{1, 1, 0}}));
    // The other way round: (0, 0) is outside [1, 2]², then b's (1, 1) is inside a.
    const PairChain s = pairChain(b, a);
    EXPECT_EQ(s.overlap, Overlap::BInsideA);
    EXPECT_EQ(s.depth, DepthOrder::BNearer);
}

TEST(PairChain, Fig219TrianglesWhoseBoxesOverlapAreApartAfterTheTests)
{
    // x + y ≤ 4 against x + y ≥ 5 within [1, 4]²: the boxes overlap, the triangles do not meet.
    const Face a{{{0, 0, 0.5}, {4, 0, 0.5}, {0, 4, 0.5}}}, b{{{4, 4, 0.5}, {1, 4, 0.5}, {4, 1, 0.5}}};
    Recorder rec;
    const PairChain r = pairChain(a, b, &rec);
    EXPECT_EQ(r.overlap, Overlap::ApartAfterTests);
    EXPECT_FALSE(r.depth);
    EXPECT_EQ(kinds(rec.steps()), (std::vector<std::string>{"pair_minimax", "pair_intersections", "pair_containment"}));
    const Step& c = rec.steps()[2];
    const auto half = decisions(c, "containment_halfplane");
    ASSERT_EQ(half.size(), 2u); // a's (0, 0) in b, b's (4, 4) in a
    EXPECT_EQ(half[0]->outcome, "outside");
    EXPECT_EQ(half[1]->outcome, "outside");
    EXPECT_EQ(test::inputOf<std::int64_t>(*half[1], "tested"), 1);
    EXPECT_EQ(test::outcomeOf(c, "pair_overlap"), "apart_after_tests");
}

TEST(PairChain, FacesSharingAnEdgeOrAVertexOnlyTouch)
{
    // [0, 1]² and [1, 2] × [0, 1]: the edges meet only on x = 1, so the overlap's corners average
    // to (1, 0.5), on both boundaries: no inside in common, and no depth test.
    const PairChain r = pairChain(square(0, 0, 1, 0.2), square(1, 0, 1, 0.8));
    EXPECT_EQ(r.overlap, Overlap::Touching);
    EXPECT_FALSE(r.overlaps());
    EXPECT_FALSE(r.depth);
    EXPECT_FALSE(r.crossings.empty());
    // A triangle whose vertex (1, 1) is on the square's top edge, from above.
    const Face t{{{1, 1, 0.5}, {2, 3, 0.5}, {0, 3, 0.5}}};
    const PairChain v = pairChain(t, square(0, -1, 2, 0.1));
    EXPECT_EQ(v.overlap, Overlap::Touching);
    for (Vec2 p : v.crossings) EXPECT_EQ(p, (Vec2{1, 1}));
}

TEST(PairChain, AFaceSeenEdgeOnIsTheDepthTestsOwnOutcome)
{
    // b lies in the plane x = 1 of (xs, ys, Z′): C = 0, its projection the segment x = 1,
    // 0 ≤ y ≤ 2, across a = [0, 2]².
    const Face a = square(0, 0, 2, 0.5), b{{{1, 0, 0.2}, {1, 2, 0.2}, {1, 2, 0.8}, {1, 0, 0.8}}};
    Recorder rec;
    const PairChain r = pairChain(a, b, &rec);
    EXPECT_EQ(r.overlap, Overlap::EdgesCross);
    ASSERT_TRUE(r.depthPoint);
    EXPECT_DOUBLE_EQ(r.depthPoint->x, 1);
    EXPECT_EQ(r.depth, DepthOrder::EdgeOn);
    EXPECT_EQ(test::outcomeOf(rec.steps().back(), "depth"), "edge_on");
}

// ---- random convex pairs against the separating-axis test

namespace {

// The largest gap between the projections of a and b on any edge normal of either: positive
// when some axis separates them (convex polygons overlap exactly when none does).
double separation(std::span<const Vec3> a, std::span<const Vec3> b)
{
    double best = -std::numeric_limits<double>::infinity();
    for (auto poly : {a, b})
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Vec3 p = poly[i], q = poly[(i + 1) % poly.size()];
            const double nx = p.y - q.y, ny = q.x - p.x, len = std::hypot(nx, ny);
            auto range = [&](std::span<const Vec3> s) {
                double lo = std::numeric_limits<double>::infinity(), hi = -lo;
                for (Vec3 v : s)
                    lo = std::min(lo, (v.x * nx + v.y * ny) / len), hi = std::max(hi, (v.x * nx + v.y * ny) / len);
                return std::pair{lo, hi};
            };
            const auto [alo, ahi] = range(a);
            const auto [blo, bhi] = range(b);
            best = std::max({best, blo - ahi, alo - bhi});
        }
    return best;
}

using test::planeZ;
using test::strictlyInside;

} // namespace

TEST(PairChainProperty, RandomConvexPairsAgreeWithTheSeparatingAxisTest)
{
    // 4000 pairs of triangles and quads in [0, 10]²; a pair within 1e-9 of touching is left out
    // (there either verdict is right). Where they overlap, the depth point must be inside both by
    // 1e-9 and the order must match the planes' Z′ there.
    std::mt19937 rng(1988);
    int overlapping = 0, apart = 0, skipped = 0;
    std::map<Overlap, int> kinds;
    for (int i = 0; i < 4000; ++i) {
        // A third of the pairs are a large face about the middle and a small one near it, so that
        // one inside the other is common.
        const bool nest = i % 3 == 0;
        const test::RandomFaceSpec big{4, 6, 3, 5}, small{3, 7, 0.2, 0.8}, any{};
        Face a = test::randomConvexFace(rng, 3 + i % 2, nest ? big : any);
        Face b = test::randomConvexFace(rng, 3 + (i / 2) % 2, nest ? small : any);
        if (nest && i % 2 == 0) std::swap(a, b);
        const double gap = separation(a.vertices, b.vertices);
        if (std::abs(gap) < 1e-9) {
            ++skipped;
            continue;
        }
        const PairChain r = pairChain(a, b);
        ++kinds[r.overlap];
        ASSERT_EQ(r.overlaps(), gap < 0) << "pair " << i << " gap " << gap << " verdict " << overlapName(r.overlap);
        if (gap >= 0) {
            ++apart;
            continue;
        }
        ++overlapping;
        ASSERT_TRUE(r.depthPoint);
        EXPECT_TRUE(strictlyInside(a.vertices, *r.depthPoint, 1e-9)) << i;
        EXPECT_TRUE(strictlyInside(b.vertices, *r.depthPoint, 1e-9)) << i;
        const double za = planeZ(a, *r.depthPoint), zb = planeZ(b, *r.depthPoint);
        if (std::abs(za - zb) > 1e-9) EXPECT_EQ(r.depth, za < zb ? DepthOrder::ANearer : DepthOrder::BNearer) << i;
    }
    // Both verdicts are well represented, and every way of reaching them but touching.
    EXPECT_GT(overlapping, 500);
    EXPECT_GT(apart, 500);
    EXPECT_LT(skipped, 5);
    for (Overlap o : {Overlap::DisjointByMinimax, Overlap::EdgesCross, Overlap::AInsideB, Overlap::BInsideA,
                      Overlap::ApartAfterTests})
        EXPECT_GT(kinds[o], 20) << overlapName(o);
}

TEST(PairChainProperty, TracedAndSilentRunsAgree)
{
    std::mt19937 rng(7);
    for (int i = 0; i < 300; ++i) {
        const Face a = test::randomConvexFace(rng, 4), b = test::randomConvexFace(rng, 3);
        Recorder rec;
        const PairChain t = pairChain(a, b, &rec, 0, 1), s = pairChain(a, b);
        EXPECT_EQ(t.overlap, s.overlap);
        EXPECT_EQ(t.crossings, s.crossings);
        EXPECT_EQ(t.depthPoint, s.depthPoint);
        EXPECT_EQ(t.depth, s.depth);
        EXPECT_LE(rec.steps().size(), 4u);
    }
}

} // namespace cg
