#include "algorithms/sphere_shading.hpp"

#include "transforms/transform3d.hpp"

#include <cmath>

namespace cg {

namespace {

Vec3 unit(Vec3 v) { return (1 / length(v)) * v; }

// Where the ray through the screen point meets the plane of a facet (eye coordinates).
Vec3 onFacetPlane(const Face& f, Vec2 s, double d)
{
    const Vec3 n = newellNormal(f.vertices), u{s.x, s.y, d};
    return (dot(n, f.vertices[0]) / dot(n, u)) * u;
}

// Weights of p on the facet's corners that reproduce it: the triangle of the fan from corner 0
// that holds it, by areas (p on the facet's plane).
std::vector<double> cornerWeights(const Face& f, Vec3 p)
{
    const std::vector<Vec3>& v = f.vertices;
    const Vec3 n = newellNormal(v);
    std::vector<double> w(v.size(), 0.0);
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
        const double area = dot(cross(v[k] - v[0], v[k + 1] - v[0]), n);
        const double w1 = dot(cross(p - v[0], v[k + 1] - v[0]), n) / area;
        const double w2 = dot(cross(v[k] - v[0], p - v[0]), n) / area;
        // The triangle that holds p (a hair of rounding allowed), or the last one tried.
        if ((w1 >= -1e-9 && w2 >= -1e-9 && w1 + w2 <= 1 + 1e-9) || k + 2 == v.size()) {
            w[0] = 1 - w1 - w2;
            w[k] = w1;
            w[k + 1] = w2;
            break;
        }
    }
    return w;
}

Vec3 centreOf(const std::vector<Vec3>& v)
{
    Vec3 c;
    for (const Vec3& p : v) c = c + (1.0 / static_cast<double>(v.size())) * p;
    return c;
}

struct Scene {
    std::vector<Face> eye;       // the facets in eye coordinates
    std::vector<Vec3> normal1;   // the radius through endpoint 1, eye space
    Vec3 centre, light;          // the sphere's centre and the light, eye space
};

Scene toEye(const SphereMesh& mesh, const ViewingTransform& view, Vec3 light)
{
    Scene s;
    s.centre = apply(Vec3{0, 0, 0}, view.T);
    s.light = apply(light, view.T);
    for (std::size_t i = 0; i < mesh.facets.size(); ++i) {
        s.eye.push_back({applyAll(mesh.facets[i].vertices, view.T), mesh.facets[i].rgb});
        s.normal1.push_back(apply(mesh.endpoint1[i], view.T) - s.centre);
    }
    return s;
}

// The terms at pixel point p of facet f, the one way asked.
ShadingTerms shadeAt(const Scene& s, std::size_t f, Vec3 p, SphereShading how, const LightCoefficients& c)
{
    const Face& face = s.eye[f];
    const Vec3 eye{0, 0, 0};
    switch (how) {
    case SphereShading::FlatEndpoint1: return shade(centreOf(face.vertices), s.normal1[f], s.light, eye, c);
    case SphereShading::FlatCentre: {
        // The facet's own normal, outward: eye space is mirrored (T4), so the vertices' turn is not.
        const Vec3 mid = centreOf(face.vertices), n = newellNormal(face.vertices);
        return shade(mid, dot(n, mid - s.centre) < 0 ? -n : n, s.light, eye, c);
    }
    case SphereShading::PerPixel: {
        const std::vector<double> w = cornerWeights(face, p);
        Vec3 n;
        for (std::size_t k = 0; k < w.size(); ++k) n = n + w[k] * unit(face.vertices[k] - s.centre);
        return shade(p, n, s.light, eye, c);
    }
    case SphereShading::Gouraud: break;
    }
    // Gouraud: each corner shaded with the sphere's normal there, the terms blended by the weights.
    const std::vector<double> w = cornerWeights(face, p);
    ShadingTerms t;
    for (std::size_t k = 0; k < w.size(); ++k) {
        const Vec3 v = face.vertices[k];
        const ShadingTerms at = shade(v, v - s.centre, s.light, eye, c);
        t.ambient += w[k] * at.ambient;
        t.diffuse += w[k] * at.diffuse;
        t.specular += w[k] * at.specular;
    }
    t.total = t.ambient + t.diffuse + t.specular;
    return t;
}

} // namespace

void visitShadedSphere(const SphereMesh& mesh, SphereShading how, const ViewingTransform& view, Vec3 light,
                       const FrameSpec& frame, const PixelVisit& visit)
{
    const Scene s = toEye(mesh, view, light);
    const FaceFrame faces = zbufferFrame(s.eye, frame);
    std::size_t facet = 0; // the pixel's facet and point, set before each visit
    Vec3 point;
    const PixelShader shadeWith = [&](const LightCoefficients& c) { return shadeAt(s, facet, point, how, c); };
    for (int row = 0; row < frame.height; ++row)
        for (int col = 0; col < frame.width; ++col) {
            const std::size_t i = static_cast<std::size_t>(row * frame.width + col);
            if (faces[i] < 0) continue;
            facet = static_cast<std::size_t>(faces[i]);
            point = onFacetPlane(s.eye[facet], frame.pixelCentre(col, row), frame.d);
            visit(i, shadeWith);
        }
}

SphereImage shadedSphereImage(const SphereMesh& mesh, SphereShading how, const ViewingTransform& view, Vec3 light,
                              const LightCoefficients& c, const FrameSpec& frame)
{
    SphereImage im = SphereImage::blank(static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height));
    visitShadedSphere(mesh, how, view, light, frame,
                      [&](std::size_t i, const PixelShader& shadeWith) { im.set(i, shadeWith(c)); });
    return im;
}

} // namespace cg
