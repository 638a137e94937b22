// Small fixed-size matrices under the thesis's convention: a point is a row vector and is
// transformed as p' = p · M, so a chain p · T1 · T2 applies T1 first and translation sits in
// the bottom row.
#pragma once

#include "core/geometry.hpp"

#include <array>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace cg {

// An N×N matrix stored row by row.
template <int N>
struct Mat {
    std::array<double, N * N> m{};

    static constexpr int size = N;
    static Mat identity()
    {
        Mat r;
        for (int i = 0; i < N; ++i) r(i, i) = 1;
        return r;
    }
    double& operator()(int row, int col) { return m[static_cast<std::size_t>(row * N + col)]; }
    double operator()(int row, int col) const { return m[static_cast<std::size_t>(row * N + col)]; }
    friend bool operator==(const Mat&, const Mat&) = default;
};

template <int N>
Mat<N> operator*(const Mat<N>& a, const Mat<N>& b)
{
    Mat<N> r;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
            double s = 0;
            for (int k = 0; k < N; ++k) s += a(i, k) * b(k, j);
            r(i, j) = s;
        }
    return r;
}

using Mat2 = Mat<2>;
using Mat3 = Mat<3>;
using Mat4 = Mat<4>;

// [x y] · M for a 2×2 matrix (§2.1.1).
inline Vec2 apply(Vec2 p, const Mat2& M) { return {p.x * M(0, 0) + p.y * M(1, 0), p.x * M(0, 1) + p.y * M(1, 1)}; }

// [x y 1] · M, then back from (x, y, H) to (x/H, y/H) (§2.1.2). Affine M keep H = 1.
inline Vec2 apply(Vec2 p, const Mat3& M)
{
    const double x = p.x * M(0, 0) + p.y * M(1, 0) + M(2, 0);
    const double y = p.x * M(0, 1) + p.y * M(1, 1) + M(2, 1);
    const double h = p.x * M(0, 2) + p.y * M(1, 2) + M(2, 2);
    return {x / h, y / h};
}

template <class M>
std::vector<Vec2> applyAll(std::span<const Vec2> pts, const M& mat)
{
    std::vector<Vec2> out;
    out.reserve(pts.size());
    for (Vec2 p : pts) out.push_back(apply(p, mat));
    return out;
}

// A matrix's symbolic form, row by row, as the thesis prints it ("cos θ", "−L").
using Symbolic = std::vector<std::string>;

// A symbolic form written as its rows, so that the source reads like the matrix.
inline Symbolic byRows(std::initializer_list<std::vector<std::string>> rows)
{
    Symbolic out;
    for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
    return out;
}

} // namespace cg
