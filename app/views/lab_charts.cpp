#include "views/lab_charts.hpp"

#include "session/lab_names.hpp"
#include "views/chart_labels.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <qcustomplot.h>

namespace cgstep {

namespace {

const QColor kHues[] = {QColor(0x00, 0x72, 0xB2), QColor(0xD5, 0x5E, 0x00), QColor(0x00, 0x9E, 0x73),
                        QColor(0xCC, 0x79, 0xA7), QColor(0x56, 0xB4, 0xE9), QColor(0xE6, 0x9F, 0x00),
                        QColor(0x44, 0x44, 0x44)};

const QCPScatterStyle::ScatterShape kShapes[] = {QCPScatterStyle::ssDisc,     QCPScatterStyle::ssSquare,
                                                  QCPScatterStyle::ssTriangle, QCPScatterStyle::ssDiamond,
                                                  QCPScatterStyle::ssStar,     QCPScatterStyle::ssCircle};

// More points than this on the time-against-error chart and only the front's are labelled.
constexpr std::size_t kLabelledPoints = 16;

bool finite(const lab::Row& r) { return std::isfinite(r.median_ms) && std::isfinite(r.error); }

double param(const lab::Row& r, const char* name)
{
    const auto it = r.params.find(name);
    return it == r.params.end() ? std::nan("") : it->second;
}

// The smallest positive error of the rows, a decade below: where errors of 0 are drawn on a log axis.
double floorOf(const std::vector<double>& values)
{
    double least = 1;
    for (double v : values)
        if (v > 0 && std::isfinite(v)) least = std::min(least, v);
    return std::min(least / 10, 1e-3); // well below any error measured, so a 0 never reads as one
}

void logAxis(QCPAxis* a)
{
    a->setScaleType(QCPAxis::stLogarithmic);
    a->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    a->setNumberFormat(QStringLiteral("gb"));
}

// What splits one method's rows into lines of their own: its image size, or the case nearing a vertex.
QString seriesOf(const lab::Row& r, bool bySize)
{
    if (bySize && std::isfinite(param(r, "size"))) return QStringLiteral(" ") + QString::number(param(r, "size")) + QStringLiteral("\u00b2");
    if (std::isfinite(param(r, "near_vertex")))
        return param(r, "near_vertex") > 0 ? QCoreApplication::translate("Lab", ", near a vertex")
                                           : QCoreApplication::translate("Lab", ", near an edge");
    return {};
}

// seriesOf's split by ids, not words: a line keeps its colour in every language.
std::string seriesKey(const lab::Row& r, bool bySize)
{
    if (bySize && std::isfinite(param(r, "size"))) return "size" + std::to_string(static_cast<int>(param(r, "size")));
    if (std::isfinite(param(r, "near_vertex"))) return param(r, "near_vertex") > 0 ? "vertex" : "edge";
    return {};
}

// One line of points per method (stage, method and series), x and y read from each row.
void drawSeries(QCustomPlot* plot, const std::vector<lab::Row>& rows, const std::function<double(const lab::Row&)>& x,
                double (*y)(const lab::Row&), double yFloor, bool bySize)
{
    std::map<std::pair<std::string, QString>, std::vector<const lab::Row*>> byMethod;
    for (const lab::Row& r : rows)
        if (finite(r) && std::isfinite(x(r))) byMethod[{r.stage + "/" + r.method + "/" + seriesKey(r, bySize), seriesOf(r, bySize)}].push_back(&r);
    std::size_t k = 0;
    const bool twoStages = rows.front().stage != rows.back().stage;
    for (auto& [key, list] : byMethod) {
        std::sort(list.begin(), list.end(), [&](const lab::Row* a, const lab::Row* b) { return x(*a) < x(*b); });
        QCPGraph* g = plot->addGraph();
        const QColor c = kHues[k % std::size(kHues)];
        // Shapes and dashes apart too, so that two methods with the same numbers both show (the
        // hollow larger mark round the solid one, the dashes over the line), as in the legend.
        const bool hollow = k % 2 == 1;
        g->setPen(QPen(c, 2, hollow ? Qt::DashLine : Qt::SolidLine));
        g->setScatterStyle(QCPScatterStyle(kShapes[k % std::size(kShapes)], c, hollow ? QColor(Qt::white) : c, hollow ? 11 : 7));
        ++k;
        const QString method = methodName(list.front()->method) + key.second;
        g->setName(twoStages ? stageName(list.front()->stage) + QStringLiteral(": ") + method : method);
        for (const lab::Row* r : list) g->addData(x(*r), std::max(y(*r), yFloor));
    }
}

// What tells two points of one method apart, in symbols: the mesh, the scene, the image, the case.
QString caseOf(const lab::Row& r)
{
    QStringList out;
    if (std::isfinite(param(r, "rings")))
        out << QStringLiteral("%1\u00d7%2").arg(param(r, "rings")).arg(param(r, "segments"));
    if (std::isfinite(param(r, "polygons"))) out << QStringLiteral("n = %1").arg(param(r, "polygons"));
    if (std::isfinite(param(r, "size"))) out << QString::number(param(r, "size")) + QStringLiteral("\u00b2");
    if (std::isfinite(param(r, "distance"))) out << QStringLiteral("\u03b4 = %1").arg(param(r, "distance"), 0, 'g', 2);
    if (std::isfinite(param(r, "K2"))) out << QStringLiteral("K2/K1 = %1").arg(param(r, "K2") / param(r, "K1"), 0, 'g', 3);
    if (std::isfinite(param(r, "precision"))) out << QCoreApplication::translate("Lab", "%1-bit").arg(param(r, "precision"));
    return out.join(QStringLiteral(", "));
}

void speedAccuracy(QCustomPlot* plot, const std::vector<lab::Row>& rows)
{
    std::map<std::string, std::size_t> hueOf; // one colour per method
    for (const lab::Row& r : rows) hueOf.emplace(r.method, hueOf.size());
    std::vector<double> errors;
    for (const lab::Row& r : rows) errors.push_back(r.error);
    const double yFloor = floorOf(errors);
    // Where a row is drawn (an error of 0 on the floor) and what its label says.
    const auto pointOf = [yFloor](const lab::Row& r) { return QPointF(std::max(r.median_ms, 1e-6), std::max(r.error, yFloor)); };
    const auto nameOf = [](const lab::Row& r) {
        const QString which = caseOf(r);
        return methodName(r.method) + (which.isEmpty() ? QString() : QStringLiteral(" ") + which);
    };
    // Few points: each labelled beside it. Many (a stage's series of cases): one legend entry per
    // method, and labels on the front's points only, where they can all be read.
    // Labels that would read alike (one method over several configurations) count as many.
    QStringList texts;
    for (const lab::Row& r : rows)
        if (finite(r)) texts << nameOf(r);
    const bool labelEach = texts.size() <= static_cast<qsizetype>(kLabelledPoints) && texts.removeDuplicates() == 0;
    const std::vector<std::size_t> front = paretoFront(rows);
    auto* labels = new ChartPointLabels(plot); // placed clear of each other when drawn
    std::map<std::string, QCPGraph*> graphOf;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const lab::Row& r = rows[i];
        if (!finite(r)) continue;
        const QColor c = kHues[hueOf[r.method] % std::size(kHues)];
        const QPointF at = pointOf(r);
        QCPGraph*& g = graphOf[labelEach ? r.method + "/" + std::to_string(i) : r.method];
        if (!g) {
            g = plot->addGraph();
            g->setLineStyle(QCPGraph::lsNone);
            g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, c, c, 9));
            g->setName(methodName(r.method));
            if (labelEach) g->removeFromLegend(); // its label beside it says which
        }
        g->addData(at.x(), at.y());
        if (!labelEach && std::find(front.begin(), front.end(), i) == front.end()) continue;
        labels->add(at, nameOf(r), c);
    }
    // The front: sorted by time, each point better than every faster one.
    if (front.size() > 1) {
        QCPGraph* f = plot->addGraph();
        f->setPen(QPen(QColor(0, 0, 0, 140), 1.5, Qt::DashLine));
        f->setName(QCoreApplication::translate("Lab", "Pareto front: nothing both faster and more accurate"));
        std::vector<QPointF> line;
        for (std::size_t i : front) {
            line.push_back(pointOf(rows[i]));
            f->addData(line.back().x(), line.back().y());
        }
        labels->avoid(line);
    }
    plot->xAxis->setLabel(QCoreApplication::translate("Lab", "median time (ms)"));
    QStringList units; // a stage's methods may measure their errors in different units (depth)
    for (const lab::Row& r : rows)
        if (finite(r) && !units.contains(unitName(r.error_unit))) units << unitName(r.error_unit);
    plot->yAxis->setLabel(QCoreApplication::translate("Lab", "error (%1; 0 drawn at the floor)").arg(units.join(QStringLiteral(", "))));
    logAxis(plot->xAxis);
    logAxis(plot->yAxis);
}

