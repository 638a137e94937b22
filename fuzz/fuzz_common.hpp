// What the fuzz targets share: a check that stops the run as a crash, and the default scenes.
#pragma once

#include "core/program.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fuzz {

// libFuzzer saves the input and reports a crash on abort().
inline void check(bool ok, const char* what)
{
    if (ok) return;
    std::fprintf(stderr, "fuzz check failed: %s\n", what);
    std::abort();
}

inline cg::Scene defaultScene(const char* lesson) { return cg::findLessonProgram(lesson)->defaultScene(); }

inline bool finite(const cg::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Whether every number of a record is finite (a point may be missing: L06's behind the eye).
inline bool allFinite(const cg::Record& r)
{
    return std::visit(
        [](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, cg::MatrixRecord>) {
                for (double v : x.values)
                    if (!std::isfinite(v)) return false;
            } else if constexpr (std::is_same_v<T, cg::PointsRecord>) {
                for (const auto& q : x.points)
                    if (q && !finite(*q)) return false;
            } else if constexpr (std::is_same_v<T, cg::ScalarRecord>) {
                return std::isfinite(x.value);
            } else if constexpr (std::is_same_v<T, cg::DecisionRecord>) {
                for (const auto& [k, v] : x.inputs)
                    if (const auto* d = std::get_if<double>(&v); d && !std::isfinite(*d)) return false;
            } else {
                return !x.visible || (finite({x.a.x, x.a.y, 0}) && finite({x.b.x, x.b.y, 0}));
            }
            return true;
        },
        r);
}

} // namespace fuzz
