// Masking, the floating horizon (§2.3.3.1): cases worked by hand on 8 columns over 0 ≤ x < 8
// (centres 0.5, 1.5, …, 7.5), and seeded random lines against a brute force written here: a
// sample is hidden when lines drawn before it reach both at or below it and at or above it.
#include "algorithms/masking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace cg {

namespace {

const Columns eight{0, 8, 8};

MaskLine line(double ax, double ay, double bx, double by, double za = 0, double zb = 0)
{
    return {{ax, ay}, {bx, by}, za, zb};
}

void expectPiece(const Piece& p, Vec2 a, Vec2 b)
{
    EXPECT_NEAR(p[0].x, a.x, 1e-12);
    EXPECT_NEAR(p[0].y, a.y, 1e-12);
    EXPECT_NEAR(p[1].x, b.x, 1e-12);
    EXPECT_NEAR(p[1].y, b.y, 1e-12);
}

double lengthOf(const std::vector<Piece>& ps)
{
    double s = 0;
    for (const Piece& p : ps) s += length(p[1] - p[0]);
    return s;
}

} // namespace

TEST(Masking, ALineThroughTheBandOfTwoIsHiddenInside)
{
    // y = 0 and y = 1 make a band; y = −1 + 3x/8 is inside it at the centres 3.5 and 4.5 only.
    const std::vector<MaskLine> lines = {line(0, 0, 8, 0), line(0, 1, 8, 1), line(0, -1, 8, 2)};
    std::vector<Horizon> after;
    const auto out = maskLines(lines, eight, &after);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[1].hiddenColumns, 0) << "one line alone hides nothing: Ymin = Ymax";
    ASSERT_EQ(out[2].hidden.size(), 1u);
    expectPiece(out[2].hidden[0], {3, 0.125}, {5, 0.875}); // the columns' strips, 3 ≤ x < 5
    ASSERT_EQ(out[2].visible.size(), 2u);
    expectPiece(out[2].visible[0], {0, -1}, {3, 0.125});
    expectPiece(out[2].visible[1], {5, 0.875}, {8, 2});
    EXPECT_EQ(out[2].columns, 8);
    EXPECT_EQ(out[2].hiddenColumns, 2);
    EXPECT_DOUBLE_EQ(after[1].ymin[3], 0);
    EXPECT_DOUBLE_EQ(after[1].ymax[3], 1);
    EXPECT_DOUBLE_EQ(after[2].ymin[0], -1 + 3 * 0.5 / 8); // widened below by the third line
    EXPECT_DOUBLE_EQ(after[2].ymax[7], -1 + 3 * 7.5 / 8);
}

TEST(Masking, ColumnsNothingReachedStayEmpty)
{
    const std::vector<MaskLine> lines = {line(0, 0, 3, 0)};
    std::vector<Horizon> after;
    maskLines(lines, eight, &after);
    EXPECT_TRUE(after[0].drawn(2));
    EXPECT_FALSE(after[0].drawn(3)) << "3.5 is past the line's end";
    EXPECT_FALSE(after[0].hides(5, 0));
}

TEST(Masking, AVerticalLineIsSeenBelowAndAboveTheBand)
{
    const std::vector<MaskLine> lines = {line(0, 0, 8, 0), line(0, 1, 8, 1), line(2.2, -2, 2.2, 3)};
    const auto out = maskLines(lines, eight);
    ASSERT_EQ(out[2].visible.size(), 2u);
    expectPiece(out[2].visible[0], {2.2, -2}, {2.2, 0});
    expectPiece(out[2].visible[1], {2.2, 1}, {2.2, 3});
    ASSERT_EQ(out[2].hidden.size(), 1u);
    expectPiece(out[2].hidden[0], {2.2, 0}, {2.2, 1});
}

TEST(Masking, OffTheColumnsIsNeitherSeenNorHidden)
{
    const std::vector<MaskLine> lines = {line(-4, 0, 4, 0)};
    const auto out = maskLines(lines, eight);
    EXPECT_EQ(out[0].columns, 4);
    ASSERT_EQ(out[0].visible.size(), 1u);
    expectPiece(out[0].visible[0], {0, 0}, {4, 0});
}

TEST(Masking, TheRecorderGetsOneDecisionPerLine)
{
    const std::vector<MaskLine> lines = {line(0, 0, 8, 0), line(0, 1, 8, 1), line(0, -1, 8, 2), line(0, 0.5, 8, 0.5)};
    Masking m(eight);
    Recorder rec;
    rec.beginStep("s");
    for (const MaskLine& l : lines) m.draw(l, &rec);
    std::vector<std::string> outcomes;
    for (const Record& r : rec.steps()[0].records) outcomes.push_back(std::get<DecisionRecord>(r).outcome);
    EXPECT_EQ(outcomes, (std::vector<std::string>{"visible", "visible", "partly_hidden", "hidden"}));
}

