// A matrix drawn as a teacher writes one: entries in columns between two brackets, numbers
// right-aligned so that their decimal places line up, symbols centred. The values panel and the
// lesson text's typeset matrices draw with this one piece of code.
#pragma once

#include <QColor>
#include <QFont>
#include <QList>
#include <QStringList>

class QPainter;

namespace cgstep {

class MatrixGrid {
public:
    MatrixGrid() = default;
    MatrixGrid(QStringList cells, int rows, int cols, const QFont& font, bool numeric, QColor colour);

    double width() const { return width_; }
    double height() const { return height_; }
    int rows() const { return rows_; }
    int cols() const { return cols_; }
    const QStringList& cells() const { return cells_; }
    void paint(QPainter& p, QPointF topLeft) const;

private:
    QStringList cells_;
    int rows_ = 0, cols_ = 0;
    QFont font_;
    bool numeric_ = true;
    QColor colour_;
    QList<double> colWidths_;
    double width_ = 0, height_ = 0;
};

} // namespace cgstep
