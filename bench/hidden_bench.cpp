// L09's screen-space tests at scale, recorder off: the pair chain over every pair of faces, and
// the hidden lines of every edge, on seeded scenes of n small random quads.
#include "algorithms/hidden_lines.hpp"
#include "algorithms/pair_chain.hpp"

#include <benchmark/benchmark.h>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace {

// n rotated rectangles in the unit square, sides about √(2/n) so that the scene covers each
// point about twice whatever n; Z′ from a gently tilted plane each, 0.2 … 0.8 at the centre.
std::vector<cg::Face> quads(int n)
{
    std::mt19937 rng(1988);
    std::uniform_real_distribution<double> u(0, 1);
    const double side = std::sqrt(2.0 / n), pi = std::acos(-1.0);
    std::vector<cg::Face> faces;
    for (int i = 0; i < n; ++i) {
        const double cx = u(rng), cy = u(rng), w = side * (0.5 + u(rng)), h = side * (0.5 + u(rng));
        const double a = 2 * pi * u(rng), c = std::cos(a), s = std::sin(a);
        const double z0 = 0.2 + 0.6 * u(rng), gx = (u(rng) - 0.5) / side * 0.1, gy = (u(rng) - 0.5) / side * 0.1;
        cg::Face f;
        for (auto [dx, dy] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
            const double x = cx + c * dx * w - s * dy * h, y = cy + s * dx * w + c * dy * h;
            f.vertices.push_back({x, y, z0 + gx * (x - cx) + gy * (y - cy)});
        }
        faces.push_back(std::move(f));
    }
    return faces;
}

void BM_PairChainAllPairs(benchmark::State& state)
{
    const auto faces = quads(static_cast<int>(state.range(0)));
    const auto screen = cg::screenFacesOf(faces);
    std::int64_t overlapping = 0;
    for (auto _ : state) {
        overlapping = 0;
        for (std::size_t i = 0; i < screen.size(); ++i)
            for (std::size_t j = i + 1; j < screen.size(); ++j) overlapping += cg::pairChain(screen[i], screen[j]).overlaps();
        benchmark::DoNotOptimize(overlapping);
    }
    const auto n = static_cast<std::int64_t>(faces.size());
    state.SetItemsProcessed(state.iterations() * n * (n - 1) / 2); // pairs
    state.counters["overlapping"] = static_cast<double>(overlapping);
}
BENCHMARK(BM_PairChainAllPairs)->Arg(10)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);

void BM_HiddenLines(benchmark::State& state)
{
    const auto faces = quads(static_cast<int>(state.range(0)));
    std::vector<int> front(faces.size());
    std::iota(front.begin(), front.end(), 0);
    std::size_t pieces = 0;
    for (auto _ : state) {
        pieces = 0;
        for (const auto& e : cg::hiddenLines(faces, front)) pieces += e.pieces.size();
        benchmark::DoNotOptimize(pieces);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(4 * faces.size())); // edges
    state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_HiddenLines)->Arg(10)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
