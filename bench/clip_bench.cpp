// Clipping throughput (segments per second), with and without the recorder: the same
// clipSegment, so the difference is what the stepped walk costs.
#include "algorithms/clip.hpp"
#include "clip_segments.hpp"

#include <benchmark/benchmark.h>

namespace {

using bench::kClipWindow;
using bench::randomSegments;

void BM_ClipSilent(benchmark::State& state)
{
    const auto segs = randomSegments(4096);
    for (auto _ : state)
        for (const auto& [a, b] : segs) benchmark::DoNotOptimize(cg::clipSegment(a, b, kClipWindow));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(segs.size()));
}
BENCHMARK(BM_ClipSilent);

void BM_ClipTraced(benchmark::State& state)
{
    const auto segs = randomSegments(4096);
    for (auto _ : state) {
        cg::Recorder rec;
        int i = 0;
        for (const auto& [a, b] : segs) benchmark::DoNotOptimize(cg::clipSegment(a, b, kClipWindow, &rec, i++));
        benchmark::DoNotOptimize(rec.steps().size());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(segs.size()));
}
BENCHMARK(BM_ClipTraced);

} // namespace

BENCHMARK_MAIN();
