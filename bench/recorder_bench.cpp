// What the recorder costs when it is off (issue 11's figures):
// - a lesson program's silent run (Recorder::silent()) against its algorithms called directly
//   with a null recorder on the same scene: L02 on 1,000 segments, L09 on 30 to 300 quads.
//   Target: the silent run within 5 % of the direct calls.
// - the clipper's silent path (cg::clipSegment, no recorder: clip_loop.hpp's loop inlined)
//   against a plain Cohen–Sutherland written here, on clip_bench's segments, both inlined into
//   the loop, and for scale the plain one through a call. Target: within 1.3×. The setup first
//   checks that the two agree on every segment, and stops the program when they do not.
// Times are the machine's, shared: compare ratios within one run (scripts/figures.sh makes one).
#include "algorithms/backface.hpp"
#include "algorithms/clip.hpp"
#include "algorithms/hidden_lines.hpp"
#include "algorithms/pair_chain.hpp"
#include "clip_segments.hpp"
#include "lab/random_scene.hpp"
#include "lessons/face_view.hpp"
#include "plain_cohen_sutherland.hpp"
#include "transforms/viewing.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

using Segments = std::vector<std::pair<cg::Vec2, cg::Vec2>>;

// --- The clipper against the plain loop ---

bool near(cg::Vec2 p, cg::Vec2 q) { return std::abs(p.x - q.x) <= 1e-12 && std::abs(p.y - q.y) <= 1e-12; }

// clip_bench's segments, once both clippers have been seen to agree on each of them.
const Segments& checkedSegments()
{
    static const Segments segs = [] {
        Segments s = bench::randomSegments(4096);
        for (std::size_t i = 0; i < s.size(); ++i) {
            const cg::ClipResult e = cg::clipSegment(s[i].first, s[i].second, bench::kClipWindow);
            const bench::PlainClip p = bench::plainCohenSutherland(s[i].first, s[i].second, bench::kClipWindow);
            if (e.visible != p.visible || (e.visible && !(near(e.a, p.a) && near(e.b, p.b)))) {
                std::fprintf(stderr, "recorder_bench: the plain Cohen-Sutherland differs on segment %zu\n", i);
                std::abort();
            }
        }
        return s;
    }();
    return segs;
}

// Every checked segment through `clip`, counted as items.
template <class Clip>
void clipEach(benchmark::State& state, Clip clip)
{
    const Segments& segs = checkedSegments();
    for (auto _ : state)
        for (const auto& [a, b] : segs) benchmark::DoNotOptimize(clip(a, b));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(segs.size()));
}

void BM_ClipSilentPath(benchmark::State& state)
{
    clipEach(state, [](cg::Vec2 a, cg::Vec2 b) { return cg::clipSegment(a, b, bench::kClipWindow); });
}
BENCHMARK(BM_ClipSilentPath);

void BM_ClipPlainCohenSutherland(benchmark::State& state)
{
    clipEach(state, [](cg::Vec2 a, cg::Vec2 b) { return bench::plainCohenSutherland(a, b, bench::kClipWindow); });
}
BENCHMARK(BM_ClipPlainCohenSutherland);

// For scale, the plain loop through a call it cannot be inlined into: what the engine's silent
// clipSegment cost when it lived in the library (built without link-time optimisation).
[[gnu::noinline]] bench::PlainClip plainCalled(cg::Vec2 a, cg::Vec2 b, const cg::Rect& w)
{
    return bench::plainCohenSutherland(a, b, w);
}

void BM_ClipPlainCalled(benchmark::State& state)
{
    clipEach(state, [](cg::Vec2 a, cg::Vec2 b) { return plainCalled(a, b, bench::kClipWindow); });
}
BENCHMARK(BM_ClipPlainCalled);

// --- L02: the lesson's silent run against clipSegment over its segments ---

// As many segments as a scene file may hold (SceneLimits): where the loop outweighs the rest.
cg::ClipScene manySegments()
{
    cg::ClipScene sc{bench::kClipWindow, {}};
    for (const auto& [a, b] : bench::randomSegments(1000)) sc.segments.push_back({a, b});
    return sc;
}

