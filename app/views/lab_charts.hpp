// The Lab's four charts drawn from its rows on a QCustomPlot: time against error for one stage
// (each method a labelled point, the Pareto front drawn), cost against scene size (hidden),
// error against the distance from the failing case (intersection, containment), and error
// against the number of facets (shading) with the chosen mesh marked. Log axes where the values
// span decades; an error of 0 sits on the axis's floor and says so in its label.
#pragma once

#include "lab/row.hpp"

#include <QString>

#include <optional>
#include <vector>

class QCustomPlot;

namespace cgstep {

enum class LabChart { SpeedAccuracy, Cost, Stability, Tessellation };

// The rows a chart draws: `stage`'s for SpeedAccuracy, the others' own stages.
std::vector<lab::Row> chartRows(LabChart chart, const lab::Rows& all, const std::string& stage);

// Draws `rows` as `chart` on `plot`; `chosenFacets` marks the mesh the search chose (Tessellation).
void drawChart(QCustomPlot* plot, LabChart chart, const std::vector<lab::Row>& rows,
               std::optional<double> chosenFacets = std::nullopt);

// The indices of the rows on the Pareto front of time against error: none faster and better.
std::vector<std::size_t> paretoFront(const std::vector<lab::Row>& rows);

// The rows as CSV: a header, then one line per row with its params as name=value.
QString rowsCsv(const std::vector<lab::Row>& rows);

} // namespace cgstep
