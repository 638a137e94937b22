#include "lab/mesh_search.hpp"

#include "models/uv_sphere.hpp"

namespace lab {

MeshError measureMesh(int size, cg::SphereShading how, Tessellation t)
{
    const LabSphere s = labSphere(size);
    return meshError(meshImage(s, cg::uvSphere(t.rings, t.segments), how), exactImage(s), s.white);
}

std::optional<MeshChoice> coarsestMesh(int size, cg::SphereShading how, const MeshBounds& bounds,
                                       const RunControl& control)
{
    const LabSphere s = labSphere(size);
    const cg::SphereImage exact = exactImage(s);
    const std::vector<Tessellation> series = searchTessellations();
    for (std::size_t k = 0; k < series.size() && !control.cancelled(); ++k) {
        const MeshError e =
            meshError(meshImage(s, cg::uvSphere(series[k].rings, series[k].segments), how), exact, s.white);
        control.report(static_cast<double>(k + 1) / static_cast<double>(series.size()));
        if (bounds.metBy(e)) return MeshChoice{series[k], e, k};
    }
    return std::nullopt;
}

} // namespace lab
