// Masking (§2.3.3.1, fig 2.21), the floating horizon: lines on the screen drawn front to back,
// with Ymin and Ymax kept for every screen column. A later line is hidden in a column where it
// falls between that column's Ymin and Ymax; what it draws there widens them. The method needs
// the lines sorted by depth, which fig 2.22's pair makes impossible.
#pragma once

#include "core/geometry.hpp"
#include "core/record.hpp"

#include <array>
#include <span>
#include <vector>

namespace cg {

// A line on the screen with its depth (Z′) at each end; Z′ is linear along a projected line.
struct MaskLine {
    Vec2 a, b;
    double za = 0, zb = 0;
    double depthAt(double t) const { return za + t * (zb - za); }
};

// W columns over xmin ≤ x < xmax, each sampled at its centre.
struct Columns {
    double xmin = -1, xmax = 1;
    int count = 8;
    double width() const { return (xmax - xmin) / count; }
    double centre(int c) const { return xmin + (c + 0.5) * width(); }
};

// The two arrays; a column nothing has been drawn in has Ymin = +∞ and Ymax = −∞.
struct Horizon {
    std::vector<double> ymin, ymax;
    explicit Horizon(int columns = 0);
    bool drawn(int c) const { return ymin[static_cast<std::size_t>(c)] <= ymax[static_cast<std::size_t>(c)]; }
    bool hides(int c, double y) const
    {
        return ymin[static_cast<std::size_t>(c)] <= y && y <= ymax[static_cast<std::size_t>(c)];
    }
    void widen(int c, double lo, double hi);
};

using Piece = std::array<Vec2, 2>;

// A line after masking: the parts drawn and the parts hidden (off the columns: neither), how
// many of its columns were hidden (wholly or in part), and which, in columnSamples' order.
struct MaskedLine {
    std::vector<Piece> visible, hidden;
    int columns = 0, hiddenColumns = 0;
    std::vector<bool> hiddenSamples = {};
};

// One column's share of a line: the parameter range [t0, t1] of the line inside the column and
// the y range it has there (one y at the centre; a line that meets no centre, such as a
// vertical one, keeps its whole y range in the column of its middle).
struct ColumnSample {
    int column = 0;
    double t0 = 0, t1 = 1;
    double tLo = 0, tHi = 0; // where the line has its lowest and highest y in the column
    double ylo = 0, yhi = 0;
};
std::vector<ColumnSample> columnSamples(const MaskLine& line, const Columns& cols);

// The method, one line at a time (a lesson shows each). With a recorder, each line's decision:
// test `masked`, inputs line, columns, hidden_columns; outcome visible, partly_hidden, hidden.
class Masking {
public:
    explicit Masking(Columns cols) : cols_(cols), horizon_(cols.count) {}
    MaskedLine draw(const MaskLine& line, Recorder* rec = nullptr);
    const Horizon& horizon() const { return horizon_; }
    const Columns& columns() const { return cols_; }

private:
    Columns cols_;
    Horizon horizon_;
    int drawnLines_ = 0;
};

// Every line in the order given (front to back); `after`, when given, gets the arrays after each.
std::vector<MaskedLine> maskLines(std::span<const MaskLine> frontToBack, const Columns& cols,
                                  std::vector<Horizon>* after = nullptr);

// What the method means when each column is sorted on its own, by the lines' depth there: the
// right picture, which no single order of whole lines may give (fig 2.22).
std::vector<MaskedLine> maskByColumnDepth(std::span<const MaskLine> lines, const Columns& cols);

// Where two maskings of the same line disagree: the line's part in each column hidden in one and
// not in the other.
std::vector<Piece> disagreement(const MaskLine& line, const MaskedLine& a, const MaskedLine& b, const Columns& cols);

// The keys a whole line can be sorted by, nearest first.
enum class SortKey { Nearest, Farthest, Middle };
std::vector<std::size_t> frontToBackOrder(std::span<const MaskLine> lines, SortKey key);

} // namespace cg
