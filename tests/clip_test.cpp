// L02's outcode clipping (§2.1.4.1): codes in the nine regions and on every edge and corner,
// fig 2.6's six cases worked by hand, awkward segments, and thousands of seeded random segments
// against an independent parametric clip written here.
#include "algorithms/clip.hpp"
#include "liang_barsky.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace cg {

namespace {

const Rect kWindow{2, 2, 10, 8};

void expectPoint(Vec2 got, Vec2 want, double tol = 1e-12)
{
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
}

} // namespace

TEST(Outcode, NineRegions)
{
    EXPECT_EQ(outcodeBits(outcode({6, 5}, kWindow)), "0000");
    EXPECT_EQ(outcodeBits(outcode({6, 9}, kWindow)), "1000");
    EXPECT_EQ(outcodeBits(outcode({6, 1}, kWindow)), "0100");
    EXPECT_EQ(outcodeBits(outcode({11, 5}, kWindow)), "0010");
    EXPECT_EQ(outcodeBits(outcode({1, 5}, kWindow)), "0001");
    EXPECT_EQ(outcodeBits(outcode({11, 9}, kWindow)), "1010");
    EXPECT_EQ(outcodeBits(outcode({1, 9}, kWindow)), "1001");
    EXPECT_EQ(outcodeBits(outcode({11, 1}, kWindow)), "0110");
    EXPECT_EQ(outcodeBits(outcode({1, 1}, kWindow)), "0101");
}

TEST(Outcode, EdgesAndCornersAreInside)
{
    for (Vec2 p : {Vec2{6, 8}, Vec2{6, 2}, Vec2{10, 5}, Vec2{2, 5}, Vec2{2, 2}, Vec2{10, 2}, Vec2{10, 8}, Vec2{2, 8}})
        EXPECT_EQ(outcode(p, kWindow), 0) << p.x << "," << p.y;
    // Just past an edge is outside.
    EXPECT_EQ(outcodeBits(outcode({6, std::nextafter(8.0, 9.0)}, kWindow)), "1000");
    EXPECT_EQ(outcodeBits(outcode({std::nextafter(2.0, 1.0), 2}, kWindow)), "0001");
}

TEST(Clip, Figure26SixCasesByHand)
{
    auto check = [](Vec2 a, Vec2 b, OutcodeVerdict verdict, bool visible, Vec2 va = {}, Vec2 vb = {}) {
        const ClipResult r = clipSegment(a, b, kWindow);
        EXPECT_EQ(r.verdict, verdict);
        EXPECT_EQ(r.visible, visible);
        if (visible) {
            expectPoint(r.a, va);
            expectPoint(r.b, vb);
        }
    };
    check({3, 3}, {8, 6}, OutcodeVerdict::Inside, true, {3, 3}, {8, 6});    // line 1
    check({3, 9}, {9, 11}, OutcodeVerdict::Outside, false);                 // line 2: both T
    check({11, 1}, {12, 6}, OutcodeVerdict::Outside, false);                // line 3: both R
    check({6, 5}, {12, 8}, OutcodeVerdict::Partial, true, {6, 5}, {10, 7}); // line 4
    check({0, 4}, {8, 12}, OutcodeVerdict::Partial, true, {2, 6}, {4, 8});  // line 5: crosses
    check({-1, 6}, {3, 10}, OutcodeVerdict::Partial, false);                // line 6: misses
}

TEST(Clip, AwkwardSegments)
{
    // Horizontal and vertical, across the whole window.
    ClipResult r = clipSegment({0, 5}, {12, 5}, kWindow);
    ASSERT_TRUE(r.visible);
    expectPoint(r.a, {2, 5});
    expectPoint(r.b, {10, 5});
    r = clipSegment({6, 12}, {6, -3}, kWindow);
    ASSERT_TRUE(r.visible);
    expectPoint(r.a, {6, 8});
    expectPoint(r.b, {6, 2});
    // Along the top edge: the edge is inside, so its part of the segment is visible.
    r = clipSegment({0, 8}, {12, 8}, kWindow);
    ASSERT_TRUE(r.visible);
    expectPoint(r.a, {2, 8});
    expectPoint(r.b, {10, 8});
    // Through a corner diagonally, and touching only a corner.
    r = clipSegment({0, 0}, {12, 12}, kWindow);
    ASSERT_TRUE(r.visible);
    expectPoint(r.a, {2, 2});
    expectPoint(r.b, {8, 8});
    r = clipSegment({1, 3}, {3, 1}, kWindow);
    ASSERT_TRUE(r.visible);
    expectPoint(r.a, {2, 2});
    expectPoint(r.b, {2, 2});
    // A zero-length segment is a point: inside, on the edge, outside.
    EXPECT_TRUE(clipSegment({5, 5}, {5, 5}, kWindow).visible);
    EXPECT_TRUE(clipSegment({10, 8}, {10, 8}, kWindow).visible);
    r = clipSegment({11, 5}, {11, 5}, kWindow);
    EXPECT_FALSE(r.visible);
    EXPECT_EQ(r.verdict, OutcodeVerdict::Outside);
    // Outside both ends, on a line parallel to an edge: rejected by AND at once.
    r = clipSegment({0, 9}, {12, 9}, kWindow);
    EXPECT_EQ(r.verdict, OutcodeVerdict::Outside);
    EXPECT_EQ(r.intersections, 0);
}

