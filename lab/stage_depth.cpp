// Depth: L07's normalised depth Z′ = α − β/Ze on [K1, K2] (transforms/viewing.hpp's DepthMap),
// stored in single (precision 32) or double (64) precision, for K2/K1 from 10 to 10⁶. Two rows
// per case: `level_span`, the depth one step of the stored Z′ covers at the far plane K2 (the
// worst place: the span grows as Ze²), in depth units; and `pair_order`, the fraction of pairs
// of faces 1e-5 of their depth apart, at depths spread evenly in log over [K1, K2], whose stored
// Z′ does not put the nearer one first. The time is that of mapping every pair.
#include "lab/stages.hpp"
#include "transforms/viewing.hpp"

#include <cmath>
#include <random>

namespace lab {

namespace {

constexpr double kPairGap = 1e-5; // the farther face of a pair is this fraction of its depth behind

// Z′ as a store of type T holds it: α and β rounded to T, the sum worked in T.
template <typename T>
T stored(const cg::DepthMap& m, double Ze)
{
    return static_cast<T>(m.alpha()) - static_cast<T>(m.beta()) / static_cast<T>(Ze);
}

// The depth between the stored Z′ of K2 and the next stored value below it. The way back,
// Ze = β / (α − Z′), is worked in long double: in double the two depths near K2 would round by
// about as much as a double's own step spans.
template <typename T>
double farSpan(const cg::DepthMap& m)
{
    const T z = stored<T>(m, m.K2), below = std::nextafter(z, T(0));
    const long double alpha = m.alpha(), beta = m.beta();
    return static_cast<double>(beta / (alpha - static_cast<long double>(z)) -
                               beta / (alpha - static_cast<long double>(below)));
}

std::vector<double> pairDepths(const cg::DepthMap& m, int count)
{
    std::mt19937 rng(1988);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> near;
    const double far = m.K2 / (1 + kPairGap);
    for (int k = 0; k < count; ++k) near.push_back(m.K1 * std::pow(far / m.K1, u(rng)));
    return near;
}

template <typename T>
double misordered(const cg::DepthMap& m, const std::vector<double>& near)
{
    int wrong = 0;
    for (double z : near) wrong += !(stored<T>(m, z) < stored<T>(m, z * (1 + kPairGap)));
    return static_cast<double>(wrong) / static_cast<double>(near.size());
}

template <typename T>
void rowsFor(Rows& rows, const cg::DepthMap& m, const std::vector<double>& near, const StageOptions& o)
{
    const RowParams p{
        {"K1", m.K1}, {"K2", m.K2}, {"precision", 8 * sizeof(T)}, {"pairs", static_cast<double>(near.size())}};
    Row span{"depth", "level_span", p, 0, 0, 0, farSpan<T>(m), "depth_units"};
    Row order{"depth", "pair_order", p, 0, 0, 0, misordered<T>(m, near), "misordered_fraction"};
    volatile T sink = 0;
    const Timing t = timeRuns(
        [&] {
            for (double z : near) sink = sink + stored<T>(m, z);
        },
        o.timing, o.control);
    setTimes(span, t);
    setTimes(order, t);
    rows.push_back(span);
    rows.push_back(order);
}

} // namespace

Rows depthStage(const StageOptions& o)
{
    const std::vector<double> ratios = o.tinySize > 0 ? std::vector<double>{10}
                                       : o.quick      ? std::vector<double>{10, 1e3, 1e6}
                                                      : std::vector<double>{10, 100, 1e3, 1e4, 1e5, 1e6};
    const int pairs = o.quick || o.tinySize > 0 ? 2000 : 20000;
    Rows rows;
    for (std::size_t k = 0; k < ratios.size() && !o.control.cancelled(); ++k) {
        const cg::DepthMap m{1, ratios[k]};
        const std::vector<double> near = pairDepths(m, pairs);
        rowsFor<float>(rows, m, near, o);
        rowsFor<double>(rows, m, near, o);
        reportCase(o, k + 1, ratios.size());
    }
    return rows;
}

} // namespace lab
