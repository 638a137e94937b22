// The least mesh: the answer meets both bounds, the one before it in the series fails one, and
// a finer mesh is nearer the sphere than a coarse one (measured at a small size to stay quick).
#include "lab/mesh_search.hpp"

#include "core/program.hpp"

#include <gtest/gtest.h>

namespace lab {

namespace {

void expectContract(int size, cg::SphereShading how, MeshBounds bounds)
{
    const auto choice = coarsestMesh(size, how, bounds);
    ASSERT_TRUE(choice);
    const std::vector<Tessellation> series = searchTessellations();
    EXPECT_EQ(series[choice->index].rings, choice->mesh.rings);
    // Measured again apart from the search: the chosen mesh meets both bounds …
    const MeshError e = measureMesh(size, how, choice->mesh);
    EXPECT_LE(e.coverage, bounds.coverage);
    EXPECT_LE(e.level, bounds.level);
    EXPECT_DOUBLE_EQ(e.coverage, choice->error.coverage);
    // … and the next coarser one fails at least one.
    ASSERT_GT(choice->index, 0u) << "the bounds should rule out the coarsest mesh";
    const MeshError coarser = measureMesh(size, how, series[choice->index - 1]);
    EXPECT_FALSE(coarser.coverage <= bounds.coverage && coarser.level <= bounds.level);
}

} // namespace

TEST(LabMeshSearch, GouraudAt64MeetsBothAndTheCoarserFails)
{
    expectContract(64, cg::SphereShading::Gouraud, {0.01, 4});
}

TEST(LabMeshSearch, PerPixelAt48MeetsBothAndTheCoarserFails)
{
    expectContract(48, cg::SphereShading::PerPixel, {0.02, 3});
}

// Rings 6, 9, … 180 with segments two thirds of them, coarsest first.
TEST(LabMeshSearch, TheSeries)
{
    const std::vector<Tessellation> s = searchTessellations();
    EXPECT_EQ(s.front().rings, 6);
    EXPECT_EQ(s.front().segments, 4);
    EXPECT_EQ(s.back().rings, 180);
    EXPECT_EQ(s.back().segments, 120);
    for (std::size_t k = 1; k < s.size(); ++k) EXPECT_GT(s[k].facets(), s[k - 1].facets());
}

// Bounds no mesh of the series meets give nothing (no grey-level error at all is impossible).
TEST(LabMeshSearch, NothingWhenNoMeshMeetsTheBounds)
{
    EXPECT_FALSE(coarsestMesh(32, cg::SphereShading::FlatCentre, {0, 0}));
}

// The finest mesh is nearer the sphere than the coarsest, in coverage and in grey.
TEST(LabMeshSearch, FinerIsNearer)
{
    const MeshError coarse = measureMesh(64, cg::SphereShading::Gouraud, {6, 4});
    const MeshError fine = measureMesh(64, cg::SphereShading::Gouraud, {60, 40});
    EXPECT_LT(fine.coverage, coarse.coverage);
    EXPECT_LT(fine.level, coarse.level);
}

// L11 starts on the least mesh that serves: its default rings × segments are what the search
// finds for Gouraud at its default 96 × 96 with the default bounds (0.5 % of pixels, 1 level).
TEST(LabMeshSearch, L11StartsOnTheLeastMeshForGouraud)
{
    const cg::LessonProgram* l11 = cg::findLessonProgram("L11");
    ASSERT_TRUE(l11);
    const cg::Params p = l11->defaults();
    ASSERT_EQ(p.at("size"), 96);
    const auto choice = coarsestMesh(96, cg::SphereShading::Gouraud, MeshBounds{});
    ASSERT_TRUE(choice);
    EXPECT_EQ(choice->mesh.rings, p.at("rings"));
    EXPECT_EQ(choice->mesh.segments, p.at("segments"));
}

} // namespace lab
