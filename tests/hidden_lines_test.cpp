// Hidden lines (§2.3.2): the visible pieces of every front edge, on scenes worked by hand, and
// on random scenes against a sampled reference written here.
#include "algorithms/hidden_lines.hpp"

#include "random_faces.hpp"
#include "records.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace cg {

namespace {

Face square(double x0, double y0, double s, double z)
{
    return {{{x0, y0, z}, {x0 + s, y0, z}, {x0 + s, y0 + s, z}, {x0, y0 + s, z}}};
}

std::vector<int> allOf(std::span<const Face> faces)
{
    std::vector<int> v(faces.size());
    std::iota(v.begin(), v.end(), 0);
    return v;
}

// The edge's whole length as its one piece.
std::vector<Piece> whole(const Face& f, int e)
{
    const Vec3 p = f.vertices[static_cast<std::size_t>(e)],
               q = f.vertices[(static_cast<std::size_t>(e) + 1) % f.vertices.size()];
    return {{Vec2{p.x, p.y}, Vec2{q.x, q.y}}};
}

void expectPieces(const std::vector<Piece>& got, const std::vector<Piece>& want, const char* what)
{
    ASSERT_EQ(got.size(), want.size()) << what;
    for (std::size_t i = 0; i < got.size(); ++i)
        for (int k = 0; k < 2; ++k) {
            EXPECT_NEAR(got[i][k].x, want[i][k].x, 1e-12) << what << " piece " << i;
            EXPECT_NEAR(got[i][k].y, want[i][k].y, 1e-12) << what << " piece " << i;
        }
}

} // namespace

TEST(HiddenLines, TheNearerSquareHidesACornerOfTheFarther)
{
    // a = [0, 2]² at Z′ 0.2 in front of b = [1, 3]² at 0.6: b's bottom edge (1, 1)→(3, 1) is hidden
    // from x = 1 to 2 (inside a, which is nearer), its left edge (1, 3)→(1, 1) from y = 2 down.
    const std::vector<Face> faces = {square(0, 0, 2, 0.2), square(1, 1, 2, 0.6)};
    const auto out = hiddenLines(faces, allOf(faces));
    ASSERT_EQ(out.size(), 8u);
    for (int e = 0; e < 4; ++e) expectPieces(out[static_cast<std::size_t>(e)].pieces, whole(faces[0], e), "a");
    expectPieces(out[4].pieces, {{Vec2{2, 1}, Vec2{3, 1}}}, "b bottom");
    expectPieces(out[5].pieces, whole(faces[1], 1), "b right");
    expectPieces(out[6].pieces, whole(faces[1], 2), "b top");
    expectPieces(out[7].pieces, {{Vec2{1, 3}, Vec2{1, 2}}}, "b left");
    EXPECT_EQ(out[7].face, 1);
    EXPECT_EQ(out[7].edge, 3);
}

TEST(HiddenLines, OneSegmentRecordPerEdge)
{
    // b = [1, 2]² behind a = [0, 3]²: every edge of b hidden.
    const std::vector<Face> faces = {square(0, 0, 3, 0.2), square(1, 1, 1, 0.6)};
    Recorder rec;
    rec.beginStep("hidden");
    const auto out = hiddenLines(faces, allOf(faces), &rec);
    const auto& records = rec.steps().at(0).records;
    ASSERT_EQ(records.size(), 8u);
    const auto& last = std::get<SegmentRecord>(records[7]);
    EXPECT_EQ(last.name, "visible");
    EXPECT_EQ(last.inputs, (Inputs{{"polygon", std::int64_t{1}}, {"edge", std::int64_t{3}}}));
    EXPECT_FALSE(last.visible);
    EXPECT_TRUE(last.pieces.empty());
    const auto& first = std::get<SegmentRecord>(records[0]);
    EXPECT_TRUE(first.visible);
    EXPECT_EQ(first.pieces, whole(faces[0], 0));
    for (std::size_t i = 4; i < 8; ++i) EXPECT_TRUE(out[i].pieces.empty());
    EXPECT_EQ(hiddenLines(faces, allOf(faces))[0].pieces, out[0].pieces); // silent agrees
}

TEST(HiddenLines, FacesSharingAnEdgeDoNotHideEachOther)
{
    // Two faces of one object meeting on x = 1: the second tilts away (Z′ 0.2 → 0.8), the shared
    // edge is on both boundaries and every edge shows whole.
    const std::vector<Face> faces = {square(0, 0, 1, 0.2), Face{{{1, 0, 0.2}, {2, 0, 0.8}, {2, 1, 0.8}, {1, 1, 0.2}}}};
    const auto out = hiddenLines(faces, allOf(faces));
    ASSERT_EQ(out.size(), 8u);
    for (const EdgePieces& e : out)
        expectPieces(e.pieces, whole(faces[static_cast<std::size_t>(e.face)], e.edge), "shared");
}

TEST(HiddenLines, BackFacesHideNothing)
{
    // The near square 0 covers all of square 1 but is not front: it is neither drawn nor hides.
    const std::vector<Face> faces = {square(0, 0, 3, 0.2), square(1, 1, 1, 0.6)};
    const std::vector<int> front = {1};
    const auto out = hiddenLines(faces, front);
    ASSERT_EQ(out.size(), 4u);
    for (const EdgePieces& e : out) {
        EXPECT_EQ(e.face, 1);
        expectPieces(e.pieces, whole(faces[1], e.edge), "front");
    }
}

