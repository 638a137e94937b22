#include "panels/matrix_grid.hpp"

#include <QFontMetricsF>
#include <QPainter>

namespace cgstep {

namespace {
constexpr double kCellPadX = 9, kCellPadY = 3, kBracket = 7;
}

MatrixGrid::MatrixGrid(QStringList cells, int rows, int cols, const QFont& font, bool numeric, QColor colour)
    : cells_(std::move(cells)), rows_(rows), cols_(cols), font_(font), numeric_(numeric), colour_(colour)
{
    const QFontMetricsF fm(font_);
    // A single column (a vector) or a single row keeps tighter cells.
    const double pad = cols_ == 1 || rows_ == 1 ? kCellPadX * 0.6 : kCellPadX;
    for (int c = 0; c < cols_; ++c) {
        double w = 0;
        for (int r = 0; r < rows_; ++r) w = std::max(w, fm.horizontalAdvance(cells_.value(r * cols_ + c)));
        colWidths_ << w + 2 * pad;
        width_ += w + 2 * pad;
    }
    width_ += 2 * kBracket;
    height_ = rows_ * (fm.height() + 2 * kCellPadY);
}

void MatrixGrid::paint(QPainter& p, QPointF tl) const
{
    const QFontMetricsF fm(font_);
    const double rowH = fm.height() + 2 * kCellPadY;
    const double pad = cols_ == 1 || rows_ == 1 ? kCellPadX * 0.6 : kCellPadX;
    p.save();
    // Brackets: a vertical stroke with a short serif at each end.
    p.setPen(QPen(QColor(0x30, 0x30, 0x30), 1.4));
    const double l = tl.x() + 1, r = tl.x() + width_ - 1, t = tl.y() + 1, b = tl.y() + height_ - 1;
    p.drawLine(QPointF(l, t), QPointF(l, b));
    p.drawLine(QPointF(l, t), QPointF(l + kBracket - 2, t));
    p.drawLine(QPointF(l, b), QPointF(l + kBracket - 2, b));
    p.drawLine(QPointF(r, t), QPointF(r, b));
    p.drawLine(QPointF(r, t), QPointF(r - kBracket + 2, t));
    p.drawLine(QPointF(r, b), QPointF(r - kBracket + 2, b));
    p.setFont(font_);
    p.setPen(colour_);
    for (int row = 0; row < rows_; ++row) {
        double x = tl.x() + kBracket;
        for (int c = 0; c < cols_; ++c) {
            const QRectF cell(x + pad, tl.y() + row * rowH, colWidths_[c] - 2 * pad, rowH);
            p.drawText(cell, (numeric_ ? Qt::AlignRight : Qt::AlignHCenter) | Qt::AlignVCenter | Qt::TextDontClip, cells_.value(row * cols_ + c));
            x += colWidths_[c];
        }
    }
    p.restore();
}

} // namespace cgstep
