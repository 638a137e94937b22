#include "algorithms/near_cut.hpp"

namespace cg {

NearCutFace cutAtNearPlane(std::span<const Vec3> v, double near)
{
    NearCutFace out;
    std::size_t kept = 0;
    // A vertex on the plane is also where its edges cross it: keep it once.
    auto add = [&out](Vec3 p) {
        if (out.vertices.empty() || !(out.vertices.back() == p)) out.vertices.push_back(p);
    };
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3 a = v[i], b = v[(i + 1) % v.size()];
        const bool aIn = a.z >= near, bIn = b.z >= near;
        if (aIn) {
            add(a);
            ++kept;
        }
        // An edge that crosses the plane gets a vertex where it does: exactly on it.
        if (aIn != bIn) {
            Vec3 c = lerp(a, b, (near - a.z) / (b.z - a.z));
            c.z = near;
            add(c);
        }
    }
    if (out.vertices.size() > 1 && out.vertices.front() == out.vertices.back()) out.vertices.pop_back();
    if (kept == v.size())
        out.outcome = NearCut::Whole;
    else if (kept == 0 || out.vertices.size() < 3)
        out.outcome = NearCut::Behind, out.vertices.clear();
    else
        out.outcome = NearCut::Cut;
    return out;
}

} // namespace cg
