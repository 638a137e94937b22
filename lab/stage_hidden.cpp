// Hidden surfaces on seeded scenes of 10 to 5,000 quads (random_scene): L09's pair chain over
// every pair with its hidden lines (`pairs`), the floating horizon over every edge drawn nearest
// first (`masking`), and the z-buffer at 256² and 1024² (`zbuffer`), against the ray cast
// (`raycast`, its own time a row too). The line methods' error is the fraction of edge length
// whose visibility differs from the ray cast's (estimated at seeded sample points), the
// z-buffer's the fraction of pixels showing another face than the ray cast's. Cases a mode
// cannot afford are rows marked over_cap.
#include "algorithms/hidden_lines.hpp"
#include "algorithms/image_space.hpp"
#include "algorithms/masking.hpp"
#include "algorithms/pair_chain.hpp"
#include "lab/edge_reference.hpp"
#include "lab/random_scene.hpp"
#include "lab/stages.hpp"
#include "lessons/face_view.hpp"

#include <limits>
#include <numeric>

namespace lab {

namespace {

constexpr int kEdgeSamples = 2000; // the line methods' error is a proportion of these: ±1 % at worst

struct Costs {
    std::vector<int> polygons;
    int pairsCap, raycast256Cap, raycast1024Cap;
};
// Where each mode stops: the pair chain grows as n^1.8 and the ray cast as n · pixels.
Costs costsOf(const StageOptions& o)
{
    if (o.tinySize > 0) return {{10}, 10, 10, 10};
    if (o.quick) return {{10, 100, 1000, 5000}, 5000, 1000, 100};
    return {{10, 30, 100, 300, 1000, 3000, 5000}, 5000, 5000, 1000};
}

struct HiddenScene {
    cg::SeenScene seen;
    std::vector<cg::Face> eye, screen; // every face kept, in eye and in screen (xs, ys, Z′) coordinates
    std::vector<int> all;              // every face is a front face: all face the eye
    std::vector<EdgeSample> samples;
};

HiddenScene hiddenScene(int polygons)
{
    HiddenScene h{cg::seeScene(randomQuads(polygons), sceneEye()), {}, {}, {}, {}};
    h.eye = cg::eyeFaces(h.seen);
    for (const cg::SeenFace& f : h.seen.faces)
        if (f.eye.size() >= 3) h.screen.push_back(f.onScreen);
    h.all.resize(h.screen.size());
    std::iota(h.all.begin(), h.all.end(), 0);
    h.samples = edgeSamples(h.eye, sceneEye().d, kEdgeSamples);
    return h;
}

// The pair chain over every pair, as L09 runs it, then the visible pieces of every edge.
std::vector<cg::EdgePieces> byPairs(const HiddenScene& h)
{
    const std::vector<cg::ScreenFace> faces = cg::screenFacesOf(h.screen);
    int overlapping = 0;
    for (std::size_t i = 0; i < faces.size(); ++i)
        for (std::size_t j = i + 1; j < faces.size(); ++j) overlapping += cg::pairChain(faces[i], faces[j]).overlaps();
    (void)overlapping;
    return cg::hiddenLines(h.screen, h.all);
}

// Every edge as a line of the floating horizon, drawn nearest first, one column per pixel of 256.
std::vector<cg::EdgePieces> byMasking(const HiddenScene& h)
{
    std::vector<cg::MaskLine> lines;
    std::vector<cg::EdgePieces> out;
    for (std::size_t f = 0; f < h.screen.size(); ++f) {
        const std::vector<cg::Vec3>& v = h.screen[f].vertices;
        for (std::size_t e = 0; e < v.size(); ++e) {
            const cg::Vec3 a = v[e], b = v[(e + 1) % v.size()];
            lines.push_back({{a.x, a.y}, {b.x, b.y}, a.z, b.z});
            out.push_back({static_cast<int>(f), static_cast<int>(e), {}});
        }
    }
    const std::vector<std::size_t> order = cg::frontToBackOrder(lines, cg::SortKey::Nearest);
    std::vector<cg::MaskLine> sorted;
    for (std::size_t k : order) sorted.push_back(lines[k]);
    const double S = sceneEye().S;
    const std::vector<cg::MaskedLine> masked = cg::maskLines(sorted, {-S, S, 256});
    for (std::size_t k = 0; k < order.size(); ++k) out[order[k]].pieces = masked[k].visible;
    return out;
}

// The fraction of samples whose visibility the pieces get wrong.
double edgeError(const HiddenScene& h, const std::vector<cg::EdgePieces>& pieces)
{
    // Edges by face and edge: the faces have four edges each here, but count as they come.
    std::vector<std::vector<const cg::EdgePieces*>> byFace(h.screen.size());
    for (const cg::EdgePieces& e : pieces) {
        auto& edges = byFace[static_cast<std::size_t>(e.face)];
        if (edges.size() <= static_cast<std::size_t>(e.edge)) edges.resize(static_cast<std::size_t>(e.edge) + 1);
        edges[static_cast<std::size_t>(e.edge)] = &e;
    }
    int wrong = 0;
    const double tol = 1e-9 * sceneEye().S;
    for (const EdgeSample& s : h.samples) {
        const cg::EdgePieces* e = byFace[static_cast<std::size_t>(s.face)][static_cast<std::size_t>(s.edge)];
        wrong += onAPiece(e->pieces, s.screen, tol) != s.visible;
    }
    return h.samples.empty() ? 0 : static_cast<double>(wrong) / static_cast<double>(h.samples.size());
}

double pixelError(const cg::FaceFrame& got, const cg::FaceFrame& reference)
{
    std::size_t differ = 0;
    for (std::size_t i = 0; i < got.size(); ++i) differ += got[i] != reference[i];
    return got.empty() ? 0 : static_cast<double>(differ) / static_cast<double>(got.size());
}

void lineRows(Rows& rows, const HiddenScene& h, int n, const Costs& c, const StageOptions& o)
{
    const RowParams p{{"polygons", n}};
    if (n <= c.pairsCap) {
        Row r{"hidden", "pairs", p, 0, 0, 0, edgeError(h, byPairs(h)), "edge_length_fraction"};
        setTimes(r, timeRuns([&] { byPairs(h); }, o.timing, o.control));
        rows.push_back(r);
    } else {
        rows.push_back(overCap("hidden", "pairs", p, c.pairsCap));
    }
    Row m{"hidden", "masking", p, 0, 0, 0, edgeError(h, byMasking(h)), "edge_length_fraction"};
    setTimes(m, timeRuns([&] { byMasking(h); }, o.timing, o.control));
    rows.push_back(m);
}

void frameRows(Rows& rows, const HiddenScene& h, int n, int size, int raycastCap, const StageOptions& o)
{
    const cg::FrameSpec frame{size, size, sceneEye().S, sceneEye().d};
    const RowParams p{{"polygons", n}, {"size", size}};
    const cg::FaceFrame z = cg::zbufferFrame(h.eye, frame);
    Row zr{"hidden", "zbuffer", p, 0, 0, 0, 0, "pixel_fraction"};
    setTimes(zr, timeRuns([&] { cg::zbufferFrame(h.eye, frame); }, o.timing, o.control));
    if (n > raycastCap) {
        // Timed all the same: only its error needs the reference.
        zr.error = std::numeric_limits<double>::quiet_NaN();
        zr.params["reference_over_cap"] = raycastCap;
        rows.push_back(zr);
        rows.push_back(overCap("hidden", "raycast", p, raycastCap));
        return;
    }
    // The reference is the dearest thing here: one cold run, timed as it makes the frame.
    cg::FaceFrame ref;
    const TimingOptions once{.warmup = 0, .minRepeats = 1, .maxRepeats = 1};
    Row rr{"hidden", "raycast", p, 0, 0, 0, 0, "pixel_fraction"};
    setTimes(rr, timeRuns([&] { ref = cg::raycastFrame(h.eye, frame); }, once, o.control));
    zr.error = pixelError(z, ref);
    rows.push_back(zr);
    rows.push_back(rr);
}

} // namespace

Rows hiddenStage(const StageOptions& o)
{
    const Costs c = costsOf(o);
    Rows rows;
    for (std::size_t k = 0; k < c.polygons.size() && !o.control.cancelled(); ++k) {
        const int n = c.polygons[k];
        const HiddenScene h = hiddenScene(n);
        lineRows(rows, h, n, c, o);
        if (o.tinySize > 0) {
            frameRows(rows, h, n, o.tinySize, c.raycast256Cap, o);
        } else {
            frameRows(rows, h, n, 256, c.raycast256Cap, o);
            frameRows(rows, h, n, 1024, c.raycast1024Cap, o);
        }
        reportCase(o, k + 1, c.polygons.size());
    }
    return rows;
}

} // namespace lab
