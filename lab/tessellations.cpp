#include "lab/tessellations.hpp"

namespace lab {

std::vector<Tessellation> issueTessellations() { return {{6, 4}, {18, 12}, {30, 20}, {45, 30}, {90, 60}, {180, 120}}; }

std::vector<Tessellation> quickTessellations() { return {{6, 4}, {18, 12}, {30, 20}, {45, 30}}; }

std::vector<Tessellation> searchTessellations()
{
    std::vector<Tessellation> series;
    for (int rings = 6; rings <= 180; rings += 3) series.push_back({rings, rings * 2 / 3});
    return series;
}

} // namespace lab
