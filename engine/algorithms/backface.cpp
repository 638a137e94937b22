#include "algorithms/backface.hpp"

#include <cmath>

namespace cg {

const char* backfaceOutcome(FaceSide side)
{
    return side == FaceSide::Front ? "front" : side == FaceSide::Back ? "back" : "edge_on";
}

BackfaceTest backfaceTest(const Face& face, Vec3 eye, Recorder* rec, int polygon)
{
    BackfaceTest t;
    const std::vector<Vec3>& p = face.vertices;
    const FirstEdges e = firstEdges(p);
    t.u = e.u;
    t.v = e.v;
    t.n = e.n;
    t.l = p[0] - eye;
    t.nDotL = dot(t.n, t.l);
    const double scale = length(t.n) * length(t.l);
    const double cosine = scale > 0 ? t.nDotL / scale : 0;
    t.side = std::abs(cosine) <= 1e-9 ? FaceSide::EdgeOn : cosine > 0 ? FaceSide::Back : FaceSide::Front;
    if (rec)
        rec->decision("backface",
                      {{"polygon", static_cast<std::int64_t>(polygon)}, {"n_dot_l", t.nDotL}, {"cos", cosine}},
                      backfaceOutcome(t.side));
    return t;
}

} // namespace cg
