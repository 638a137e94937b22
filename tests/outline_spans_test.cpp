// The runs of centres inside an outline, row by row, against the per-point test at every centre:
// by hand on a square whose edges run through centres, and on seeded outlines of every shape
// (convex, not convex, crossing themselves, with level edges, repeated vertices, vertices on
// centres, far past the row), where only the per-point test defines the answer.
#include "algorithms/outline_spans.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace cg {

namespace {

// Centres at x = 0, 1, … , n − 1 on rows y = top, top − 1, … .
std::vector<double> centres(int n, double from = 0)
{
    std::vector<double> x(n);
    for (int c = 0; c < n; ++c) x[c] = from + c;
    return x;
}

// Every row's run, and every centre's own test, must say the same.
void expectRunsAreThePointTest(const std::vector<Vec2>& outline, const std::vector<double>& x,
                               const std::vector<double>& y, ColumnRun within)
{
    OutlineRuns runs(x, 1);
    const auto got = runs.rows(outline, y, within);
    ASSERT_EQ(got.size(), y.size());
    for (std::size_t r = 0; r < y.size(); ++r)
        for (int c = within.first; c <= within.last; ++c) {
            const bool inRun = c >= got[r].first && c <= got[r].last;
            ASSERT_EQ(inRun, insideOutline(outline, {x[c], y[r]})) << "row " << r << " (y " << y[r] << "), column " << c
                                                                   << ": run " << got[r].first << " … " << got[r].last;
        }
}

} // namespace

TEST(OutlineRuns, ASquareThroughCentresByHand)
{
    // The square 1 ≤ x ≤ 3, −1 ≤ y ≤ 1 over centres 0 … 4 on rows y = 2, 1, 0, −1, −2: its edges
    // run through centres, which count as inside.
    const std::vector<Vec2> square = {{1, -1}, {3, -1}, {3, 1}, {1, 1}};
    const std::vector<double> x = centres(5), y = {2, 1, 0, -1, -2};
    OutlineRuns runs(x, 1);
    const auto got = runs.rows(square, y, {0, 4});
    ASSERT_EQ(got.size(), 5u);
    EXPECT_GT(got[0].first, got[0].last);
    for (int r = 1; r <= 3; ++r) {
        EXPECT_EQ(got[r].first, 1);
        EXPECT_EQ(got[r].last, 3);
    }
    EXPECT_GT(got[4].first, got[4].last);
    // Cut to the columns asked for.
    const auto cut = runs.rows(square, y, {2, 4});
    EXPECT_EQ(cut[2].first, 2);
    EXPECT_EQ(cut[2].last, 3);
}

TEST(OutlineRuns, SeededOutlinesOfEveryShapeAreThePointTest)
{
    std::mt19937 rng(1988);
    std::uniform_real_distribution<double> u(-3, 23);
    std::uniform_int_distribution<int> count(3, 9), grid(-2, 22);
    const std::vector<double> x = centres(20);
    std::vector<double> y;
    for (int r = 0; r < 24; ++r) y.push_back(21 - r);
    for (int k = 0; k < 400; ++k) {
        std::vector<Vec2> p;
        const int n = count(rng);
        for (int i = 0; i < n; ++i) {
            // A third of the vertices on the grid of centres (level edges, edges through centres),
            // a few repeated, the rest anywhere.
            const int kind = static_cast<int>(rng() % 6);
            if (kind < 2)
                p.push_back({static_cast<double>(grid(rng)), static_cast<double>(grid(rng))});
            else if (kind == 2 && !p.empty())
                p.push_back(p.back());
            else
                p.push_back({u(rng), u(rng)});
        }
        expectRunsAreThePointTest(p, x, y, {0, 19});
        expectRunsAreThePointTest(p, x, y, {5, 12});
    }
}

TEST(OutlineRuns, ConvexOutlinesFarPastTheRowAreThePointTest)
{
    // Regular polygons of 3 to 100 vertices, small and huge, about centres on and off the grid.
    const std::vector<double> x = centres(40, -20);
    std::vector<double> y;
    for (int r = 0; r < 40; ++r) y.push_back(19.5 - r);
    for (int n : {3, 4, 7, 100})
        for (double radius : {0.7, 6.0, 19.5, 1e9})
            for (Vec2 c : {Vec2{0, 0}, Vec2{0.5, -0.25}, Vec2{15, 18}}) {
                std::vector<Vec2> p;
                for (int i = 0; i < n; ++i) {
                    const double a = 2 * 3.141592653589793 * i / n + 0.1;
                    p.push_back({c.x + radius * std::cos(a), c.y + radius * std::sin(a)});
                }
                expectRunsAreThePointTest(p, x, y, {0, 39});
            }
}

} // namespace cg
