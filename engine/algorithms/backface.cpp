#include "algorithms/backface.hpp"

#include <cmath>

namespace cg {

BackfaceTest backfaceTest(const Face& face, Vec3 eye, Recorder* rec, int polygon)
{
    BackfaceTest t;
    const std::vector<Vec3>& p = face.vertices;
    // The thesis's two edges from the first vertex; for a convex face their cross product points
    // out of the side the face shows (counter-clockwise seen from it). When v1 and v2 are in line
    // with v0 (a vertex on a straight edge), v runs to the next vertex that is not.
    t.u = p[1] - p[0];
    const double least = 1e-12 * length(newellNormal(p));
    for (std::size_t k = 2; k < p.size(); ++k) {
        t.v = p[k] - p[0];
        t.n = cross(t.u, t.v);
        if (length(t.n) > least) break;
    }
    t.l = p[0] - eye;
    t.nDotL = dot(t.n, t.l);
    const double scale = length(t.n) * length(t.l);
    const double cosine = scale > 0 ? t.nDotL / scale : 0;
    t.side = std::abs(cosine) <= 1e-9 ? FaceSide::EdgeOn : cosine > 0 ? FaceSide::Back : FaceSide::Front;
    if (rec)
        rec->decision("backface",
                      {{"polygon", static_cast<std::int64_t>(polygon)}, {"n_dot_l", t.nDotL}, {"cos", cosine}},
                      t.side == FaceSide::Front  ? "front"
                      : t.side == FaceSide::Back ? "back"
                                                 : "edge_on");
    return t;
}

} // namespace cg
