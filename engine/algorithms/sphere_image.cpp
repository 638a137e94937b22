#include "algorithms/sphere_image.hpp"

#include "transforms/transform3d.hpp"

#include <cmath>

namespace cg {

std::optional<Vec3> rayMeetsSphere(Vec2 screen, double d, Vec3 centre, double radius)
{
    // |t·u − c|² = ρ² with u = (x, y, d): a t² − 2 b t + e = 0, the nearer root in front of the eye.
    const Vec3 u{screen.x, screen.y, d};
    const double a = dot(u, u), b = dot(u, centre), e = dot(centre, centre) - radius * radius;
    const double disc = b * b - a * e;
    if (disc < 0) return std::nullopt;
    // The nearer root written without cancellation: t = e / (b + √disc) when b > 0.
    const double root = std::sqrt(disc);
    const double t = b > 0 ? e / (b + root) : (b - root) / a;
    if (t <= 0) return std::nullopt;
    return t * u;
}

SphereImage SphereImage::blank(std::size_t n)
{
    return {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
            std::vector<bool>(n, false)};
}

void SphereImage::set(std::size_t i, const ShadingTerms& t)
{
    ambient[i] = t.ambient;
    diffuse[i] = t.diffuse;
    specular[i] = t.specular;
    total[i] = t.total;
    covered[i] = true;
}

void visitExactSphere(const ViewingTransform& view, Vec3 light, const FrameSpec& frame, const PixelVisit& visit)
{
    // In eye space: the sphere's centre, the light, and the eye at the origin.
    const Vec3 centre = apply(Vec3{0, 0, 0}, view.T), lightEye = apply(light, view.T);
    Vec3 point; // the pixel's, set before each visit: one shader for every pixel, none made per pixel
    const PixelShader shadeWith = [&](const LightCoefficients& c) {
        return shade(point, point - centre, lightEye, {0, 0, 0}, c);
    };
    for (int row = 0; row < frame.height; ++row)
        for (int col = 0; col < frame.width; ++col) {
            const auto p = rayMeetsSphere(frame.pixelCentre(col, row), frame.d, centre, 1);
            if (!p) continue;
            point = *p;
            visit(static_cast<std::size_t>(row) * static_cast<std::size_t>(frame.width) + static_cast<std::size_t>(col),
                  shadeWith);
        }
}

SphereImage exactSphereImage(const ViewingTransform& view, Vec3 light, const LightCoefficients& c,
                             const FrameSpec& frame)
{
    SphereImage im = SphereImage::blank(static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height));
    visitExactSphere(view, light, frame, [&](std::size_t i, const PixelShader& shadeWith) { im.set(i, shadeWith(c)); });
    return im;
}

} // namespace cg
