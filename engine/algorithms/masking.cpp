#include "algorithms/masking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace cg {

Horizon::Horizon(int columns)
    : ymin(static_cast<std::size_t>(columns), std::numeric_limits<double>::infinity()),
      ymax(static_cast<std::size_t>(columns), -std::numeric_limits<double>::infinity())
{}

void Horizon::widen(int c, double lo, double hi)
{
    auto& a = ymin[static_cast<std::size_t>(c)];
    auto& b = ymax[static_cast<std::size_t>(c)];
    a = std::min(a, lo);
    b = std::max(b, hi);
}

namespace {

// The first column whose centre is at or right of x, clamped to 0…count (no int overflow).
int firstCentreAtOrAfter(const Columns& cols, double x)
{
    const double c = std::ceil((x - cols.xmin) / cols.width() - 0.5);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cols.count)));
}

// A line that meets no column centre: its whole y range, in the column of its middle.
std::vector<ColumnSample> narrowSample(const MaskLine& l, const Columns& cols)
{
    const double mid = 0.5 * (l.a.x + l.b.x);
    if (!(mid >= cols.xmin && mid < cols.xmax)) return {};
    const int c = std::min(cols.count - 1, static_cast<int>((mid - cols.xmin) / cols.width()));
    const bool up = l.a.y <= l.b.y;
    return {{c, 0, 1, up ? 0.0 : 1.0, up ? 1.0 : 0.0, std::min(l.a.y, l.b.y), std::max(l.a.y, l.b.y)}};
}

} // namespace

std::vector<ColumnSample> columnSamples(const MaskLine& l, const Columns& cols)
{
    const double x0 = std::min(l.a.x, l.b.x), x1 = std::max(l.a.x, l.b.x);
    const int c0 = firstCentreAtOrAfter(cols, x0), c1 = firstCentreAtOrAfter(cols, x1); // centres in [x0, x1)
    if (c0 >= c1) return narrowSample(l, cols);
    const auto tOf = [&](double x) { return (x - l.a.x) / (l.b.x - l.a.x); };
    std::vector<ColumnSample> out;
    for (int c = c0; c < c1; ++c) {
        // The column's strip, its first and last stretched to the line's ends (within the columns),
        // so that the strips cover the line.
        const double s0 = c == c0 ? std::max(x0, cols.xmin) : cols.xmin + c * cols.width();
        const double s1 = c == c1 - 1 ? std::min(x1, cols.xmax) : cols.xmin + (c + 1) * cols.width();
        const double t = tOf(cols.centre(c)), y = lerp(l.a, l.b, t).y;
        out.push_back({c, std::min(tOf(s0), tOf(s1)), std::max(tOf(s0), tOf(s1)), t, t, y, y});
    }
    return out;
}

namespace {

struct Span {
    double t0, t1;
};

struct Parts {
    std::vector<Span> visible, hidden;
    std::vector<bool> hiddenSamples;
};

// One column of a line against the arrays: what is seen, what is hidden; then the arrays widen.
// A sample with one y is hidden whole or not at all; a y range may be seen below and above.
bool maskSample(const ColumnSample& s, Horizon& h, Parts& parts)
{
    const bool some = h.drawn(s.column) && s.ylo <= h.ymax[static_cast<std::size_t>(s.column)] &&
                      s.yhi >= h.ymin[static_cast<std::size_t>(s.column)];
    if (!some) {
        parts.visible.push_back({s.t0, s.t1});
    } else if (s.ylo == s.yhi) {
        parts.hidden.push_back({s.t0, s.t1});
    } else {
        const double lo = h.ymin[static_cast<std::size_t>(s.column)], hi = h.ymax[static_cast<std::size_t>(s.column)];
        const auto tAt = [&](double y) { return s.tLo + (y - s.ylo) / (s.yhi - s.ylo) * (s.tHi - s.tLo); };
        const auto add = [&](std::vector<Span>& v, double ya, double yb) {
            if (ya < yb) v.push_back({std::min(tAt(ya), tAt(yb)), std::max(tAt(ya), tAt(yb))});
        };
        add(parts.visible, s.ylo, std::min(s.yhi, lo));
        add(parts.hidden, std::max(s.ylo, lo), std::min(s.yhi, hi));
        add(parts.visible, std::max(s.ylo, hi), s.yhi);
    }
    h.widen(s.column, s.ylo, s.yhi);
    parts.hiddenSamples.push_back(some);
    return some;
}

// Spans that touch become one piece of the line.
std::vector<Piece> piecesOf(std::vector<Span> spans, const MaskLine& l)
{
    std::sort(spans.begin(), spans.end(), [](Span p, Span q) { return p.t0 < q.t0; });
    std::vector<Span> merged;
    for (Span s : spans)
        if (!merged.empty() && s.t0 <= merged.back().t1 + 1e-12)
            merged.back().t1 = std::max(merged.back().t1, s.t1);
        else
            merged.push_back(s);
    std::vector<Piece> out;
    for (Span s : merged) out.push_back({lerp(l.a, l.b, s.t0), lerp(l.a, l.b, s.t1)});
    return out;
}

MaskedLine finish(const Parts& parts, const MaskLine& l, int columns, int hiddenColumns)
{
    return {piecesOf(parts.visible, l), piecesOf(parts.hidden, l), columns, hiddenColumns, parts.hiddenSamples};
}

} // namespace

