#include "window/lab_window.hpp"

#include "session/lab_names.hpp"
#include "lab/mesh_search.hpp"
#include "lab/stages.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTabWidget>
#include <QThread>
#include <QVBoxLayout>

#include <qcustomplot.h>

namespace cgstep {

namespace {
constexpr LabChart kCharts[] = {LabChart::SpeedAccuracy, LabChart::Cost, LabChart::Stability, LabChart::Tessellation};
} // namespace

LabWindow::LabWindow(QWidget* parent) : QWidget(parent, Qt::Window)
{
    setObjectName(QStringLiteral("lab"));
    auto* v = new QVBoxLayout(this);
    auto* bar = new QHBoxLayout;
    quick_ = new QCheckBox(this);
    quick_->setChecked(true);
    runButton_ = new QPushButton(this);
    cancelButton_ = new QPushButton(this);
    cancelButton_->setEnabled(false);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1000);
    status_ = new QLabel(this);
    pngButton_ = new QPushButton(QStringLiteral("PNG"), this);
    pdfButton_ = new QPushButton(QStringLiteral("PDF"), this);
    csvButton_ = new QPushButton(QStringLiteral("CSV"), this);
    for (QWidget* w : std::initializer_list<QWidget*>{quick_, runButton_, cancelButton_, progress_, status_})
        bar->addWidget(w, w == progress_ ? 1 : 0);
    bar->addStretch();
    for (QPushButton* b : {pngButton_, pdfButton_, csvButton_}) bar->addWidget(b);
    v->addLayout(bar);
    tabs_ = new QTabWidget(this);
    for (std::size_t k = 0; k < 4; ++k) {
        auto* page = new QWidget(tabs_);
        auto* pv = new QVBoxLayout(page);
        if (k == 0) {
            stage_ = new QComboBox(page);
            for (const lab::Stage& s : lab::stages()) stage_->addItem(QString(), QString::fromUtf8(s.id.data(), static_cast<int>(s.id.size())));
            pv->addWidget(stage_);
            connect(stage_, &QComboBox::currentIndexChanged, this, [this] { redraw(); });
        }
        plots_[k] = new QCustomPlot(page);
        plots_[k]->setMinimumSize(480, 320);
        plots_[k]->legend->setVisible(true);
        plots_[k]->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
        pv->addWidget(plots_[k], 1);
        notes_[k] = new QLabel(page);
        notes_[k]->setWordWrap(true);
        pv->addWidget(notes_[k]);
        tabs_->addTab(page, QString());
    }
    v->addWidget(tabs_, 1);
    connect(tabs_, &QTabWidget::currentChanged, this, [this] { redraw(); });
    connect(runButton_, &QPushButton::clicked, this, [this] { run(quick_->isChecked()); });
    connect(cancelButton_, &QPushButton::clicked, this, &LabWindow::cancel);
    const auto exportAs = [this](const QString& suffix) {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export the chart"), QStringLiteral("lab.") + suffix,
                                                          QStringLiteral("*.") + suffix);
        if (!path.isEmpty() && !exportChart(path)) status_->setText(tr("Cannot write %1").arg(path));
    };
    connect(pngButton_, &QPushButton::clicked, this, [exportAs] { exportAs(QStringLiteral("png")); });
    connect(pdfButton_, &QPushButton::clicked, this, [exportAs] { exportAs(QStringLiteral("pdf")); });
    connect(csvButton_, &QPushButton::clicked, this, [exportAs] { exportAs(QStringLiteral("csv")); });
    resize(1100, 720);
    retranslate();
    redraw();
}

LabWindow::~LabWindow()
{
    if (worker_) {
        cancel();
        worker_->wait();
    }
}

QCustomPlot* LabWindow::plot(LabChart chart) const { return plots_[static_cast<int>(chart)]; }

LabChart LabWindow::currentChart() const { return kCharts[std::max(0, tabs_->currentIndex())]; }

void LabWindow::showStage(const std::string& stage)
{
    const LabChart chart = stage == "hidden"                                 ? LabChart::Cost
                           : stage == "intersection" || stage == "containment" ? LabChart::Stability
                           : stage == "shading"                              ? LabChart::Tessellation
                                                                             : LabChart::SpeedAccuracy;
    const int i = stage_->findData(QString::fromStdString(stage));
    if (i >= 0) stage_->setCurrentIndex(i);
    tabs_->setCurrentIndex(static_cast<int>(chart));
    show();
    raise();
    activateWindow();
}

