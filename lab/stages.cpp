#include "lab/stages.hpp"

namespace lab {

const std::vector<Stage>& stages()
{
    static const std::vector<Stage> all = {
        {"sphere", sphereStage},           {"shading", shadingStage},
        {"hidden", hiddenStage},           {"intersection", intersectionStage},
        {"containment", containmentStage}, {"depth", depthStage},
        {"raster", rasterStage},
    };
    return all;
}

Rows runStages(const StageOptions& o)
{
    Rows rows;
    const std::vector<Stage>& all = stages();
    for (std::size_t k = 0; k < all.size() && !o.control.cancelled(); ++k) {
        StageOptions inner = o;
        // Each stage's own fraction becomes its share of the whole.
        inner.control.progress = [&o, k, n = all.size()](double f) {
            o.control.report((static_cast<double>(k) + f) / static_cast<double>(n));
        };
        for (Row& r : all[k].run(inner)) rows.push_back(std::move(r));
        o.control.report(static_cast<double>(k + 1) / static_cast<double>(all.size()));
    }
    return rows;
}

} // namespace lab
