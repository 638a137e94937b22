#include "models/face_scenes.hpp"

namespace cg {

namespace {

// Okabe–Ito hues: told apart with any colour vision.
constexpr std::uint32_t kBlue = 0x0072b2, kOrange = 0xe69f00, kGreen = 0x009e73, kVermilion = 0xd55e00, kSky = 0x56b4e9,
                        kPurple = 0xcc79a7;

// A box from `lo` to `hi`, each face counter-clockwise seen from outside.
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

} // namespace

PolygonScene boxScene() { return {box({0, 0, 0}, {4, 3, 2.5}), {}}; }

PolygonScene twoBoxesScene()
{
    PolygonScene s = boxScene();
    for (Face f : box({5, 4, 0}, {7, 6, 4})) s.polygons.push_back(f);
    return s;
}

PolygonScene overlappingSquaresScene()
{
    return {{{{{0, 0, 0}, {3, 0, 0}, {3, 0, 3}, {0, 0, 3}}, kBlue},        // y = 0, facing −y
             {{{2, -2, 2}, {5, -2, 2}, {5, -2, 5}, {2, -2, 5}}, kOrange}}, // nearer the eye at −y
            {}};
}

PolygonScene boxesOverlapScene()
{
    // In the plane y = 0 and y = −1: (0, 0)–(4, 0)–(0, 4) and (4, 4)–(1, 4)–(4, 1) in x, z.
    return {{{{{0, 0, 0}, {4, 0, 0}, {0, 0, 4}}, kBlue}, {{{4, -1, 4}, {1, -1, 4}, {4, -1, 1}}, kOrange}}, {}};
}

PolygonScene piercingScene()
{
    // A floor square at z = 1 and a wall square in the plane y = 1 passing through it.
    return {{{{{0, 0, 1}, {3, 0, 1}, {3, 3, 1}, {0, 3, 1}}, kBlue},
             {{{0.5, 1, 0}, {2.5, 1, 0}, {2.5, 1, 2.5}, {0.5, 1, 2.5}}, kOrange}},
            {}};
}

} // namespace cg
