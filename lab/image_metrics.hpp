// How far a picture of the sphere is from the reference picture, pixel by pixel: what it covers
// (coverage) and the grey it shows (level). Written on plain arrays so a test can hand-make both.
#pragma once

#include <cstddef>
#include <vector>

namespace lab {

// The fraction of all pixels that one covers and the other does not.
double coverageError(const std::vector<bool>& covered, const std::vector<bool>& reference);

// The mean |Δ grey| over the pixels either covers (a pixel one does not cover counts as grey 0
// there), so a missed silhouette pixel costs its whole level; 0 when neither covers any pixel.
double meanLevelError(const std::vector<double>& levels, const std::vector<bool>& covered,
                      const std::vector<double>& referenceLevels, const std::vector<bool>& referenceCovered);

} // namespace lab
