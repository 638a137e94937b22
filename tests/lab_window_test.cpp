// The Lab window: it measures on a worker thread and can be cancelled, draws its four charts
// from the rows, exports a chart as PNG, PDF and CSV, speaks Thai, and opens from a lesson on
// that lesson's part; the Pareto front by hand.
#include "window_fixture.hpp"

#include "session/language.hpp"
#include "views/chart_labels.hpp"
#include "views/lab_charts.hpp"
#include "window/lab_window.hpp"
#include "window/main_window.hpp"

#include <QComboBox>
#include <QFile>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <qcustomplot.h>

namespace cgstep {

namespace {

lab::Row row(const char* method, double ms, double error)
{
    return {"sphere", method, {}, ms, ms, ms, error, "grey_levels"};
}

// A run at the tests' tiny size, waited for.
bool measured(LabWindow& lab)
{
    QSignalSpy done(&lab, &LabWindow::finished);
    lab.run(true, 32);
    return done.wait(120000);
}

} // namespace

// Faster-and-worse against slower-and-better: a, c and d are on the front; b is slower than a
// and no better, e is slower than d and worse.
TEST(LabCharts, ParetoFrontByHand)
{
    const std::vector<lab::Row> rows = {row("a", 1, 10), row("b", 2, 10), row("c", 3, 5), row("d", 10, 0),
                                        row("e", 12, 1)};
    EXPECT_EQ(paretoFront(rows), (std::vector<std::size_t>{0, 2, 3}));
}

TEST(LabCharts, CsvHasAHeaderAndOneLinePerRow)
{
    lab::Row r = row("direct", 0.5, 0);
    r.params = {{"facets", 600}};
    const QString csv = rowsCsv({r});
    EXPECT_TRUE(csv.startsWith(QStringLiteral("stage,method,params,median_ms,p10_ms,p90_ms,error,error_unit\n")));
    EXPECT_TRUE(csv.contains(QStringLiteral("sphere,direct,\"facets=600\",0.5,0.5,0.5,0,grey_levels\n")));
}

// Points close together, as the quick shading series puts them: every label is placed, and no
// two labels cover each other (before, each sat at its point's upper right, over its neighbour's).
TEST_F(WindowTest, ChartLabelsCoverNoOtherLabel)
{
    std::vector<lab::Row> rows;
    for (int k = 0; k < 8; ++k) {
        lab::Row r = row(k % 2 ? "flat_endpoint1" : "flat_centre", 2 + 0.1 * k, 50.0 / (k + 1));
        r.stage = "shading";
        r.params = {{"rings", 6.0 * (k + 1)}, {"segments", 4.0 * (k + 1)}, {"size", 256}};
        rows.push_back(r);
    }
    QCustomPlot plot;
    plot.resize(900, 560);
    drawChart(&plot, LabChart::SpeedAccuracy, rows);
    plot.replot();
    const ChartPointLabels* labels = nullptr;
    for (int i = 0; i < plot.itemCount(); ++i)
        if (const auto* l = qobject_cast<const ChartPointLabels*>(plot.item(i))) labels = l;
    ASSERT_NE(labels, nullptr);
    const QList<TextBox> boxes = labels->placed();
    ASSERT_EQ(boxes.size(), 8);
    for (int i = 0; i < boxes.size(); ++i)
        for (int j = i + 1; j < boxes.size(); ++j)
            EXPECT_FALSE(boxes[i].rect.intersects(boxes[j].rect)) << boxes[i].text.toStdString() << " / " << boxes[j].text.toStdString();
}

// The failing case itself, distance 0, is drawn on the x axis's floor, inside the axis: the slope
// form's 1 (every case wrong) at 0 is the point of the chart.
TEST_F(WindowTest, TheFailingCaseIsOnTheStabilityChart)
{
    std::vector<lab::Row> rows;
    for (double d : {1e-3, 1e-9, 1e-15, 0.0}) {
        lab::Row r{"intersection", "slope", {{"distance", d}, {"cases", 200}}, 0.01, 0.01, 0.01, d == 0 ? 1.0 : 0.0, "failed_fraction"};
        rows.push_back(r);
    }
    QCustomPlot plot;
    plot.resize(900, 560);
    drawChart(&plot, LabChart::Stability, rows);
    ASSERT_EQ(plot.graphCount(), 1);
    const QCPGraph* g = plot.graph(0);
    ASSERT_EQ(g->dataCount(), 4);
    const double x0 = g->data()->begin()->key, y0 = g->data()->begin()->value;
    EXPECT_DOUBLE_EQ(x0, 1e-16); // a decade below the least distance measured
    EXPECT_DOUBLE_EQ(y0, 1);
    EXPECT_TRUE(plot.xAxis->range().contains(x0));
}

TEST_F(WindowTest, TheLabMeasuresAndDrawsEveryChart)
{
    LabWindow lab;
    ASSERT_TRUE(measured(lab));
    EXPECT_FALSE(lab.running());
    ASSERT_FALSE(lab.rows().empty());
    for (const char* stage : {"sphere", "hidden", "intersection", "shading"}) {
        lab.showStage(stage);
        const LabChart chart = std::string(stage) == "hidden" ? LabChart::Cost
                               : std::string(stage) == "intersection" ? LabChart::Stability
                               : std::string(stage) == "shading"      ? LabChart::Tessellation
                                                                      : LabChart::SpeedAccuracy;
        EXPECT_GT(lab.plot(chart)->graphCount(), 0) << stage;
    }
    const QTemporaryDir dir;
    for (const char* suffix : {"png", "pdf", "csv"}) {
        const QString path = dir.filePath(QStringLiteral("chart.") + QLatin1String(suffix));
        ASSERT_TRUE(lab.exportChart(path)) << suffix;
        EXPECT_GT(QFile(path).size(), 100) << suffix;
    }
    EXPECT_FALSE(lab.exportChart(QStringLiteral("/nonexistent/chart.csv")));
    // CGSTEP_LAB_SHOTS=DIR: each tab as the window shows it, in both languages, to look at.
    if (const QByteArray shots = qgetenv("CGSTEP_LAB_SHOTS"); !shots.isEmpty()) {
        QSignalSpy quick(&lab, &LabWindow::finished);
        lab.run(true); // the quick series, as `cgstep bench --quick`
        ASSERT_TRUE(quick.wait(300000));
        lab.resize(1440, 900);
        lab.show();
        for (const char* lang : {"en", "th"}) {
            Language::instance().set(QLatin1String(lang));
            QCoreApplication::processEvents();
            for (int t = 0; t < 4; ++t) {
                lab.findChild<QTabWidget*>()->setCurrentIndex(t);
                QCoreApplication::processEvents();
                lab.grab().save(QStringLiteral("%1/lab-%2-%3.png").arg(QString::fromUtf8(shots), QLatin1String(lang)).arg(t));
            }
            // The first tab once for each stage.
            auto* stages = lab.findChild<QComboBox*>();
            for (int k = 0; stages && k < stages->count(); ++k) {
                lab.findChild<QTabWidget*>()->setCurrentIndex(0);
                stages->setCurrentIndex(k);
                QCoreApplication::processEvents();
                lab.grab().save(QStringLiteral("%1/lab-%2-0-%3.png").arg(QString::fromUtf8(shots), QLatin1String(lang), stages->itemData(k).toString()));
            }
        }
        Language::instance().set(QStringLiteral("en"));
    }
}

TEST_F(WindowTest, TheLabCanBeCancelled)
{
    LabWindow lab;
    QSignalSpy done(&lab, &LabWindow::finished);
    lab.run(false);
    lab.cancel();
    ASSERT_TRUE(done.wait(120000));
    EXPECT_FALSE(lab.running());
    EXPECT_LT(lab.rows().size(), 121u); // fewer than a whole quick run
}

// In Thai every word of the Lab is translated: none of its texts is left as the English one.
TEST_F(WindowTest, TheLabSpeaksThai)
{
    LabWindow lab;
    ASSERT_TRUE(measured(lab));
    lab.showStage("sphere");
    const QStringList english = lab.shownTexts();
    Language::instance().set(QStringLiteral("th"));
    QCoreApplication::processEvents(); // the LanguageChange event
    const QStringList thai = lab.shownTexts();
    Language::instance().set(QStringLiteral("en"));
    QCoreApplication::processEvents();
    ASSERT_EQ(english.size(), thai.size());
    for (qsizetype i = 0; i < english.size(); ++i)
        if (!english[i].isEmpty() && english[i].contains(QRegularExpression(QStringLiteral("[a-z]{3}"))))
            EXPECT_NE(english[i].toStdString(), thai[i].toStdString());
}

TEST_F(WindowTest, ALessonOpensItsPartOfTheLab)
{
    go(QStringLiteral("L11"), QStringLiteral("shadings"));
    window->openLab();
    ASSERT_TRUE(window->lab());
    EXPECT_TRUE(window->lab()->isVisible());
    EXPECT_EQ(window->lab()->findChild<QTabWidget*>()->currentIndex(), static_cast<int>(LabChart::Tessellation));
    window->lab()->close();
}

} // namespace cgstep
