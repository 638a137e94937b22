#include "models/face_scenes.hpp"

namespace cg {

namespace {

// Okabe–Ito hues: told apart with any colour vision.
constexpr std::uint32_t kBlue = 0x0072b2, kOrange = 0xe69f00, kGreen = 0x009e73, kVermilion = 0xd55e00, kSky = 0x56b4e9,
                        kPurple = 0xcc79a7;

} // namespace

std::vector<Face> box(Vec3 lo, Vec3 hi)
{
    const double x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
    return {
        {{{x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}}, kSky},       // bottom, −z
        {{{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}}, kOrange},    // top, +z
        {{{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}}, kBlue},      // front, −y
        {{{x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}}, kGreen},     // back, +y
        {{{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}}, kPurple},    // left, −x
        {{{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}}, kVermilion}, // right, +x
    };
}

// Each scene is centred near the origin, where the eye of L06 looks.
PolygonScene boxScene() { return {box({-2, -1.5, 0}, {2, 1.5, 2.5}), {}}; }

PolygonScene twoBoxesScene()
{
    // The second box behind the first as L06's eye sees it (θ = −60°, φ = 65°), taller, so that
    // the first hides part of it.
    PolygonScene s{box({-2, -1.5, 0}, {1, 1, 2.5}), {}};
    for (Face f : box({-2.5, 2, 0}, {0, 4.5, 4})) s.polygons.push_back(f);
    return s;
}

PolygonScene overlappingSquaresScene()
{
    return {{{{{-2.5, 0, -2.5}, {0.5, 0, -2.5}, {0.5, 0, 0.5}, {-2.5, 0, 0.5}}, kBlue},        // y = 0, facing −y
             {{{-0.5, -2, -0.5}, {2.5, -2, -0.5}, {2.5, -2, 2.5}, {-0.5, -2, 2.5}}, kOrange}}, // nearer the eye at −y
            {}};
}

PolygonScene boxesOverlapScene()
{
    // Both in the plane y = 0, so that from any eye the projections stay apart as the triangles
    // are: (−2, −2)–(2, −2)–(−2, 2) and (2, 2)–(−1, 2)–(2, −1) in x, z, a strip between them.
    return {{{{{-2, 0, -2}, {2, 0, -2}, {-2, 0, 2}}, kBlue}, {{{2, 0, 2}, {-1, 0, 2}, {2, 0, -1}}, kOrange}}, {}};
}

PolygonScene piercingScene()
{
    // A floor square at z = 0 and a wall square in the plane y = −0.5 passing through it.
    return {{{{{-1.5, -1.5, 0}, {1.5, -1.5, 0}, {1.5, 1.5, 0}, {-1.5, 1.5, 0}}, kBlue},
             {{{-1, -0.5, -1}, {1, -0.5, -1}, {1, -0.5, 1.5}, {-1, -0.5, 1.5}}, kOrange}},
            {}};
}

} // namespace cg
