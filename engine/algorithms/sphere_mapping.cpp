#include "algorithms/sphere_mapping.hpp"

#include "algorithms/backface.hpp"
#include "algorithms/containment.hpp"
#include "transforms/spherical.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

HerculesView herculesView(double thetaDeg, double phiDeg, double D)
{
    HerculesView h;
    h.v = eyeFromWorld(thetaDeg, phiDeg, D);
    h.eye = toRectangular({D, thetaDeg, phiDeg});
    h.d = D;
    // The unit sphere's outline is a circle of d·tan(asin(1/D)) = d/√(D² − 1) on the screen.
    h.S = 1.2 * h.d / std::sqrt(std::max(D * D - 1, 1e-12));
    h.scf = (3.0 / herculesHeight) / (4.0 / herculesWidth);
    h.dotsPerUnit = h.Ty / h.S;
    return h;
}

std::optional<Vec2> toHercules(const HerculesView& h, Vec3 world)
{
    const Vec3 e = apply(world, h.v.T);
    if (e.z <= 0) return std::nullopt;
    const double xs = h.d * e.x / e.z, ys = h.d * e.y / e.z;
    return Vec2{h.Tx + h.scf * h.dotsPerUnit * xs, h.Ty - h.dotsPerUnit * ys};
}

Vec2 herculesToImage(Vec2 p) { return {p.x * toneSide / herculesWidth, p.y * toneSide / herculesHeight}; }

std::vector<bool> drawnFacets(const std::vector<SphereFacet>& facets, Vec3 eye, bool removeHidden)
{
    std::vector<bool> drawn(facets.size(), true);
    if (!removeHidden) return drawn;
    for (std::size_t i = 0; i < facets.size(); ++i)
        drawn[i] = backfaceTest(facets[i].face, eye).side == FaceSide::Front;
    return drawn;
}

namespace {

// The facet's outline on the image, or nothing when a corner is behind the eye.
std::optional<std::vector<Vec2>> outlineOnImage(const SphereFacet& f, const HerculesView& h)
{
    std::vector<Vec2> out;
    for (Vec3 p : f.face.vertices) {
        const auto s = toHercules(h, p);
        if (!s) return std::nullopt;
        out.push_back(herculesToImage(*s));
    }
    return out;
}

// The polar rings' facets have two corners at the pole: drop the repeat for the half-plane test.
std::vector<Vec2> withoutRepeats(std::vector<Vec2> pts)
{
    std::vector<Vec2> out;
    for (Vec2 p : pts)
        if (out.empty() || std::hypot(p.x - out.back().x, p.y - out.back().y) > 1e-12) out.push_back(p);
    if (out.size() > 1 && std::hypot(out.front().x - out.back().x, out.front().y - out.back().y) <= 1e-12) out.pop_back();
    return out;
}

} // namespace

ToneMap mappingToImage1(const std::vector<SphereFacet>& facets, const std::vector<int>& levels,
                        const std::vector<bool>& drawn, const HerculesView& h)
{
    ToneMap m;
    constexpr std::size_t cells = static_cast<std::size_t>(toneSide) * toneSide;
    m.tone.assign(cells, 255); // 8.3: every cell starts at the brightest level
    m.facet.assign(cells, 0);
    m.outlines.resize(facets.size());
    // 8.2: the bounding box of every drawn facet's outline.
    double x0 = toneSide, y0 = toneSide, x1 = -1, y1 = -1;
    for (std::size_t i = 0; i < facets.size(); ++i) {
        if (!drawn[i]) continue;
        const auto o = outlineOnImage(facets[i], h);
        if (!o) continue;
        m.outlines[i] = withoutRepeats(*o);
        for (Vec2 p : m.outlines[i]) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    if (x1 < x0) return m;
    m.xmin = std::clamp(static_cast<int>(std::floor(x0)), 0, toneSide - 1);
    m.ymin = std::clamp(static_cast<int>(std::floor(y0)), 0, toneSide - 1);
    m.xmax = std::clamp(static_cast<int>(std::ceil(x1)), 0, toneSide - 1);
    m.ymax = std::clamp(static_cast<int>(std::ceil(y1)), 0, toneSide - 1);
    // 8.4: each cell of the box takes the level of the facet its centre lies in (on an edge counts).
    for (std::size_t i = 0; i < facets.size(); ++i) {
        const std::vector<Vec2>& o = m.outlines[i];
        if (o.size() < 3) continue;
        double fx0 = o[0].x, fy0 = o[0].y, fx1 = o[0].x, fy1 = o[0].y;
        for (Vec2 p : o) fx0 = std::min(fx0, p.x), fy0 = std::min(fy0, p.y), fx1 = std::max(fx1, p.x), fy1 = std::max(fy1, p.y);
        const int c0 = std::max(m.xmin, static_cast<int>(std::floor(fx0))), c1 = std::min(m.xmax, static_cast<int>(std::ceil(fx1)));
        const int r0 = std::max(m.ymin, static_cast<int>(std::floor(fy0))), r1 = std::min(m.ymax, static_cast<int>(std::ceil(fy1)));
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) {
                if (containsByHalfPlanes(o, {c + 0.5, r + 0.5}).outcome == Containment::Outside) continue;
                const std::size_t k = static_cast<std::size_t>(r) * toneSide + static_cast<std::size_t>(c);
                m.tone[k] = static_cast<std::uint8_t>(std::clamp(levels[i], 0, 255));
                m.facet[k] = facets[i].index;
            }
    }
    return m;
}

ToneMap retoned(ToneMap m, const std::vector<int>& levels)
{
    for (std::size_t k = 0; k < m.tone.size(); ++k)
        if (const int f = m.facet[k]; f > 0)
            m.tone[k] = static_cast<std::uint8_t>(std::clamp(levels[static_cast<std::size_t>(f - 1)], 0, 255));
    return m;
}

} // namespace cg
