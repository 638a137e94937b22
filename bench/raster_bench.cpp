// The raster figure: the thesis's 600-facet sphere through the engine's z-buffer at 256²
// and 1024², every facet and with the back faces culled first. When OSMesa is found the same
// binary also times Mesa drawing the same faces (osmesa_bench.cpp), so that the ratio comes from
// one run: build/bench/raster_bench --benchmark_repetitions=9 --benchmark_enable_random_interleaving
#include "sphere_scene.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>

namespace {

// Arguments: the frame's side, and 1 to cull the back faces.
void BM_SphereZBuffer(benchmark::State& state)
{
    const auto faces = bench::sphereEyeFaces(state.range(1) != 0);
    const cg::FrameSpec frame = bench::sphereFrame(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        const cg::FaceFrame f = cg::zbufferFrame(faces, frame);
        benchmark::DoNotOptimize(f.data());
    }
    // Counted once, outside the timed frames.
    const cg::FaceFrame f = cg::zbufferFrame(faces, frame);
    state.counters["faces"] = static_cast<double>(faces.size());
    state.counters["covered"] = static_cast<double>(std::count_if(f.begin(), f.end(), [](int i) { return i >= 0; }));
}
BENCHMARK(BM_SphereZBuffer)
    ->ArgNames({"size", "culled"})
    ->ArgsProduct({{256, 1024}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
