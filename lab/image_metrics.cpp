#include "lab/image_metrics.hpp"

#include <cmath>

namespace lab {

double coverageError(const std::vector<bool>& covered, const std::vector<bool>& reference)
{
    if (reference.empty()) return 0;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < reference.size(); ++i) differ += covered[i] != reference[i];
    return static_cast<double>(differ) / static_cast<double>(reference.size());
}

double meanLevelError(const std::vector<double>& levels, const std::vector<bool>& covered,
                      const std::vector<double>& referenceLevels, const std::vector<bool>& referenceCovered)
{
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < referenceCovered.size(); ++i) {
        if (!covered[i] && !referenceCovered[i]) continue;
        const double a = covered[i] ? levels[i] : 0, b = referenceCovered[i] ? referenceLevels[i] : 0;
        sum += std::abs(a - b);
        ++n;
    }
    return n ? sum / static_cast<double>(n) : 0;
}

} // namespace lab
