// The Lab's rows as `cgstep bench` prints them: a table with aligned columns, or a JSON list of
// {"stage", "method", "params", "median_ms", "p10_ms", "p90_ms", "error", "error_unit"}; a
// number that is not finite (a case over its cap) is null in JSON and "-" in the table.
#pragma once

#include "lab/row.hpp"

#include <QJsonArray>
#include <QString>

namespace cgstep {

QJsonArray rowsToJson(const lab::Rows& rows);
QString rowsToTable(const lab::Rows& rows);

} // namespace cgstep
