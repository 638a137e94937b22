// Whether every number a record holds is finite: the check the lesson suite, the soak test and
// the scene fuzzer share. A missing point (L06's vertex behind the eye) is no number and passes.
#pragma once

#include "core/record.hpp"

#include <cmath>
#include <string>

namespace cg::test {

inline bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline std::string notFiniteInputs(const std::string& what, const Inputs& in)
{
    for (const auto& [k, v] : in)
        if (const auto* d = std::get_if<double>(&v); d && !std::isfinite(*d)) return what + "." + k;
    return {};
}

// Where a record holds a number that is not finite ("matrix T", "decision depth.Za"), or "".
inline std::string notFinite(const Record& r)
{
    return std::visit(
        [](const auto& x) -> std::string {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, MatrixRecord>) {
                for (double v : x.values)
                    if (!std::isfinite(v)) return "matrix " + x.name;
            } else if constexpr (std::is_same_v<T, PointsRecord>) {
                for (const auto& q : x.points)
                    if (q && !finite(*q)) return "points " + x.name;
            } else if constexpr (std::is_same_v<T, ScalarRecord>) {
                if (!std::isfinite(x.value)) return "scalar " + x.name;
            } else if constexpr (std::is_same_v<T, DecisionRecord>) {
                return notFiniteInputs("decision " + x.test, x.inputs);
            } else if constexpr (std::is_same_v<T, SegmentRecord>) {
                for (const auto& [a, b] : x.parts())
                    if (!(finite({a.x, a.y, 0}) && finite({b.x, b.y, 0}))) return "segment " + x.name;
                return notFiniteInputs("segment " + x.name, x.inputs);
            } else {
                if (!(finite({x.at.xmin, x.at.ymin, 0}) && finite({x.at.xmax, x.at.ymax, 0}))) return "image " + x.name;
            }
            return {};
        },
        r);
}

} // namespace cg::test
