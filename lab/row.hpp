// One measurement of the Lab: a method of a stage on one case, its time and its error against
// the stage's reference. The command line prints rows as a table or JSON; the Lab window will
// chart them (time against error, cost against size, error against distance).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace lab {

// What varies between rows of one method (polygons, size, rings, segments, distance, K1, K2,
// precision, facets, …), by name; ordered, so that a table and a JSON object read the same way.
using RowParams = std::map<std::string, double>;

struct Row {
    std::string stage;  // sphere, shading, hidden, intersection, containment, depth, raster
    std::string method; // the stage's method ids: thesis, gouraud, zbuffer, slope, …
    RowParams params;
    double median_ms = 0, p10_ms = 0, p90_ms = 0;
    double error = 0;       // against the stage's reference, in error_unit
    std::string error_unit; // grey_levels, pixel_fraction, edge_length_fraction, misclassified_fraction, …
};

using Rows = std::vector<Row>;

} // namespace lab
