// Containment: the thesis's angle sum and half planes on points nearing the boundary of a convex
// polygon (a regular hexagon of radius 1, turned and moved off the origin so that no coordinate
// is round): points at `distance` inside or outside the middle of an edge (near_vertex 0), or
// at `distance` from a vertex, inside or outside it (near_vertex 1). The exact side comes from
// exact_reference on the point as stored; a method misclassifies when its answer is not that
// side (on_edge or on_vertex for a point off the boundary, or inside or outside for one on it). The error is the
// fraction misclassified. The time is that of all the cases of one distance.
#include "algorithms/containment.hpp"
#include "lab/distances.hpp"
#include "lab/exact_reference.hpp"
#include "lab/stages.hpp"

#include <cmath>
#include <random>

namespace lab {

namespace {

std::vector<cg::Vec2> hexagon()
{
    const double pi = std::acos(-1.0);
    std::vector<cg::Vec2> v;
    for (int k = 0; k < 6; ++k) {
        const double a = 0.3 + k * pi / 3;
        v.push_back({0.37 + std::cos(a), -0.21 + std::sin(a)});
    }
    return v;
}

struct Case {
    cg::Vec2 p;
    Side side;
};

// `count` points at `distance` from a random edge's middle part or a random vertex, half of
// them inside (at distance 0, on the boundary but for the rounding of the point).
std::vector<Case> casesAt(const std::vector<cg::Vec2>& poly, double distance, bool nearVertex, int count)
{
    std::mt19937 rng(1988);
    std::uniform_int_distribution<std::size_t> which(0, poly.size() - 1);
    std::uniform_real_distribution<double> u(0.2, 0.8);
    std::vector<Case> out;
    for (int k = 0; k < count; ++k) {
        const std::size_t i = which(rng);
        const cg::Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const double sign = k % 2 ? 1 : -1; // inside, outside in turn
        cg::Vec2 p;
        if (nearVertex) {
            // From vertex b towards the centre (inside) or away from it (outside).
            const cg::Vec2 c{0.37, -0.21}, dir{c.x - b.x, c.y - b.y};
            const double len = std::hypot(dir.x, dir.y);
            p = {b.x + sign * distance * dir.x / len, b.y + sign * distance * dir.y / len};
        } else {
            const double t = u(rng), len = std::hypot(b.x - a.x, b.y - a.y);
            const cg::Vec2 inward{-(b.y - a.y) / len, (b.x - a.x) / len}; // left of a counter-clockwise edge
            p = {a.x + t * (b.x - a.x) + sign * distance * inward.x,
                 a.y + t * (b.y - a.y) + sign * distance * inward.y};
        }
        out.push_back({p, exactSide(poly, p)});
    }
    return out;
}

using Test = cg::ContainmentTest (*)(std::span<const cg::Vec2>, cg::Vec2, cg::Recorder*, cg::Inputs);

double misclassified(Test test, const std::vector<cg::Vec2>& poly, const std::vector<Case>& cases)
{
    int wrong = 0;
    for (const Case& c : cases) {
        const cg::Containment got = test(poly, c.p, nullptr, {}).outcome;
        const bool right = c.side == Side::Inside ? got == cg::Containment::Inside
                           : c.side == Side::Outside
                               ? got == cg::Containment::Outside
                               : got == cg::Containment::OnEdge || got == cg::Containment::OnVertex;
        wrong += !right;
    }
    return cases.empty() ? 0 : static_cast<double>(wrong) / static_cast<double>(cases.size());
}

} // namespace

Rows containmentStage(const StageOptions& o)
{
    const std::vector<cg::Vec2> poly = hexagon();
    const std::vector<double> distances = o.tinySize > 0 ? std::vector<double>{1e-3} : failureDistances(o.quick);
    const int count = o.quick || o.tinySize > 0 ? 200 : 1000;
    Rows rows;
    for (std::size_t k = 0; k < distances.size() && !o.control.cancelled(); ++k) {
        for (bool nearVertex : {false, true}) {
            const std::vector<Case> cases = casesAt(poly, distances[k], nearVertex, count);
            for (const auto& method : {std::pair<const char*, Test>{"angle_sum", cg::containsByAngleSum},
                                       {"halfplane", cg::containsByHalfPlanes}}) {
                // Plain names, not a structured binding: clang before 16 cannot capture those in a lambda.
                const char* id = method.first;
                const Test test = method.second;
                Row r{"containment",
                      id,
                      {{"distance", distances[k]},
                       {"near_vertex", nearVertex},
                       {"cases", static_cast<double>(cases.size())}},
                      0,
                      0,
                      0,
                      misclassified(test, poly, cases),
                      "misclassified_fraction"};
                volatile int sink = 0;
                setTimes(r, timeRuns(
                                [&] {
                                    for (const Case& c : cases)
                                        sink = sink + static_cast<int>(test(poly, c.p, nullptr, {}).outcome);
                                },
                                o.timing, o.control));
                rows.push_back(r);
            }
        }
        reportCase(o, k + 1, distances.size());
    }
    return rows;
}

} // namespace lab
