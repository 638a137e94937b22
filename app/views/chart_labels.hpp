// Labels of a chart's points, placed where they cover no other label, no point and no line that
// matters (LabelLayout, as the plane view places its labels), each time the chart is drawn: after
// a zoom, a drag or on an export page alike.
#pragma once

#include "views/label_layout.hpp"

#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>
#include <qcustomplot.h>

#include <vector>

namespace cgstep {

class ChartPointLabels : public QCPAbstractItem {
    Q_OBJECT
public:
    explicit ChartPointLabels(QCustomPlot* plot);
    // A point at (x, y) in the plot's coordinates, with its label in its colour.
    void add(QPointF at, const QString& text, const QColor& colour);
    // A line of the chart (plot coordinates) that labels keep off when they can.
    void avoid(const std::vector<QPointF>& polyline) { lines_.push_back(polyline); }
    // Every label as last drawn, in pixels.
    const QList<TextBox>& placed() const { return placed_; }

    double selectTest(const QPointF&, bool, QVariant* = nullptr) const override { return -1; }

protected:
    void draw(QCPPainter* painter) override;

private:
    struct Point {
        QPointF at;
        QString text;
        QColor colour;
    };
    QPointF pixel(QPointF at) const;
    std::vector<Point> points_;
    std::vector<std::vector<QPointF>> lines_;
    QList<TextBox> placed_;
};

} // namespace cgstep
