// A face's normal and the checks a face must pass (§2.3, SPEC §L08), on shapes worked by hand.
#include "core/face.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cg {

namespace {

FaceProblem check(const std::vector<Vec3>& v) { return checkFace(v); }

const std::vector<Vec3> kSquare = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}; // counter-clockwise seen from +z

} // namespace

TEST(Face, NewellNormalIsTwiceTheAreaAlongTheShownSide)
{
    // The 2 × 2 square seen from +z: area 4, normal (0, 0, 8); reversed, it shows −z.
    EXPECT_EQ(newellNormal(kSquare), (Vec3{0, 0, 8}));
    const std::vector<Vec3> back(kSquare.rbegin(), kSquare.rend());
    EXPECT_EQ(newellNormal(back), (Vec3{0, 0, -8}));
    // A triangle in the plane x + y + z = 1: (v1 − v0) × (v2 − v0) = (1, 1, 1), as Newell says.
    const std::vector<Vec3> t = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    EXPECT_EQ(newellNormal(t), (Vec3{1, 1, 1}));
}

TEST(Face, GoodFacesPass)
{
    EXPECT_EQ(check(kSquare), FaceProblem::None);
    EXPECT_EQ(check({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), FaceProblem::None);
    // A vertex in the middle of a straight edge is still convex.
    EXPECT_EQ(check({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}), FaceProblem::None);
    // Far from the origin and small: the tolerances follow the face's size.
    EXPECT_EQ(check({{1e6, 1e6, 5}, {1e6 + 0.01, 1e6, 5}, {1e6, 1e6 + 0.01, 5}}), FaceProblem::None);
}

TEST(Face, EachProblemIsNamed)
{
    EXPECT_EQ(check({{0, 0, 0}, {1, 0, 0}}), FaceProblem::TooFewVertices);
    EXPECT_EQ(check(std::vector<Vec3>(101, Vec3{})), FaceProblem::TooManyVertices);
    EXPECT_EQ(check({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}}), FaceProblem::RepeatedVertex);
    EXPECT_EQ(check({{0, 0, 0}, {1, 1, 1}, {3, 3, 3}}), FaceProblem::Collinear);
    // One corner of the square lifted by 0.1 of its side: not flat.
    EXPECT_EQ(check({{0, 0, 0}, {2, 0, 0}, {2, 2, 0.2}, {0, 2, 0}}), FaceProblem::NotPlanar);
    // An arrowhead (a reflex vertex at (1, 1)) and a pentagram (one way round, twice).
    EXPECT_EQ(check({{0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {2, 2, 0}, {0, 2, 0}}), FaceProblem::NotConvex);
    std::vector<Vec3> star;
    for (int k = 0; k < 5; ++k) {
        const double a = 2 * std::acos(-1.0) * (2 * k) / 5;
        star.push_back({std::cos(a), std::sin(a), 0});
    }
    EXPECT_EQ(check(star), FaceProblem::NotConvex);
}

TEST(Face, AHairOffThePlaneIsStillFlat)
{
    // 1e-9 of the side off the plane: rounding in a file's decimals, not a bent face.
    EXPECT_EQ(check({{0, 0, 0}, {2, 0, 0}, {2, 2, 2e-9}, {0, 2, 0}}), FaceProblem::None);
}

} // namespace cg
