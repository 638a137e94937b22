// Each stage at a tiny size: the rows carry the stage and method ids, and every error
// measured is finite and in its range. Depth's level span against the formula written another
// way, and the seeded scene's quads.
#include "core/face.hpp"
#include "lab/random_scene.hpp"
#include "lab/stages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace lab {

namespace {

StageOptions tiny() { return {true, {.warmup = 0, .minRepeats = 1, .maxRepeats = 1, .budgetMs = 0}, {}, 32}; }

std::set<std::string> methodsOf(const Rows& rows)
{
    std::set<std::string> out;
    for (const Row& r : rows) out.insert(r.method);
    return out;
}

// Every row of `stage` with a finite error in [0, hi] and times in order; none over a cap.
void expectSane(const Rows& rows, const std::string& stage, double hi)
{
    ASSERT_FALSE(rows.empty());
    for (const Row& r : rows) {
        EXPECT_EQ(r.stage, stage);
        EXPECT_TRUE(std::isfinite(r.error)) << r.method;
        EXPECT_GE(r.error, 0) << r.method;
        EXPECT_LE(r.error, hi) << r.method;
        EXPECT_LE(r.p10_ms, r.median_ms);
        EXPECT_LE(r.median_ms, r.p90_ms);
        EXPECT_FALSE(r.error_unit.empty());
    }
}

} // namespace

TEST(LabStages, Sphere)
{
    const Rows rows = sphereStage(tiny());
    expectSane(rows, "sphere", 255);
    EXPECT_EQ(methodsOf(rows), (std::set<std::string>{"thesis", "corrected", "direct"}));
    for (const Row& r : rows)
        if (r.method == "direct") EXPECT_EQ(r.error, 0); // the reference against itself
}

TEST(LabStages, Shading)
{
    const Rows rows = shadingStage(tiny());
    expectSane(rows, "shading", 255);
    EXPECT_EQ(methodsOf(rows),
              (std::set<std::string>{"exact", "flat_endpoint1", "flat_centre", "gouraud", "per_pixel"}));
    for (const Row& r : rows)
        if (r.params.count("coverage_error")) EXPECT_LE(r.params.at("coverage_error"), 1);
}

TEST(LabStages, Hidden)
{
    const Rows rows = hiddenStage(tiny());
    expectSane(rows, "hidden", 1);
    EXPECT_EQ(methodsOf(rows), (std::set<std::string>{"pairs", "masking", "zbuffer", "raycast"}));
}

TEST(LabStages, IntersectionAndContainment)
{
    const Rows i = intersectionStage(tiny());
    expectSane(i, "intersection", 1);
    EXPECT_EQ(methodsOf(i), (std::set<std::string>{"determinant", "slope"}));
    const Rows c = containmentStage(tiny());
    expectSane(c, "containment", 1);
    EXPECT_EQ(methodsOf(c), (std::set<std::string>{"angle_sum", "halfplane"}));
}

// K1 = 1, K2 = 10: one step of Z′ at the far plane is an ulp below 1, 2⁻²⁴ in single and 2⁻⁵³
// in double, and dZe = dZ′ · Ze² / β with β = K1·K2/(K2 − K1), so the span is
// ulp · K2 · (K2 − K1) / K1 = 90 ulp.
TEST(LabStages, DepthSpanAgainstTheFormula)
{
    const Rows rows = depthStage(tiny());
    expectSane(rows, "depth", 1);
    for (const Row& r : rows) {
        if (r.method != "level_span") continue;
        const double ulp = r.params.at("precision") == 32 ? std::ldexp(1.0, -24) : std::ldexp(1.0, -53);
        EXPECT_NEAR(r.error, 90 * ulp, 0.02 * 90 * ulp) << r.params.at("precision");
    }
}

TEST(LabStages, Raster)
{
    const Rows rows = rasterStage(tiny());
    expectSane(rows, "raster", 1);
    EXPECT_EQ(rows.front().params.at("facets"), 600);
}

// The same seed, the same scene; every quad flat, convex and turned to the eye (+Z).
TEST(LabScene, SeededQuadsFaceTheEye)
{
    const cg::PolygonScene a = randomQuads(50), b = randomQuads(50);
    ASSERT_EQ(a.polygons.size(), 50u);
    EXPECT_EQ(a, b);
    for (const cg::Face& f : a.polygons) {
        EXPECT_EQ(cg::checkFace(f.vertices), cg::FaceProblem::None);
        EXPECT_GT(cg::newellNormal(f.vertices).z, 0);
    }
}

} // namespace lab
