// Fig 3.1, the nest: each square's corners lie on the previous square's edges at fraction μ.
#include "algorithms/nest_square.hpp"

#include "core/angles.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace cg {

TEST(NestSquare, HalfwayTurnsTheSquareBy45Degrees)
{
    // μ = ½ about the origin: α = 45°, s = √½, and the new corners are the edge midpoints.
    const Square first = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
    const auto squares = nestSquares(first, nestMatrix({0, 0}, 0.5), 1);
    ASSERT_EQ(squares.size(), 2u);
    const Square want = {{{0, -1}, {1, 0}, {0, 1}, {-1, 0}}};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(squares[1][i].x, want[i].x, 1e-15);
        EXPECT_NEAR(squares[1][i].y, want[i].y, 1e-15);
    }
}

TEST(NestSquare, RecordsAlphaScaleAndTheFactorsOfN)
{
    Recorder rec;
    rec.beginStep("nest");
    const Mat3 N = nestMatrix({1, 1}, 0.25, &rec);
    const auto& records = rec.steps().at(0).records;
    ASSERT_EQ(records.size(), 7u); // α, s, T1…T4, N
    EXPECT_NEAR(std::get<ScalarRecord>(records[0]).value, degrees(std::atan(0.25 / 0.75)), 1e-12);
    EXPECT_NEAR(std::get<ScalarRecord>(records[1]).value, std::sqrt(0.0625 + 0.5625), 1e-15);
    // N is the product of the four factors recorded before it.
    Mat3 product = Mat3::identity();
    for (int i = 2; i < 6; ++i) {
        const auto& m = std::get<MatrixRecord>(records[static_cast<std::size_t>(i)]);
        Mat3 f;
        std::copy(m.values.begin(), m.values.end(), f.m.begin());
        product = product * f;
    }
    const auto& n = std::get<MatrixRecord>(records[6]);
    EXPECT_EQ(n.name, "N");
    EXPECT_EQ(n.factors, (std::vector<std::string>{"T1", "T2", "T3", "T4"}));
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(n.values[i], product.m[i], 1e-14);
    // The traced run and the silent one compute the same matrix.
    EXPECT_EQ(N, nestMatrix({1, 1}, 0.25));
}

TEST(NestSquare, EveryCornerLiesOnThePreviousEdgeAtFractionMu)
{
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(-5, 5), m(0.01, 0.99), half(0.5, 6);
    for (int trial = 0; trial < 200; ++trial) {
        const Vec2 c{u(rng), u(rng)};
        const double h = half(rng), mu = m(rng), turn = u(rng);
        // A square about c, turned by an arbitrary angle: corners c + h·(±1 rotated).
        Square first;
        for (int i = 0; i < 4; ++i) {
            const double a = turn + (i * 90 + 225) * 3.14159265358979323846 / 180;
            first[static_cast<std::size_t>(i)] = {c.x + h * std::sqrt(2.0) * std::cos(a),
                                                  c.y + h * std::sqrt(2.0) * std::sin(a)};
        }
        const auto squares = nestSquares(first, nestMatrix(c, mu), 12);
        ASSERT_EQ(squares.size(), 13u);
        const double tol = 1e-9 * h;
        for (std::size_t k = 1; k < squares.size(); ++k)
            for (std::size_t i = 0; i < 4; ++i) {
                const Vec2 want = lerp(squares[k - 1][i], squares[k - 1][(i + 1) % 4], mu);
                ASSERT_NEAR(squares[k][i].x, want.x, tol) << "trial " << trial << " square " << k;
                ASSERT_NEAR(squares[k][i].y, want.y, tol) << "trial " << trial << " square " << k;
            }
        // Size after k steps is s^k with s = √(μ² + (1 − μ)²).
        const double s = std::sqrt(mu * mu + (1 - mu) * (1 - mu));
        const auto side = [](const Square& q) { return std::hypot(q[1].x - q[0].x, q[1].y - q[0].y); };
        EXPECT_NEAR(side(squares[12]) / side(squares[0]), std::pow(s, 12), 1e-9);
    }
}

} // namespace cg
