// The segments the clipping benchmarks share, so that their figures are of one input.
#pragma once

#include "core/geometry.hpp"

#include <random>
#include <utility>
#include <vector>

namespace bench {

inline const cg::Rect kClipWindow{2, 2, 10, 8};

// A fixed mix about the window: about a third inside, a third rejected outright, a third
// needing cuts.
inline std::vector<std::pair<cg::Vec2, cg::Vec2>> randomSegments(std::size_t n)
{
    std::mt19937 rng(1988);
    std::uniform_real_distribution<double> u(-6, 18);
    std::vector<std::pair<cg::Vec2, cg::Vec2>> out(n);
    for (auto& s : out) s = {{u(rng), u(rng)}, {u(rng), u(rng)}};
    return out;
}

} // namespace bench
