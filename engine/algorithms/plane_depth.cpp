#include "algorithms/plane_depth.hpp"

#include <cmath>

namespace cg {

Plane planeOf(const Face& face)
{
    const Vec3 n = firstEdges(face.vertices).n, p = face.vertices[0];
    return {n.x, n.y, n.z, -(n.x * p.x + n.y * p.y + n.z * p.z)};
}

std::optional<double> depthAt(const Plane& p, double X, double Y)
{
    if (std::abs(p.C) <= 1e-12 * std::hypot(p.A, p.B, p.C)) return std::nullopt;
    return -(p.A * X + p.B * Y + p.D) / p.C;
}

DepthOrder depthTest(const Face& a, const Face& b, double X, double Y, Recorder* rec, int ia, int ib)
{
    const auto za = depthAt(planeOf(a), X, Y), zb = depthAt(planeOf(b), X, Y);
    const DepthOrder o = !za || !zb  ? DepthOrder::EdgeOn
                         : *za < *zb ? DepthOrder::ANearer
                         : *zb < *za ? DepthOrder::BNearer
                                     : DepthOrder::Same;
    if (rec) {
        Inputs in = {{"a", static_cast<std::int64_t>(ia)}, {"b", static_cast<std::int64_t>(ib)}, {"X", X}, {"Y", Y}};
        if (za) in.push_back({"Za", *za});
        if (zb) in.push_back({"Zb", *zb});
        rec->decision("depth", std::move(in),
                      o == DepthOrder::ANearer   ? "a_nearer"
                      : o == DepthOrder::BNearer ? "b_nearer"
                      : o == DepthOrder::Same    ? "same"
                                                 : "edge_on");
    }
    return o;
}

} // namespace cg
