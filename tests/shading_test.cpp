// The light model of §2.4 on numbers worked by hand, and its vectors checked by their
// properties on seeded random cases.
#include "algorithms/shading.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cg {

namespace {

const double kRoot2 = std::sqrt(2.0);

} // namespace

// Light, eye and normal all along +Z from the point: every cosine is 1. With r = 5 and k = 1,
// I = Ia·ka + Ip·(kd + ks)/(r + k) = 1·0.2 + 12·(0.5 + 0.25)/6 = 0.2 + 1.5 = 1.7.
TEST(Shading, EverythingHeadOn)
{
    const LightCoefficients c{1, 0.2, 12, 0.5, 0.25, 7, 1};
    const ShadingTerms t = shade({0, 0, 0}, {0, 0, 3}, {0, 0, 10}, {0, 0, 5}, c);
    EXPECT_DOUBLE_EQ(t.LdotN, 1);
    EXPECT_DOUBLE_EQ(t.RdotV, 1);
    EXPECT_DOUBLE_EQ(t.r, 5);
    EXPECT_DOUBLE_EQ(t.ambient, 0.2);
    EXPECT_DOUBLE_EQ(t.diffuse, 1.0);
    EXPECT_DOUBLE_EQ(t.specular, 0.5);
    EXPECT_DOUBLE_EQ(t.total, 1.7);
}

// The light at 45° in the XZ plane, the eye overhead: L̂·N̂ = cos 45°, R̂ = (−1, 0, 1)/√2, so
// R̂·V̂ = cos 45° too, and with n = 2 the highlight's factor is ½. r = 4, k = 0:
// I = 0 + 8·(0.5·(1/√2) + 0.5·½)/4 = 2·(0.35355 + 0.25) = 1.20711.
TEST(Shading, LightAtFortyFiveDegrees)
{
    const LightCoefficients c{0, 0.3, 8, 0.5, 0.5, 2, 0};
    const ShadingTerms t = shade({0, 0, 0}, {0, 0, 1}, {10, 0, 10}, {0, 0, 4}, c);
    EXPECT_NEAR(t.LdotN, 1 / kRoot2, 1e-15);
    EXPECT_NEAR(t.R.x, -1 / kRoot2, 1e-15);
    EXPECT_NEAR(t.R.z, 1 / kRoot2, 1e-15);
    EXPECT_NEAR(t.RdotV, 1 / kRoot2, 1e-15);
    EXPECT_NEAR(t.diffuse, 2 * 0.5 / kRoot2, 1e-14);
    EXPECT_NEAR(t.specular, 2 * 0.5 * 0.5, 1e-14);
    EXPECT_NEAR(t.total, 1.2071067811865475, 1e-14);
}

// Lit from behind (the light under the surface): only the ambient term, whatever the eye sees.
TEST(Shading, LitFromBehindGetsTheAmbientAlone)
{
    const LightCoefficients c{2, 0.25, 10, 1, 1, 1, 0};
    const ShadingTerms t = shade({0, 0, 0}, {0, 0, 1}, {1, 0, -5}, {0, 0, 3}, c);
    EXPECT_LT(t.LdotN, 0);
    EXPECT_EQ(t.diffuse, 0);
    EXPECT_EQ(t.specular, 0);
    EXPECT_DOUBLE_EQ(t.total, 0.5);
}

// The eye far from the mirror direction: R̂·V̂ < 0 gives no highlight, the diffuse term stays.
TEST(Shading, NoHighlightAwayFromTheMirrorDirection)
{
    const LightCoefficients c{0, 0, 6, 0.5, 1, 3, 1};
    // The light at 45° on +X, the eye low on the same side: R̂ points to −X, V̂ to +X.
    const ShadingTerms t = shade({0, 0, 0}, {0, 0, 1}, {5, 0, 5}, {4, 0, 1}, c);
    EXPECT_LT(t.RdotV, 0);
    EXPECT_EQ(t.specular, 0);
    EXPECT_NEAR(t.diffuse, 6 * 0.5 / kRoot2 / (std::sqrt(17.0) + 1), 1e-14);
}

// 1/r² against 1/(r + k): equal at r = (1 + √(1 + 4k))/2, the root of r² = r + k.
TEST(Shading, TheTwoLawsOfDistance)
{
    EXPECT_DOUBLE_EQ(inverseSquare(4), 1.0 / 16);
    EXPECT_DOUBLE_EQ(inverseLinear(4, 1), 0.2);
    const double k = 2, r = (1 + std::sqrt(1 + 4 * k)) / 2; // r = 2
    EXPECT_DOUBLE_EQ(inverseSquare(r), inverseLinear(r, k));
}

// R̂ is L̂ mirrored: unit, the same angle to N̂ (R̂·N̂ = L̂·N̂), and R̂ + L̂ along N̂. Seeded, 10,000
// random unit pairs, within 1e-12.
TEST(Shading, TheMirrorDirectionHasTheMirrorsProperties)
{
    std::mt19937 rng(24);
    std::normal_distribution<double> g;
    auto unitVector = [&] {
        const Vec3 v{g(rng), g(rng), g(rng)};
        return (1 / length(v)) * v;
    };
    for (int i = 0; i < 10000; ++i) {
        const Vec3 l = unitVector(), n = unitVector(), r = mirrored(l, n);
        EXPECT_NEAR(length(r), 1, 1e-12);
        EXPECT_NEAR(dot(r, n), dot(l, n), 1e-12);
        EXPECT_NEAR(length(cross(r + l, n)), 0, 1e-12);
    }
}

} // namespace cg