// The least and the greatest key (x) or value (y) of every graph's points.
QCPRange dataRange(const QCustomPlot* plot, bool keys)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < plot->graphCount(); ++i)
        for (const QCPGraphData& d : *plot->graph(i)->data()) {
            const double v = keys ? d.key : d.value;
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
        }
    return {lo, hi};
}

} // namespace

std::vector<lab::Row> chartRows(LabChart chart, const lab::Rows& all, const std::string& stage)
{
    std::vector<lab::Row> out;
    for (const lab::Row& r : all) {
        const bool take = chart == LabChart::SpeedAccuracy ? r.stage == stage
                          : chart == LabChart::Cost        ? r.stage == "hidden"
                          : chart == LabChart::Stability   ? r.stage == "intersection" || r.stage == "containment"
                                                           : r.stage == "shading" && r.method != "exact";
        if (take) out.push_back(r);
    }
    return out;
}

std::vector<std::size_t> paretoFront(const std::vector<lab::Row>& rows)
{
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (finite(rows[i])) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return rows[a].median_ms != rows[b].median_ms ? rows[a].median_ms < rows[b].median_ms : rows[a].error < rows[b].error;
    });
    std::vector<std::size_t> front;
    double best = INFINITY;
    for (std::size_t i : order)
        if (rows[i].error < best) front.push_back(i), best = rows[i].error;
    return front;
}

