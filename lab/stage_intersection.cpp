// Intersection: the thesis's two forms of where two edges cross, on edges turning vertical. Each
// case is an edge from (x0, −1) to (x0 + distance, 1) against a long edge across it, both chosen
// at random so that they cross well inside both; as `distance` shrinks to 0 the first edge's
// slope 2/distance grows without bound. A case fails when the outcome is not `cross` or the
// point is farther than 1e-9 from the exact crossing (exact_reference); the error is the
// fraction of cases that fail. The time is that of all the cases of one distance.
#include "algorithms/edge_intersection.hpp"
#include "lab/distances.hpp"
#include "lab/exact_reference.hpp"
#include "lab/stages.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace lab {

namespace {

constexpr double kPointTolerance = 1e-9;

struct Case {
    cg::Vec2 p1, p2, q1, q2, exact;
};

std::vector<Case> casesAt(double distance, int count)
{
    std::mt19937 rng(1988);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::vector<Case> out;
    while (static_cast<int>(out.size()) < count) {
        const double x0 = u(rng);
        Case c{{x0, -1}, {x0 + distance, 1}, {-2, u(rng)}, {2, u(rng)}, {}};
        if (const auto at = exactCrossing(c.p1, c.p2, c.q1, c.q2)) {
            c.exact = *at;
            out.push_back(c);
        }
    }
    return out;
}

using Form = cg::EdgeIntersection (*)(cg::Vec2, cg::Vec2, cg::Vec2, cg::Vec2, cg::Recorder*, cg::Inputs);

double failures(Form form, const std::vector<Case>& cases, double* meanError)
{
    int failed = 0, measured = 0;
    double sum = 0;
    for (const Case& c : cases) {
        const cg::EdgeIntersection got = form(c.p1, c.p2, c.q1, c.q2, nullptr, {});
        const double off = std::hypot(got.at.x - c.exact.x, got.at.y - c.exact.y);
        const bool crossed = got.outcome == cg::EdgeCrossing::Cross && std::isfinite(off);
        if (crossed) sum += off, ++measured;
        failed += !crossed || off > kPointTolerance;
    }
    *meanError = measured ? sum / measured : std::numeric_limits<double>::quiet_NaN();
    return static_cast<double>(failed) / static_cast<double>(cases.size());
}

} // namespace

Rows intersectionStage(const StageOptions& o)
{
    const std::vector<double> distances = o.tinySize > 0 ? std::vector<double>{1e-3} : failureDistances(o.quick);
    const int count = o.quick || o.tinySize > 0 ? 200 : 1000;
    Rows rows;
    for (std::size_t k = 0; k < distances.size() && !o.control.cancelled(); ++k) {
        const std::vector<Case> cases = casesAt(distances[k], count);
        for (const auto& method : {std::pair<const char*, Form>{"determinant", cg::intersectByDeterminant},
                                   {"slope", cg::intersectBySlope}}) {
            // Plain names, not a structured binding: clang before 16 cannot capture those in a lambda.
            const char* id = method.first;
            const Form form = method.second;
            double mean = 0;
            Row r{"intersection",
                  id,
                  {{"distance", distances[k]}, {"cases", count}},
                  0,
                  0,
                  0,
                  failures(form, cases, &mean),
                  "failed_fraction"};
            r.params["mean_position_error"] = mean;
            // The forms alone over every case, the comparison with the reference left out.
            volatile double sink = 0;
            setTimes(r, timeRuns(
                            [&] {
                                for (const Case& c : cases)
                                    sink = sink + form(c.p1, c.p2, c.q1, c.q2, nullptr, {}).at.x;
                            },
                            o.timing, o.control));
            rows.push_back(r);
        }
        reportCase(o, k + 1, distances.size());
    }
    return rows;
}

} // namespace lab
