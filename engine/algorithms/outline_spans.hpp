// Which pixel centres a convex outline on the screen holds: the test of one point, and the run of
// centres on one row, found where the edges cross the row instead of by testing every centre.
// The two agree to the bit. A centre's side of an edge is one expression, and along a row that
// expression is monotone (rounding keeps order), so each edge keeps a prefix or a suffix of the
// row's centres and the run is where they overlap.
#pragma once

#include "core/geometry.hpp"

#include <span>
#include <vector>

namespace cg {

// ≥ 0 when s is left of the edge from a along d (to a + d) or on its line. The one expression of
// the test: the per-point test and the runs both call it, so that they agree to the bit.
inline double sideOf(Vec2 a, Vec2 d, Vec2 s) { return d.x * (s.y - a.y) - d.y * (s.x - a.x); }
inline Vec2 along(Vec2 a, Vec2 b) { return {b.x - a.x, b.y - a.y}; }

// Whether s is left of, or on, every edge of the closed outline (its last vertex back to its first).
bool insideOutline(std::span<const Vec2> outline, Vec2 s);

// The columns first … last, inclusive; none when first > last.
struct ColumnRun {
    int first = 0, last = -1;
};

// The runs of one outline after another over the same rows of centres: column c's at x[c],
// increasing, evenly `step` apart. Its storage is kept from outline to outline.
class OutlineRuns {
public:
    OutlineRuns(std::span<const double> x, double step) : x_(x), step_(step) {}
    // For each row, its centres at height y[k] (rows from the top: y decreasing), the columns of
    // `within` whose centres are inside the outline: exactly those for which insideOutline holds,
    // whatever the outline's shape. Valid until the next call.
    std::span<const ColumnRun> rows(std::span<const Vec2> outline, std::span<const double> y, ColumnRun within);

private:
    struct Edge {
        Vec2 a, d, b;          // from a along d to b
        double u0 = 0, du = 0; // the column where the edge's line crosses the row at y: u0 + du·y
        bool holds(std::span<const double> x, int c, double y) const { return sideOf(a, d, {x[c], y}) >= 0; }
    };
    void setOutline(std::span<const Vec2> outline);
    ColumnRun runOf(double y, ColumnRun within, const Edge* startBy, const Edge* endBy) const;
    ColumnRun cutOneByOne(double y, ColumnRun within) const;
    std::span<const double> x_;
    double step_;
    // By the sign of b.y − a.y: > 0, the side falls along a row and the edge ends the run; < 0, it
    // rises and the edge starts it; 0 (or not a number), the same side all along. Ends by their
    // lower end a, starts by their lower end b, from the top: a row's crossings, walking down.
    std::vector<Edge> ends_, starts_, level_;
    std::vector<ColumnRun> runs_;
};

} // namespace cg