void BM_L02SilentRun(benchmark::State& state)
{
    const cg::LessonProgram& l02 = *cg::findLessonProgram("L02");
    const cg::Scene scene = manySegments();
    const cg::Params params = l02.defaults();
    for (auto _ : state) {
        cg::Recorder rec = cg::Recorder::silent();
        l02.run(params, scene, rec);
        benchmark::DoNotOptimize(rec.answers().size());
    }
}
BENCHMARK(BM_L02SilentRun);

void BM_L02Direct(benchmark::State& state)
{
    const cg::ClipScene sc = manySegments();
    for (auto _ : state) {
        int i = 0;
        for (const auto& s : sc.segments) benchmark::DoNotOptimize(cg::clipSegment(s.a, s.b, sc.window, nullptr, i++));
    }
}
BENCHMARK(BM_L02Direct);

// --- L09: the lesson's silent run against its chain called directly ---

cg::Params l09Params()
{
    const cg::Viewer eye = lab::sceneEye(); // the eye random_scene's quads are made for
    cg::Params p = cg::findLessonProgram("L09")->defaults();
    p["theta"] = eye.theta, p["phi"] = eye.phi, p["D"] = eye.D, p["d"] = eye.d, p["S"] = eye.S;
    return p;
}

// What L09's run computes, with nothing recorded: the faces seen, the back faces, the pair
// chain on every pair of front faces, the hidden lines.
std::size_t l09Direct(const cg::PolygonScene& scene, const cg::Viewer& eye)
{
    const cg::SeenScene seen = cg::seeScene(scene, eye);
    const cg::EyeFrame f = cg::eyeFrame(seen.v);
    std::vector<int> front;
    std::vector<cg::Face> onScreen;
    for (std::size_t i = 0; i < scene.polygons.size(); ++i) {
        onScreen.push_back(seen.faces[i].onScreen);
        if (cg::backfaceTest(scene.polygons[i], f.at).side == cg::FaceSide::Front && seen.faces[i].screen.size() >= 3)
            front.push_back(static_cast<int>(i));
    }
    std::vector<cg::ScreenFace> screen;
    for (const cg::Face& face : onScreen)
        screen.push_back(face.vertices.size() >= 3 ? cg::screenFaceOf(face) : cg::ScreenFace{});
    int overlapping = 0;
    for (std::size_t i = 0; i < front.size(); ++i)
        for (std::size_t j = i + 1; j < front.size(); ++j)
            overlapping += cg::pairChain(screen[static_cast<std::size_t>(front[i])],
                                         screen[static_cast<std::size_t>(front[j])], nullptr, front[i], front[j])
                               .overlaps();
    benchmark::DoNotOptimize(overlapping);
    return cg::hiddenLines(onScreen, front).size();
}

void BM_L09SilentRun(benchmark::State& state)
{
    const cg::LessonProgram& l09 = *cg::findLessonProgram("L09");
    const cg::Scene scene = lab::randomQuads(static_cast<int>(state.range(0)));
    const cg::Params params = l09Params();
    for (auto _ : state) {
        cg::Recorder rec = cg::Recorder::silent();
        l09.run(params, scene, rec);
        benchmark::DoNotOptimize(rec.answers().size());
    }
}
BENCHMARK(BM_L09SilentRun)->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);

void BM_L09Direct(benchmark::State& state)
{
    const cg::PolygonScene scene = lab::randomQuads(static_cast<int>(state.range(0)));
    const cg::Viewer eye = cg::viewerOf(l09Params());
    for (auto _ : state) benchmark::DoNotOptimize(l09Direct(scene, eye));
}
BENCHMARK(BM_L09Direct)->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);

// For scale: the same run traced, every pair's steps kept, as the window runs it.
void BM_L09TracedRun(benchmark::State& state)
{
    const cg::LessonProgram& l09 = *cg::findLessonProgram("L09");
    const cg::Scene scene = lab::randomQuads(static_cast<int>(state.range(0)));
    const cg::Params params = l09Params();
    for (auto _ : state) {
        cg::Recorder rec;
        l09.run(params, scene, rec);
        benchmark::DoNotOptimize(rec.steps().size());
    }
}
BENCHMARK(BM_L09TracedRun)->Arg(30)->Arg(100)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
