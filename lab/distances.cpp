#include "lab/distances.hpp"

#include <cmath>

namespace lab {

std::vector<double> failureDistances(bool quick)
{
    std::vector<double> out;
    for (int k = 1; k <= 15; k += quick ? 2 : 1) out.push_back(std::pow(10.0, -k));
    out.push_back(0); // the failing case itself
    return out;
}

} // namespace lab
