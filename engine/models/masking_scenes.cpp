#include "models/masking_scenes.hpp"

namespace cg {

std::vector<Segment3> maskingProfiles()
{
    // The front two cross; the others run in and out of the band they make.
    return {
        {{{-4, -3, 0}, {4, -3, 3}}},
        {{{-4, -1, 3}, {4, -1, 0}}},
        {{{-4, 1, 1.2}, {4, 1, 1.2}}},
        {{{-4, 3, 3.5}, {4, 3, 0.5}}},
        {{{-4, 5, 4.5}, {4, 5, 4.5}}},
    };
}

std::vector<Segment3> crossingWalls()
{
    std::vector<Segment3> lines;
    for (double z : {0.0, 0.75, 1.5}) lines.push_back({{{-3, -5, z}, {3, 6.5, z}}});
    for (double z : {0.0, 0.75, 1.5}) lines.push_back({{{-5, 0.5, z}, {5, 0.5, z}}});
    return lines;
}

} // namespace cg
