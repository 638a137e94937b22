// The visibility reference: the nearest face along the ray from the eye through a screen point,
// on squares worked by hand.
#include "algorithms/raycast.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace cg {

namespace {

// Squares facing the eye at Ze = 4 (x, y in [−1, 1]) and Ze = 8 (x, y in [0, 4]); the screen
// at d = 2, so the near one covers screen points within ±0.5 and the far one [0, 1]².
Face square(double x0, double x1, double z) { return {{{x0, x0, z}, {x1, x0, z}, {x1, x1, z}, {x0, x1, z}}}; }

const std::vector<Face> kFaces = {square(0, 4, 8), square(-1, 1, 4)};

} // namespace

TEST(Raycast, TheNearerOfTwoFacesWinsWhereBothAreHit)
{
    // (0.25, 0.25) is on both: the ray meets Ze = 4 at t = 2 and Ze = 8 at t = 4.
    const auto h = nearestAlongRay(kFaces, {0.25, 0.25}, 2);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->face, 1u);
    EXPECT_DOUBLE_EQ(h->t, 2);
    // (0.75, 0.75) is past the near square's 0.5: only the far one.
    const auto far = nearestAlongRay(kFaces, {0.75, 0.75}, 2);
    ASSERT_TRUE(far);
    EXPECT_EQ(far->face, 0u);
    EXPECT_DOUBLE_EQ(far->t, 4);
    EXPECT_FALSE(nearestAlongRay(kFaces, {-0.75, 0.75}, 2));
}

TEST(Raycast, EdgeOnAndBehindTheEyeAreNotHit)
{
    // The wall Xe = 0 seen along itself, and a square behind the eye.
    const std::vector<Face> faces = {Face{{{0, -1, 2}, {0, 1, 2}, {0, 1, 6}, {0, -1, 6}}}, square(-1, 1, -4)};
    EXPECT_FALSE(nearestAlongRay(faces, {0, 0}, 2));
}

} // namespace cg
