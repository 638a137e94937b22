// L02's outcode clipping (§2.1.4.1): codes in the nine regions and on every edge and corner,
// fig 2.6's six cases worked by hand, awkward segments, and thousands of seeded random segments
// against an independent parametric clip written here.
#include "algorithms/clip.hpp"
#include "core/scene.hpp"
#include "liang_barsky.hpp"
#include "records.hpp"

#include <algorithm>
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

// §2.1.4.1's four cases, read off the codes by hand: 1 OR = 0; 2 AND ≠ 0; 3 both ends outside
// with AND = 0 (lines 5, 6); 4 one end inside, one outside (line 4: "partly visible").
TEST(Clip, TheThesisFourCases)
{
    EXPECT_EQ(thesisCase(0b0000, 0b0000), 1);
    EXPECT_EQ(thesisCase(0b1000, 0b1000), 2); // line 2
    EXPECT_EQ(thesisCase(0b0110, 0b0010), 2); // line 3
    EXPECT_EQ(thesisCase(0b1001, 0b1010), 2); // both above, in different corners
    EXPECT_EQ(thesisCase(0b0000, 0b0010), 4); // line 4
    EXPECT_EQ(thesisCase(0b0101, 0b0000), 4);
    EXPECT_EQ(thesisCase(0b0001, 0b1000), 3); // lines 5 and 6
    EXPECT_EQ(thesisCase(0b1001, 0b0110), 3);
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
            if (const auto* d = std::get_if<DecisionRecord>(&rr); d && d->test == "outcode") { // both ends outside: case 3
                ++outcodes;
                EXPECT_EQ(d->outcome, "case3");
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

namespace cg {

namespace {

const std::vector<Step>& l02Steps()
{
    static const std::vector<Step> steps = test::runLesson("L02");
    return steps;
}

const Step& l02Step(const std::string& id)
{
    const Step* s = test::findStep(l02Steps(), id);
    EXPECT_NE(s, nullptr) << id;
    static const Step none;
    return s ? *s : none;
}

std::string var(const Step& s, const std::string& key)
{
    for (const auto& [k, v] : s.vars)
        if (k == key) return v;
    return {};
}

// The shortest distance between segments ab and cd in the plane (they do not cross).
double segmentGap(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
    auto toSegment = [](Vec2 p, Vec2 u, Vec2 v) {
        const double dx = v.x - u.x, dy = v.y - u.y;
        const double t = std::clamp(((p.x - u.x) * dx + (p.y - u.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        return std::hypot(p.x - (u.x + t * dx), p.y - (u.y + t * dy));
    };
    return std::min({toSegment(a, c, d), toSegment(b, c, d), toSegment(c, a, b), toSegment(d, a, b)});
}

} // namespace

// Fig 2.6 as reconstructed: segment 1 no longer lies along segment 4 (it was (3, 3)–(8, 6), within
// 0.2 of 4's line and over it from x = 6 to 8), and every segment is the case the text says.
TEST(ClipLesson, SegmentsOneAndFourStandApart)
{
    const auto scene = std::get<ClipScene>(findLessonProgram("L02")->defaultScene());
    ASSERT_EQ(scene.segments.size(), 6u);
    const auto& s1 = scene.segments[0];
    const auto& s4 = scene.segments[3];
    EXPECT_EQ(s1.a, (Vec2{3, 3}));
    EXPECT_EQ(s1.b, (Vec2{5, 7}));
    // Nearest: 4's end (6, 5) to 1's line through (3, 3) and (5, 7): |2·2 − 4·3| / √20 = 8 / √20.
    EXPECT_NEAR(segmentGap(s1.a, s1.b, s4.a, s4.b), 8 / std::sqrt(20.0), 1e-12);
    const int want[6] = {1, 2, 2, 4, 3, 3};
    for (std::size_t i = 0; i < 6; ++i) {
        const auto& g = scene.segments[i];
        EXPECT_EQ(thesisCase(outcode(g.a, kWindow), outcode(g.b, kWindow)), want[i]) << "segment " << i + 1;
    }
}

// Line 4, one end inside and one outside, is the thesis's fourth case, "partly visible": the
// verdict says so, and its AND step is the one for that case.
TEST(ClipLesson, LineFourIsPartlyVisibleNotUndecided)
{
    const Step& s = l02Step("seg4.and");
    EXPECT_EQ(s.kind, "clip_and_partly");
    EXPECT_EQ(test::outcomeOf(s, "outcode"), "case4");
    EXPECT_EQ(var(s, "inner"), "P1");
    EXPECT_EQ(var(s, "outer"), "P2");
    EXPECT_EQ(var(s, "outer_bits"), "R");
    EXPECT_EQ(test::outcomeOf(l02Step("seg1.or"), "outcode"), "case1");
    EXPECT_EQ(test::outcomeOf(l02Step("seg2.and"), "outcode"), "case2");
    EXPECT_EQ(test::outcomeOf(l02Step("seg3.and"), "outcode"), "case2");
    EXPECT_EQ(test::outcomeOf(l02Step("seg5.and"), "outcode"), "case3");
    EXPECT_EQ(test::outcomeOf(l02Step("seg6.and"), "outcode"), "case3");
    EXPECT_EQ(l02Step("seg5.and").kind, "clip_and_maybe");
    EXPECT_EQ(l02Step("seg2.and").kind, "clip_and_outside");
    EXPECT_EQ(l02Step("seg1.or").kind, "clip_or_zero");
    EXPECT_EQ(l02Step("seg1.result").kind, "clip_result_whole");
    EXPECT_EQ(l02Step("seg2.result").kind, "clip_result_none");
    EXPECT_EQ(l02Step("seg4.result").kind, "clip_result_part");
    EXPECT_EQ(l02Step("seg5.result").kind, "clip_result_cross");
    EXPECT_EQ(l02Step("seg6.result").kind, "clip_result_none_after_cut");
}

// The bit table of line 4's AND step, by hand: P1 (6, 5) 0000, P2 (12, 8) 0010 (x > 10; y = 8 is
// on the top edge, so T is 0), OR 0010, AND 0000, with the thesis's symbols.
TEST(ClipLesson, TheBitTableHoldsBothCodesTheirOrAndAnd)
{
    const MatrixRecord* m = test::findMatrix(l02Step("seg4.and"), "bits");
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(m->rows, 4);
    ASSERT_EQ(m->cols, 4);
    EXPECT_EQ(m->values, (std::vector<double>{0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0}));
    EXPECT_EQ(m->symbolic[0], "T(1)");
    EXPECT_EQ(m->symbolic[7], "L(2)");
    EXPECT_EQ(m->symbolic[10], "R(1)+R(2)");
    EXPECT_EQ(m->symbolic[12], "T(1)\u00b7T(2)");
    // The outcodes step shows the two codes only; the OR step adds the OR.
    EXPECT_EQ(test::findMatrix(l02Step("seg4.outcodes"), "bits")->rows, 2);
    EXPECT_EQ(test::findMatrix(l02Step("seg4.or"), "bits")->rows, 3);
}

// The deciding bit's edge is drawn: line 2, (3, 9)–(9, 11), is discarded by T (both y > 8), so its
// AND step draws the line y = 8; line 4's cut is at R, x = 10; line 6 is discarded after its cut by T.
TEST(ClipLesson, TheDecidingEdgeIsDrawn)
{
    auto edgeOf = [](const Step& s) {
        const PointsRecord* e = test::pointsOf(s, "edge");
        EXPECT_NE(e, nullptr) << s.id;
        return e ? *e : PointsRecord{};
    };
    const PointsRecord two = edgeOf(l02Step("seg2.and"));
    ASSERT_EQ(two.points.size(), 2u);
    EXPECT_EQ(two.points[0]->y, 8);
    EXPECT_EQ(two.points[1]->y, 8);
    EXPECT_EQ(two.role, Role::Result);
    EXPECT_EQ(test::pointsOf(l02Step("seg2.and"), "edge_names")->texts, (std::vector<std::string>{"T: P1, P2"}));
    const PointsRecord four = edgeOf(l02Step("seg4.clip1"));
    ASSERT_EQ(four.points.size(), 2u);
    EXPECT_EQ(four.points[0]->x, 10);
    EXPECT_EQ(four.points[1]->x, 10);
    EXPECT_EQ(var(l02Step("seg4.clip1"), "line"), "x = xmax = 10");
    const PointsRecord six = edgeOf(l02Step("seg6.result"));
    EXPECT_EQ(six.points[0]->y, 8);
    // The OR test that decides case 1 has no bit to point at.
    EXPECT_EQ(test::pointsOf(l02Step("seg1.or"), "edge"), nullptr);
    // The segment under study stays the boldest: the edge is a result, the segment the subject.
    EXPECT_EQ(test::pointsOf(l02Step("seg2.and"), "segment")->role, Role::Subject);
}

// Each step's reasoning names its own numbers: why each end has its code, which edge was cut.
TEST(ClipLesson, TheTextsVariablesSayWhy)
{
    const Step& o = l02Step("seg2.outcodes");
    EXPECT_EQ(var(o, "why1"), "T: y = 9 > ymax = 8");
    EXPECT_EQ(var(o, "why2"), "T: y = 11 > ymax = 8");
    EXPECT_EQ(var(l02Step("seg1.outcodes"), "why1"), "2 \u2264 x = 3 \u2264 10, 2 \u2264 y = 3 \u2264 8");
    EXPECT_EQ(var(l02Step("seg3.outcodes"), "why1"), "B: y = 1 < ymin = 2; R: x = 11 > xmax = 10");
    const Step& c = l02Step("seg5.clip1");
    EXPECT_EQ(c.kind, "clip_edge_again");
    EXPECT_EQ(var(c, "moved"), "P1\u2032");
    EXPECT_EQ(var(c, "at"), "(2, 6)");
    EXPECT_EQ(var(c, "next"), "P2");
    EXPECT_EQ(var(c, "next_edge"), "T");
    EXPECT_EQ(l02Step("seg5.clip2").kind, "clip_edge_inside");
    const Step& six = l02Step("seg6.clip1");
    EXPECT_EQ(six.kind, "clip_edge_outside");
    EXPECT_EQ(var(six, "at"), "(2, 9)");
    EXPECT_EQ(var(six, "and_bits"), "T");
    EXPECT_EQ(var(l02Step("seg5.result"), "edges"), "L, T");
    EXPECT_EQ(var(l02Step("seg5.result"), "part"), "(2, 6) \u2013 (4, 8)");
}

// The prime goes on the end a cut moved: line 5's first cut moves P1 only; its second moves P2,
// and P1 keeps the prime of the first. The bit table's symbols follow.
TEST(ClipLesson, ThePrimeFollowsTheEndThatMoved)
{
    const Step& one = l02Step("seg5.clip1");
    EXPECT_EQ(test::pointsOf(one, "endpoints")->texts, (std::vector<std::string>{"P1\u2032  0000", "P2  1000"}));
    EXPECT_EQ(test::findMatrix(one, "bits")->symbolic[0], "T(1\u2032)");
    EXPECT_EQ(test::findMatrix(one, "bits")->symbolic[4], "T(2)");
    EXPECT_EQ(var(one, "other"), "P2");
    const Step& two = l02Step("seg5.clip2");
    EXPECT_EQ(test::pointsOf(two, "endpoints")->texts,
              (std::vector<std::string>{"P1\u2032  0000", "P2\u2032  0000"}));
    EXPECT_EQ(var(two, "moved"), "P2\u2032");
    EXPECT_EQ(var(two, "other"), "P1\u2032");
}

// The summary's table: a row per segment with its codes, OR, AND, cuts, visible part and case.
TEST(ClipLesson, TheSummaryTableHasEverySegment)
{
    const Step& s = l02Step("summary");
    std::vector<const DecisionRecord*> rows;
    for (const Record& r : s.records)
        if (const auto* d = std::get_if<DecisionRecord>(&r); d && d->test == "summary_row") rows.push_back(d);
    ASSERT_EQ(rows.size(), 6u);
    auto input = [](const DecisionRecord* d, const char* key) {
        for (const auto& [k, v] : d->inputs)
            if (k == key) return std::get<std::string>(v);
        return std::string();
    };
    const char* outcomes[6] = {"case1", "case2", "case2", "case4", "case3", "case3"};
    const char* cuts[6] = {"\u2014", "\u2014", "\u2014", "R", "L, T", "L"};
    const char* parts[6] = {"(3, 3) \u2013 (5, 7)", "\u2014", "\u2014", "(6, 5) \u2013 (10, 7)", "(2, 6) \u2013 (4, 8)",
                            "\u2014"};
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(rows[i]->outcome, outcomes[i]) << i;
        EXPECT_EQ(input(rows[i], "cuts"), cuts[i]) << i;
        EXPECT_EQ(input(rows[i], "part"), parts[i]) << i;
        EXPECT_EQ(rows[i]->link, "seg" + std::to_string(i + 1) + ".result");
    }
    EXPECT_EQ(input(rows[2], "code1"), "0110");
    EXPECT_EQ(input(rows[2], "or"), "0110");
    EXPECT_EQ(input(rows[2], "and"), "0010");
    // What was thrown away is drawn faint: segments 2, 3, 6 whole, and the cut-off ends of 4 and 5.
    const PointsRecord* away = test::pointsOf(s, "discarded");
    ASSERT_NE(away, nullptr);
    EXPECT_EQ(away->role, Role::Discarded);
    EXPECT_EQ(away->points.size(), 2u * (3 + 1 + 2));
}

// The regions step tints the nine regions: the window white, each side its bit's tint, a corner
// the mean of its two neighbours'; the tints change exactly on the edges' lines.
TEST(ClipLesson, TheNineRegionsAreTinted)
{
    const Step& s = l02Step("regions");
    const ImageRecord* img = test::findRecord<ImageRecord>(s, "region_shading");
    ASSERT_NE(img, nullptr);
    auto at = [&](double x, double y) {
        const int col = static_cast<int>((x - img->at.xmin) / (img->at.xmax - img->at.xmin) * img->width);
        const int row = static_cast<int>((img->at.ymax - y) / (img->at.ymax - img->at.ymin) * img->height);
        return img->rgb[static_cast<std::size_t>(row) * img->width + col];
    };
    EXPECT_EQ(at(6, 5), 0xFFFFFFu);
    const std::uint32_t top = at(6, 9), left = at(1, 5), corner = at(1, 9);
    EXPECT_NE(top, 0xFFFFFFu);
    EXPECT_NE(top, left);
    for (int shift : {16, 8, 0})
        EXPECT_EQ((corner >> shift) & 0xff, (((top >> shift) & 0xff) + ((left >> shift) & 0xff)) / 2) << shift;
    // Just either side of x = xmin = 2 and of y = ymax = 8.
    EXPECT_EQ(at(2.01, 5), 0xFFFFFFu);
    EXPECT_EQ(at(1.99, 5), left);
    EXPECT_EQ(at(6, 7.99), 0xFFFFFFu);
    EXPECT_EQ(at(6, 8.01), top);
}

} // namespace cg