TEST(HiddenLines, AWallThroughAFloorSplitsTheFloorsEdgesWhereItPierces)
{
    // Floor [0, 4]², Z′ = 0.2 + 0.1·y; wall [−1, 5] × [1, 3], Z′ = 0.8 − 0.2·y. They meet on y = 2
    // (0.2 + 0.1y = 0.8 − 0.2y). Over the wall, below y = 2 the floor is nearer, above it the
    // wall: the floor's side edges hide from y = 2 to 3; the wall's bottom edge (y = 1, floor
    // Z′ 0.3 < 0.6) hides over the floor, x from 0 to 4; its top (floor 0.5 > 0.2) shows.
    const std::vector<Face> faces = {Face{{{0, 0, 0.2}, {4, 0, 0.2}, {4, 4, 0.6}, {0, 4, 0.6}}},
                                     Face{{{-1, 1, 0.6}, {5, 1, 0.6}, {5, 3, 0.2}, {-1, 3, 0.2}}}};
    const auto out = hiddenLines(faces, allOf(faces));
    ASSERT_EQ(out.size(), 8u);
    expectPieces(out[0].pieces, whole(faces[0], 0), "floor bottom");
    expectPieces(out[1].pieces, {{Vec2{4, 0}, Vec2{4, 2}}, {Vec2{4, 3}, Vec2{4, 4}}}, "floor right");
    expectPieces(out[2].pieces, whole(faces[0], 2), "floor top");
    expectPieces(out[3].pieces, {{Vec2{0, 4}, Vec2{0, 3}}, {Vec2{0, 2}, Vec2{0, 0}}}, "floor left");
    expectPieces(out[4].pieces, {{Vec2{-1, 1}, Vec2{0, 1}}, {Vec2{4, 1}, Vec2{5, 1}}}, "wall bottom");
    for (std::size_t e = 5; e < 8; ++e) expectPieces(out[e].pieces, whole(faces[1], static_cast<int>(e - 4)), "wall");
}

// ---- random scenes against a sampled reference

namespace {

using test::planeZ;
using test::strictlyInside;

// The reference: a point of face f's edge is hidden when some other face holds it strictly and
// is nearer along the ray through it (its Z′ smaller there).
bool hiddenReference(std::span<const Face> faces, std::size_t f, Vec3 m)
{
    for (std::size_t g = 0; g < faces.size(); ++g)
        if (g != f && strictlyInside(faces[g].vertices, {m.x, m.y}) &&
            planeZ(faces[g], {m.x, m.y}) < m.z - 1e-9 * std::max(1.0, std::abs(m.z)))
            return true;
    return false;
}

// The parameter of a point of p→q, along its longer axis.
double paramOn(Vec3 p, Vec3 q, Vec2 x)
{
    return std::abs(q.x - p.x) >= std::abs(q.y - p.y) ? (x.x - p.x) / (q.x - p.x) : (x.y - p.y) / (q.y - p.y);
}

bool inPieces(const std::vector<Piece>& pieces, Vec3 p, Vec3 q, double t)
{
    for (const Piece& s : pieces) {
        const double t0 = paramOn(p, q, s[0]), t1 = paramOn(p, q, s[1]);
        if (t >= std::min(t0, t1) && t <= std::max(t0, t1)) return true;
    }
    return false;
}

} // namespace

TEST(HiddenLinesProperty, RandomScenesAgreeWithSampledRays)
{
    // 150 scenes of 8 faces (triangles and quads, Z′ planes that may pierce each other) in
    // [0, 10]²; 400 samples along every edge. A sample may disagree only next to a place where
    // the reference's own verdict changes (within 1/400 of the edge of a split).
    constexpr int kSamples = 400;
    std::mt19937 rng(2531);
    long samples = 0, nearSplit = 0, hidden = 0;
    for (int scene = 0; scene < 150; ++scene) {
        std::vector<Face> faces;
        for (int i = 0; i < 8; ++i)
            faces.push_back(test::randomConvexFace(rng, 3 + i % 2, {0, 10, 1, 4, 0.3, 0.7, 0.05}));
        for (const EdgePieces& e : hiddenLines(faces, allOf(faces))) {
            const Face& f = faces[static_cast<std::size_t>(e.face)];
            const Vec3 p = f.vertices[static_cast<std::size_t>(e.edge)],
                       q = f.vertices[(static_cast<std::size_t>(e.edge) + 1) % f.vertices.size()];
            std::vector<bool> ref(kSamples);
            for (int k = 0; k < kSamples; ++k)
                ref[static_cast<std::size_t>(k)] =
                    hiddenReference(faces, static_cast<std::size_t>(e.face), lerp(p, q, (k + 0.5) / kSamples));
            for (int k = 0; k < kSamples; ++k) {
                const auto i = static_cast<std::size_t>(k);
                const bool shows = inPieces(e.pieces, p, q, (k + 0.5) / kSamples);
                ++samples;
                hidden += ref[i];
                if (shows != ref[i]) continue; // agreement: shown and not hidden, or hidden and not shown
                const bool edgeOfSplit = (k > 0 && ref[i - 1] != ref[i]) || (k + 1 < kSamples && ref[i + 1] != ref[i]);
                ASSERT_TRUE(edgeOfSplit) << "scene " << scene << " face " << e.face << " edge " << e.edge << " sample "
                                         << k;
                ++nearSplit;
            }
        }
    }
    EXPECT_GT(hidden, samples / 10); // the scenes do hide a fair part
    EXPECT_LT(nearSplit, samples / 10000 + 1);
}

} // namespace cg
