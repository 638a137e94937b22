// Clipping throughput (segments per second), with and without the recorder: the same
// clipSegment, so the difference is what the stepped walk costs.
#include "algorithms/clip.hpp"

#include <benchmark/benchmark.h>
#include <random>
#include <vector>

namespace {

const cg::Rect kWindow{2, 2, 10, 8};

// A fixed mix: about a third inside, a third rejected outright, a third needing cuts.
std::vector<std::pair<cg::Vec2, cg::Vec2>> segments(std::size_t n)
{
    std::mt19937 rng(1988);
    std::uniform_real_distribution<double> u(-6, 18);
    std::vector<std::pair<cg::Vec2, cg::Vec2>> out(n);
    for (auto& s : out) s = {{u(rng), u(rng)}, {u(rng), u(rng)}};
    return out;
}

void BM_ClipSilent(benchmark::State& state)
{
    const auto segs = segments(4096);
    for (auto _ : state)
        for (const auto& [a, b] : segs) benchmark::DoNotOptimize(cg::clipSegment(a, b, kWindow));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(segs.size()));
}
BENCHMARK(BM_ClipSilent);

void BM_ClipTraced(benchmark::State& state)
{
    const auto segs = segments(4096);
    for (auto _ : state) {
        cg::Recorder rec;
        int i = 0;
        for (const auto& [a, b] : segs) benchmark::DoNotOptimize(cg::clipSegment(a, b, kWindow, &rec, i++));
        benchmark::DoNotOptimize(rec.steps().size());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(segs.size()));
}
BENCHMARK(BM_ClipTraced);

} // namespace

BENCHMARK_MAIN();
