// The clipper always ends: segments through window corners and along window edges, in windows
// with non-integer, tiny, huge and offset coordinates, where rounding can leave a cut point a
// hair outside the window. At most four cuts, and the same answer as Liang–Barsky within a
// tolerance scaled to the window.
#include "algorithms/clip.hpp"
#include "liang_barsky.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

namespace cg {

namespace {

std::string describe(Vec2 a, Vec2 b, const Rect& w)
{
    std::ostringstream s;
    s.precision(17);
    s << "window [" << w.xmin << ", " << w.ymin << ", " << w.xmax << ", " << w.ymax << "], segment [" << a.x << ", "
      << a.y << ", " << b.x << ", " << b.y << "]";
    return s.str();
}

// One clip checked against the reference: ends within four cuts, a visible part inside the window
// (exactly: its codes are 0000) and where Liang–Barsky puts it, within `tol`.
void expectAgrees(Vec2 a, Vec2 b, const Rect& w, double tol)
{
    const ClipResult got = clipSegment(a, b, w);
    const LiangBarsky want = liangBarsky(a, b, w);
    SCOPED_TRACE(describe(a, b, w));
    EXPECT_LE(got.intersections, 4);
    if (got.visible) {
        EXPECT_EQ(outcode(got.a, w), 0);
        EXPECT_EQ(outcode(got.b, w), 0);
    }
    if (got.visible != want.visible) {
        // Only a touch, a piece no longer than the tolerance, may fall either way by rounding.
        const Vec2 d = got.visible ? got.b - got.a : want.b - want.a;
        EXPECT_LE(std::hypot(d.x, d.y), tol);
        return;
    }
    if (!got.visible) return;
    EXPECT_NEAR(got.a.x, want.a.x, tol);
    EXPECT_NEAR(got.a.y, want.a.y, tol);
    EXPECT_NEAR(got.b.x, want.b.x, tol);
    EXPECT_NEAR(got.b.y, want.b.y, tol);
}

struct WindowCase {
    const char* name;
    Rect w;
};

const WindowCase kWindows[] = {
    {"non-integer", {0.3, 0.3, 0.9, 0.9}},
    {"thirds", {1.0 / 3, 2.0 / 3, 7.0 / 3, 5.0 / 3}},
    {"tiny", {1e-7, 2e-7, 1.3e-7, 2.1e-7}},
    {"huge", {-3.3e11, -1.7e11, 9.1e11, 4.3e11}},
    {"offset", {1e6 + 0.1, -2e6 + 0.7, 1e6 + 0.35, -2e6 + 0.95}},
};

double sizeOf(const Rect& w) { return std::max(w.width(), w.height()); }

// A tolerance scaled to the window: rounding in the cut formulas is a few ulps of the largest
// coordinate involved, and the segments here reach about four window sizes from it.
double toleranceFor(const Rect& w)
{
    const double magnitude =
        std::max({std::abs(w.xmin), std::abs(w.xmax), std::abs(w.ymin), std::abs(w.ymax)}) + 4 * sizeOf(w);
    return 1e-12 * magnitude;
}

} // namespace

// Regression: this segment passes exactly through the corner (0.9, 0.3); the cut at B landed a
// hair right of xmax (R), the cut at R a hair below ymin (B), and so on for ever.
TEST(ClipEnds, SegmentThroughANonIntegerCornerFromTheIssue)
{
    const Rect w{0.3, 0.3, 0.9, 0.9};
    const Vec2 a{-0.06, 1.02}, b{1.344, -0.033};
    const ClipResult silent = clipSegment(a, b, w);
    EXPECT_LE(silent.intersections, 4);
    Recorder rec;
    const ClipResult traced = clipSegment(a, b, w, &rec, 0);
    EXPECT_EQ(traced.visible, silent.visible);
    EXPECT_EQ(traced.intersections, silent.intersections);
    // outcodes, or, and, one step per cut, result.
    EXPECT_LE(rec.steps().size(), 3u + 4u + 1u);
    // Liang–Barsky by hand: the line meets x = 0.3 at y = 0.75 and y = 0.3 at x = 0.9.
    ASSERT_TRUE(silent.visible);
    EXPECT_NEAR(silent.a.x, 0.3, 1e-12);
    EXPECT_NEAR(silent.a.y, 0.75, 1e-12);
    EXPECT_NEAR(silent.b.x, 0.9, 1e-12);
    EXPECT_NEAR(silent.b.y, 0.3, 1e-12);
}

// A cut point that rounding leaves outside an edge its endpoint was already cut on is set onto
// that edge, and the step says so.
TEST(ClipEnds, ASnappedPointIsReportedOnItsStep)
{
    const Rect w{0.3, 0.3, 0.9, 0.9};
    Recorder rec;
    clipSegment({-0.06, 1.02}, {1.344, -0.033}, w, &rec, 0);
    int cuts = 0, snaps = 0;
    for (const Step& s : rec.steps()) {
        const bool cut = s.kind.rfind("clip_edge", 0) == 0; // clip_edge_inside, _outside, _again
        if (cut) ++cuts;
        for (const Record& r : s.records)
            if (const auto* d = std::get_if<DecisionRecord>(&r); d && d->test == "snap") {
                ++snaps;
                EXPECT_EQ(d->outcome, "snapped");
                EXPECT_TRUE(cut) << s.kind;
                // A hair: a power of ten well below the window's 0.6 (5.6×10⁻¹⁷, say).
                const std::string by = std::get<std::string>(d->inputs[2].second);
                EXPECT_NE(by.find("\u00d710\u207b\u00b9"), std::string::npos) << by;
            }
    }
    EXPECT_LE(cuts, 4);
    EXPECT_LE(snaps, cuts);
}

// Seeded: lines through each corner of each window at random angles, ends up to two window sizes
// away on either side (through the window, touching it, or grazing the corner from outside).
TEST(ClipEnds, SeededSegmentsThroughCornersEndAndAgreeWithLiangBarsky)
{
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> angle(0, 2 * 3.14159265358979), reach(0.01, 2);
    for (const WindowCase& c : kWindows) {
        SCOPED_TRACE(c.name);
        const Rect& w = c.w;
        const double size = sizeOf(w), tol = toleranceFor(w);
        for (int i = 0; i < 4000; ++i) {
            const Vec2 corner = corners(w)[static_cast<std::size_t>(i % 4)];
            const double t = angle(rng);
            const Vec2 d{std::cos(t) * size, std::sin(t) * size};
            const Vec2 a = corner + reach(rng) * d, b = corner - reach(rng) * d;
            expectAgrees(a, b, w, tol);
        }
    }
}

// Seeded: segments lying on an edge's line, and a hair either side of it, from outside to outside
// or to inside.
TEST(ClipEnds, SeededSegmentsAlongEdgesEndAndAgreeWithLiangBarsky)
{
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> along(-1.5, 2.5), hair(-4, 4);
    std::uniform_int_distribution<int> edge(0, 3);
    for (const WindowCase& c : kWindows) {
        SCOPED_TRACE(c.name);
        const Rect& w = c.w;
        const double tol = toleranceFor(w);
        for (int i = 0; i < 4000; ++i) {
            // u along the edge in window widths from its start; v the edge's coordinate, nudged
            // by a few ulps (or exactly on it, a third of the time).
            const int e = edge(rng);
            const bool horizontal = e < 2;
            const double lo = horizontal ? w.xmin : w.ymin, span = horizontal ? w.width() : w.height();
            double v = e == 0 ? w.ymax : e == 1 ? w.ymin : e == 2 ? w.xmax : w.xmin;
            if (i % 3) v += hair(rng) * (std::nextafter(v, HUGE_VAL) - v); // a few units in the last place
            const double u1 = lo + along(rng) * span, u2 = lo + along(rng) * span;
            const Vec2 a = horizontal ? Vec2{u1, v} : Vec2{v, u1}, b = horizontal ? Vec2{u2, v} : Vec2{v, u2};
            expectAgrees(a, b, w, tol);
        }
    }
}

// Seeded: a traced run of the corner cases takes no more steps than four cuts allow, and agrees
// with the silent run.
TEST(ClipEnds, TracedCornerCasesStayWithinFourCuts)
{
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> angle(0, 2 * 3.14159265358979), reach(0.01, 2);
    for (const WindowCase& c : kWindows) {
        const Rect& w = c.w;
        for (int i = 0; i < 200; ++i) {
            const Vec2 corner = corners(w)[static_cast<std::size_t>(i % 4)];
            const double t = angle(rng);
            const Vec2 d{std::cos(t) * sizeOf(w), std::sin(t) * sizeOf(w)};
            const Vec2 a = corner + reach(rng) * d, b = corner - reach(rng) * d;
            Recorder rec;
            const ClipResult traced = clipSegment(a, b, w, &rec, 0), silent = clipSegment(a, b, w);
            SCOPED_TRACE(describe(a, b, w));
            EXPECT_LE(rec.steps().size(), 8u);
            EXPECT_EQ(traced.visible, silent.visible);
            EXPECT_EQ(traced.a, silent.a);
            EXPECT_EQ(traced.b, silent.b);
        }
    }
}

} // namespace cg