TEST(Masking, SortKeysByHand)
{
    // Depth ranges [0, 3], [1, 2], [0.5, 4]: nearest 0, 1, 0.5; farthest 3, 2, 4; middle 1.5, 1.5, 2.25.
    const std::vector<MaskLine> lines = {line(0, 0, 1, 0, 0, 3), line(0, 0, 1, 0, 2, 1), line(0, 0, 1, 0, 4, 0.5)};
    EXPECT_EQ(frontToBackOrder(lines, SortKey::Nearest), (std::vector<std::size_t>{0, 2, 1}));
    EXPECT_EQ(frontToBackOrder(lines, SortKey::Farthest), (std::vector<std::size_t>{1, 0, 2}));
    EXPECT_EQ(frontToBackOrder(lines, SortKey::Middle), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(Masking, EachColumnSortedOnItsOwnGetsTheCrossingRight)
{
    // A band (y = 0 and 1) near on the left and far on the right; a line y = ½ the other way round.
    // Every whole-line order hides the middle line everywhere or nowhere; per column, only left of 4.
    const std::vector<MaskLine> lines = {line(0, 0, 8, 0, 0, 1), line(0, 1, 8, 1, 0, 1), line(0, 0.5, 8, 0.5, 1, 0)};
    const auto sorted = maskLines(lines, eight);
    EXPECT_EQ(sorted[2].hiddenColumns, 8);
    const auto right = maskByColumnDepth(lines, eight);
    ASSERT_EQ(right[2].hidden.size(), 1u);
    expectPiece(right[2].hidden[0], {0, 0.5}, {4, 0.5});
    EXPECT_EQ(right[0].hiddenColumns, 0);
    EXPECT_EQ(right[1].hiddenColumns, 0);
    const auto wrong = disagreement(lines[2], sorted[2], right[2], eight);
    ASSERT_EQ(wrong.size(), 1u);
    expectPiece(wrong[0], {4, 0.5}, {8, 0.5});
}

namespace {

// y of line l at x, when x is one of its sampled centres (a ≤ x < b in x).
std::optional<double> yAt(const MaskLine& l, double x)
{
    const double x0 = std::min(l.a.x, l.b.x), x1 = std::max(l.a.x, l.b.x);
    if (x < x0 || x >= x1) return std::nullopt;
    return l.a.y + (x - l.a.x) / (l.b.x - l.a.x) * (l.b.y - l.a.y);
}

bool onPieces(const std::vector<Piece>& ps, double x)
{
    for (const Piece& p : ps)
        if (std::min(p[0].x, p[1].x) - 1e-9 <= x && x <= std::max(p[0].x, p[1].x) + 1e-9) return true;
    return false;
}

// The brute force: hidden when the lines counted as in front reach at or below and at or above.
bool hiddenBy(const std::vector<double>& before, double y)
{
    bool below = false, above = false;
    for (double v : before) below |= v <= y, above |= v >= y;
    return below && above;
}

std::vector<MaskLine> randomLines(std::mt19937& rng, int n)
{
    std::uniform_real_distribution<double> x(-1, 17), y(-5, 5), z(0, 1);
    std::vector<MaskLine> lines;
    while (static_cast<int>(lines.size()) < n) {
        const MaskLine l = line(x(rng), y(rng), x(rng), y(rng), z(rng), z(rng));
        if (std::abs(l.a.x - l.b.x) > 1.5) lines.push_back(l); // meets a column centre
    }
    return lines;
}

} // namespace

TEST(Masking, SeededLinesAgreeWithTheBruteForce)
{
    const Columns cols{0, 16, 16};
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(seed);
        const std::vector<MaskLine> lines = randomLines(rng, 12);
        const auto out = maskLines(lines, cols);
        for (std::size_t k = 0; k < lines.size(); ++k) {
            const double x0 = std::min(lines[k].a.x, lines[k].b.x), x1 = std::max(lines[k].a.x, lines[k].b.x);
            const double total = length(lines[k].b - lines[k].a) * (std::min(x1, 16.0) - std::max(x0, 0.0)) / (x1 - x0);
            EXPECT_NEAR(lengthOf(out[k].visible) + lengthOf(out[k].hidden), total, 1e-9 * (1 + total))
                << "seed " << seed << ": every part of a line over the columns is seen or hidden";
            for (int c = 0; c < cols.count; ++c) {
                const double xc = cols.centre(c);
                const auto y = yAt(lines[k], xc);
                if (!y) continue;
                std::vector<double> before;
                for (std::size_t i = 0; i < k; ++i)
                    if (const auto v = yAt(lines[i], xc)) before.push_back(*v);
                const bool hidden = hiddenBy(before, *y);
                EXPECT_EQ(onPieces(out[k].hidden, xc), hidden) << "seed " << seed << " line " << k << " column " << c;
                EXPECT_EQ(onPieces(out[k].visible, xc), !hidden) << "seed " << seed << " line " << k << " column " << c;
            }
        }
    }
}

TEST(Masking, SeededLinesPerColumnAgreeWithTheBruteForce)
{
    const Columns cols{0, 16, 16};
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(100 + seed);
        const std::vector<MaskLine> lines = randomLines(rng, 10);
        const auto out = maskByColumnDepth(lines, cols);
        for (int c = 0; c < cols.count; ++c) {
            const double xc = cols.centre(c);
            for (std::size_t k = 0; k < lines.size(); ++k) {
                const auto y = yAt(lines[k], xc);
                if (!y) continue;
                const auto depth = [&](std::size_t i) {
                    return lines[i].za + (xc - lines[i].a.x) / (lines[i].b.x - lines[i].a.x) * (lines[i].zb - lines[i].za);
                };
                std::vector<double> nearer;
                for (std::size_t i = 0; i < lines.size(); ++i)
                    if (const auto v = yAt(lines[i], xc); v && (depth(i) < depth(k) || (depth(i) == depth(k) && i < k)))
                        nearer.push_back(*v);
                EXPECT_EQ(onPieces(out[k].hidden, xc), hiddenBy(nearer, *y)) << "seed " << seed << " line " << k;
            }
        }
    }
}

} // namespace cg
