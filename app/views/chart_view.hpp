// A chart of a step's 2D records (QCustomPlot): curves as lines, markers as dots, the axis
// titles and legend in the current language. The only file that includes qcustomplot.h.
#pragma once

#include "core/record.hpp"

#include <QHash>
#include <QWidget>

#include <functional>

class QCustomPlot;

namespace cgstep {

class ChartView : public QWidget {
    Q_OBJECT
public:
    using LabelFor = std::function<QString(const QString& name)>;
    explicit ChartView(QWidget* parent = nullptr);

    void setLessonSteps(const std::vector<cg::Step>& steps);
    void setStep(const cg::Step* step, const LabelFor& label);
    // Before the window is grabbed at `scale` device pixels per pixel: a sharp buffer, replotted.
    void prepareGrab(double scale);
    int curveCount() const;

private:
    QCustomPlot* plot();
    QCustomPlot* plot_ = nullptr;
    QHash<QString, QColor> colours_;
};

} // namespace cgstep
