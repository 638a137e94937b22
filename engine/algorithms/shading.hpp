// Light (§2.4, figs 2.23, 2.24): the intensity at a point of a surface from an ambient light and
// a point source, I = Ia·ka + Ip·[kd·(L̂·N̂) + ks·(R̂·V̂)^n] / (r + k): ambient, diffuse
// (Lambert's cosine, the same from every viewpoint) and specular (Phong's highlight about the
// mirror direction R̂), the point source's part weakened by 1/(r + k) in place of 1/r², r the
// distance from the viewpoint to the point. One such equation per subtractive channel (cyan,
// magenta, yellow) gives colour; ks does not depend on the surface's colour.
#pragma once

#include "core/geometry.hpp"

namespace cg {

struct LightCoefficients {
    double Ia = 1;   // the ambient light's intensity
    double ka = 0.2; // the surface's ambient reflection, 0 … 1
    double Ip = 10;  // the point source's intensity
    double kd = 0.6; // the surface's diffuse reflection, 0 … 1
    double ks = 0.3; // the specular reflection, 0 … 1, the same for every colour
    double n = 10;   // the highlight's sharpness: larger is shinier, a mirror is n → ∞
    double k = 1;    // the constant of 1/(r + k), so that a near point is not infinitely bright
};

// Everything the intensity at one point is made of, for a step to show.
struct ShadingTerms {
    Vec3 L, N, R, V;          // unit vectors: to the light, the normal, L mirrored about N, to the eye
    double LdotN = 0;         // cos θ, θ the light's angle of incidence; below 0 the point is lit from behind
    double RdotV = 0;         // cos α, α the eye's angle from the mirror direction
    double r = 0;             // the distance from the eye to the point
    double ambient = 0;       // Ia·ka
    double diffuse = 0;       // Ip·kd·max(0, L̂·N̂) / (r + k)
    double specular = 0;      // Ip·ks·max(0, R̂·V̂)^n / (r + k), none when lit from behind
    double total = 0;         // their sum
};

// The unit vector l mirrored about the unit normal n: R = 2(l·n)n − l.
Vec3 mirrored(Vec3 l, Vec3 n);

// The terms at `point` of a surface with `normal` (any length), lit from `light`, seen from `eye`.
// A point the light reaches from behind (L̂·N̂ ≤ 0) gets the ambient term alone.
ShadingTerms shade(Vec3 point, Vec3 normal, Vec3 light, Vec3 eye, const LightCoefficients& c);

// The two laws of distance the thesis compares: 1/r² and its stand-in 1/(r + k).
double inverseSquare(double r);
double inverseLinear(double r, double k);

} // namespace cg
