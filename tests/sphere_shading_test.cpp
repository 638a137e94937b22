// A faceted sphere shaded four ways, against the exact sphere: the finer the mesh and the
// smoother the shading, the smaller the error; flat shading is one value per facet.
#include "algorithms/sphere_shading.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace cg {

namespace {

ViewingTransform view() { return eyeFromWorld(30, 70, 6); }
const Vec3 kLight{4, -3, 5};
const FrameSpec kFrame{96, 96, 0.9, 5};

// The mean |error| of the total over pixels both images cover, as a share of the exact image's largest value.
double meanError(const SphereImage& got, const SphereImage& exact)
{
    double sum = 0, top = 0;
    int n = 0;
    for (std::size_t i = 0; i < got.total.size(); ++i) {
        top = std::max(top, exact.total[i]);
        if (!got.covered[i] || !exact.covered[i]) continue;
        sum += std::abs(got.total[i] - exact.total[i]);
        ++n;
    }
    return n ? sum / n / top : 1;
}

} // namespace

TEST(UvSphere, CellsAreFacetsOfTheSphere)
{
    for (auto [rings, segments] : {std::pair{2, 3}, {6, 4}, {30, 20}}) {
        const SphereMesh m = uvSphere(rings, segments);
        ASSERT_EQ(m.facets.size(), static_cast<std::size_t>(rings * segments));
        for (std::size_t i = 0; i < m.facets.size(); ++i) {
            const Face& f = m.facets[i];
            EXPECT_EQ(checkFace(f.vertices), FaceProblem::None) << rings << "×" << segments << " facet " << i;
            EXPECT_EQ(f.vertices.front(), m.endpoint1[i]);
            Vec3 c;
            for (const Vec3& v : f.vertices) c = c + v;
            EXPECT_GT(dot(newellNormal(f.vertices), c), 0) << "facet " << i << " faces outward";
            // Triangles at the poles, four corners elsewhere.
            const bool pole = i < static_cast<std::size_t>(segments) || i >= m.facets.size() - segments;
            EXPECT_EQ(f.vertices.size(), pole ? 3u : 4u);
        }
    }
}

// Flat shading gives each facet one value: the pixels of a facet all agree.
TEST(SphereShading, FlatIsOneValuePerFacet)
{
    const SphereMesh m = uvSphere(8, 10);
    for (SphereShading how : {SphereShading::FlatCentre, SphereShading::FlatEndpoint1}) {
        const SphereImage im = shadedSphereImage(m, how, view(), kLight, {}, kFrame);
        std::set<double> values;
        for (std::size_t i = 0; i < im.total.size(); ++i)
            if (im.covered[i]) values.insert(im.total[i]);
        EXPECT_LE(values.size(), m.facets.size()); // no more values than facets
        EXPECT_GT(values.size(), 10u);             // and more than a few: it is shaded
    }
}

// On a 12 × 8 mesh, with diffuse light only, the smoother ways err less: per pixel < Gouraud <
// flat at the centre, each within its bound; and a 72 × 48 mesh shaded per pixel is within 0.5 % of the exact sphere.
TEST(SphereShading, SmootherAndFinerErrLess)
{
    const LightCoefficients diffuseOnly{1, 0.1, 10, 0.8, 0, 1, 1};
    const SphereImage exact = exactSphereImage(view(), kLight, diffuseOnly, kFrame);
    const SphereMesh coarse = uvSphere(8, 12);
    const double flat = meanError(shadedSphereImage(coarse, SphereShading::FlatCentre, view(), kLight, diffuseOnly, kFrame), exact);
    const double gouraud = meanError(shadedSphereImage(coarse, SphereShading::Gouraud, view(), kLight, diffuseOnly, kFrame), exact);
    const double perPixel = meanError(shadedSphereImage(coarse, SphereShading::PerPixel, view(), kLight, diffuseOnly, kFrame), exact);
    EXPECT_LT(perPixel, gouraud);
    EXPECT_LT(gouraud, flat);
    // Measured 5.7 %, 2.1 % and 0.64 %; a facet normal turned inward (eye space is mirrored) gave 41 %.
    EXPECT_LT(flat, 0.1);
    const double fine =
        meanError(shadedSphereImage(uvSphere(48, 72), SphereShading::PerPixel, view(), kLight, diffuseOnly, kFrame), exact);
    EXPECT_LT(fine, 0.005);
    RecordProperty("errors", std::to_string(flat) + " " + std::to_string(gouraud) + " " + std::to_string(perPixel) + " " +
                                 std::to_string(fine));
}

} // namespace cg
