// The built-in scenes of L08–L10 show what they are meant to: every face usable, the boxes'
// normals outward, fig 2.19's pair overlapping only in its boxes, and the piercing pair piercing.
#include "algorithms/containment.hpp"
#include "algorithms/edge_intersection.hpp"
#include "algorithms/minimax.hpp"
#include "models/face_scenes.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace cg {

namespace {

Vec3 centroid(const Face& f)
{
    Vec3 c;
    for (const Vec3& v : f.vertices) c = c + (1.0 / f.vertices.size()) * v;
    return c;
}

// A face seen along y, as the eye at −y sees it: (x, z).
std::vector<Vec2> alongY(const Face& f)
{
    std::vector<Vec2> out;
    for (const Vec3& v : f.vertices) out.push_back({v.x, v.z});
    return out;
}

} // namespace

TEST(FaceScenes, EveryFaceIsUsable)
{
    for (const PolygonScene& s :
         {boxScene(), twoBoxesScene(), overlappingSquaresScene(), boxesOverlapScene(), piercingScene()})
        for (const Face& f : s.polygons) EXPECT_EQ(checkFace(f.vertices), FaceProblem::None);
}

TEST(FaceScenes, TheBoxesFacesPointOutward)
{
    const PolygonScene two = twoBoxesScene();
    ASSERT_EQ(two.polygons.size(), 12u);
    const Vec3 centres[2] = {{-0.5, -0.25, 1.25}, {-1.25, 3.25, 2}};
    for (std::size_t i = 0; i < two.polygons.size(); ++i) {
        const Face& f = two.polygons[i];
        EXPECT_GT(dot(newellNormal(f.vertices), centroid(f) - centres[i / 6]), 0) << "face " << i;
    }
}

TEST(FaceScenes, Figure219BoxesOverlapWhileTheTrianglesDoNot)
{
    const PolygonScene s = boxesOverlapScene();
    const auto a = alongY(s.polygons[0]), b = alongY(s.polygons[1]);
    EXPECT_EQ(minimaxTest(boxOf(a), boxOf(b)), Minimax::Inconclusive);
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j)
            EXPECT_NE(intersectByDeterminant(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]).outcome, EdgeCrossing::Cross);
    for (const Vec2& p : a) EXPECT_EQ(containsByHalfPlanes(b, p).outcome, Containment::Outside);
    for (const Vec2& p : b) EXPECT_EQ(containsByHalfPlanes(a, p).outcome, Containment::Outside);
}

TEST(FaceScenes, ThePiercingWallPassesThroughTheFloor)
{
    // The wall's edge x = 1 meets the floor's plane z = 0 at (1, −0.5, 0), inside the floor.
    const PolygonScene s = piercingScene();
    const Face &floor = s.polygons[0], &wall = s.polygons[1];
    EXPECT_EQ(floor.vertices[0].z, 0);
    EXPECT_LT(wall.vertices[1].z, 0);
    EXPECT_GT(wall.vertices[2].z, 0);
    std::vector<Vec2> floorXY;
    for (const Vec3& v : floor.vertices) floorXY.push_back({v.x, v.y});
    EXPECT_EQ(containsByAngleSum(floorXY, {1, -0.5}).outcome, Containment::Inside);
}

} // namespace cg