TEST(Clip, SeededRandomSegmentsAgreeWithParametricClip)
{
    std::mt19937 rng(20240601);
    std::uniform_real_distribution<double> u(-6, 18);
    std::uniform_int_distribution<int> grid(-2, 14), kind(0, 5);
    int visible = 0, rejected = 0;
    for (int i = 0; i < 20000; ++i) {
        Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)};
        switch (kind(rng)) {
        case 0: b.y = a.y; break; // horizontal
        case 1: b.x = a.x; break; // vertical
        case 2:
            a = {double(grid(rng)), double(grid(rng))}; // on the integer grid: edges,
            b = {double(grid(rng)), double(grid(rng))};
            break;                         // corners, exact touches
        case 3: b = a; break;              // a point
        case 4: a.y = kWindow.ymax; break; // one end on an edge's line
        default: break;
        }
        const ClipResult got = clipSegment(a, b, kWindow);
        const LiangBarsky want = liangBarsky(a, b, kWindow);
        if (got.visible != want.visible) {
            // Only a touch of zero length may fall either way by rounding.
            const double len = want.visible ? std::hypot(want.b.x - want.a.x, want.b.y - want.a.y) : 0;
            EXPECT_LT(len, 1e-9) << "segment " << i << ": (" << a.x << ", " << a.y << ")–(" << b.x << ", " << b.y
                                 << ")";
            continue;
        }
        if (!got.visible) {
            ++rejected;
            continue;
        }
        ++visible;
        expectPoint(got.a, want.a, 1e-9);
        expectPoint(got.b, want.b, 1e-9);
        EXPECT_LE(got.intersections, 4);
    }
    // The sample covers both outcomes well.
    EXPECT_GT(visible, 4000);
    EXPECT_GT(rejected, 4000);
}

TEST(Clip, TraceOfLineFiveHasEveryDecisionAsAStep)
{
    // Line 5, (0, 4)–(8, 12): P1 is left (0001), P2 above (1000); AND = 0000 decides nothing.
    // Cut 1 moves P1 onto L at (2, 6); cut 2 moves P2 onto T at (4, 8); then OR = 0000.
    Recorder rec;
    const ClipResult r = clipSegment({0, 4}, {8, 12}, kWindow, &rec, 4);
    EXPECT_TRUE(r.visible);
    EXPECT_EQ(r.intersections, 2);
    std::vector<std::string> ids;
    for (const Step& s : rec.steps()) ids.push_back(s.id);
    EXPECT_EQ(ids, (std::vector<std::string>{"seg5.outcodes", "seg5.or", "seg5.and", "seg5.clip1", "seg5.clip2",
                                             "seg5.result"}));
    auto var = [](const Step& s, const std::string& key) {
        for (const auto& [k, v] : s.vars)
            if (k == key) return v;
        return std::string();
    };
    EXPECT_EQ(var(rec.steps()[3], "edge"), "L");
    EXPECT_EQ(var(rec.steps()[3], "endpoint"), "1");
    EXPECT_EQ(var(rec.steps()[4], "edge"), "T");
    EXPECT_EQ(var(rec.steps()[4], "endpoint"), "2");
    EXPECT_EQ(var(rec.steps()[4], "segment"), "5");
    int outcodes = 0, segments = 0;
    for (const Step& s : rec.steps())
        for (const Record& rr : s.records) {
            if (const auto* d = std::get_if<DecisionRecord>(&rr); d && d->test == "outcode") {
                ++outcodes;
                EXPECT_EQ(d->outcome, "partial");
            }
            if (const auto* g = std::get_if<SegmentRecord>(&rr)) {
                ++segments;
                EXPECT_TRUE(g->visible);
                expectPoint(g->a, {2, 6});
                expectPoint(g->b, {4, 8});
            }
        }
    EXPECT_EQ(outcodes, 1);
    EXPECT_EQ(segments, 1);
}

TEST(Clip, LineSixIsRejectedAfterOneCut)
{
    // (−1, 6)–(3, 10): cut on L at (2, 9), whose code is 1000 like P2's, so AND rejects it.
    Recorder rec;
    const ClipResult r = clipSegment({-1, 6}, {3, 10}, kWindow, &rec, 5);
    EXPECT_FALSE(r.visible);
    EXPECT_EQ(r.verdict, OutcodeVerdict::Partial);
    EXPECT_EQ(r.intersections, 1);
    EXPECT_EQ(rec.steps().size(), 5u);
    EXPECT_EQ(rec.steps().back().id, "seg6.result");
}

TEST(Clip, TracedAndSilentRunsAgree)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-6, 18);
    for (int i = 0; i < 500; ++i) {
        const Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)};
        Recorder rec;
        const ClipResult traced = clipSegment(a, b, kWindow, &rec, i), silent = clipSegment(a, b, kWindow);
        EXPECT_EQ(traced.visible, silent.visible);
        EXPECT_EQ(traced.a, silent.a);
        EXPECT_EQ(traced.b, silent.b);
    }
}

} // namespace cg

namespace cg {

// Regression: the prime marks the endpoint a cut moved, never the one that stayed. Segment 4,
// (6, 5)–(12, 8): P2 is cut onto edge R at (10, 7); P1, inside, keeps its name.
TEST(Clip, OnlyTheMovedEndpointIsPrimed)
{
    Recorder rec;
    clipSegment({6, 5}, {12, 8}, kWindow, &rec, 3);
    const Step* cut = nullptr;
    for (const Step& s : rec.steps())
        if (s.id == "seg4.clip1") cut = &s;
    ASSERT_NE(cut, nullptr);
    const PointsRecord* ends = nullptr;
    for (const Record& r : cut->records)
        if (const auto* p = std::get_if<PointsRecord>(&r); p && p->name == "endpoints") ends = p;
    ASSERT_NE(ends, nullptr);
    EXPECT_EQ(ends->texts, (std::vector<std::string>{"P1  0000", "P2\u2032  0000"}));
}

} // namespace cg
