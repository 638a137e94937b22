// The Lab: speed against accuracy for every method of the pipeline, measured here by the same
// engine code the lessons run (lab/), on a worker thread behind a progress bar that can be
// cancelled. Four charts (QCustomPlot), each exported as PNG, PDF or CSV.
#pragma once

#include "views/lab_charts.hpp"
#include "lab/row.hpp"

#include <QWidget>

#include <atomic>
#include <optional>

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QThread;

namespace cgstep {

class LabWindow : public QWidget {
    Q_OBJECT
public:
    explicit LabWindow(QWidget* parent = nullptr);
    ~LabWindow() override;

    // Shows the chart of a stage (sphere, shading, hidden, …): the one a lesson links to.
    void showStage(const std::string& stage);
    // Measures every stage; `quick` as `cgstep bench --quick`, `tinySize` > 0 as the tests do.
    void run(bool quick, int tinySize = 0);
    void cancel();
    bool running() const { return worker_ != nullptr; }
    const lab::Rows& rows() const { return rows_; }
    QCustomPlot* plot(LabChart chart) const;
    // The current chart to a file: .png, .pdf or .csv by its suffix; false when it cannot be written.
    bool exportChart(const QString& path) const;
    QStringList shownTexts() const;

signals:
    void finished();

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void redraw();
    void showStatus();
    void done(lab::Rows rows, std::optional<double> chosenFacets, bool cancelled);
    LabChart currentChart() const;

    QTabWidget* tabs_;
    QComboBox* stage_;
    QCheckBox* quick_;
    QPushButton *runButton_, *cancelButton_, *pngButton_, *pdfButton_, *csvButton_;
    QProgressBar* progress_;
    QLabel* status_;
    QCustomPlot* plots_[4] = {};
    QLabel* notes_[4] = {};
    QThread* worker_ = nullptr;
    std::atomic<bool> cancel_{false};
    lab::Rows rows_;
    std::optional<double> chosenFacets_;
    bool cancelled_ = false;
};

} // namespace cgstep
