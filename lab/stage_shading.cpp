// Shading: the faceted sphere shaded four ways (flat with the thesis's normal at endpoint 1,
// flat with the facet's own normal, Gouraud, per pixel) on tessellations from 6×4 to 180×120,
// against the analytic sphere (visitExactSphere, one ray per pixel centre), whose own time is
// the `exact` row.
#include "lab/lab_sphere.hpp"
#include "lab/stages.hpp"
#include "lab/tessellations.hpp"
#include "models/uv_sphere.hpp"

#include <array>
#include <utility>

namespace lab {

namespace {

constexpr std::array<std::pair<const char*, cg::SphereShading>, 4> kShadings = {{
    {"flat_endpoint1", cg::SphereShading::FlatEndpoint1},
    {"flat_centre", cg::SphereShading::FlatCentre},
    {"gouraud", cg::SphereShading::Gouraud},
    {"per_pixel", cg::SphereShading::PerPixel},
}};

} // namespace

Rows shadingStage(const StageOptions& o)
{
    const int size = o.tinySize > 0 ? o.tinySize : 256;
    const LabSphere s = labSphere(size);
    const cg::SphereImage exact = exactImage(s);
    Rows rows;
    Row ref{"shading", "exact", {{"size", size}}, 0, 0, 0, 0, "grey_levels"};
    setTimes(ref, timeRuns([&] { exactImage(s); }, o.timing, o.control));
    rows.push_back(ref);
    std::vector<Tessellation> series = o.quick ? quickTessellations() : issueTessellations();
    if (o.tinySize > 0) series.resize(2);
    for (std::size_t k = 0; k < series.size() && !o.control.cancelled(); ++k) {
        const cg::SphereMesh mesh = cg::uvSphere(series[k].rings, series[k].segments);
        for (const auto& shading : kShadings) {
            // Plain names, not a structured binding: clang before 16 cannot capture those in a lambda.
            const auto& id = shading.first;
            const auto& how = shading.second;
            Row r{"shading",
                  id,
                  {{"size", size},
                   {"rings", mesh.rings},
                   {"segments", mesh.segments},
                   {"facets", static_cast<double>(mesh.facets.size())}},
                  0,
                  0,
                  0,
                  0,
                  "grey_levels"};
            const MeshError e = meshError(meshImage(s, mesh, how), exact, s.white);
            r.error = e.level;
            r.params["coverage_error"] = e.coverage; // the same for every shading of one mesh
            setTimes(r, timeRuns([&] { meshImage(s, mesh, how); }, o.timing, o.control));
            rows.push_back(r);
        }
        reportCase(o, k + 1, series.size());
    }
    return rows;
}

} // namespace lab
