#include "algorithms/shading.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

Vec3 mirrored(Vec3 l, Vec3 n) { return 2 * dot(l, n) * n - l; }

ShadingTerms shade(Vec3 point, Vec3 normal, Vec3 light, Vec3 eye, const LightCoefficients& c)
{
    ShadingTerms t;
    t.N = unitOrZero(normal);
    t.L = unitOrZero(light - point);
    t.V = unitOrZero(eye - point);
    t.R = mirrored(t.L, t.N);
    t.LdotN = dot(t.L, t.N);
    t.RdotV = dot(t.R, t.V);
    t.r = length(eye - point);
    t.ambient = c.Ia * c.ka;
    // The point source's part, weakened by distance; nothing of it reaches a face lit from behind.
    if (t.LdotN > 0) {
        const double falloff = c.Ip * inverseLinear(t.r, c.k);
        t.diffuse = falloff * c.kd * t.LdotN;
        t.specular = falloff * c.ks * std::pow(std::max(0.0, t.RdotV), c.n);
    }
    t.total = t.ambient + t.diffuse + t.specular;
    return t;
}

double inverseSquare(double r) { return 1 / (r * r); }

double inverseLinear(double r, double k) { return 1 / (r + k); }

} // namespace cg
