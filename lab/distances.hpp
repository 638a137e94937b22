// The distances from a failing case the stability stages step through: 10⁻¹ down to 10⁻¹⁵, then
// 0, the failing case itself (a vertical edge; a point on the edge or the vertex).
#pragma once

#include <vector>

namespace lab {

// Every power of ten from 1e-1 to 1e-15 (every other one for a quick run), then 0.
std::vector<double> failureDistances(bool quick);

} // namespace lab