void LabWindow::run(bool quick, int tinySize)
{
    if (worker_) return;
    cancel_ = false;
    runButton_->setEnabled(false);
    cancelButton_->setEnabled(true);
    progress_->setValue(0);
    status_->setText(tr("Measuring…"));
    worker_ = QThread::create([this, quick, tinySize] {
        lab::StageOptions o;
        o.quick = quick;
        o.tinySize = tinySize;
        o.timing = quick || tinySize ? lab::quickTiming() : lab::fullTiming();
        o.control.cancel = &cancel_;
        o.control.progress = [this](double f) {
            QMetaObject::invokeMethod(progress_, "setValue", Qt::QueuedConnection, Q_ARG(int, static_cast<int>(f * 1000)));
        };
        lab::Rows rows = lab::runStages(o);
        std::optional<double> chosen;
        // The least mesh Gouraud needs at 256² for the default bounds, marked on the tessellation chart.
        if (!cancel_ && !tinySize)
            if (const auto m = lab::coarsestMesh(256, cg::SphereShading::Gouraud, lab::MeshBounds{}, o.control))
                chosen = m->mesh.rings * m->mesh.segments;
        const bool cancelled = cancel_;
        QMetaObject::invokeMethod(this, [this, rows = std::move(rows), chosen, cancelled]() mutable {
            done(std::move(rows), chosen, cancelled);
        }, Qt::QueuedConnection);
    });
    worker_->start();
}

void LabWindow::cancel() { cancel_ = true; }

void LabWindow::done(lab::Rows rows, std::optional<double> chosenFacets, bool cancelled)
{
    worker_->wait();
    worker_->deleteLater();
    worker_ = nullptr;
    rows_ = std::move(rows);
    chosenFacets_ = chosenFacets;
    runButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
    progress_->setValue(cancelled ? progress_->value() : 1000);
    cancelled_ = cancelled;
    showStatus();
    redraw();
    emit finished();
}

// Every chart, so that a tab not shown still speaks the current language.
void LabWindow::redraw()
{
    const std::string stage = stage_->currentData().toString().toStdString();
    for (LabChart chart : kCharts) drawChart(plot(chart), chart, chartRows(chart, rows_, stage), chosenFacets_);
    // The front is named only where one is drawn: a stage whose fastest method is also the most
    // accurate (the direct level) has none.
    const std::vector<lab::Row> speed = chartRows(LabChart::SpeedAccuracy, rows_, stage);
    const bool front = speed.empty() || paretoFront(speed).size() > 1;
    notes_[0]->setText(front ? tr("Each method is a point: its median time and its error against an exact reference "
                                  "written apart from it. On the dashed front no method is both faster and more accurate.")
                             : tr("Each method is a point: its median time and its error against an exact reference "
                                  "written apart from it. Here the fastest method is also the most accurate."));
}

void LabWindow::showStatus()
{
    if (worker_) return;
    const int n = static_cast<int>(rows_.size());
    status_->setText(rows_.empty() && !cancelled_ ? tr("Nothing measured yet")
                     : cancelled_                 ? tr("Cancelled: %n rows measured", nullptr, n)
                                                  : tr("%n rows measured", nullptr, n));
}

bool LabWindow::exportChart(const QString& path) const
{
    QCustomPlot* p = plot(currentChart());
    if (path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive)) return p->savePng(path, 1200, 800);
    if (path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive)) return p->savePdf(path, 1200, 800);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text)) return false;
    const std::string stage = stage_->currentData().toString().toStdString();
    return f.write(rowsCsv(chartRows(currentChart(), rows_, stage)).toUtf8()) >= 0;
}

void LabWindow::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange) {
        retranslate();
        redraw();
    }
    QWidget::changeEvent(e);
}

void LabWindow::retranslate()
{
    setWindowTitle(tr("Lab: speed against accuracy"));
    quick_->setText(tr("Quick"));
    runButton_->setText(tr("Measure"));
    cancelButton_->setText(tr("Cancel"));
    tabs_->setTabText(0, tr("Time against error"));
    tabs_->setTabText(1, tr("Cost as the scene grows"));
    tabs_->setTabText(2, tr("Where a method fails"));
    tabs_->setTabText(3, tr("Tessellation"));
    for (int i = 0; i < stage_->count(); ++i) stage_->setItemText(i, stageName(stage_->itemData(i).toString().toStdString()));
    notes_[1]->setText(tr("The hidden-surface methods on seeded scenes of more and more polygons: "
                          "the pair tests grow with the pairs, the z-buffer with the pixels."));
    notes_[2]->setText(tr("Cases at a shrinking distance from where a method fails (an edge turning vertical, "
                          "a point nearing an edge or a vertex): the fraction it gets wrong."));
    notes_[3]->setText(tr("Each shading on finer and finer spheres at 256 × 256 against the exact sphere; "
                          "the dashed line is the coarsest mesh Gouraud needs for the default bounds."));
    showStatus();
}

QStringList LabWindow::shownTexts() const
{
    QStringList out = {windowTitle(), quick_->text(), runButton_->text(), cancelButton_->text(), status_->text()};
    for (int i = 0; i < tabs_->count(); ++i) out << tabs_->tabText(i);
    for (int i = 0; i < stage_->count(); ++i) out << stage_->itemText(i);
    for (QLabel* n : notes_) out << n->text();
    for (QCustomPlot* p : plots_) {
        out << p->xAxis->label() << p->yAxis->label();
        for (int i = 0; i < p->graphCount(); ++i) out << p->graph(i)->name();
    }
    return out;
}

} // namespace cgstep
