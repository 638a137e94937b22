#include "cli/lab_rows.hpp"

#include <QJsonObject>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace cgstep {

namespace {

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QString paramsText(const lab::RowParams& p)
{
    QStringList parts;
    for (const auto& [name, value] : p) parts << QString::fromStdString(name) + u'=' + shownNumber(value);
    return parts.join(u' ');
}

} // namespace

QJsonArray rowsToJson(const lab::Rows& rows)
{
    QJsonArray out;
    for (const lab::Row& r : rows) {
        QJsonObject params;
        for (const auto& [name, value] : r.params) params.insert(QString::fromStdString(name), number(value));
        out.append(QJsonObject{{QStringLiteral("stage"), QString::fromStdString(r.stage)},
                               {QStringLiteral("method"), QString::fromStdString(r.method)},
                               {QStringLiteral("params"), params},
                               {QStringLiteral("median_ms"), number(r.median_ms)},
                               {QStringLiteral("p10_ms"), number(r.p10_ms)},
                               {QStringLiteral("p90_ms"), number(r.p90_ms)},
                               {QStringLiteral("error"), number(r.error)},
                               {QStringLiteral("error_unit"), QString::fromStdString(r.error_unit)}});
    }
    return out;
}

QString rowsToTable(const lab::Rows& rows)
{
    std::vector<QStringList> cells = {{QStringLiteral("stage"), QStringLiteral("method"), QStringLiteral("median_ms"),
                                       QStringLiteral("p10_ms"), QStringLiteral("p90_ms"), QStringLiteral("error"),
                                       QStringLiteral("error_unit"), QStringLiteral("params")}};
    for (const lab::Row& r : rows)
        cells.push_back({QString::fromStdString(r.stage), QString::fromStdString(r.method), shownNumber(r.median_ms),
                         shownNumber(r.p10_ms), shownNumber(r.p90_ms), shownNumber(r.error),
                         QString::fromStdString(r.error_unit), paramsText(r.params)});
    return alignedColumns(cells);
}

QString shownNumber(double v) { return std::isfinite(v) ? QString::number(v, 'g', 4) : QStringLiteral("-"); }

QString alignedColumns(const std::vector<QStringList>& cells)
{
    std::vector<qsizetype> width(cells.front().size(), 0);
    for (const QStringList& row : cells)
        for (qsizetype c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    QString out;
    for (const QStringList& row : cells) {
        QStringList padded;
        for (qsizetype c = 0; c < row.size(); ++c)
            padded << (c + 1 == row.size() ? row[c] : row[c].leftJustified(width[c]));
        out += padded.join(QStringLiteral("  ")) + u'\n';
    }
    return out;
}

} // namespace cgstep