void drawChart(QCustomPlot* plot, LabChart chart, const std::vector<lab::Row>& rows, std::optional<double> chosenFacets)
{
    plot->clearPlottables();
    plot->clearItems();
    for (QCPAxis* a : {plot->xAxis, plot->yAxis}) {
        a->setScaleType(QCPAxis::stLinear);
        a->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
        a->setNumberFormat(QStringLiteral("gb"));
    }
    if (rows.empty()) {
        plot->replot();
        return;
    }
    std::vector<double> errors;
    for (const lab::Row& r : rows) errors.push_back(r.error);
    const double yFloor = floorOf(errors);
    switch (chart) {
    case LabChart::SpeedAccuracy: speedAccuracy(plot, rows); break;
    case LabChart::Cost:
        drawSeries(plot, rows, [](const lab::Row& r) { return param(r, "polygons"); },
                   [](const lab::Row& r) { return r.median_ms; }, 1e-6, true);
        plot->xAxis->setLabel(paramName("polygons"));
        plot->yAxis->setLabel(QCoreApplication::translate("Lab", "median time (ms)"));
        logAxis(plot->xAxis);
        logAxis(plot->yAxis);
        break;
    case LabChart::Stability: {
        // The failing case itself (distance 0) on the x axis's floor, as a 0 error is on y's.
        std::vector<double> distances;
        for (const lab::Row& r : rows) distances.push_back(param(r, "distance"));
        const double xFloor = floorOf(distances);
        drawSeries(plot, rows, [xFloor](const lab::Row& r) { return std::max(param(r, "distance"), xFloor); },
                   [](const lab::Row& r) { return r.error; }, yFloor, false);
        plot->xAxis->setLabel(QCoreApplication::translate("Lab", "%1 (0 drawn at the left end)").arg(paramName("distance")));
        plot->yAxis->setLabel(QCoreApplication::translate("Lab", "fraction wrong (0 drawn at the floor)"));
        logAxis(plot->xAxis);
        logAxis(plot->yAxis);
        break;
    }
    case LabChart::Tessellation:
        drawSeries(plot, rows, [](const lab::Row& r) { return param(r, "facets"); },
                   [](const lab::Row& r) { return r.error; }, yFloor, true);
        plot->xAxis->setLabel(paramName("facets"));
        plot->yAxis->setLabel(QCoreApplication::translate("Lab", "mean grey-level error"));
        logAxis(plot->xAxis);
        logAxis(plot->yAxis);
        if (chosenFacets) {
            auto* line = new QCPItemStraightLine(plot);
            line->point1->setCoords(*chosenFacets, 1);
            line->point2->setCoords(*chosenFacets, 2);
            // Black, not a series' hue: it marks a choice, not a method.
            line->setPen(QPen(QColor(0x22, 0x22, 0x22), 2, Qt::DashLine));
            auto* label = new QCPItemText(plot);
            label->position->setType(QCPItemPosition::ptPlotCoords);
            label->position->setCoords(*chosenFacets, plot->yAxis->range().upper);
            label->setPositionAlignment(Qt::AlignRight | Qt::AlignTop); // left of its line, clear of the legend
            label->setText(QCoreApplication::translate("Lab", " the mesh chosen: %1 facets").arg(*chosenFacets));
            label->setColor(QColor(0x22, 0x22, 0x22));
        }
        break;
    }
    plot->rescaleAxes();
    for (QCPAxis* a : {plot->xAxis, plot->yAxis}) {
        const QCPRange r = dataRange(plot, a == plot->xAxis);
        // Points of nearly one value (one time for every case, a single point) get a decade
        // either side, not a range of rounding's width or QCustomPlot's guess for one value.
        const bool log = a->scaleType() == QCPAxis::stLogarithmic;
        if (!(r.lower > 0) || !std::isfinite(r.upper))
            continue; // nothing drawn
        if (log && r.upper < r.lower * 4)
            a->setRange(r.lower / 10, r.upper * 10);
        else
            a->setRange(log ? QCPRange(r.lower / 2, r.upper * 2) : r.expanded(r.size() * 0.05));
    }
    plot->legend->setVisible(plot->legend->itemCount() > 0);
    // The legend beside the axes, never over a point: every corner of some chart holds data.
    if (plot->plotLayout()->columnCount() < 2) {
        plot->axisRect()->insetLayout()->take(plot->legend);
        auto* side = new QCPLayoutGrid; // the legend at its top, an empty element below it
        side->setMargins(QMargins(0, 0, 8, 0)); // its right border inside the widget
        plot->plotLayout()->addElement(0, 1, side);
        plot->plotLayout()->setColumnStretchFactor(1, 0.001);
        side->addElement(0, 0, plot->legend);
        side->addElement(1, 0, new QCPLayoutElement(plot));
        side->setRowStretchFactor(0, 0.001);
    }
    plot->replot();
}

QString rowsCsv(const std::vector<lab::Row>& rows)
{
    QString out = QStringLiteral("stage,method,params,median_ms,p10_ms,p90_ms,error,error_unit\n");
    for (const lab::Row& r : rows) {
        QStringList params;
        for (const auto& [k, v] : r.params) params << QStringLiteral("%1=%2").arg(QString::fromStdString(k)).arg(v);
        out += QStringLiteral("%1,%2,\"%3\",%4,%5,%6,%7,%8\n")
                   .arg(QString::fromStdString(r.stage), QString::fromStdString(r.method), params.join(QLatin1Char(' ')))
                   .arg(r.median_ms)
                   .arg(r.p10_ms)
                   .arg(r.p90_ms)
                   .arg(r.error)
                   .arg(QString::fromStdString(r.error_unit));
    }
    return out;
}

} // namespace cgstep
