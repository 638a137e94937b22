// The Lab's rows as `cgstep bench` prints them: a table with aligned columns, or a JSON list of
// {"stage", "method", "params", "median_ms", "p10_ms", "p90_ms", "error", "error_unit"}; a
// number that is not finite (a case over its cap) is null in JSON and "-" in the table.
#pragma once

#include "lab/row.hpp"

#include <QJsonArray>
#include <QString>
#include <QStringList>

#include <vector>

namespace cgstep {

QJsonArray rowsToJson(const lab::Rows& rows);
QString rowsToTable(const lab::Rows& rows);

// A number in a table: four significant digits, enough to compare and short enough to read in
// a column; "-" when it is not finite.
QString shownNumber(double v);
// Lines of cells, every column as wide as its widest cell but the last, which is left ragged.
QString alignedColumns(const std::vector<QStringList>& cells);

} // namespace cgstep
