#include "algorithms/outline_spans.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

bool insideOutline(std::span<const Vec2> p, Vec2 s)
{
    for (std::size_t i = 0; i < p.size(); ++i)
        if (sideOf(p[i], along(p[i], p[(i + 1) % p.size()]), s) < 0) return false;
    return true;
}

namespace {

// The first index of [a, b) where `holds` is false, given that it holds on a prefix (b when it
// holds on all of it), walked to from the guess: the edge's own crossing, a step away at most but
// where rounding is far coarser than a pixel.
template <class Holds>
int endOfPrefix(int a, int b, int guess, Holds holds)
{
    int p = std::clamp(guess, a, b);
    while (p < b && holds(p)) ++p;
    while (p > a && !holds(p - 1)) --p;
    return p;
}

// u clamped to [lo, hi], lo when u is not a number; then rounded down or up. Without branches:
// along a row the crossings land inside and outside the run in no order a predictor follows.
double clampTo(double u, int lo, int hi)
{
    return std::min(static_cast<double>(hi), std::max(static_cast<double>(lo), u));
}
int floorIn(double u, int lo, int hi)
{
    u = clampTo(u, lo, hi);
    const int c = static_cast<int>(u); // u ≥ lo ≥ −1: the cast rounds up below 0, fixed next
    return c - (c > u);
}
int ceilIn(double u, int lo, int hi)
{
    u = clampTo(u, lo, hi);
    const int c = static_cast<int>(u);
    return c + (c < u);
}

} // namespace

void OutlineRuns::setOutline(std::span<const Vec2> p)
{
    ends_.clear(), starts_.clear(), level_.clear();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = i + 1 < p.size() ? p[i + 1] : p[0];
        Edge e{a, along(a, b), b};
        e.du = e.d.x / e.d.y / step_;
        e.u0 = (a.x - x_[0]) / step_ - e.du * a.y;
        (e.d.y > 0 ? ends_ : e.d.y < 0 ? starts_ : level_).push_back(e);
    }
    std::sort(ends_.begin(), ends_.end(), [](const Edge& e, const Edge& f) { return e.a.y > f.a.y; });
    std::sort(starts_.begin(), starts_.end(), [](const Edge& e, const Edge& f) { return e.b.y > f.b.y; });
}

// The run between the crossings of the two edges that cross the row, rounded to the centres on
// their inner side, then checked with the edges' own test: outside just past each end for the edge
// that set it, and inside at the ends for every edge. That proves it exact (each edge keeps a
// prefix or a suffix); when rounding made a crossing miss, the edges cut one by one.
inline ColumnRun OutlineRuns::runOf(double y, ColumnRun within, const Edge* startBy, const Edge* endBy) const
{
    if (within.first > within.last) return within;
    for (const Edge& e : level_)
        if (!e.holds(x_, within.first, y)) return {}; // the same all along the row
    ColumnRun run = within;
    if (startBy) run.first = ceilIn(startBy->u0 + startBy->du * y, within.first, within.last + 1);
    if (endBy) run.last = floorIn(endBy->u0 + endBy->du * y, within.first - 1, within.last);
    bool exact = (run.first == within.first || !startBy->holds(x_, run.first - 1, y)) &
                 (run.last == within.last || !endBy->holds(x_, run.last + 1, y));
    if (run.first <= run.last) {
        for (const Edge& e : starts_) exact &= e.holds(x_, run.first, y);
        for (const Edge& e : ends_) exact &= e.holds(x_, run.last, y);
    }
    return exact ? run : cutOneByOne(y, within);
}

std::span<const ColumnRun> OutlineRuns::rows(std::span<const Vec2> outline, std::span<const double> y, ColumnRun within)
{
    setOutline(outline);
    runs_.clear();
    std::size_t s = 0, e = 0; // the edges crossing the row: the highest whose lower end is below it
    for (const double h : y) {
        while (s + 1 < starts_.size() && starts_[s].b.y > h) ++s;
        while (e + 1 < ends_.size() && ends_[e].a.y > h) ++e;
        runs_.push_back(runOf(h, within, starts_.empty() ? nullptr : &starts_[s], ends_.empty() ? nullptr : &ends_[e]));
    }
    return runs_;
}

// Each edge in turn cuts the run where its own test changes, searched from its crossing.
ColumnRun OutlineRuns::cutOneByOne(double y, ColumnRun run) const
{
    for (const Edge& e : starts_) {
        if (run.first > run.last) return run;
        const auto outside = [&](int c) { return !e.holds(x_, c, y); };
        run.first = endOfPrefix(run.first, run.last + 1, ceilIn(e.u0 + e.du * y, run.first, run.last + 1), outside);
    }
    for (const Edge& e : ends_) {
        if (run.first > run.last) return run;
        const auto inside = [&](int c) { return e.holds(x_, c, y); };
        run.last = endOfPrefix(run.first, run.last + 1, ceilIn(e.u0 + e.du * y, run.first, run.last + 1), inside) - 1;
    }
    return run;
}

} // namespace cg