MaskedLine Masking::draw(const MaskLine& line, Recorder* rec)
{
    Parts parts;
    int columns = 0, hidden = 0;
    for (const ColumnSample& s : columnSamples(line, cols_)) {
        ++columns;
        if (maskSample(s, horizon_, parts)) ++hidden;
    }
    ++drawnLines_;
    if (rec)
        rec->decision("masked",
                      {{"line", std::int64_t{drawnLines_}},
                       {"columns", std::int64_t{columns}},
                       {"hidden_columns", std::int64_t{hidden}}},
                      hidden == 0 ? "visible" : hidden == columns ? "hidden" : "partly_hidden");
    return finish(parts, line, columns, hidden);
}

std::vector<MaskedLine> maskLines(std::span<const MaskLine> lines, const Columns& cols, std::vector<Horizon>* after)
{
    Masking m(cols);
    std::vector<MaskedLine> out;
    for (const MaskLine& l : lines) {
        out.push_back(m.draw(l));
        if (after) after->push_back(m.horizon());
    }
    return out;
}

std::vector<MaskedLine> maskByColumnDepth(std::span<const MaskLine> lines, const Columns& cols)
{
    struct Entry {
        std::size_t line;
        ColumnSample s;
        double depth;
    };
    std::vector<std::vector<Entry>> byColumn(static_cast<std::size_t>(cols.count));
    for (std::size_t i = 0; i < lines.size(); ++i)
        for (const ColumnSample& s : columnSamples(lines[i], cols))
            byColumn[static_cast<std::size_t>(s.column)].push_back({i, s, lines[i].depthAt(0.5 * (s.tLo + s.tHi))});
    std::vector<Parts> parts(lines.size());
    std::vector<int> columns(lines.size(), 0), hidden(lines.size(), 0);
    Horizon h(cols.count);
    for (auto& entries : byColumn) {
        // This column's own order, nearest first; ties keep the lines' order.
        std::stable_sort(entries.begin(), entries.end(), [](const Entry& p, const Entry& q) { return p.depth < q.depth; });
        for (const Entry& e : entries) {
            ++columns[e.line];
            if (maskSample(e.s, h, parts[e.line])) ++hidden[e.line];
        }
    }
    std::vector<MaskedLine> out;
    for (std::size_t i = 0; i < lines.size(); ++i) out.push_back(finish(parts[i], lines[i], columns[i], hidden[i]));
    return out;
}

std::vector<Piece> disagreement(const MaskLine& line, const MaskedLine& a, const MaskedLine& b, const Columns& cols)
{
    const std::vector<ColumnSample> samples = columnSamples(line, cols);
    std::vector<Span> spans;
    for (std::size_t i = 0; i < samples.size() && i < a.hiddenSamples.size() && i < b.hiddenSamples.size(); ++i)
        if (a.hiddenSamples[i] != b.hiddenSamples[i]) spans.push_back({samples[i].t0, samples[i].t1});
    return piecesOf(spans, line);
}

std::vector<std::size_t> frontToBackOrder(std::span<const MaskLine> lines, SortKey key)
{
    const auto k = [key](const MaskLine& l) {
        switch (key) {
        case SortKey::Nearest: return std::min(l.za, l.zb);
        case SortKey::Farthest: return std::max(l.za, l.zb);
        case SortKey::Middle: break;
        }
        return 0.5 * (l.za + l.zb);
    };
    std::vector<std::size_t> order(lines.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return k(lines[i]) < k(lines[j]); });
    return order;
}

} // namespace cg
